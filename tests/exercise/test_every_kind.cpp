// One test for all twelve kinds: generate -> solve -> check(key.text) is correct, and a wrong
// answer made by the test (the key turned by a 5° rotation, a component moved, another class,
// a left-handed basis) is not, for many seeds. The wrong answers use the test's own arithmetic
// (own_math.hpp), not the library's.
#include "own_math.hpp"

#include <rotlab/exercise/check.hpp>
#include <rotlab/exercise/exercise.hpp>

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace rotlab;
using namespace rotlab::exercise;

constexpr int kSeeds = 300;
constexpr double kTurnDeg = 5.0;  // far outside the 0.1° default tolerance

std::string list(const std::vector<double>& values) {
  std::string s;
  char buffer[40];
  for (double v : values) {
    std::snprintf(buffer, sizeof buffer, "%.10g", v);
    s += (s.empty() ? "" : ", ") + std::string(buffer);
  }
  return s;
}

own::Q4 q4(const std::vector<double>& wxyz) { return {wxyz[0], wxyz[1], wxyz[2], wxyz[3]}; }
std::vector<double> values(const own::Q4& q) { return {q[0], q[1], q[2], q[3]}; }

/// The key's quaternion turned by kTurnDeg about z (on the right): 5° away as a rotation.
std::string turnedQuaternion(const Key& key) {
  return list(values(own::hamilton(q4(key.values), own::fromAxisAngle({0, 0, 1}, own::rad(kTurnDeg)))));
}

/// A wrong answer of the exercise's own shape, made from the key by the test.
std::string wrongAnswer(const Exercise& e, const Key& key) {
  switch (e.kind()) {
    case Kind::AxisAngleToEuler:
    case Kind::MatrixToHeadPitchRoll: {
      // The first angle 5° off: one factor of the product turned by 5°, so the rotation is too.
      std::vector<double> v = key.values;
      v[0] += kTurnDeg;
      return list(v);
    }
    case Kind::EulerToMatrix:
    case Kind::BasicRotation: {
      const own::M3 turned = own::mul(own::rz(own::rad(kTurnDeg)), own::fromRows(key.values.data()));
      std::vector<double> v;
      for (const auto& row : turned) v.insert(v.end(), row.begin(), row.end());
      return list(v);
    }
    case Kind::AxisAngleToQuaternion:
    case Kind::Slerp:
    case Kind::Compose: return turnedQuaternion(key);
    case Kind::OrientToAnswer: {
      // Turned by twice the exercise's tolerance about z: beyond it.
      return list(values(own::hamilton(q4(key.values), own::fromAxisAngle({0, 0, 1}, own::rad(2 * e.tolerance.angle_deg)))));
    }
    case Kind::VectorOntoVector: {
      // Every rotation taking a onto b is correct: turn the key's b by 5° about an axis n ⟂ b.
      const Vec3 to = e.as<VectorOntoVector>().to;
      const own::V3 b = own::unit({to.x, to.y, to.z});
      const own::V3 n = own::unit(own::cross(b, std::abs(b[0]) < 0.9 ? own::V3{1, 0, 0} : own::V3{0, 1, 0}));
      return list(values(own::hamilton(own::fromAxisAngle(n, own::rad(kTurnDeg)), q4(key.values))));
    }
    case Kind::QuaternionAlgebra:
    case Kind::RotateVector: {
      std::vector<double> v = key.values;  // one component 0.5 off: beyond 0.002 max(1, |value|) for |value| < 250
      v[0] += 0.5;
      return list(v);
    }
    case Kind::IsRotation:
      return key.matrix_class == MatrixClass::Rotation ? "reflection" : "rotation";
    case Kind::CompleteBasis: {
      // s and −t: (r, s, −t) is left-handed.
      const std::vector<double>& v = key.values;
      return list({v[0], v[1], v[2], -v[3], -v[4], -v[5]});
    }
  }
  return "";
}

class EveryKind : public ::testing::TestWithParam<Kind> {};

TEST_P(EveryKind, KeyIsCorrectAndAWrongAnswerIsNot) {
  const Kind kind = GetParam();
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Exercise e = generate(kind, static_cast<std::uint64_t>(seed));
    ASSERT_EQ(e.kind(), kind);
    const Key key = solve(e);
    const Verdict right = check(e, key, key.text);
    EXPECT_TRUE(right.correct) << kindName(kind) << " seed " << seed << ": the key '" << key.text << "' rejected: " << verdictLine(right);
    EXPECT_EQ(right.points, e.points);
    EXPECT_FALSE(right.diagnosis.has_value());
    const std::string wrong_answer = wrongAnswer(e, key);
    const Verdict wrong = check(e, key, wrong_answer);
    EXPECT_FALSE(wrong.correct) << kindName(kind) << " seed " << seed << ": '" << wrong_answer << "' accepted (key '" << key.text
                                << "')";
    EXPECT_EQ(wrong.points, 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(AllTwelve, EveryKind, ::testing::ValuesIn(allKinds()), [](const auto& info) {
  std::string name = kindName(info.param);
  for (char& c : name)
    if (c == '-') c = '_';
  return name;
});

TEST(EveryKind, CoversThirteenKinds) { EXPECT_EQ(allKinds().size(), 13u); }

}  // namespace
