// Uniform random rotations from a seed (Shoemake's method).

#include "test_support.hpp"

namespace {

using namespace rotlab_test;

TEST(RandomRotations, SameSeedSameSequence) {
  rotlab::RandomRotations a(42), b(42), c(43);
  bool differs = false;
  for (int n = 0; n < 1000; ++n) {
    const Quaternion qa = a.next(), qb = b.next(), qc = c.next();
    EXPECT_EQ(qa, qb) << n;
    if (!(qa == qc)) differs = true;
    EXPECT_NEAR(quatNorm(qa), 1.0, 1e-15);
    EXPECT_GE(qa.w, 0.0);  // canonical sign
  }
  EXPECT_TRUE(differs);
  rotlab::RandomRotations u1(7), u2(7);
  for (int n = 0; n < 1000; ++n) {
    const double x = u1.nextUniform();
    EXPECT_EQ(x, u2.nextUniform());
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, 1.0);
  }
}

// Uniformity sanity over 10^5 samples. For q uniform on S^3 each component has mean 0 and
// E[c^2] = 1/4, E[c^4] = 1/8 (so sd(c^2) = 1/4); with the canonical sign w >= 0,
// E[w] = E|w| = 4 / (3 pi) (density (2/pi) sqrt(1 - w^2)), sd 0.264. The standard error of a
// mean over N = 10^5 is sd / 316: tolerances are 5 standard errors (false alarm ~ 1e-6).
// Also the rotation angle theta: Haar density (1 - cos theta) / pi, E[theta] = pi/2 + 2/pi,
// sd ~ 0.70 (computed below from the density).
TEST(RandomRotations, UniformitySanity) {
  constexpr int kN = 100000;
  const double se = 1.0 / std::sqrt(static_cast<double>(kN));
  rotlab::RandomRotations rnd(2026);
  double sum[4] = {0, 0, 0, 0}, sum2[4] = {0, 0, 0, 0}, sum_angle = 0, sum_u = 0;
  for (int n = 0; n < kN; ++n) {
    const Quaternion q = rnd.next();
    const double c[4] = {q.w, q.x, q.y, q.z};
    for (int i = 0; i < 4; ++i) {
      sum[i] += c[i];
      sum2[i] += c[i] * c[i];
    }
    sum_angle += rotationAngleOf(q);
  }
  for (int n = 0; n < kN; ++n) sum_u += rnd.nextUniform();
  const double sd_c = 0.5, sd_c2 = 0.25, sd_absw = std::sqrt(0.25 - std::pow(4 / (3 * kPi), 2));
  EXPECT_NEAR(sum[0] / kN, 4 / (3 * kPi), 5 * sd_absw * se);
  for (int i = 1; i < 4; ++i) EXPECT_NEAR(sum[i] / kN, 0.0, 5 * sd_c * se) << "component " << i;
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(sum2[i] / kN, 0.25, 5 * sd_c2 * se) << "component " << i;
  // Mean and sd of theta from the Haar density (1 - cos t)/pi on [0, pi], by midpoint
  // quadrature; the mean is checked against its closed form pi/2 + 2/pi.
  double m1 = 0, m2 = 0;
  const int kSteps = 100000;
  for (int k = 0; k < kSteps; ++k) {
    const double t = (k + 0.5) * kPi / kSteps, w = (1 - std::cos(t)) / kPi * (kPi / kSteps);
    m1 += t * w;
    m2 += t * t * w;
  }
  EXPECT_NEAR(m1, kPi / 2 + 2 / kPi, 1e-8);  // the quadrature agrees with the closed form
  EXPECT_NEAR(sum_angle / kN, m1, 5 * std::sqrt(m2 - m1 * m1) * se);
  EXPECT_NEAR(sum_u / kN, 0.5, 5 * std::sqrt(1.0 / 12) * se);
}

}  // namespace
