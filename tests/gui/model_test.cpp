// RotationModel: the single source of truth. Expectations come from hand-derived formulas
// (basic rotations applied to basis vectors), never from the model's own output.
#include <rotlab/ui/rotation_model.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <limits>
#include <optional>
#include <vector>

namespace rotlab::ui {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

void expectVecNear(const Vec3& a, const Vec3& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

bool allFinite(const RotationModel& m) {
  const Quaternion& q = m.rotation().quaternion();
  bool ok = std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
  for (double a : m.eulerAnglesRad()) ok = ok && std::isfinite(a);
  return ok && std::isfinite(m.playheadU()) && std::isfinite(m.speedSegmentsPerSecond());
}

TEST(Model, EulerEditKeepsAnglesAsEdited) {
  RotationModel m;
  m.setSequence(EulerSequence::parse("ZYX"));
  // Middle angle 100 deg is outside the extraction range [-90, 90]: re-extraction would jump
  // to the other branch; the model must keep what the user set.
  const EulerAnglesRad edited{degToRad(10.0), degToRad(100.0), degToRad(0.0)};
  m.setEulerAnglesRad(edited);
  EXPECT_EQ(m.eulerAnglesRad(), edited);
  // Intrinsic ZYX (a, b, c): R = Rz(a) Ry(b) Rx(c), so R e_x = (cos a cos b, sin a cos b, -sin b).
  const double a = edited[0], b = edited[1];
  expectVecNear(m.rotation().apply(Vec3(1, 0, 0)), Vec3(std::cos(a) * std::cos(b), std::sin(a) * std::cos(b), -std::sin(b)));
  // One slider moving keeps the other two.
  m.setEulerAngleRad(2, degToRad(25.0));
  EXPECT_DOUBLE_EQ(m.eulerAnglesRad()[0], edited[0]);
  EXPECT_DOUBLE_EQ(m.eulerAnglesRad()[1], edited[1]);
  EXPECT_DOUBLE_EQ(m.eulerAnglesRad()[2], degToRad(25.0));
}

TEST(Model, OtherEditsReExtractTheAngles) {
  RotationModel m;
  m.setSequence(EulerSequence::parse("ZYX"));
  m.setEulerAnglesRad({degToRad(10.0), degToRad(100.0), 0.0});
  m.setRotation(m.rotation());  // any non-Euler edit: angles come back in the primary range
  EXPECT_LE(std::abs(m.eulerAnglesRad()[1]), kPi / 2 + 1e-12);
  // A pure rotation about z by 90 deg in ZYX is yaw 90, pitch 0, roll 0.
  m.setAxisAngle(Vec3(0, 0, 2), degToRad(90.0));
  EXPECT_NEAR(m.eulerAnglesRad()[0], kPi / 2, 1e-12);
  EXPECT_NEAR(m.eulerAnglesRad()[1], 0.0, 1e-12);
  EXPECT_NEAR(m.eulerAnglesRad()[2], 0.0, 1e-12);
}

TEST(Model, SequenceChangeKeepsTheRotation) {
  RotationModel m;
  m.setAxisAngle(Vec3(1, 2, 3), 1.0);
  const Vec3 before = m.rotation().apply(Vec3(0.3, -0.2, 0.9));
  for (const EulerSequence& seq : EulerSequence::all()) {
    m.setSequence(seq);
    EXPECT_EQ(m.sequence(), seq);
    expectVecNear(m.rotation().apply(Vec3(0.3, -0.2, 0.9)), before, 1e-12);
  }
}

TEST(Model, InvalidInputIsRefusedAndNothingChanges) {
  RotationModel m;
  m.setAxisAngle(Vec3(0, 1, 0), 0.5);
  const Quaternion q0 = m.rotation().quaternion();
  int signals_seen = 0;
  QObject::connect(&m, &RotationModel::changed, [&signals_seen] { ++signals_seen; });
  EXPECT_THROW(m.setEulerAngleRad(1, kNan), InputError);
  EXPECT_THROW(m.setEulerAnglesRad({0.0, kInf, 0.0}), InputError);
  EXPECT_THROW(m.setEulerAngleRad(3, 0.1), InputError);
  EXPECT_THROW(m.setQuaternion(Quaternion::fromWxyz(0, 0, 0, 0)), InputError);
  EXPECT_THROW(m.setQuaternion(Quaternion::fromWxyz(kNan, 0, 0, 0)), InputError);
  EXPECT_THROW(m.setAxisAngle(Vec3(0, 0, 0), 1.0), InputError);
  EXPECT_THROW(m.setAxisAngle(Vec3(1, 0, 0), kNan), InputError);
  EXPECT_THROW(m.setSpeedSegmentsPerSecond(-1.0), InputError);
  EXPECT_THROW(m.setSpeedSegmentsPerSecond(kNan), InputError);
  EXPECT_THROW(m.setGimbalWarningBandRad(kNan), InputError);
  EXPECT_THROW(m.setPlayheadU(kNan), InputError);
  EXPECT_THROW(m.removeKeyframe(0), InputError);
  EXPECT_THROW(m.setFromText("quat nan,0,0,0"), InputError);
  EXPECT_THROW(m.setFromText("axis-angle 0,0,0 30"), InputError);
  EXPECT_THROW(m.setFromText("euler ZXZ 1,2"), InputError);
  EXPECT_THROW(m.setFromText("banana"), InputError);
  EXPECT_EQ(signals_seen, 0);
  EXPECT_EQ(m.rotation().quaternion(), q0);
  EXPECT_TRUE(allFinite(m));
}

TEST(Model, TextFormSetsRotationAndKeepsTypedEulerAngles) {
  RotationModel m;
  ASSERT_NO_THROW(m.setFromText("axis-angle 0,0,1 90"));
  expectVecNear(m.rotation().apply(Vec3(1, 0, 0)), Vec3(0, 1, 0));
  ASSERT_NO_THROW(m.setFromText("euler zyx 10,20,200"));
  EXPECT_EQ(m.sequence().name(), "zyx");
  EXPECT_DOUBLE_EQ(m.eulerAnglesRad()[2], degToRad(200.0));  // as typed, not wrapped
}

TEST(Model, PresetsAreTheLecturesRotations) {
  RotationModel m;
  m.applyPreset(Preset::Eighty_deg_about_111);
  EXPECT_NEAR(m.rotation().angleRad(), degToRad(80.0), 1e-12);
  expectVecNear(m.rotation().apply(Vec3(1, 1, 1)), Vec3(1, 1, 1), 1e-12);  // the axis stays
  m.applyPreset(Preset::CameraHeadPitchRoll);
  EXPECT_EQ(m.sequence().name(), "yxz");  // extrinsic y-x-z, eq. (7)
  m.applyPreset(Preset::AircraftYawPitchRoll);
  EXPECT_EQ(m.sequence().name(), "ZYX");
  m.applyPreset(Preset::Identity);
  EXPECT_NEAR(m.rotation().angleRad(), 0.0, 1e-15);
}

TEST(Model, GimbalWarningBand) {
  RotationModel m;
  m.setSequence(EulerSequence::parse("ZYX"));
  m.setEulerAnglesRad({0.3, degToRad(30.0), 0.2});
  EXPECT_FALSE(m.gimbalNearLock());
  EXPECT_FALSE(m.viewState().gimbal_near_lock);
  m.setEulerAnglesRad({0.3, degToRad(-85.0), 0.2});  // within the default 10 deg band of -90
  EXPECT_TRUE(m.gimbalNearLock());
  m.applyPreset(Preset::GimbalLock);
  EXPECT_NEAR(m.eulerAnglesRad()[1], kPi / 2, 1e-15);
  EXPECT_TRUE(m.viewState().gimbal_near_lock);
  // Proper Euler: singular at 0 and 180 deg.
  m.setSequence(EulerSequence::parse("ZXZ"));
  m.setEulerAnglesRad({0.3, degToRad(175.0), 0.2});
  EXPECT_TRUE(m.gimbalNearLock());
  m.setEulerAnglesRad({0.3, degToRad(90.0), 0.2});
  EXPECT_FALSE(m.gimbalNearLock());
  m.setGimbalWarningBandRad(0.0);
  m.setEulerAnglesRad({0.3, degToRad(179.0), 0.2});
  EXPECT_FALSE(m.gimbalNearLock());
}

TEST(Model, KeyframeEditing) {
  RotationModel m;
  m.setAxisAngle(Vec3(1, 0, 0), 0.1);
  m.addKeyframe();
  m.setAxisAngle(Vec3(0, 1, 0), 0.2);
  m.addKeyframe();
  m.setAxisAngle(Vec3(0, 0, 1), 0.3);
  m.addKeyframe();
  ASSERT_EQ(m.keyframes().size(), 3u);
  EXPECT_NEAR(m.keyframes()[1].angleRad(), 0.2, 1e-15);
  m.moveKeyframe(2, 0);  // z, x, y
  expectVecNear(m.keyframes()[0].axisAngle().axis, Vec3(0, 0, 1));
  m.replaceKeyframe(1, Rotation::fromAxisAngle(Vec3(0, 1, 1), 0.4));
  EXPECT_NEAR(m.keyframes()[1].angleRad(), 0.4, 1e-15);
  m.removeKeyframe(0);
  ASSERT_EQ(m.keyframes().size(), 2u);
  m.goToKeyframe(1);
  expectVecNear(m.rotation().axisAngle().axis, Vec3(0, 1, 0));
  EXPECT_DOUBLE_EQ(m.playheadU(), 1.0);
  EXPECT_THROW(m.moveKeyframe(0, 5), InputError);
  EXPECT_THROW(m.replaceKeyframe(-1, Rotation::identity()), InputError);
}

TEST(Model, AnimationPlaysLoopsAndStops) {
  RotationModel m;
  m.setKeyframes({Rotation::identity(), Rotation::fromAxisAngle(Vec3(0, 0, 1), kPi / 2)});
  m.setMethod(InterpolationMethod::Slerp);
  m.setSpeedSegmentsPerSecond(1.0);
  m.setPlayheadU(0.5);
  // Slerp half way from identity to 90 deg about z is 45 deg about z.
  expectVecNear(m.rotation().apply(Vec3(1, 0, 0)), Vec3(std::cos(kPi / 4), std::sin(kPi / 4), 0.0));
  m.setLooping(false);
  m.play();
  EXPECT_TRUE(m.isPlaying());
  m.advanceSeconds(0.25);
  EXPECT_NEAR(m.playheadU(), 0.75, 1e-12);
  m.advanceSeconds(1.0);  // past the end: stops on the last key
  EXPECT_DOUBLE_EQ(m.playheadU(), 1.0);
  EXPECT_FALSE(m.isPlaying());
  expectVecNear(m.rotation().apply(Vec3(1, 0, 0)), Vec3(0, 1, 0));
  m.setLooping(true);
  m.play();  // from the start again, since the playhead was at the end
  EXPECT_DOUBLE_EQ(m.playheadU(), 0.0);
  m.advanceSeconds(1.25);
  EXPECT_NEAR(m.playheadU(), 0.25, 1e-12);
  EXPECT_TRUE(m.isPlaying());
  m.togglePlay();
  EXPECT_FALSE(m.isPlaying());
}

TEST(Model, EveryMethodStaysFiniteEvenThroughAHalfTurn) {
  RotationModel m;
  // Identity to 180 deg about z: the lerped matrix at t = 1/2 is diag(0, 0, 1), singular.
  m.setKeyframes({Rotation::identity(), Rotation::fromAxisAngle(Vec3(0, 0, 1), kPi),
                  Rotation::fromAxisAngle(Vec3(1, 0, 0), kPi)});
  for (InterpolationMethod method : kAllInterpolationMethods) {
    m.setMethod(method);
    for (double u = 0.0; u <= 2.0; u += 0.125) {
      m.setPlayheadU(u);
      ASSERT_TRUE(allFinite(m)) << "method " << static_cast<int>(method) << " u " << u;
    }
    // Keys are hit exactly by every method.
    m.setPlayheadU(1.0);
    EXPECT_TRUE(m.rotation().isApprox(m.keyframes()[1], 1e-9)) << static_cast<int>(method);
  }
}

TEST(Model, MethodKeywordShowsOneMethodOrComparesAll) {
  RotationModel m;
  m.setMethodKeyword("all");
  EXPECT_TRUE(m.compareAll());
  m.setMethodKeyword("squad");
  EXPECT_FALSE(m.compareAll());
  EXPECT_EQ(m.method(), InterpolationMethod::Squad);
  m.setMethodKeyword("all");
  int signals_seen = 0;
  QObject::connect(&m, &RotationModel::changed, [&signals_seen] { ++signals_seen; });
  try {
    m.setMethodKeyword("Slerp");  // keywords are lower case, as in the keyframe files
    ADD_FAILURE() << "an unknown method word was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'Slerp'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(signals_seen, 0);
  EXPECT_TRUE(m.compareAll());
  EXPECT_EQ(m.method(), InterpolationMethod::Squad);
}

TEST(Model, EulerLerpMovesTheAnglesLinearly) {
  RotationModel m;
  m.setSequence(EulerSequence::parse("ZYX"));
  m.setKeyframes({Rotation::fromEuler(m.sequence(), {0.0, 0.0, 0.0}),
                  Rotation::fromEuler(m.sequence(), {degToRad(80.0), degToRad(40.0), degToRad(20.0)})});
  m.setMethod(InterpolationMethod::EulerLerp);
  m.setPlayheadU(0.25);
  EXPECT_NEAR(m.eulerAnglesRad()[0], degToRad(20.0), 1e-12);
  EXPECT_NEAR(m.eulerAnglesRad()[1], degToRad(10.0), 1e-12);
  EXPECT_NEAR(m.eulerAnglesRad()[2], degToRad(5.0), 1e-12);
}

TEST(Model, ViewStateCarriesEverythingAndViewStateAtChangesNothing) {
  RotationModel m;
  m.setKeyframes({Rotation::fromAxisAngle(Vec3(1, 0, 0), 0.3), Rotation::fromAxisAngle(Vec3(0, 1, 0), 0.6)});
  m.setCompareAll(true);
  m.setTracedBodyAxis(Axis::Z);
  m.setShowStartGhost(false);
  const ViewState s = m.viewState();
  EXPECT_EQ(s.keyframes.size(), 2u);
  EXPECT_EQ(s.compared_methods.size(), std::size(kAllInterpolationMethods));
  EXPECT_EQ(s.traced_body_axis, Axis::Z);
  EXPECT_FALSE(s.show_start_ghost);
  EXPECT_TRUE(s.start_rotation.isApprox(m.keyframes()[0]));
  const Quaternion before = m.rotation().quaternion();
  const ViewState later = m.viewStateAt(1.0);
  EXPECT_TRUE(later.rotation.isApprox(m.keyframes()[1], 1e-12));
  EXPECT_DOUBLE_EQ(later.animation_u, 1.0);
  EXPECT_EQ(m.rotation().quaternion(), before);
  m.setCompareAll(false);
  EXPECT_EQ(m.viewState().compared_methods.size(), 1u);
}

TEST(Model, StagedAnimationReachesEachStageAndLeavesTheKeyframesAlone) {
  RotationModel m;
  const std::vector<Rotation> keys{Rotation::identity(), Rotation::fromAxisAngle(Vec3(0, 1, 0), 0.7)};
  m.setKeyframes(keys);
  const double a = 0.6, b = 0.8, c = 0.5;
  // Intrinsic ZXZ (a, b, c): R = Rz(a) Rx(b) Rz(c), eq. (6); stage k turns the k-th ring.
  const Rotation r1 = Rotation::fromBasic(Axis::Z, a);
  const Rotation r2 = r1 * Rotation::fromBasic(Axis::X, b);
  const Rotation r3 = r2 * Rotation::fromBasic(Axis::Z, c);
  const double seconds_per_stage = 0.5;
  for (bool ring_by_ring : {false, true}) {
    std::vector<AnimationStage> stages{{r1, std::nullopt}, {r2, std::nullopt}, {r3, std::nullopt}};
    if (ring_by_ring) {
      stages[0].euler_angles_rad = EulerAnglesRad{a, 0.0, 0.0};
      stages[1].euler_angles_rad = EulerAnglesRad{a, b, 0.0};
      stages[2].euler_angles_rad = EulerAnglesRad{a, b, c};
    }
    m.setSequence(EulerSequence::parse("xyz"));
    m.playStages(stages, seconds_per_stage,
                 ring_by_ring ? std::optional<EulerSequence>(EulerSequence::parse("ZXZ")) : std::nullopt);
    ASSERT_TRUE(m.isPlayingStages());
    EXPECT_EQ(m.sequence().name(), ring_by_ring ? "ZXZ" : "xyz");
    EXPECT_TRUE(m.rotation().isApprox(Rotation::identity(), 1e-12));  // starts at the identity
    const Rotation* ends[] = {&r1, &r2, &r3};
    Rotation last = m.rotation();
    for (int stage = 0; stage < 3; ++stage) {
      for (int step = 0; step < 50; ++step) {
        m.advanceClock(0.01);
        // Each 10 ms turns at most 1/50 of the stage's one angle (both paths turn about one axis).
        EXPECT_LT(angularDistance(m.rotation().quaternion(), last.quaternion()), 0.8 / 50.0 + 1e-9);
        last = m.rotation();
        if (step == 24 && stage == 1) {  // halfway through the second stage: half of b
          EXPECT_TRUE(m.rotation().isApprox(r1 * Rotation::fromBasic(Axis::X, 0.5 * b), 1e-9));
        }
      }
      EXPECT_TRUE(m.rotation().isApprox(*ends[stage], 1e-9)) << "stage " << stage;
      if (ring_by_ring) {
        const auto k = static_cast<std::size_t>(stage);
        EXPECT_NEAR(m.eulerAnglesRad()[k], (EulerAnglesRad{a, b, c})[k], 1e-9);
      }
    }
    m.advanceClock(0.1);
    EXPECT_FALSE(m.isPlayingStages());
    EXPECT_TRUE(m.stageProgress().finished);
    EXPECT_TRUE(m.rotation().isApprox(r3, 1e-9));
    // The user's keyframes are exactly as they were.
    ASSERT_EQ(m.keyframes().size(), keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i) EXPECT_EQ(m.keyframes()[i].quaternion(), keys[i].quaternion());
  }

  // Keyframe playback stops a staged animation, and a staged animation pauses playback.
  m.playStages({{r1, std::nullopt}}, seconds_per_stage);
  m.play();
  EXPECT_TRUE(m.isPlaying());
  EXPECT_FALSE(m.isPlayingStages());
  m.setPlayheadU(0.0);
  m.advanceClock(0.2);  // the clock moves the playhead now, not the stages
  EXPECT_NEAR(m.playheadU(), 0.2 * m.speedSegmentsPerSecond(), 1e-12);
  m.playStages({{r1, std::nullopt}}, seconds_per_stage);
  EXPECT_FALSE(m.isPlaying());
  EXPECT_TRUE(m.isPlayingStages());
  // An edit of the rotation stops it where the user put it.
  const Rotation edited = Rotation::fromAxisAngle(Vec3(1, 0, 0), 0.3);
  m.setRotation(edited);
  EXPECT_FALSE(m.isPlayingStages());
  m.advanceClock(1.0);
  EXPECT_TRUE(m.rotation().isApprox(edited, 1e-15));
  EXPECT_THROW(m.playStages({{r1, std::nullopt}}, 0.0), InputError);
  EXPECT_THROW(m.playStages({{r1, std::nullopt}}, 1.0, EulerSequence::parse("ZXZ")), InputError);  // no angles
  EXPECT_FALSE(m.isPlayingStages());
}

}  // namespace
}  // namespace rotlab::ui
