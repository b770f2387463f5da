// The seeded generators promise the same rotations and exercises with every compiler and standard
// library. These tests pin them by value: the engine (MT19937-64 as the C++ standard defines it)
// and the documented draws (RandomRotations in random.hpp, generate() in exercise.hpp) are written
// again here, and what they give is compared with what the library gives.
#include <rotlab/angle.hpp>
#include <rotlab/exercise/exercise.hpp>
#include <rotlab/random.hpp>

#include "../common/mt19937_64_reference.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace {

using namespace rotlab;
using namespace rotlab::exercise;

using Mt19937x64 = rotlab_test::Mt19937_64Reference;

/// random.hpp: the top 53 bits of a draw, times 2^-53.
double uniform(Mt19937x64& engine) { return static_cast<double>(engine() >> 11) / 9007199254740992.0; }

/// exercise.hpp, generate(): the engine seeded with seed * 0x9E3779B97F4A7C15 + kind number.
class Draws {
 public:
  Draws(std::uint64_t seed, Kind kind) : engine_(seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(kind)) {}
  int integer(int lo, int hi) {
    const int v = lo + static_cast<int>(std::floor(uniform(engine_) * (hi - lo + 1)));
    return v < hi ? v : hi;
  }
  std::array<int, 3> integerVector(int n) {  // z, then y, then x; again while zero
    for (;;) {
      const int z = integer(-n, n), y = integer(-n, n), x = integer(-n, n);
      if (x != 0 || y != 0 || z != 0) return {x, y, z};
    }
  }

 private:
  Mt19937x64 engine_;
};

double degrees(double angle_rad) { return angle_rad * 180.0 / std::numbers::pi; }

TEST(PinnedRandom, TheEngineIsTheStandardsMt19937x64) {
  // [rand.predef]: the 10000th draw of a default-constructed mt19937_64 (seed 5489).
  Mt19937x64 engine(5489);
  for (int i = 1; i < 10000; ++i) engine();
  EXPECT_EQ(engine(), 9981545732273789042ULL);
}

TEST(PinnedRandom, UniformsAreTheTop53BitsOfEachDraw) {
  for (std::uint64_t seed : {0ULL, 1ULL, 42ULL, 0xFFFFFFFFFFFFFFFFULL}) {
    RandomRotations library(seed);
    Mt19937x64 own(seed);
    for (int i = 0; i < 1000; ++i) ASSERT_EQ(library.nextUniform(), uniform(own)) << "seed " << seed << " draw " << i;
  }
}

TEST(PinnedRandom, RotationsAreShoemakesFormulaOfThreeUniforms) {
  for (std::uint64_t seed : {3ULL, 2026ULL}) {
    RandomRotations library(seed);
    Mt19937x64 own(seed);
    for (int i = 0; i < 200; ++i) {
      const double u1 = uniform(own), u2 = uniform(own), u3 = uniform(own);
      const double a = std::sqrt(1 - u1), b = std::sqrt(u1), t2 = 2 * std::numbers::pi * u2, t3 = 2 * std::numbers::pi * u3;
      // Shoemake's (x, y, z, w) = (a sin t2, a cos t2, b sin t3, b cos t3), sign chosen with w >= 0.
      double q[4] = {b * std::cos(t3), a * std::sin(t2), a * std::cos(t2), b * std::sin(t3)};
      if (q[0] < 0)
        for (double& c : q) c = -c;
      const Quaternion r = library.next();
      EXPECT_NEAR(r.w, q[0], 1e-15);
      EXPECT_NEAR(r.x, q[1], 1e-15);
      EXPECT_NEAR(r.y, q[2], 1e-15);
      EXPECT_NEAR(r.z, q[3], 1e-15);
    }
  }
}

TEST(PinnedExercises, BasicRotationIsAnAxisThenANonZeroMultipleOf5Degrees) {
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    Draws d(seed, Kind::BasicRotation);
    const int axis = d.integer(0, 2);
    int angle_deg = 0;
    while (angle_deg == 0) angle_deg = 5 * d.integer(-35, 36);
    const auto p = generate(Kind::BasicRotation, seed).as<BasicRotation>();
    EXPECT_EQ(static_cast<int>(p.axis), axis) << "seed " << seed;
    EXPECT_NEAR(degrees(p.angle_rad), angle_deg, 1e-12) << "seed " << seed;
  }
}

TEST(PinnedExercises, AxisAngleToQuaternionIsAnIntegerAxisThenIntegerDegrees) {
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    Draws d(seed, Kind::AxisAngleToQuaternion);
    const auto axis = d.integerVector(2);
    const int angle_deg = d.integer(10, 350);
    const auto p = generate(Kind::AxisAngleToQuaternion, seed).as<AxisAngleToQuaternion>();
    EXPECT_EQ(p.axis, Vec3(axis[0], axis[1], axis[2])) << "seed " << seed;
    EXPECT_NEAR(degrees(p.angle_rad), angle_deg, 1e-12) << "seed " << seed;
  }
}

TEST(PinnedExercises, AxisAngleToEulerIsAnAxisAnAngleAndOneOf24Sequences) {
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    Draws d(seed, Kind::AxisAngleToEuler);
    std::array<int, 3> axis{1, 1, 1};  // the lecture's axis one time in four
    if (d.integer(0, 3) != 0) axis = d.integerVector(2);
    const int angle_deg = d.integer(10, 170);
    const int sequence = d.integer(0, 23);
    const auto p = generate(Kind::AxisAngleToEuler, seed).as<AxisAngleToEuler>();
    EXPECT_EQ(p.axis, Vec3(axis[0], axis[1], axis[2])) << "seed " << seed;
    EXPECT_NEAR(degrees(p.angle_rad), angle_deg, 1e-12) << "seed " << seed;
    EXPECT_EQ(p.sequence.name(), EulerSequence::all()[static_cast<std::size_t>(sequence)].name()) << "seed " << seed;
  }
}

TEST(PinnedExercises, QuaternionAlgebraIsAnOperationAndTwoSmallIntegerQuaternions) {
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    Draws d(seed, Kind::QuaternionAlgebra);
    const int operation = d.integer(0, 3);  // product, conjugate, norm, inverse
    const auto small = [&] {
      for (;;) {
        const int w = d.integer(-3, 3), x = d.integer(-3, 3), y = d.integer(-3, 3), z = d.integer(-3, 3);
        if (x != 0 || y != 0 || z != 0) return Quaternion::fromWxyz(w, x, y, z);  // not real (so not zero)
      }
    };
    const Quaternion q = small(), p = small();
    const auto got = generate(Kind::QuaternionAlgebra, seed).as<QuaternionAlgebra>();
    EXPECT_EQ(static_cast<int>(got.operation), operation) << "seed " << seed;
    EXPECT_EQ(got.q, q) << "seed " << seed;
    EXPECT_EQ(got.p, p) << "seed " << seed;
  }
}

// Values a reader can check by hand: the generators pick integer degrees and integer axes in
// their ranges, and every value of those ranges comes up.
TEST(PinnedExercises, GeneratedNumbersAreIntegersInTheirRanges) {
  std::array<bool, 3> basic_axes{};
  bool negative = false, positive = false;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    const auto b = generate(Kind::BasicRotation, seed).as<BasicRotation>();
    const double deg = std::round(degrees(b.angle_rad));  // through radians: within an ulp or two
    EXPECT_NEAR(degrees(b.angle_rad), deg, 1e-12);
    EXPECT_EQ(std::fmod(deg, 5.0), 0.0) << deg;
    EXPECT_TRUE(deg >= -175 && deg <= 180 && std::round(deg) != 0) << deg;
    basic_axes[static_cast<std::size_t>(b.axis)] = true;
    (deg < 0 ? negative : positive) = true;

    const auto q = generate(Kind::AxisAngleToQuaternion, seed).as<AxisAngleToQuaternion>();
    const double q_deg = std::round(degrees(q.angle_rad));
    EXPECT_NEAR(degrees(q.angle_rad), q_deg, 1e-12);
    EXPECT_TRUE(q_deg >= 10 && q_deg <= 350) << q_deg;
    for (double c : {q.axis.x, q.axis.y, q.axis.z}) EXPECT_TRUE(c == std::round(c) && std::abs(c) <= 2) << c;

    const auto m = generate(Kind::EulerToMatrix, seed).as<EulerToMatrix>();
    for (double a : m.angles_rad) EXPECT_NEAR(degrees(a) / 5, std::round(degrees(a) / 5), 1e-12);
    const double middle = std::round(degrees(m.angles_rad[1]));
    if (m.sequence.isProperEuler()) EXPECT_TRUE(middle >= 5 && middle <= 175) << middle;
    else EXPECT_TRUE(middle >= -85 && middle <= 85) << middle;

    const auto c = generate(Kind::CompleteBasis, seed).as<CompleteBasis>();
    for (double v : {c.axis.x, c.axis.y, c.axis.z}) EXPECT_TRUE(v == std::round(v) && std::abs(v) <= 3) << v;
  }
  EXPECT_EQ(basic_axes, (std::array<bool, 3>{true, true, true}));
  EXPECT_TRUE(negative && positive);
}

}  // namespace
