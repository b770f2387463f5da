#pragma once
// Private: what the families of kinds share, and the six operations every kind implements, one
// overload per parameter struct (exercise.cpp, check.cpp and solution.cpp dispatch to them with
// std::visit). The families: euler_kinds.cpp (1, 3), matrix_kinds.cpp (2, 4, 11),
// quaternion_kinds.cpp (5, 6, 10), rotation_kinds.cpp (8, 9), vector_kinds.cpp (7, 12),
// orient_kind.cpp (13).
#include "format.hpp"

#include <rotlab/exercise/check.hpp>
#include <rotlab/exercise/exercise.hpp>
#include <rotlab/exercise/solution.hpp>
#include <rotlab/random.hpp>
#include <rotlab/text_form.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace rotlab::exercise::detail {

/// splitmix64 (Steele, Lea and Flood): one well-mixed 64-bit value from `x`; the practice
/// session's kind and the personal variants' seeds.
inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// ---------------------------------------------------------------------------------------------
// Validation

[[noreturn]] void fail(const Exercise& e, const std::string& what);
bool finite(const Vec3& v);
bool zero(const Vec3& v);
void requireDirection(const Exercise& e, const Vec3& v, const char* name);
void requireQuaternion(const Exercise& e, const Quaternion& q, const char* name);

// ---------------------------------------------------------------------------------------------
// Generators: the draws documented at rotlab::exercise::generate.

class Dice {
 public:
  explicit Dice(std::uint64_t seed) : random_(seed) {}
  /// A uniform integer in [lo, hi].
  int integer(int lo, int hi);
  /// A uniform multiple of `step` in [lo, hi] (lo, hi multiples of step), not zero if asked.
  double multiple(int lo, int hi, int step, bool nonzero = false);
  /// An integer vector in [-range, range]^3, not zero; z is drawn first, then y, then x.
  Vec3 integerVector(int range);
  /// The angle (a multiple of `step` degrees in [lo, hi]), then the axis in [-axis_range, axis_range]^3.
  std::pair<Vec3, double> axisAndAngleDeg(int axis_range, int lo, int hi, int step);
  Quaternion rotation() { return random_.next(); }

 private:
  RandomRotations random_;
};

// ---------------------------------------------------------------------------------------------
// Keys

std::vector<double> rowsOf(const Mat3& m);
std::vector<double> wxyz(const Quaternion& q);
/// The key of a quaternion answer: values w, x, y, z, text "quat ...", rotation q (or -q).
void setQuaternion(Key& key, const Quaternion& q, AnswerShape shape);
/// The key of a matrix answer: values row-major, text "matrix ...", the rotation.
void setMatrix(Key& key, const Mat3& m, const Rotation& r);

// ---------------------------------------------------------------------------------------------
// Reading answers (check.cpp)

/// A student's answer read into its words: keyword, sequence, numbers and unit.
using ParsedAnswer = RotationWords;
using Unit = AngleUnit;

/// Throws AnswerError naming the token that cannot be read.
ParsedAnswer readAnswer(std::string_view raw);
void requireCount(const ParsedAnswer& a, std::size_t count, const std::string& what);
void requireKeyword(const ParsedAnswer& a, std::initializer_list<const char*> allowed, const std::string& what);

// ---------------------------------------------------------------------------------------------
// Comparing answers and diagnosing them (check.cpp)

double rotationDistanceDeg(const Rotation& a, const Rotation& b);
/// Largest component difference relative to max(1, |expected|).
double componentError(const std::vector<double>& answer, const std::vector<double>& expected);
std::vector<double> negated(std::vector<double> v);
double quaternionErrorUpToSign(const std::vector<double>& answer, const std::vector<double>& expected);
/// The student's numbers in (x, y, z, w) read back as (w, x, y, z).
std::vector<double> scalarLastReadBack(const std::vector<double>& v);
/// Intrinsic ABC <-> extrinsic abc.
EulerSequence otherKind(const EulerSequence& s);
/// "12.3°" (four decimals below 0.1°).
std::string degText(double d);
/// Why a matrix is not a rotation: "RᵀR − I has norm 0.21, det 1.1" (or its largest entry when
/// those overflow).
std::string notRotationFacts(const Mat3& m);

/// A diagnosis candidate: the mistake, its explanation, and whether the answer matches it.
struct Candidate {
  Mistake mistake;
  std::string explanation;
  std::function<bool()> matches;
};
std::optional<Diagnosis> firstMatch(const std::vector<Candidate>& candidates);
/// "every magnitude is right but some signs are not": answer and key must outlive the candidate.
Candidate signMagnitudes(const std::vector<double>& answer, const std::vector<double>& key, double tol, std::string what);
/// Points from correctness; a non-finite error is dropped (never printed as NaN).
void finish(Verdict& v, const Exercise& e);
/// A verdict "correct" with the exercise's points.
Verdict correctVerdict(const Exercise& e);

// ---------------------------------------------------------------------------------------------
// Rotation answers (rotation_kinds.cpp): kinds 8, 9 and 13

struct StudentRotation {
  std::optional<Rotation> rotation;      // when it is (close to) a rotation
  std::optional<Quaternion> quaternion;  // when given as a quaternion (raw, not normalized)
  std::optional<std::vector<double>> matrix_rows;
  std::string problem;                   // why it is not a rotation
};
/// Any text form, or 4 (quaternion) / 9 (matrix) plain numbers; a rounded quaternion or matrix
/// is taken within 0.01 of a rotation. Throws AnswerError.
StudentRotation readRotation(const ParsedAnswer& a);
/// The student's rotation, and whether it answers the exercise: `acceptable` says so for a
/// rotation; a quaternion or matrix also passes component by component against the key.
struct RotationAnswer {
  StudentRotation student;
  bool correct = false;
};
RotationAnswer readRotationAnswer(const Exercise& e, const Key& key, const ParsedAnswer& a,
                                  const std::function<bool(const Rotation&)>& acceptable);
/// "you wrote (x, y, z, w)": the quaternion read scalar last is acceptable.
void addScalarLast(std::vector<Candidate>& c, const StudentRotation& s, const std::function<bool(const Rotation&)>& acceptable);
/// "axis-angle 1,0,-1 90" from integer components and degrees.
std::string axisAngleText(const Vec3& axis, double angle_deg);
/// "80° about (1, 1, 1)" for an axis-angle text, else the text in quotes.
std::string rotationTextForPeople(const WrittenRotation& w);

// ---------------------------------------------------------------------------------------------
// Worked solutions (solution.cpp)

void addMatrix(SolutionStep& step, const std::string& name, const Mat3& m, int decimals = 4);
/// The three rotations of an Euler sequence one after the other, with their matrices, and the
/// orientations after each as the solution's stages.
void threeRotations(Solution& sol, SolutionStep& step, const EulerSequence& seq, const EulerAnglesRad& a, bool radians,
                    const char* const names[3]);

// ---------------------------------------------------------------------------------------------
// The operations of each kind. validateParameters throws InputError (via fail); stateParameters
// fills text, answer_format and matrix; workSolution fills steps, stages and answer.

#define ROTLAB_EXERCISE_KIND_OPERATIONS(P)                                                            \
  void validateParameters(const Exercise& e, const P& p);                                             \
  void generateParameters(Dice& dice, P& p);                                                          \
  Key solveParameters(const Exercise& e, const P& p);                                                 \
  void stateParameters(Statement& s, const Exercise& e, const P& p);                                  \
  Verdict checkAnswer(const Exercise& e, const P& p, const Key& key, const ParsedAnswer& a);          \
  void workSolution(Solution& sol, const Exercise& e, const P& p, const Key& key);

ROTLAB_EXERCISE_KIND_OPERATIONS(AxisAngleToEuler)
ROTLAB_EXERCISE_KIND_OPERATIONS(EulerToMatrix)
ROTLAB_EXERCISE_KIND_OPERATIONS(MatrixToHeadPitchRoll)
ROTLAB_EXERCISE_KIND_OPERATIONS(BasicRotation)
ROTLAB_EXERCISE_KIND_OPERATIONS(AxisAngleToQuaternion)
ROTLAB_EXERCISE_KIND_OPERATIONS(QuaternionAlgebra)
ROTLAB_EXERCISE_KIND_OPERATIONS(RotateVector)
ROTLAB_EXERCISE_KIND_OPERATIONS(Compose)
ROTLAB_EXERCISE_KIND_OPERATIONS(VectorOntoVector)
ROTLAB_EXERCISE_KIND_OPERATIONS(Slerp)
ROTLAB_EXERCISE_KIND_OPERATIONS(IsRotation)
ROTLAB_EXERCISE_KIND_OPERATIONS(CompleteBasis)
ROTLAB_EXERCISE_KIND_OPERATIONS(OrientToAnswer)

/// Orient-to-answer's key with its turns in the other order (the nose's two turns, or an Euler
/// target read about the other kind of axes); none when the target has no order.
std::optional<Rotation> orientSwappedOrder(const OrientToAnswer& p);

#undef ROTLAB_EXERCISE_KIND_OPERATIONS

}  // namespace rotlab::exercise::detail
