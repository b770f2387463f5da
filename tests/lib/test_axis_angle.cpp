// Rotation about an arbitrary axis (eq. (11)-(15)), axis-angle and rotation vectors (exp / log).

#include "test_support.hpp"

namespace {

using namespace rotlab_test;

Eigen::Matrix3d eigenAxisAngle(const Vec3& axis, double angle_rad) {
  return Eigen::AngleAxisd(angle_rad, toEigen(axis).normalized()).toRotationMatrix();
}

// Eq. (13)-(15): (r, s, t) orthonormal and right-handed (det (r s t) = +1, t = r x s), s as
// selected by eq. (13) when the smallest |component| is unique.
TEST(AxisBasis, Eq13to15_OrthonormalRightHandedAndAsSelected) {
  TestRng rng(13);
  for (int n = 0; n < 2000; ++n) {
    const Vec3 dir = rng.direction() * rng.uniform(0.1, 10.0);  // not unit on purpose
    const rotlab::OrthonormalBasis b = rotlab::completeToBasis(dir);
    const Eigen::Vector3d r = toEigen(b.r), s = toEigen(b.s), t = toEigen(b.t);
    EXPECT_LT((r - toEigen(dir).normalized()).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_NEAR(r.norm(), 1.0, 1e-15);
    EXPECT_NEAR(s.norm(), 1.0, 1e-15);
    EXPECT_NEAR(t.norm(), 1.0, 1e-15);
    EXPECT_NEAR(r.dot(s), 0.0, 1e-15);
    EXPECT_NEAR(r.dot(t), 0.0, 1e-15);
    EXPECT_NEAR(s.dot(t), 0.0, 1e-15);
    Eigen::Matrix3d m;
    m << r, s, t;  // columns
    EXPECT_NEAR(m.determinant(), 1.0, 1e-15);
    EXPECT_LT((t - r.cross(s)).cwiseAbs().maxCoeff(), 1e-15);  // eq. (15)
    // Eq. (13): the strictly smallest |component| is the zeroed one.
    const Eigen::Vector3d a = r.cwiseAbs();
    int smallest = 0;
    if (a(1) < a(smallest)) smallest = 1;
    if (a(2) < a(smallest)) smallest = 2;
    EXPECT_EQ(b.zeroed_component, smallest);
    EXPECT_EQ(s(smallest), 0.0);
    Eigen::Vector3d s_tilde;
    if (smallest == 0) s_tilde = {0, -r.z(), r.y()};
    if (smallest == 1) s_tilde = {-r.z(), 0, r.x()};
    if (smallest == 2) s_tilde = {-r.y(), r.x(), 0};
    EXPECT_LT((s - s_tilde.normalized()).cwiseAbs().maxCoeff(), 1e-15);  // eq. (14), same sign
  }
}

// Eq. (13) selects nothing when the two smallest |components| tie; rotlab takes the first
// (x before y before z). The exercise axis (1,1,1)/sqrt(3) is such a tie.
TEST(AxisBasis, Eq13_TieCasesAreDeterministic) {
  const Vec3 ex = Vec3(1, 1, 1) / std::sqrt(3.0);
  const rotlab::OrthonormalBasis b1 = rotlab::completeToBasis(ex);
  const rotlab::OrthonormalBasis b2 = rotlab::completeToBasis(ex);
  EXPECT_EQ(b1.zeroed_component, 0);
  EXPECT_TRUE(b1.s == b2.s && b1.t == b2.t && b1.r == b2.r);
  // case 1 of eq. (13): s~ = (0, -r_z, r_y) -> (0, -1, 1)/sqrt(2)
  EXPECT_LT(maxAbsDiff(b1.s, Vec3(0, -1, 1) / std::sqrt(2.0)), 1e-15);
  EXPECT_LT(maxAbsDiff(b1.t, glm::cross(b1.r, b1.s)), 1e-15);
  // |x| = |y| tie (smallest two): x zeroed. |y| = |z|: y zeroed. Axes of the frame too.
  EXPECT_EQ(rotlab::completeToBasis({1, 1, 2}).zeroed_component, 0);
  EXPECT_EQ(rotlab::completeToBasis({-1, 1, 2}).zeroed_component, 0);
  EXPECT_EQ(rotlab::completeToBasis({2, 1, -1}).zeroed_component, 1);
  EXPECT_EQ(rotlab::completeToBasis({1, 2, 1}).zeroed_component, 0);
  EXPECT_EQ(rotlab::completeToBasis({0, 0, 1}).zeroed_component, 0);
  EXPECT_EQ(rotlab::completeToBasis({1, 0, 0}).zeroed_component, 1);
  EXPECT_EQ(rotlab::completeToBasis({0, 1, 0}).zeroed_component, 0);
  for (const Vec3& v : {Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(1, 1, 2), Vec3(2, 1, -1)}) {
    const rotlab::OrthonormalBasis b = rotlab::completeToBasis(v);
    EXPECT_NEAR(glm::length(b.s), 1.0, 1e-15) << str(v);
    EXPECT_NEAR(glm::dot(b.r, b.s), 0.0, 1e-15) << str(v);
    EXPECT_LT(maxAbsDiff(b.t, glm::cross(b.r, b.s)), 1e-15) << str(v);
  }
}

// Eq. (11)-(12) made exact (M = (r s t) with columns r, s, t gives M R_x M^T) == Rodrigues
// == Eigen, R r = r, and R s = cos a s + sin a t (the right-hand rule about r). Tolerance
// 2e-15: three different sums of products of unit-size numbers.
TEST(AxisBasis, Eq11to12_BasisConstructionEqualsRodrigues) {
  TestRng rng(12);
  for (int n = 0; n < 2000; ++n) {
    const Vec3 axis = rng.direction() * rng.uniform(0.5, 3.0);
    const double alpha = rng.uniform(-2 * kPi, 2 * kPi);
    const Mat3 basis = rotlab::axisAngleToMatrixBasis(axis, alpha);
    const Mat3 rodrigues = rotlab::axisAngleToMatrixRodrigues(axis, alpha);
    EXPECT_LT(maxAbsDiff(basis, rodrigues), 2e-15);
    EXPECT_LT(maxAbsDiff(rodrigues, eigenAxisAngle(axis, alpha)), 2e-15);
    const rotlab::OrthonormalBasis b = rotlab::completeToBasis(axis);
    EXPECT_LT(maxAbsDiff(basis * b.r, b.r), 2e-15);
    EXPECT_LT(maxAbsDiff(basis * b.s, std::cos(alpha) * b.s + std::sin(alpha) * b.t), 2e-15);
  }
  // The exercise axis, which needs the tie-break.
  const Vec3 ex(1, 1, 1);
  EXPECT_LT(maxAbsDiff(rotlab::axisAngleToMatrixBasis(ex, rotlab::degToRad(80)), eigenAxisAngle(ex, rotlab::degToRad(80))),
            2e-15);
}

// The loose spot of eq. (12): with r, s, t as the COLUMNS of M, M^T R_x M is not the
// rotation about r (it is the one about M^T e_x); it is right when r, s, t are M's rows.
TEST(AxisBasis, Eq12_AsPrintedNeedsRowsNotColumns) {
  const Vec3 axis(0.3, -0.5, 0.8);
  const double alpha = 1.1;
  const rotlab::OrthonormalBasis b = rotlab::completeToBasis(axis);
  Eigen::Matrix3d m_cols;
  m_cols << toEigen(b.r), toEigen(b.s), toEigen(b.t);
  const Eigen::Matrix3d rx = Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d ref = eigenAxisAngle(axis, alpha);
  EXPECT_GT(maxAbsDiff(m_cols.transpose() * rx * m_cols, ref), 0.1);  // printed, columns: wrong
  const Eigen::Matrix3d m_rows = m_cols.transpose();
  EXPECT_LT(maxAbsDiff(m_rows.transpose() * rx * m_rows, ref), 2e-15);  // printed, rows: right
  EXPECT_LT(maxAbsDiff(rotlab::axisAngleToMatrixBasis(axis, alpha), ref), 2e-15);
}

TEST(AxisAngle, IdentityHasAxisXAndAngleZero) {
  const rotlab::AxisAngle aa = rotlab::quaternionToAxisAngle(Quaternion::identity());
  EXPECT_EQ(aa.angle_rad, 0.0);
  EXPECT_EQ(aa.axis, Vec3(1, 0, 0));
  const rotlab::AxisAngle am = rotlab::matrixToAxisAngle(Mat3(1.0));
  EXPECT_EQ(am.angle_rad, 0.0);
  EXPECT_EQ(am.axis, Vec3(1, 0, 0));
  const rotlab::AxisAngle neg = rotlab::quaternionToAxisAngle(Quaternion::fromWxyz(-1, 0, 0, 0));
  EXPECT_EQ(neg.angle_rad, 0.0);
  EXPECT_EQ(neg.axis, Vec3(1, 0, 0));
}

// Exactly 180 deg: axis and -axis are the same rotation; the canonical one has its first
// non-zero component positive. Quaternions with w = 0 exactly; matrices built from them.
TEST(AxisAngle, Exactly180DegreesHasCanonicalAxis) {
  struct Case {
    Quaternion q;
    Vec3 axis;
  };
  const double s3 = 1.0 / std::sqrt(3.0);
  const Case cases[] = {
      {Quaternion::fromWxyz(0, 1, 0, 0), {1, 0, 0}},     {Quaternion::fromWxyz(0, -1, 0, 0), {1, 0, 0}},
      {Quaternion::fromWxyz(0, 0, -1, 0), {0, 1, 0}},    {Quaternion::fromWxyz(0, 0, 0, -1), {0, 0, 1}},
      {Quaternion::fromWxyz(0, -0.6, 0.8, 0), {0.6, -0.8, 0}}, {Quaternion::fromWxyz(0, 0, -0.6, 0.8), {0, 0.6, -0.8}},
      {Quaternion::fromWxyz(0, -s3, -s3, -s3), {s3, s3, s3}},
  };
  for (const Case& c : cases) {
    const rotlab::AxisAngle aq = rotlab::quaternionToAxisAngle(c.q);
    EXPECT_NEAR(aq.angle_rad, kPi, 1e-15) << str(c.q);
    EXPECT_LT(maxAbsDiff(aq.axis, c.axis), 1e-15) << str(c.q) << " got " << str(aq.axis);
    // The matrix 2 u u^T - I, written out here.
    const Eigen::Vector3d u = toEigen(c.axis);
    const Eigen::Matrix3d m = 2.0 * u * u.transpose() - Eigen::Matrix3d::Identity();
    const rotlab::AxisAngle am = rotlab::matrixToAxisAngle(fromEigen(m));
    EXPECT_NEAR(am.angle_rad, kPi, 1e-15) << str(c.q);
    EXPECT_LT(maxAbsDiff(am.axis, c.axis), 1e-15) << str(c.q) << " got " << str(am.axis);
  }
}

TEST(AxisAngle, ZeroOrNonFiniteAxisThrows) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(rotlab::axisAngleToMatrixRodrigues({0, 0, 0}, 1.0), rotlab::InputError);
  EXPECT_THROW(rotlab::axisAngleToMatrixRodrigues({nan, 0, 1}, 1.0), rotlab::InputError);
  EXPECT_THROW(rotlab::axisAngleToMatrixRodrigues({1, 0, 0}, inf), rotlab::InputError);
  EXPECT_THROW(Quaternion::fromAxisAngle({0, 0, 0}, 1.0), rotlab::InputError);
  EXPECT_THROW(Quaternion::fromAxisAngle({0, inf, 0}, 1.0), rotlab::InputError);
  EXPECT_THROW(Quaternion::fromAxisAngle({0, 0, 1}, nan), rotlab::InputError);
  EXPECT_THROW(rotlab::Rotation::fromAxisAngle({0, 0, 0}, 1.0), rotlab::InputError);
  EXPECT_THROW(rotlab::axisAngleToMatrixBasis({0, 0, 0}, 1.0), rotlab::InputError);
}

// Round trip through axis-angle: the angle lands in [0, pi], the axis is unit, and the
// rotation is the same (1e-14 on quaternion components; the angle from atan2 is accurate at
// every angle, so 1e-14 on the angle against our own 2 atan2(|v|, |w|)).
TEST(AxisAngle, RoundTripRandom) {
  TestRng rng(14);
  for (int n = 0; n < 5000; ++n) {
    const Quaternion q = rng.unitQuaternion();
    const rotlab::AxisAngle aa = rotlab::quaternionToAxisAngle(q);
    EXPECT_GE(aa.angle_rad, 0.0);
    EXPECT_LE(aa.angle_rad, kPi);
    EXPECT_NEAR(glm::length(aa.axis), 1.0, 1e-15);
    EXPECT_NEAR(aa.angle_rad, rotationAngleOf(q), 1e-14);
    EXPECT_LT(maxAbsDiffUpToSign(Quaternion::fromAxisAngle(aa.axis, aa.angle_rad), q), 1e-14) << str(q);
    const Eigen::Matrix3d m = toEigen(q).toRotationMatrix();
    const rotlab::AxisAngle am = rotlab::matrixToAxisAngle(fromEigen(m));
    EXPECT_NEAR(am.angle_rad, aa.angle_rad, 1e-14);
    EXPECT_LT(maxAbsDiff(eigenAxisAngle(am.axis, am.angle_rad), m), 1e-14);
  }
}

// Eq. (34): fromAxisAngle is (cos(a/2), sin(a/2) r) - the half angle.
TEST(AxisAngle, Eq34_HalfAngleQuaternion) {
  TestRng rng(34);
  for (int n = 0; n < 1000; ++n) {
    const Vec3 r = rng.direction();
    const double a = rng.uniform(-2 * kPi, 2 * kPi);
    const Quaternion q = Quaternion::fromAxisAngle(3.0 * r, a);
    EXPECT_NEAR(q.w, std::cos(a / 2), 1e-15);
    EXPECT_LT(maxAbsDiff(q.vector(), std::sin(a / 2) * r), 1e-15);
  }
}

// ---- rotation vectors ----

/// exp of a rotation vector in long double, the reference for small angles.
struct LongQuat {
  long double w, x, y, z;
};
LongQuat expLong(const Vec3& v) {
  const long double x = v.x, y = v.y, z = v.z;
  const long double n = std::sqrt(x * x + y * y + z * z);
  if (n == 0.0L) return {1.0L, 0.0L, 0.0L, 0.0L};
  const long double s = std::sin(n / 2) / n;
  return {std::cos(n / 2), s * x, s * y, s * z};
}

TEST(RotationVector, ExpLogRoundTrip) {
  TestRng rng(15);
  for (int n = 0; n < 5000; ++n) {
    const Vec3 w = rng.direction() * rng.uniform(0.0, kPi * 0.999);
    const Quaternion q = rotlab::rotationVectorToQuaternion(w);
    EXPECT_NEAR(quatNorm(q), 1.0, 1e-15);
    const Vec3 back = rotlab::quaternionToRotationVector(q);
    EXPECT_LT(maxAbsDiff(back, w), 1e-14) << str(w);
    // And against Eigen's angle-axis.
    const double angle = glm::length(w);
    if (angle > 0) {
      EXPECT_LT(maxAbsDiffUpToSign(q, fromEigen(Eigen::Quaterniond(Eigen::AngleAxisd(angle, toEigen(w / angle))))),
                1e-15);
    }
  }
}

// Small angles: relative error of exp and log against a long double reference, down to
// 1e-300 rad (a sin(x)/x evaluated naively would lose digits or divide 0 by 0). Tolerance 4 ulp
// relative to the largest component.
TEST(RotationVector, SmallAngleAccuracyVsLongDouble) {
  TestRng rng(16);
  for (double len : {1e-2, 1e-4, 1e-6, 1e-8, 1e-9, 1e-10, 1e-12, 1e-15, 1e-20, 1e-100, 1e-300}) {
    for (int n = 0; n < 50; ++n) {
      const Vec3 w = rng.direction() * len;
      const Quaternion q = rotlab::rotationVectorToQuaternion(w);
      const LongQuat ref = expLong(w);
      const long double vmax = std::max({std::abs(ref.x), std::abs(ref.y), std::abs(ref.z)});
      EXPECT_NEAR(q.w, static_cast<double>(ref.w), 2.3e-16) << len;
      EXPECT_LE(std::abs(q.x - ref.x), 9e-16L * vmax) << len;
      EXPECT_LE(std::abs(q.y - ref.y), 9e-16L * vmax) << len;
      EXPECT_LE(std::abs(q.z - ref.z), 9e-16L * vmax) << len;
      // log of the (double-rounded) reference quaternion gives back w to 4 ulp relative.
      const Quaternion qr = Quaternion::fromWxyz(static_cast<double>(ref.w), static_cast<double>(ref.x),
                                                 static_cast<double>(ref.y), static_cast<double>(ref.z));
      const Vec3 back = rotlab::quaternionToRotationVector(qr);
      EXPECT_LE(maxAbsDiff(back, w), 9e-16 * len) << len << " got " << str(back) << " want " << str(w);
    }
  }
  const Quaternion zero = rotlab::rotationVectorToQuaternion({0, 0, 0});
  EXPECT_EQ(zero.w, 1.0);
  EXPECT_EQ(zero.x, 0.0);
  EXPECT_EQ(zero.y, 0.0);
  EXPECT_EQ(zero.z, 0.0);
  EXPECT_EQ(rotlab::quaternionToRotationVector(Quaternion::identity()), Vec3(0, 0, 0));
}

// At pi the log has |omega| = pi (either sign of the axis is the same rotation).
TEST(RotationVector, AtPi) {
  for (const Vec3& u : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, -1), Vec3(1, 1, 1) / std::sqrt(3.0), Vec3(0.6, 0, -0.8)}) {
    const Vec3 w = kPi * u;
    const Quaternion q = rotlab::rotationVectorToQuaternion(w);
    EXPECT_NEAR(q.w, 0.0, 4e-16);  // cos(|w|/2) with |w| = pi (1 +- eps): a few 1e-16
    const Vec3 back = rotlab::quaternionToRotationVector(q);
    EXPECT_NEAR(glm::length(back), kPi, 1e-15) << str(u);
    EXPECT_LT(std::min(maxAbsDiff(back, w), maxAbsDiff(back, -w)), 1e-15) << str(u) << " got " << str(back);
    // Exactly w = 0: still pi, canonical sign (first non-zero component of q positive).
    const Quaternion exact = Quaternion::fromWxyz(0, -u.x, -u.y, -u.z);
    const Vec3 be = rotlab::quaternionToRotationVector(exact);
    EXPECT_NEAR(glm::length(be), kPi, 1e-15);
    const Quaternion c = exact.canonical();
    EXPECT_LT(maxAbsDiff(be, kPi * c.vector()), 1e-15) << str(u) << " got " << str(be);
  }
}

TEST(RotationVector, NonFiniteThrows) {
  EXPECT_THROW(rotlab::rotationVectorToQuaternion({std::numeric_limits<double>::quiet_NaN(), 0, 0}), rotlab::InputError);
  EXPECT_THROW(rotlab::rotationVectorToQuaternion({0, std::numeric_limits<double>::infinity(), 0}), rotlab::InputError);
}

// Beyond pi the rotation vector of the same rotation is the shorter one (|omega| <= pi).
TEST(RotationVector, LongVectorsWrapToAtMostPi) {
  const Vec3 w = Vec3(0, 0, 1) * (1.5 * kPi);  // 270 deg about z == 90 deg about -z
  const Vec3 back = rotlab::quaternionToRotationVector(rotlab::rotationVectorToQuaternion(w));
  EXPECT_LT(maxAbsDiff(back, Vec3(0, 0, -kPi / 2)), 1e-15) << str(back);
}

}  // namespace
