// The rotation taking one vector onto another (the lecture's question on the slide
// "Rotations from One Vector to Another").

#include "test_support.hpp"

namespace {

using namespace rotlab_test;

struct LongVec {
  long double x, y, z;
};
LongVec unitLong(const Vec3& v) {
  const long double x = v.x, y = v.y, z = v.z, n = std::sqrt(x * x + y * y + z * z);
  return {x / n, y / n, z / n};
}
long double dotLong(const LongVec& a, const LongVec& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
LongVec crossLong(const LongVec& a, const LongVec& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
long double normLong(const LongVec& a) { return std::sqrt(dotLong(a, a)); }
Vec3 toDouble(const LongVec& a) {
  return {static_cast<double>(a.x), static_cast<double>(a.y), static_cast<double>(a.z)};
}

/// Checks the three defining properties for a pair whose angle is well away from 0 and pi.
void checkMinimal(const Vec3& from, const Vec3& to, long double ref_angle, double angle_tol) {
  const Quaternion q = rotlab::rotationBetween(from, to);
  SCOPED_TRACE("from " + str(from) + " to " + str(to) + " q " + str(q));
  EXPECT_NEAR(quatNorm(q), 1.0, 1e-15);
  const LongVec a = unitLong(from), b = unitLong(to);
  // rotates a onto b (directions; lengths ignored)
  EXPECT_LT(maxAbsDiff(q.rotate(toDouble(a)), toDouble(b)), 1e-14);
  // minimal: the angle is the angle between the vectors
  EXPECT_NEAR(rotationAngleOf(q), static_cast<double>(ref_angle), angle_tol);
  // the axis is perpendicular to both
  const double vn = glm::length(q.vector());
  if (vn > 1e-8) {
    const Vec3 u = q.vector() / vn;
    EXPECT_NEAR(glm::dot(u, toDouble(a)), 0.0, 1e-14);
    EXPECT_NEAR(glm::dot(u, toDouble(b)), 0.0, 1e-14);
  }
}

// Random pairs of any length: angle = acos of the dot product in long double (well
// conditioned for random pairs; 1e-13).
TEST(RotationBetween, RandomPairs) {
  TestRng rng(501);
  for (int n = 0; n < 5000; ++n) {
    const Vec3 a = rng.direction() * rng.uniform(0.01, 100.0);
    const Vec3 b = rng.direction() * rng.uniform(0.01, 100.0);
    const long double angle = std::acos(dotLong(unitLong(a), unitLong(b)));
    if (angle < 1e-3L || angle > kPi - 1e-3) continue;  // covered by the tests below
    checkMinimal(a, b, angle, 1e-13);
  }
}

TEST(RotationBetween, ParallelGivesIdentity) {
  TestRng rng(502);
  for (int n = 0; n < 200; ++n) {
    const Vec3 a = rng.direction();
    const Quaternion q = rotlab::rotationBetween(a, 7.5 * a);
    EXPECT_LT(maxAbsDiffUpToSign(q, Quaternion::identity()), 1e-15) << str(a) << " " << str(q);
  }
}

// Antiparallel: 180 deg about an axis perpendicular to a; deterministic; the documented axis
// is completeToBasis(a).s (eq. (13)-(14) with the tie-break).
TEST(RotationBetween, AntiparallelGives180AboutPerpendicularAxis) {
  TestRng rng(503);
  std::vector<Vec3> inputs = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {1, 1, 1}, {-2, 1, 1}};
  for (int n = 0; n < 200; ++n) inputs.push_back(rng.direction() * rng.uniform(0.1, 10));
  for (const Vec3& a : inputs) {
    const Quaternion q = rotlab::rotationBetween(a, -3.0 * a);
    const Quaternion q2 = rotlab::rotationBetween(a, -3.0 * a);
    EXPECT_EQ(q, q2) << "not deterministic for " << str(a);
    EXPECT_NEAR(q.w, 0.0, 1e-15) << str(a);
    const Vec3 an = a / glm::length(a);
    EXPECT_NEAR(glm::dot(q.vector(), an), 0.0, 1e-15) << str(a);
    EXPECT_LT(maxAbsDiff(q.rotate(an), -an), 1e-15) << str(a);
    const Vec3 s = rotlab::completeToBasis(a).s;
    EXPECT_LT(std::min(maxAbsDiff(q.vector(), s), maxAbsDiff(q.vector(), -s)), 1e-15) << str(a) << " " << str(q);
  }
}

// Nearly antiparallel (1e-9 rad off): still rotates a onto b to 1e-14 and the angle is
// pi - 1e-9 to 1e-14. The reference angle is atan2(|a x b|, a . b) in long double here:
// acos of a dot product this close to -1 loses half the digits even in long double.
TEST(RotationBetween, NearlyAntiparallelAndNearlyParallelAccurate) {
  TestRng rng(504);
  for (double off : {1e-6, 1e-9, 1e-11}) {
    for (int n = 0; n < 200; ++n) {
      const Vec3 a = rng.direction() * rng.uniform(0.5, 2.0);
      const Vec3 perp = rotlab::completeToBasis(rng.direction()).s;  // any direction
      const Vec3 axis = glm::normalize(glm::cross(a, perp));
      for (double angle : {kPi - off, off}) {
        const Vec3 b = 1.3 * (rotlab::axisAngleToMatrixRodrigues(axis, angle) * a);
        const LongVec la = unitLong(a), lb = unitLong(b);
        const long double ref = std::atan2(normLong(crossLong(la, lb)), dotLong(la, lb));
        const Quaternion q = rotlab::rotationBetween(a, b);
        std::ostringstream trace;
        trace << "off " << off << " rad, angle " << angle << " rad";
        SCOPED_TRACE(trace.str());
        EXPECT_LT(maxAbsDiff(q.rotate(toDouble(la)), toDouble(lb)), 1e-14) << str(a) << " " << str(b) << " " << str(q);
        EXPECT_NEAR(rotationAngleOf(q), static_cast<double>(ref), 1e-14);
        EXPECT_NEAR(glm::dot(q.vector(), toDouble(la)), 0.0, 1e-14);
      }
    }
  }
}

// Lengths are ignored, even at the ends of the double range: 90 deg about z.
TEST(RotationBetween, ExtremeLengths) {
  const Quaternion expected = Quaternion::fromAxisAngle({0, 0, 1}, kPi / 2);
  for (double s : {1e-310, 1e-200, 1e200, 1e308}) {
    EXPECT_LT(maxAbsDiffUpToSign(rotlab::rotationBetween({s, 0, 0}, {0, 1, 0}), expected), 1e-15) << s;
    EXPECT_LT(maxAbsDiffUpToSign(rotlab::rotationBetween({1, 0, 0}, {0, s, 0}), expected), 1e-15) << s;
    EXPECT_LT(maxAbsDiffUpToSign(rotlab::rotationBetween({s, 0, 0}, {0, s, 0}), expected), 1e-15) << s;
  }
}

TEST(RotationBetween, ZeroOrNonFiniteThrows) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(rotlab::rotationBetween({0, 0, 0}, {1, 0, 0}), rotlab::InputError);
  EXPECT_THROW(rotlab::rotationBetween({1, 0, 0}, {0, 0, 0}), rotlab::InputError);
  EXPECT_THROW(rotlab::rotationBetween({nan, 0, 0}, {1, 0, 0}), rotlab::InputError);
  EXPECT_THROW(rotlab::rotationBetween({1, 0, 0}, {0, std::numeric_limits<double>::infinity(), 0}), rotlab::InputError);
}

}  // namespace
