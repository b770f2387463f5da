// The aircraft pane's arcball (aircraft_manipulator.hpp).

#include "manipulation/aircraft_manipulator.hpp"

#include "manipulation/pane_camera.hpp"
#include "manipulation/turn_arrow.hpp"
#include "scenes/vtk_util.hpp"

#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <glm/geometric.hpp>

#include <array>
#include <cmath>

namespace rotlab::ui {

using namespace detail;

namespace {

constexpr double kAxisHalfLength = 1.05;   // the drawn drag axis, world units
constexpr double kAngleArcRadius = 0.7;    // the drawn turn arrow (clear of the aircraft)
constexpr double kNoTurnRad = 1e-9;        // below this the turn has no axis to draw

std::vector<Vec3> arcPoints(const Vec3& u, const Vec3& v, double radius, double angle_rad, int segments) {
  std::vector<Vec3> points;
  for (int i = 0; i <= segments; ++i) {
    const double a = angle_rad * i / segments;
    points.push_back(radius * (std::cos(a) * u + std::sin(a) * v));
  }
  return points;
}

enum class Constraint { None, World, Body };

class AircraftManipulator final : public Manipulator {
 public:
  explicit AircraftManipulator(Scene& scene) : scene_(scene), arrow_(scene) {
    for (TubeLine* line : {&axis_line_, &circle_}) line->actor->GetProperty()->SetLighting(false);
  }
  ~AircraftManipulator() override { showFeedback(false); }

  bool press(const PointerEvent& event, const ViewState& state) override {
    if (!wouldGrab(event, state)) return false;
    ball_ = aircraftBallCircle(scene_);
    press_x_px_ = event.x_px;
    press_y_px_ = event.y_px;
    world_to_camera_ = paneCamera(scene_).worldToCamera();
    start_point_ = ballPoint(event);
    start_rotation_ = state.rotation;
    constraint_ = Constraint::None;
    axis_index_ = -1;
    // The ball's circle: in the view plane through the centre, kAircraftBallRadius round.
    const Mat3 camera_to_world = glm::transpose(world_to_camera_);
    circle_.set({arcPoints(camera_to_world * Vec3(1, 0, 0), camera_to_world * Vec3(0, 1, 0), kAircraftBallRadius,
                           2.0 * kPi, 96)});
    showFeedback(true);
    showTurn(Rotation());
    return true;
  }

  std::optional<ModelEdit> move(const PointerEvent& event, const ViewState&) override {
    const Vec3 point = ballPoint(event);
    const Constraint wanted = event.shift ? Constraint::World : event.ctrl ? Constraint::Body : Constraint::None;
    if (wanted != constraint_) {
      constraint_ = wanted;
      axis_index_ = -1;
    }
    Rotation turn_camera;
    if (constraint_ == Constraint::None) {
      turn_camera = arcballRotation(start_point_, point);
    } else {
      if (axis_index_ < 0 && !chooseAxis(event, point)) return std::nullopt;  // not moved far enough yet
      const Vec3 axis_camera = world_to_camera_ * constraintAxisWorld();
      turn_camera = arcballRotation(constrainToAxis(start_point_, axis_camera), constrainToAxis(point, axis_camera));
    }
    const Rotation turn_world = rotationInFrame(turn_camera, world_to_camera_);
    showTurn(turn_world);
    return SetRotation{turn_world * start_rotation_};
  }

  void release() override { showFeedback(false); }

  bool wouldGrab(const PointerEvent& event, const ViewState&) const override {
    const BallCircle ball = aircraftBallCircle(scene_);
    return std::hypot(event.x_px - ball.centre_x_px, event.y_px - ball.centre_y_px) <= ball.radius_px;
  }

  std::string gestureLabel() const override { return "Turn aircraft"; }
  std::string hint() const override {
    return "drag aircraft: turn it\nShift / Ctrl: world / body axis\nbackground, Alt: orbit";
  }

 private:
  Vec3 ballPoint(const PointerEvent& event) const {
    const double r = ball_.radius_px > 0.0 ? ball_.radius_px : 1.0;
    return arcballPoint((event.x_px - ball_.centre_x_px) / r, (event.y_px - ball_.centre_y_px) / r);
  }

  Vec3 constraintAxisWorld() const {
    const Vec3 e = axisVector(static_cast<Axis>(axis_index_));
    return constraint_ == Constraint::Body ? start_rotation_.apply(e) : e;
  }

  // The world or body axis nearest to the drag's arc axis, once the drag is long enough.
  bool chooseAxis(const PointerEvent& event, const Vec3& point) {
    if (std::hypot(event.x_px - press_x_px_, event.y_px - press_y_px_) < kConstraintChoiceDistancePx) return false;
    const Vec3 arc_axis = glm::cross(start_point_, point);
    if (glm::length(arc_axis) < 1e-6) return false;
    std::array<Vec3, 3> candidates;
    for (int i = 0; i < 3; ++i) {
      const Vec3 e = axisVector(static_cast<Axis>(i));
      candidates[static_cast<std::size_t>(i)] =
          world_to_camera_ * (constraint_ == Constraint::Body ? start_rotation_.apply(e) : e);
    }
    axis_index_ = nearestAxisIndex(arc_axis, candidates);
    return true;
  }

  void showFeedback(bool shown) {
    vtkRenderer* renderer = scene_.renderer();
    if (!shown) arrow_.hide();
    for (vtkProp* prop : std::initializer_list<vtkProp*>{axis_line_.actor, circle_.actor, caption_}) {
      if (shown && !renderer->HasViewProp(prop)) renderer->AddViewProp(prop);
      if (!shown && renderer->HasViewProp(prop)) renderer->RemoveViewProp(prop);
    }
  }

  // The turn's axis through the centre, an arrow along the arc the grabbed point travels, "37.5°".
  void showTurn(const Rotation& turn_world) {
    const double angle_rad = turn_world.angleRad();
    std::string about;
    if (constraint_ != Constraint::None && axis_index_ >= 0)
      about = concat({" about ", std::string(1, axisLetter(static_cast<Axis>(axis_index_))),
                      constraint_ == Constraint::Body ? "'" : ""});
    if (!(angle_rad > kNoTurnRad)) {
      axis_line_.actor->SetVisibility(false);
      arrow_.hide();
      caption_->SetInput(concat({formatDeg(0.0), about}).c_str());
      setLabelPosition(caption_, glm::transpose(world_to_camera_) * (kAircraftBallRadius * start_point_));
      return;
    }
    const Vec3 axis = turn_world.axisAngle().axis;
    axis_line_.set({{-kAxisHalfLength * axis, kAxisHalfLength * axis}});
    // The arc from the grabbed point's direction (perpendicular to the axis) by the angle.
    const Vec3 grabbed = glm::transpose(world_to_camera_) * start_point_;
    Vec3 u = grabbed - glm::dot(grabbed, axis) * axis;
    if (glm::length(u) < 1e-6) u = completeToBasis(axis).s;
    u = glm::normalize(u);
    const Vec3 v = glm::cross(axis, u);
    arrow_.show(axis, kAngleArcRadius * u, angle_rad);
    axis_line_.actor->SetVisibility(true);
    caption_->SetInput(concat({formatDeg(angle_rad), about}).c_str());
    const double mid = 0.5 * angle_rad;
    setLabelPosition(caption_, (kAngleArcRadius + 0.12) * (std::cos(mid) * u + std::sin(mid) * v));
  }

  Scene& scene_;
  BallCircle ball_;
  double press_x_px_ = 0.0, press_y_px_ = 0.0;
  Mat3 world_to_camera_{1.0};
  Vec3 start_point_{0.0, 0.0, 1.0};
  Rotation start_rotation_;
  Constraint constraint_ = Constraint::None;
  int axis_index_ = -1;  // the constraint's axis once chosen
  TubeLine axis_line_{0.012, kDragFeedbackRgb};
  TurnArrow arrow_;
  TubeLine circle_{0.004, kDragFeedbackRgb, 0.7};
  vtkSmartPointer<vtkTextActor> caption_ = makeLabel("", kDragFeedbackRgb, 18, true);
};

}  // namespace

BallCircle aircraftBallCircle(const Scene& scene) {
  const PaneCamera camera = paneCamera(scene);
  const Mat3 camera_to_world = glm::transpose(camera.worldToCamera());
  const Vec3 right = camera_to_world * Vec3(1.0, 0.0, 0.0);
  const auto centre = projectToDisplay(scene, Vec3(0.0));
  const auto rim = projectToDisplay(scene, kAircraftBallRadius * right);
  if (!centre || !rim) return {};  // the aircraft is behind the camera: nothing to grab
  return {centre->x, centre->y, glm::length(*rim - *centre)};
}

std::unique_ptr<Manipulator> makeAircraftManipulator(Scene& scene) {
  return std::make_unique<AircraftManipulator>(scene);
}

}  // namespace rotlab::ui
