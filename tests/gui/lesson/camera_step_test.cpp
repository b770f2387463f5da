// The camera steps of the shipped lecture (`camera: yes`): the window shows the "Camera" pane,
// not the aircraft, and the camera scene draws a frustum that looks along the camera's own -z
// with its up marker along its own y, turned by the step's E(h, p, r) of eq. (7) (the test
// multiplies R_z(r) R_x(p) R_y(h) out itself). Runs in the gui_lesson_window group.
#include "gui_test_support.hpp"

#include "lesson/camera_scene.hpp"
#include "lesson/classroom_mode.hpp"
#include "lesson/lesson_controller.hpp"
#include "lesson/lesson_export.hpp"
#include "scene_render.hpp"
#include <rotlab/ui/main_window.hpp>
#include <rotlab/ui/pane_widget.hpp>
#include <rotlab/ui/rotation_model.hpp>

#include <rotlab/lesson/lesson.hpp>

#include <QCoreApplication>
#include <QTest>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>

namespace rotlab::ui {
namespace {

using Mat3Rows = std::array<std::array<double, 3>, 3>;

std::filesystem::path cameraTestShippedLesson() {
  std::filesystem::path p = lesson::shippedLessonPath(QCoreApplication::applicationDirPath().toStdString());
  if (p.empty()) p = std::filesystem::path(ROTLAB_TEST_SOURCE_DIR) / "lessons" / "lecture.md";
  return p;
}

// E(h, p, r) = R_z(r) R_x(p) R_y(h) of eq. (7), written out by the test (degrees in).
Mat3Rows cameraTestE(double h_deg, double p_deg, double r_deg) {
  const double k = std::numbers::pi / 180.0;
  const double ch = std::cos(h_deg * k), sh = std::sin(h_deg * k), cp = std::cos(p_deg * k), sp = std::sin(p_deg * k),
               cr = std::cos(r_deg * k), sr = std::sin(r_deg * k);
  return {{{cr * ch - sr * sp * sh, -sr * cp, cr * sh + sr * sp * ch},
           {sr * ch + cr * sp * sh, cr * cp, sr * sh - cr * sp * ch},
           {-cp * sh, sp, cp * ch}}};
}

Vec3 cameraTestApply(const Mat3Rows& m, const Vec3& v) {
  return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z, m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
          m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
}

double cameraTestDot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 cameraTestUnit(const Vec3& a) { return a / std::sqrt(cameraTestDot(a, a)); }

int firstCameraStep(const lesson::Lesson& lesson) {
  for (const lesson::Step& s : lesson.steps)
    if (s.camera) return s.number;
  return 0;
}

// The frustum of a scene showing `rotation`: its axis (eye to the far rectangle's centre) and
// its up direction (the far rectangle's centre to the up marker), both unit.
std::pair<Vec3, Vec3> frustumDirections(const CameraScene& scene) {
  const auto p = scene.frustumPointsWorld();
  const Vec3 centre = (p[1] + p[2] + p[3] + p[4]) / 4.0;
  return {cameraTestUnit(centre - p[0]), cameraTestUnit(p[5] - centre)};
}

TEST(LessonCameraScene, FrustumLooksAlongMinusZWithUpY) {
  CameraScene scene;
  ViewState state;
  scene.update(state);
  auto [view, up] = frustumDirections(scene);
  EXPECT_NEAR(cameraTestDot(view, {0.0, 0.0, -1.0}), 1.0, 1e-12);
  EXPECT_NEAR(cameraTestDot(up, {0.0, 1.0, 0.0}), 1.0, 1e-12);
  // The far rectangle: the corners right-up, left-up, left-down, right-down seen from the eye.
  const auto p = scene.frustumPointsWorld();
  EXPECT_GT(p[1].x, 0.0);
  EXPECT_GT(p[1].y, 0.0);
  EXPECT_LT(p[2].x, 0.0);
  EXPECT_LT(p[3].y, 0.0);
  // Turned by the step's E (h 40, p 25, r -15): view E(-e_z), up E e_y.
  const Mat3Rows e = cameraTestE(40.0, 25.0, -15.0);
  state.rotation = Rotation::fromEuler(EulerSequence::parse("yxz"), {degToRad(40.0), degToRad(25.0), degToRad(-15.0)});
  scene.update(state);
  std::tie(view, up) = frustumDirections(scene);
  EXPECT_NEAR(cameraTestDot(view, cameraTestApply(e, {0.0, 0.0, -1.0})), 1.0, 1e-9);
  EXPECT_NEAR(cameraTestDot(up, cameraTestApply(e, {0.0, 1.0, 0.0})), 1.0, 1e-9);
}

TEST(LessonCameraScene, DrawsTheFrustumInItsColour) {
  CameraScene scene;
  ViewState state;
  scene.update(state);
  const QImage at_rest = renderScenes({&scene}, {640, 480, 1, false});
  EXPECT_GT(test::countHue(at_rest, kCameraFrustumRgb, 8.0, 0.6, 0.4), 800);
  // Turned half round about y the frustum points the other way: another picture.
  state.rotation = Rotation::fromAxisAngle({0.0, 1.0, 0.0}, degToRad(180.0));
  scene.update(state);
  const QImage turned = renderScenes({&scene}, {640, 480, 1, false});
  EXPECT_GT(test::countHue(turned, kCameraFrustumRgb, 8.0, 0.6, 0.4), 800);
  EXPECT_GT(test::changedFraction(at_rest, turned), 0.02);
}

TEST(LessonCameraScene, TheCameraStepsShowTheCameraNotTheAircraft) {
  const lesson::Lesson lesson = lesson::loadLesson(cameraTestShippedLesson());
  const int first = firstCameraStep(lesson);
  ASSERT_GT(first, 0) << "no step with camera: yes";
  const lesson::Step& step = lesson.steps.at(static_cast<std::size_t>(first - 1));
  EXPECT_NE(step.title.find("head, pitch"), std::string::npos) << step.title;
  for (Pane p : step.panes) EXPECT_NE(p, Pane::Aircraft);

  RotationModel model;
  MainWindow window(&model);
  window.resize(1600, 900);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  window.startLesson(lesson::loadLesson(cameraTestShippedLesson()), first, /*full_screen=*/false);
  QCoreApplication::processEvents();
  PaneWidget* camera = window.classroom()->cameraPane();
  ASSERT_NE(camera, nullptr);
  EXPECT_TRUE(test::waitUntil([&] { return camera->isVisible(); }));
  EXPECT_EQ(camera->title(), QStringLiteral("Camera"));
  for (PaneWidget* pane : window.panes()) {
    if (pane->kind() == Pane::Aircraft) {
      EXPECT_FALSE(pane->isVisible());
    }
  }
  // A step without the key hides it again.
  window.lessonController()->goTo(first - 1);
  QCoreApplication::processEvents();
  EXPECT_FALSE(camera->isVisible());

  // The exported picture of the step carries the frustum in its first pane (top right: the
  // text column takes the left); the step before shows an aircraft there, no frustum.
  const auto firstPane = [](const QImage& slide) {
    return slide.copy(slide.width() / 2, 0, slide.width() / 2, slide.height() * 2 / 5);
  };
  LessonController::applyStepState(model, lesson, first);
  const QImage with_camera = renderLessonStep(model, lesson, first, {1280, 720});
  EXPECT_GT(test::countHue(firstPane(with_camera), kCameraFrustumRgb, 8.0, 0.6, 0.4), 300);
  LessonController::applyStepState(model, lesson, first - 1);
  const QImage without = renderLessonStep(model, lesson, first - 1, {1280, 720});
  EXPECT_LT(test::countHue(firstPane(without), kCameraFrustumRgb, 8.0, 0.6, 0.4), 50);
}

}  // namespace
}  // namespace rotlab::ui
