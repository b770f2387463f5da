// Property tests at the library's edges: NaN and +-inf in every input position,
// subnormal numbers (1e-310), huge angles (1e12 deg, 1e300 rad), non-unit and zero
// quaternions, matrices with det -1 or rank 0, 1, 2, zero and antiparallel vectors, and the
// text form with such numbers. Each must be refused with an InputError whose message names
// the problem, or handled as the header documents: never a NaN or inf out, never an abort.
//
// The expectations come from the headers' contracts and from properties computed here
// (nearest-rotation distances worked out by hand, exact remainders of degrees), never from
// the library's own output.

#include "test_support.hpp"

#include <cctype>
#include <functional>
#include <limits>
#include <numbers>
#include <string>

namespace {

using namespace rotlab_test;
using rotlab::EulerSequence;
using rotlab::InputError;
using rotlab::Rotation;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSubnormal = 1e-310;  // below the smallest normal double (2.2e-308)

struct Special {
  double value;
  const char* name;
};
const Special kNonFinite[] = {{kNaN, "NaN"}, {kInf, "+inf"}, {-kInf, "-inf"}};

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// `f` throws InputError (nothing else, no abort) and the message contains every word of
/// `words` (case-insensitive): the message names the problem.
::testing::AssertionResult refused(const std::function<void()>& f, const std::vector<const char*>& words) {
  try {
    f();
  } catch (const InputError& e) {
    const std::string message = lower(e.what());
    for (const char* w : words)
      if (message.find(lower(w)) == std::string::npos)
        return ::testing::AssertionFailure() << "message \"" << e.what() << "\" does not say '" << w << "'";
    return ::testing::AssertionSuccess();
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "threw a non-InputError: " << e.what();
  }
  return ::testing::AssertionFailure() << "was accepted";
}

bool finite(const Quaternion& q) { return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z); }
bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const Mat3& m) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!std::isfinite(rotlab::at(m, i, j))) return false;
  return true;
}
bool finite(const rotlab::EulerAnglesRad& a) { return std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]); }

/// A unit quaternion, finite: what every rotation-valued function must return.
::testing::AssertionResult unitQuaternion(const Quaternion& q) {
  if (!finite(q)) return ::testing::AssertionFailure() << "non-finite " << str(q);
  if (std::abs(quatNorm(q) - 1.0) > 1e-12) return ::testing::AssertionFailure() << "not unit " << str(q);
  return ::testing::AssertionSuccess();
}
/// A proper rotation matrix, written out here: R^T R = I and det R = 1 to 1e-12.
::testing::AssertionResult rotationMatrix(const Mat3& m) {
  if (!finite(m)) return ::testing::AssertionFailure() << "non-finite matrix";
  const Eigen::Matrix3d e = toEigen(m);
  const double orth = (e.transpose() * e - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orth > 1e-12 || std::abs(e.determinant() - 1.0) > 1e-12)
    return ::testing::AssertionFailure() << "not a rotation: orthogonality " << orth << ", det " << e.determinant();
  return ::testing::AssertionSuccess();
}

Quaternion withComponent(Quaternion q, int i, double v) {
  (i == 0 ? q.w : i == 1 ? q.x : i == 2 ? q.y : q.z) = v;
  return q;
}
Vec3 withComponent(Vec3 v, int i, double value) {
  v[i] = value;
  return v;
}
/// The unit vector along v, for any finite non-zero v: scaled by its largest component first
/// so that neither a subnormal nor a huge length gets in the way.
Vec3 direction(const Vec3& v) {
  const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  const Vec3 s = v / m;
  return s / std::sqrt(s.x * s.x + s.y * s.y + s.z * s.z);
}
Mat3 withEntry(Mat3 m, int row, int col, double v) {
  rotlab::set(m, row, col, v);
  return m;
}

const Quaternion kSomeUnit = Quaternion::fromWxyz(0.5, 0.5, -0.5, 0.5);
const Mat3 kSomeRotation = rotlab::quaternionToMatrix(kSomeUnit);

// ---------------------------------------------------------------------------------------------
// Quaternions: NaN/inf in each of the four components, for every function that takes one.

TEST(Edges, QuaternionNonFiniteInEveryComponentIsRefused) {
  const EulerSequence zxz = EulerSequence::parse("ZXZ");
  for (const Special& s : kNonFinite)
    for (int i = 0; i < 4; ++i) {
      const Quaternion bad = withComponent(kSomeUnit, i, s.value);
      SCOPED_TRACE(std::string(s.name) + " in component " + std::to_string(i));
      EXPECT_TRUE(refused([&] { (void)bad.normalized(); }, {"NaN or infinite"}));
      EXPECT_TRUE(refused([&] { (void)bad.inverse(); }, {"NaN or infinite"}));
      EXPECT_TRUE(refused([&] { (void)Rotation::fromQuaternion(bad); }, {"NaN or infinite"}));
      EXPECT_TRUE(refused([&] { (void)rotlab::quaternionToMatrix(bad); }, {"NaN or infinite"}));
      EXPECT_TRUE(refused([&] { (void)rotlab::quaternionToAxisAngle(bad); }, {"NaN or infinite"}));
      EXPECT_TRUE(refused([&] { (void)rotlab::quaternionToRotationVector(bad); }, {"NaN or infinite"}));
      EXPECT_TRUE(refused([&] { (void)rotlab::quaternionToEuler(bad, zxz); }, {"NaN or infinite"}));
      EXPECT_TRUE(refused([&] { (void)rotlab::angularDistance(bad, kSomeUnit); }, {"NaN or infinite"}));
      EXPECT_TRUE(refused([&] { (void)rotlab::angularDistance(kSomeUnit, bad); }, {"NaN or infinite"}));
      EXPECT_TRUE(refused([&] { (void)rotlab::angularVelocity(bad, kSomeUnit, 0.1); }, {"NaN or infinite"}));
      EXPECT_TRUE(refused([&] { (void)rotlab::angularVelocity(kSomeUnit, bad, 0.1); }, {"NaN or infinite"}));
      for (auto shortest : {rotlab::ShortestPath::Yes, rotlab::ShortestPath::No}) {
        EXPECT_TRUE(refused([&] { (void)rotlab::slerp(bad, kSomeUnit, 0.5, shortest); }, {"NaN or infinite"}));
        EXPECT_TRUE(refused([&] { (void)rotlab::slerp(kSomeUnit, bad, 0.5, shortest); }, {"NaN or infinite"}));
        EXPECT_TRUE(refused([&] { (void)rotlab::nlerp(bad, kSomeUnit, 0.5, shortest); }, {"NaN or infinite"}));
        EXPECT_TRUE(refused([&] { (void)rotlab::nlerp(kSomeUnit, bad, 0.5, shortest); }, {"NaN or infinite"}));
        EXPECT_TRUE(refused([&] { (void)rotlab::slerpLecture(bad, kSomeUnit, 0.5, shortest); }, {"NaN or infinite"}));
        EXPECT_TRUE(refused([&] { (void)rotlab::slerpLecture(kSomeUnit, bad, 0.5, shortest); }, {"NaN or infinite"}));
      }
      EXPECT_TRUE(refused([&] { rotlab::QuaternionSpline spline({kSomeUnit, bad, kSomeUnit}); }, {"NaN or infinite"}));
      EXPECT_FALSE(bad.isFinite());
    }
}

// The zero quaternion (and signed zeros) is no rotation and has no inverse.
TEST(Edges, ZeroQuaternionIsRefused) {
  for (const Quaternion& zero : {Quaternion::fromWxyz(0, 0, 0, 0), Quaternion::fromWxyz(-0.0, 0, -0.0, 0)}) {
    EXPECT_TRUE(refused([&] { (void)zero.normalized(); }, {"zero"}));
    EXPECT_TRUE(refused([&] { (void)zero.inverse(); }, {"zero"}));
    EXPECT_TRUE(refused([&] { (void)Rotation::fromQuaternion(zero); }, {"zero"}));
    EXPECT_TRUE(refused([&] { (void)rotlab::quaternionToMatrix(zero); }, {"zero"}));
    EXPECT_TRUE(refused([&] { (void)rotlab::quaternionToAxisAngle(zero); }, {"zero"}));
    EXPECT_TRUE(refused([&] { (void)rotlab::quaternionToEuler(zero, EulerSequence::parse("xyz")); }, {"zero"}));
    EXPECT_TRUE(refused([&] { (void)rotlab::slerp(zero, kSomeUnit, 0.3); }, {"zero"}));
    EXPECT_TRUE(refused([&] { (void)rotlab::nlerp(kSomeUnit, zero, 0.3); }, {"zero"}));
    EXPECT_TRUE(refused([&] { rotlab::QuaternionSpline spline({zero}); }, {"zero"}));
  }
}

// Non-unit quaternions are normalized first (rotation.hpp, matrix.hpp, euler.hpp): the same
// rotation as q/|q|, computed here with plain arithmetic.
TEST(Edges, NonUnitQuaternionsAreNormalized) {
  const EulerSequence zyx = EulerSequence::parse("ZYX");
  for (double scale : {1e-300, 1e-30, 1e-3, 2.0, 1e30, 1e300}) {
    const Quaternion q = Quaternion::fromWxyz(scale * kSomeUnit.w, scale * kSomeUnit.x, scale * kSomeUnit.y,
                                              scale * kSomeUnit.z);
    SCOPED_TRACE("scale " + std::to_string(scale));
    const Rotation r = Rotation::fromQuaternion(q);
    EXPECT_TRUE(unitQuaternion(r.quaternion()));
    EXPECT_LT(maxAbsDiffUpToSign(r.quaternion(), kSomeUnit), 1e-15);
    EXPECT_LT(maxAbsDiff(rotlab::quaternionToMatrix(q), kSomeRotation), 1e-15);
    const auto e = rotlab::quaternionToEuler(q, zyx);
    EXPECT_TRUE(inPrimaryRange(zyx, e.angles_rad));
    EXPECT_LT(maxAbsDiff(eulerReference(zyx, e.angles_rad), toEigen(kSomeRotation)), 1e-14);
    EXPECT_NEAR(rotlab::quaternionToAxisAngle(q).angle_rad, 2.0 * std::acos(0.5), 1e-15);
  }
}

// Subnormal components: a finite non-zero quaternion is a rotation (rotation.hpp: "any
// non-zero finite quaternion"). Its direction is what counts; |q|^2 underflows to 0, so
// naive code divides by zero here.
TEST(Edges, SubnormalQuaternions) {
  const struct {
    Quaternion q;
    Quaternion unit;  // q/|q|, worked out by hand
  } cases[] = {
      {Quaternion::fromWxyz(kSubnormal, 0, 0, 0), Quaternion::identity()},
      {Quaternion::fromWxyz(0, 0, 0, -kSubnormal), Quaternion::fromWxyz(0, 0, 0, 1)},  // = -(0,0,0,1)
      {Quaternion::fromWxyz(kSubnormal, kSubnormal, -kSubnormal, kSubnormal), Quaternion::fromWxyz(0.5, 0.5, -0.5, 0.5)},
      {Quaternion::fromWxyz(4.9e-324, 0, 0, 0), Quaternion::identity()},  // the smallest double
      {Quaternion::fromWxyz(1.0, kSubnormal, 0, 0), Quaternion::identity()},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(str(c.q));
    const Rotation r = Rotation::fromQuaternion(c.q);
    EXPECT_TRUE(unitQuaternion(r.quaternion()));
    EXPECT_LT(maxAbsDiffUpToSign(r.quaternion(), c.unit), 1e-15);
    EXPECT_TRUE(rotationMatrix(rotlab::quaternionToMatrix(c.q)));
    EXPECT_TRUE(unitQuaternion(c.q.normalized()));
    EXPECT_TRUE(finite(rotlab::quaternionToRotationVector(c.q)));
    EXPECT_TRUE(finite(rotlab::quaternionToEuler(c.q, EulerSequence::parse("zxz")).angles_rad));
  }
}

// q^-1 = q*/|q|^2 (eq. (31)): for |q| ~ 1e-310 the true inverse (~1e310) lies beyond the
// double range. It must be refused (and not called the zero quaternion, which it is not) or
// be finite - never inf.
TEST(Edges, InverseOfATinyQuaternionNeverOverflowsToInf) {
  for (const Quaternion& q : {Quaternion::fromWxyz(kSubnormal, 0, 0, 0), Quaternion::fromWxyz(1e-320, 0, 0, 0),
                              Quaternion::fromWxyz(0, kSubnormal, kSubnormal, 0)}) {
    SCOPED_TRACE(str(q));
    try {
      const Quaternion inv = q.inverse();
      EXPECT_TRUE(finite(inv)) << "inverse " << str(inv);
    } catch (const InputError& e) {
      EXPECT_EQ(lower(e.what()).find("zero quaternion"), std::string::npos) << e.what();
      EXPECT_NE(lower(e.what()).find("range"), std::string::npos) << "the message should say the inverse is out of range: "
                                                                   << e.what();
    }
  }
  // Small but in range: the inverse exactly as eq. (31) gives it, here 1/1e-300 = 1e300.
  const Quaternion inv = Quaternion::fromWxyz(1e-300, 0, 0, 0).inverse();
  EXPECT_TRUE(finite(inv));
  EXPECT_NEAR(inv.w / 1e300, 1.0, 1e-15);
}

// Huge components: q/|q| is finite and right even when |q|^2 overflows.
TEST(Edges, HugeQuaternions) {
  const double big = 1e308;
  const Quaternion q = Quaternion::fromWxyz(big, -big, big, big);
  const Rotation r = Rotation::fromQuaternion(q);
  EXPECT_LT(maxAbsDiffUpToSign(r.quaternion(), Quaternion::fromWxyz(0.5, -0.5, 0.5, 0.5)), 1e-15);
  EXPECT_TRUE(rotationMatrix(rotlab::quaternionToMatrix(q)));
  const Quaternion inv = q.inverse();  // q*/|q|^2 = (1, 1, -1, -1) / 4e308: subnormal, finite
  EXPECT_TRUE(finite(inv));
  EXPECT_GT(inv.w, 0.0);
  EXPECT_TRUE(unitQuaternion(rotlab::slerp(q, kSomeUnit, 0.5)));
}

// ---------------------------------------------------------------------------------------------
// Matrices: NaN/inf in each of the nine entries.

TEST(Edges, MatrixNonFiniteInEveryEntryIsRefused) {
  const EulerSequence xyz = EulerSequence::parse("XYZ");
  for (const Special& s : kNonFinite)
    for (int row = 0; row < 3; ++row)
      for (int col = 0; col < 3; ++col) {
        const Mat3 bad = withEntry(kSomeRotation, row, col, s.value);
        SCOPED_TRACE(std::string(s.name) + " at R" + std::to_string(row + 1) + std::to_string(col + 1));
        EXPECT_TRUE(refused([&] { (void)Rotation::fromMatrix(bad); }, {"NaN or infinite"}));
        EXPECT_TRUE(refused([&] { (void)Rotation::fromMatrixOrthonormalized(bad); }, {"NaN or infinite"}));
        EXPECT_TRUE(refused([&] { (void)rotlab::nearestRotation(bad); }, {"NaN or infinite"}));
        EXPECT_TRUE(refused([&] { (void)rotlab::matrixToEuler(bad, xyz); }, {"NaN or infinite"}));
        EXPECT_TRUE(refused([&] { (void)rotlab::cameraAngles(bad); }, {"NaN or infinite"}));
        EXPECT_TRUE(refused([&] { (void)rotlab::aircraftAngles(bad); }, {"NaN or infinite"}));
        // "Should be a rotation; nothing is checked" may not mean a NaN quaternion out.
        EXPECT_TRUE(refused([&] { (void)rotlab::matrixToQuaternion(bad); }, {"NaN or infinite"}));
        EXPECT_TRUE(refused([&] { (void)rotlab::matrixToAxisAngle(bad); }, {"NaN or infinite"}));
        EXPECT_TRUE(refused([&] { (void)rotlab::angularDistance(bad, kSomeRotation); }, {"NaN or infinite"}));
        EXPECT_TRUE(refused([&] { (void)rotlab::lerpMatrices(bad, kSomeRotation, 0.5); }, {"NaN or infinite"}));
        EXPECT_FALSE(rotlab::isRotation(bad));
        EXPECT_FALSE(rotlab::isOrthogonal(bad));
      }
}

// Matrices that are not rotations: Rotation::fromMatrix refuses each with the reason; the
// nearest rotation is a proper rotation at the distance worked out by hand
// (||M - R||_F^2 = ||M||_F^2 + 3 - 2 tr(R^T M), maximise tr(R^T M) over SO(3)).
TEST(Edges, ReflectionsAndRankDeficientMatrices) {
  const struct {
    const char* name;
    std::array<double, 9> rows;
    double nearest_distance;  // min over SO(3) of ||M - R||_F
    bool reflection;
  } cases[] = {
      // det -1: diag(1,1,-1): tr(R^T M) <= 1 (R = I or a half turn about z: R11+R22-R33 <= 1
      // since the signed sum of a rotation's diagonal is at most 1 with one minus sign), so
      // distance^2 = 3 + 3 - 2 = 4.
      {"reflection diag(1,1,-1)", {1, 0, 0, 0, 1, 0, 0, 0, -1}, 2.0, true},
      // -I: tr(R^T M) = -tr R >= -3 with max 1 (a half turn, tr R = -1): 3 + 3 - 2 = 4.
      {"point reflection -I", {-1, 0, 0, 0, -1, 0, 0, 0, -1}, 2.0, true},
      // rank 0: every rotation is at distance sqrt(3).
      {"zero matrix", {0, 0, 0, 0, 0, 0, 0, 0, 0}, std::sqrt(3.0), false},
      // rank 1, e1 e1^T: max R11 = 1: 1 + 3 - 2 = 2.
      {"rank 1 (e1 e1^T)", {1, 0, 0, 0, 0, 0, 0, 0, 0}, std::sqrt(2.0), false},
      // rank 2, diag(1,1,0): max R11 + R22 = 2 (R = I): 2 + 3 - 4 = 1.
      {"rank 2 diag(1,1,0)", {1, 0, 0, 0, 1, 0, 0, 0, 0}, 1.0, false},
      // rank 2, a rotation's first two columns and a zero third: R = that rotation, distance 1.
      {"rank 2 (two columns of a rotation)", {0, -1, 0, 1, 0, 0, 0, 0, 0}, 1.0, false},
      // rank 1 with repeated rows.
      {"rank 1 (equal rows)", {1, 2, 3, 1, 2, 3, 1, 2, 3}, -1.0, false},
  };
  const EulerSequence zxz = EulerSequence::parse("ZXZ"), xyz = EulerSequence::parse("xyz");
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const Mat3 m = rotlab::matrixFromRows(c.rows);
    EXPECT_TRUE(refused([&] { (void)Rotation::fromMatrix(m); }, {"not a rotation"}));
    if (c.reflection) {
      EXPECT_TRUE(refused([&] { (void)Rotation::fromMatrix(m); }, {"det = -1", "reflection"}));
      EXPECT_TRUE(rotlab::isOrthogonal(m));
    }
    EXPECT_FALSE(rotlab::isRotation(m));
    const rotlab::NearestRotation nr = rotlab::nearestRotation(m);
    EXPECT_TRUE(rotationMatrix(nr.rotation));
    EXPECT_TRUE(unitQuaternion(nr.quaternion));
    EXPECT_TRUE(std::isfinite(nr.distance_frobenius));
    EXPECT_TRUE(std::isfinite(nr.input_orthogonality_error));
    EXPECT_TRUE(std::isfinite(nr.input_determinant));
    EXPECT_NEAR(nr.distance_frobenius, (toEigen(m) - toEigen(nr.rotation)).norm(), 1e-14);
    if (c.nearest_distance >= 0.0) { EXPECT_NEAR(nr.distance_frobenius, c.nearest_distance, 1e-12); }
    EXPECT_TRUE(unitQuaternion(Rotation::fromMatrixOrthonormalized(m).quaternion()));
    // Extraction and Shepperd's method assume a rotation and check nothing, but a number
    // out must still be a number.
    for (const EulerSequence& seq : {zxz, xyz}) {
      const auto e = rotlab::matrixToEuler(m, seq);
      EXPECT_TRUE(inPrimaryRange(seq, e.angles_rad));
      if (e.alternative_rad) { EXPECT_TRUE(finite(*e.alternative_rad)); }
    }
    EXPECT_TRUE(finite(rotlab::matrixToQuaternion(m)));
    EXPECT_TRUE(std::isfinite(rotlab::cameraAnglesEq8to10(m).pitch_rad));
  }
  // The rank-2 case with a rotation's columns: the nearest rotation is 90 deg about z.
  const auto nr = rotlab::nearestRotation(rotlab::matrixFromRows({0, -1, 0, 1, 0, 0, 0, 0, 0}));
  EXPECT_LT(maxAbsDiff(nr.rotation, rotlab::matrixFromRows({0, -1, 0, 1, 0, 0, 0, 0, 1})), 1e-14);
}

// Subnormal and huge (finite) matrices: the polar factor is scale invariant, so c R has the
// nearest rotation R; fromMatrix refuses them without printing inf or nan.
TEST(Edges, SubnormalAndHugeMatrices) {
  for (double scale : {kSubnormal, 1e-320, 1e200, 1e308}) {
    SCOPED_TRACE("scale " + std::to_string(scale));
    const Mat3 m = scale * kSomeRotation;
    const auto nr = rotlab::nearestRotation(m);
    EXPECT_LT(maxAbsDiff(nr.rotation, kSomeRotation), 1e-13);
    EXPECT_TRUE(std::isfinite(nr.distance_frobenius));
    try {
      (void)Rotation::fromMatrix(m);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      const std::string msg = lower(e.what());
      EXPECT_EQ(msg.find("inf"), std::string::npos) << e.what();
      EXPECT_EQ(msg.find("nan"), std::string::npos) << e.what();
      EXPECT_NE(msg.find("not a rotation"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(finite(rotlab::matrixToQuaternion(m))) << str(rotlab::matrixToQuaternion(m));
    EXPECT_TRUE(finite(rotlab::matrixToEuler(m, EulerSequence::parse("ZYX")).angles_rad));
  }
  // The largest finite entries: sums in Shepperd's method overflow unless scaled.
  const double big = std::numeric_limits<double>::max();
  const Mat3 m = rotlab::matrixFromRows({big, -big, big, big, big, -big, -big, big, big});
  EXPECT_TRUE(finite(rotlab::matrixToQuaternion(m))) << str(rotlab::matrixToQuaternion(m));
  EXPECT_TRUE(unitQuaternion(rotlab::nearestRotation(m).quaternion));
}

// ---------------------------------------------------------------------------------------------
// Angles: NaN/inf in every angle position.

TEST(Edges, AngleNonFiniteInEveryPositionIsRefused) {
  for (const Special& s : kNonFinite) {
    SCOPED_TRACE(s.name);
    for (const EulerSequence& seq : EulerSequence::all())
      for (std::size_t i = 0; i < 3; ++i) {
        rotlab::EulerAnglesRad a{0.1, 0.2, 0.3};
        a[i] = s.value;
        EXPECT_TRUE(refused([&] { (void)rotlab::eulerToMatrix(seq, a); }, {"angle", "NaN or infinite"})) << seq.name();
        EXPECT_TRUE(refused([&] { (void)rotlab::eulerToQuaternion(seq, a); }, {"angle", "NaN or infinite"}));
        EXPECT_TRUE(refused([&] { (void)Rotation::fromEuler(seq, a); }, {"angle", "NaN or infinite"}));
        EXPECT_TRUE(refused([&] { (void)rotlab::lerpEulerAngles(a, {0, 0, 0}, 0.5); }, {"angle", "NaN or infinite"}));
        EXPECT_TRUE(refused([&] { (void)rotlab::lerpEulerAngles({0, 0, 0}, a, 0.5); }, {"angle", "NaN or infinite"}));
      }
    const Vec3 axis(1, 2, 3);
    EXPECT_TRUE(refused([&] { (void)Quaternion::fromAxisAngle(axis, s.value); }, {"angle", "NaN or infinite"}));
    EXPECT_TRUE(refused([&] { (void)Rotation::fromAxisAngle(axis, s.value); }, {"angle", "NaN or infinite"}));
    EXPECT_TRUE(refused([&] { (void)rotlab::axisAngleToMatrixRodrigues(axis, s.value); }, {"angle", "NaN or infinite"}));
    EXPECT_TRUE(refused([&] { (void)rotlab::axisAngleToMatrixBasis(axis, s.value); }, {"angle", "NaN or infinite"}));
    for (rotlab::Axis a : {rotlab::Axis::X, rotlab::Axis::Y, rotlab::Axis::Z}) {
      EXPECT_TRUE(refused([&] { (void)Rotation::fromBasic(a, s.value); }, {"angle", "NaN or infinite"}));
      EXPECT_TRUE(refused([&] { (void)rotlab::basicRotation(a, s.value); }, {"angle", "NaN or infinite"}));
    }
    EXPECT_TRUE(refused([&] { (void)rotlab::rotationX(s.value); }, {"angle", "NaN or infinite"}));
    EXPECT_TRUE(refused([&] { (void)rotlab::rotationY(s.value); }, {"angle", "NaN or infinite"}));
    EXPECT_TRUE(refused([&] { (void)rotlab::rotationZ(s.value); }, {"angle", "NaN or infinite"}));
    EXPECT_TRUE(refused([&] { (void)rotlab::aircraftMatrix({s.value, 0, 0}); }, {"angle", "NaN or infinite"}));
    EXPECT_TRUE(refused([&] { (void)rotlab::cameraMatrixEq7({0, 0, s.value}); }, {"angle", "NaN or infinite"}));
    EXPECT_TRUE(refused([&] { (void)rotlab::cameraMatrixEq7({0, s.value, 0}); }, {"angle", "NaN or infinite"}));
    EXPECT_TRUE(refused([&] { (void)rotlab::cameraMatrixEq7({s.value, 0, 0}); }, {"angle", "NaN or infinite"}));
  }
}

// Huge angles in radians are taken as the exact numbers they are: the C library reduces
// sin/cos arguments exactly, so the full-angle form (rotationX, cos a and sin a) and the
// half-angle form (the quaternion, cos a/2 and sin a/2) must agree on the same rotation.
// A sloppy reduction (fmod by an inexact 2 pi) would make them disagree completely.
TEST(Edges, HugeAnglesInRadiansAreExactRotations) {
  for (double angle_rad : {1e12, -1e15, 1e300, -1.7e308, std::numeric_limits<double>::max()}) {
    SCOPED_TRACE("angle " + std::to_string(angle_rad) + " rad");
    const Rotation r = Rotation::fromAxisAngle({0, 0, 1}, angle_rad);
    EXPECT_TRUE(unitQuaternion(r.quaternion()));
    EXPECT_LT(maxAbsDiff(r.matrix(), rotlab::rotationZ(angle_rad)), 1e-13);
    EXPECT_TRUE(rotationMatrix(rotlab::axisAngleToMatrixRodrigues({1, 1, 1}, angle_rad)));
    EXPECT_LT(maxAbsDiff(rotlab::axisAngleToMatrixRodrigues({1, 1, 1}, angle_rad),
                         rotlab::axisAngleToMatrixBasis({1, 1, 1}, angle_rad)),
              1e-13);
    for (const EulerSequence& seq : EulerSequence::all()) {
      const rotlab::EulerAnglesRad a{angle_rad, -angle_rad, angle_rad / 3};
      EXPECT_TRUE(unitQuaternion(rotlab::eulerToQuaternion(seq, a))) << seq.name();
      EXPECT_LT(maxAbsDiff(rotlab::eulerToMatrix(seq, a), rotlab::quaternionToMatrix(rotlab::eulerToQuaternion(seq, a))),
                1e-13)
          << seq.name();
      EXPECT_TRUE(inPrimaryRange(seq, Rotation::fromEuler(seq, a).euler(seq).angles_rad)) << seq.name();
    }
    EXPECT_TRUE(std::isfinite(rotlab::wrapToPi(angle_rad)));
    EXPECT_GT(rotlab::wrapToPi(angle_rad), -kPi);
    EXPECT_LE(rotlab::wrapToPi(angle_rad), kPi);
  }
}

// wrapTo180 reduces degrees exactly (angle.hpp). The remainders are worked out by hand with
// 360 = 8 * 45: 10^n = 0 (mod 8) and 10^n = 10 (mod 45) for n >= 3, so 10^n = 280 (mod 360)
// and wraps to -80; 2^60 = 0 (mod 8) and 2^60 = (2^12)^5 = 1 (mod 45) since 4096 = 91 * 45 + 1,
// so 2^60 = 136 (mod 360).
TEST(Edges, HugeAnglesInDegreesWrapExactly) {
  EXPECT_EQ(rotlab::wrapTo180(1e12), -80.0);
  EXPECT_EQ(rotlab::wrapTo180(-1e12), 80.0);
  EXPECT_EQ(rotlab::wrapTo180(1e12 + 180.0), 100.0);
  EXPECT_EQ(rotlab::wrapTo180(540.0), 180.0);
  EXPECT_EQ(rotlab::wrapTo180(-540.0), 180.0);
  EXPECT_EQ(rotlab::wrapTo180(0x1p60), 136.0);
  for (double a : {1e300, -1e300, std::numeric_limits<double>::max(), kSubnormal, -kSubnormal}) {
    const double w = rotlab::wrapTo180(a);
    EXPECT_TRUE(std::isfinite(w)) << a;
    EXPECT_GT(w, -180.0) << a;
    EXPECT_LE(w, 180.0) << a;
  }
  EXPECT_EQ(rotlab::wrapTo180(kSubnormal), kSubnormal);  // in range: unchanged
  EXPECT_EQ(rotlab::wrapToPi(kSubnormal), kSubnormal);
}

// Subnormal angles are tiny rotations: finite, unit, the identity to rounding.
TEST(Edges, SubnormalAngles) {
  const Rotation r = Rotation::fromAxisAngle({1, 0, 0}, kSubnormal);
  EXPECT_TRUE(unitQuaternion(r.quaternion()));
  EXPECT_LT(maxAbsDiffUpToSign(r.quaternion(), Quaternion::identity()), 1e-300);
  for (const EulerSequence& seq : EulerSequence::all()) {
    const rotlab::EulerAnglesRad a{kSubnormal, -kSubnormal, kSubnormal};
    const Rotation e = Rotation::fromEuler(seq, a);
    EXPECT_TRUE(unitQuaternion(e.quaternion()));
    EXPECT_TRUE(inPrimaryRange(seq, e.euler(seq).angles_rad));
  }
  EXPECT_TRUE(unitQuaternion(rotlab::rotationVectorToQuaternion({kSubnormal, -kSubnormal, kSubnormal})));
}

// ---------------------------------------------------------------------------------------------
// Axes and vectors.

TEST(Edges, AxisAndVectorNonFiniteInEveryComponentIsRefused) {
  const Vec3 good(1, -2, 3);
  for (const Special& s : kNonFinite)
    for (int i = 0; i < 3; ++i) {
      const Vec3 bad = withComponent(good, i, s.value);
      SCOPED_TRACE(std::string(s.name) + " in component " + std::to_string(i));
      EXPECT_TRUE(refused([&] { (void)Quaternion::fromAxisAngle(bad, 0.3); }, {"axis", "NaN or infinite"}));
      EXPECT_TRUE(refused([&] { (void)Rotation::fromAxisAngle(bad, 0.3); }, {"axis", "NaN or infinite"}));
      EXPECT_TRUE(refused([&] { (void)rotlab::axisAngleToMatrixRodrigues(bad, 0.3); }, {"axis", "NaN or infinite"}));
      EXPECT_TRUE(refused([&] { (void)rotlab::axisAngleToMatrixBasis(bad, 0.3); }, {"axis", "NaN or infinite"}));
      EXPECT_TRUE(refused([&] { (void)rotlab::completeToBasis(bad); }, {"NaN or infinite"}));
      EXPECT_TRUE(refused([&] { (void)rotlab::rotationVectorToQuaternion(bad); }, {"rotation vector", "NaN or infinite"}));
      EXPECT_TRUE(refused([&] { (void)Rotation::fromRotationVector(bad); }, {"rotation vector", "NaN or infinite"}));
      EXPECT_TRUE(refused([&] { (void)rotlab::rotationBetween(bad, good); }, {"from", "NaN or infinite"}));
      EXPECT_TRUE(refused([&] { (void)rotlab::rotationBetween(good, bad); }, {"to", "NaN or infinite"}));
    }
}

TEST(Edges, ZeroAxisAndZeroVectorsAreRefused) {
  for (const Vec3& zero : {Vec3(0, 0, 0), Vec3(-0.0, 0.0, -0.0)}) {
    EXPECT_TRUE(refused([&] { (void)Quaternion::fromAxisAngle(zero, 0.3); }, {"zero"}));
    EXPECT_TRUE(refused([&] { (void)Rotation::fromAxisAngle(zero, 0.3); }, {"zero"}));
    EXPECT_TRUE(refused([&] { (void)rotlab::axisAngleToMatrixRodrigues(zero, 0.3); }, {"zero"}));
    EXPECT_TRUE(refused([&] { (void)rotlab::axisAngleToMatrixBasis(zero, 0.3); }, {"zero"}));
    EXPECT_TRUE(refused([&] { (void)rotlab::completeToBasis(zero); }, {"zero"}));
    EXPECT_TRUE(refused([&] { (void)rotlab::rotationBetween(zero, {1, 0, 0}); }, {"from", "zero"}));
    EXPECT_TRUE(refused([&] { (void)rotlab::rotationBetween({1, 0, 0}, zero); }, {"to", "zero"}));
  }
  // A zero rotation vector is not bad input: it is the identity (axis-angle.hpp, exp).
  EXPECT_TRUE(rotlab::rotationVectorToQuaternion({0, 0, 0}) == Quaternion::identity());
}

// Subnormal and huge axes have a direction like any other (lengths are ignored).
TEST(Edges, SubnormalAndHugeAxes) {
  const double big = std::numeric_limits<double>::max();
  for (const Vec3& axis : {Vec3(kSubnormal, 0, 0), Vec3(4.9e-324, 0, 0), Vec3(big, 0, 0), Vec3(1, 1e-300, 0)}) {
    SCOPED_TRACE(str(axis));
    const Mat3 expected = rotlab::rotationX(0.7);  // every axis above is x to rounding
    EXPECT_LT(maxAbsDiff(rotlab::axisAngleToMatrixRodrigues(axis, 0.7), expected), 1e-15);
    EXPECT_LT(maxAbsDiff(rotlab::axisAngleToMatrixBasis(axis, 0.7), expected), 1e-15);
    EXPECT_LT(maxAbsDiff(Rotation::fromAxisAngle(axis, 0.7).matrix(), expected), 1e-15);
    const auto b = rotlab::completeToBasis(axis);
    EXPECT_TRUE(finite(b.r) && finite(b.s) && finite(b.t));
    EXPECT_NEAR(glm::length(b.s), 1.0, 1e-15);
  }
  // Three huge components: |axis| (1.7 * max double) is beyond the range; the direction is not.
  const Vec3 huge(big, big, big);
  EXPECT_LT(maxAbsDiff(rotlab::axisAngleToMatrixRodrigues(huge, 0.7), rotlab::axisAngleToMatrixRodrigues({1, 1, 1}, 0.7)),
            1e-15);
  EXPECT_TRUE(unitQuaternion(Quaternion::fromAxisAngle(huge, 0.7)));
  EXPECT_TRUE(refused([&] { (void)rotlab::rotationBetween(huge, Vec3(0, 0, 0)); }, {"zero"}));
  EXPECT_TRUE(unitQuaternion(rotlab::rotationBetween(huge, Vec3(1, 0, 0))));
  // A rotation vector with huge components: its length (the angle) overflows; refused or a
  // valid rotation, never NaN.
  try {
    EXPECT_TRUE(unitQuaternion(Rotation::fromRotationVector(huge).quaternion()));
  } catch (const InputError& e) {
    EXPECT_NE(lower(e.what()).find("rotation vector"), std::string::npos) << e.what();
  }
}

// rotationBetween at its documented edges: parallel -> identity; antiparallel -> the half
// turn about completeToBasis(a).s (perpendicular to a); subnormal and huge lengths ignored.
TEST(Edges, RotationBetweenParallelAntiparallelTinyHuge) {
  const double big = 1e308;
  const struct {
    Vec3 from, to;
  } antiparallel[] = {
      {{1, 0, 0}, {-1, 0, 0}}, {{0, 0, 1}, {0, 0, -5}},        {{1, 1, 1}, {-1, -1, -1}},
      {{kSubnormal, 0, 0}, {-big, 0, 0}}, {{0, -kSubnormal, 0}, {0, 1, 0}}, {{3, -4, 12}, {-3e-200, 4e-200, -12e-200}},
  };
  for (const auto& c : antiparallel) {
    SCOPED_TRACE(str(c.from) + " -> " + str(c.to));
    const Quaternion q = rotlab::rotationBetween(c.from, c.to);
    EXPECT_TRUE(unitQuaternion(q));
    EXPECT_NEAR(q.w, 0.0, 1e-15);  // a half turn
    const Vec3 a = direction(c.from);
    EXPECT_LT(std::abs(glm::dot(q.vector(), a)), 1e-15) << "axis not perpendicular to from";
    EXPECT_LT(maxAbsDiff(q.rotate(a), -a), 1e-15);
    EXPECT_LT(maxAbsDiffUpToSign(q, Quaternion::pure(rotlab::completeToBasis(c.from).s)), 1e-15);
  }
  const struct {
    Vec3 from, to;
  } others[] = {
      {{kSubnormal, 0, 0}, {0, kSubnormal, 0}},
      {{big, 0, 0}, {0, 0, big}},
      {{4.9e-324, 0, 0}, {0, -big, 0}},
      {{big, big, big}, {-1, 0, 0}},
      {{2, 0, 0}, {7, 0, 0}},  // parallel: the identity
  };
  for (const auto& c : others) {
    SCOPED_TRACE(str(c.from) + " -> " + str(c.to));
    const Quaternion q = rotlab::rotationBetween(c.from, c.to);
    EXPECT_TRUE(unitQuaternion(q));
    EXPECT_LT(maxAbsDiff(q.rotate(direction(c.from)), direction(c.to)), 1e-15);
  }
}

// ---------------------------------------------------------------------------------------------
// Interpolation parameters.

TEST(Edges, InterpolationParameterNonFiniteIsRefused) {
  const Quaternion a = kSomeUnit, b = Quaternion::fromAxisAngle({0, 1, 0}, 1.0);
  const rotlab::QuaternionSpline spline({a, b, Quaternion::identity()});
  for (const Special& s : kNonFinite) {
    SCOPED_TRACE(s.name);
    const double t = s.value;
    EXPECT_TRUE(refused([&] { (void)rotlab::slerp(a, b, t); }, {"t", "NaN or infinite"}));
    EXPECT_TRUE(refused([&] { (void)rotlab::slerp(a, b, t, rotlab::ShortestPath::No); }, {"t", "NaN or infinite"}));
    EXPECT_TRUE(refused([&] { (void)rotlab::nlerp(a, b, t); }, {"t", "NaN or infinite"}));
    EXPECT_TRUE(refused([&] { (void)rotlab::slerpLecture(a, b, t); }, {"t", "NaN or infinite"}));
    EXPECT_TRUE(refused([&] { (void)rotlab::lerpEulerAngles({0, 0, 0}, {1, 1, 1}, t); }, {"t", "NaN or infinite"}));
    EXPECT_TRUE(refused([&] { (void)rotlab::lerpMatrices(kSomeRotation, kSomeRotation, t); }, {"t", "NaN or infinite"}));
    EXPECT_TRUE(refused([&] { (void)spline.evaluate(t); }, {"NaN or infinite"}));
    EXPECT_TRUE(refused([&] { (void)rotlab::angularVelocity(a, b, t); }, {"time step"}));
    EXPECT_TRUE(refused([&] { (void)a.pow(t); }, {"NaN or infinite"}));
  }
  EXPECT_TRUE(refused([&] { (void)rotlab::angularVelocity(a, b, 0.0); }, {"time step"}));
  EXPECT_TRUE(refused([&] { (void)rotlab::angularVelocity(a, b, kSubnormal * 0.0); }, {"time step"}));
  // A subnormal time step is a number: the velocity 1 rad / 1e-310 overflows. Refused or finite.
  try {
    EXPECT_TRUE(finite(rotlab::angularVelocity(a, b, kSubnormal)));
  } catch (const InputError& e) {
    EXPECT_NE(lower(e.what()).find("time step 1e-310"), std::string::npos) << e.what();
  }
}

// Extreme but finite t: slerp stays on the unit sphere (sin((1-t)W) q0 + sin(tW) q1)/sin W);
// the spline clamps u to [0, n-1] (so its ends are the end keys).
TEST(Edges, InterpolationWithExtremeFiniteParameters) {
  const Quaternion a = kSomeUnit, b = Quaternion::fromAxisAngle({0, 1, 0}, 1.0);
  for (double t : {-1e300, 1e300, kSubnormal, -kSubnormal, 1e15}) {
    SCOPED_TRACE("t = " + std::to_string(t));
    EXPECT_TRUE(unitQuaternion(rotlab::slerp(a, b, t)));
    EXPECT_TRUE(unitQuaternion(rotlab::slerpLecture(a, b, t)));
    EXPECT_TRUE(unitQuaternion(rotlab::nlerp(a, b, t)));
  }
  const rotlab::QuaternionSpline spline({a, b});
  EXPECT_LT(maxAbsDiffUpToSign(spline.evaluate(-1e300), a), 1e-15);
  EXPECT_LT(maxAbsDiffUpToSign(spline.evaluate(1e300), b), 1e-15);
  // Opposite ends without the shortest-path choice have no unique path: refused, with why.
  EXPECT_TRUE(refused([&] { (void)rotlab::slerp(a, -a, 0.5, rotlab::ShortestPath::No); }, {"q to -q"}));
  EXPECT_TRUE(refused([&] { (void)rotlab::nlerp(a, -a, 0.5, rotlab::ShortestPath::No); }, {"opposite"}));
  // With it, q and -q are the same rotation: the path stays there.
  EXPECT_LT(maxAbsDiffUpToSign(rotlab::slerp(a, -a, 0.5), a), 1e-15);
}

// ---------------------------------------------------------------------------------------------
// The text form with such numbers.

TEST(Edges, TextFormNonFiniteNumbersInEveryPositionAreRefusedByName) {
  const struct {
    const char* prefix;
    int count;
    const char* suffix;
  } forms[] = {{"axis-angle ", 4, ""}, {"quat ", 4, ""},  {"euler ZXZ ", 3, ""},  {"euler xyz ", 3, " rad"},
               {"matrix ", 9, ""},     {"rotvec ", 3, ""}, {"rotvec ", 3, " rad"}, {"axis-angle ", 4, " deg"}};
  for (const char* token : {"nan", "NaN", "-nan", "inf", "-inf", "+inf", "Infinity", "INF", "nan(0x1)"})
    for (const auto& f : forms)
      for (int i = 0; i < f.count; ++i) {
        std::string text = f.prefix;
        for (int k = 0; k < f.count; ++k) text += (k ? "," : "") + std::string(k == i ? token : (k % 3 == 0 ? "1" : "0"));
        text += f.suffix;
        SCOPED_TRACE(text);
        const bool is_nan = lower(token).find("nan") != std::string::npos;
        EXPECT_TRUE(refused([&] { (void)rotlab::parseRotation(text); },
                            {(std::string("'") + token + "'").c_str(), is_nan ? "NaN" : "infinite"}));
      }
  for (const char* token : {"1e400", "-1e309", "1e999999"}) {
    EXPECT_TRUE(refused([&] { (void)rotlab::parseRotation(std::string("quat 1,0,0,") + token); },
                        {(std::string("'") + token + "'").c_str(), "range"}));
    EXPECT_TRUE(refused([&] { (void)rotlab::parseNumber(token, "x"); }, {token, "range"}));
  }
  EXPECT_TRUE(refused([&] { (void)rotlab::parseNumberList("1,nan,2", 3, "axis"); }, {"'nan'", "NaN"}));
  EXPECT_TRUE(refused([&] { (void)rotlab::parseNumberList("1,inf,2", 3, "axis"); }, {"'inf'", "infinite"}));
}

// Numbers that are finite but at the ends of the range are valid text; what they describe
// decides: the zero axis and quaternion are refused by name, a reflection or a singular
// matrix is "not a rotation", and everything accepted prints back without NaN or inf.
TEST(Edges, TextFormWithEdgeNumbers) {
  struct Refusal {
    const char* text;
    std::vector<const char*> words;
  };
  const Refusal refusals[] = {
      {"axis-angle 0,0,0 90", {"zero"}},
      {"axis-angle -0,0,-0 90", {"zero"}},
      {"quat 0,0,0,0", {"zero"}},
      {"quat -0,0,0,-0", {"zero"}},
      {"matrix 1,0,0,0,1,0,0,0,-1", {"not a rotation", "det = -1", "reflection"}},
      {"matrix -1,0,0,0,-1,0,0,0,-1", {"not a rotation", "reflection"}},
      {"matrix 0,0,0,0,0,0,0,0,0", {"not a rotation"}},
      {"matrix 1,0,0,0,0,0,0,0,0", {"not a rotation"}},
      {"matrix 1,0,0,0,1,0,0,0,0", {"not a rotation"}},
      {"matrix 1e-310,0,0,0,1e-310,0,0,0,1e-310", {"not a rotation"}},
      {"matrix 1e308,0,0,0,1e308,0,0,0,1e308", {"not a rotation"}},
      {"matrix 1.7976931348623157e308,0,0,0,1,0,0,0,1", {"not a rotation"}},
      // Angles beyond 2^53, where a double does not hold every whole unit: no turn can be read.
      {"axis-angle 1,1,1 1e300 rad", {"angle 1e+300 rad", "too large", "2^53", "2 pi rad"}},
      {"axis-angle 0,0,1 -1.7976931348623157e308", {"angle -1.7976931348623157e+308 deg", "too large", "360 deg"}},
      {"euler xyz 1e300,1e-310,-1e300 rad", {"angle 1e+300 rad", "too large"}},
      {"euler ZXZ 1e308,0,0", {"angle 1e+308 deg", "too large"}},
      {"axis-angle 0,0,1 1e20", {"angle 1e+20 deg", "too large"}},
      {"axis-angle 0,0,1 9007199254740994", {"angle 9007199254740994 deg", "too large"}},  // 2^53 + 2
      {"rotvec 1e300,1e300,1e300 rad", {"rotvec", "length", "beyond 2^53"}},
      {"rotvec 0,0,1e20", {"rotvec", "length 1e+20 deg", "beyond 2^53"}},
      {"rotvec 1.7e308,1.7e308,0", {"rotvec", "overflows", "beyond 2^53"}},
  };
  for (const Refusal& r : refusals) {
    SCOPED_TRACE(r.text);
    EXPECT_TRUE(refused([&] { (void)rotlab::parseRotation(r.text); }, r.words));
    try {
      (void)rotlab::parseRotation(r.text);
    } catch (const InputError& e) {
      const std::string msg = lower(e.what());
      EXPECT_EQ(msg.find("nan"), std::string::npos) << e.what();
      EXPECT_EQ(msg.find("inf"), std::string::npos) << e.what();
    }
  }
  const char* accepted[] = {
      "quat 1e-310,0,0,0",          "quat 4.9e-324,0,0,0",        "quat 0,0,0,-1e-310",
      "quat 1e308,1e308,1e308,1e308", "axis-angle 1e-310,0,0 90",  "axis-angle 1e308,1e308,1e308 90",
      "axis-angle 1,1,1 1e-310",    "axis-angle 1,1,1 1e12",      "axis-angle 1,1,1 1e15 rad",
      "axis-angle 0,0,1 -9007199254740992", "euler ZXZ 1e12,-1e12,1e15", "euler xyz 1e15,1e-310,-1e14 rad",
      "euler YXY 1e-310,1e-310,1e-310", "rotvec 1e-310,0,0",      "rotvec 1e12,0,0",
      "rotvec 1e15,1e15,1e15 rad",  "matrix 1,0,0,0,1,0,0,0,1.0000001",
  };
  for (const char* text : accepted) {
    SCOPED_TRACE(text);
    try {
      const rotlab::ParsedRotation p = rotlab::parseRotation(text);
      EXPECT_TRUE(unitQuaternion(p.rotation.quaternion()));
      for (auto form : {rotlab::RotationForm::AxisAngle, rotlab::RotationForm::Quaternion, rotlab::RotationForm::Matrix,
                        rotlab::RotationForm::RotationVector, rotlab::RotationForm::Euler}) {
        const std::string printed = rotlab::formatRotation(p.rotation, form, EulerSequence::parse("ZYX"));
        EXPECT_EQ(lower(printed).find("nan"), std::string::npos) << printed;
        EXPECT_EQ(lower(printed).find("inf"), std::string::npos) << printed;
        EXPECT_TRUE(rotlab::parseRotation(printed).rotation.isApprox(p.rotation, 1e-12)) << printed;
      }
    } catch (const InputError& e) {
      ADD_FAILURE() << "refused: " << e.what();
    }
  }
}

// Degrees are people's numbers: "1e12 deg" is exactly 2777777778 turns less 80 deg (see
// HugeAnglesInDegreesWrapExactly for the remainders), and the
// text form must give exactly the rotation of -80 deg (wrapTo180 is exact in degrees), not
// that of 1e12 * pi/180 rad, whose rounding (ulp 4e-6 rad at 1.7e10 rad) turns the result by
// microradians - and by anything at all for 2^52 deg.
TEST(Edges, TextFormHugeDegreesAreReducedExactly) {
  const struct {
    const char* huge;
    const char* reduced;
  } cases[] = {
      {"axis-angle 1,1,1 1e12", "axis-angle 1,1,1 -80"},
      {"axis-angle 0,0,1 -1e12", "axis-angle 0,0,1 80"},
      {"axis-angle 0,1,0 1e15", "axis-angle 0,1,0 -80"},
      {"euler ZXZ 1e12,0,1e12", "euler ZXZ -80,0,-80"},
      {"euler xyz 1e15,1e12,-1e12", "euler xyz -80,-80,80"},
      {"euler YXZ 4503599627370496,0,0", "euler YXZ 16,0,0"},  // 2^52 deg = 360 * 12509998964918 + 16
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.huge);
    const Rotation huge = rotlab::parseRotation(c.huge).rotation;
    const Rotation reduced = rotlab::parseRotation(c.reduced).rotation;
    EXPECT_LT(maxAbsDiffUpToSign(huge.quaternion(), reduced.quaternion()), 1e-15)
        << str(huge.quaternion()) << " vs " << str(reduced.quaternion());
  }
}

}  // namespace

// Angles within half an ulp of pi of zero: the other branch's a + pi (or a - pi) rounds to
// exactly +-pi and must still land in (-pi, pi] (libFuzzer found XZY 2.5e-310, 0, -5e-324).
TEST(Edges, TinyAnglesKeepBothBranchesInRange) {
  constexpr double pi = std::numbers::pi;
  for (const EulerSequence& seq : EulerSequence::all())
    for (const double tiny : {5e-324, 2.49886224344075e-310, 1e-300, 1e-17, -5e-324, -1e-17, 0.0, -0.0})
      for (const double middle : {0.0, 0.4})
      for (const double third : {tiny, -tiny, 0.3}) {
        const Rotation r = Rotation::fromEuler(seq, {tiny, middle, third});
        const rotlab::EulerSolution s = r.euler(seq);
        SCOPED_TRACE(seq.name() + " first " + std::to_string(tiny));
        for (const auto& a : {s.angles_rad, s.alternative_rad.value_or(s.angles_rad)}) {
          EXPECT_TRUE(a[0] > -pi && a[0] <= pi) << a[0];
          EXPECT_TRUE(a[2] > -pi && a[2] <= pi) << a[2];
          EXPECT_TRUE(Rotation::fromEuler(seq, a).isApprox(r, 1e-12));
        }
      }
}
