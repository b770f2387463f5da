// The orient-to-answer kind against Eigen: the key is the orientation the question describes
// (computed here with Eigen from the question's own words), orientations within the tolerance
// pass, and the typical wrong ones (the inverse, the right angle about another axis, the turns
// in the other order) fail with their diagnosis.
#include <rotlab/exercise/check.hpp>
#include <rotlab/exercise/exercise.hpp>
#include <rotlab/exercise/io.hpp>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

namespace {

using namespace rotlab;
using namespace rotlab::exercise;

constexpr int kOrientSeeds = 120;

double orientRad(double deg) { return deg * std::numbers::pi / 180.0; }

/// The orientation the question asks for, by Eigen: the nose (+x) onto d with no bank (the fin,
/// +z, in the vertical plane through d, upwards): the columns of the matrix are the body axes.
Eigen::Quaterniond orientNoseByEigen(const Vec3& nose) {
  const Eigen::Vector3d d = Eigen::Vector3d(nose.x, nose.y, nose.z).normalized();
  const Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(d).normalized();  // the body's +y
  Eigen::Matrix3d m;
  m.col(0) = d;
  m.col(1) = side;
  m.col(2) = d.cross(side);
  return Eigen::Quaterniond(m);
}

/// The written rotation by Eigen: axis-angle, or intrinsic Euler angles (product left to right).
Eigen::Quaterniond orientTargetByEigen(const WrittenRotation& w) {
  const auto& v = w.parsed.values;
  if (w.parsed.form == RotationForm::AxisAngle)
    return Eigen::Quaterniond(Eigen::AngleAxisd(orientRad(v[3]), Eigen::Vector3d(v[0], v[1], v[2]).normalized()));
  const std::string seq = w.parsed.sequence->name();
  EXPECT_TRUE(w.parsed.sequence->isIntrinsic()) << seq;
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (std::size_t n = 0; n < 3; ++n) {
    const Eigen::Vector3d axis = seq[n] == 'X' ? Eigen::Vector3d::UnitX() : seq[n] == 'Y' ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
    q = q * Eigen::Quaterniond(Eigen::AngleAxisd(orientRad(v[n]), axis));
  }
  return q;
}

Eigen::Quaterniond orientKeyByEigen(const OrientToAnswer& p) {
  return p.nose ? orientNoseByEigen(*p.nose) : orientTargetByEigen(p.target);
}

std::string orientQuatText(const Eigen::Quaterniond& q) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "quat %.15g,%.15g,%.15g,%.15g", q.w(), q.x(), q.y(), q.z());
  return buffer;
}

double orientAngleDeg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b) * 180.0 / std::numbers::pi;
}

TEST(OrientToAnswer, KeyIsTheOrientationAskedFor) {
  for (int seed = 1; seed <= kOrientSeeds; ++seed) {
    const Exercise e = generate(Kind::OrientToAnswer, static_cast<std::uint64_t>(seed));
    const Key key = solve(e);
    const Eigen::Quaterniond want = orientKeyByEigen(e.as<OrientToAnswer>());
    const Eigen::Quaterniond got(key.values[0], key.values[1], key.values[2], key.values[3]);
    EXPECT_LT(orientAngleDeg(want, got), 1e-9) << "seed " << seed;
    EXPECT_GE(key.values[0], 0.0) << "w >= 0 by convention";
    EXPECT_EQ(e.tolerance.angle_deg, kOrientToleranceDeg);
  }
}

TEST(OrientToAnswer, OrientationsWithinTheToleranceAreCorrect) {
  // The key turned a little about random axes, from 0 up to 90% of the tolerance.
  for (int seed = 1; seed <= kOrientSeeds; ++seed) {
    const Exercise e = generate(Kind::OrientToAnswer, static_cast<std::uint64_t>(seed));
    const Key key = solve(e);
    const Eigen::Quaterniond want = orientKeyByEigen(e.as<OrientToAnswer>());
    const double small_deg = 0.9 * e.tolerance.angle_deg * (seed % 10) / 9.0;
    const Eigen::Vector3d axis = Eigen::Vector3d(std::sin(seed), std::cos(3.0 * seed), 0.5).normalized();
    const Eigen::Quaterniond reached = Eigen::Quaterniond(Eigen::AngleAxisd(orientRad(small_deg), axis)) * want;
    const Verdict v = check(e, key, orientQuatText(reached));
    EXPECT_TRUE(v.correct) << "seed " << seed << ": " << orientQuatText(reached) << " " << v.error_text;
    EXPECT_FALSE(v.diagnosis.has_value());
    // The same orientation from the other side of the double cover.
    EXPECT_TRUE(check(e, key, orientQuatText(Eigen::Quaterniond(-reached.coeffs()))).correct);
  }
}

TEST(OrientToAnswer, JustBeyondTheToleranceIsWrongAndScoredByItsAngle) {
  for (int seed = 1; seed <= kOrientSeeds; ++seed) {
    const Exercise e = generate(Kind::OrientToAnswer, static_cast<std::uint64_t>(seed));
    const Key key = solve(e);
    const Eigen::Quaterniond want = orientKeyByEigen(e.as<OrientToAnswer>());
    const double off_deg = 1.2 * e.tolerance.angle_deg;
    const Eigen::Quaterniond reached = want * Eigen::Quaterniond(Eigen::AngleAxisd(orientRad(off_deg), Eigen::Vector3d::UnitX()));
    const Verdict v = check(e, key, orientQuatText(reached));
    EXPECT_FALSE(v.correct) << "seed " << seed;
    ASSERT_TRUE(v.error.has_value());
    EXPECT_NEAR(*v.error, off_deg, 1e-6);
  }
}

/// Every generated exercise of the form `form` (nose, axis-angle, euler) with its key.
template <class F>
int forOrientForm(const std::string& form, F&& each) {
  int tried = 0;
  for (int seed = 1; seed <= kOrientSeeds; ++seed) {
    const Exercise e = generate(Kind::OrientToAnswer, static_cast<std::uint64_t>(seed));
    const auto& p = e.as<OrientToAnswer>();
    const std::string is = p.nose ? "nose" : p.target.parsed.form == RotationForm::Euler ? "euler" : "axis-angle";
    if (is != form) continue;
    ++tried;
    each(e, solve(e), orientKeyByEigen(p), seed);
  }
  return tried;
}

void expectOrientMistake(const Exercise& e, const Key& key, const Eigen::Quaterniond& wrong, Mistake m, int seed) {
  const Verdict v = check(e, key, orientQuatText(wrong));
  EXPECT_FALSE(v.correct) << "seed " << seed;
  ASSERT_TRUE(v.diagnosis.has_value()) << "seed " << seed << ": " << orientQuatText(wrong) << " not diagnosed";
  EXPECT_EQ(v.diagnosis->mistake, m) << "seed " << seed << ": " << v.diagnosis->explanation;
}

TEST(OrientToAnswer, TurnedTheWrongWayIsTheInverse) {
  for (const char* form : {"nose", "axis-angle", "euler"}) {
    const int tried = forOrientForm(form, [](const Exercise& e, const Key& key, const Eigen::Quaterniond& want, int seed) {
      if (orientAngleDeg(want, want.inverse()) <= 2 * e.tolerance.angle_deg) return;  // near 180°: its own inverse
      expectOrientMistake(e, key, want.inverse(), Mistake::SignOrHandedness, seed);
    });
    EXPECT_GT(tried, 10) << form;
  }
}

TEST(OrientToAnswer, TheRightAngleAboutAnotherAxis) {
  forOrientForm("axis-angle", [](const Exercise& e, const Key& key, const Eigen::Quaterniond& want, int seed) {
    const Eigen::AngleAxisd aa(want);
    // The same angle about the axis turned by 60° (not the reversed axis: that is the inverse).
    const Eigen::Vector3d other = Eigen::AngleAxisd(orientRad(60), aa.axis().unitOrthogonal()) * aa.axis();
    expectOrientMistake(e, key, Eigen::Quaterniond(Eigen::AngleAxisd(aa.angle(), other)), Mistake::WrongAxis, seed);
  });
}

TEST(OrientToAnswer, TheTurnsInTheOtherOrder) {
  int diagnosed = 0;
  forOrientForm("nose", [&](const Exercise& e, const Key& key, const Eigen::Quaterniond& want, int seed) {
    // The heading, then the pitch about the fixed y: R_y(−θ) R_z(ψ) instead of R_z(ψ) R_y(−θ).
    const Vec3 n = *e.as<OrientToAnswer>().nose;
    const Eigen::Vector3d d = Eigen::Vector3d(n.x, n.y, n.z).normalized();
    const double heading = std::atan2(d.y(), d.x()), elevation = std::asin(d.z());
    const Eigen::Quaterniond swapped = Eigen::Quaterniond(Eigen::AngleAxisd(-elevation, Eigen::Vector3d::UnitY())) *
                                       Eigen::Quaterniond(Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()));
    if (orientAngleDeg(swapped, want) <= 2 * e.tolerance.angle_deg || orientAngleDeg(swapped, want.inverse()) <= 2 * e.tolerance.angle_deg)
      return;  // level noses: the order does not matter
    expectOrientMistake(e, key, swapped, Mistake::IntrinsicExtrinsicSwapped, seed);
    ++diagnosed;
  });
  forOrientForm("euler", [&](const Exercise& e, const Key& key, const Eigen::Quaterniond& want, int seed) {
    // The same angles about the fixed axes: the factors in the reversed order.
    const auto& v = e.as<OrientToAnswer>().target.parsed.values;
    const Eigen::Quaterniond swapped = Eigen::Quaterniond(Eigen::AngleAxisd(orientRad(v[2]), Eigen::Vector3d::UnitX())) *
                                       Eigen::Quaterniond(Eigen::AngleAxisd(orientRad(v[1]), Eigen::Vector3d::UnitY())) *
                                       Eigen::Quaterniond(Eigen::AngleAxisd(orientRad(v[0]), Eigen::Vector3d::UnitZ()));
    if (orientAngleDeg(swapped, want.inverse()) <= 2 * e.tolerance.angle_deg) return;
    expectOrientMistake(e, key, swapped, Mistake::IntrinsicExtrinsicSwapped, seed);
    ++diagnosed;
  });
  EXPECT_GT(diagnosed, 20);
}

TEST(OrientToAnswer, TheLecturesRotationAsAFileExercise) {
  // "Set the rotation 80° about (1,1,1)", any text form of the answer; the tolerance is the kind's.
  const ExerciseFile file = parseExerciseFile(
      R"({"exercises": [{"id": "o", "kind": "orient-to-answer", "target": "axis-angle 1,1,1 80"},
                        {"id": "n", "kind": "orient-to-answer", "nose": [1, 1, 0], "tolerance_deg": 2}]})",
      "orient.json");
  ASSERT_EQ(file.exercises.size(), 2u);
  const Exercise& o = file.exercises[0];
  EXPECT_EQ(o.tolerance.angle_deg, kOrientToleranceDeg);
  EXPECT_TRUE(check(o, "axis-angle 1,1,1 83").correct);
  EXPECT_TRUE(check(o, "rotvec 0.806, 0.806, 0.806 rad").correct);  // 80° (1.396 rad) times the unit axis
  EXPECT_EQ(check(o, "axis-angle 1,1,1 -80").diagnosis->mistake, Mistake::SignOrHandedness);
  EXPECT_EQ(check(o, "axis-angle 1,0,0 80").diagnosis->mistake, Mistake::WrongAxis);
  const Exercise& n = file.exercises[1];
  EXPECT_EQ(n.tolerance.angle_deg, 2.0);
  EXPECT_TRUE(check(n, "euler ZYX 45,0,0").correct);
  EXPECT_FALSE(check(n, "euler ZYX 48,0,0").correct);
  EXPECT_THROW(check(n, "euler ZYX 45,0"), AnswerError);
  // Round trip through the file format.
  const ExerciseFile again = parseExerciseFile(exerciseFileJson(file), "again.json");
  EXPECT_EQ(again.exercises[0].as<OrientToAnswer>().target.text, "axis-angle 1,1,1 80");
  EXPECT_EQ(again.exercises[1].as<OrientToAnswer>().nose, Vec3(1, 1, 0));
  EXPECT_EQ(again.exercises[1].tolerance.angle_deg, 2.0);
}

TEST(OrientToAnswer, AVerticalNoseCannotBePosed) {
  EXPECT_THROW(parseExerciseFile(R"({"exercises": [{"kind": "orient-to-answer", "nose": [0, 0, 2]}]})", "up.json"), InputError);
  EXPECT_THROW(parseExerciseFile(R"({"exercises": [{"kind": "orient-to-answer", "nose": [0, 0, 0]}]})", "zero.json"), InputError);
  EXPECT_THROW(parseExerciseFile(R"({"exercises": [{"kind": "orient-to-answer", "target": "axis-angle 0,0,0 80"}]})", "axis.json"), InputError);
}

}  // namespace
