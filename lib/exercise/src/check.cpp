// Checking answers: reading what a student typed, deciding right or wrong with tolerances, and
// finding the typical mistake that explains a wrong answer.
//
// Every diagnosis is a "re-reading" of the answer: the student's numbers are compared with what
// a specific mistake would have produced (or read back the way the mistake would have written
// them). Diagnoses are only tried once the answer is wrong, so a right answer never gets one.
#include "format.hpp"

#include <rotlab/align.hpp>
#include <rotlab/angle.hpp>
#include <rotlab/axis_angle.hpp>
#include <rotlab/exercise/check.hpp>
#include <rotlab/interpolation.hpp>
#include <rotlab/matrix.hpp>
#include <rotlab/presets.hpp>
#include <rotlab/text_form.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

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
    {"reflection-taken-for-rotation", "a reflection (det = −1) taken for a rotation", "eq. (2): det R = +1"},
    {"not-orthogonal", "a non-orthogonal matrix taken for a rotation or reflection", "eq. (1): RᵀR = I"},
    {"rotation-rejected", "a rotation taken for a non-rotation", "eq. (1)-(2)"},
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

namespace {

enum class Unit { Unspecified, Degrees, Radians };

struct ParsedAnswer {
  std::string keyword;  // "", "euler", "quat", "matrix", "axis-angle", "rotvec", "identity", or a word
  std::optional<EulerSequence> sequence;
  std::vector<double> numbers;
  Unit unit = Unit::Unspecified;
};

// Students paste Unicode: the minus sign U+2212 and the degree sign.
std::string normalizeUnicode(std::string_view text) {
  std::string s(text);
  const auto replaceAll = [&](const std::string& from, const std::string& to) {
    for (std::size_t pos = s.find(from); pos != std::string::npos; pos = s.find(from, pos + to.size()))
      s.replace(pos, from.size(), to);
  };
  replaceAll("\xE2\x88\x92", "-");     // − MINUS SIGN
  replaceAll("\xC2\xB0", " deg ");     // ° DEGREE SIGN
  // "SO(3)" and "O(3)" as one word (parentheses separate numbers otherwise).
  for (const char* group : {"SO(3)", "so(3)", "O(3)", "o(3)"}) {
    std::string word(group);
    word.erase(std::remove(word.begin(), word.end(), '('), word.end());
    word.erase(std::remove(word.begin(), word.end(), ')'), word.end());
    replaceAll(group, word);
  }
  return s;
}

ParsedAnswer readAnswer(std::string_view raw) {
  const std::string text = normalizeUnicode(raw);
  std::vector<std::string> tokens;
  std::string current;
  const auto separator = [](char c) {
    return std::isspace(static_cast<unsigned char>(c)) || c == ',' || c == ';' || c == '(' || c == ')' || c == '[' ||
           c == ']' || c == '{' || c == '}' || c == '=';
  };
  // A word written before '=' is a label ("h = 40, p = 25, r = -15", "s = (...), t = (...)"):
  // dropped, so that only the values remain.
  for (char c : text) {
    if (separator(c)) {
      if (!current.empty()) tokens.push_back(current);
      current.clear();
      if (c == '=' && !tokens.empty() &&
          !(std::isdigit(static_cast<unsigned char>(tokens.back()[0])) || tokens.back()[0] == '-' || tokens.back()[0] == '.'))
        tokens.pop_back();
    } else {
      current += c;
    }
  }
  if (!current.empty()) tokens.push_back(current);
  if (tokens.empty()) throw AnswerError("the answer is empty");

  ParsedAnswer a;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    std::string t = lower(tokens[i]);
    if (t == "rad" || t == "radians" || t == "radian") {
      a.unit = Unit::Radians;
      continue;
    }
    if (t == "deg" || t == "degrees" || t == "degree") {
      a.unit = Unit::Degrees;
      continue;
    }
    // Number with a unit glued on: "1.2rad", "30deg".
    for (const auto& [suffix, unit] : {std::pair<std::string, Unit>{"rad", Unit::Radians}, {"deg", Unit::Degrees}}) {
      if (t.size() > suffix.size() && t.compare(t.size() - suffix.size(), suffix.size(), suffix) == 0 &&
          (std::isdigit(static_cast<unsigned char>(t[t.size() - suffix.size() - 1])) || t[t.size() - suffix.size() - 1] == '.')) {
        t.erase(t.size() - suffix.size());
        a.unit = unit;
      }
    }
    const bool looks_numeric = std::isdigit(static_cast<unsigned char>(t[0])) || t[0] == '-' || t[0] == '+' || t[0] == '.';
    if (looks_numeric) {
      try {
        a.numbers.push_back(parseNumber(t, "a number"));
      } catch (const InputError&) {
        throw AnswerError("cannot read '" + tokens[i] + "' in the answer as a number");
      }
      continue;
    }
    if (!a.keyword.empty() || !a.numbers.empty())
      throw AnswerError("cannot read the word '" + tokens[i] + "' in the answer '" + std::string(raw) +
                        "': expected numbers, with at most one leading word (quat, matrix, euler SEQ, axis-angle, rotvec) "
                        "and \"rad\" or \"deg\" at the end");
    if (t == "q" || t == "quaternion") t = "quat";
    if (t == "r" || t == "m") t = "matrix";
    if (t == "axisangle" || t == "axis_angle") t = "axis-angle";
    a.keyword = t;
    if (t == "euler") {
      if (i + 1 >= tokens.size()) throw AnswerError("'euler' must be followed by a sequence such as ZXZ");
      try {
        a.sequence = EulerSequence::parse(tokens[++i]);
      } catch (const InputError& e) {
        throw AnswerError(e.what());
      }
    }
  }
  return a;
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

std::vector<double> wxyz(const Quaternion& q) { return {q.w, q.x, q.y, q.z}; }
Quaternion fromList(const std::vector<double>& v) { return Quaternion::fromWxyz(v[0], v[1], v[2], v[3]); }
std::vector<double> rowsOf(const Mat3& m) {
  const auto r = matrixRows(m);
  return {r.begin(), r.end()};
}

/// The student's numbers in (x, y, z, w) read back as (w, x, y, z).
std::vector<double> scalarLastReadBack(const std::vector<double>& v) { return {v[3], v[0], v[1], v[2]}; }

EulerSequence otherKind(const EulerSequence& s) {
  return s.isIntrinsic() ? EulerSequence::extrinsic(s.axis(0), s.axis(1), s.axis(2))
                         : EulerSequence::intrinsic(s.axis(0), s.axis(1), s.axis(2));
}

/// A diagnosis candidate: the mistake, its explanation, and whether the answer matches it.
struct Candidate {
  Mistake mistake;
  std::string explanation;
  std::function<bool()> matches;
};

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

// ---------------------------------------------------------------------------------------------
// Angles (kinds 1 and 3): compared as rotations.

Verdict checkAngles(const Exercise& e, const Key& key, const ParsedAnswer& a) {
  requireKeyword(a, {"euler"}, "three angles");
  requireCount(a, 3, e.kind == Kind::MatrixToHeadPitchRoll ? "three angles h, p, r" : "three angles α, β, γ");
  const EulerSequence seq = *key.sequence;
  const Rotation target = *key.rotation;
  const double tol = e.tolerance.angle_deg;
  const bool answer_rad = a.unit == Unit::Unspecified ? e.radians : a.unit == Unit::Radians;
  const auto toRad = [](const std::vector<double>& v, bool rad) {
    return EulerAnglesRad{fromShown(v[0], rad), fromShown(v[1], rad), fromShown(v[2], rad)};
  };
  const EulerAnglesRad ang = toRad(a.numbers, answer_rad);
  const auto gives = [&](const EulerSequence& s, const EulerAnglesRad& x, const Rotation& r) {
    return rotationDistanceDeg(Rotation::fromEuler(s, x), r) <= tol;
  };
  const bool camera = e.kind == Kind::MatrixToHeadPitchRoll;
  const char* names[3] = {camera ? "h" : "α", camera ? "p" : "β", camera ? "r" : "γ"};

  Verdict v;
  const Rotation given = Rotation::fromEuler(seq, ang);
  const double distance = rotationDistanceDeg(given, target);
  if (a.sequence && !(*a.sequence == seq)) {
    // The numbers are meant for the sequence the student wrote: judge them there only.
    const double theirs = rotationDistanceDeg(Rotation::fromEuler(*a.sequence, ang), target);
    v.error = theirs;
    if (theirs <= tol) {
      v.diagnosis = Diagnosis{Mistake::WrongSequence,
                              "your angles describe the right rotation in " + a.sequence->name() + " (" +
                                  a.sequence->description() + "), but the exercise asks for " + seq.name() + " (" +
                                  seq.description() + ")",
                              info(Mistake::WrongSequence).equation};
      v.error_text = "the right rotation, in the wrong sequence";
    } else {
      v.error_text = "your angles in " + a.sequence->name() + " are off by " + degText(theirs) + " (and " + a.sequence->name() +
                     " is not the sequence asked for)";
    }
    v.hint = "give the angles of " + seq.name() + " (" + seq.description() + "), R = " + sequenceFormula(seq);
    finish(v, e);
    return v;
  }
  // Correct when the rotation is within the tolerance, or (away from gimbal lock, where single
  // angles are well defined) when each angle is within it of the key's angles on either branch:
  // three angles rounded to 0.05° each may be a little more than 0.1° off as a rotation.
  const auto eachAngleWithin = [&](const std::vector<double>& key_values) {
    for (std::size_t i = 0; i < 3; ++i)
      if (std::abs(wrapTo180(radToDeg(ang[i] - fromShown(key_values[i], e.radians)))) > tol) return false;
    return true;
  };
  const bool per_angle = !key.gimbal_lock && (eachAngleWithin(key.values) || (key.alternative && eachAngleWithin(*key.alternative)));
  if (distance <= tol || per_angle) {
    v.correct = true;
    // Which of the equivalent forms was given (all are correct).
    if (key.gimbal_lock) {
      v.notes.push_back(key.gimbal_note);
    } else if (!eachAngleWithin(key.values) && key.alternative && eachAngleWithin(*key.alternative)) {
      v.notes.push_back("you gave the other branch of the angles (" + join(*key.alternative, 4) + "); both are correct");
    } else if (!eachAngleWithin(key.values)) {
      v.notes.push_back("an equivalent form of the key " + join(key.values, 4) + " (angles differ by multiples of 360°)");
    }
    const double range = radToDeg(kPi) + tol;
    if (std::any_of(ang.begin(), ang.end(), [&](double x) { return std::abs(radToDeg(x)) > range; }))
      v.notes.push_back("angles wrapped by 360° (the key gives them in (−180°, 180°])");
    if (a.unit == Unit::Radians && !e.radians) v.notes.push_back("read as radians, as your answer says");
    if (a.unit == Unit::Degrees && e.radians) v.notes.push_back("read as degrees, as your answer says");
    finish(v, e);
    return v;
  }

  v.error = distance;
  v.error_text = "off by " + degText(distance) + " (the angle of the rotation between your answer and the key)";
  const EulerAnglesRad other_unit = toRad(a.numbers, !answer_rad);
  std::vector<Candidate> c;
  const EulerSequence swapped = otherKind(seq);
  c.push_back({Mistake::IntrinsicExtrinsicSwapped,
               "these are the angles of " + swapped.name() + " (" + swapped.description() + "); " + seq.name() + " is " +
                   seq.description() + " - intrinsic ABC equals extrinsic cba, the same factors in reversed order",
               [&] { return gives(swapped, ang, target); }});
  static const int perms[5][3] = {{0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& p : perms) {
    // The student wrote the right angles at positions p: a = (x[p0], x[p1], x[p2]) of the key x.
    EulerAnglesRad reordered{};
    for (int i = 0; i < 3; ++i) reordered[static_cast<std::size_t>(p[i])] = ang[static_cast<std::size_t>(i)];
    std::string order;
    for (int i = 0; i < 3; ++i) order += std::string(i ? ", " : "") + names[p[i]];
    c.push_back({Mistake::AnglesInWrongOrder,
                 "your numbers are (" + order + ") - the right angles, but in the wrong order; write " + names[0] +
                     ", " + names[1] + ", " + names[2],
                 [&, reordered] { return gives(seq, reordered, target); }});
  }
  // Other arcsin/arccos branch for the middle angle with the outer angles kept (eq. 9).
  {
    const double mid = seq.isTaitBryan() ? kPi - ang[1] : -ang[1];
    const std::string mid_text = seq.isTaitBryan() ? std::string("180° − ") + names[1] : std::string("−") + names[1];
    const std::string expl =
        std::string("you took the other solution ") + mid_text + " of the middle angle but kept " + names[0] + " and " +
        names[2] + "; on that branch both must change by 180° too (" + names[0] + " + 180°, " + mid_text + ", " +
        names[2] + " + 180°)";
    for (const auto& shift : {std::array<double, 2>{0, 0}, {kPi, 0}, {0, kPi}}) {
      const EulerAnglesRad x{ang[0] - shift[0], mid, ang[2] - shift[1]};
      // x is what the student's angles correspond to on the key's branch.
      c.push_back({Mistake::OtherArcsinBranch, expl, [&, x] { return gives(seq, x, target); }});
    }
  }
  for (int mask = 1; mask < 8; ++mask) {
    EulerAnglesRad x = ang;
    std::string which;
    for (int i = 0; i < 3; ++i)
      if (mask & (1 << i)) {
        x[static_cast<std::size_t>(i)] = -x[static_cast<std::size_t>(i)];
        which += std::string(which.empty() ? "" : ", ") + names[i];
      }
    c.push_back({Mistake::SignOrHandedness,
                 "the sign of " + which + " is wrong - check the right-hand rule and where −sin stands in eq. (3)-(5)",
                 [&, x] { return gives(seq, x, target); }});
  }
  c.push_back({Mistake::TransposedMatrix,
               camera ? std::string("your angles belong to Rᵀ, the inverse rotation: read the entries of R, not of its transpose")
                      : std::string("your angles belong to the inverse rotation (Rᵀ, or the angle −φ): check the signs in Rodrigues' formula and read R, not Rᵀ"),
               [&] { return gives(seq, ang, target.inverse()); }});
  c.push_back({Mistake::UnitMixup,
               answer_rad ? "your numbers are degrees but were read as radians: write \"deg\" or give radians"
                          : "your numbers are radians written as degrees: convert them (× 180/π) or write \"rad\"",
               [&] { return gives(seq, other_unit, target); }});
  if (e.kind == Kind::AxisAngleToEuler && !e.radians) {
    const Rotation radian_mode = Rotation::fromAxisAngle(e.axis, radToDeg(e.angle_rad));
    c.push_back({Mistake::UnitMixup,
                 "your calculator was in radian mode: φ = " + num(radToDeg(e.angle_rad)) + " was used as " +
                     num(radToDeg(e.angle_rad)) + " rad",
                 [&, radian_mode] { return gives(seq, ang, radian_mode); }});
  }
  v.diagnosis = firstMatch(c);
  if (!v.diagnosis)
    v.hint = camera ? "use eq. (8)-(10): h = atan2(−R31, R33), p = arcsin(R32), r = atan2(−R12, R22); check by "
                      "multiplying R_z(r) R_x(p) R_y(h) back"
                    : "build R (Rodrigues' formula or eq. (11)-(12)), read the angles of " + seq.name() +
                          " from its entries, and check by multiplying " + sequenceFormula(seq) + " back";
  finish(v, e);
  return v;
}

// ---------------------------------------------------------------------------------------------
// Matrices (kinds 2 and 4): entry by entry.

/// Why a matrix is not a rotation: "RᵀR − I has norm 0.21, det 1.1", or, for entries so large
/// that those overflow (1e81 squared twice), its largest entry instead of "?".
std::string notRotationFacts(const Mat3& m) {
  const double error = orthogonalityError(m), det = determinant(m);
  if (std::isfinite(error) && std::isfinite(det)) return "RᵀR − I has norm " + num(error, 3) + ", det " + num(det, 3);
  double largest = 0.0;
  for (const double v : matrixRows(m)) largest = std::max(largest, std::abs(v));
  return "an entry is " + formatNumberExact(largest) + ", while a rotation's entries are at most 1";
}

/// How far a student's matrix is from the key: the rotation angle between them when the
/// answer is (nearly) a rotation, else the largest entry difference.
void describeMatrixError(Verdict& v, const std::vector<double>& answer, const std::vector<double>& key) {
  const Mat3 m = matrixFromRows({answer[0], answer[1], answer[2], answer[3], answer[4], answer[5], answer[6], answer[7], answer[8]});
  const Mat3 k = matrixFromRows({key[0], key[1], key[2], key[3], key[4], key[5], key[6], key[7], key[8]});
  if (isRotation(m, 0.01)) {
    v.error = radToDeg(angularDistance(nearestRotation(m).quaternion, matrixToQuaternion(k)));
    v.error_text = "off by " + degText(*v.error) + " (your matrix is a rotation, the angle between it and the key)";
  } else {
    v.error = componentError(answer, key);
    v.error_text = "largest entry difference " + num(*v.error, 4) + "; your matrix is not a rotation (" + notRotationFacts(m) + ")";
  }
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

Verdict checkMatrix(const Exercise& e, const Key& key, const ParsedAnswer& a) {
  requireKeyword(a, {"matrix"}, "a matrix");
  requireCount(a, 9, "nine matrix entries R11, R12, ..., R33");
  const double tol = e.tolerance.component;
  const auto& x = a.numbers;
  const auto matches = [&](const Mat3& m) { return componentError(x, rowsOf(m)) <= tol; };
  Verdict v;
  if (componentError(x, key.values) <= tol) {
    v.correct = true;
    finish(v, e);
    return v;
  }
  describeMatrixError(v, x, key.values);
  std::vector<Candidate> c;
  // A calculator in the other mode reads the angle's number in the other unit.
  const double other_unit = e.radians ? kPi / 180.0 : 180.0 / kPi;
  // The candidates run after the branches below: everything their lambdas use by reference
  // lives at function scope.
  const EulerSequence seq = e.sequence;
  const EulerAnglesRad ang = e.angles_rad;
  const Axis axis = e.basic_axis;
  const double angle_rad = e.angle_rad;
  if (e.kind == Kind::EulerToMatrix) {
    const EulerSequence swapped = otherKind(seq);
    c.push_back({Mistake::IntrinsicExtrinsicSwapped,
                 "you multiplied " + sequenceFormula(swapped) + " (" + swapped.description() + "); " + seq.name() +
                     " is R = " + sequenceFormula(seq) + " - the factors in reversed order",
                 [&, swapped] { return matches(eulerToMatrix(swapped, ang)); }});
    static const int perms[5][3] = {{0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (const auto& p : perms) {
      const EulerAnglesRad permuted{ang[static_cast<std::size_t>(p[0])], ang[static_cast<std::size_t>(p[1])],
                                    ang[static_cast<std::size_t>(p[2])]};
      c.push_back({Mistake::AnglesInWrongOrder,
                   "you used the angles in the wrong order (" + join({radToDeg(permuted[0]), radToDeg(permuted[1]), radToDeg(permuted[2])}, 2) +
                       "°): α goes with the first axis of " + seq.name() + ", β with the second, γ with the third",
                   [&, permuted] { return matches(eulerToMatrix(seq, permuted)); }});
    }
    c.push_back({Mistake::TransposedMatrix, "your matrix is Rᵀ = R⁻¹: rows and columns swapped",
                 [&] { return matches(glm::transpose(eulerToMatrix(seq, ang))); }});
    for (int mask = 1; mask < 8; ++mask) {
      EulerAnglesRad s = ang;
      std::string which;
      const char* names[3] = {"α", "β", "γ"};
      for (int i = 0; i < 3; ++i)
        if (mask & (1 << i)) {
          s[static_cast<std::size_t>(i)] = -s[static_cast<std::size_t>(i)];
          which += std::string(which.empty() ? "" : ", ") + names[i];
        }
      c.push_back({Mistake::SignOrHandedness,
                   "the basic rotation of " + which + " has the wrong sign: −sin φ stands above the diagonal in R_x and R_z, below it in R_y (eq. (3)-(5))",
                   [&, s] { return matches(eulerToMatrix(seq, s)); }});
    }
    const EulerAnglesRad mixed{ang[0] * other_unit, ang[1] * other_unit, ang[2] * other_unit};
    c.push_back({Mistake::UnitMixup,
                 e.radians ? "the angles are radians but your calculator was in degree mode"
                           : "the angles are degrees but your calculator was in radian mode",
                 [&, mixed] { return matches(eulerToMatrix(seq, mixed)); }});
    c.push_back(signMagnitudes(x, key.values, tol, "check each −sin against eq. (3)-(5)"));
  } else {
    const std::string where = axis == Axis::Y ? "in R_y the −sin φ is in row 3, column 1 (eq. (4))"
                                              : std::string("in R_") + axisLetter(axis) + " the −sin φ is in row " +
                                                    (axis == Axis::X ? "2, column 3 (eq. (3))" : "1, column 2 (eq. (5))");
    c.push_back({Mistake::SignOrHandedness,
                 "you wrote R_" + std::string(1, axisLetter(axis)) + "(−φ) = R_" + std::string(1, axisLetter(axis)) +
                     "(φ)ᵀ, the left-handed rotation: " + where,
                 [&] { return matches(basicRotation(axis, -angle_rad)); }});
    c.push_back({Mistake::UnitMixup,
                 e.radians ? "φ is in radians but your calculator was in degree mode"
                           : "φ is in degrees but your calculator was in radian mode (" + num(radToDeg(angle_rad)) + " used as radians)",
                 [&] { return matches(basicRotation(axis, e.radians ? degToRad(angle_rad) : radToDeg(angle_rad))); }});
    c.push_back(signMagnitudes(x, key.values, tol, where));
  }
  v.diagnosis = firstMatch(c);
  if (!v.diagnosis)
    v.hint = e.kind == Kind::BasicRotation ? "compare with eq. (3)-(5): the axis' own row and column are (1, 0, 0)"
                                           : "multiply the basic rotations " + sequenceFormula(e.sequence) + " (eq. (3)-(5)) in this order";
  finish(v, e);
  return v;
}

// ---------------------------------------------------------------------------------------------
// Quaternions of rotations (kinds 5 and 10): component by component, q or −q.

void describeQuaternionError(Verdict& v, const std::vector<double>& answer, const std::vector<double>& key) {
  const Quaternion q = fromList(answer);
  if (std::abs(q.norm() - 1.0) <= 0.01) {
    v.error = radToDeg(angularDistance(q.normalized(), fromList(key).normalized()));
    v.error_text = "off by " + degText(*v.error) + " (the angle of the rotation between your quaternion and the key)";
  } else {
    v.error = quaternionErrorUpToSign(answer, key);
    v.error_text = "largest component difference " + num(*v.error, 4) + "; your quaternion has norm " + num(q.norm(), 4) +
                   ", a rotation needs a unit quaternion";
  }
}

Verdict checkRotationQuaternion(const Exercise& e, const Key& key, const ParsedAnswer& a) {
  requireKeyword(a, {"quat"}, "a quaternion");
  requireCount(a, 4, "four numbers w, x, y, z");
  const double tol = e.tolerance.component;
  const auto& x = a.numbers;
  const auto matches = [&](const Quaternion& q) { return quaternionErrorUpToSign(x, wxyz(q)) <= tol; };
  Verdict v;
  if (quaternionErrorUpToSign(x, key.values) <= tol) {
    v.correct = true;
    if (componentError(x, key.values) > tol) v.notes.push_back("you gave −q of the key " + quat(fromList(key.values), 4) + "; q and −q are the same rotation");
    finish(v, e);
    return v;
  }
  describeQuaternionError(v, x, key.values);
  std::vector<Candidate> c;
  const Quaternion k = fromList(key.values);
  c.push_back({Mistake::ScalarLast, "you wrote (x, y, z, w): the scalar part w comes first, q = (w, x, y, z)",
               [&] { return quaternionErrorUpToSign(scalarLastReadBack(x), key.values) <= tol; }});
  if (e.kind == Kind::AxisAngleToQuaternion) {
    const Vec3 n = glm::normalize(e.axis);
    const double phi = e.angle_rad;
    c.push_back({Mistake::HalfAngleForgotten,
                 "you used (cos φ, sin φ n); the quaternion of a rotation by φ is (cos φ/2, sin φ/2 n)",
                 [&, n, phi] { return matches(Quaternion::fromScalarVector(std::cos(phi), std::sin(phi) * n)); }});
    if (std::abs(glm::length(e.axis) - 1.0) > 1e-9)
      c.push_back({Mistake::AxisNotNormalized,
                   "you used the axis " + vec(e.axis) + " as given; normalize it first (length " + num(glm::length(e.axis)) + ")",
                   [&, phi] { return componentError(x, wxyz(Quaternion::fromScalarVector(std::cos(phi / 2), std::sin(phi / 2) * e.axis))) <= tol ||
                                     componentError(x, negated(wxyz(Quaternion::fromScalarVector(std::cos(phi / 2), std::sin(phi / 2) * e.axis)))) <= tol; }});
    c.push_back({Mistake::SignOrHandedness, "this is q*, the rotation by −φ: the vector part is +sin(φ/2) n",
                 [&] { return matches(k.conjugate()); }});
    const double mixed = e.radians ? degToRad(phi) : radToDeg(phi);
    c.push_back({Mistake::UnitMixup,
                 e.radians ? "φ is in radians but your calculator was in degree mode"
                           : "φ is in degrees but your calculator was in radian mode",
                 [&, n, mixed] { return matches(Quaternion::fromAxisAngle(n, mixed)); }});
  } else {  // slerp (the lambdas take what they need by value: they run after this block)
    const Quaternion q0 = e.q.normalized(), q1 = e.p.normalized();
    const ShortestPath asked = e.shortest ? ShortestPath::Yes : ShortestPath::No;
    c.push_back({Mistake::InterpolationDirection,
                 "you interpolated from q₁ at t = 0 (the lecture's s(q1, q2, t) of eq. (40) starts at q2): this is the value at 1 − t",
                 [&, q0, q1, asked] { return matches(slerp(q0, q1, 1.0 - e.t, asked)); }});
    c.push_back({Mistake::LongArc,
                 e.shortest ? "q₀ · q₁ < 0: negate q₁ first, otherwise slerp takes the longer arc"
                            : "the exercise asks for the arc from q₀ to q₁ exactly as given, without negating q₁",
                 [&, q0, q1] { return dot(q0, q1) < 0 && matches(slerp(q0, q1, e.t, e.shortest ? ShortestPath::No : ShortestPath::Yes)); }});
    c.push_back({Mistake::NlerpInsteadOfSlerp,
                 "you interpolated linearly and normalized (nlerp): slerp moves at constant angular speed, (sin((1−t)Ω) q₀ + sin(tΩ) q₁)/sin Ω",
                 [&, q0, q1, asked] { return matches(nlerp(q0, q1, e.t, asked)); }});
  }
  c.push_back(signMagnitudes(x, key.values, tol, "check the signs of the vector part"));
  v.diagnosis = firstMatch(c);
  if (!v.diagnosis)
    v.hint = e.kind == Kind::AxisAngleToQuaternion
                 ? "normalize the axis, then q = (cos φ/2, sin φ/2 n) (eq. 34)"
                 : "slerp(q₀, q₁, t) = (sin((1−t)Ω) q₀ + sin(tΩ) q₁)/sin Ω with cos Ω = q₀ · q₁ (eq. 40 with q1 and q2 swapped)";
  finish(v, e);
  return v;
}

// ---------------------------------------------------------------------------------------------
// Quaternion algebra (kind 6): exact algebra, no sign freedom.

Verdict checkAlgebra(const Exercise& e, const Key& key, const ParsedAnswer& a) {
  const double tol = e.tolerance.component;
  Verdict v;
  if (e.operation == QuaternionOperation::Norm) {
    requireKeyword(a, {}, "one number");
    requireCount(a, 1, "one number n(q)");
    const double n = key.values[0];
    const double err = componentError(a.numbers, key.values);
    if (err <= tol) {
      v.correct = true;
      finish(v, e);
      return v;
    }
    v.error = std::abs(a.numbers[0] - n);
    v.error_text = "off by " + num(*v.error, 4);
    if (componentError(a.numbers, {n * n}) <= tol)
      v.diagnosis = Diagnosis{Mistake::SquareRootForgotten,
                              "you gave n(q)² = q_s² + q_x² + q_y² + q_z² = " + num(n * n) + "; the norm is its square root",
                              info(Mistake::SquareRootForgotten).equation};
    else
      v.hint = "n(q) = √(q_s² + q_x² + q_y² + q_z²) (eq. 30)";
    finish(v, e);
    return v;
  }
  requireKeyword(a, {"quat"}, "a quaternion");
  requireCount(a, 4, "four numbers w, x, y, z");
  const auto& x = a.numbers;
  const auto matches = [&](const Quaternion& q) { return componentError(x, wxyz(q)) <= tol; };
  if (componentError(x, key.values) <= tol) {
    v.correct = true;
    finish(v, e);
    return v;
  }
  v.error = componentError(x, key.values);
  v.error_text = "largest component difference " + num(*v.error, 4) + " (relative to max(1, |key component|))";
  std::vector<Candidate> c;
  c.push_back({Mistake::ScalarLast, "you wrote (x, y, z, w): the scalar part comes first (eq. 16)",
               [&] { return componentError(scalarLastReadBack(x), key.values) <= tol; }});
  switch (e.operation) {
    case QuaternionOperation::Product:
      c.push_back({Mistake::CompositionOrder,
                   "you computed p q; the Hamilton product is not commutative: q p has + q_v × p_v, p q has − q_v × p_v",
                   [&] { return matches(e.p * e.q); }});
      break;
    case QuaternionOperation::Conjugate:
      c.push_back({Mistake::SignOrHandedness, "the conjugate negates only the vector part: q* = (q_s, −q_v) (eq. 29)",
                   [&] { return matches(-e.q) || matches(Quaternion{-e.q.w, e.q.x, e.q.y, e.q.z}); }});
      break;
    case QuaternionOperation::Inverse:
      c.push_back({Mistake::NormDivisionForgotten,
                   "you gave q* (or q*/n(q)); the inverse divides the conjugate by n(q)² = " + num(e.q.squaredNorm()),
                   [&] { return matches(e.q.conjugate()) || matches(e.q.conjugate() * (1.0 / e.q.norm())); }});
      c.push_back({Mistake::SignOrHandedness, "you divided q by n(q)² but did not conjugate it: q⁻¹ = (q_s, −q_v)/n(q)²",
                   [&] { return matches(e.q * (1.0 / e.q.squaredNorm())); }});
      break;
    case QuaternionOperation::Norm: break;
  }
  c.push_back(signMagnitudes(x, key.values, tol, "recheck the signs term by term"));
  v.diagnosis = firstMatch(c);
  if (!v.diagnosis)
    v.hint = e.operation == QuaternionOperation::Product
                 ? "q p = (q_s p_s − q_v · p_v, q_v × p_v + p_s q_v + q_s p_v) (eq. 27)"
                 : e.operation == QuaternionOperation::Conjugate ? "q* = (q_s, −q_v) (eq. 29)" : "q⁻¹ = q* / n(q)² (eq. 31)";
  finish(v, e);
  return v;
}

// ---------------------------------------------------------------------------------------------
// Rotating a vector (kind 7).

Verdict checkVector(const Exercise& e, const Key& key, const ParsedAnswer& a) {
  requireKeyword(a, {"vector", "v"}, "a vector");
  requireCount(a, 3, "three numbers x', y', z'");
  const double tol = e.tolerance.component;
  const auto& x = a.numbers;
  const auto matches = [&](const Vec3& w) { return componentError(x, {w.x, w.y, w.z}) <= tol; };
  Verdict v;
  if (componentError(x, key.values) <= tol) {
    v.correct = true;
    finish(v, e);
    return v;
  }
  const Vec3 given(x[0], x[1], x[2]), expected(key.values[0], key.values[1], key.values[2]);
  v.error = componentError(x, key.values);
  v.error_text = "largest component difference " + num(*v.error, 4);
  // hypot, not glm::length: an answer near 1e308 would overflow the squares to inf ("?").
  const double given_length = std::hypot(given.x, given.y, given.z);
  const double expected_length = std::hypot(expected.x, expected.y, expected.z);
  if (given_length > 0) {
    const Vec3 expected_unit = expected_length > 0 ? expected / expected_length : Vec3(0.0);
    const double c = std::clamp(glm::dot(given / given_length, expected_unit), -1.0, 1.0);
    v.error_text += ", direction off by " + degText(radToDeg(std::acos(c))) + ", length " + num(given_length) +
                    " instead of " + num(expected_length);
  }
  const Quaternion q = e.q.normalized();
  std::vector<Candidate> c;
  c.push_back({Mistake::TransposedMatrix, "you computed q* x q, the inverse rotation: x' = q x q* (eq. 36)",
               [&] { return matches(q.conjugate().rotate(e.vector)); }});
  c.push_back({Mistake::ScalarLast,
               "you read q as (x, y, z, w); it is written scalar first, q = (w, x, y, z) (eq. 16)",
               [&] { return matches(Quaternion{q.z, q.w, q.x, q.y}.normalized().rotate(e.vector)); }});
  c.push_back(signMagnitudes(x, key.values, tol, "check the signs in the Hamilton products (eq. 23-26)"));
  v.diagnosis = firstMatch(c);
  if (!v.diagnosis) v.hint = "compute q (0, x) first, then multiply by q* on the right (eq. 37); the scalar part must come out 0";
  finish(v, e);
  return v;
}

// ---------------------------------------------------------------------------------------------
// Rotations in any form (kinds 8 and 9).

struct StudentRotation {
  std::optional<Rotation> rotation;      // when it is (close to) a rotation
  std::optional<Quaternion> quaternion;  // when given as a quaternion (raw, not normalized)
  std::optional<std::vector<double>> matrix_rows;
  std::string problem;                   // why it is not a rotation
};

StudentRotation readRotation(const ParsedAnswer& a) {
  StudentRotation s;
  const bool rad = a.unit == Unit::Radians;
  const auto angleRad = [&](double v) { return rad ? v : degToRad(v); };
  const auto& x = a.numbers;
  std::string kw = a.keyword;
  if (kw.empty()) {
    if (x.size() == 4) kw = "quat";
    else if (x.size() == 9) kw = "matrix";
    else throw AnswerError("expected a rotation: four numbers (a quaternion w, x, y, z), nine (a matrix), or a text form "
                           "such as \"axis-angle 1,0,0 90\"; got " + std::to_string(x.size()) + " numbers");
  }
  if (kw == "quat") {
    requireCount(a, 4, "four numbers w, x, y, z after 'quat'");
    const Quaternion q = fromList(x);
    s.quaternion = q;
    if (std::abs(q.norm() - 1.0) <= 0.01) s.rotation = Rotation::fromQuaternion(q);
    else s.problem = "your quaternion has norm " + num(q.norm(), 4) + ", a rotation needs a unit quaternion";
  } else if (kw == "matrix") {
    requireCount(a, 9, "nine entries after 'matrix'");
    s.matrix_rows = x;
    const Mat3 m = matrixFromRows({x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8]});
    if (isRotation(m, 0.01)) s.rotation = Rotation::fromMatrixOrthonormalized(m);
    else s.problem = "your matrix is not a rotation (" + notRotationFacts(m) + ")";
  } else if (kw == "axis-angle") {
    requireCount(a, 4, "four numbers X, Y, Z, ANGLE after 'axis-angle'");
    const Vec3 axis(x[0], x[1], x[2]);
    if (axis == Vec3(0.0)) throw AnswerError("the axis of the answer is the zero vector");
    s.rotation = Rotation::fromAxisAngle(axis, angleRad(x[3]));
  } else if (kw == "euler") {
    requireCount(a, 3, "three angles after 'euler SEQ'");
    s.rotation = Rotation::fromEuler(*a.sequence, {angleRad(x[0]), angleRad(x[1]), angleRad(x[2])});
  } else if (kw == "rotvec") {
    requireCount(a, 3, "three numbers after 'rotvec'");
    s.rotation = Rotation::fromRotationVector(Vec3(angleRad(x[0]), angleRad(x[1]), angleRad(x[2])));
  } else if (kw == "identity") {
    requireCount(a, 0, "no numbers after 'identity'");
    s.rotation = Rotation::identity();
  } else {
    throw AnswerError("unknown word '" + kw + "' in the answer; expected quat, matrix, axis-angle, euler SEQ, rotvec or identity");
  }
  return s;
}

Verdict checkRotation(const Exercise& e, const Key& key, const ParsedAnswer& a) {
  const StudentRotation s = readRotation(a);
  const double tol_deg = e.tolerance.angle_deg, tol = e.tolerance.component;
  const Rotation target = *key.rotation;
  Verdict v;
  // Kind 9 accepts every rotation taking a onto b; kind 8 has exactly one answer.
  const Vec3 from = glm::normalize(e.vector), to = glm::normalize(e.vector_to);
  const auto directionErrorDeg = [&](const Rotation& r) {
    return radToDeg(std::acos(std::clamp(glm::dot(r.apply(from), to), -1.0, 1.0)));
  };
  const auto acceptable = [&](const Rotation& r) {
    return e.kind == Kind::VectorOntoVector ? directionErrorDeg(r) <= tol_deg : rotationDistanceDeg(r, target) <= tol_deg;
  };
  bool correct = s.rotation && acceptable(*s.rotation);
  // A quaternion or matrix rounded to a few decimals may be a little more than tol_deg off as a
  // rotation while every component is within the component tolerance: also correct.
  // (For kind 9 this compares with the minimal rotation, the one students usually give.)
  if (!correct && s.quaternion) correct = quaternionErrorUpToSign(wxyz(*s.quaternion), wxyz(target.quaternion())) <= tol;
  if (!correct && s.matrix_rows) correct = componentError(*s.matrix_rows, rowsOf(target.matrix())) <= tol;
  if (correct) {
    v.correct = true;
    if (e.kind == Kind::VectorOntoVector && s.rotation && rotationDistanceDeg(*s.rotation, target) > tol_deg)
      v.notes.push_back("not the minimal rotation (" + degText(radToDeg(target.angleRad())) + " about a × b), but it does take a onto b");
    finish(v, e);
    return v;
  }
  if (s.rotation) {
    v.error = e.kind == Kind::VectorOntoVector ? directionErrorDeg(*s.rotation) : rotationDistanceDeg(*s.rotation, target);
    v.error_text = e.kind == Kind::VectorOntoVector ? "your rotation turns a to a direction " + degText(*v.error) + " away from b"
                                                    : "off by " + degText(*v.error) + " (the angle of the rotation between your answer and the key)";
  } else {
    v.error_text = s.problem;
  }
  const auto rotationIs = [&](const Rotation& r) { return s.rotation && rotationDistanceDeg(*s.rotation, r) <= tol_deg; };
  std::vector<Candidate> c;
  if (s.quaternion) {
    const std::vector<double> read_back = scalarLastReadBack(wxyz(*s.quaternion));
    c.push_back({Mistake::ScalarLast, "you wrote (x, y, z, w): the scalar part w comes first (eq. 16)", [&, read_back] {
                   const Quaternion q = fromList(read_back);
                   if (std::abs(q.norm() - 1.0) > 0.01) return false;
                   const Rotation r = Rotation::fromQuaternion(q);
                   return acceptable(r);
                 }});
  }
  if (e.kind == Kind::Compose) {
    const Rotation A = parseRotation(e.first_text).rotation, B = parseRotation(e.second_text).rotation;
    c.push_back({Mistake::CompositionOrder, "you computed A B (first B, then A); first A, then B is B A (eq. 38)",
                 [&, A, B] { return rotationIs(A * B); }});
    c.push_back({Mistake::TransposedMatrix, "your rotation is the inverse (B A)⁻¹ = Aᵀ Bᵀ of the answer",
                 [&] { return rotationIs(target.inverse()); }});
  } else {
    const Vec3 a_cross_b = glm::cross(from, to);
    const double theta = std::acos(std::clamp(glm::dot(from, to), -1.0, 1.0));
    c.push_back({Mistake::SignOrHandedness, "your rotation turns b onto a: use the axis a × b (not b × a) with the angle +θ",
                 [&] { return s.rotation && radToDeg(std::acos(std::clamp(glm::dot(s.rotation->apply(to), from), -1.0, 1.0))) <= tol_deg; }});
    // For (anti)parallel a and b, a × b = 0 has no direction (normalizing it gives NaN, which
    // the library refuses as an axis): there is no "2θ about n" to compare with.
    const double cross_length = glm::length(a_cross_b);
    if (cross_length > 1e-12) {
      const Vec3 n = a_cross_b / cross_length;
      c.push_back({Mistake::HalfAngleForgotten,
                   "your quaternion (cos θ, sin θ n) rotates by 2θ; use the half angle, (cos θ/2, sin θ/2 n) with cos θ = a · b",
                   [&, n, theta] { return rotationIs(Rotation::fromAxisAngle(n, 2 * theta)); }});
    }
    if (s.quaternion) {
      const Vec3 raw = glm::cross(e.vector, e.vector_to), unit_vectors = glm::cross(from, to);
      c.push_back({Mistake::AxisNotNormalized,
                   "your quaternion is (cos θ/2, sin θ/2 (a × b)) with |a × b| ≠ 1: normalize the axis a × b (eq. 34)",
                   [&, raw, unit_vectors, theta] {
                     const auto x = wxyz(*s.quaternion);
                     for (const Vec3& axis : {raw, unit_vectors})
                       if (quaternionErrorUpToSign(x, wxyz(Quaternion::fromScalarVector(std::cos(theta / 2), std::sin(theta / 2) * axis))) <= tol)
                         return true;
                     return false;
                   }});
    }
  }
  v.diagnosis = firstMatch(c);
  if (!v.diagnosis)
    v.hint = e.kind == Kind::Compose ? "first A, then B is B A for matrices and q_B q_A for quaternions (eq. 38)"
                                     : "axis n = a × b / |a × b|, angle θ with cos θ = a · b (unit a, b), q = (cos θ/2, sin θ/2 n)";
  finish(v, e);
  return v;
}

// ---------------------------------------------------------------------------------------------
// Is it a rotation? (kind 11)

Verdict checkClassification(const Exercise& e, const Key& key, const ParsedAnswer& a) {
  if (!a.numbers.empty() || a.keyword.empty())
    throw AnswerError("expected one word: rotation, reflection, not-orthogonal (or yes / no)");
  const std::string& w = a.keyword;
  enum class Claim { Rotation, Reflection, NotRotation, NotOrthogonal } claim;
  if (w == "yes" || w == "rotation" || w == "so3" || w == "proper") claim = Claim::Rotation;
  else if (w == "reflection" || w == "o3" || w == "improper") claim = Claim::Reflection;
  else if (w == "no") claim = Claim::NotRotation;
  else if (w == "not-orthogonal" || w == "non-orthogonal" || w == "notorthogonal" || w == "neither" || w == "none") claim = Claim::NotOrthogonal;
  else throw AnswerError("unknown word '" + w + "'; expected rotation, reflection, not-orthogonal, yes or no");
  const MatrixClass truth = key.matrix_class;
  Verdict v;
  v.correct = (claim == Claim::Rotation && truth == MatrixClass::Rotation) ||
              (claim == Claim::Reflection && truth == MatrixClass::Reflection) ||
              (claim == Claim::NotRotation && truth != MatrixClass::Rotation) ||
              (claim == Claim::NotOrthogonal && truth == MatrixClass::NotOrthogonal);
  const std::string facts = "‖MᵀM − I‖ = " + num(orthogonalityError(e.matrix), 4) + ", det M = " + num(determinant(e.matrix), 4);
  if (v.correct) {
    if (claim == Claim::NotRotation) v.notes.push_back("it is a " + matrixClassName(truth) + " (" + facts + ")");
    finish(v, e);
    return v;
  }
  v.error_text = "the matrix is " + std::string(truth == MatrixClass::Rotation ? "a rotation" : truth == MatrixClass::Reflection ? "a reflection" : "not orthogonal") + ": " + facts;
  const auto diag = [&](Mistake m, std::string text) { v.diagnosis = Diagnosis{m, std::move(text), info(m).equation}; };
  if (truth == MatrixClass::Reflection && claim == Claim::Rotation)
    diag(Mistake::ReflectionTakenForRotation, "MᵀM = I holds, but det M = −1: a reflection is in O(3), not in SO(3)");
  else if (truth == MatrixClass::NotOrthogonal)
    diag(Mistake::NotOrthogonal, "MᵀM ≠ I (" + facts + "): the columns are not orthonormal, so M is not in O(3) at all");
  else if (truth == MatrixClass::Rotation)
    diag(Mistake::RotationRejected, "MᵀM = I and det M = +1 (" + facts + "): M is a rotation");
  else
    v.hint = "MᵀM = I holds (it is orthogonal), but det M = −1: a reflection";
  finish(v, e);
  return v;
}

// ---------------------------------------------------------------------------------------------
// Completing a basis (kind 12): any right-handed orthonormal (r, s, t) is correct.

Verdict checkBasis(const Exercise& e, const Key&, const ParsedAnswer& a) {
  requireKeyword(a, {}, "six numbers");
  requireCount(a, 6, "six numbers s_x, s_y, s_z, t_x, t_y, t_z");
  const double tol = e.tolerance.component;
  // hypot, not glm::length: an answer near 1e308 would overflow the squares to inf ("?").
  const auto length = [](const Vec3& x) { return std::hypot(x.x, x.y, x.z); };
  const Vec3 r = glm::normalize(e.vector);
  const Vec3 s(a.numbers[0], a.numbers[1], a.numbers[2]), t(a.numbers[3], a.numbers[4], a.numbers[5]);
  const auto close = [&](const Vec3& x, const Vec3& y) { return componentError({x.x, x.y, x.z}, {y.x, y.y, y.z}) <= tol; };
  const double s_length_error = std::abs(length(s) - 1.0), s_dot_r = std::abs(glm::dot(s, r));
  const bool s_ok = s_length_error <= tol && s_dot_r <= tol;
  Verdict v;
  if (s_ok && close(t, glm::cross(r, s))) {
    v.correct = true;
    const OrthonormalBasis b = completeToBasis(e.vector);
    if (!close(s, b.s)) v.notes.push_back("a valid basis, though not the s of eq. (13) (that is " + vec(b.s) + ")");
    finish(v, e);
    return v;
  }
  const Vec3 rs = glm::cross(r, s);
  v.error = std::max({s_length_error, s_dot_r, componentError({t.x, t.y, t.z}, {rs.x, rs.y, rs.z})});
  v.error_text = "|s| = " + num(length(s)) + ", s · r = " + num(glm::dot(s, r)) + ", |t − r × s| = " + num(length(t - rs));
  std::vector<Candidate> c;
  c.push_back({Mistake::SignOrHandedness, "t = s × r gives a left-handed basis; eq. (15) is t = r × s",
               [&] { return s_ok && close(t, glm::cross(s, r)); }});
  c.push_back({Mistake::AxisNotNormalized,
               "s is perpendicular to r but has length " + num(length(s)) + ": normalize s̃ (eq. 14)",
               [&] { return s_dot_r <= tol * std::max(1.0, length(s)) && s_length_error > tol && length(s) > tol; }});
  if (std::abs(length(e.vector) - 1.0) > 1e-9)
    c.push_back({Mistake::AxisNotNormalized,
                 "t = r × s with the unnormalized r (length " + num(length(e.vector)) + "): normalize r first",
                 [&] { return s_ok && close(t, glm::cross(e.vector, s)); }});
  v.diagnosis = firstMatch(c);
  if (!v.diagnosis)
    v.hint = "zero the smallest |component| of r, swap the other two with one sign change (eq. 13), normalize (eq. 14), t = r × s (eq. 15)";
  finish(v, e);
  return v;
}

}  // namespace

Verdict check(const Exercise& exercise, const Key& key, std::string_view answer) {
  const ParsedAnswer a = readAnswer(answer);
  switch (exercise.kind) {
    case Kind::AxisAngleToEuler:
    case Kind::MatrixToHeadPitchRoll: return checkAngles(exercise, key, a);
    case Kind::EulerToMatrix:
    case Kind::BasicRotation: return checkMatrix(exercise, key, a);
    case Kind::AxisAngleToQuaternion:
    case Kind::Slerp: return checkRotationQuaternion(exercise, key, a);
    case Kind::QuaternionAlgebra: return checkAlgebra(exercise, key, a);
    case Kind::RotateVector: return checkVector(exercise, key, a);
    case Kind::Compose:
    case Kind::VectorOntoVector: return checkRotation(exercise, key, a);
    case Kind::IsRotation: return checkClassification(exercise, key, a);
    case Kind::CompleteBasis: return checkBasis(exercise, key, a);
  }
  throw AnswerError("unknown exercise kind");
}

Verdict check(const Exercise& exercise, std::string_view answer) { return check(exercise, solve(exercise), answer); }

std::string verdictLine(const Verdict& v) {
  if (v.correct) return v.notes.empty() ? "correct" : "correct (" + v.notes.front() + ")";
  std::string s = "wrong";
  if (v.diagnosis) s += ": " + std::string(info(v.diagnosis->mistake).title);
  return s;
}

}  // namespace rotlab::exercise
