// Quaternions, eq. (16)-(38) and the "Quaternions - Rules" slide, as property tests over
// random quaternions (non-unit too: the rules hold in all of H).

#include "test_support.hpp"

namespace {

using namespace rotlab_test;

// Products of quaternions with components in [-2, 2]: rounding relative to the magnitudes
// involved, a few ulps of n(q) n(p) (n(r)); 1e-14 relative is ~45 ulps of headroom.
double tol(double scale) { return 1e-14 * (1.0 + scale); }

constexpr int kQuaternionSamples = 2000;

TEST(QuaternionBasics, Eq16_ScalarAndVectorPartsRealPure) {
  const Quaternion q = Quaternion::fromWxyz(1, 2, 3, 4);
  EXPECT_EQ(q.scalar(), 1.0);
  EXPECT_EQ(q.vector(), Vec3(2, 3, 4));
  EXPECT_EQ(Quaternion::fromScalarVector(1, {2, 3, 4}), q);
  EXPECT_EQ(Quaternion::pure({2, 3, 4}), Quaternion::fromWxyz(0, 2, 3, 4));
  EXPECT_TRUE(Quaternion::fromWxyz(5, 0, 0, 0).isReal());
  EXPECT_FALSE(q.isReal());
  EXPECT_TRUE(Quaternion::pure({1, 2, 3}).isPureImaginary());
  EXPECT_FALSE(q.isPureImaginary());
  EXPECT_TRUE(Quaternion::fromWxyz(5, 1e-13, 0, 0).isReal(1e-12));
  EXPECT_FALSE(Quaternion::fromWxyz(5, 1e-11, 0, 0).isReal(1e-12));
  EXPECT_TRUE(Quaternion::fromWxyz(1e-13, 1, 0, 0).isPureImaginary(1e-12));
  EXPECT_TRUE(q.isFinite());
  EXPECT_FALSE(Quaternion::fromWxyz(1, std::numeric_limits<double>::quiet_NaN(), 0, 0).isFinite());
  EXPECT_FALSE(Quaternion::fromWxyz(1, 0, 0, std::numeric_limits<double>::infinity()).isFinite());
  // GLM's wrapper keeps w first in rotlab's naming.
  const Quaternion g = Quaternion::fromGlm(q.toGlm());
  EXPECT_EQ(g, q);
  EXPECT_EQ(q.toGlm().w, 1.0);
  EXPECT_EQ(q.toGlm().x, 2.0);
}

// Eq. (17)-(20): i^2 = j^2 = k^2 = -1, jk = -kj = i, ki = -ik = j, ij = -ji = k. Exact.
TEST(QuaternionBasics, Eq17to20_UnitsTable) {
  const Quaternion one = Quaternion::identity();
  const Quaternion i = Quaternion::fromWxyz(0, 1, 0, 0);
  const Quaternion j = Quaternion::fromWxyz(0, 0, 1, 0);
  const Quaternion k = Quaternion::fromWxyz(0, 0, 0, 1);
  EXPECT_EQ(i * i, -one);
  EXPECT_EQ(j * j, -one);
  EXPECT_EQ(k * k, -one);
  EXPECT_EQ(i * j * k, -one);  // the plaque on Broome Bridge
  EXPECT_EQ(j * k, i);
  EXPECT_EQ(k * j, -i);
  EXPECT_EQ(k * i, j);
  EXPECT_EQ(i * k, -j);
  EXPECT_EQ(i * j, k);
  EXPECT_EQ(j * i, -k);
}

// Eq. (21)-(22): component-wise sum and scalar product, exact.
TEST(QuaternionBasics, Eq21to22_SumAndScalarProduct) {
  TestRng rng(21);
  for (int n = 0; n < kQuaternionSamples; ++n) {
    const Quaternion q = rng.anyQuaternion(), p = rng.anyQuaternion();
    const double lambda = rng.uniform(-3, 3);
    EXPECT_EQ(q + p, Quaternion::fromWxyz(q.w + p.w, q.x + p.x, q.y + p.y, q.z + p.z));
    EXPECT_EQ(q - p, Quaternion::fromWxyz(q.w - p.w, q.x - p.x, q.y - p.y, q.z - p.z));
    EXPECT_EQ(-q, Quaternion::fromWxyz(-q.w, -q.x, -q.y, -q.z));
    EXPECT_EQ(lambda * q, Quaternion::fromWxyz(lambda * q.w, lambda * q.x, lambda * q.y, lambda * q.z));
    EXPECT_EQ(q * lambda, lambda * q);
  }
}

// Eq. (23)-(26) written out here, and the vector form (27) with Eigen's dot and cross.
TEST(QuaternionBasics, Eq23to27_HamiltonProductComponentwiseAndVectorForm) {
  TestRng rng(23);
  for (int n = 0; n < kQuaternionSamples; ++n) {
    const Quaternion q = rng.anyQuaternion(), p = rng.anyQuaternion();
    const Quaternion got = q * p;
    const double s = tol(quatNorm(q) * quatNorm(p));
    // (23)-(26) literally
    EXPECT_NEAR(got.w, q.w * p.w - q.x * p.x - q.y * p.y - q.z * p.z, s);
    EXPECT_NEAR(got.x, q.y * p.z - q.z * p.y + p.w * q.x + q.w * p.x, s);
    EXPECT_NEAR(got.y, q.z * p.x - q.x * p.z + p.w * q.y + q.w * p.y, s);
    EXPECT_NEAR(got.z, q.x * p.y - q.y * p.x + p.w * q.z + q.w * p.z, s);
    // (27): (q_s p_s - q_v . p_v, q_v x p_v + p_s q_v + q_s p_v)
    const Eigen::Vector3d qv(q.x, q.y, q.z), pv(p.x, p.y, p.z);
    const Eigen::Vector3d vec = qv.cross(pv) + p.w * qv + q.w * pv;
    EXPECT_NEAR(got.w, q.w * p.w - qv.dot(pv), s);
    EXPECT_NEAR(got.x, vec.x(), s);
    EXPECT_NEAR(got.y, vec.y(), s);
    EXPECT_NEAR(got.z, vec.z(), s);
  }
}

// Remark after eq. (27): the Hamilton product is not commutative.
TEST(QuaternionBasics, Eq27_NotCommutative) {
  const Quaternion i = Quaternion::fromWxyz(0, 1, 0, 0), j = Quaternion::fromWxyz(0, 0, 1, 0);
  EXPECT_FALSE(i * j == j * i);
  TestRng rng(27);
  int differ = 0;
  for (int n = 0; n < 100; ++n) {
    const Quaternion q = rng.anyQuaternion(), p = rng.anyQuaternion();
    if (maxAbsDiffSigned(q * p, p * q) > 1e-3) ++differ;
    // but qp - pq = 2 (q_v x p_v): the difference is exactly the cross term of (27)
    const Quaternion d = q * p - p * q;
    const Vec3 c = 2.0 * glm::cross(q.vector(), p.vector());
    EXPECT_NEAR(d.w, 0.0, tol(quatNorm(q) * quatNorm(p)));
    EXPECT_LT(maxAbsDiff(d.vector(), c), tol(quatNorm(q) * quatNorm(p)));
  }
  EXPECT_GT(differ, 90);
}

// Eq. (28): (1, 0) is the identity on both sides, exactly.
TEST(QuaternionBasics, Eq28_Identity) {
  TestRng rng(28);
  const Quaternion one = Quaternion::identity();
  EXPECT_EQ(one, Quaternion::fromWxyz(1, 0, 0, 0));
  for (int n = 0; n < kQuaternionSamples; ++n) {
    const Quaternion q = rng.anyQuaternion();
    EXPECT_EQ(one * q, q);
    EXPECT_EQ(q * one, q);
  }
}

// Eq. (29)-(31): conjugate, n(q) = sqrt(q* q) = sqrt(q q*), q^-1 = q* / n(q)^2.
TEST(QuaternionBasics, Eq29to31_ConjugateNormInverse) {
  TestRng rng(29);
  for (int n = 0; n < kQuaternionSamples; ++n) {
    const Quaternion q = rng.anyQuaternion();
    EXPECT_EQ(q.conjugate(), Quaternion::fromWxyz(q.w, -q.x, -q.y, -q.z));
    const Quaternion cq = q.conjugate() * q, qc = q * q.conjugate();
    const double n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
    EXPECT_NEAR(cq.w, n2, tol(n2));
    EXPECT_LT(maxAbsDiff(cq.vector(), Vec3(0.0)), tol(n2));  // real
    EXPECT_NEAR(qc.w, n2, tol(n2));
    EXPECT_LT(maxAbsDiff(qc.vector(), Vec3(0.0)), tol(n2));
    EXPECT_NEAR(q.norm(), std::sqrt(cq.w), tol(1));
    EXPECT_NEAR(q.squaredNorm(), n2, tol(n2));
    const Quaternion inv = q.inverse();
    EXPECT_LT(maxAbsDiffSigned(inv, (1.0 / n2) * q.conjugate()), tol(1.0 / n2));
    EXPECT_LT(maxAbsDiffSigned(q * inv, Quaternion::identity()), 1e-14);
    EXPECT_LT(maxAbsDiffSigned(inv * q, Quaternion::identity()), 1e-14);
    const Quaternion u = q.normalized();
    EXPECT_NEAR(quatNorm(u), 1.0, 1e-15);
    EXPECT_LT(maxAbsDiffSigned(u, (1.0 / std::sqrt(n2)) * q), 1e-15);
  }
  EXPECT_THROW(Quaternion::fromWxyz(0, 0, 0, 0).inverse(), rotlab::InputError);
  EXPECT_THROW(Quaternion::fromWxyz(0, 0, 0, 0).normalized(), rotlab::InputError);
  EXPECT_THROW(Quaternion::fromWxyz(std::numeric_limits<double>::quiet_NaN(), 0, 0, 0).normalized(), rotlab::InputError);
}

// n(q), q / n(q) and q^-1 for components near the ends of the double range: the quaternion
// is finite and non-zero, so it has a direction and an inverse (eq. (30)-(31); quaternion.hpp
// refuses only zero or non-finite input), and where n(q) and q^-1 are representable they must
// come out right. A naive sqrt(w^2 + ...) or a multiplication by 1/n overflows to inf or
// underflows to 0 there. Relative 1e-15, or 1e-13 for subnormal inputs (about 44 bits).
TEST(QuaternionBasics, Eq30to31_NoOverflowOrUnderflow) {
  for (double scale : {1e308, 1e300, 1e200, 1e-200, 1e-300, 1e-310}) {
    const double rel = scale < 1e-307 ? 1e-13 : 1e-15;
    const Quaternion q = Quaternion::fromWxyz(scale, -scale, scale, scale);
    if (scale < 1e308) {  // 2e308 is not a double
      EXPECT_NEAR(q.norm() / scale, 2.0, 2 * rel) << scale;
    }
    const Quaternion u = q.normalized();
    EXPECT_LT(maxAbsDiffSigned(u, Quaternion::fromWxyz(0.5, -0.5, 0.5, 0.5)), rel) << scale << " " << str(u);
    const rotlab::Rotation r = rotlab::Rotation::fromQuaternion(Quaternion::fromWxyz(0, 0, -scale, 0));
    EXPECT_LT(maxAbsDiffSigned(r.quaternion(), Quaternion::fromWxyz(0, 0, 1, 0)), rel) << scale << " " << str(r.quaternion());
    if (scale <= 1e200 && scale >= 1e-200) {  // q^-1 = q* / n^2 = (1, 1, -1, -1) / (4 scale)
      try {
        const Quaternion inv = q.inverse();
        const double e = 0.25 / scale;
        EXPECT_LT(maxAbsDiffSigned(inv, Quaternion::fromWxyz(e, e, -e, -e)), rel * e) << scale << " " << str(inv);
      } catch (const rotlab::InputError& err) {
        ADD_FAILURE() << "inverse of " << str(q) << " threw: " << err.what();
      }
    }
  }
}

// Every function documented to normalize a non-unit quaternion first gives the same answer
// for s q as for q, also for s near the ends of the double range (s q finite and non-zero).
TEST(QuaternionBasics, NormalizingFunctionsAtExtremeScales) {
  TestRng rng(31);
  for (double scale : {1e308, 1e-310}) {
    for (int n = 0; n < 20; ++n) {
      const Quaternion q = rng.unitQuaternion(), p = rng.unitQuaternion();
      const Quaternion sq = scale * q;
      ASSERT_TRUE(sq.isFinite());
      const double rel = scale < 1e-307 ? 1e-12 : 1e-14;  // subnormal inputs carry ~44 bits
      // each check on its own, so that a throw in one does not hide the others
      const auto guard = [&](const char* what, const auto& check) {
        try {
          check();
        } catch (const rotlab::InputError& e) {
          ADD_FAILURE() << what << " at scale " << scale << " threw: " << e.what();
        }
      };
      guard("quaternionToMatrix", [&] {
        EXPECT_LT(maxAbsDiff(rotlab::quaternionToMatrix(sq), rotlab::quaternionToMatrix(q)), rel) << scale;
      });
      guard("quaternionToEuler", [&] {
        const rotlab::EulerSequence seq = rotlab::EulerSequence::parse("ZYX");
        const auto a = rotlab::quaternionToEuler(sq, seq).angles_rad, b = rotlab::quaternionToEuler(q, seq).angles_rad;
        EXPECT_LT(std::max({std::abs(angleDiff(a[0], b[0])), std::abs(a[1] - b[1]), std::abs(angleDiff(a[2], b[2]))}), 1e-9)
            << scale << " " << str(a);
      });
      guard("slerp", [&] { EXPECT_LT(maxAbsDiffUpToSign(rotlab::slerp(sq, p, 0.3), rotlab::slerp(q, p, 0.3)), rel) << scale; });
      guard("slerpLecture", [&] {
        EXPECT_LT(maxAbsDiffUpToSign(rotlab::slerpLecture(sq, p, 0.3), rotlab::slerpLecture(q, p, 0.3)), rel) << scale;
      });
      guard("Rotation::fromQuaternion", [&] {
        EXPECT_LT(maxAbsDiffUpToSign(rotlab::Rotation::fromQuaternion(sq).quaternion(), q), rel) << scale;
      });
    }
  }
}

// ---- the "Quaternions - Rules" slide, one test per rule ----

TEST(QuaternionRules, ConjugateOfConjugate) {  // (q*)* = q
  TestRng rng(101);
  for (int n = 0; n < kQuaternionSamples; ++n) {
    const Quaternion q = rng.anyQuaternion();
    EXPECT_EQ(q.conjugate().conjugate(), q);
  }
}

TEST(QuaternionRules, ConjugateOfSum) {  // (q + p)* = q* + p*
  TestRng rng(102);
  for (int n = 0; n < kQuaternionSamples; ++n) {
    const Quaternion q = rng.anyQuaternion(), p = rng.anyQuaternion();
    EXPECT_EQ((q + p).conjugate(), q.conjugate() + p.conjugate());
  }
}

TEST(QuaternionRules, ConjugateOfProduct) {  // (qp)* = p* q*
  TestRng rng(103);
  for (int n = 0; n < kQuaternionSamples; ++n) {
    const Quaternion q = rng.anyQuaternion(), p = rng.anyQuaternion();
    EXPECT_LT(maxAbsDiffSigned((q * p).conjugate(), p.conjugate() * q.conjugate()), tol(quatNorm(q) * quatNorm(p)));
  }
  // and not q* p* in general: the order matters
  const Quaternion i = Quaternion::fromWxyz(0, 1, 0, 0), j = Quaternion::fromWxyz(0, 0, 1, 0);
  EXPECT_FALSE((i * j).conjugate() == i.conjugate() * j.conjugate());
}

TEST(QuaternionRules, NormOfConjugate) {  // n(q*) = n(q)
  TestRng rng(104);
  for (int n = 0; n < kQuaternionSamples; ++n) {
    const Quaternion q = rng.anyQuaternion();
    EXPECT_EQ(q.conjugate().norm(), q.norm());
  }
}

TEST(QuaternionRules, NormOfProduct) {  // n(qp) = n(q) n(p)
  TestRng rng(105);
  for (int n = 0; n < kQuaternionSamples; ++n) {
    const Quaternion q = rng.anyQuaternion(), p = rng.anyQuaternion();
    EXPECT_NEAR((q * p).norm(), q.norm() * p.norm(), tol(q.norm() * p.norm()));
  }
}

TEST(QuaternionRules, LeftDistributive) {  // p (a q + b r) = a p q + b p r
  TestRng rng(106);
  for (int n = 0; n < kQuaternionSamples; ++n) {
    const Quaternion p = rng.anyQuaternion(), q = rng.anyQuaternion(), r = rng.anyQuaternion();
    const double a = rng.uniform(-3, 3), b = rng.uniform(-3, 3);
    EXPECT_LT(maxAbsDiffSigned(p * (a * q + b * r), a * (p * q) + b * (p * r)),
              tol(10 * quatNorm(p) * (quatNorm(q) + quatNorm(r))));
  }
}

TEST(QuaternionRules, RightDistributive) {  // (a q + b r) p = a q p + b r p
  TestRng rng(107);
  for (int n = 0; n < kQuaternionSamples; ++n) {
    const Quaternion p = rng.anyQuaternion(), q = rng.anyQuaternion(), r = rng.anyQuaternion();
    const double a = rng.uniform(-3, 3), b = rng.uniform(-3, 3);
    EXPECT_LT(maxAbsDiffSigned((a * q + b * r) * p, a * (q * p) + b * (r * p)),
              tol(10 * quatNorm(p) * (quatNorm(q) + quatNorm(r))));
  }
}

TEST(QuaternionRules, Associative) {  // p (q r) = (p q) r
  TestRng rng(108);
  for (int n = 0; n < kQuaternionSamples; ++n) {
    const Quaternion p = rng.anyQuaternion(), q = rng.anyQuaternion(), r = rng.anyQuaternion();
    EXPECT_LT(maxAbsDiffSigned(p * (q * r), (p * q) * r), tol(4 * quatNorm(p) * quatNorm(q) * quatNorm(r)));
  }
}

// ---- unit quaternions and rotations ----

// Eq. (32)-(33): every unit quaternion is (cos phi, sin phi u), phi in [0, pi], u unit, and
// every such quaternion is a unit quaternion.
TEST(UnitQuaternion, Eq32to33_PolarForm) {
  TestRng rng(32);
  for (int n = 0; n < kQuaternionSamples; ++n) {
    const Quaternion q = rng.unitQuaternion();
    const Quaternion::Polar p = q.polar();
    EXPECT_GE(p.phi_rad, 0.0);
    EXPECT_LE(p.phi_rad, kPi);
    EXPECT_NEAR(glm::length(p.unit_u), 1.0, 1e-15);
    EXPECT_NEAR(std::cos(p.phi_rad), q.w, 1e-15);
    EXPECT_LT(maxAbsDiff(std::sin(p.phi_rad) * p.unit_u, q.vector()), 1e-15);
    EXPECT_LT(maxAbsDiffSigned(Quaternion::fromPolar(p.phi_rad, p.unit_u), q), 1e-15);
    const double phi = rng.uniform(-10, 10);
    const Vec3 u = rng.direction();
    const Quaternion back = Quaternion::fromPolar(phi, u);
    EXPECT_NEAR(back.norm(), 1.0, 1e-15);  // eq. (33)
    EXPECT_NEAR(back.w, std::cos(phi), 1e-15);
    EXPECT_LT(maxAbsDiff(back.vector(), std::sin(phi) * u), 1e-15);
  }
  const Quaternion::Polar real = Quaternion::identity().polar();
  EXPECT_EQ(real.phi_rad, 0.0);
  EXPECT_EQ(real.unit_u, Vec3(1, 0, 0));
  const Quaternion::Polar minus_one = Quaternion::fromWxyz(-1, 0, 0, 0).polar();
  EXPECT_NEAR(minus_one.phi_rad, kPi, 1e-15);
  EXPECT_EQ(minus_one.unit_u, Vec3(1, 0, 0));
}

// Power q^t = (cos(phi t), sin(phi t) u): q^0 = 1, q^1 = q, (q^(1/2))^2 = q, q^a q^b = q^(a+b).
TEST(UnitQuaternion, PowerOfPolarForm) {
  TestRng rng(40);
  for (int n = 0; n < kQuaternionSamples; ++n) {
    const Quaternion q = rng.unitQuaternion();
    const Quaternion::Polar p = q.polar();
    const double t = rng.uniform(-2, 2);
    const Quaternion qt = q.pow(t);
    EXPECT_NEAR(qt.w, std::cos(p.phi_rad * t), 1e-15);
    EXPECT_LT(maxAbsDiff(qt.vector(), std::sin(p.phi_rad * t) * p.unit_u), 1e-15);
    EXPECT_LT(maxAbsDiffSigned(q.pow(0.0), Quaternion::identity()), 1e-15);
    EXPECT_LT(maxAbsDiffSigned(q.pow(1.0), q), 1e-15);
    const Quaternion h = q.pow(0.5);
    EXPECT_LT(maxAbsDiffSigned(h * h, q), 1e-14);
    const double a = rng.uniform(-1, 1), b = rng.uniform(-1, 1);
    EXPECT_LT(maxAbsDiffSigned(q.pow(a) * q.pow(b), q.pow(a + b)), 1e-14);
  }
}

// exp and log: exp((0, v)) = (cos|v|, sin|v| v/|v|); log of a unit quaternion is (0, phi u).
TEST(UnitQuaternion, ExpLog) {
  TestRng rng(41);
  for (int n = 0; n < kQuaternionSamples; ++n) {
    const Vec3 v = rng.direction() * rng.uniform(0, 3);
    const Quaternion e = rotlab::exp(Quaternion::pure(v));
    const double len = glm::length(v);
    EXPECT_NEAR(e.w, std::cos(len), 1e-15);
    EXPECT_LT(maxAbsDiff(e.vector(), std::sin(len) * v / len), 1e-15);
    const Quaternion l = rotlab::log(e);
    EXPECT_NEAR(l.w, 0.0, 1e-15);
    EXPECT_LT(maxAbsDiff(l.vector(), v), 1e-14);
    const Quaternion q = rng.unitQuaternion();
    EXPECT_LT(maxAbsDiffSigned(rotlab::exp(rotlab::log(q)), q), 1e-15);
  }
  EXPECT_EQ(rotlab::exp(Quaternion::pure({0, 0, 0})), Quaternion::identity());
  EXPECT_EQ(rotlab::log(Quaternion::identity()).vector(), Vec3(0.0));
}

// Eq. (35)-(37): x -> q (0, x) q* rotates by phi about r for q of eq. (34). The sandwich
// computed in the test, rotateBySandwich, rotate and the matrix agree (2e-15 * |x|), and the
// result is the rotation of Eigen's angle-axis.
TEST(UnitQuaternion, Eq35to37_SandwichEqualsRotateEqualsMatrix) {
  TestRng rng(35);
  for (int n = 0; n < kQuaternionSamples; ++n) {
    const Vec3 r = rng.direction();
    const double phi = rng.uniform(-kPi, kPi);
    const Quaternion q = Quaternion::fromAxisAngle(r, phi);
    const Vec3 x = rng.direction() * rng.uniform(0.1, 10.0);
    const double s = 2e-15 * glm::length(x);
    const Quaternion sandwich = q * Quaternion::pure(x) * q.conjugate();
    EXPECT_NEAR(sandwich.w, 0.0, s);  // stays pure imaginary (eq. (36))
    const Vec3 by_eigen = fromEigen(Eigen::AngleAxisd(phi, toEigen(r)) * toEigen(x));
    EXPECT_LT(maxAbsDiff(sandwich.vector(), by_eigen), s);
    EXPECT_LT(maxAbsDiff(q.rotateBySandwich(x), by_eigen), s);
    EXPECT_LT(maxAbsDiff(q.rotate(x), by_eigen), s);
    EXPECT_LT(maxAbsDiff(rotlab::quaternionToMatrix(q) * x, by_eigen), s);
  }
  // 90 deg about z takes x to y.
  const Quaternion qz = Quaternion::fromAxisAngle({0, 0, 1}, kPi / 2);
  EXPECT_LT(maxAbsDiff(qz.rotate({1, 0, 0}), Vec3(0, 1, 0)), 1e-15);
  EXPECT_LT(maxAbsDiff(qz.rotateBySandwich({1, 0, 0}), Vec3(0, 1, 0)), 1e-15);
}

// Eq. (38): q2 (q1 x q1*) q2* = (q2 q1) x (q2 q1)*: q2 q1 applies q1 first.
TEST(UnitQuaternion, Eq38_CompositionAppliesRightFactorFirst) {
  TestRng rng(38);
  for (int n = 0; n < kQuaternionSamples; ++n) {
    const Quaternion q1 = rng.unitQuaternion(), q2 = rng.unitQuaternion();
    const Vec3 x = rng.direction();
    EXPECT_LT(maxAbsDiff((q2 * q1).rotate(x), q2.rotate(q1.rotate(x))), 1e-15 * 4);
    const Eigen::Matrix3d m1 = toEigen(q1).toRotationMatrix(), m2 = toEigen(q2).toRotationMatrix();
    EXPECT_LT(maxAbsDiff(rotlab::quaternionToMatrix(q2 * q1), m2 * m1), 4e-15);
    // Rotation: a.then(b) = b * a.
    const rotlab::Rotation a = rotlab::Rotation::fromQuaternion(q1), b = rotlab::Rotation::fromQuaternion(q2);
    EXPECT_LT(maxAbsDiff(a.then(b).matrix(), m2 * m1), 4e-15);
    EXPECT_LT(maxAbsDiff((b * a).matrix(), m2 * m1), 4e-15);
    EXPECT_LT(maxAbsDiff(b.apply(a.apply(x)), a.then(b).apply(x)), 4e-15);
    // inversion: q^-1 = q* for unit q undoes the rotation
    EXPECT_LT(maxAbsDiff(q1.conjugate().rotate(q1.rotate(x)), x), 4e-15);
    EXPECT_LT(maxAbsDiff(a.inverse().apply(a.apply(x)), x), 4e-15);
  }
  // Not commutative: 90 about x then 90 about y differs from the other order.
  const Quaternion qx = Quaternion::fromAxisAngle({1, 0, 0}, kPi / 2);
  const Quaternion qy = Quaternion::fromAxisAngle({0, 1, 0}, kPi / 2);
  // x first then y: z -> -y -> -y ; y first then x: z -> x -> x
  EXPECT_LT(maxAbsDiff((qy * qx).rotate({0, 0, 1}), Vec3(0, -1, 0)), 1e-15);
  EXPECT_LT(maxAbsDiff((qx * qy).rotate({0, 0, 1}), Vec3(1, 0, 0)), 1e-15);
}

// q and -q define the same rotation (double cover).
TEST(UnitQuaternion, QAndMinusQSameRotation) {
  TestRng rng(39);
  for (int n = 0; n < kQuaternionSamples; ++n) {
    const Quaternion q = rng.unitQuaternion();
    const Vec3 x = rng.direction();
    EXPECT_LT(maxAbsDiff(q.rotate(x), (-q).rotate(x)), 1e-15 * 2);
    EXPECT_LT(maxAbsDiff(rotlab::quaternionToMatrix(q), rotlab::quaternionToMatrix(-q)), 1e-15);
    EXPECT_TRUE(rotlab::sameRotation(q, -q));
    EXPECT_FALSE(rotlab::sameRotation(q, Quaternion::fromAxisAngle({1, 0, 0}, 0.1) * q));
    EXPECT_NEAR(std::abs(rotlab::dot(q, -q)), 1.0, 1e-15);
    EXPECT_NEAR(rotlab::maxAbsDifference(q, -q), 2 * std::max({std::abs(q.w), std::abs(q.x), std::abs(q.y), std::abs(q.z)}),
                1e-15);
    const Quaternion c = q.canonical();
    EXPECT_GE(c.w, 0.0);
    EXPECT_LT(maxAbsDiffUpToSign(c, q), 1e-16);
    EXPECT_EQ((-q).canonical(), c);
    EXPECT_TRUE(rotlab::Rotation::fromQuaternion(q).isApprox(rotlab::Rotation::fromQuaternion(-q)));
  }
  // w == 0: the first non-zero component positive.
  EXPECT_EQ(Quaternion::fromWxyz(0, -1, 0, 0).canonical(), Quaternion::fromWxyz(0, 1, 0, 0));
  EXPECT_EQ(Quaternion::fromWxyz(0, 0, -0.6, 0.8).canonical(), Quaternion::fromWxyz(0, 0, 0.6, -0.8));
  EXPECT_EQ(Quaternion::fromWxyz(0, 0, 0, -1).canonical(), Quaternion::fromWxyz(0, 0, 0, 1));
  EXPECT_EQ(Quaternion::fromWxyz(-0.5, 0.5, -0.5, 0.5).canonical(), Quaternion::fromWxyz(0.5, -0.5, 0.5, -0.5));
}

// Unit quaternions of the lecture vs their matrices through Rotation: non-unit input is
// normalized; zero / non-finite input is refused.
TEST(UnitQuaternion, RotationFromQuaternionNormalizes) {
  const rotlab::Rotation r = rotlab::Rotation::fromQuaternion(Quaternion::fromWxyz(-2, 0, 0, 2));
  EXPECT_LT(maxAbsDiffSigned(r.quaternion(), Quaternion::fromWxyz(std::sqrt(0.5), 0, 0, -std::sqrt(0.5))), 2.3e-16);
  EXPECT_THROW(rotlab::Rotation::fromQuaternion(Quaternion::fromWxyz(0, 0, 0, 0)), rotlab::InputError);
  EXPECT_THROW(rotlab::Rotation::fromQuaternion(Quaternion::fromWxyz(1, std::numeric_limits<double>::quiet_NaN(), 0, 0)),
               rotlab::InputError);
  EXPECT_THROW(rotlab::quaternionToMatrix(Quaternion::fromWxyz(0, 0, 0, 0)), rotlab::InputError);
  EXPECT_NEAR(r.angleRad(), kPi / 2, 1e-15);
}

}  // namespace
