// Independent cross-check with Eigen (a second implementation, in the tests only):
// quaternion <-> matrix, Hamilton product, axis-angle, rotating vectors.
// Eigen::Quaterniond(w, x, y, z) takes w first; its coeffs() are x, y, z, w.

#include "test_support.hpp"

namespace {

using namespace rotlab_test;

constexpr int kCrosscheckSamples = 5000;

TEST(EigenCrossCheck, StorageOrderOfTheWrapper) {
  const Eigen::Quaterniond e = toEigen(Quaternion::fromWxyz(1, 2, 3, 4));
  EXPECT_EQ(e.w(), 1.0);
  EXPECT_EQ(e.coeffs()(0), 2.0);  // x first in coeffs()
  EXPECT_EQ(e.coeffs()(3), 1.0);  // w last
}

// Quaternion -> matrix: unit and non-unit (rotlab normalizes; Eigen's toRotationMatrix
// assumes unit, so Eigen is given the normalized one). 2e-15 on entries: entries up to 1 from
// sums of three products, each side a few ulps (1.1e-15 = 5 ulps of 0.5 seen).
TEST(EigenCrossCheck, QuaternionToMatrix) {
  TestRng rng(1001);
  for (int n = 0; n < kCrosscheckSamples; ++n) {
    const Quaternion q = n % 2 ? rng.unitQuaternion() : rng.anyQuaternion();
    const Eigen::Matrix3d ref = toEigen(q).normalized().toRotationMatrix();
    EXPECT_LT(maxAbsDiff(rotlab::quaternionToMatrix(q), ref), 2e-15) << str(q);
  }
}

// Matrix -> quaternion: Eigen's constructor from a rotation matrix (also Shepperd-like), up
// to sign; rotlab's is canonical (w >= 0).
TEST(EigenCrossCheck, MatrixToQuaternion) {
  TestRng rng(1002);
  for (int n = 0; n < kCrosscheckSamples; ++n) {
    const Eigen::Matrix3d m = toEigen(rng.unitQuaternion()).toRotationMatrix();
    const Quaternion got = rotlab::matrixToQuaternion(fromEigen(m));
    const Quaternion ref = fromEigen(Eigen::Quaterniond(m));
    EXPECT_LT(maxAbsDiffUpToSign(got, ref), 1e-15) << str(got) << " vs " << str(ref);
    EXPECT_GE(got.w, 0.0);
  }
  // 180 deg rotations (trace -1), where a trace-only method fails.
  for (const Eigen::Vector3d& u : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1),
                                   Eigen::Vector3d(1, 1, 1).normalized(), Eigen::Vector3d(-1, 2, 0.5).normalized()}) {
    const Eigen::Matrix3d m = Eigen::AngleAxisd(kPi, u).toRotationMatrix();
    const Quaternion got = rotlab::matrixToQuaternion(fromEigen(m));
    EXPECT_LT(maxAbsDiffUpToSign(got, fromEigen(Eigen::Quaterniond(m))), 1e-15);
    EXPECT_NEAR(std::abs(got.w), 0.0, 1e-16);
  }
}

// Shepperd's method is stable at every angle: near 180 deg (where w -> 0 and a trace-based
// formula divides by a tiny w) and near 0 the quaternion comes back to 2e-15 (a few ulps;
// the conditioning of matrix -> quaternion is 1 everywhere).
TEST(EigenCrossCheck, MatrixToQuaternionNear180AndNear0) {
  TestRng rng(1006);
  for (double off : {0.0, 1e-12, 1e-9, 1e-6, 1e-3}) {
    for (double angle : {kPi - off, off, -(kPi - off)}) {
      for (int n = 0; n < 200; ++n) {
        const Quaternion q = Quaternion::fromAxisAngle(rng.direction(), angle);
        const Eigen::Matrix3d m = toEigen(q).toRotationMatrix();
        const Quaternion got = rotlab::matrixToQuaternion(fromEigen(m));
        EXPECT_LT(maxAbsDiffUpToSign(got, q), 2e-15) << "angle " << angle << " " << str(q) << " got " << str(got);
      }
    }
  }
}

// The Hamilton product against Eigen's operator*, non-unit quaternions: relative 1e-15.
TEST(EigenCrossCheck, HamiltonProduct) {
  TestRng rng(1003);
  for (int n = 0; n < kCrosscheckSamples; ++n) {
    const Quaternion q = rng.anyQuaternion(), p = rng.anyQuaternion();
    const Quaternion ref = fromEigen(toEigen(q) * toEigen(p));
    EXPECT_LT(maxAbsDiffSigned(q * p, ref), 1e-15 * (1 + quatNorm(q) * quatNorm(p))) << str(q) << " " << str(p);
    EXPECT_EQ(q.conjugate(), fromEigen(toEigen(q).conjugate()));
    EXPECT_LT(maxAbsDiffSigned(q.inverse(), fromEigen(toEigen(q).inverse())), 2e-15 / quatNorm(q));
  }
}

// Axis-angle both ways against Eigen::AngleAxisd. Compared as rotation vectors axis * angle
// (unique for angles below pi), 1e-14.
TEST(EigenCrossCheck, AxisAngle) {
  TestRng rng(1004);
  for (int n = 0; n < kCrosscheckSamples; ++n) {
    const Vec3 axis = rng.direction() * rng.uniform(0.2, 5.0);
    const double angle = rng.uniform(-2 * kPi, 2 * kPi);
    const Eigen::AngleAxisd e(angle, toEigen(axis).normalized());
    EXPECT_LT(maxAbsDiff(rotlab::axisAngleToMatrixRodrigues(axis, angle), e.toRotationMatrix()), 2e-15);
    EXPECT_LT(maxAbsDiffUpToSign(Quaternion::fromAxisAngle(axis, angle), fromEigen(Eigen::Quaterniond(e))), 1e-15);

    const Quaternion q = rng.unitQuaternion();
    const Eigen::AngleAxisd back(toEigen(q));  // Eigen: angle in [0, pi] for unit q (atan2 based)
    const rotlab::AxisAngle got = rotlab::quaternionToAxisAngle(q);
    double e_angle = back.angle();
    Eigen::Vector3d e_axis = back.axis();
    if (e_angle > kPi) {  // Eigen 3.4 may return (2 pi - a) about -axis for w < 0
      e_angle = 2 * kPi - e_angle;
      e_axis = -e_axis;
    }
    EXPECT_LT((toEigen(got.axis) * got.angle_rad - e_axis * e_angle).cwiseAbs().maxCoeff(), 1e-14);
    const rotlab::AxisAngle gm = rotlab::matrixToAxisAngle(fromEigen(toEigen(q).toRotationMatrix()));
    EXPECT_LT((toEigen(gm.axis) * gm.angle_rad - e_axis * e_angle).cwiseAbs().maxCoeff(), 1e-14);
  }
}

// Rotating vectors and composing, against Eigen.
TEST(EigenCrossCheck, RotateAndCompose) {
  TestRng rng(1005);
  for (int n = 0; n < kCrosscheckSamples; ++n) {
    const Quaternion q = rng.unitQuaternion(), p = rng.unitQuaternion();
    const Vec3 v = rng.direction() * 3.0;
    const Vec3 ref = fromEigen(toEigen(q) * toEigen(v));
    EXPECT_LT(maxAbsDiff(q.rotate(v), ref), 1e-14);
    EXPECT_LT(maxAbsDiff(q.rotateBySandwich(v), ref), 1e-14);
    const rotlab::Rotation a = rotlab::Rotation::fromQuaternion(q), b = rotlab::Rotation::fromQuaternion(p);
    EXPECT_LT(maxAbsDiff((a * b).matrix(), (toEigen(q) * toEigen(p)).toRotationMatrix()), 1e-14);
    EXPECT_LT(maxAbsDiff(a.inverse().matrix(), toEigen(q).toRotationMatrix().transpose()), 2e-15);
  }
}

}  // namespace
