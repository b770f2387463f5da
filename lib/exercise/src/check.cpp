// Checking answers: the mistakes, reading what a student typed, the comparisons every kind uses,
// and the dispatch to the kind's own checker (the families' *_kinds.cpp), which decides right or
// wrong with tolerances and finds the typical mistake that explains a wrong answer.
//
// Every diagnosis is a "re-reading" of the answer: the student's numbers are compared with what
// a specific mistake would have produced (or read back the way the mistake would have written
// them). Diagnoses are only tried once the answer is wrong, so a right answer never gets one.
#include "kinds.hpp"

#include <rotlab/angle.hpp>
#include <rotlab/interpolation.hpp>
#include <rotlab/exercise/check.hpp>
#include <rotlab/matrix.hpp>
#include <rotlab/support/text.hpp>
#include <rotlab/text_form.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <variant>

namespace rotlab::exercise {

using namespace detail;

// ---------------------------------------------------------------------------------------------
// Mistakes

namespace {

constexpr MistakeInfo kMistakes[] = {
    {"intrinsic-extrinsic-swapped", "intrinsic and extrinsic swapped (= the rotations in reversed order)", "eq. (7): the order of the factors"},
    {"angles-in-wrong-order", "the right angles in the wrong order", "eq. (7)-(10)"},
    {"unit-mixup", "radians and degrees mixed up", "eq. (3)-(5): the angle inside cos and sin"},
    {"transposed-matrix", "the transposed matrix, i.e. the inverse rotation", "eq. (1): R⁻¹ = Rᵀ"},
    {"half-angle-forgotten", "the half angle forgotten", "eq. (34): q = (cos φ/2, sin φ/2 r)"},
    {"scalar-last", "w written last instead of first", "eq. (16): q = (q_s, q_v), scalar first"},
    {"sign-or-handedness", "a sign or handedness error", "eq. (3)-(5), right-hand rule"},
    {"other-arcsin-branch", "the other arcsin branch without adjusting the other angles", "eq. (9): p = arcsin(R32)"},
    {"composition-order", "composition in the wrong order", "eq. (38): first q1, then q2 is q2 q1"},
    {"axis-not-normalized", "an axis or direction not normalized", "eq. (14), (34): r must be a unit vector"},
    {"wrong-sequence", "a correct rotation, but in another Euler sequence", "eq. (3)-(5) multiplied in the order the sequence names"},
    {"square-root-forgotten", "n(q)² given instead of n(q)", "eq. (30): n(q) = √(q q*)"},
    {"norm-division-forgotten", "the conjugate not divided by n(q)²", "eq. (31): q⁻¹ = q* / n(q)²"},
    {"interpolation-direction", "interpolated from the wrong end", "eq. (40)-(42)"},
    {"long-arc", "the longer great arc (q and −q not chosen)", "eq. (40), q and −q are the same rotation"},
    {"nlerp-instead-of-slerp", "normalized linear interpolation instead of slerp", "eq. (40): constant angular speed"},
    {"reflection-taken-for-rotation", "an improper matrix (det = −1: a reflection or a rotoreflection) taken for a rotation", "eq. (2): det R = +1"},
    {"not-orthogonal", "a non-orthogonal matrix taken for a rotation or reflection", "eq. (1): RᵀR = I"},
    {"rotation-rejected", "a rotation taken for a non-rotation", "eq. (1)-(2)"},
    {"wrong-axis", "the right angle about the wrong axis", "eq. (34): the axis r and the angle φ"},
};
static_assert(sizeof(kMistakes) / sizeof(kMistakes[0]) == kMistakeCount);

}  // namespace

const std::vector<Mistake>& allMistakes() {
  static const std::vector<Mistake> all = [] {
    std::vector<Mistake> v;
    for (int i = 0; i < kMistakeCount; ++i) v.push_back(static_cast<Mistake>(i));
    return v;
  }();
  return all;
}

const MistakeInfo& info(Mistake mistake) { return kMistakes[static_cast<int>(mistake)]; }

Mistake parseMistake(std::string_view id) {
  for (Mistake m : allMistakes())
    if (id == info(m).id) return m;
  throw InputError("unknown mistake '" + std::string(id) + "'");
}

// ---------------------------------------------------------------------------------------------
// Reading answers

namespace detail {

// The library's one rotation parser in its answer dialect (text_form.hpp): Unicode minus and
// degree signs, labels before '=', brackets, aliases, glued units and bare numbers. Its
// InputError becomes an AnswerError, which check() callers report as an unreadable answer.
ParsedAnswer readAnswer(std::string_view raw) {
  try {
    return readRotationWords(raw, ParseOptions{.orthonormalize = false, .answer_spellings = true});
  } catch (const AnswerError&) {
    throw;
  } catch (const InputError& e) {
    throw AnswerError(e.what());
  }
}

void requireCount(const ParsedAnswer& a, std::size_t count, const std::string& what) {
  if (a.numbers.size() != count)
    throw AnswerError("expected " + what + ", got " + std::to_string(a.numbers.size()) + " number" +
                      (a.numbers.size() == 1 ? "" : "s"));
}

void requireKeyword(const ParsedAnswer& a, std::initializer_list<const char*> allowed, const std::string& what) {
  if (a.keyword.empty()) return;
  for (const char* k : allowed)
    if (a.keyword == k) return;
  throw AnswerError("the answer starts with '" + a.keyword + "', but the exercise asks for " + what);
}

// ---------------------------------------------------------------------------------------------
// Comparisons

double rotationDistanceDeg(const Rotation& a, const Rotation& b) {
  return radToDeg(angularDistance(a.quaternion(), b.quaternion()));
}

/// Largest component difference relative to max(1, |expected|).
double componentError(const std::vector<double>& answer, const std::vector<double>& expected) {
  double worst = 0.0;
  for (std::size_t i = 0; i < expected.size(); ++i)
    worst = std::max(worst, std::abs(answer[i] - expected[i]) / std::max(1.0, std::abs(expected[i])));
  return worst;
}

std::vector<double> negated(std::vector<double> v) {
  for (double& x : v) x = -x;
  return v;
}

double quaternionErrorUpToSign(const std::vector<double>& answer, const std::vector<double>& expected) {
  return std::min(componentError(answer, expected), componentError(answer, negated(expected)));
}

/// The student's numbers in (x, y, z, w) read back as (w, x, y, z).
std::vector<double> scalarLastReadBack(const std::vector<double>& v) { return {v[3], v[0], v[1], v[2]}; }

EulerSequence otherKind(const EulerSequence& s) {
  return s.isIntrinsic() ? EulerSequence::extrinsic(s.axis(0), s.axis(1), s.axis(2))
                         : EulerSequence::intrinsic(s.axis(0), s.axis(1), s.axis(2));
}

std::optional<Diagnosis> firstMatch(const std::vector<Candidate>& candidates) {
  for (const auto& c : candidates)
    if (c.matches()) return Diagnosis{c.mistake, c.explanation, info(c.mistake).equation};
  return std::nullopt;
}

void finish(Verdict& v, const Exercise& e) {
  v.points = v.correct ? e.points : 0.0;
  if (v.error && !std::isfinite(*v.error)) v.error.reset();  // never print NaN
}

std::string degText(double d) { return num(d, d < 0.1 ? 4 : 2) + "°"; }

Verdict correctVerdict(const Exercise& e) {
  Verdict v;
  v.correct = true;
  finish(v, e);
  return v;
}

/// Why a matrix is not a rotation: "RᵀR − I has norm 0.21, det 1.1", or, for entries so large
/// that those overflow (1e81 squared twice), its largest entry instead of "?".
std::string notRotationFacts(const Mat3& m) {
  const double error = orthogonalityError(m), det = determinant(m);
  if (std::isfinite(error) && std::isfinite(det)) return "RᵀR − I has norm " + num(error, 3) + ", det " + num(det, 3);
  double largest = 0.0;
  for (const double v : matrixRows(m)) largest = std::max(largest, std::abs(v));
  return "an entry is " + formatNumberExact(largest) + ", while a rotation's entries are at most 1";
}

Candidate signMagnitudes(const std::vector<double>& answer, const std::vector<double>& key, double tol, std::string what) {
  return {Mistake::SignOrHandedness, "every magnitude is right but some signs are not: " + std::move(what),
          [&answer, &key, tol] {
            std::vector<double> abs_answer = answer, abs_key = key;
            for (double& x : abs_answer) x = std::abs(x);
            for (double& x : abs_key) x = std::abs(x);
            return componentError(abs_answer, abs_key) <= tol;
          }};
}

}  // namespace detail

Verdict check(const Exercise& exercise, const Key& key, std::string_view answer) {
  const ParsedAnswer a = readAnswer(answer);
  return std::visit([&](const auto& p) { return checkAnswer(exercise, p, key, a); }, exercise.parameters);
}

Verdict check(const Exercise& exercise, std::string_view answer) { return check(exercise, solve(exercise), answer); }

std::string verdictLine(const Verdict& v) {
  if (v.correct) return v.notes.empty() ? "correct" : "correct (" + v.notes.front() + ")";
  std::string s = "wrong";
  if (v.diagnosis) s += ": " + std::string(info(v.diagnosis->mistake).title);
  return s;
}

}  // namespace rotlab::exercise
