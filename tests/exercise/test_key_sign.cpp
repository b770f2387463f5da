// Quaternion keys follow the convention w >= 0 (q and -q are one rotation; docs/conventions.md):
// every key of a rotation given as a quaternion, in the lecture's exercise file and in generated
// exercises of every kind, has w >= 0 (w = 0: its first non-zero component > 0), and is still
// the rotation the test computes itself (eq. (34), slerp) up to sign.
#include "own_math.hpp"

#include <rotlab/exercise/exercise.hpp>
#include <rotlab/exercise/io.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace {

using namespace rotlab::exercise;

bool keySignIsCanonical(const std::vector<double>& wxyz) {
  for (double c : wxyz) {
    if (c > 0) return true;
    if (c < 0) return false;
  }
  return false;  // the zero quaternion is no rotation
}

own::Q4 keyQuaternionFor(const Exercise& e) {
  if (e.kind() == Kind::AxisAngleToQuaternion) {
    const auto& p = e.as<AxisAngleToQuaternion>();
    return own::fromAxisAngle({p.axis.x, p.axis.y, p.axis.z}, p.angle_rad);
  }
  const auto& p = e.as<Slerp>();
  const own::Q4 q0{p.from.w, p.from.x, p.from.y, p.from.z}, q1{p.to.w, p.to.x, p.to.y, p.to.z};
  return own::slerp(own::qscale(1 / own::qnorm(q0), q0), own::qscale(1 / own::qnorm(q1), q1), p.t, p.shortest);
}

/// Checks one exercise's key; counts the keys whose plain formula had w < 0.
void expectKeySign(const Exercise& e, const std::string& label, int& flipped) {
  SCOPED_TRACE(label);
  const Key key = solve(e);
  const bool rotation_as_quaternion =
      key.rotation.has_value() && key.values.size() == 4 &&
      (key.shape == AnswerShape::Quaternion || key.shape == AnswerShape::Rotation);
  if (!rotation_as_quaternion) return;
  EXPECT_TRUE(keySignIsCanonical(key.values)) << key.text;
  if (e.kind() != Kind::AxisAngleToQuaternion && e.kind() != Kind::Slerp) return;
  const own::Q4 formula = keyQuaternionFor(e);
  const own::Q4 got{key.values[0], key.values[1], key.values[2], key.values[3]};
  EXPECT_NEAR(std::abs(own::qdot(formula, got)), 1.0, 1e-9) << key.text;  // the same rotation
  if (formula[0] < 0) ++flipped;
}

TEST(ExerciseKeySign, EveryQuaternionKeyHasNonNegativeW) {
  int flipped = 0;
  const ExerciseFile file = loadExerciseFile(std::string(ROTLAB_EXERCISE_EXAMPLES) + "/lecture.json");
  for (const Exercise& e : file.exercises) expectKeySign(e, "lecture.json:" + e.id, flipped);
  for (Kind kind : allKinds())
    for (std::uint64_t seed = 1; seed <= 150; ++seed)
      expectKeySign(generate(kind, seed), "kind " + std::to_string(static_cast<int>(kind)) + " seed " + std::to_string(seed), flipped);
  // Angles above 180 deg (kind 5) and slerps along the longer arc give w < 0 by the formula:
  // the test has met keys whose sign had to be flipped.
  EXPECT_GT(flipped, 10);
}

}  // namespace
