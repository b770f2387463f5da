// The practice session (score and the choice of kind) and the "80 deg about (1,1,1)" phrase.
#include <rotlab/error.hpp>
#include <rotlab/exercise/phrase.hpp>
#include <rotlab/exercise/practice.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <string>

namespace {

using namespace rotlab;
using namespace rotlab::exercise;

TEST(PracticeSession, CountsAnExerciseOnceAndCorrectOnlyAtTheFirstTryWithoutTheSolution) {
  PracticeSession s;
  s.skipped();  // nothing posed yet: nothing to skip
  EXPECT_EQ(s.doneCount(), 0);
  s.posed();
  s.answered(true);  // right at once
  s.answered(true);  // again: still one exercise
  EXPECT_EQ(s.doneCount(), 1);
  EXPECT_EQ(s.correctCount(), 1);
  s.posed();
  s.answered(false);  // wrong first, right later: done, not correct
  s.answered(true);
  EXPECT_EQ(s.doneCount(), 2);
  EXPECT_EQ(s.correctCount(), 1);
  s.posed();
  s.solutionShown();  // looked first: not correct
  s.answered(true);
  EXPECT_EQ(s.doneCount(), 3);
  EXPECT_EQ(s.correctCount(), 1);
  s.posed();
  s.skipped();  // given up: done, not correct
  s.skipped();  // twice: counted once
  EXPECT_EQ(s.doneCount(), 4);
  EXPECT_EQ(s.correctCount(), 1);
  s.posed();
  s.answered(true);
  s.skipped();  // already done
  EXPECT_EQ(s.doneCount(), 5);
  EXPECT_EQ(s.correctCount(), 2);
  EXPECT_EQ(s.posedCount(), 5);
}

// splitmix64 (Steele, Lea, Flood 2014), written again.
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

TEST(PracticeSession, KindIsTheChosenOneOrOneOfAllFromTheSeed) {
  for (Kind k : allKinds()) EXPECT_EQ(PracticeSession::kindFor(k, 7), k);
  std::set<Kind> seen;
  for (std::uint64_t seed = 0; seed < 500; ++seed) {
    const Kind k = PracticeSession::kindFor(std::nullopt, seed);
    EXPECT_EQ(static_cast<std::uint64_t>(k), splitmix64(seed) % 13 + 1) << "seed " << seed;
    seen.insert(k);
  }
  EXPECT_EQ(seen.size(), 13u);
}

TEST(RotationPhrase, TheLecturesWordsAndEveryTextForm) {
  const double deg80 = 80 * std::numbers::pi / 180;
  for (const char* text : {"80 deg about (1,1,1)", "80° around 1,1,1", "80 degrees about the axis (1, 1, 1)/sqrt(3)",
                           "  80 about (1 1 1) "}) {
    const AxisAnglePhrase p = parseRotationPhrase(text);
    EXPECT_EQ(p.axis, Vec3(1, 1, 1)) << text;
    EXPECT_NEAR(p.angle_rad, deg80, 1e-15) << text;
    EXPECT_FALSE(p.radians) << text;
  }
  const AxisAnglePhrase rad = parseRotationPhrase("1.5 rad about (0, 0, 2)");
  EXPECT_EQ(rad.axis, Vec3(0, 0, 2));  // as written, not normalized
  EXPECT_EQ(rad.angle_rad, 1.5);
  EXPECT_TRUE(rad.radians);
  const AxisAnglePhrase text_form = parseRotationPhrase("axis-angle 0,2,0 90");
  EXPECT_EQ(text_form.axis, Vec3(0, 2, 0));
  EXPECT_NEAR(text_form.angle_rad, std::numbers::pi / 2, 1e-15);
  const AxisAnglePhrase euler = parseRotationPhrase("euler ZXZ 30,0,0");  // 30° about z
  EXPECT_NEAR(euler.axis.z, 1.0, 1e-12);
  EXPECT_NEAR(euler.angle_rad, std::numbers::pi / 6, 1e-12);
  try {
    parseRotationPhrase("eighty degrees");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("80 deg about (1,1,1)"), std::string::npos) << e.what();
  }
}

}  // namespace
