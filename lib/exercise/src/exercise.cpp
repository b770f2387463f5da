// Kinds, validation, solvers, generators and statements of the twelve exercise kinds.
#include "format.hpp"

#include <rotlab/align.hpp>
#include <rotlab/angle.hpp>
#include <rotlab/axis_angle.hpp>
#include <rotlab/exercise/exercise.hpp>
#include <rotlab/interpolation.hpp>
#include <rotlab/matrix.hpp>
#include <rotlab/presets.hpp>
#include <rotlab/random.hpp>
#include <rotlab/text_form.hpp>

#include <algorithm>
#include <utility>
#include <cmath>

namespace rotlab::exercise {

using namespace detail;

namespace {

struct KindSpec {
  Kind kind;
  const char* name;
  const char* title;
};
constexpr KindSpec kKinds[] = {
    {Kind::AxisAngleToEuler, "axis-angle-to-euler", "Axis-angle to Euler angles"},
    {Kind::EulerToMatrix, "euler-to-matrix", "Euler angles to rotation matrix"},
    {Kind::MatrixToHeadPitchRoll, "matrix-to-head-pitch-roll", "Matrix to head, pitch and roll"},
    {Kind::BasicRotation, "basic-rotation", "Basic rotation matrix"},
    {Kind::AxisAngleToQuaternion, "axis-angle-to-quaternion", "Axis-angle to unit quaternion"},
    {Kind::QuaternionAlgebra, "quaternion-algebra", "Quaternion algebra"},
    {Kind::RotateVector, "rotate-vector", "Rotating a vector with q x q*"},
    {Kind::Compose, "compose", "Composing two rotations"},
    {Kind::VectorOntoVector, "vector-onto-vector", "Rotating one vector onto another"},
    {Kind::Slerp, "slerp", "Spherical linear interpolation"},
    {Kind::IsRotation, "is-rotation", "Is this matrix a rotation?"},
    {Kind::CompleteBasis, "complete-basis", "Completing an axis to an orthonormal basis"},
};

const KindSpec& spec(Kind kind) { return kKinds[static_cast<int>(kind) - 1]; }

// Below this orthogonality error (||M^T M - I||_F) and |det -+ 1| a matrix shown with four
// decimals still counts as orthogonal (rounding to 1e-4 gives errors of about 1e-4).
constexpr double kClassificationTolerance = 0.01;

[[noreturn]] void fail(const Exercise& e, const std::string& what) {
  throw InputError("exercise '" + e.id + "' (" + kindName(e.kind) + "): " + what);
}

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool zero(const Vec3& v) { return v.x == 0.0 && v.y == 0.0 && v.z == 0.0; }

void requireDirection(const Exercise& e, const Vec3& v, const char* name) {
  if (!finite(v)) fail(e, std::string(name) + " has a non-finite component; expected three finite numbers");
  if (zero(v)) fail(e, std::string(name) + " is the zero vector; expected a non-zero direction");
}

void requireQuaternion(const Exercise& e, const Quaternion& q, const char* name) {
  if (!q.isFinite()) fail(e, std::string(name) + " has a non-finite component");
  if (q.squaredNorm() == 0.0) fail(e, std::string(name) + " is the zero quaternion; expected a non-zero quaternion");
}

MatrixClass classify(const Mat3& m) {
  if (orthogonalityError(m) > kClassificationTolerance) return MatrixClass::NotOrthogonal;
  return determinant(m) > 0.0 ? MatrixClass::Rotation : MatrixClass::Reflection;
}

std::vector<double> shownAngles(const EulerAnglesRad& a, bool radians) {
  return {shown(a[0], radians), shown(a[1], radians), shown(a[2], radians)};
}

std::vector<double> rowsOf(const Mat3& m) {
  const auto r = matrixRows(m);
  return {r.begin(), r.end()};
}

std::vector<double> wxyz(const Quaternion& q) { return {q.w, q.x, q.y, q.z}; }

std::string quatKeyText(const Quaternion& q) {
  return "quat " + join(wxyz(q), 6, ",");
}

void fillEuler(Key& key, const EulerSolution& sol, bool radians, const char* first, const char* third) {
  key.shape = AnswerShape::Angles;
  key.sequence = sol.sequence;
  key.values = shownAngles(sol.angles_rad, radians);
  if (sol.alternative_rad) key.alternative = shownAngles(*sol.alternative_rad, radians);
  key.gimbal_lock = sol.gimbal_lock;
  if (sol.gimbal_lock) {
    const std::string sign = sol.free_combination_sign > 0 ? " + " : " − ";
    key.gimbal_note = std::string("gimbal lock: only ") + first + sign + third + " = " +
                      angle(sol.angles_rad[0], radians) + " is determined; every split of it is correct (" +
                      third + " = 0 shown)";
  }
  key.text = "euler " + sol.sequence.name() + " " + join(key.values, 6, ",") + (radians ? " rad" : "");
}

void setMatrix(Key& key, const Mat3& m, const Rotation& r) {
  key.shape = AnswerShape::Matrix;
  key.values = rowsOf(m);
  key.rotation = r;
  key.text = "matrix " + join(key.values, 6, ",");
}

void setQuaternion(Key& key, const Quaternion& q, AnswerShape shape) {
  key.shape = shape;
  key.values = wxyz(q);
  key.rotation = Rotation::fromQuaternion(q);  // a rotation: q and -q alike
  key.text = quatKeyText(q);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Kinds

const std::vector<Kind>& allKinds() {
  static const std::vector<Kind> kinds = [] {
    std::vector<Kind> v;
    for (const auto& s : kKinds) v.push_back(s.kind);
    return v;
  }();
  return kinds;
}

std::string kindName(Kind kind) { return spec(kind).name; }
std::string kindTitle(Kind kind) { return spec(kind).title; }

std::string kindNameList() {
  std::string s;
  for (const auto& k : kKinds) {
    if (!s.empty()) s += ", ";
    s += k.name;
  }
  return s;
}

Kind parseKind(std::string_view text) {
  const std::string t = lower(std::string(text));
  for (const auto& k : kKinds)
    if (t == k.name) return k.kind;
  if (!t.empty() && t.size() <= 2 && std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    const int n = std::stoi(t);
    if (n >= 1 && n <= kKindCount) return static_cast<Kind>(n);
  }
  throw InputError("unknown exercise kind '" + std::string(text) + "'; expected a number 1-12 or one of: " +
                   kindNameList());
}

std::string operationName(QuaternionOperation op) {
  switch (op) {
    case QuaternionOperation::Product: return "product";
    case QuaternionOperation::Conjugate: return "conjugate";
    case QuaternionOperation::Norm: return "norm";
    case QuaternionOperation::Inverse: return "inverse";
  }
  return "product";
}

QuaternionOperation parseOperation(std::string_view text) {
  for (auto op : {QuaternionOperation::Product, QuaternionOperation::Conjugate, QuaternionOperation::Norm,
                  QuaternionOperation::Inverse})
    if (lower(std::string(text)) == operationName(op)) return op;
  throw InputError("unknown quaternion operation '" + std::string(text) +
                   "'; expected product, conjugate, norm or inverse");
}

std::string matrixClassName(MatrixClass c) {
  switch (c) {
    case MatrixClass::Rotation: return "rotation";
    case MatrixClass::Reflection: return "reflection";
    case MatrixClass::NotOrthogonal: return "not-orthogonal";
  }
  return "rotation";
}

// ---------------------------------------------------------------------------------------------
// Validation and solvers

void validate(const Exercise& e) {
  if (e.id.empty()) fail(e, "the id is empty");
  if (!std::isfinite(e.points) || e.points < 0) fail(e, "points must be a finite number >= 0");
  if (!std::isfinite(e.tolerance.angle_deg) || e.tolerance.angle_deg <= 0 || e.tolerance.angle_deg > 90)
    fail(e, "tolerance_deg must be in (0, 90]");
  if (!std::isfinite(e.tolerance.component) || e.tolerance.component <= 0 || e.tolerance.component > 0.5)
    fail(e, "tolerance must be in (0, 0.5]");
  switch (e.kind) {
    case Kind::AxisAngleToEuler:
    case Kind::AxisAngleToQuaternion:
      requireDirection(e, e.axis, "axis");
      [[fallthrough]];
    case Kind::BasicRotation:
      if (!std::isfinite(e.angle_rad)) fail(e, "the angle is not a finite number");
      break;
    case Kind::EulerToMatrix:
      for (double a : e.angles_rad)
        if (!std::isfinite(a)) fail(e, "an Euler angle is not a finite number");
      break;
    case Kind::MatrixToHeadPitchRoll:
      if (!isRotation(e.matrix, 1e-3))
        fail(e, "the matrix is not a rotation (orthogonality error " + num(orthogonalityError(e.matrix), 6) +
                    ", det " + num(determinant(e.matrix), 6) + "); head/pitch/roll need a rotation matrix");
      break;
    case Kind::QuaternionAlgebra:
      if (!e.q.isFinite() || !e.p.isFinite()) fail(e, "q or p has a non-finite component");
      // The solution shows n(q)^2 and the product: components near 1e308 leave the double range.
      if (!std::isfinite(e.q.squaredNorm()) || !std::isfinite(e.p.squaredNorm()) ||
          (e.operation == QuaternionOperation::Product && !(e.q * e.p).isFinite()))
        fail(e, "q or p is too large: n(q)^2 or the product q p exceeds the double range; expected components below 1e150");
      if (e.operation == QuaternionOperation::Inverse && e.q.squaredNorm() == 0.0)
        fail(e, e.q == Quaternion::fromWxyz(0.0, 0.0, 0.0, 0.0)
                    ? "the zero quaternion has no inverse (eq. 31 divides by n(q)^2)"
                    : "q is too small: n(q)^2 underflows to 0, so eq. 31 cannot divide by it; expected components above 1e-150");
      break;
    case Kind::RotateVector:
      requireQuaternion(e, e.q, "q");
      if (std::abs(e.q.norm() - 1.0) > 1e-3)
        fail(e, "q = " + quat(e.q, 6) + " has norm " + num(e.q.norm(), 6) +
                    "; q x q* rotates only for a unit quaternion (eq. 34-36)");
      if (!finite(e.vector)) fail(e, "the vector has a non-finite component");
      break;
    case Kind::Compose:
      parseRotation(e.first_text);
      parseRotation(e.second_text);
      break;
    case Kind::VectorOntoVector:
      requireDirection(e, e.vector, "from");
      requireDirection(e, e.vector_to, "to");
      break;
    case Kind::Slerp:
      requireQuaternion(e, e.q, "from");
      requireQuaternion(e, e.p, "to");
      if (!std::isfinite(e.t) || e.t < 0.0 || e.t > 1.0) fail(e, "t must be in [0, 1]");
      if (!e.shortest && dot(e.q.normalized(), e.p.normalized()) < -1.0 + 1e-12)
        fail(e, "from and to are q and −q: without the shorter-arc choice there is no unique great circle between them");
      break;
    case Kind::IsRotation:
      for (double v : matrixRows(e.matrix))
        if (!std::isfinite(v)) fail(e, "the matrix has a non-finite entry");
      break;
    case Kind::CompleteBasis:
      requireDirection(e, e.vector, "axis");
      break;
  }
}

Key solve(const Exercise& e) {
  validate(e);
  Key key;
  const bool rad = e.radians;
  switch (e.kind) {
    case Kind::AxisAngleToEuler: {
      const Rotation r = Rotation::fromAxisAngle(e.axis, e.angle_rad);
      key.rotation = r;
      fillEuler(key, r.euler(e.sequence), rad, "α", "γ");
      break;
    }
    case Kind::EulerToMatrix: {
      setMatrix(key, eulerToMatrix(e.sequence, e.angles_rad), Rotation::fromEuler(e.sequence, e.angles_rad));
      break;
    }
    case Kind::MatrixToHeadPitchRoll: {
      const Rotation r = Rotation::fromMatrixOrthonormalized(e.matrix);
      key.rotation = r;
      fillEuler(key, cameraAngles(r.matrix()), rad, "h", "r");
      break;
    }
    case Kind::BasicRotation: {
      setMatrix(key, basicRotation(e.basic_axis, e.angle_rad), Rotation::fromBasic(e.basic_axis, e.angle_rad));
      break;
    }
    case Kind::AxisAngleToQuaternion: {
      // Eq. (34) as written: (cos(φ/2), sin(φ/2) r); for φ > 180° that has w < 0, which is as
      // correct as its negative (both are accepted).
      setQuaternion(key, Quaternion::fromAxisAngle(e.axis, e.angle_rad), AnswerShape::Quaternion);
      break;
    }
    case Kind::QuaternionAlgebra: {
      key.shape = AnswerShape::Quaternion;
      Quaternion result;
      switch (e.operation) {
        case QuaternionOperation::Product: result = e.q * e.p; break;
        case QuaternionOperation::Conjugate: result = e.q.conjugate(); break;
        case QuaternionOperation::Inverse: result = e.q.inverse(); break;
        case QuaternionOperation::Norm:
          key.shape = AnswerShape::Scalar;
          key.values = {e.q.norm()};
          key.text = num(e.q.norm(), 6);
          return key;
      }
      key.values = wxyz(result);  // algebra, not a rotation: no key.rotation
      key.text = quatKeyText(result);
      break;
    }
    case Kind::RotateVector: {
      const Vec3 v = e.q.normalized().rotateBySandwich(e.vector);  // eq. (37) literally
      key.shape = AnswerShape::Vector;
      key.values = {v.x, v.y, v.z};
      key.text = join(key.values, 6, ",");
      break;
    }
    case Kind::Compose: {
      const Rotation a = parseRotation(e.first_text).rotation;
      const Rotation b = parseRotation(e.second_text).rotation;
      setQuaternion(key, (b * a).quaternion(), AnswerShape::Rotation);  // first A, then B = B A (eq. 38)
      break;
    }
    case Kind::VectorOntoVector: {
      setQuaternion(key, Rotation::fromQuaternion(rotationBetween(e.vector, e.vector_to)).quaternion(), AnswerShape::Rotation);
      break;
    }
    case Kind::Slerp: {
      setQuaternion(key, slerp(e.q.normalized(), e.p.normalized(), e.t, e.shortest ? ShortestPath::Yes : ShortestPath::No),
                    AnswerShape::Quaternion);
      break;
    }
    case Kind::IsRotation: {
      key.shape = AnswerShape::Classification;
      key.matrix_class = classify(e.matrix);
      key.text = matrixClassName(key.matrix_class);
      break;
    }
    case Kind::CompleteBasis: {
      const OrthonormalBasis b = completeToBasis(e.vector);
      key.shape = AnswerShape::Basis;
      key.values = {b.s.x, b.s.y, b.s.z, b.t.x, b.t.y, b.t.z};
      key.text = join(key.values, 6, ",");
      break;
    }
  }
  return key;
}

// ---------------------------------------------------------------------------------------------
// Generators

namespace {

class Dice {
 public:
  explicit Dice(std::uint64_t seed) : random_(seed) {}
  /// A uniform integer in [lo, hi].
  int integer(int lo, int hi) {
    const double u = random_.nextUniform();
    return std::min(hi, lo + static_cast<int>(u * (hi - lo + 1)));
  }
  /// A uniform multiple of `step` in [lo, hi] (lo, hi multiples of step), not zero if asked.
  double multiple(int lo, int hi, int step, bool nonzero = false) {
    for (;;) {
      const int v = step * integer(lo / step, hi / step);
      if (!nonzero || v != 0) return v;
    }
  }
  Vec3 integerVector(int range) {
    for (;;) {
      // One draw per statement: the order in which function arguments are evaluated is
      // unspecified (g++ goes right to left, clang left to right), and a seed must give the
      // same exercise with every compiler. This is the order g++ builds always used.
      const double z = integer(-range, range);
      const double y = integer(-range, range);
      const double x = integer(-range, range);
      const Vec3 v(x, y, z);
      if (!zero(v)) return v;
    }
  }
  /// A random axis-angle pair; the angle is drawn first (the g++ order, see integerVector).
  std::pair<Vec3, double> axisAndAngleDeg(int axis_range, int lo, int hi, int step) {
    const double angle_deg = multiple(lo, hi, step);
    return {integerVector(axis_range), angle_deg};
  }
  Quaternion rotation() { return random_.next(); }

 private:
  RandomRotations random_;
};

std::string axisAngleText(const Vec3& axis, double angle_deg) {
  return "axis-angle " + num(axis.x, 0) + "," + num(axis.y, 0) + "," + num(axis.z, 0) + " " + num(angle_deg, 0);
}

Mat3 rounded(const Mat3& m, int decimals) {
  Mat3 out(0.0);
  const double scale = std::pow(10.0, decimals);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) set(out, r, c, std::round(at(m, r, c) * scale) / scale);
  return out;
}

}  // namespace

Exercise generate(Kind kind, std::uint64_t seed, std::string id) {
  // Mix the kind into the seed so that one seed gives unrelated exercises of different kinds.
  Dice dice(seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(kind));
  Exercise e;
  e.kind = kind;
  e.id = id.empty() ? kindName(kind) + "-" + std::to_string(seed) : std::move(id);
  const auto& sequences = EulerSequence::all();
  switch (kind) {
    case Kind::AxisAngleToEuler:
      e.axis = dice.integer(0, 3) == 0 ? Vec3(1, 1, 1) : dice.integerVector(2);
      e.angle_rad = degToRad(dice.integer(10, 170));
      e.sequence = sequences[static_cast<std::size_t>(dice.integer(0, 23))];
      break;
    case Kind::EulerToMatrix: {
      e.sequence = sequences[static_cast<std::size_t>(dice.integer(0, 23))];
      const double middle = e.sequence.isProperEuler() ? dice.multiple(5, 175, 5) : dice.multiple(-85, 85, 5);
      e.angles_rad = {degToRad(dice.multiple(-175, 180, 5)), degToRad(middle), degToRad(dice.multiple(-175, 180, 5))};
      break;
    }
    case Kind::MatrixToHeadPitchRoll: {
      const double h = dice.multiple(-170, 170, 5), r = dice.multiple(-170, 170, 5);
      const int variant = dice.integer(0, 2);
      const double sign = dice.integer(0, 1) ? 1.0 : -1.0;
      // Regular, at gimbal lock (p = ±90°: only h ± r is determined) or near it (p = ±89.9°).
      const double p = variant == 0 ? dice.multiple(-80, 80, 5) : variant == 1 ? sign * 90.0 : sign * 89.9;
      e.matrix = eulerToMatrix(cameraHeadPitchRollSequence(), {degToRad(h), degToRad(p), degToRad(r)});
      break;
    }
    case Kind::BasicRotation:
      e.basic_axis = static_cast<Axis>(dice.integer(0, 2));
      e.angle_rad = degToRad(dice.multiple(-175, 180, 5, true));
      break;
    case Kind::AxisAngleToQuaternion:
      e.axis = dice.integerVector(2);
      e.angle_rad = degToRad(dice.integer(10, 350));
      break;
    case Kind::QuaternionAlgebra: {
      e.operation = static_cast<QuaternionOperation>(dice.integer(0, 3));
      const auto small = [&] {
        for (;;) {
          const Quaternion q{double(dice.integer(-3, 3)), double(dice.integer(-3, 3)), double(dice.integer(-3, 3)),
                             double(dice.integer(-3, 3))};
          if (q.squaredNorm() > 0 && !q.isReal()) return q;
        }
      };
      e.q = small();
      e.p = small();
      break;
    }
    case Kind::RotateVector: {
      const auto [axis, angle_deg] = dice.axisAndAngleDeg(1, 15, 345, 15);
      e.q = Quaternion::fromAxisAngle(axis, degToRad(angle_deg));
      e.vector = dice.integerVector(3);
      break;
    }
    case Kind::Compose: {
      const auto one = [&] {
        if (dice.integer(0, 1)) {
          const double angle_deg = dice.multiple(30, 180, 30);  // first: the g++ order (integerVector)
          return axisAngleText(axisVector(static_cast<Axis>(dice.integer(0, 2))), angle_deg);
        }
        const auto [axis, angle_deg] = dice.axisAndAngleDeg(1, 30, 180, 30);
        return axisAngleText(axis, angle_deg);
      };
      do {
        e.first_text = one();
        e.second_text = one();
        // Pick rotations that do not commute, so the order matters (eq. 38).
      } while (parseRotation(e.first_text).rotation.then(parseRotation(e.second_text).rotation)
                   .isApprox(parseRotation(e.second_text).rotation.then(parseRotation(e.first_text).rotation), 1e-6));
      break;
    }
    case Kind::VectorOntoVector:
      do {
        e.vector = dice.integerVector(2);
        e.vector_to = dice.integerVector(2);
      } while (glm::length(glm::cross(glm::normalize(e.vector), glm::normalize(e.vector_to))) < 0.1);
      break;
    case Kind::Slerp: {
      do {  // two clearly different orientations
        const auto [axis_q, angle_q_deg] = dice.axisAndAngleDeg(1, 10, 170, 10);
        e.q = Quaternion::fromAxisAngle(axis_q, degToRad(angle_q_deg));
        const auto [axis_p, angle_p_deg] = dice.axisAndAngleDeg(1, 10, 170, 10);
        e.p = Quaternion::fromAxisAngle(axis_p, degToRad(angle_p_deg));
      } while (angularDistance(e.q, e.p) < degToRad(20.0));
      if (dice.integer(0, 2) == 0) e.p = -e.p;  // sometimes the longer arc is the obvious one
      const double ts[] = {0.25, 0.5, 0.75};
      e.t = ts[dice.integer(0, 2)];
      break;
    }
    case Kind::IsRotation: {
      const Mat3 r = Rotation::fromQuaternion(dice.rotation()).matrix();
      const int variant = dice.integer(0, 2);
      Mat3 m = r;
      if (variant == 1) {
        // A reflection: orthogonal with det -1 (one axis mirrored).
        const int col = dice.integer(0, 2);
        for (int row = 0; row < 3; ++row) set(m, row, col, -at(m, row, col));
      } else if (variant == 2) {
        // Not orthogonal: one column stretched by 10-50 % (still det > 0, a common trap).
        const int col = dice.integer(0, 2);
        const double s = 1.0 + 0.1 * dice.integer(1, 5);
        for (int row = 0; row < 3; ++row) set(m, row, col, s * at(m, row, col));
      }
      e.matrix = rounded(m, 4);  // what the student sees is what is classified
      break;
    }
    case Kind::CompleteBasis:
      e.vector = dice.integerVector(3);
      break;
  }
  return e;
}

std::vector<Exercise> generateSheet(const std::vector<Kind>& kinds, int count, std::uint64_t seed) {
  if (count < 1 || count > 1000) throw InputError("the exercise count must be 1-1000, got " + std::to_string(count));
  const std::vector<Kind>& use = kinds.empty() ? allKinds() : kinds;
  std::vector<Exercise> out;
  for (int i = 0; i < count; ++i)
    out.push_back(generate(use[static_cast<std::size_t>(i) % use.size()], seed + static_cast<std::uint64_t>(i),
                           std::to_string(i + 1)));
  return out;
}

Exercise lectureEulerExercise(const EulerSequence& sequence) {
  Exercise e;
  e.id = "lecture-euler";
  e.kind = Kind::AxisAngleToEuler;
  e.axis = Vec3(1, 1, 1);
  e.angle_rad = degToRad(80.0);
  e.sequence = sequence;
  return e;
}

// ---------------------------------------------------------------------------------------------
// Statements

namespace {

std::string rotationTextForPeople(const std::string& text) {
  const ParsedRotation p = parseRotation(text);
  if (p.form == RotationForm::AxisAngle && p.values.size() == 4) {
    const Vec3 axis(p.values[0], p.values[1], p.values[2]);
    return angle(p.radians ? p.values[3] : degToRad(p.values[3]), p.radians) + " about " + direction(axis);
  }
  return "“" + text + "”";
}

}  // namespace

Statement statement(const Exercise& e) {
  Statement s;
  s.title = e.title.empty() ? kindTitle(e.kind) : e.title;
  const bool rad = e.radians;
  const std::string unit = rad ? "radians" : "degrees";
  switch (e.kind) {
    case Kind::AxisAngleToEuler:
      s.text = "Find the Euler angles α, β, γ of the sequence " + e.sequence.name() + " (" + e.sequence.description() +
               ", R = " + sequenceFormula(e.sequence) + ") for the rotation by φ = " + angle(e.angle_rad, rad) +
               " about the axis n = " + direction(e.axis) + ".";
      s.answer_format = "three angles in " + unit + ": α, β, γ";
      break;
    case Kind::EulerToMatrix:
      s.text = "Compute the rotation matrix R of the Euler angles (α, β, γ) = (" + angle(e.angles_rad[0], rad) + ", " +
               angle(e.angles_rad[1], rad) + ", " + angle(e.angles_rad[2], rad) + ") in the sequence " +
               e.sequence.name() + " (" + e.sequence.description() + ", R = " + sequenceFormula(e.sequence) + ").";
      s.answer_format = "nine entries row by row: R11, R12, R13, R21, ..., R33";
      break;
    case Kind::MatrixToHeadPitchRoll:
      s.text = "A camera has the orientation R below. Find its head h, pitch p and roll r (the y-x-z rotation "
               "E(h, p, r) = R_z(r) R_x(p) R_y(h) of eq. (7)).";
      s.matrix = matrixCells(e.matrix, 6);
      s.answer_format = "three angles in " + unit + ": h, p, r";
      break;
    case Kind::BasicRotation:
      s.text = std::string("Write down the basic rotation matrix R_") + axisLetter(e.basic_axis) + "(φ) for φ = " +
               angle(e.angle_rad, rad) + ".";
      s.answer_format = "nine entries row by row: R11, R12, R13, R21, ..., R33";
      break;
    case Kind::AxisAngleToQuaternion:
      s.text = "Find the unit quaternion q of the rotation by φ = " + angle(e.angle_rad, rad) + " about the axis n = " +
               direction(e.axis) + ".";
      s.answer_format = "four numbers, scalar first: w, x, y, z";
      break;
    case Kind::QuaternionAlgebra: {
      const std::string q = "q = " + quatAlgebraic(e.q), p = "p = " + quatAlgebraic(e.p);
      switch (e.operation) {
        case QuaternionOperation::Product:
          s.text = "Compute the Hamilton product q p for " + q + " and " + p + ".";
          s.answer_format = "four numbers, scalar first: w, x, y, z";
          break;
        case QuaternionOperation::Conjugate:
          s.text = "Compute the conjugate q* of " + q + ".";
          s.answer_format = "four numbers, scalar first: w, x, y, z";
          break;
        case QuaternionOperation::Norm:
          s.text = "Compute the norm n(q) of " + q + ".";
          s.answer_format = "one number";
          break;
        case QuaternionOperation::Inverse:
          s.text = "Compute the inverse q⁻¹ of " + q + ".";
          s.answer_format = "four numbers, scalar first: w, x, y, z";
          break;
      }
      break;
    }
    case Kind::RotateVector:
      s.text = "Rotate the vector x = " + vec(e.vector) + " with the unit quaternion q = " + quat(e.q, 6) +
               " (scalar first), i.e. compute x' from q (0, x) q*.";
      s.answer_format = "three numbers: x', y', z'";
      break;
    case Kind::Compose:
      s.text = "First rotate by A = " + rotationTextForPeople(e.first_text) + ", then by B = " +
               rotationTextForPeople(e.second_text) + ". Give the combined rotation.";
      s.answer_format = "a rotation: a quaternion w, x, y, z, a matrix (nine entries), or a text form such as "
                        "“axis-angle 1,0,0 90”";
      break;
    case Kind::VectorOntoVector:
      s.text = "Give a rotation that turns the direction a = " + direction(e.vector) + " onto the direction b = " +
               direction(e.vector_to) + ".";
      s.answer_format = "a rotation: a quaternion w, x, y, z, a matrix (nine entries), or a text form";
      break;
    case Kind::Slerp:
      s.text = "Interpolate with slerp from q₀ = " + quat(e.q, 6) + " (t = 0) to q₁ = " + quat(e.p, 6) + " (t = 1)" +
               (e.shortest ? " along the shorter arc (negate q₁ first if q₀ · q₁ < 0)" : " along the arc from q₀ to q₁ as given (no sign flip)") +
               ". Give the unit quaternion at t = " + num(e.t, 6) + ".";
      s.answer_format = "four numbers, scalar first: w, x, y, z";
      break;
    case Kind::IsRotation:
      s.text = "Is the matrix M below a rotation, i.e. an element of SO(3)?";
      s.matrix = matrixCells(e.matrix, 4);
      s.answer_format = "“rotation” (in SO(3)), “reflection” (in O(3) with det −1) or “not-orthogonal”; "
                        "“yes” and “no” are read as rotation / not a rotation";
      break;
    case Kind::CompleteBasis:
      s.text = "Complete the direction r = " + direction(e.vector) +
               " to a right-handed orthonormal basis (r, s, t) as in eq. (13)-(15).";
      s.answer_format = "six numbers: s then t (s_x, s_y, s_z, t_x, t_y, t_z)";
      break;
  }
  return s;
}

}  // namespace rotlab::exercise
