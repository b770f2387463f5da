// The animation vocabulary (animation.hpp) and the view words (views.hpp): keyword round
// trips, refused words, and KeyframePath checked against the lecture's formulas evaluated
// here independently (eq. (39)-(42)).

#include <rotlab/animation.hpp>
#include <rotlab/views.hpp>

#include <rotlab/rotlab.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

namespace animation_test {

using namespace rotlab;
using rotlab::kPi;  // not the test helpers' own (other test files in a unity batch)

std::string messageOf(void (*f)()) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(Animation, MethodKeywordsRoundTripAndAreDistinct) {
  std::set<std::string> words;
  for (InterpolationMethod m : kAllInterpolationMethods) {
    EXPECT_EQ(parseInterpolationMethod(keyword(m)), m);
    EXPECT_EQ(parseMethodChoice(keyword(m)), (MethodChoice{false, m}));
    words.insert(keyword(m));
  }
  EXPECT_EQ(words, (std::set<std::string>{"slerp", "nlerp", "euler-lerp", "matrix-lerp", "squad"}));
  EXPECT_TRUE(parseMethodChoice("all").compare_all);
  EXPECT_EQ(keyword(parseMethodChoice("all")), "all");
}

TEST(Animation, UnknownMethodWordsAreRefusedListingTheWords) {
  const std::string e = messageOf([] { parseInterpolationMethod("Slerp"); });  // exact, lower case
  EXPECT_NE(e.find("'Slerp'"), std::string::npos) << e;
  EXPECT_NE(e.find("euler-lerp"), std::string::npos) << e;
  EXPECT_NE(messageOf([] { parseInterpolationMethod("all"); }).find("'all'"), std::string::npos);
  const std::string c = messageOf([] { parseMethodChoice("cubic"); });
  EXPECT_NE(c.find("'cubic' is not a method"), std::string::npos) << c;
  EXPECT_NE(c.find("or all"), std::string::npos) << c;
}

TEST(Views, PaneAndEditorKeywordsRoundTrip) {
  std::set<std::string> panes, editors;
  for (Pane p : kAllPanes) {
    EXPECT_EQ(parsePane(keyword(p)), p);
    panes.insert(keyword(p));
  }
  for (Editor e : kAllEditors) {
    EXPECT_EQ(parseEditor(keyword(e)), e);
    editors.insert(keyword(e));
  }
  EXPECT_EQ(panes, (std::set<std::string>{"aircraft", "gimbal", "axis", "sphere"}));
  EXPECT_EQ(editors.size(), std::size(kAllEditors));
  EXPECT_EQ(paneKeywordList(), "aircraft, gimbal, axis, sphere");
  EXPECT_EQ(editorKeywordList(), "euler, axis-angle, quaternion, matrix, text, keyframes, exercise, conventions");
}

TEST(Views, UnknownWordsAreRefusedListingTheWords) {
  EXPECT_EQ(messageOf([] { parsePane("teapot"); }), "'teapot' is not a pane; expected one of aircraft, gimbal, axis, sphere");
  const std::string e = messageOf([] { parseEditor("slider"); });
  EXPECT_NE(e.find("'slider' is not an editor"), std::string::npos) << e;
  EXPECT_NE(e.find("keyframes, exercise"), std::string::npos) << e;
  EXPECT_NE(messageOf([] { parsePane("Axis"); }).find("'Axis'"), std::string::npos);
  EXPECT_NE(messageOf([] { parsePane(""); }).find("is not a pane"), std::string::npos);
}

TEST(KeyframePath, AnEmptyKeyListIsRefused) {
  EXPECT_THROW(KeyframePath({}, EulerSequence::parse("ZXZ")), InputError);
}

TEST(KeyframePath, EveryMethodHitsTheKeysAndStaysFiniteThroughAHalfTurn) {
  // Identity to 180 deg about z: the lerped matrix at t = 1/2 is diag(0, 0, 1), singular.
  const std::vector<Rotation> keys = {Rotation::identity(), Rotation::fromAxisAngle(Vec3(0, 0, 1), kPi),
                                      Rotation::fromAxisAngle(Vec3(1, 0, 0), kPi)};
  const KeyframePath path(keys, EulerSequence::parse("ZYX"));
  EXPECT_DOUBLE_EQ(path.lastU(), 2.0);
  for (InterpolationMethod m : kAllInterpolationMethods) {
    for (std::size_t k = 0; k < keys.size(); ++k)
      EXPECT_TRUE(path.evaluate(m, static_cast<double>(k)).isApprox(keys[k], 1e-9)) << keyword(m) << " key " << k;
    for (double u = 0.0; u <= 2.0; u += 0.125) {
      const Mat3 r = path.evaluate(m, u).matrix();
      for (int c = 0; c < 3; ++c)
        for (int row = 0; row < 3; ++row) ASSERT_TRUE(std::isfinite(r[c][row])) << keyword(m) << " u " << u;
    }
    // Outside [0, lastU()] (and NaN) the playhead is clamped.
    EXPECT_TRUE(path.evaluate(m, -3.0).isApprox(keys.front(), 1e-9)) << keyword(m);
    EXPECT_TRUE(path.evaluate(m, 7.0).isApprox(keys.back(), 1e-9)) << keyword(m);
    EXPECT_TRUE(path.evaluate(m, std::nan("")).isApprox(keys.front(), 1e-9)) << keyword(m);
  }
}

TEST(KeyframePath, SlerpAndNlerpStayOnTheShortestArcAboutTheKeysAxis) {
  // Keys about one axis: slerp turns by t * angle (eq. (40)); nlerp keeps the axis, with the
  // angle of the normalized chord (below).
  const Vec3 axis = glm::normalize(Vec3(1, 2, 3));
  const double angle_rad = 2.5;
  const KeyframePath path({Rotation::identity(), Rotation::fromAxisAngle(axis, angle_rad)}, EulerSequence::parse("ZXZ"));
  for (double t : {0.1, 0.25, 0.5, 0.9}) {
    EXPECT_TRUE(path.evaluate(InterpolationMethod::Slerp, t).isApprox(Rotation::fromAxisAngle(axis, t * angle_rad), 1e-12))
        << t;
    // nlerp of q0 = 1 and q1 = (cos a/2, sin a/2 u): tan(theta/2) = t sin(a/2) / ((1-t) + t cos(a/2)).
    const double half = angle_rad / 2.0;
    const double theta_rad = 2.0 * std::atan2(t * std::sin(half), (1.0 - t) + t * std::cos(half));
    EXPECT_TRUE(path.evaluate(InterpolationMethod::Nlerp, t).isApprox(Rotation::fromAxisAngle(axis, theta_rad), 1e-12))
        << t;
  }
}

TEST(KeyframePath, EulerLerpMovesTheAnglesLinearly) {
  const EulerSequence seq = EulerSequence::parse("ZYX");
  const EulerAnglesRad a0{0.1, 0.2, 0.3}, a1{1.1, -0.4, 0.9};
  const KeyframePath path({Rotation::fromEuler(seq, a0), Rotation::fromEuler(seq, a1)}, seq);
  const double t = 0.3;
  const EulerAnglesRad at = path.eulerAnglesAt(t);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(at[k], (1.0 - t) * a0[k] + t * a1[k], 1e-12) << k;
  EXPECT_TRUE(path.evaluate(InterpolationMethod::EulerLerp, t).isApprox(Rotation::fromEuler(seq, at), 1e-12));
}

TEST(KeyframePath, MatrixLerpIsTheNearestRotationOfTheLerpedMatrix) {
  // Eq. (39) between two rotations about z: (1-t) R0 + t R1 is a rotation about z by the
  // mean direction scaled; its nearest rotation turns by atan2((1-t) s0 + t s1, (1-t) c0 + t c1).
  const double b0 = 0.2, b1 = 1.6, t = 0.4;
  const KeyframePath path({Rotation::fromAxisAngle(Vec3(0, 0, 1), b0), Rotation::fromAxisAngle(Vec3(0, 0, 1), b1)},
                          EulerSequence::parse("ZXZ"));
  const double expected_rad =
      std::atan2((1 - t) * std::sin(b0) + t * std::sin(b1), (1 - t) * std::cos(b0) + t * std::cos(b1));
  EXPECT_TRUE(path.evaluate(InterpolationMethod::MatrixLerp, t)
                  .isApprox(Rotation::fromAxisAngle(Vec3(0, 0, 1), expected_rad), 1e-12));
}

}  // namespace animation_test
