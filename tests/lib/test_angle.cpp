// Angle units and wrapping (angle.hpp), and the Rotation value type's small helpers.

#include "test_support.hpp"

namespace {

using namespace rotlab_test;

TEST(Angles, DegreesRadians) {
  EXPECT_EQ(rotlab::degToRad(180.0), kPi);
  EXPECT_EQ(rotlab::radToDeg(kPi), 180.0);
  EXPECT_NEAR(rotlab::degToRad(80.0), 1.3962634015954636, 1e-16);
  EXPECT_EQ(rotlab::kPi, kPi);
}

// wrapToPi: into (-pi, pi], exact for values already in range; -pi maps to +pi.
TEST(Angles, WrapToPi) {
  TestRng rng(90);
  for (int n = 0; n < 10000; ++n) {
    const double a = rng.uniform(-kPi, kPi);
    if (a == -kPi) continue;
    EXPECT_EQ(rotlab::wrapToPi(a), a);
    const double big = rng.uniform(-100, 100);
    const double w = rotlab::wrapToPi(big);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    EXPECT_NEAR(std::remainder(w - big, 2 * kPi), 0.0, 1e-13);
  }
  EXPECT_EQ(rotlab::wrapToPi(-kPi), kPi);
  EXPECT_EQ(rotlab::wrapToPi(kPi), kPi);
  EXPECT_EQ(rotlab::wrapToPi(0.0), 0.0);
  EXPECT_NEAR(rotlab::wrapToPi(3 * kPi), kPi, 1e-15);
  EXPECT_NEAR(rotlab::wrapToPi(2 * kPi + 0.5), 0.5, 1e-15);
}

// Around every k pi (k = -6..6), a few ulps either side: the result is in (-pi, pi] and
// differs from the input by a multiple of 2 pi: exactly the remainder modulo the double 2 pi
// (std::remainder is exact), with -pi mapped to +pi.
TEST(Angles, WrapToPiAtPeriodBoundaries) {
  for (int k = -6; k <= 6; ++k) {
    double a = k * kPi;
    for (int step = 0; step < 4; ++step) a = std::nextafter(a, -1e9);
    for (int step = 0; step < 9; ++step, a = std::nextafter(a, 1e9)) {
      const double w = rotlab::wrapToPi(a);
      EXPECT_GT(w, -kPi) << k << " " << a;
      EXPECT_LE(w, kPi) << k << " " << a;
      double r = std::remainder(a, 2 * kPi);
      if (r <= -kPi) r += 2 * kPi;
      EXPECT_EQ(w, r) << "k=" << k << " a=" << a;
    }
  }
}

// wrapTo180: exact remainder in degrees (540 -> 180 exactly, -180 -> 180).
TEST(Angles, WrapTo180) {
  EXPECT_EQ(rotlab::wrapTo180(540.0), 180.0);
  EXPECT_EQ(rotlab::wrapTo180(-180.0), 180.0);
  EXPECT_EQ(rotlab::wrapTo180(180.0), 180.0);
  EXPECT_EQ(rotlab::wrapTo180(-540.0), 180.0);
  EXPECT_EQ(rotlab::wrapTo180(360.0), 0.0);
  EXPECT_EQ(rotlab::wrapTo180(190.0), -170.0);
  EXPECT_EQ(rotlab::wrapTo180(-190.0), 170.0);
  EXPECT_EQ(rotlab::wrapTo180(70.85), 70.85);
  EXPECT_EQ(rotlab::wrapTo180(720.25), 0.25);  // 720.25 - 720 is exact in binary
  TestRng rng(91);
  for (int n = 0; n < 10000; ++n) {
    const double d = rng.uniform(-2000, 2000);
    const double w = rotlab::wrapTo180(d);
    EXPECT_GT(w, -180.0);
    EXPECT_LE(w, 180.0);
    EXPECT_EQ(std::remainder(w - d, 360.0), 0.0) << d;  // an exact multiple of 360 apart
  }
}

TEST(RotationType, FactoriesAndHelpers) {
  TestRng rng(92);
  for (int n = 0; n < 500; ++n) {
    const double phi = rng.uniform(-kPi, kPi);
    for (rotlab::Axis a : {rotlab::Axis::X, rotlab::Axis::Y, rotlab::Axis::Z}) {
      const rotlab::Rotation r = rotlab::Rotation::fromBasic(a, phi);
      EXPECT_LT(maxAbsDiff(r.matrix(), Eigen::AngleAxisd(phi, unitAxis(a)).toRotationMatrix()), 2e-15);
      EXPECT_NEAR(r.angleRad(), std::abs(phi), 1e-14);
      EXPECT_GE(r.quaternion().w, 0.0);
    }
    const Quaternion q = rng.unitQuaternion();
    const rotlab::Rotation r = rotlab::Rotation::fromQuaternion(q);
    EXPECT_TRUE(r.isApprox(rotlab::Rotation::fromQuaternion(-q)));
    EXPECT_FALSE(r.isApprox(rotlab::Rotation::fromQuaternion(Quaternion::fromAxisAngle({0, 1, 0}, 1e-6) * q)));
    EXPECT_TRUE(r.then(r.inverse()).isApprox(rotlab::Rotation::identity(), 1e-14));
    const rotlab::AxisAngle aa = r.axisAngle();
    EXPECT_LT(maxAbsDiff(r.rotationVector(), aa.axis * aa.angle_rad), 1e-14);
  }
  // factories validate: NaN / inf anywhere is an InputError, never a NaN rotation
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Mat3 bad(1.0);
  rotlab::set(bad, 1, 2, nan);
  EXPECT_THROW(rotlab::Rotation::fromMatrix(bad), rotlab::InputError);
  EXPECT_THROW(rotlab::Rotation::fromMatrixOrthonormalized(bad), rotlab::InputError);
  rotlab::set(bad, 1, 2, inf);
  EXPECT_THROW(rotlab::Rotation::fromMatrixOrthonormalized(bad), rotlab::InputError);
  EXPECT_THROW(rotlab::Rotation::fromEuler(rotlab::EulerSequence::parse("ZXZ"), {0.1, nan, 0.2}), rotlab::InputError);
  EXPECT_THROW(rotlab::Rotation::fromEuler(rotlab::EulerSequence::parse("xyz"), {inf, 0, 0}), rotlab::InputError);
  EXPECT_THROW(rotlab::Rotation::fromRotationVector({0, nan, 0}), rotlab::InputError);
  EXPECT_THROW(rotlab::Rotation::fromBasic(rotlab::Axis::X, nan), rotlab::InputError);
  EXPECT_THROW(rotlab::Rotation::fromAxisAngle({1, 0, 0}, inf), rotlab::InputError);
  EXPECT_EQ(rotlab::axisLetter(rotlab::Axis::Y), 'y');
  EXPECT_EQ(rotlab::axisVector(rotlab::Axis::Z), Vec3(0, 0, 1));
}

}  // namespace
