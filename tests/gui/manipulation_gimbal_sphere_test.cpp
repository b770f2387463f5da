// Direct manipulation in the gimbal and the sphere panes, driven through the real PaneWidget
// with QTest mouse events at pixels computed from the pane's camera. Expected values come
// from the test's own geometry: the rings' frames written out from the basic rotations of
// the lecture (R = R_A(a) R_B(b) R_C(c)), rays met with planes and spheres by hand.
#include "gui_test_support.hpp"

#include "manipulation/gimbal_manipulator.hpp"
#include "manipulation/manipulator.hpp"
#include "manipulation/pane_camera.hpp"
#include "manipulation/sphere_manipulator.hpp"
#include <rotlab/ui/pane_widget.hpp>
#include <rotlab/ui/rotation_model.hpp>
#include "scenes/gimbal_geometry.hpp"
#include "scenes/sphere_geometry.hpp"
#include "vtk_opengl_widget.hpp"

#include <QDir>
#include <QTest>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <functional>
#include <memory>
#include <optional>

namespace rotlab::ui {
namespace {

using Vec2 = glm::dvec2;
using test::countHue;
using test::waitForFrame;
using test::waitUntil;

// Set ROTLAB_GUI_PNG_DIR to keep the grabbed pictures for a look.
void keep(const QImage& image, const QString& name) {
  const QString dir = qEnvironmentVariable("ROTLAB_GUI_PNG_DIR");
  if (!dir.isEmpty()) image.save(QDir(dir).filePath(name + ".png"));
}

// ---- the test's own geometry -------------------------------------------------------------

// The basic rotation about coordinate axis `axis` (0 x, 1 y, 2 z), eq. (3)-(5).
Mat3 basic(int axis, double a) {
  const double c = std::cos(a), s = std::sin(a);
  std::array<double, 9> rows{};
  if (axis == 0) rows = {1, 0, 0, 0, c, -s, 0, s, c};
  if (axis == 1) rows = {c, 0, s, 0, 1, 0, -s, 0, c};
  if (axis == 2) rows = {c, -s, 0, s, c, 0, 0, 0, 1};
  return matrixFromRows(rows);
}
// Rodrigues: v turned by a about the unit axis u.
Vec3 turned(const Vec3& u, double a, const Vec3& v) {
  return std::cos(a) * v + std::sin(a) * glm::cross(u, v) + (1.0 - std::cos(a)) * glm::dot(u, v) * u;
}
Vec3 unit(int axis) {
  Vec3 v(0.0);
  v[axis] = 1.0;
  return v;
}
double wrapped(double a) { return std::remainder(a, 2.0 * kPi); }

// A gimbal written out for an intrinsic sequence with axes ax[] and angles: frame k + 1 is
// frame k times the basic rotation of ring k; ring k lies in the plane of its axis and its
// partner (the next axis; for the inner ring the axis neither the middle's nor its own).
struct TestGimbal {
  std::array<int, 3> ax{};
  std::array<Mat3, 4> frame{};
  std::array<int, 3> partner{};
  TestGimbal(std::array<int, 3> axes, std::array<double, 3> angles_rad) : ax(axes) {
    frame[0] = Mat3(1.0);
    for (std::size_t k = 0; k < 3; ++k) frame[k + 1] = frame[k] * basic(ax[k], angles_rad[k]);
    partner = {ax[1], ax[2], 3 - ax[1] - ax[2]};
  }
  Vec3 axis(std::size_t k) const { return frame[k] * unit(ax[k]); }
  Vec3 point(std::size_t k, double u) const {
    return detail::kGimbalRingRadius[k] * (frame[k + 1] * (std::cos(u) * unit(ax[k]) + std::sin(u) * unit(partner[k])));
  }
};

std::optional<Vec3> hitPlane(const Ray& ray, const Vec3& point, const Vec3& normal) {
  const double denominator = glm::dot(ray.direction, normal);
  if (std::abs(denominator) < 1e-12) return std::nullopt;
  const double s = glm::dot(point - ray.origin, normal) / denominator;
  if (s < 0.0) return std::nullopt;
  return ray.origin + s * ray.direction;
}
// The first crossing of the ray with the unit sphere about the origin.
std::optional<Vec3> hitUnitSphere(const Ray& ray) {
  const Vec3 u = glm::normalize(ray.direction);
  const double b = glm::dot(u, ray.origin), c = glm::dot(ray.origin, ray.origin) - 1.0;
  if (b * b - c < 0.0) return std::nullopt;
  return ray.origin + (-b - std::sqrt(b * b - c)) * u;
}
// Angle about the unit axis u from a to b (both taken perpendicular to u).
double angleAbout(const Vec3& u, Vec3 a, Vec3 b) {
  a -= glm::dot(a, u) * u;
  b -= glm::dot(b, u) * u;
  return std::atan2(glm::dot(glm::cross(a, b), u), glm::dot(a, b));
}

// ---- the pane under test -----------------------------------------------------------------

class ManipulationGimbalSphere : public ::testing::Test {
 protected:
  void open(Pane kind) {
    pane_ = std::make_unique<PaneWidget>(kind, makeScene(kind), &model_);
    pane_->resize(560, 460);
    pane_->show();
    ASSERT_TRUE(waitUntil([this] { return pane_->view()->framesRendered() > 0; })) << "the pane never drew";
    ASSERT_TRUE(waitForFrame(pane_->view()));
  }
  VtkOpenGLWidget* view() const { return pane_->view(); }
  const Scene& scene() const { return pane_->scene(); }
  double ratio() const { return view()->devicePixelRatioF(); }

  // Display coordinates (device px from the bottom left, as VTK) <-> the widget's points.
  QPoint widgetPoint(const Vec2& display) const { return test::widgetPointOf(view(), display).toPoint(); }
  Vec2 displayOf(const QPoint& p) const { return test::displayPointOf(view(), QPointF(p)); }
  bool inside(const Vec2& display, double margin_px) const {
    const double w = view()->width() * ratio(), h = view()->height() * ratio();
    return display.x > margin_px && display.y > margin_px && display.x < w - margin_px && display.y < h - margin_px;
  }
  std::optional<Vec2> project(const Vec3& world) const { return projectToDisplay(scene(), world); }
  Ray rayAt(const QPoint& p) const {
    const Vec2 d = displayOf(p);
    return pickRay(scene(), d.x, d.y);
  }

  // Press at `from`, move in steps to `to`, optionally look while held, release there.
  void drag(const QPoint& from, const QPoint& to, const std::function<void()>& while_held = {}) {
    QTest::mousePress(view(), Qt::LeftButton, Qt::NoModifier, from);
    constexpr int kSteps = 8;
    for (int i = 1; i <= kSteps; ++i) {
      const QPoint at(from.x() + (to.x() - from.x()) * i / kSteps, from.y() + (to.y() - from.y()) * i / kSteps);
      QTest::mouseMove(view(), at);
    }
    if (while_held) while_held();
    QTest::mouseRelease(view(), Qt::LeftButton, Qt::NoModifier, to);
    QCoreApplication::processEvents();
  }

  // A point of ring k (at parameter u) well away on screen from every other ring and from
  // the rest of its own ring, whose turning plane faces the eye; nothing if none.
  std::optional<double> clearRingParameter(const TestGimbal& g, std::size_t k, double min_facing_cos,
                                          const std::function<bool(double)>& also = {}) const {
    const Vec3 eye = paneCamera(scene()).position;
    for (int step = 0; step < 72; ++step) {
      const double u = 2.0 * kPi * step / 72;
      const Vec3 p = g.point(k, u);
      const auto p_px = project(p);
      if (!p_px || !inside(*p_px, 60.0)) continue;
      if (std::abs(glm::dot(glm::normalize(p - eye), g.axis(k))) < min_facing_cos) continue;
      if (also && !also(u)) continue;
      bool clear = true;
      for (std::size_t j = 0; j < 3 && clear; ++j)
        for (int i = 0; i < 360 && clear; ++i) {
          const double v = 2.0 * kPi * i / 360;
          if (j == k && std::abs(wrapped(v - u)) < degToRad(40.0)) continue;
          const auto q_px = project(g.point(j, v));
          if (q_px && glm::length(*q_px - *p_px) < 14.0) clear = false;
        }
      if (clear) return u;
    }
    return std::nullopt;
  }

  RotationModel model_;
  std::unique_ptr<PaneWidget> pane_;
};

// ---- gimbal ------------------------------------------------------------------------------

TEST_F(ManipulationGimbalSphere, DraggingARingChangesExactlyItsAngleByTheTurnUnderTheMouse) {
  const EulerSequence seq = EulerSequence::parse("ZXZ");
  // Every ring's turning plane faces the default camera here (|cos| > 0.4).
  const EulerAnglesRad start_rad = {degToRad(120.0), degToRad(50.0), degToRad(30.0)};
  for (std::size_t k = 0; k < 3; ++k) {
    model_.setSequence(seq);
    model_.setEulerAnglesRad(start_rad);
    if (!pane_) open(Pane::Gimbal);
    ASSERT_TRUE(waitForFrame(view()));
    const TestGimbal g({2, 0, 2}, start_rad);
    const auto u = clearRingParameter(g, k, 0.4);
    ASSERT_TRUE(u.has_value()) << "no clear point on ring " << k;
    const Vec3 grabbed = g.point(k, *u), axis = g.axis(k);
    const QPoint from = widgetPoint(*project(grabbed));
    const QPoint to = widgetPoint(*project(turned(axis, degToRad(25.0), grabbed)));
    // The test's prediction: both pixels' rays met with the plane through the grabbed point
    // perpendicular to the ring's axis, the angle about the axis between them.
    const Vec3 centre = glm::dot(grabbed, axis) * axis;
    const auto a = hitPlane(rayAt(from), centre, axis), b = hitPlane(rayAt(to), centre, axis);
    ASSERT_TRUE(a && b);
    const double predicted_rad = angleAbout(axis, *a - centre, *b - centre);
    EXPECT_NEAR(radToDeg(predicted_rad), 25.0, 2.0) << "the mouse targets were not 25 deg apart";

    drag(from, to);
    const EulerAnglesRad after = model_.eulerAnglesRad();
    for (std::size_t j = 0; j < 3; ++j) {
      if (j == k) {
        EXPECT_NEAR(radToDeg(wrapped(after[j] - start_rad[j])), radToDeg(predicted_rad), 0.3) << "ring " << k;
      } else {
        EXPECT_EQ(after[j], start_rad[j]) << "ring " << k << " changed angle " << j;
      }
    }
    EXPECT_TRUE(model_.rotation().isApprox(Rotation::fromEuler(seq, after), 1e-12));
  }
}

// Seen nearly edge-on (ZXZ 40, 50, 30 from the default camera: the middle ring's axis is
// almost perpendicular to the view), the ring follows the mouse's motion along the screen
// image of its point's path: a drag along that image by the image of a 12 deg turn turns by
// about 12 deg, the same way; the other angles stay.
TEST_F(ManipulationGimbalSphere, ARingSeenEdgeOnFollowsTheMotionAlongItsProjectedPath) {
  const EulerAnglesRad start_rad = {degToRad(40.0), degToRad(50.0), degToRad(30.0)};
  model_.setSequence(EulerSequence::parse("ZXZ"));
  model_.setEulerAnglesRad(start_rad);
  open(Pane::Gimbal);
  const TestGimbal g({2, 0, 2}, start_rad);
  const Vec3 eye = paneCamera(scene()).position, axis = g.axis(1);
  ASSERT_LT(std::abs(glm::dot(glm::normalize(eye), axis)), kFaceOnMinCos) << "the middle ring is not edge-on";
  const auto screen_path_px = [&](double u) {
    const Vec3 p = g.point(1, u);
    return glm::length(*project(turned(axis, degToRad(12.0), p)) - *project(p));
  };
  const auto u = clearRingParameter(g, 1, 0.0, [&](double v) { return screen_path_px(v) > 20.0; });
  ASSERT_TRUE(u.has_value());
  const Vec3 grabbed = g.point(1, *u);
  const QPoint from = widgetPoint(*project(grabbed));
  const QPoint to = widgetPoint(*project(turned(axis, degToRad(12.0), grabbed)));
  drag(from, to);
  const EulerAnglesRad after = model_.eulerAnglesRad();
  EXPECT_EQ(after[0], start_rad[0]);
  EXPECT_EQ(after[2], start_rad[2]);
  EXPECT_NEAR(radToDeg(wrapped(after[1] - start_rad[1])), 12.0, 3.0);
}

// An extrinsic sequence is drawn as its intrinsic equivalent (angles reversed): the outer
// ring turns about the fixed world axis of the LAST extrinsic rotation, i.e. angle 3.
TEST_F(ManipulationGimbalSphere, AnExtrinsicSequencesOuterRingIsItsThirdAngle) {
  const EulerSequence seq = EulerSequence::parse("zyx");  // R = R_x(c) R_y(b) R_z(a)
  const EulerAnglesRad start_rad = {degToRad(20.0), degToRad(35.0), degToRad(-50.0)};
  model_.setSequence(seq);
  model_.setEulerAnglesRad(start_rad);
  open(Pane::Gimbal);
  const TestGimbal g({0, 1, 2}, {start_rad[2], start_rad[1], start_rad[0]});  // drawn as XYZ
  const auto u = clearRingParameter(g, 0, 0.4);
  ASSERT_TRUE(u.has_value());
  const Vec3 grabbed = g.point(0, *u), axis = g.axis(0);
  EXPECT_LT(glm::length(axis - Vec3(1, 0, 0)), 1e-12);  // the outer ring turns about world x
  const QPoint from = widgetPoint(*project(grabbed));
  const QPoint to = widgetPoint(*project(turned(axis, degToRad(-30.0), grabbed)));
  const Vec3 centre = glm::dot(grabbed, axis) * axis;
  const auto a = hitPlane(rayAt(from), centre, axis), b = hitPlane(rayAt(to), centre, axis);
  ASSERT_TRUE(a && b);
  const double predicted_rad = angleAbout(axis, *a - centre, *b - centre);
  const Rotation before = model_.rotation();
  drag(from, to);
  const EulerAnglesRad after = model_.eulerAnglesRad();
  EXPECT_EQ(after[0], start_rad[0]);
  EXPECT_EQ(after[1], start_rad[1]);
  EXPECT_NEAR(radToDeg(wrapped(after[2] - start_rad[2])), radToDeg(predicted_rad), 0.3);
  // Extrinsically: first the old rotation, then the turn about the fixed x axis.
  EXPECT_TRUE(model_.rotation().isApprox(Rotation::fromAxisAngle(Vec3(1, 0, 0), after[2] - start_rad[2]) * before, 1e-9));
}

TEST_F(ManipulationGimbalSphere, APressOnTheBackgroundChangesNothingAndOrbits) {
  model_.setSequence(EulerSequence::parse("ZXZ"));
  model_.setEulerAnglesRad({degToRad(40.0), degToRad(50.0), degToRad(30.0)});
  for (Pane kind : {Pane::Gimbal, Pane::Sphere}) {
    pane_.reset();
    open(kind);
    const EulerAnglesRad angles = model_.eulerAnglesRad();
    const Quaternion q = model_.rotation().quaternion();
    const Vec3 camera_before = paneCamera(scene()).position;
    const QPoint corner(12, view()->height() - 12);
    ASSERT_FALSE(pickGimbalRing(scene(), model_.viewState(), displayOf(corner).x, displayOf(corner).y));
    ASSERT_FALSE(pickSphereDot(scene(), model_.viewState(), displayOf(corner).x, displayOf(corner).y));
    drag(corner, corner + QPoint(60, -40));
    EXPECT_EQ(model_.eulerAnglesRad(), angles);
    EXPECT_EQ(model_.rotation().quaternion(), q);
    EXPECT_GT(glm::length(paneCamera(scene()).position - camera_before), 1e-3) << "the camera did not orbit";
  }
}

// At gimbal lock (ZYX with the middle angle 90 deg) the outer and the inner ring turn about
// one axis: dragging the outer ring changes angle 1 only, and both rings get the turning
// arrow, about the same axis in the same sense.
TEST_F(ManipulationGimbalSphere, AtGimbalLockTheOuterRingTurnsAngleOneAndBothAlignedRingsShowTheTurn) {
  const EulerSequence seq = EulerSequence::parse("ZYX");
  const EulerAnglesRad start_rad = {degToRad(30.0), degToRad(90.0), degToRad(20.0)};
  model_.setSequence(seq);
  model_.setEulerAnglesRad(start_rad);
  ASSERT_TRUE(model_.gimbalNearLock());
  open(Pane::Gimbal);
  const TestGimbal g({2, 1, 0}, start_rad);
  ASSERT_LT(glm::length(glm::cross(g.axis(0), g.axis(2))), 1e-12) << "not locked";
  const auto u = clearRingParameter(g, 0, 0.4);
  ASSERT_TRUE(u.has_value());
  const Vec3 grabbed = g.point(0, *u), axis = g.axis(0);
  const QPoint from = widgetPoint(*project(grabbed));
  const QPoint to = widgetPoint(*project(turned(axis, degToRad(20.0), grabbed)));

  // Where the arrows' middles will be: the outer ring's point farthest from the axis on the
  // side of the grabbed point, and the inner ring's on the same side, just outside each
  // ring, turned half the arrow's span in the drag's sense.
  const auto far_point = [&](const TestGimbal& now, std::size_t ring, const Vec3& side) {
    Vec3 far = now.frame[ring + 1] * unit(now.partner[ring]);
    far = glm::normalize(far - glm::dot(far, axis) * axis);
    return glm::dot(far, side) < 0.0 ? -far : far;
  };
  const auto arrow_middle = [&](const Vec3& far, std::size_t ring, double sense) {
    return turned(axis, sense * kTurnArrowSpanRad / 2.0, (detail::kGimbalRingRadius[ring] + kTurnArrowOffset) * far);
  };
  const auto feedback_near = [&](const QImage& image, const Vec3& world) {
    const Vec2 d = *project(world);
    const QRect box(static_cast<int>(d.x) - 6, image.height() - 1 - static_cast<int>(d.y) - 6, 13, 13);
    return countHue(image.copy(box), kDragFeedbackRgb, 8.0, 0.6, 0.5);
  };
  const QImage before = pane_->grabImage();
  long long outer_before = 0, inner_before = 0, outer_held = 0, inner_held = 0;
  Vec3 outer_arrow(0.0), inner_arrow(0.0);
  drag(from, to, [&] {
    const EulerAnglesRad held = model_.eulerAnglesRad();
    const double turn = wrapped(held[0] - start_rad[0]);
    const TestGimbal now({2, 1, 0}, held);
    const double sense = turn < 0.0 ? -1.0 : 1.0;
    const QImage image = pane_->grabImage();
    keep(image, "gimbal_lock_drag");
    const Vec3 outer_far = far_point(now, 0, turned(axis, turn, grabbed));
    const Vec3 inner_far = far_point(now, 2, outer_far);
    outer_before = feedback_near(before, arrow_middle(outer_far, 0, sense));
    inner_before = feedback_near(before, arrow_middle(inner_far, 2, sense));
    outer_arrow = arrow_middle(outer_far, 0, sense);
    inner_arrow = arrow_middle(inner_far, 2, sense);
    outer_held = feedback_near(image, outer_arrow);
    inner_held = feedback_near(image, inner_arrow);
  });
  EXPECT_EQ(outer_before + inner_before, 0);
  EXPECT_GE(outer_held, 6) << "no turning arrow on the outer ring";
  EXPECT_GE(inner_held, 6) << "no turning arrow on the aligned inner ring";
  const EulerAnglesRad after = model_.eulerAnglesRad();
  EXPECT_EQ(after[1], start_rad[1]);
  EXPECT_EQ(after[2], start_rad[2]);
  EXPECT_GT(std::abs(wrapped(after[0] - start_rad[0])), degToRad(10.0));
  // Released: the arrows are gone (where they were drawn; the rings have moved elsewhere).
  const QImage released = pane_->grabImage();
  EXPECT_EQ(feedback_near(released, outer_arrow) + feedback_near(released, inner_arrow), 0);
}

TEST_F(ManipulationGimbalSphere, GestureLabelsNameTheRingTheTracedPointAndTheKeyframe) {
  EXPECT_EQ(ringGestureLabel(EulerSequence::parse("ZXZ"), 1), "Turn ring 2 (X')");
  EXPECT_EQ(ringGestureLabel(EulerSequence::parse("zyx"), 2), "Turn ring 3 (x)");
}

// ---- sphere ------------------------------------------------------------------------------

TEST_F(ManipulationGimbalSphere, DraggingTheTracedPointMovesItAlongTheShortestArcToTheMouse) {
  model_.setAxisAngle(Vec3(0.2, -0.3, 1.0), degToRad(-25.0));  // the nose faces the camera
  open(Pane::Sphere);
  const Rotation before = model_.rotation();
  const Vec3 p_old = before.apply(Vec3(1, 0, 0));
  const auto p_px = project(p_old);
  ASSERT_TRUE(p_px && inside(*p_px, 60.0));
  const QPoint from = widgetPoint(*p_px);
  const QPoint to = from + QPoint(45, -30);
  const auto target = hitUnitSphere(rayAt(to));
  ASSERT_TRUE(target.has_value()) << "the release pixel is off the sphere";
  drag(from, to);
  const Vec3 p_new = model_.rotation().apply(Vec3(1, 0, 0));
  EXPECT_LT(glm::length(p_new - *target), 1e-6) << "the traced point is not under the mouse";
  // The change is the shortest rotation from p_old to p_new: its axis is perpendicular to
  // both and its angle the angle between them.
  const AxisAngle change = (model_.rotation() * before.inverse()).axisAngle();
  EXPECT_NEAR(glm::dot(change.axis, p_old), 0.0, 1e-9);
  EXPECT_NEAR(glm::dot(change.axis, p_new), 0.0, 1e-9);
  EXPECT_NEAR(change.angle_rad, std::acos(std::clamp(glm::dot(p_old, p_new), -1.0, 1.0)), 1e-9);
}

TEST_F(ManipulationGimbalSphere, DraggingAKeyframeMarkReplacesExactlyThatKeyframe) {
  const std::vector<Rotation> keys = {Rotation::identity(), Rotation::fromAxisAngle(Vec3(0, 0, 1), degToRad(-50.0)),
                                      Rotation::fromAxisAngle(Vec3(0, 1, 0), degToRad(-60.0))};
  model_.setKeyframes(keys);
  model_.setRotation(Rotation::fromAxisAngle(Vec3(1, 1, 0), degToRad(100.0)));  // away from the marks
  open(Pane::Sphere);
  const Vec3 mark = keys[1].apply(Vec3(1, 0, 0));
  const auto mark_px = project(mark);
  ASSERT_TRUE(mark_px && inside(*mark_px, 60.0));
  const QPoint from = widgetPoint(*mark_px);
  const QPoint to = from + QPoint(-30, -35);
  const auto target = hitUnitSphere(rayAt(to));
  ASSERT_TRUE(target.has_value());
  drag(from, to);
  ASSERT_EQ(model_.keyframes().size(), 3u);
  EXPECT_EQ(model_.keyframes()[0].quaternion(), keys[0].quaternion());
  EXPECT_EQ(model_.keyframes()[2].quaternion(), keys[2].quaternion());
  const Rotation edited = model_.keyframes()[1];
  const Vec3 moved = edited.apply(Vec3(1, 0, 0));
  EXPECT_LT(glm::length(moved - *target), 1e-6);
  const AxisAngle change = (edited * keys[1].inverse()).axisAngle();
  EXPECT_NEAR(glm::dot(change.axis, mark), 0.0, 1e-9);
  EXPECT_NEAR(glm::dot(change.axis, moved), 0.0, 1e-9);
}

}  // namespace
}  // namespace rotlab::ui
