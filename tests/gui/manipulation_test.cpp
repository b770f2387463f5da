// Direct manipulation in the aircraft and axis panes, driven with real mouse events on the
// real widgets. Where the pointer goes is computed here from the pane's camera with an own
// pinhole projection (VTK's camera: vertical view angle, display y from the bottom), and the
// expected turn from Shoemake's arcball re-derived here from the documented ball (centre:
// the projected world origin; radius: the projected kAircraftBallRadius along the camera's
// right direction; aircraft_manipulator.hpp).
#include "gui_test_support.hpp"

#include "manipulation/aircraft_manipulator.hpp"
#include "manipulation/axis_manipulator.hpp"
#include "manipulation/manipulator.hpp"
#include "manipulation/pane_camera.hpp"
#include <rotlab/ui/main_window.hpp>
#include <rotlab/ui/pane_widget.hpp>
#include <rotlab/ui/rotation_model.hpp>
#include "vtk_opengl_widget.hpp"

#include <QApplication>
#include <QDir>
#include <QMouseEvent>
#include <QTest>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <memory>

namespace rotlab::ui {
namespace {

using test::countHue;
using test::waitForFrame;
using test::waitUntil;

// ---- the test's own camera model ----------------------------------------------------------

struct Pinhole {
  Vec3 position, right, up, back;  // camera frame in world coordinates
  double focal_px, cx_px, cy_px;   // image centre, display coordinates
};
Pinhole pinhole(const Scene& scene) {
  const PaneCamera c = paneCamera(scene);
  Pinhole p;
  p.position = c.position;
  const Vec3 forward = glm::normalize(c.focal_point - c.position);
  p.right = glm::normalize(glm::cross(forward, c.view_up));
  p.up = glm::cross(p.right, forward);
  p.back = -forward;
  p.focal_px = 0.5 * c.viewport_height_px / std::tan(0.5 * degToRad(c.view_angle_deg));
  p.cx_px = c.viewport_x_px + 0.5 * c.viewport_width_px;
  p.cy_px = c.viewport_y_px + 0.5 * c.viewport_height_px;
  return p;
}
glm::dvec2 project(const Pinhole& p, const Vec3& world) {
  const Vec3 d = world - p.position;
  const double depth = -glm::dot(d, p.back);
  return {p.cx_px + p.focal_px * glm::dot(d, p.right) / depth, p.cy_px + p.focal_px * glm::dot(d, p.up) / depth};
}
// Camera coordinates to world: columns right, up, back.
Vec3 cameraToWorld(const Pinhole& p, const Vec3& v) { return v.x * p.right + v.y * p.up + v.z * p.back; }

// ---- the arcball, written out from Shoemake's paper -----------------------------------------

Vec3 ballPoint(double x, double y) {
  const double r2 = x * x + y * y;
  if (r2 > 1.0) return {x / std::sqrt(r2), y / std::sqrt(r2), 0.0};
  return {x, y, std::sqrt(1.0 - r2)};
}

// Same sign, same direction: |dot| of unit vectors.
double alignment(const Vec3& a, const Vec3& b) { return std::abs(glm::dot(glm::normalize(a), glm::normalize(b))); }

// The turn between two rotations, as angle and axis (world): delta = after * before^-1.
AxisAngle turnBetween(const Rotation& before, const Rotation& after) { return (after * before.inverse()).axisAngle(); }

class ManipulationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window_ = test::showWindow(&model_, QSize(1400, 900));
    ASSERT_TRUE(test::waitForEveryPane(*window_)) << "not every pane drew a frame";
  }

  // Display coordinates (device px, y up) to the widget's logical position.
  static QPointF toWidget(VtkOpenGLWidget* view, const glm::dvec2& display) { return test::widgetPointOf(view, display); }
  static void send(VtkOpenGLWidget* view, QEvent::Type type, QPointF at, Qt::MouseButton button,
                   Qt::MouseButtons buttons, Qt::KeyboardModifiers modifiers) {
    QMouseEvent event(type, at, view->mapToGlobal(at), button, buttons, modifiers);
    QApplication::sendEvent(view, &event);
  }
  // Press at `from`, move in `steps` straight steps to `to` (display coordinates); release
  // unless `keep_pressed`.
  static void drag(VtkOpenGLWidget* view, glm::dvec2 from, glm::dvec2 to, Qt::KeyboardModifiers modifiers = {},
                   int steps = 10, bool keep_pressed = false) {
    send(view, QEvent::MouseButtonPress, toWidget(view, from), Qt::LeftButton, Qt::LeftButton, modifiers);
    for (int i = 1; i <= steps; ++i)
      send(view, QEvent::MouseMove, toWidget(view, from + (to - from) * (double(i) / steps)), Qt::NoButton,
           Qt::LeftButton, modifiers);
    if (!keep_pressed) send(view, QEvent::MouseButtonRelease, toWidget(view, to), Qt::LeftButton, Qt::NoButton, modifiers);
  }

  PaneWidget* aircraft() const { return window_->pane(Pane::Aircraft); }

  // The documented ball, from the test's own projection.
  struct Ball {
    glm::dvec2 centre;
    double radius_px;
  };
  Ball ball() const {
    const Pinhole p = pinhole(aircraft()->scene());
    const glm::dvec2 c = project(p, Vec3(0.0));
    return {c, glm::length(project(p, kAircraftBallRadius * p.right) - c)};
  }

  RotationModel model_;
  std::unique_ptr<MainWindow> window_;
};

TEST_F(ManipulationTest, ADragOf100PxTurnsByTheArcballAngle) {
  const Rotation start = Rotation::fromEuler(EulerSequence::parse("ZYX"), {0.5, 0.3, -0.2});
  model_.setRotation(start);
  const Ball b = ball();
  ASSERT_GT(b.radius_px, 60.0) << "the aircraft pane is too small to drag 100 px inside the ball";
  const glm::dvec2 from = b.centre + glm::dvec2(-0.3 * b.radius_px, 0.2 * b.radius_px);
  const glm::dvec2 to = from + glm::dvec2(100.0 * 0.8, 100.0 * -0.6);  // 100 px
  drag(aircraft()->view(), from, to);

  // q = [p0 . p1, p0 x p1]: about p0 x p1 by twice the angle between p0 and p1.
  const Vec3 p0 = ballPoint((from.x - b.centre.x) / b.radius_px, (from.y - b.centre.y) / b.radius_px);
  const Vec3 p1 = ballPoint((to.x - b.centre.x) / b.radius_px, (to.y - b.centre.y) / b.radius_px);
  const double expected_angle = 2.0 * std::acos(glm::dot(p0, p1));
  const Vec3 expected_axis = cameraToWorld(pinhole(aircraft()->scene()), glm::cross(p0, p1));
  const AxisAngle turn = turnBetween(start, model_.rotation());
  EXPECT_NEAR(turn.angle_rad, expected_angle, 1e-6) << "turned " << radToDeg(turn.angle_rad) << " deg";
  EXPECT_GT(glm::dot(turn.axis, glm::normalize(expected_axis)), 1.0 - 1e-9);
}

TEST_F(ManipulationTest, ADragFromThePaneMiddleTurnsTheAircraft) {
  VtkOpenGLWidget* view = aircraft()->view();
  const double ratio = view->devicePixelRatioF();
  const glm::dvec2 middle(0.5 * view->width() * ratio, 0.5 * view->height() * ratio);
  const Rotation start = model_.rotation();
  drag(view, middle, middle + glm::dvec2(60.0, 0.0));
  EXPECT_GT(turnBetween(start, model_.rotation()).angle_rad, degToRad(10.0));
}

TEST_F(ManipulationTest, GrabbingTheAircraftPausesTheAnimation) {
  model_.setRotation(Rotation());
  model_.addKeyframe();
  model_.setRotation(Rotation::fromBasic(Axis::Z, 1.0));
  model_.addKeyframe();
  model_.play();
  ASSERT_TRUE(model_.isPlaying());
  const Ball b = ball();
  drag(aircraft()->view(), b.centre, b.centre + glm::dvec2(30.0, 10.0), {}, 10, /*keep_pressed=*/true);
  EXPECT_FALSE(model_.isPlaying());
  const Rotation held = model_.rotation();
  waitUntil([] { return false; }, 200);  // the clock would have moved the playhead by now
  EXPECT_TRUE(model_.rotation().isApprox(held, 0.0));
  send(aircraft()->view(), QEvent::MouseButtonRelease, toWidget(aircraft()->view(), b.centre + glm::dvec2(30.0, 10.0)),
       Qt::LeftButton, Qt::NoButton, {});
}

TEST_F(ManipulationTest, ShiftKeepsTheTurnOnAWorldAxis) {
  const Rotation start = Rotation::fromEuler(EulerSequence::parse("ZYX"), {0.7, -0.4, 0.9});
  model_.setRotation(start);
  const Ball b = ball();
  drag(aircraft()->view(), b.centre + glm::dvec2(-20, 10), b.centre + glm::dvec2(50, 30), Qt::ShiftModifier);
  const AxisAngle turn = turnBetween(start, model_.rotation());
  ASSERT_GT(turn.angle_rad, degToRad(5.0));
  double best = 0.0;
  for (Axis a : {Axis::X, Axis::Y, Axis::Z}) best = std::max(best, alignment(turn.axis, axisVector(a)));
  EXPECT_GT(best, 1.0 - 1e-9);
}

TEST_F(ManipulationTest, CtrlKeepsTheTurnOnABodyAxis) {
  const Rotation start = Rotation::fromEuler(EulerSequence::parse("ZYX"), {0.7, -0.4, 0.9});
  model_.setRotation(start);
  const Ball b = ball();
  drag(aircraft()->view(), b.centre + glm::dvec2(10, -30), b.centre + glm::dvec2(40, 45), Qt::ControlModifier);
  const AxisAngle turn = turnBetween(start, model_.rotation());
  ASSERT_GT(turn.angle_rad, degToRad(5.0));
  double best_body = 0.0, best_world = 0.0;
  for (Axis a : {Axis::X, Axis::Y, Axis::Z}) {
    best_body = std::max(best_body, alignment(turn.axis, start.apply(axisVector(a))));
    best_world = std::max(best_world, alignment(turn.axis, axisVector(a)));
  }
  EXPECT_GT(best_body, 1.0 - 1e-9);
  EXPECT_LT(best_world, 0.99);  // the body axes of `start` are not world axes
}

TEST_F(ManipulationTest, ADragOnTheBackgroundOrbitsTheCameraOnly) {
  const Rotation start = Rotation::fromEuler(EulerSequence::parse("ZYX"), {0.3, 0.2, 0.1});
  model_.setRotation(start);
  const Ball b = ball();
  const glm::dvec2 outside = b.centre + glm::dvec2(1.2 * b.radius_px, 0.0);
  const Vec3 camera_before = paneCamera(aircraft()->scene()).position;
  drag(aircraft()->view(), outside, outside + glm::dvec2(-40.0, 30.0));
  EXPECT_TRUE(model_.rotation().isApprox(start, 0.0));
  EXPECT_GT(glm::length(paneCamera(aircraft()->scene()).position - camera_before), 0.05);
}

TEST_F(ManipulationTest, AltDragOnTheAircraftOrbitsTheCameraOnly) {
  const Rotation start = Rotation::fromEuler(EulerSequence::parse("ZYX"), {0.3, 0.2, 0.1});
  model_.setRotation(start);
  const Ball b = ball();
  const Vec3 camera_before = paneCamera(aircraft()->scene()).position;
  drag(aircraft()->view(), b.centre, b.centre + glm::dvec2(50.0, 20.0), Qt::AltModifier);
  EXPECT_TRUE(model_.rotation().isApprox(start, 0.0));
  EXPECT_GT(glm::length(paneCamera(aircraft()->scene()).position - camera_before), 0.05);
}

// Pixels of the feedback colour within `radius_px` of the segment a-b (display coordinates).
long long feedbackPixelsNear(const QImage& image, double height_px, glm::dvec2 a, glm::dvec2 b, double radius_px) {
  const QImage img = image.convertToFormat(QImage::Format_RGB32);
  const QColor target = QColor::fromRgbF(kDragFeedbackRgb[0], kDragFeedbackRgb[1], kDragFeedbackRgb[2]);
  long long n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const glm::dvec2 p(x, height_px - 1.0 - y);
      const glm::dvec2 ab = b - a;
      const double t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
      if (glm::length(p - (a + t * ab)) > radius_px) continue;
      const QColor c(img.pixel(x, y));
      if (c.hsvSaturationF() > 0.6 && c.valueF() > 0.6 && std::abs(c.hsvHueF() - target.hsvHueF()) * 360.0 < 8.0) ++n;
    }
  return n;
}

TEST_F(ManipulationTest, WhileDraggingTheTurnAxisIsDrawn) {
  const Rotation start = Rotation::fromEuler(EulerSequence::parse("ZYX"), {0.5, 0.3, -0.2});
  model_.setRotation(start);
  PaneWidget* pane = aircraft();
  const QImage before = pane->grabImage();
  const Ball b = ball();
  drag(pane->view(), b.centre + glm::dvec2(-30, 0), b.centre + glm::dvec2(40, 35), {}, 10, /*keep_pressed=*/true);
  ASSERT_TRUE(waitForFrame(pane->view()));
  const QImage during = pane->grabImage();
  if (const QString dir = qEnvironmentVariable("ROTLAB_GUI_PNG_DIR"); !dir.isEmpty())
    during.save(QDir(dir).filePath("drag_feedback.png"));
  // The drag's axis: the turn's axis through the centre, +-1.05 long (drawn 0.012 thick).
  const AxisAngle turn = turnBetween(start, model_.rotation());
  ASSERT_GT(turn.angle_rad, degToRad(5.0));
  const Pinhole p = pinhole(pane->scene());
  const glm::dvec2 tip_a = project(p, 1.05 * turn.axis), tip_b = project(p, -1.05 * turn.axis);
  const double h = pane->view()->height() * pane->view()->devicePixelRatioF();
  const long long on_axis = feedbackPixelsNear(during, h, tip_a, tip_b, 4.0);
  const long long before_on_axis = feedbackPixelsNear(before, h, tip_a, tip_b, 4.0);
  EXPECT_GT(on_axis, before_on_axis + static_cast<long long>(0.5 * glm::length(tip_a - tip_b)))
      << "the drag axis is missing or thin";
  EXPECT_GT(countHue(during, kDragFeedbackRgb, 6.0, 0.6, 0.6), countHue(before, kDragFeedbackRgb, 6.0, 0.6, 0.6) + 300);

  send(pane->view(), QEvent::MouseButtonRelease, toWidget(pane->view(), b.centre + glm::dvec2(40, 35)), Qt::LeftButton,
       Qt::NoButton, {});
  const QImage after = pane->grabImage();
  EXPECT_LT(feedbackPixelsNear(after, h, tip_a, tip_b, 4.0), before_on_axis + 10) << "the feedback stays after release";
}

// ---- the axis pane ---------------------------------------------------------------------------

TEST_F(ManipulationTest, DraggingTheAxisTipMovesTheAxisAndKeepsTheAngle) {
  model_.setAxisAngle(Vec3(1.0, 1.0, 1.0), degToRad(80.0));
  PaneWidget* pane = window_->pane(Pane::Axis);
  const Pinhole p = pinhole(pane->scene());
  const Vec3 r = glm::normalize(Vec3(1.0, 1.0, 1.0));
  const glm::dvec2 tip = project(p, kAxisTipDistance * r);
  const glm::dvec2 to = tip + glm::dvec2(-35.0, -25.0);
  drag(pane->view(), tip, to);
  const AxisAngle now = model_.rotation().axisAngle();
  EXPECT_NEAR(now.angle_rad, degToRad(80.0), 1e-9);
  EXPECT_LT(glm::dot(now.axis, r), std::cos(degToRad(3.0))) << "the axis did not move";
  // The tip went where the pointer went (it stays on its sphere, under the pointer).
  EXPECT_LT(glm::length(project(p, kAxisTipDistance * now.axis) - to), 2.0);
}

TEST_F(ManipulationTest, DraggingTheAngleArcChangesTheAngleAndKeepsTheAxis) {
  model_.setAxisAngle(Vec3(1.0, 1.0, 1.0), degToRad(80.0));
  PaneWidget* pane = window_->pane(Pane::Axis);
  const Pinhole p = pinhole(pane->scene());
  const AxisAngle start = model_.rotation().axisAngle();
  // The scene draws the angle arc from s by alpha about r (basis of eq. (13)-(15)).
  const OrthonormalBasis basis = completeToBasis(start.axis);
  const Vec3 s = basis.s, t = glm::cross(basis.r, basis.s);
  auto on_arc = [&](double a) { return project(p, kAxisAngleArcRadius * (std::cos(a) * s + std::sin(a) * t)); };
  const glm::dvec2 from = on_arc(0.5 * start.angle_rad);
  // Along the arc's own direction on screen, toward larger angles.
  const glm::dvec2 along = glm::normalize(on_arc(0.5 * start.angle_rad + 0.05) - from);
  drag(pane->view(), from, from + 25.0 * along);
  const AxisAngle now = model_.rotation().axisAngle();
  EXPECT_GT(glm::dot(now.axis, start.axis), 1.0 - 1e-12);
  EXPECT_GT(now.angle_rad, start.angle_rad + degToRad(5.0));
}

TEST_F(ManipulationTest, ADragIsOneUndoStepAndCtrlZRestoresTheExactRotation) {
  const Rotation start = Rotation::fromEuler(EulerSequence::parse("ZYX"), {0.4, -0.2, 0.7});
  model_.setRotation(start);
  const int steps_before = model_.undoStack()->count();
  const Ball b = ball();
  drag(aircraft()->view(), b.centre, b.centre + glm::dvec2(70.0, 30.0), {}, 20);
  const Rotation dragged = model_.rotation();
  ASSERT_GT(turnBetween(start, dragged).angle_rad, degToRad(5.0));
  EXPECT_EQ(model_.undoStack()->count(), steps_before + 1) << "twenty moves, one gesture";

  window_->activateWindow();
  aircraft()->view()->setFocus();
  ASSERT_TRUE(waitUntil([this] { return QApplication::focusWidget() == aircraft()->view(); }));
  QTest::keyClick(aircraft()->view(), Qt::Key_Z, Qt::ControlModifier);
  const Quaternion q = model_.rotation().quaternion(), q0 = start.quaternion();
  EXPECT_TRUE(q.w == q0.w && q.x == q0.x && q.y == q0.y && q.z == q0.z) << "undo gives back the exact rotation";
  QTest::keyClick(aircraft()->view(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  const Quaternion r = model_.rotation().quaternion(), r0 = dragged.quaternion();
  EXPECT_TRUE(r.w == r0.w && r.x == r0.x && r.y == r0.y && r.z == r0.z) << "redo re-applies the drag";
}

TEST_F(ManipulationTest, EveryPaneSaysWhatADragDoes) {
  for (PaneWidget* pane : window_->panes()) {
    const QString tip = pane->view()->toolTip();
    EXPECT_TRUE(tip.contains("drag")) << tip.toStdString();
    EXPECT_TRUE(tip.contains("Alt+drag always orbits")) << tip.toStdString();
  }
  EXPECT_TRUE(aircraft()->view()->toolTip().contains("turn it"));
}

}  // namespace
}  // namespace rotlab::ui
