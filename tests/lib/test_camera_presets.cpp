// The lecture's camera head/pitch/roll (eq. (7)-(10)) and the aircraft yaw/pitch/roll (figure 3).

#include "test_support.hpp"

namespace {

using namespace rotlab_test;
using rotlab::HeadPitchRollRad;

/// Eq. (7) transcribed in the test, entry by entry as printed.
Eigen::Matrix3d eq7(double h, double p, double r) {
  const double ch = std::cos(h), sh = std::sin(h), cp = std::cos(p), sp = std::sin(p), cr = std::cos(r),
               sr = std::sin(r);
  Eigen::Matrix3d e;
  e << cr * ch - sr * sp * sh, -sr * cp, cr * sh + sr * sp * ch,  //
      sr * ch + cr * sp * sh, cr * cp, sr * sh - cr * sp * ch,    //
      -cp * sh, sp, cp * ch;
  return e;
}

TEST(CameraPreset, SequenceNames) {
  EXPECT_EQ(rotlab::cameraHeadPitchRollSequence().name(), "yxz");
  EXPECT_EQ(rotlab::aircraftYawPitchRollSequence().name(), "ZYX");
}

// Eq. (7) against the general y-x-z code, term by term, over random angles. The general code
// multiplies three matrices, eq. (7) sums products: a few ulps apart (2e-15).
TEST(CameraPreset, Eq7_MatchesGeneralYxzSequenceTermByTerm) {
  TestRng rng(7);
  for (int n = 0; n < 2000; ++n) {
    const double h = rng.uniform(-kPi, kPi), p = rng.uniform(-kPi, kPi), r = rng.uniform(-kPi, kPi);
    const Mat3 lecture = rotlab::cameraMatrixEq7({h, p, r});
    const Mat3 general = rotlab::eulerToMatrix(rotlab::cameraHeadPitchRollSequence(), {h, p, r});
    const Eigen::Matrix3d mine = eq7(h, p, r);
    for (int row = 0; row < 3; ++row)
      for (int col = 0; col < 3; ++col) {
        EXPECT_NEAR(rotlab::at(lecture, row, col), rotlab::at(general, row, col), 2e-15)
            << "R" << row + 1 << col + 1 << " h=" << h << " p=" << p << " r=" << r;
        EXPECT_NEAR(rotlab::at(lecture, row, col), mine(row, col), 2e-15) << "R" << row + 1 << col + 1;
      }
    // And E(h,p,r) = R_z(r) R_x(p) R_y(h): head first, about fixed axes (Eigen).
    const Eigen::Matrix3d ref = (Eigen::AngleAxisd(r, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(p, Eigen::Vector3d::UnitX()) *
                                 Eigen::AngleAxisd(h, Eigen::Vector3d::UnitY()))
                                    .toRotationMatrix();
    EXPECT_LT(maxAbsDiff(lecture, ref), 2e-15);
  }
}

// Eq. (8)-(10) recover h, p, r for p in (-90, 90) deg (h, r in (-180, 180)). p is kept 0.01
// rad from +-90 deg so h and r are well conditioned (error ~ eps / cos p < 1e-13).
TEST(CameraPreset, Eq8to10_RecoverAnglesForPitchInsideRange) {
  TestRng rng(8);
  for (int n = 0; n < 2000; ++n) {
    const double h = rng.uniform(-kPi, kPi), p = rng.uniform(-kPi / 2 + 0.01, kPi / 2 - 0.01),
                 r = rng.uniform(-kPi, kPi);
    const HeadPitchRollRad got = rotlab::cameraAnglesEq8to10(fromEigen(eq7(h, p, r)));
    EXPECT_NEAR(angleDiff(got.head_rad, h), 0.0, 1e-12);
    EXPECT_NEAR(got.pitch_rad, p, 1e-12);
    EXPECT_NEAR(angleDiff(got.roll_rad, r), 0.0, 1e-12);
  }
}

// Eq. (9)'s arcsin ambiguity: p outside [-90, 90] comes back as the other branch
// (h + 180, 180 - p, r + 180), which still rebuilds the matrix.
TEST(CameraPreset, Eq8to10_ArcsinAmbiguityGivesOtherBranchThatRebuilds) {
  TestRng rng(9);
  for (int n = 0; n < 2000; ++n) {
    const double h = rng.uniform(-kPi, kPi), r = rng.uniform(-kPi, kPi);
    double p = rng.uniform(kPi / 2 + 0.01, kPi - 0.01);
    if (n % 2) p = -p;
    const Eigen::Matrix3d m = eq7(h, p, r);
    const HeadPitchRollRad got = rotlab::cameraAnglesEq8to10(fromEigen(m));
    const double expected_p = (p > 0 ? kPi : -kPi) - p;
    EXPECT_NEAR(got.pitch_rad, expected_p, 1e-12);
    EXPECT_NEAR(angleDiff(got.head_rad, h + kPi), 0.0, 1e-12);
    EXPECT_NEAR(angleDiff(got.roll_rad, r + kPi), 0.0, 1e-12);
    EXPECT_LT(maxAbsDiff(eq7(got.head_rad, got.pitch_rad, got.roll_rad), m), 1e-14);
    EXPECT_GT(std::abs(got.pitch_rad - p), 0.01);  // indeed not the angle we put in
  }
}

// Rounding can push R32 past 1: eq. (9) is clamped, no NaN.
TEST(CameraPreset, Eq9_ClampedNoNaN) {
  Eigen::Matrix3d m = eq7(0.3, kPi / 2, -0.2);
  m(2, 1) = 1.0 + 4e-16;
  const HeadPitchRollRad got = rotlab::cameraAnglesEq8to10(fromEigen(m));
  EXPECT_TRUE(std::isfinite(got.head_rad));
  EXPECT_TRUE(std::isfinite(got.pitch_rad));
  EXPECT_TRUE(std::isfinite(got.roll_rad));
  EXPECT_NEAR(got.pitch_rad, kPi / 2, 1e-15);
}

// cameraAngles: both branches; the primary agrees with eq. (8)-(10) for p in (-90, 90), the
// alternative is (h + 180, 180 - p, r + 180); both rebuild.
TEST(CameraPreset, Eq8to10_CameraAnglesGivesBothBranches) {
  TestRng rng(10);
  for (int n = 0; n < 1000; ++n) {
    const double h = rng.uniform(-kPi, kPi), p = rng.uniform(-kPi / 2 + 0.01, kPi / 2 - 0.01),
                 r = rng.uniform(-kPi, kPi);
    const Eigen::Matrix3d m = eq7(h, p, r);
    const rotlab::EulerSolution sol = rotlab::cameraAngles(fromEigen(m));
    EXPECT_FALSE(sol.gimbal_lock);
    EXPECT_EQ(sol.sequence, rotlab::cameraHeadPitchRollSequence());
    EXPECT_LT(maxAngleDiff(sol.angles_rad, {h, p, r}), 1e-12) << str(sol.angles_rad);
    ASSERT_TRUE(sol.alternative_rad.has_value());
    const auto alt = *sol.alternative_rad;
    EXPECT_LT(maxAngleDiff(alt, {h + kPi, kPi - p, r + kPi}), 1e-12) << str(alt);
    EXPECT_LT(maxAbsDiff(eq7(alt[0], alt[1], alt[2]), m), 1e-14);
    const HeadPitchRollRad lit = rotlab::cameraAnglesEq8to10(fromEigen(m));
    EXPECT_LT(maxAngleDiff(sol.angles_rad, {lit.head_rad, lit.pitch_rad, lit.roll_rad}), 1e-12);
  }
}

TEST(CameraPreset, Eq8to10_CameraAnglesAtGimbalLock) {
  // p = 90 deg: E = R_z(r) R_x(90) R_y(h); only h + r or similar is determined.
  const Eigen::Matrix3d m = eq7(0.4, kPi / 2, 0.3);
  const rotlab::EulerSolution sol = rotlab::cameraAngles(fromEigen(m));
  EXPECT_TRUE(sol.gimbal_lock);
  EXPECT_EQ(sol.angles_rad[2], 0.0);
  EXPECT_FALSE(sol.alternative_rad.has_value());
  EXPECT_LT(maxAbsDiff(eq7(sol.angles_rad[0], sol.angles_rad[1], sol.angles_rad[2]), m), 1e-14);
}

// Figure 3: yaw about z, then pitch about the new y, then roll about the newest x:
// R = R_z(yaw) R_y(pitch) R_x(roll).
TEST(AircraftPreset, Figure3_ZyxYawPitchRoll) {
  TestRng rng(33);
  for (int n = 0; n < 500; ++n) {
    const double yaw = rng.uniform(-kPi, kPi), pitch = rng.uniform(-kPi / 2 + 0.01, kPi / 2 - 0.01),
                 roll = rng.uniform(-kPi, kPi);
    const Eigen::Matrix3d ref = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                    .toRotationMatrix();
    const Mat3 got = rotlab::aircraftMatrix({yaw, pitch, roll});
    EXPECT_LT(maxAbsDiff(got, ref), 2e-15);
    const rotlab::EulerSolution sol = rotlab::aircraftAngles(got);
    EXPECT_LT(maxAngleDiff(sol.angles_rad, {yaw, pitch, roll}), 1e-12) << str(sol.angles_rad);
  }
}

}  // namespace
