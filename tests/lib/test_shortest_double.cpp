// rotlab::support::shortestChars against libstdc++'s std::to_chars (an independent
// implementation, Ryu-based): the same bytes for random bit patterns over every exponent, for
// the kinds of numbers rotlab prints (entries in [-1, 1], angles, decimals typed by users), at
// and next to every power of ten and of two (where the digit count, the exponent and the choice
// between fixed and scientific notation change), and the text reads back to the same double.
#include <rotlab/support/shortest_double.hpp>

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace shortest_double_test {

using rotlab::support::kShortestDoubleChars;
using rotlab::support::kShortestDoubleRoom;
using rotlab::support::shortestChars;

struct Checker {
  long checked = 0;
  long differing = 0;
  std::string first_difference;

  void operator()(double value) {
    char mine[kShortestDoubleRoom];
    char reference[64];
    char* mine_end = shortestChars(mine, value);
    char* reference_end = std::to_chars(reference, reference + sizeof reference, value).ptr;
    ++checked;
    const std::string a(mine, mine_end);
    const std::string b(reference, reference_end);
    if (a != b || a.size() > kShortestDoubleChars) {
      if (differing++ == 0) first_difference = b + " (bits " + std::to_string(std::bit_cast<std::uint64_t>(value)) + ") written as " + a;
      return;
    }
    double back = 0;
    const auto read = std::from_chars(a.data(), a.data() + a.size(), back);
    if (read.ec != std::errc() || read.ptr != a.data() + a.size() || std::bit_cast<std::uint64_t>(back) != std::bit_cast<std::uint64_t>(value)) {
      if (differing++ == 0) first_difference = a + " does not read back";
    }
  }
};

#define EXPECT_ALL_AS_TO_CHARS(checker)                                                        \
  do {                                                                                         \
    EXPECT_EQ((checker).differing, 0) << "first: " << (checker).first_difference;              \
  } while (0)

TEST(ShortestDouble, RandomBitPatternsOverEveryExponent) {
  Checker check;
  std::mt19937_64 rng(20261217);
  for (int i = 0; i < 1'500'000; ++i) {
    const double value = std::bit_cast<double>(rng());
    if (std::isfinite(value)) check(value);
  }
  EXPECT_GT(check.checked, 1'400'000);
  EXPECT_ALL_AS_TO_CHARS(check);
}

TEST(ShortestDouble, TheNumbersRotlabPrints) {
  Checker check;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 300'000; ++i) {
    const double x = unit(rng);
    check(x);                                 // matrix entries, quaternions, axes
    check(x * 180.0);                         // angles in degrees
    check(x * 3.141592653589793);             // and radians
    check(x * 1e-15);                         // rounding residue (6.123233995736766e-17)
    check(std::ldexp(x, -int(rng() % 60)));   // small numbers of every size down to 1e-18
  }
  for (int i = -200000; i <= 200000; ++i) {   // decimals as typed: 0.001 steps, 0.1 steps, integers
    check(i / 1000.0);
    check(i * 0.1);
    check(static_cast<double>(i));
  }
  EXPECT_ALL_AS_TO_CHARS(check);
}

TEST(ShortestDouble, AtAndNextToEveryPowerOfTenAndTwo) {
  Checker check;
  for (int e = -325; e <= 309; ++e) {
    const double power = std::pow(10.0, e);
    for (double x : {power, -power, 5 * power, 9.5 * power, 0.5 * power}) {
      double below = x;
      double above = x;
      for (int j = 0; j < 40; ++j) {
        check(below);
        check(above);
        below = std::nextafter(below, 0.0);
        above = std::nextafter(above, 2 * above);
      }
    }
  }
  for (int e = -1074; e <= 1023; ++e) {  // every binary exponent, subnormals included
    const double power = std::ldexp(1.0, e);
    check(power);
    check(-power);
    check(std::nextafter(power, 0.0));
    check(std::nextafter(power, std::numeric_limits<double>::infinity()));
    check(std::ldexp(1.5, e - 1));
  }
  EXPECT_ALL_AS_TO_CHARS(check);
}

TEST(ShortestDouble, NotationChangesWhereToCharsChangesIt) {
  // Fixed as long as it is not longer: 10000 but 1e+05, 0.0001 but 1e-05; at 2^53 the
  // integers are handed on; the extremes and -0.
  Checker check;
  for (double value : {1e4, 1e5, 12345.0, 123456.0, 1e-4, 1e-5, 1.5e-4, 1.5e-5, 0.00012345, 1e15, 1e16, 9007199254740991.0,
                       9007199254740992.0, 9007199254740993.0, 4503599627370495.5, 0.1, 0.3, 2.0 / 3.0, 1e-300, 1e300,
                       std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
                       std::numeric_limits<double>::denorm_min(), -0.0, 0.0, 1.0, -1.0})
    check(value);
  EXPECT_EQ(check.checked, 27);
  EXPECT_ALL_AS_TO_CHARS(check);
  char text[kShortestDoubleRoom];
  EXPECT_EQ(std::string(text, shortestChars(text, 1e5)), "1e+05");
  EXPECT_EQ(std::string(text, shortestChars(text, 1e4)), "10000");
  EXPECT_EQ(std::string(text, shortestChars(text, -0.00015)), "-0.00015");
  EXPECT_EQ(std::string(text, shortestChars(text, 1.5e-5)), "1.5e-05");
  EXPECT_EQ(std::string(text, shortestChars(text, 6.123233995736766e-17)), "6.123233995736766e-17");
}

TEST(ShortestDouble, TheCacheWritesWhatShortestCharsWrites) {
  // Numbers drawn from pools of 40 and of 4000 magnitudes with either sign: repeats are copied
  // from the cache, and the larger pool makes magnitudes collide in its 1024 places.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const int pool_size : {40, 4000}) {
    std::vector<double> pool;
    for (int i = 0; i < pool_size; ++i) pool.push_back(i % 7 == 0 ? std::ldexp(unit(rng), -70) : unit(rng) * 360.0);
    pool.push_back(0.0);
    pool.push_back(1e300);
    pool.push_back(5e-324);  // both on std::to_chars's side
    rotlab::support::ShortestCharsCache cache;
    long differing = 0;
    for (int i = 0; i < 200'000; ++i) {
      const double magnitude = pool[static_cast<std::size_t>(rng() % pool.size())];
      const double value = rng() % 2 ? -magnitude : magnitude;
      char cached[kShortestDoubleRoom];
      char direct[kShortestDoubleRoom];
      const std::string a(cached, cache.write(cached, value));
      const std::string b(direct, shortestChars(direct, value));
      if (a != b && differing++ == 0) ADD_FAILURE() << b << " written from the cache as " << a;
    }
    EXPECT_EQ(differing, 0) << "pool of " << pool_size;
  }
  rotlab::support::ShortestCharsCache cache;
  char text[kShortestDoubleRoom];
  EXPECT_EQ(std::string(text, cache.write(text, std::numeric_limits<double>::infinity())), "inf");
  EXPECT_EQ(std::string(text, cache.write(text, -0.0)), "-0");
  EXPECT_EQ(std::string(text, cache.write(text, 0.0)), "0");
}

}  // namespace shortest_double_test
