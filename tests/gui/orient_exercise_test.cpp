// The orient-to-answer exercise in the window: posed in the Exercise panel, answered by
// dragging the aircraft (real mouse events on the aircraft pane) and pressing Check. The drags
// are planned here from the documented arcball (aircraft_manipulator.hpp) with the test's own
// pinhole projection of the pane's camera; the key is computed here from the question's axis
// and angle, not taken from the engine.
#include "gui_test_support.hpp"

#include "exercise_panel.hpp"
#include "manipulation/aircraft_manipulator.hpp"
#include "manipulation/pane_camera.hpp"
#include <rotlab/exercise/io.hpp>
#include <rotlab/ui/main_window.hpp>
#include <rotlab/ui/pane_widget.hpp>
#include <rotlab/ui/rotation_model.hpp>
#include "vtk_opengl_widget.hpp"

#include <QApplication>
#include <QLabel>
#include <QLineEdit>
#include <QMouseEvent>
#include <QPushButton>
#include <QTest>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <memory>

namespace rotlab::ui {
namespace orient_test {

/// The pane's camera frame in world coordinates and its ball on screen (display px, y up).
struct OrientBall {
  Vec3 right, up, back;
  glm::dvec2 centre;
  double radius_px = 0.0;
};

OrientBall orientBallOf(const Scene& scene) {
  const PaneCamera c = paneCamera(scene);
  OrientBall b;
  const Vec3 forward = glm::normalize(c.focal_point - c.position);
  b.right = glm::normalize(glm::cross(forward, c.view_up));
  b.up = glm::cross(b.right, forward);
  b.back = -forward;
  const double focal_px = 0.5 * c.viewport_height_px / std::tan(0.5 * degToRad(c.view_angle_deg));
  const glm::dvec2 image_centre(c.viewport_x_px + 0.5 * c.viewport_width_px, c.viewport_y_px + 0.5 * c.viewport_height_px);
  const auto project = [&](const Vec3& world) {
    const Vec3 d = world - c.position;
    const double depth = -glm::dot(d, b.back);
    return image_centre + focal_px * glm::dvec2(glm::dot(d, b.right), glm::dot(d, b.up)) / depth;
  };
  b.centre = project(Vec3(0.0));
  b.radius_px = glm::length(project(kAircraftBallRadius * b.right) - b.centre);
  return b;
}

void orientSend(VtkOpenGLWidget* view, QEvent::Type type, const glm::dvec2& display, Qt::MouseButton button, Qt::MouseButtons buttons) {
  const QPointF at = test::widgetPointOf(view, display);
  QMouseEvent event(type, at, view->mapToGlobal(at), button, buttons, Qt::NoModifier);
  QApplication::sendEvent(view, &event);
}

/// One arcball drag that turns (in world coordinates) by up to 40° of the rotation from the
/// aircraft's orientation towards `goal`: Shoemake's ball turns by twice the arc between the
/// ball points, about their cross product, so the points are placed symmetrically about the
/// ball point nearest the viewer that is perpendicular to the turn's axis.
void dragTowards(PaneWidget* pane, const Rotation& now, const Rotation& goal) {
  const OrientBall b = orientBallOf(pane->scene());
  const AxisAngle turn = (goal * now.inverse()).axisAngle();
  const Vec3 n(glm::dot(turn.axis, b.right), glm::dot(turn.axis, b.up), glm::dot(turn.axis, b.back));  // camera coordinates
  Vec3 m = Vec3(0, 0, 1) - n.z * n;
  m = glm::length(m) > 1e-3 ? glm::normalize(m) : glm::normalize(glm::cross(n, Vec3(1, 0, 0)));
  const double half_rad = 0.5 * std::min(turn.angle_rad, degToRad(40.0));
  const Rotation back = Rotation::fromAxisAngle(n, -0.5 * half_rad), forth = Rotation::fromAxisAngle(n, 0.5 * half_rad);
  const Vec3 p0 = back.apply(m), p1 = forth.apply(m);
  // Points at the rim (z = 0: a turn about the viewing direction) are kept just inside it.
  const auto screen = [&](const Vec3& p) { return b.centre + 0.995 * b.radius_px * glm::dvec2(p.x, p.y); };
  VtkOpenGLWidget* view = pane->view();
  orientSend(view, QEvent::MouseButtonPress, screen(p0), Qt::LeftButton, Qt::LeftButton);
  constexpr int kSteps = 8;
  for (int i = 1; i <= kSteps; ++i) {
    const Vec3 p = Rotation::fromAxisAngle(n, -0.5 * half_rad + half_rad * i / kSteps).apply(m);
    orientSend(view, QEvent::MouseMove, screen(p), Qt::NoButton, Qt::LeftButton);
  }
  orientSend(view, QEvent::MouseButtonRelease, screen(p1), Qt::LeftButton, Qt::NoButton);
}

double orientDistanceDeg(const Rotation& a, const Rotation& b) { return radToDeg((a * b.inverse()).angleRad()); }

class OrientExerciseTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window_ = test::showWindow(&model_, QSize(1400, 900));
    ASSERT_TRUE(test::waitForEveryPane(*window_)) << "not every pane drew a frame";
  }

  /// Drags until the aircraft is within `within_deg` of `goal` (at most 20 drags).
  bool dragTo(const Rotation& goal, double within_deg) {
    for (int i = 0; i < 20 && orientDistanceDeg(model_.rotation(), goal) > within_deg; ++i) {
      dragTowards(window_->pane(Pane::Aircraft), model_.rotation(), goal);
      QApplication::processEvents();
    }
    return orientDistanceDeg(model_.rotation(), goal) <= within_deg;
  }

  ExercisePanel& panel() { return *window_->exercisePanel(); }
  void pressCheck() { QTest::mouseClick(panel().findChild<QPushButton*>(QStringLiteral("exerciseCheck")), Qt::LeftButton); }

  RotationModel model_;
  std::unique_ptr<MainWindow> window_;
};

TEST_F(OrientExerciseTest, DragTheAircraftToTheAnswerAndCheck) {
  // "Set the rotation 80° about (1,1,1)": the key by Rodrigues' axis and angle, here.
  const exercise::ExerciseFile file = exercise::parseExerciseFile(
      R"({"exercises": [{"id": "o", "kind": "orient-to-answer", "target": "axis-angle 1,1,1 80"}]})", "orient.json");
  model_.setFromText("axis-angle 0,1,0 30");
  panel().setExercise(file.exercises.front(), QStringLiteral("test"));
  EXPECT_LT(orientDistanceDeg(model_.rotation(), Rotation()), 1e-12) << "posing starts from the identity";
  EXPECT_TRUE(model_.hidesNumbers(RotationForm::Euler)) << "the aircraft's yaw, pitch, roll are hidden while posed";
  const Rotation key = Rotation::fromAxisAngle(glm::normalize(Vec3(1, 1, 1)), degToRad(80.0));

  // Turned the wrong way first: the inverse, diagnosed.
  ASSERT_TRUE(dragTo(key.inverse(), 2.0)) << "the drags did not reach the inverse";
  pressCheck();
  ASSERT_TRUE(panel().lastVerdict().has_value());
  EXPECT_FALSE(panel().lastVerdict()->correct);
  ASSERT_TRUE(panel().lastVerdict()->diagnosis.has_value());
  EXPECT_EQ(panel().lastVerdict()->diagnosis->mistake, exercise::Mistake::SignOrHandedness);
  EXPECT_TRUE(panel().findChild<QLabel*>(QStringLiteral("exerciseDetails"))->text().contains(QStringLiteral("wrong way")));
  EXPECT_FALSE(panel().answerRevealed());

  // Then the answer: correct, and the numbers show again.
  ASSERT_TRUE(dragTo(key, 2.0)) << "the drags did not reach the key";
  pressCheck();
  ASSERT_TRUE(panel().lastVerdict().has_value());
  EXPECT_TRUE(panel().lastVerdict()->correct) << panel().lastVerdict()->error_text;
  EXPECT_TRUE(panel().answerRevealed());
  EXPECT_FALSE(model_.hidesNumbers(RotationForm::Euler));
}

TEST_F(OrientExerciseTest, ATypedRotationIsCheckedInsteadOfTheAircraft) {
  const exercise::ExerciseFile file = exercise::parseExerciseFile(
      R"({"exercises": [{"id": "n", "kind": "orient-to-answer", "nose": [1, 1, 0]}]})", "orient.json");
  panel().setExercise(file.exercises.front(), QStringLiteral("test"));
  auto* line = panel().findChild<QLineEdit*>(QStringLiteral("exerciseAnswer"));
  QTest::keyClicks(line, QStringLiteral("euler ZYX 45,0,0"));  // yaw 45°: the nose along (1, 1, 0)/√2
  pressCheck();
  ASSERT_TRUE(panel().lastVerdict().has_value());
  EXPECT_TRUE(panel().lastVerdict()->correct);
  EXPECT_LT(orientDistanceDeg(model_.rotation(), Rotation()), 1e-12) << "the aircraft did not move";
}

}  // namespace orient_test
}  // namespace rotlab::ui
