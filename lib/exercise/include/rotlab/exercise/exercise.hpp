#pragma once
// The exercise engine: the thirteen kinds of exercise the lecture asks about, each with a
// generator (seeded, reproducible), a solver, a statement and a checker. Standard C++ on
// rotlab::core only.
//
// An Exercise holds the parameters of one question exactly (radians inside, like the rest of
// the library); what a person sees and types is in degrees unless the exercise says
// `radians`. The answer key is always derived by solve(), never typed in.

#include <rotlab/euler.hpp>
#include <rotlab/matrix.hpp>
#include <rotlab/quaternion.hpp>
#include <rotlab/rotation.hpp>
#include <rotlab/text_form.hpp>
#include <rotlab/types.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace rotlab::exercise {

/// The thirteen kinds, numbered 1..13 in this order (files and the CLI accept the numbers).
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
  OrientToAnswer,         // turn the aircraft to an orientation (GUI: by dragging it)
};
inline constexpr int kKindCount = 13;

const std::vector<Kind>& allKinds();
/// Stable file/CLI name, e.g. "axis-angle-to-euler".
std::string kindName(Kind kind);
/// A title for people, e.g. "Axis-angle to Euler angles".
std::string kindTitle(Kind kind);
/// Accepts the name (case-insensitive) or the number 1..13; throws InputError listing the names.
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

// ---------------------------------------------------------------------------------------------
// The parameters of each kind: one small struct per kind, each naming its Kind.

/// Euler angles (`sequence`, a SciPy name) of the rotation by angle_rad about `axis`. The axis
/// is kept as written (not necessarily unit), which matters for the "axis not normalized" diagnosis.
struct AxisAngleToEuler {
  static constexpr Kind kind = Kind::AxisAngleToEuler;
  Vec3 axis{0.0, 0.0, 1.0};
  double angle_rad = 0.0;
  EulerSequence sequence = EulerSequence::parse("ZXZ");
};
/// The matrix of the Euler angles `angles_rad` in `sequence`.
struct EulerToMatrix {
  static constexpr Kind kind = Kind::EulerToMatrix;
  EulerSequence sequence = EulerSequence::parse("ZXZ");
  EulerAnglesRad angles_rad{0.0, 0.0, 0.0};
};
/// Head, pitch and roll of the rotation matrix shown to the student.
struct MatrixToHeadPitchRoll {
  static constexpr Kind kind = Kind::MatrixToHeadPitchRoll;
  Mat3 matrix{1.0};
};
/// R_x, R_y or R_z of angle_rad.
struct BasicRotation {
  static constexpr Kind kind = Kind::BasicRotation;
  Axis axis = Axis::X;
  double angle_rad = 0.0;
};
/// The unit quaternion of the rotation by angle_rad about `axis` (as written, see AxisAngleToEuler).
struct AxisAngleToQuaternion {
  static constexpr Kind kind = Kind::AxisAngleToQuaternion;
  Vec3 axis{0.0, 0.0, 1.0};
  double angle_rad = 0.0;
};
/// `operation` on q (the product: q p).
struct QuaternionAlgebra {
  static constexpr Kind kind = Kind::QuaternionAlgebra;
  QuaternionOperation operation = QuaternionOperation::Product;
  Quaternion q = Quaternion::identity();
  Quaternion p = Quaternion::identity();
};
/// x' = q x q* for the unit quaternion q.
struct RotateVector {
  static constexpr Kind kind = Kind::RotateVector;
  Quaternion q = Quaternion::identity();
  Vec3 vector{1.0, 0.0, 0.0};
};
/// A rotation as a teacher wrote it in the text form (rotlab::parseRotation): parsed once, and
/// the text kept, so that files and sheets show it as written.
struct WrittenRotation {
  std::string text = "identity";
  ParsedRotation parsed{};  // the identity
  /// Throws InputError (the parser's message) when `text` is not a rotation.
  static WrittenRotation parse(std::string_view text);
  const Rotation& rotation() const { return parsed.rotation; }
};
/// First `first`, then `then`: the rotation then * first (eq. (38)).
struct Compose {
  static constexpr Kind kind = Kind::Compose;
  WrittenRotation first;
  WrittenRotation then;
};
/// A rotation taking the direction `from` onto the direction `to`.
struct VectorOntoVector {
  static constexpr Kind kind = Kind::VectorOntoVector;
  Vec3 from{1.0, 0.0, 0.0};
  Vec3 to{0.0, 1.0, 0.0};
};
/// Slerp from `from` (t = 0) to `to` (t = 1) at t in [0, 1], along the shorter arc if asked.
struct Slerp {
  static constexpr Kind kind = Kind::Slerp;
  Quaternion from = Quaternion::identity();
  Quaternion to = Quaternion::identity();
  double t = 0.5;
  bool shortest = true;
};
/// Rotation, reflection or neither, of the matrix shown.
struct IsRotation {
  static constexpr Kind kind = Kind::IsRotation;
  Mat3 matrix{1.0};
};
/// Complete the direction `axis` (r) to an orthonormal basis (r, s, t).
struct CompleteBasis {
  static constexpr Kind kind = Kind::CompleteBasis;
  Vec3 axis{1.0, 0.0, 0.0};
};

/// Turn the aircraft (nose +x, fin +z) to an orientation: `target` (a rotation as written), or,
/// when `nose` is set, the orientation whose nose points along `nose` with the fin up (in the
/// vertical plane through the nose, on the side of +z: heading, then elevation, no bank). The
/// answer is the orientation reached; it is scored by its angle to the key (eq.-free: the angle
/// of the rotation between them), within the exercise's angle tolerance.
struct OrientToAnswer {
  static constexpr Kind kind = Kind::OrientToAnswer;
  WrittenRotation target;
  std::optional<Vec3> nose;
};
/// The angle tolerance of an orient-to-answer exercise when none is given: a hand on a mouse.
inline constexpr double kOrientToleranceDeg = 5.0;

/// The parameters of one exercise; the alternative's index is its Kind's number minus one.
using Parameters = std::variant<AxisAngleToEuler, EulerToMatrix, MatrixToHeadPitchRoll, BasicRotation,
                                AxisAngleToQuaternion, QuaternionAlgebra, RotateVector, Compose, VectorOntoVector,
                                Slerp, IsRotation, CompleteBasis, OrientToAnswer>;
static_assert(std::variant_size_v<Parameters> == kKindCount);

/// Default parameters of a kind (what a generator or a file reader fills in).
Parameters parametersOf(Kind kind);

/// One exercise: what every kind has, and the parameters of its kind.
struct Exercise {
  std::string id;    // unique within a file (per student in a personal key): the CSV refers to it
  std::string title; // optional, for people (the sheet shows it instead of the kind's title)
  double points = 1.0;
  Tolerances tolerance;
  /// Angles given and expected in radians instead of degrees (kinds 1-5).
  bool radians = false;
  Parameters parameters;
  /// Personal sheets: the id of the student this variant belongs to; empty for a whole class.
  std::string student;

  Kind kind() const { return static_cast<Kind>(parameters.index() + 1); }
  /// The parameters as kind P; throws std::bad_variant_access for another kind. On a
  /// temporary (generate(...).as<P>()) a copy, so that no reference outlives the exercise.
  template <class P>
  const P& as() const& { return std::get<P>(parameters); }
  template <class P>
  P& as() & { return std::get<P>(parameters); }
  template <class P>
  P as() && { return std::get<P>(std::move(parameters)); }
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
  Rotation,        // any text form of a rotation, or 4 (quaternion) / 9 (matrix) plain numbers (8, 9, 13)
  Classification,  // "rotation", "reflection" or "not-orthogonal" (kind 11)
  Basis,           // s then t, six numbers (kind 12)
};

struct Key {
  AnswerShape shape = AnswerShape::Angles;
  /// The values as a person reads them: angles in degrees (radians if the exercise says so),
  /// matrices row-major, quaternions w first, basis s then t. Empty for Classification.
  std::vector<double> values;
  /// Kinds 1 and 3: the other branch of the Euler angles (none at gimbal lock).
  std::optional<std::vector<double>> alternative;
  bool gimbal_lock = false;
  std::string gimbal_note;  // e.g. "gimbal lock: only h + r = 42 deg is determined"
  /// The rotation the answer stands for (kinds 1-5, 8, 9, 10, 13); kind 9: the minimal one.
  std::optional<Rotation> rotation;
  MatrixClass matrix_class = MatrixClass::Rotation;  // kind 11 (rotlab::classifyMatrix)
  /// The key in a form check() accepts, e.g. "euler ZXZ 70.8509,63.3077,-19.1491".
  std::string text;
  /// The Euler sequence the angles are in (kinds 1, 3).
  std::optional<EulerSequence> sequence;
};

/// Solves an exercise (validates it first). Deterministic.
Key solve(const Exercise& exercise);

// ---------------------------------------------------------------------------------------------
// Generators

/// A new exercise of the kind, reproducible from the seed on every platform: "nice" numbers a
/// student can work with (integer degrees, small integer axes), and for kind 3 one case in three
/// at and one in three near gimbal lock.
///
/// The draws, exactly (so that any implementation can reproduce them): the engine is
/// RandomRotations(seed * 0x9E3779B97F4A7C15 + kind number) (mod 2^64); an integer in [lo, hi] is
/// min(hi, lo + floor(u (hi - lo + 1))) with u = nextUniform(); a multiple of `step` in [lo, hi]
/// is step times an integer in [lo / step, hi / step]; an integer vector in [-n, n]^3 draws z,
/// then y, then x, again until it is not zero. Each kind draws its parameters in the order its
/// generator lists them (e.g. kind 4: the axis x, y, z as an integer in [0, 2], then the angle as
/// a non-zero multiple of 5 degrees in [-175, 180]; kind 5: the axis in [-2, 2]^3, then the angle
/// as an integer in [10, 350] degrees).
Exercise generate(Kind kind, std::uint64_t seed, std::string id = "");

/// The most exercises one sheet holds (generateSheet, personal sheets).
inline constexpr int kMaxSheetExercises = 1000;

/// `count` exercises cycling through `kinds` (all thirteen if empty), ids "1", "2", ...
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
