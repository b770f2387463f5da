// Kinds, and the dispatch of validate, solve, generate and statement to the kinds' own
// operations (one std::visit each), plus what the families share.
#include "kinds.hpp"

#include <rotlab/angle.hpp>
#include <rotlab/exercise/exercise.hpp>
#include <rotlab/support/text.hpp>
#include <rotlab/text_form.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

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
    {Kind::OrientToAnswer, "orient-to-answer", "Turn the aircraft to an orientation"},
};
static_assert(sizeof(kKinds) / sizeof(kKinds[0]) == kKindCount);

const KindSpec& spec(Kind kind) { return kKinds[static_cast<int>(kind) - 1]; }

template <std::size_t... I>
Parameters parametersAt(std::size_t index, std::index_sequence<I...>) {
  Parameters p;
  ((index == I ? (void)p.emplace<I>() : (void)0), ...);
  return p;
}

// Each alternative names its kind, in the order of the enum.
template <std::size_t... I>
constexpr bool kindsInOrder(std::index_sequence<I...>) {
  return ((std::variant_alternative_t<I, Parameters>::kind == static_cast<Kind>(I + 1)) && ...);
}
static_assert(kindsInOrder(std::make_index_sequence<kKindCount>{}));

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
  const std::string t = support::toLower(text);
  for (const auto& k : kKinds)
    if (t == k.name) return k.kind;
  if (!t.empty() && t.size() <= 2 && std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    const int n = std::stoi(t);
    if (n >= 1 && n <= kKindCount) return static_cast<Kind>(n);
  }
  throw InputError("unknown exercise kind '" + std::string(text) + "'; expected a number 1-" + std::to_string(kKindCount) + " or one of: " +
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
    if (support::toLower(text) == operationName(op)) return op;
  throw InputError("unknown quaternion operation '" + std::string(text) +
                   "'; expected product, conjugate, norm or inverse");
}

Parameters parametersOf(Kind kind) {
  return parametersAt(static_cast<std::size_t>(kind) - 1, std::make_index_sequence<kKindCount>{});
}

WrittenRotation WrittenRotation::parse(std::string_view text) {
  WrittenRotation w;
  w.text = std::string(text);
  w.parsed = parseRotation(text);
  return w;
}

// ---------------------------------------------------------------------------------------------
// Dispatch

void validate(const Exercise& e) {
  if (e.id.empty()) fail(e, "the id is empty");
  if (!std::isfinite(e.points) || e.points < 0) fail(e, "points must be a finite number >= 0");
  if (!std::isfinite(e.tolerance.angle_deg) || e.tolerance.angle_deg <= 0 || e.tolerance.angle_deg > 90)
    fail(e, "tolerance_deg must be in (0, 90]");
  if (!std::isfinite(e.tolerance.component) || e.tolerance.component <= 0 || e.tolerance.component > 0.5)
    fail(e, "tolerance must be in (0, 0.5]");
  std::visit([&](const auto& p) { validateParameters(e, p); }, e.parameters);
}

Key solve(const Exercise& e) {
  validate(e);
  return std::visit([&](const auto& p) { return solveParameters(e, p); }, e.parameters);
}

Exercise generate(Kind kind, std::uint64_t seed, std::string id) {
  // Mix the kind into the seed so that one seed gives unrelated exercises of different kinds.
  Dice dice(seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(kind));
  Exercise e;
  e.parameters = parametersOf(kind);
  e.id = id.empty() ? kindName(kind) + "-" + std::to_string(seed) : std::move(id);
  std::visit([&](auto& p) { generateParameters(dice, p); }, e.parameters);
  if (kind == Kind::OrientToAnswer) e.tolerance.angle_deg = kOrientToleranceDeg;
  return e;
}

std::vector<Exercise> generateSheet(const std::vector<Kind>& kinds, int count, std::uint64_t seed) {
  if (count < 1 || count > kMaxSheetExercises)
    throw InputError("the exercise count must be 1-" + std::to_string(kMaxSheetExercises) + ", got " + std::to_string(count));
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
  e.parameters = AxisAngleToEuler{Vec3(1, 1, 1), degToRad(80.0), sequence};
  return e;
}

Statement statement(const Exercise& e) {
  Statement s;
  s.title = e.title.empty() ? kindTitle(e.kind()) : e.title;
  std::visit([&](const auto& p) { stateParameters(s, e, p); }, e.parameters);
  return s;
}

// ---------------------------------------------------------------------------------------------
// Shared by the families

namespace detail {

void fail(const Exercise& e, const std::string& what) {
  throw InputError("exercise '" + e.id + "' (" + kindName(e.kind()) + "): " + what);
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

int Dice::integer(int lo, int hi) {
  const double u = random_.nextUniform();
  return std::min(hi, lo + static_cast<int>(u * (hi - lo + 1)));
}

double Dice::multiple(int lo, int hi, int step, bool nonzero) {
  for (;;) {
    const int v = step * integer(lo / step, hi / step);
    if (!nonzero || v != 0) return v;
  }
}

Vec3 Dice::integerVector(int range) {
  for (;;) {
    // One draw per statement: the order in which function arguments are evaluated is
    // unspecified, and a seed must give the same exercise with every compiler.
    const double z = integer(-range, range);
    const double y = integer(-range, range);
    const double x = integer(-range, range);
    const Vec3 v(x, y, z);
    if (!zero(v)) return v;
  }
}

std::pair<Vec3, double> Dice::axisAndAngleDeg(int axis_range, int lo, int hi, int step) {
  const double angle_deg = multiple(lo, hi, step);
  return {integerVector(axis_range), angle_deg};
}

std::vector<double> rowsOf(const Mat3& m) {
  const auto r = matrixRows(m);
  return {r.begin(), r.end()};
}

std::vector<double> wxyz(const Quaternion& q) { return {q.w, q.x, q.y, q.z}; }

void setQuaternion(Key& key, const Quaternion& q, AnswerShape shape) {
  key.shape = shape;
  key.values = wxyz(q.canonical());  // of q and -q (one rotation) the key is the one with w >= 0
  key.rotation = Rotation::fromQuaternion(q);  // a rotation: q and -q alike
  key.text = "quat " + join(key.values, 6, ",");
}

void setMatrix(Key& key, const Mat3& m, const Rotation& r) {
  key.shape = AnswerShape::Matrix;
  key.values = rowsOf(m);
  key.rotation = r;
  key.text = "matrix " + join(key.values, 6, ",");
}

}  // namespace detail

}  // namespace rotlab::exercise
