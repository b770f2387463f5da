#pragma once
// The exercise engine (issue 4): the twelve kinds of exercise the lecture asks about, each with
// a generator (seeded, reproducible) and a solver. Standard C++ on rotlab::core only.
//
// An Exercise holds the parameters of one question exactly (radians inside, like the rest of
// the library); what a person sees and types is in degrees unless the exercise says
// `radians`. The answer key is always derived by solve(), never typed in.

#include <rotlab/euler.hpp>
#include <rotlab/quaternion.hpp>
#include <rotlab/rotation.hpp>
#include <rotlab/types.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rotlab::exercise {

/// The twelve kinds of issue 4, numbered 1..12 in that order.
enum class Kind {
  AxisAngleToEuler = 1,   // Euler angles (any of the 24 sequences) of an axis-angle rotation
  EulerToMatrix,          // the matrix of given Euler angles
  MatrixToHeadPitchRoll,  // camera head/pitch/roll of a matrix by eq. (8)-(10), also at gimbal lock
  BasicRotation,          // R_x, R_y or R_z of an angle, eq. (3)-(5)
  AxisAngleToQuaternion,  // eq. (34)
  QuaternionAlgebra,      // Hamilton product, conjugate, norm, inverse, eq. (23)-(31)
  RotateVector,           // x' from q x q*, eq. (35)-(37)
  Compose,                // "first A, then B" = B A, eq. (38)
  VectorOntoVector,       // a rotation taking one direction onto another
  Slerp,                  // slerp between two orientations at t, eq. (40)
  IsRotation,             // O(3) vs SO(3), eq. (1)-(2)
  CompleteBasis,          // complete an axis to an orthonormal basis, eq. (13)-(15)
};
inline constexpr int kKindCount = 12;

const std::vector<Kind>& allKinds();
/// Stable file/CLI name, e.g. "axis-angle-to-euler".
std::string kindName(Kind kind);
/// A title for people, e.g. "Axis-angle to Euler angles".
std::string kindTitle(Kind kind);
/// Accepts the name (case-insensitive) or the number 1..12; throws InputError listing the names.
Kind parseKind(std::string_view text);
/// "axis-angle-to-euler, euler-to-matrix, ..." for messages and --help.
std::string kindNameList();

enum class QuaternionOperation { Product, Conjugate, Norm, Inverse };
std::string operationName(QuaternionOperation op);  // "product", "conjugate", "norm", "inverse"
QuaternionOperation parseOperation(std::string_view text);

/// How close an answer must be. angle_deg applies to answers compared as rotations (angular
/// distance, eq.-free: the angle of the rotation between the answer and the key) and to the
/// direction of vectors; component to numbers compared one by one (matrix entries, quaternion
/// and vector components), relative to max(1, |key value|).
struct Tolerances {
  double angle_deg = 0.1;
  double component = 0.002;
};

/// One exercise. Only the parameters of its kind are used; the others keep their defaults.
struct Exercise {
  std::string id;    // unique within a file: the CSV refers to it
  std::string title; // optional, for people (the sheet shows it instead of the kind's title)
  Kind kind = Kind::AxisAngleToEuler;
  double points = 1.0;
  Tolerances tolerance;
  /// Angles given and expected in radians instead of degrees (kinds 1-5).
  bool radians = false;

  // Kinds 1, 4, 5: rotation by angle_rad about `axis` (as written: not necessarily unit,
  // which matters for the "axis not normalized" diagnosis). Kind 4 uses basic_axis instead.
  Vec3 axis{0.0, 0.0, 1.0};
  double angle_rad = 0.0;
  Axis basic_axis = Axis::X;
  // Kinds 1, 2: the Euler sequence (SciPy name); kind 2: its angles.
  EulerSequence sequence = EulerSequence::parse("ZXZ");
  EulerAnglesRad angles_rad{0.0, 0.0, 0.0};
  // Kinds 3, 11: the matrix shown to the student (kind 3: a rotation).
  Mat3 matrix{1.0};
  // Kind 6: q (and p for the product); kind 7: q (unit) and `vector`; kind 10: q from, p to.
  Quaternion q = Quaternion::identity();
  Quaternion p = Quaternion::identity();
  QuaternionOperation operation = QuaternionOperation::Product;
  // Kind 7: the vector rotated; kind 9: from `vector` onto `vector_to`; kind 12: r = `vector`.
  Vec3 vector{1.0, 0.0, 0.0};
  Vec3 vector_to{0.0, 1.0, 0.0};
  // Kind 8: first `first`, then `second`, as the rotation text form (rotlab::parseRotation).
  std::string first_text = "identity";
  std::string second_text = "identity";
  // Kind 10: the parameter t in [0, 1] and whether the shorter arc is asked for.
  double t = 0.5;
  bool shortest = true;
};

/// Throws InputError naming the exercise and the parameter when it cannot be posed: a zero
/// axis, a matrix that is not a rotation for kind 3, a zero quaternion to invert, ...
void validate(const Exercise& exercise);

// ---------------------------------------------------------------------------------------------
// The answer key

/// What kind of value an answer is.
enum class AnswerShape {
  Angles,          // three angles (kinds 1, 3), degrees unless the exercise says radians
  Matrix,          // nine entries row-major (kinds 2, 4)
  Quaternion,      // w, x, y, z (kinds 5, 6 except norm, 10)
  Scalar,          // one number (kind 6: norm)
  Vector,          // three numbers (kind 7)
  Rotation,        // any text form of a rotation, or 4 (quaternion) / 9 (matrix) plain numbers (8, 9)
  Classification,  // "rotation", "reflection" or "not-orthogonal" (kind 11)
  Basis,           // s then t, six numbers (kind 12)
};

/// Kind 11's three answers.
enum class MatrixClass { Rotation, Reflection, NotOrthogonal };
std::string matrixClassName(MatrixClass c);  // "rotation", "reflection", "not-orthogonal"

struct Key {
  AnswerShape shape = AnswerShape::Angles;
  /// The values as a person reads them: angles in degrees (radians if the exercise says so),
  /// matrices row-major, quaternions w first, basis s then t. Empty for Classification.
  std::vector<double> values;
  /// Kinds 1 and 3: the other branch of the Euler angles (none at gimbal lock).
  std::optional<std::vector<double>> alternative;
  bool gimbal_lock = false;
  std::string gimbal_note;  // e.g. "gimbal lock: only h + r = 42 deg is determined"
  /// The rotation the answer stands for (kinds 1-5, 8, 9, 10); kind 9: the minimal one.
  std::optional<Rotation> rotation;
  MatrixClass matrix_class = MatrixClass::Rotation;  // kind 11
  /// The key in a form check() accepts, e.g. "euler ZXZ 70.8509,63.3077,-19.1491".
  std::string text;
  /// The Euler sequence the angles are in (kinds 1, 3).
  std::optional<EulerSequence> sequence;
};

/// Solves an exercise (validates it first). Deterministic.
Key solve(const Exercise& exercise);

// ---------------------------------------------------------------------------------------------
// Generators

/// A new exercise of the kind, reproducible from the seed on every platform (RandomRotations'
/// own engine): "nice" numbers a student can work with (integer degrees, small integer axes),
/// and for kind 3 one case in three at and one in three near gimbal lock.
Exercise generate(Kind kind, std::uint64_t seed, std::string id = "");

/// `count` exercises cycling through `kinds` (all twelve if empty), ids "1", "2", ...
std::vector<Exercise> generateSheet(const std::vector<Kind>& kinds, int count, std::uint64_t seed);

// ---------------------------------------------------------------------------------------------
// Statements

/// The question as a person reads it, with Unicode for formulas (°, φ, ×, √, ᵀ, *): the same
/// text serves the terminal, Markdown and HTML. A matrix to show is kept apart (rows of
/// formatted entries) so each output can lay it out.
struct Statement {
  std::string title;                               // e.g. "Axis-angle to Euler angles"
  std::string text;                                // the question
  std::vector<std::vector<std::string>> matrix;    // kinds 3, 11: rows of entries; else empty
  std::string answer_format;                       // e.g. "three angles in degrees: α, β, γ"
};
Statement statement(const Exercise& exercise);

/// The lecture's exercise: "Find the Euler angles for a rotation of 80 deg about (1,1,1)/sqrt(3)",
/// in the given sequence (the lecture leaves it open; z-x-z is its first classic one).
Exercise lectureEulerExercise(const EulerSequence& sequence = EulerSequence::parse("ZXZ"));

}  // namespace rotlab::exercise
