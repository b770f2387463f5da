// The inline fast paths of the conversions against independent long double computations:
// detail::arctan2 against atan2l, slerp's first-quadrant sine and cosine and its small-angle
// and extrapolation paths against the lecture's q0 (q0* q1)^t in long double, and the
// inline Shepperd conversion against Eigen on every case of the largest component.

#include "test_support.hpp"

#include <rotlab/detail/arctan2.hpp>

#include <cmath>
#include <limits>

namespace {

using namespace rotlab_test;
using LD = long double;

double ulpOf(double v) {
  const double a = std::abs(v);
  return std::nextafter(a, std::numeric_limits<double>::infinity()) - a;
}

// Every octant and reduction interval, ratios from 1e-12 to 1e12, and both signs of zero: within
// 0.8 ulp of the exact angle from 0.5 rad on (the angles whose absolute error counts for
// rotations) and 1.6 ulp below (where the rounding of the ratio passes through whole); with the
// residual added, what is left from 0.5 rad on is the polynomial's and the reduction's error.
TEST(FastPaths, Arctan2AgainstLongDouble) {
  TestRng rng(2022);
  double worst_large = 0.0, worst_small = 0.0, worst_with_residual = 0.0;
  for (int n = 0; n < 400000; ++n) {
    const double scale = std::pow(10.0, std::floor(rng.uniform(-12.0, 12.0)));
    double y = rng.uniform(-1.0, 1.0), x = rng.uniform(-1.0, 1.0);
    if (n % 3 == 1) y *= scale;
    if (n % 3 == 2) x *= scale;
    const LD exact = atan2l(static_cast<LD>(y), static_cast<LD>(x));
    const rotlab::detail::ArctanParts p = rotlab::detail::arctan2Parts(y, x);
    const double ulp = ulpOf(static_cast<double>(exact));
    const double err = static_cast<double>(std::abs(static_cast<LD>(p.angle_rad) - exact)) / ulp;
    const bool large = std::abs(exact) >= 0.5;
    (large ? worst_large : worst_small) = std::max(large ? worst_large : worst_small, err);
    const LD with_residual = static_cast<LD>(p.angle_rad) + static_cast<LD>(p.residual_rad);
    if (large) worst_with_residual = std::max(worst_with_residual, static_cast<double>(std::abs(with_residual - exact)) / ulp);
    ASSERT_EQ(rotlab::detail::arctan2(y, x), p.angle_rad);
  }
  EXPECT_LT(worst_large, 0.8);
  EXPECT_LT(worst_small, 1.6);
  EXPECT_LT(worst_with_residual, 0.4);
  std::printf("arctan2: %.3f ulp (from 0.5 rad), %.3f ulp (below), %.3f ulp with the residual\n", worst_large, worst_small, worst_with_residual);
  for (double y : {0.0, -0.0, 1.0, -1.0})
    for (double x : {0.0, -0.0, 1.0, -1.0, std::numeric_limits<double>::infinity()}) {
      const double expected = std::atan2(y, x), got = rotlab::detail::arctan2(y, x);
      EXPECT_EQ(got, expected) << y << " " << x;
      EXPECT_EQ(std::signbit(got), std::signbit(expected)) << y << " " << x;
    }
  EXPECT_TRUE(std::isnan(rotlab::detail::arctan2(std::nan(""), 1.0)));
  EXPECT_DOUBLE_EQ(rotlab::detail::arctan2(1e300, 1e300), kPi / 4);  // beyond 2^1000: std::atan2
}

// Long double reference of the usual slerp: q0 (q0* q1)^t with the power in polar form.
struct QL {
  LD w, x, y, z;
};
QL mul(const QL& q, const QL& p) {
  return {q.w * p.w - q.x * p.x - q.y * p.y - q.z * p.z, q.w * p.x + q.x * p.w + q.y * p.z - q.z * p.y,
          q.w * p.y - q.x * p.z + q.y * p.w + q.z * p.x, q.w * p.z + q.x * p.y - q.y * p.x + q.z * p.w};
}
QL slerpReference(const Quaternion& a, const Quaternion& b, double t) {
  const LD na = sqrtl(LD(a.w) * a.w + LD(a.x) * a.x + LD(a.y) * a.y + LD(a.z) * a.z);
  const LD nb = sqrtl(LD(b.w) * b.w + LD(b.x) * b.x + LD(b.y) * b.y + LD(b.z) * b.z);
  const QL qa{a.w / na, a.x / na, a.y / na, a.z / na}, qb{b.w / nb, b.x / nb, b.y / nb, b.z / nb};
  const QL d = mul({qa.w, -qa.x, -qa.y, -qa.z}, qb);  // q0* q1 = (cos W, sin W u)
  const LD s = sqrtl(d.x * d.x + d.y * d.y + d.z * d.z);
  const LD half = atan2l(s, d.w);
  const LD f = s > 0 ? sinl(t * half) / s : LD(t);
  return mul(qa, {cosl(t * half), f * d.x, f * d.y, f * d.z});
}
double distance(const Quaternion& q, const QL& r) {
  return static_cast<double>(std::max({std::abs(q.w - r.w), std::abs(q.x - r.x), std::abs(q.y - r.y), std::abs(q.z - r.z)}));
}

// Arcs from 1e-14 to pi rad (both ways round), t inside [0, 1] (the polynomial sine and cosine),
// outside it (extrapolation through libm), and non-unit inputs: within a few 1e-16 of the
// reference (the long way round: times 1 / sin W, the problem's own conditioning).
TEST(FastPaths, SlerpAgainstLongDoubleReference) {
  TestRng rng(1985);
  double worst_inside = 0.0, worst_outside = 0.0, worst_unit = 0.0;
  for (int n = 0; n < 20000; ++n) {
    const Quaternion q0 = rng.unitQuaternion();
    const double arc = std::pow(10.0, rng.uniform(-14.0, std::log10(kPi)));
    const Quaternion step = rotlab::Quaternion::fromAxisAngle(rng.direction(), arc);
    // step * q0 is the shorter arc (W = arc / 2); its negative without the shortest path the
    // longer one (W = pi - arc / 2).
    const bool longer = n % 5 == 4 && arc > 1e-6;  // q1 = -q0 has no unique arc
    const Quaternion q1 = (longer ? -1.0 : 1.0) * (n % 2 ? 3.0 : 1.0) * (step * q0);
    const double t = n % 4 == 3 ? rng.uniform(-3.0, 4.0) : rng.uniform(0.0, 1.0);
    const Quaternion s = rotlab::slerp(q0, q1, t, longer ? rotlab::ShortestPath::No : rotlab::ShortestPath::Yes);
    const QL r = slerpReference(q0, q1, t);
    // Near W = pi (the long way between nearly opposite quaternions) the arc's plane hangs on the
    // small q0 + q1, whose rounding in the inputs' normalization counts with 1 / sin W.
    const double conditioning = 1.0 / std::min(1.0, std::sin(longer ? kPi - arc / 2 : arc / 2) + 1e-300);
    const double err = distance(s, r) / (longer ? conditioning : 1.0);
    (t >= 0 && t <= 1 ? worst_inside : worst_outside) = std::max(t >= 0 && t <= 1 ? worst_inside : worst_outside, err);
    worst_unit = std::max(worst_unit, std::abs(quatNorm(s) - 1.0));
  }
  EXPECT_LT(worst_inside, 6e-16);
  EXPECT_LT(worst_outside, 2e-15);
  EXPECT_LT(worst_unit, 6e-16);
  std::printf("slerp: %.2e in [0, 1], %.2e outside, |q| - 1 up to %.2e\n", worst_inside, worst_outside, worst_unit);
}

// Below W = 1e-12 slerp is nlerp; around that boundary and at t near 0 and 1 both agree with
// the reference to rounding.
TEST(FastPaths, SlerpSmallArcsAndEndpoints) {
  TestRng rng(7);
  for (int n = 0; n < 2000; ++n) {
    const Quaternion q0 = rng.unitQuaternion();
    const double arc = std::pow(10.0, rng.uniform(-16.0, -8.0));
    const Quaternion q1 = rotlab::Quaternion::fromAxisAngle(rng.direction(), arc) * q0;
    for (double t : {0.0, 1e-9, 0.3, 0.5, 1.0 - 1e-9, 1.0}) {
      const Quaternion s = rotlab::slerp(q0, q1, t);
      EXPECT_LT(distance(s, slerpReference(q0, q1, t)), 4e-16) << arc << " " << t;
    }
  }
}

// slerp of two Rotations (no normalization: unit by type) against the same reference, short
// arcs to half turns, t inside and outside [0, 1]: canonical (w >= 0), unit to rounding, the
// start itself at t = 0 (beyond nlerp's arcs), and the quaternion overload's rotation.
TEST(FastPaths, SlerpOfRotations) {
  TestRng rng(1987);
  double worst_inside = 0.0, worst_outside = 0.0, worst_unit = 0.0;
  for (int n = 0; n < 20000; ++n) {
    const rotlab::Rotation r0 = rotlab::Rotation::fromQuaternion(rng.unitQuaternion());
    const double arc = std::pow(10.0, rng.uniform(-14.0, std::log10(kPi)));
    const rotlab::Rotation r1 =
        rotlab::Rotation::fromQuaternion(rotlab::Quaternion::fromAxisAngle(rng.direction(), arc) * r0.quaternion());
    const double t = n % 4 == 3 ? rng.uniform(-3.0, 4.0) : rng.uniform(0.0, 1.0);
    const Quaternion s = rotlab::slerp(r0, r1, t).quaternion();
    const QL ref = slerpReference(r0.quaternion(), dot(r0.quaternion(), r1.quaternion()) < 0 ? -r1.quaternion() : r1.quaternion(), t);
    const QL ref_canonical = ref.w < 0 ? QL{-ref.w, -ref.x, -ref.y, -ref.z} : ref;
    ASSERT_GE(s.w, 0.0);
    const double err = distance(s, ref_canonical);
    (t >= 0 && t <= 1 ? worst_inside : worst_outside) = std::max(t >= 0 && t <= 1 ? worst_inside : worst_outside, err);
    worst_unit = std::max(worst_unit, std::abs(quatNorm(s) - 1.0));
    EXPECT_LT(maxAbsDiffUpToSign(s, rotlab::slerp(r0.quaternion(), r1.quaternion(), t)), 2e-15);
    if (arc < 1e-11) continue;  // W < 1e-12 is nlerp, whose normalization may move the start by an ulp
    const rotlab::Rotation start = rotlab::slerp(r0, r1, 0.0);
    ASSERT_EQ(start.quaternion().w, r0.quaternion().w);
    ASSERT_EQ(start.quaternion().x, r0.quaternion().x);
    ASSERT_EQ(start.quaternion().y, r0.quaternion().y);
    ASSERT_EQ(start.quaternion().z, r0.quaternion().z);
  }
  EXPECT_LT(worst_inside, 6e-16);
  EXPECT_LT(worst_outside, 2e-15);
  EXPECT_LT(worst_unit, 6e-16);
  std::printf("slerp of Rotations: %.2e in [0, 1], %.2e outside, |q| - 1 up to %.2e\n", worst_inside, worst_outside, worst_unit);
  // A half turn (w = 0 at t = 1) and the same rotation twice stay canonical and unit.
  const rotlab::Rotation half = rotlab::Rotation::fromAxisAngle({1, 0, 0}, kPi);
  for (double t : {0.0, 0.5, 1.0, 2.0}) {
    const Quaternion q = rotlab::slerp(rotlab::Rotation::identity(), half, t).quaternion();
    EXPECT_EQ(q.canonical(), q) << t;
    EXPECT_NEAR(quatNorm(q), 1.0, 1e-15);
    EXPECT_NEAR(rotlab::slerp(half, half, t).quaternion().x, 1.0, 1e-15);
  }
  EXPECT_THROW(rotlab::slerp(half, half, std::nan("")), rotlab::InputError);
}

// Shepperd's four cases (largest of w, x, y, z) and rotations by 180 deg (w = 0, where the
// canonical sign rule applies) against Eigen's conversion and the canonical form.
TEST(FastPaths, MatrixToQuaternionEveryCase) {
  TestRng rng(1978);
  int cases[4] = {};
  for (int n = 0; n < 20000; ++n) {
    Quaternion q = rng.unitQuaternion();
    if (n % 10 == 0) {
      const Vec3 u = rng.direction();
      q = Quaternion::fromWxyz(0.0, u.x, u.y, u.z);
    }
    const Mat3 m = rotlab::quaternionToMatrix(q);
    const Quaternion got = rotlab::matrixToQuaternion(m);
    const Quaternion eigen = fromEigen(Eigen::Quaterniond(toEigen(m)));
    EXPECT_LT(maxAbsDiffUpToSign(got, eigen), 1e-15);
    EXPECT_EQ(got, got.canonical());
    EXPECT_NEAR(quatNorm(got), 1.0, 4e-16);
    const double c[4] = {std::abs(q.w), std::abs(q.x), std::abs(q.y), std::abs(q.z)};
    ++cases[std::max_element(c, c + 4) - c];
  }
  for (int k = 0; k < 4; ++k) EXPECT_GT(cases[k], 1000);
}

}  // namespace

// slerp takes 1 / |q| from a series when |q|^2 is within 2^-20 of 1, else by division:
// quaternions scaled to either side of that bound against the long double slerp; and
// quaternionToMatrix of the same quaternions against the long double matrix of eq. (37).
TEST(FastPaths, SeriesNearUnitNormAgainstLongDouble) {
  TestRng rng(2020);
  double worst_matrix = 0.0, worst_slerp = 0.0;
  for (int n = 0; n < 20000; ++n) {
    const Quaternion q = rng.unitQuaternion();
    const double delta = (n % 2 ? 1.0 : -1.0) * std::ldexp(1.0, -22) * rng.uniform(0.0, 8.0);  // up to 2^-19
    const Quaternion scaled = (1.0 + delta) * q;
    const LD n2 = LD(scaled.w) * scaled.w + LD(scaled.x) * scaled.x + LD(scaled.y) * scaled.y + LD(scaled.z) * scaled.z;
    const LD s = 2.0L / n2, w = scaled.w, x = scaled.x, y = scaled.y, z = scaled.z;
    const LD expected[3][3] = {{1 - s * (y * y + z * z), s * (x * y - w * z), s * (x * z + w * y)},
                               {s * (x * y + w * z), 1 - s * (x * x + z * z), s * (y * z - w * x)},
                               {s * (x * z - w * y), s * (y * z + w * x), 1 - s * (x * x + y * y)}};
    const Mat3 m = rotlab::quaternionToMatrix(scaled);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        worst_matrix = std::max(worst_matrix, static_cast<double>(std::abs(LD(rotlab::at(m, r, c)) - expected[r][c])));
    Quaternion q1 = (1.0 - delta) * rng.unitQuaternion();
    if (rotlab::dot(q1, q) < 0.0) q1 = -q1;  // the reference takes the arc as given
    const double t = rng.uniform(0.0, 1.0);
    worst_slerp = std::max(worst_slerp, distance(rotlab::slerp(scaled, q1, t), slerpReference(scaled, q1, t)));
  }
  EXPECT_LT(worst_matrix, 8e-16);
  EXPECT_LT(worst_slerp, 8e-16);  // unit inputs: 6e-16 (above); here the inputs' scale adds a rounding
  std::printf("near-unit inputs: matrix %.2e, slerp %.2e\n", worst_matrix, worst_slerp);
}
