// Interpolation: eq. (39) lerped matrices, eq. (40)-(42) the lecture's slerp, the usual
// slerp, nlerp, angular distance and velocity, and the keyframe spline.

#include "test_support.hpp"

namespace {

using namespace rotlab_test;
using rotlab::ShortestPath;

/// Angle between two unit quaternions on S^3 (not up to sign), stable at every angle.
double arc4(const Quaternion& a, const Quaternion& b) {
  return 2.0 * std::atan2(quatNorm(a - b), quatNorm(a + b));
}

/// Distance of unit quaternion s from the plane span{q1, q2} (a great circle of S^3).
double offGreatCircle(const Quaternion& s, const Quaternion& q1, const Quaternion& q2) {
  Eigen::Vector4d e1(q1.w, q1.x, q1.y, q1.z), e2(q2.w, q2.x, q2.y, q2.z), v(s.w, s.x, s.y, s.z);
  e1.normalize();
  e2 = (e2 - e2.dot(e1) * e1).normalized();
  return (v - v.dot(e1) * e1 - v.dot(e2) * e2).norm();
}

// Eq. (39): (1 - t) R0 + t R1 leaves SO(3). With Q = R0^T R1 a rotation by theta about u,
// M^T M - I = 2 t (1-t) (1 - cos theta) (u u^T - I), whose Frobenius norm is
// 2 sqrt(2) t (1-t) (1 - cos theta); det M = (1-t)^2 + t^2 + 2 t (1-t) cos theta.
// Derived in the test; relative tolerance 1e-12. Exact at t = 0 and 1.
TEST(Interpolation, Eq39_LerpedMatrixLeavesSO3) {
  TestRng rng(39);
  for (int n = 0; n < 500; ++n) {
    const Quaternion q0 = rng.unitQuaternion(), q1 = rng.unitQuaternion();
    const Mat3 r0 = rotlab::quaternionToMatrix(q0), r1 = rotlab::quaternionToMatrix(q1);
    const double theta = rotationAngleOf(q0.conjugate() * q1);
    for (double t : {0.1, 0.25, 0.5, 0.9}) {
      const rotlab::LerpedMatrix l = rotlab::lerpMatrices(r0, r1, t);
      const double expected_err = 2 * std::sqrt(2.0) * t * (1 - t) * (1 - std::cos(theta));
      const double expected_det = (1 - t) * (1 - t) + t * t + 2 * t * (1 - t) * std::cos(theta);
      EXPECT_NEAR(l.orthogonality_error, expected_err, 1e-12 * (1 + expected_err));
      EXPECT_NEAR(l.determinant, expected_det, 1e-12);
      EXPECT_NEAR(rotlab::orthogonalityError(l.matrix), expected_err, 1e-12 * (1 + expected_err));
      if (theta > 1e-3) {
        EXPECT_GT(l.orthogonality_error, 1e-8);
        EXPECT_FALSE(rotlab::isRotation(l.matrix, 1e-8));
      }
      EXPECT_LT(maxAbsDiff(l.matrix, (1 - t) * toEigen(r0) + t * toEigen(r1)), 1e-15);
    }
    const rotlab::LerpedMatrix at0 = rotlab::lerpMatrices(r0, r1, 0.0), at1 = rotlab::lerpMatrices(r0, r1, 1.0);
    EXPECT_EQ(maxAbsDiff(at0.matrix, r0), 0.0);
    EXPECT_EQ(maxAbsDiff(at1.matrix, r1), 0.0);
    // R0 and R1 themselves carry ~1e-15 of rounding (quaternionToMatrix): 4e-15
    EXPECT_LT(at0.orthogonality_error, 4e-15);
    EXPECT_LT(at1.orthogonality_error, 4e-15);
  }
  // The classic example: halfway between identity and 180 deg about z is diag(0, 0, 1).
  const rotlab::LerpedMatrix half = rotlab::lerpMatrices(Mat3(1.0), rotlab::quaternionToMatrix(Quaternion::fromWxyz(0, 0, 0, 1)), 0.5);
  EXPECT_NEAR(half.determinant, 0.0, 1e-15);
  EXPECT_NEAR(half.orthogonality_error, std::sqrt(2.0), 1e-15);
}

// Eq. (41)-(42): s(q1, q2, 1) = q1 and s(q1, q2, 0) = q2 - literally, with the sign, when
// taken literally (ShortestPath::No); up to sign with the shortest-path choice.
TEST(Interpolation, Eq41to42_LectureSlerpEndpoints) {
  TestRng rng(41);
  for (int n = 0; n < 2000; ++n) {
    const Quaternion q1 = rng.unitQuaternion(), q2 = rng.unitQuaternion();
    EXPECT_LT(maxAbsDiffSigned(rotlab::slerpLecture(q1, q2, 1.0, ShortestPath::No), q1), 1e-15);
    EXPECT_LT(maxAbsDiffSigned(rotlab::slerpLecture(q1, q2, 0.0, ShortestPath::No), q2), 1e-15);
    EXPECT_LT(maxAbsDiffUpToSign(rotlab::slerpLecture(q1, q2, 1.0, ShortestPath::Yes), q1), 1e-15);
    EXPECT_LT(maxAbsDiffSigned(rotlab::slerpLecture(q1, q2, 0.0, ShortestPath::Yes), q2), 1e-15);
  }
}

// Eq. (40): (q1 q2^-1)^t q2 with D = q1 q2^-1 = (cos phi, sin phi u): the path rotates about
// the fixed axis u at the constant world angular velocity 2 phi u, stays on the great circle
// through q1 and q2, and covers equal arcs phi dt in equal times.
TEST(Interpolation, Eq40_LectureSlerpConstantSpeedOnGreatCircle) {
  TestRng rng(40);
  for (int n = 0; n < 300; ++n) {
    const Quaternion q1 = rng.unitQuaternion(), q2 = rng.unitQuaternion();
    const Quaternion d = q1 * q2.inverse();
    const double phi = std::atan2(glm::length(d.vector()), d.w);  // in [0, pi]
    const Vec3 u = glm::normalize(d.vector());
    const Vec3 omega_expected = 2 * phi * u;
    const int steps = 20;
    const double dt = 1.0 / steps;
    for (int k = 0; k < steps; ++k) {
      const Quaternion a = rotlab::slerpLecture(q1, q2, k * dt, ShortestPath::No);
      const Quaternion b = rotlab::slerpLecture(q1, q2, (k + 1) * dt, ShortestPath::No);
      EXPECT_NEAR(quatNorm(a), 1.0, 1e-15);
      EXPECT_NEAR(arc4(a, b), phi * dt, 1e-13);
      EXPECT_LT(offGreatCircle(a, q1, q2), 1e-14);
      EXPECT_LT(maxAbsDiff(rotlab::angularVelocity(a, b, dt), omega_expected), 1e-11)
          << "k=" << k << " got " << str(rotlab::angularVelocity(a, b, dt)) << " want " << str(omega_expected);
      // the literal formula of eq. (40), evaluated here with the power of the polar form
      const double t = k * dt;
      const Quaternion dt_pow = Quaternion::fromScalarVector(std::cos(phi * t), std::sin(phi * t) * u);
      EXPECT_LT(maxAbsDiffSigned(a, dt_pow * q2), 1e-14);
    }
  }
}

// ShortestPath::No can take the long arc: q2 = identity, q1 = -(60 deg about z), i.e. the
// same rotation with w < 0. Literally, D = q1 has phi = 150 deg about -z, so halfway is a
// rotation by 150 deg about -z (the 300 deg way round); the shortest path gives 30 deg about +z.
TEST(Interpolation, Eq40_NoShortestPathTakesLongArc) {
  const Quaternion q60 = Quaternion::fromAxisAngle({0, 0, 1}, kPi / 3);
  const Quaternion q1 = -q60, q2 = Quaternion::identity();
  const Quaternion lit = rotlab::slerpLecture(q1, q2, 0.5, ShortestPath::No);
  const Quaternion shortest = rotlab::slerpLecture(q1, q2, 0.5, ShortestPath::Yes);
  EXPECT_LT(maxAbsDiffUpToSign(lit, Quaternion::fromAxisAngle({0, 0, -1}, rotlab::degToRad(150))), 1e-15) << str(lit);
  EXPECT_LT(maxAbsDiffUpToSign(shortest, Quaternion::fromAxisAngle({0, 0, 1}, rotlab::degToRad(30))), 1e-15)
      << str(shortest);
  EXPECT_NEAR(rotlab::angularDistance(q2, lit), rotlab::degToRad(150), 1e-14);
  EXPECT_NEAR(rotlab::angularDistance(q2, shortest), rotlab::degToRad(30), 1e-14);
  // the usual slerp: the same choice, roles swapped
  EXPECT_LT(maxAbsDiffUpToSign(rotlab::slerp(q2, q1, 0.5, ShortestPath::No), lit), 1e-15);
  EXPECT_LT(maxAbsDiffUpToSign(rotlab::slerp(q2, q1, 0.5, ShortestPath::Yes), shortest), 1e-15);
}

// The usual slerp(q0, q1, t) runs from q0 to q1: it is the lecture's form with the roles
// swapped, s(q1, q0, t), for either shortest-path setting. Two different evaluations of the
// same curve (sines vs power), so 1e-13.
TEST(Interpolation, StandardSlerpMatchesLectureFormRolesSwapped) {
  TestRng rng(42);
  for (int n = 0; n < 1000; ++n) {
    const Quaternion q0 = rng.unitQuaternion(), q1 = rng.unitQuaternion();
    for (double t : {0.0, 0.1, 0.33, 0.5, 0.8, 1.0}) {
      for (ShortestPath sp : {ShortestPath::No, ShortestPath::Yes}) {
        const Quaternion a = rotlab::slerp(q0, q1, t, sp);
        const Quaternion b = rotlab::slerpLecture(q1, q0, t, sp);
        EXPECT_LT(maxAbsDiffSigned(a, b), 1e-13) << "t=" << t << " " << str(a) << " vs " << str(b);
      }
    }
    EXPECT_LT(maxAbsDiffSigned(rotlab::slerp(q0, q1, 0.0), q0), 1e-15);
    EXPECT_LT(maxAbsDiffUpToSign(rotlab::slerp(q0, q1, 1.0), q1), 1e-15);
    // shortest path: the total angle is the rotation angle between them (<= pi)
    const Quaternion mid = rotlab::slerp(q0, q1, 0.5, ShortestPath::Yes);
    EXPECT_NEAR(rotlab::angularDistance(q0, mid), rotlab::angularDistance(q0, q1) / 2, 1e-13);
  }
  // nearly equal quaternions: no 0/0
  const Quaternion q = rng.unitQuaternion();
  const Quaternion p = Quaternion::fromAxisAngle({1, 0, 0}, 1e-12) * q;
  const Quaternion m = rotlab::slerp(q, p, 0.5);
  EXPECT_TRUE(m.isFinite());
  EXPECT_LT(maxAbsDiffUpToSign(m, Quaternion::fromAxisAngle({1, 0, 0}, 0.5e-12) * q), 1e-15);
  EXPECT_LT(maxAbsDiffSigned(rotlab::slerp(q, q, 0.3), q), 1e-15);
}

// nlerp stays on the same great arc as slerp (between q0 and q1), unit length, and meets
// slerp at 0, 1/2 and 1 (by symmetry), but not at constant speed.
TEST(Interpolation, NlerpOnSameArcAsSlerp) {
  TestRng rng(43);
  for (int n = 0; n < 1000; ++n) {
    const Quaternion q0 = rng.unitQuaternion();
    Quaternion q1 = rng.unitQuaternion();
    if (rotlab::dot(q0, q1) < 0) q1 = -q1;  // compare on the short arc
    const double total = arc4(q0, q1);
    for (double t : {0.1, 0.3, 0.5, 0.7, 0.95}) {
      const Quaternion l = rotlab::nlerp(q0, q1, t);
      EXPECT_NEAR(quatNorm(l), 1.0, 1e-15);
      EXPECT_LT(offGreatCircle(l, q0, q1), 1e-14);
      EXPECT_NEAR(arc4(q0, l) + arc4(l, q1), total, 1e-13);  // between them
    }
    EXPECT_LT(maxAbsDiffSigned(rotlab::nlerp(q0, q1, 0.5), rotlab::slerp(q0, q1, 0.5)), 1e-14);
    EXPECT_LT(maxAbsDiffSigned(rotlab::nlerp(q0, q1, 0.0), q0), 1e-15);
    EXPECT_LT(maxAbsDiffSigned(rotlab::nlerp(q0, q1, 1.0), q1), 1e-15);
  }
  // not constant speed: at t = 1/4 over a 160 deg (4D) arc nlerp lags slerp visibly
  const Quaternion a = Quaternion::identity(), b = Quaternion::fromAxisAngle({0, 1, 0}, rotlab::degToRad(160));
  EXPECT_GT(std::abs(arc4(a, rotlab::nlerp(a, b, 0.25)) - arc4(a, rotlab::slerp(a, b, 0.25))), 1e-3);
}

// angularDistance: symmetric, equals the rotation angle of a^-1 b computed here, in [0, pi],
// the same for matrices, and up to sign of the quaternions.
TEST(Interpolation, AngularDistance) {
  TestRng rng(44);
  for (int n = 0; n < 2000; ++n) {
    const Quaternion a = rng.unitQuaternion(), b = rng.unitQuaternion();
    const double d = rotlab::angularDistance(a, b);
    EXPECT_NEAR(d, rotlab::angularDistance(b, a), 1e-15);
    EXPECT_NEAR(d, rotationAngleOf(a.inverse() * b), 1e-14);
    EXPECT_NEAR(d, rotlab::angularDistance(-a, b), 1e-15);
    EXPECT_GE(d, 0.0);
    EXPECT_LE(d, kPi);
    const Eigen::Matrix3d ma = toEigen(a).toRotationMatrix(), mb = toEigen(b).toRotationMatrix();
    EXPECT_NEAR(rotlab::angularDistance(fromEigen(ma), fromEigen(mb)), Eigen::AngleAxisd(ma.transpose() * mb).angle(),
                1e-13);
  }
  EXPECT_EQ(rotlab::angularDistance(Quaternion::identity(), Quaternion::identity()), 0.0);
  EXPECT_NEAR(rotlab::angularDistance(Quaternion::identity(), Quaternion::fromWxyz(0, 0, 1, 0)), kPi, 1e-15);
  // tiny angles stay accurate (atan2 form, not acos of a dot product)
  const Quaternion t = Quaternion::fromAxisAngle({0, 0, 1}, 1e-10);
  EXPECT_NEAR(rotlab::angularDistance(Quaternion::identity(), t), 1e-10, 1e-24);
}

// angularVelocity: a constant rotation rate omega about a fixed axis sampled dt apart gives
// omega back; world frame (q_next q_prev*).
TEST(Interpolation, AngularVelocityOfConstantRotation) {
  TestRng rng(45);
  for (int n = 0; n < 500; ++n) {
    const Vec3 omega = rng.direction() * rng.uniform(0.1, 5.0);
    const Quaternion q0 = rng.unitQuaternion();
    const double dt = 0.01;
    const Quaternion q1 = rotlab::rotationVectorToQuaternion(omega * dt) * q0;
    EXPECT_LT(maxAbsDiff(rotlab::angularVelocity(q0, q1, dt), omega), 1e-12);
    EXPECT_LT(maxAbsDiff(rotlab::angularVelocity(q0, -q1, dt), omega), 1e-12);  // sign of q irrelevant
  }
}

// slerp's angular velocity is constant (the usual slerp too).
TEST(Interpolation, SlerpAngularVelocityConstant) {
  TestRng rng(46);
  for (int n = 0; n < 200; ++n) {
    const Quaternion q0 = rng.unitQuaternion(), q1 = rng.unitQuaternion();
    const double dt = 0.05;
    const Vec3 w0 = rotlab::angularVelocity(rotlab::slerp(q0, q1, 0), rotlab::slerp(q0, q1, dt), dt);
    for (double t = dt; t < 1 - dt / 2; t += dt)
      EXPECT_LT(maxAbsDiff(rotlab::angularVelocity(rotlab::slerp(q0, q1, t), rotlab::slerp(q0, q1, t + dt), dt), w0), 1e-11);
    // magnitude: the rotation angle between q0 and q1 over unit time
    EXPECT_NEAR(glm::length(w0), rotlab::angularDistance(q0, q1), 1e-11);
  }
}

TEST(Interpolation, LerpEulerAngles) {
  const rotlab::EulerAnglesRad a{0.1, -0.2, 3.0}, b{1.1, 0.8, -3.0};
  const rotlab::EulerAnglesRad m = rotlab::lerpEulerAngles(a, b, 0.25);
  EXPECT_NEAR(m[0], 0.35, 1e-15);
  EXPECT_NEAR(m[1], 0.05, 1e-15);
  EXPECT_NEAR(m[2], 1.5, 1e-15);  // no wrapping, on purpose (comparison only)
}

// ---- the keyframe spline ----

std::vector<Quaternion> someKeys(std::uint64_t seed, int count) {
  TestRng rng(seed);
  std::vector<Quaternion> keys{rng.unitQuaternion()};
  for (int i = 1; i < count; ++i) {
    // moderate steps (up to ~100 deg) like keyframes of an animation; random signs
    const Quaternion step = Quaternion::fromAxisAngle(rng.direction(), rng.uniform(0.2, 1.8));
    Quaternion k = step * keys.back();
    if (i % 3 == 0) k = -k;
    keys.push_back(k);
  }
  return keys;
}

TEST(QuaternionSpline, PassesThroughKeys) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const std::vector<Quaternion> keys = someKeys(seed, 6);
    const rotlab::QuaternionSpline spline(keys);
    EXPECT_EQ(spline.keyCount(), keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i) {
      const Quaternion q = spline.evaluate(static_cast<double>(i));
      EXPECT_NEAR(quatNorm(q), 1.0, 1e-14);
      EXPECT_LT(maxAbsDiffUpToSign(q, keys[i]), 1e-14) << "key " << i;
    }
    for (double u = 0; u <= 5.0; u += 0.01) EXPECT_NEAR(quatNorm(spline.evaluate(u)), 1.0, 1e-14);
  }
  // one key: constant
  const rotlab::QuaternionSpline one({Quaternion::fromAxisAngle({1, 0, 0}, 0.3)});
  EXPECT_LT(maxAbsDiffUpToSign(one.evaluate(0.0), Quaternion::fromAxisAngle({1, 0, 0}, 0.3)), 1e-15);
}

TEST(QuaternionSpline, RejectsBadKeys) {
  EXPECT_THROW(rotlab::QuaternionSpline(std::vector<Quaternion>{}), rotlab::InputError);
  EXPECT_THROW(rotlab::QuaternionSpline({Quaternion::identity(), Quaternion::fromWxyz(0, 0, 0, 0)}), rotlab::InputError);
  EXPECT_THROW(rotlab::QuaternionSpline({Quaternion::fromWxyz(1, std::numeric_limits<double>::quiet_NaN(), 0, 0)}),
               rotlab::InputError);
}

// Continuity (C0) and continuity of the first derivative (C1) at the interior keys, by
// finite differences of the world angular velocity. With h = 1e-5 a smooth curve's one-sided
// difference quotients differ by O(h |q''|) ~ 1e-4; a kink (piecewise slerp) differs by O(1),
// and this test shows the metric does tell the two apart.
TEST(QuaternionSpline, ContinuousWithContinuousFirstDerivative) {
  const double h = 1e-5;
  for (std::uint64_t seed : {4u, 5u, 6u}) {
    const std::vector<Quaternion> keys = someKeys(seed, 6);
    const rotlab::QuaternionSpline spline(keys);
    for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
      const double u = static_cast<double>(i);
      const Quaternion left = spline.evaluate(u - h), mid = spline.evaluate(u), right = spline.evaluate(u + h);
      // C0: values just either side of the key are close (up to sign)
      EXPECT_LT(maxAbsDiffUpToSign(spline.evaluate(u - 1e-10), spline.evaluate(u + 1e-10)), 1e-8);
      const Vec3 w_left = rotlab::angularVelocity(left, mid, h);
      const Vec3 w_right = rotlab::angularVelocity(mid, right, h);
      EXPECT_LT(maxAbsDiff(w_left, w_right), 1e-3)
          << "seed " << seed << " key " << i << ": " << str(w_left) << " vs " << str(w_right);
      EXPECT_GT(glm::length(w_left), 0.05);  // the curve does move there

      // the same metric on piecewise slerp through the same keys shows a kink
      auto piecewise = [&](double v) {
        const std::size_t seg = std::min<std::size_t>(static_cast<std::size_t>(v), keys.size() - 2);
        return rotlab::slerp(keys[seg], keys[seg + 1], v - static_cast<double>(seg));
      };
      const Vec3 p_left = rotlab::angularVelocity(piecewise(u - h), piecewise(u), h);
      const Vec3 p_right = rotlab::angularVelocity(piecewise(u), piecewise(u + h), h);
      EXPECT_GT(maxAbsDiff(p_left, p_right), 1e-2) << "the check would not notice a kink";
    }
  }
}

}  // namespace
