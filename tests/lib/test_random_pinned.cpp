// RandomRotations gives the same rotations for a seed with every compiler and standard library
// (lib/include/rotlab/random.hpp): std::mt19937_64, the top 53 bits of each draw scaled by
// 2^-53, and Shoemake's mapping of three such numbers to a unit quaternion, canonical sign.
// The expected values here do not come from the library: the engine is written out in the test
// from its specification (C++ [rand.eng.mers], Matsumoto & Nishimura's MT19937-64) and checked
// against the value the standard itself fixes, and a few values are pinned as literals computed
// by a separate implementation of the same specification (Python integers, not this program).

#include "test_support.hpp"
#include "../common/mt19937_64_reference.hpp"

#include <cstdint>

namespace {

using namespace rotlab_test;

double uniformFromBits(std::uint64_t draw) { return static_cast<double>(draw >> 11) / 9007199254740992.0; }  // 2^53

// Shoemake (Graphics Gems III): (x, y, z, w) = (a sin t2, a cos t2, b sin t3, b cos t3) with
// a = sqrt(1 - u1), b = sqrt(u1), t = 2 pi u; the representative with w >= 0.
Quaternion shoemake(double u1, double u2, double u3) {
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  Quaternion q = Quaternion::fromWxyz(b * std::cos(2 * kPi * u3), a * std::sin(2 * kPi * u2),
                                      a * std::cos(2 * kPi * u2), b * std::sin(2 * kPi * u3));
  if (q.w < 0) q = Quaternion::fromWxyz(-q.w, -q.x, -q.y, -q.z);
  return q;
}

double maxComponentDifference(const Quaternion& a, const Quaternion& b) {
  return std::max({std::abs(a.w - b.w), std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}

TEST(RandomRotationsPinned, ReferenceEngineMatchesTheStandard) {
  // [rand.predef]: the 10000th consecutive invocation of a default-constructed mt19937_64
  // (seed 5489) produces 9981545732273789042.
  Mt19937_64Reference reference(5489);
  for (int i = 1; i < 10000; ++i) reference();
  EXPECT_EQ(reference(), 9981545732273789042ULL);
}

TEST(RandomRotationsPinned, UniformsAreTheTop53BitsOfEachDraw) {
  // 1000 draws per seed cross the engine's state regeneration (every 312 draws) three times.
  for (const std::uint64_t seed : {0ULL, 1ULL, 42ULL, 2026ULL, 0xFFFFFFFFFFFFFFFFULL}) {
    rotlab::RandomRotations generator(seed);
    Mt19937_64Reference reference(seed);
    for (int n = 0; n < 1000; ++n) {
      const double expected = uniformFromBits(reference());
      ASSERT_EQ(generator.nextUniform(), expected) << "seed " << seed << ", draw " << n;
    }
  }
}

TEST(RandomRotationsPinned, RotationsFollowShoemakesMapping) {
  for (const std::uint64_t seed : {0ULL, 7ULL, 42ULL, 2026ULL}) {
    rotlab::RandomRotations generator(seed);
    Mt19937_64Reference reference(seed);
    for (int n = 0; n < 500; ++n) {
      const double u1 = uniformFromBits(reference()), u2 = uniformFromBits(reference()),
                   u3 = uniformFromBits(reference());
      const Quaternion expected = shoemake(u1, u2, u3);
      const Quaternion q = generator.next();
      // The library normalizes once more: a few ulps at most.
      ASSERT_LE(maxComponentDifference(q, expected), 1e-15) << "seed " << seed << ", rotation " << n;
      ASSERT_GE(q.w, 0.0);
    }
  }
}

// Literals computed by an independent implementation of MT19937-64 and Shoemake's formula
// (Python's arbitrary-precision integers and math module).
TEST(RandomRotationsPinned, KnownValuesForFixedSeeds) {
  {
    rotlab::RandomRotations generator(42);
    EXPECT_EQ(generator.nextUniform(), 0x1.82a3befaddcbcp-1);
    EXPECT_EQ(generator.nextUniform(), 0x1.472f1f73724a0p-1);
    EXPECT_EQ(generator.nextUniform(), 0x1.81192cfe1cbcfp-1);
    // Draws 4 to 6 make the second rotation of seed 42.
    const Quaternion q = generator.next();
    EXPECT_LE(maxComponentDifference(q, Quaternion::fromWxyz(0.30652729482433894, -0.53071227232554918,
                                                              0.76293630164687742, 0.2057029439753108)),
              1e-15);
  }
  {
    rotlab::RandomRotations generator(2026);
    const Quaternion first = generator.next(), second = generator.next();
    EXPECT_LE(maxComponentDifference(first, Quaternion::fromWxyz(0.56083114152907199, 0.68140179572843673,
                                                                  0.46711396572945663, -0.054447832737032562)),
              1e-15);
    EXPECT_LE(maxComponentDifference(second, Quaternion::fromWxyz(0.31131441421550565, -0.49041093596683621,
                                                                   0.017292520139402624, 0.81380674495424066)),
              1e-15);
  }
  {
    rotlab::RandomRotations generator(0);
    EXPECT_EQ(generator.nextUniform(), 0x1.4741be2e5a0ecp-3);
    EXPECT_EQ(generator.nextUniform(), 0x1.fbfa74f87c81fp-1);
    EXPECT_EQ(generator.nextUniform(), 0x1.442642fe065d0p-5);
    const Quaternion q = generator.next();
    EXPECT_LE(maxComponentDifference(q, Quaternion::fromWxyz(0.72365985727331894, -0.16658285468213102,
                                                              -0.61217276142546595, 0.27168193474324231)),
              1e-15);
  }
}

}  // namespace
