#pragma once
// Checking a student's answer: tolerance-aware, accepting every correct form, and explaining a
// wrong answer by the typical mistake that produces it (with the lecture's equation).
//
// What counts as correct (never mark a correct answer wrong):
//  - Euler/head-pitch-roll angles are compared as rotations (the angle of the rotation between
//    the answer and the key), so both branches, angles wrapped by 360 deg and every split of a
//    gimbal-locked pair pass;
//  - quaternions of rotations pass as q or -q; quaternion algebra (kind 6) is exact algebra,
//    where -q is a different quaternion;
//  - angles may be written with "rad" (or "deg", "°") to say their unit, whatever the exercise uses;
//  - kind 8 and 9 accept any text form of the rotation; kind 9 accepts any rotation taking the
//    first direction onto the second (not only the minimal one); kind 12 accepts any
//    right-handed orthonormal completion (r, s, t), not only the one of eq. (13).
// A diagnosis is only looked for once the answer is wrong, so a right answer never gets one.

#include <rotlab/exercise/exercise.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rotlab::exercise {

/// The typical mistakes the checker recognises.
enum class Mistake {
  IntrinsicExtrinsicSwapped,  // = the rotations multiplied in reversed order
  AnglesInWrongOrder,
  UnitMixup,                  // radians read as degrees or the other way round
  TransposedMatrix,           // the inverse rotation
  HalfAngleForgotten,
  ScalarLast,                 // (x, y, z, w) instead of (w, x, y, z)
  SignOrHandedness,
  OtherArcsinBranch,
  CompositionOrder,
  AxisNotNormalized,
  WrongSequence,              // a correct rotation, but in another Euler sequence than asked
  SquareRootForgotten,        // n(q)^2 instead of n(q)
  NormDivisionForgotten,      // q* instead of q* / n(q)^2
  InterpolationDirection,     // slerp from the end instead of the start
  LongArc,                    // the longer of the two great arcs
  NlerpInsteadOfSlerp,
  ReflectionTakenForRotation, // det = -1
  NotOrthogonal,              // R^T R != I taken for a rotation
  RotationRejected,           // a rotation called "not a rotation"
  WrongAxis,                  // the right angle about another axis
};
inline constexpr int kMistakeCount = 20;
const std::vector<Mistake>& allMistakes();

struct MistakeInfo {
  const char* id;        // stable name for files, e.g. "intrinsic-extrinsic-swapped"
  const char* title;     // e.g. "intrinsic and extrinsic swapped"
  const char* equation;  // the lecture's equation(s), e.g. "eq. (3)-(5)"
};
const MistakeInfo& info(Mistake mistake);
/// Accepts the id; throws InputError otherwise.
Mistake parseMistake(std::string_view id);

struct Diagnosis {
  Mistake mistake;
  std::string explanation;  // one line, specific to the exercise
  std::string equation;     // as in info(mistake).equation
};

struct Verdict {
  bool correct = false;
  double points = 0.0;  // exercise.points when correct, else 0
  /// Remarks on a correct answer: "the other Euler branch", "gimbal lock: any split with ...".
  std::vector<std::string> notes;
  std::optional<Diagnosis> diagnosis;  // wrong answers only, when a mistake explains them
  /// How far off (wrong answers): angular distance in degrees for rotations, the largest
  /// component difference for numbers. Always finite.
  std::optional<double> error;
  std::string error_text;  // e.g. "off by 23.4° (angle of the rotation between answer and key)"
  std::string hint;        // what to do (wrong answers without a diagnosis, and with one)
};

/// Bad input in an answer (unreadable numbers, the wrong count, an unknown word). A subclass of
/// InputError: the CLI's check exits 2 for it; grading counts the answer wrong and says why.
class AnswerError : public InputError {
 public:
  using InputError::InputError;
};

/// Checks `answer` (the text a student typed) against the key of `exercise`. Pass the key of
/// solve(exercise) when checking many answers to one exercise (grading) to solve only once.
Verdict check(const Exercise& exercise, const Key& key, std::string_view answer);
Verdict check(const Exercise& exercise, std::string_view answer);

/// One line: "correct", "correct (the other branch ...)" or "wrong: <diagnosis title> ...".
std::string verdictLine(const Verdict& verdict);

}  // namespace rotlab::exercise
