// The gimbal pane's ring drags (gimbal_manipulator.hpp).

#include "manipulation/gimbal_manipulator.hpp"

#include "manipulation/pane_camera.hpp"
#include "manipulation/turn_arrow.hpp"
#include "scenes/gimbal_geometry.hpp"

#include <rotlab/drag_geometry.hpp>

#include <glm/geometric.hpp>

#include <array>
#include <cmath>
#include <vector>

namespace rotlab::ui {

using detail::GimbalPose;
using detail::gimbalPose;
using detail::kGimbalRingRadius;

namespace {

constexpr int kRingPickSamples = 180;
constexpr double kSameDistancePx = 2.0;  // rings about as near as this: the nearer to the eye wins

// A state showing `angles_rad` of the state's sequence (for the pose after a turn).
ViewState withAngles(const ViewState& state, const EulerAnglesRad& angles_rad) {
  ViewState turned = state;
  turned.euler_angles_rad = angles_rad;
  turned.rotation = Rotation::fromEuler(state.sequence, angles_rad);
  return turned;
}

// The screen image of ring k's turn: how far, in px per radian, point `point` moves.
Vec2 screenVelocityPxPerRad(const Scene& scene, const Vec3& axis, const Vec3& point) {
  constexpr double kStepRad = 1e-3;
  const auto a = projectToDisplay(scene, point);
  const auto b = projectToDisplay(scene, Rotation::fromAxisAngle(axis, kStepRad).apply(point));
  if (!a || !b) return Vec2(0.0);
  return (*b - *a) / kStepRad;
}

}  // namespace

std::optional<RingPick> pickGimbalRing(const Scene& scene, const ViewState& state, double x_px, double y_px) {
  const GimbalPose pose = gimbalPose(state);
  const Vec3 eye = paneCamera(scene).position;
  std::optional<RingPick> best;
  double best_depth = 0.0;
  for (std::size_t k = 0; k < 3; ++k) {
    std::vector<Vec3> world;
    std::vector<Vec2> screen;
    for (int i = 0; i < kRingPickSamples; ++i) {
      const Vec3 p = pose.ringPoint(k, 2.0 * kPi * i / kRingPickSamples);
      const auto d = projectToDisplay(scene, p);
      if (!d) break;  // a ring behind the camera is not grabbed
      world.push_back(p);
      screen.push_back(*d);
    }
    if (screen.size() != static_cast<std::size_t>(kRingPickSamples)) continue;
    const PolylineHit hit = nearestOnPolyline(Vec2(x_px, y_px), screen, true);
    if (hit.distance_px > kRingPickTolerancePx) continue;
    const Vec3 a = world[hit.segment], b = world[(hit.segment + 1) % world.size()];
    // Back onto the ring's circle (the chord's point lies just inside it).
    const Vec3 point = kGimbalRingRadius[k] * glm::normalize(a + hit.t * (b - a));
    const double depth = glm::length(point - eye);
    const bool nearer = !best || hit.distance_px < best->distance_px - kSameDistancePx ||
                        (hit.distance_px < best->distance_px + kSameDistancePx && depth < best_depth);
    if (nearer) {
      best = RingPick{k, point, hit.distance_px};
      best_depth = depth;
    }
  }
  return best;
}

std::string ringGestureLabel(const EulerSequence& sequence, int angle_index) {
  const char letter = axisLetter(sequence.axis(angle_index));
  std::string axis_name;
  if (sequence.isIntrinsic()) {
    axis_name.assign(1, static_cast<char>(letter - 'a' + 'A'));
    axis_name.append(static_cast<std::size_t>(angle_index), '\'');  // B', C''
  } else {
    axis_name = std::string(1, letter);
  }
  return "Turn ring " + std::to_string(angle_index + 1) + " (" + axis_name + ")";
}

namespace {

class GimbalManipulator final : public Manipulator {
 public:
  explicit GimbalManipulator(Scene& scene) : scene_(scene), arrows_{TurnArrow(scene), TurnArrow(scene)} {}

  bool press(const PointerEvent& event, const ViewState& state) override {
    release();
    const auto pick = pickGimbalRing(scene_, state, event.x_px, event.y_px);
    if (!pick) return false;
    const GimbalPose pose = gimbalPose(state);
    Drag drag;
    drag.ring = pick->ring;
    drag.index = pose.editedAngleIndex(pick->ring);
    drag.state = state;
    drag.start_angles_rad = pose.edited_rad;
    drag.axis = glm::normalize(pose.turnAxis(pick->ring));
    drag.locked = state.gimbal_near_lock && pick->ring != 1;
    drag.press_px = Vec2(event.x_px, event.y_px);
    drag.grabbed = pick->point;
    const Vec3 centre = glm::dot(pick->point, drag.axis) * drag.axis;
    drag.plane_centre = centre;

    const Ray ray = pickRay(scene_, event.x_px, event.y_px);
    const double facing = std::abs(glm::dot(glm::normalize(ray.direction), drag.axis));
    const auto on_plane = facing >= kFaceOnMinCos ? rayPlaneHit(ray, centre, drag.axis) : std::nullopt;
    if (on_plane) {
      drag.plane_mode = true;
      drag.press_on_plane = *on_plane - centre;
    } else {
      drag.velocity_px_per_rad = tangentVelocity(pick->ring, pick->point, drag.axis, ray);
    }
    label_ = ringGestureLabel(state.sequence, drag.index);
    drag_ = drag;
    showArrows(pose, 0.0);
    return true;
  }

  std::optional<ModelEdit> move(const PointerEvent& event, const ViewState&) override {
    if (!drag_) return std::nullopt;
    Drag& drag = *drag_;
    if (drag.plane_mode) {
      const auto on_plane = rayPlaneHit(pickRay(scene_, event.x_px, event.y_px), drag.plane_centre, drag.axis);
      if (!on_plane) return std::nullopt;  // the plane is behind the eye from here: keep the turn
      const double raw_rad = signedAngleAboutRad(drag.press_on_plane, *on_plane - drag.plane_centre, drag.axis);
      drag.turn_rad += wrapToPi(raw_rad - drag.last_raw_rad);
      drag.last_raw_rad = raw_rad;
    } else {
      drag.turn_rad = angleAlongScreenTangentRad(Vec2(event.x_px, event.y_px) - drag.press_px, drag.velocity_px_per_rad);
    }
    const auto index = static_cast<std::size_t>(drag.index);
    EulerAnglesRad angles_rad = drag.start_angles_rad;
    angles_rad[index] = wrapToPi(drag.start_angles_rad[index] + drag.turn_rad);
    showArrows(gimbalPose(withAngles(drag.state, angles_rad)), drag.turn_rad);
    return SetEulerAngle{drag.index, angles_rad[index]};
  }

  void release() override {
    drag_.reset();
    for (TurnArrow& arrow : arrows_) arrow.hide();
  }

  bool wouldGrab(const PointerEvent& event, const ViewState& state) const override {
    return pickGimbalRing(scene_, state, event.x_px, event.y_px).has_value();
  }

  std::string gestureLabel() const override { return label_; }
  std::string hint() const override { return "drag a ring: turn its angle\nbackground, Alt: orbit"; }

 private:
  struct Drag {
    std::size_t ring = 0;
    int index = 0;  // the edited angle the ring stands for
    ViewState state;
    EulerAnglesRad start_angles_rad{};
    Vec3 axis{0.0};
    bool locked = false;  // the outer or inner ring at gimbal lock: both turn about one axis
    Vec2 press_px{0.0};
    Vec3 grabbed{0.0};  // the ring's point under the press
    bool plane_mode = false;
    Vec3 plane_centre{0.0};
    Vec3 press_on_plane{0.0};  // the press ray's point of the turn's plane, from its centre
    double last_raw_rad = 0.0;
    Vec2 velocity_px_per_rad{0.0};
    double turn_rad = 0.0;
  };

  // The edge-on fallback's screen velocity: of the grabbed point, or of the ring's point
  // nearest the eye when the grabbed one moves mostly in depth.
  Vec2 tangentVelocity(std::size_t ring, const Vec3& point, const Vec3& axis, const Ray& ray) const {
    const Vec2 grabbed = screenVelocityPxPerRad(scene_, axis, point);
    const Vec3 toward_eye = -glm::normalize(ray.direction);
    Vec3 across = toward_eye - glm::dot(toward_eye, axis) * axis;
    if (glm::length(across) < 1e-9) return grabbed;
    const Vec3 front = kGimbalRingRadius[ring] * glm::normalize(across);
    const Vec2 front_velocity = screenVelocityPxPerRad(scene_, axis, front);
    return glm::length(grabbed) >= 0.5 * glm::length(front_velocity) ? grabbed : front_velocity;
  }

  // Arrows along the paths of the dragged ring (and, locked, of its aligned partner), about
  // the dragged ring's axis in the sense of the turn so far (positive before any): each from
  // its ring's point farthest from the axis on the side of the grabbed point, so that the two
  // arrows at lock run side by side.
  void showArrows(const GimbalPose& pose, double turn_rad) {
    const Drag& drag = *drag_;
    const double sense = turn_rad < 0.0 ? -1.0 : 1.0;
    Vec3 side = Rotation::fromAxisAngle(drag.axis, turn_rad).apply(drag.grabbed);
    std::vector<std::size_t> rings = {drag.ring};
    if (drag.locked) rings.push_back(2 - drag.ring);
    for (std::size_t i = 0; i < arrows_.size(); ++i) {
      Vec3 far(0.0);
      if (i < rings.size()) {
        const std::size_t ring = rings[i];
        far = pose.frame[ring + 1] * axisVector(pose.partner[ring]);
        far -= glm::dot(far, drag.axis) * drag.axis;
      }
      if (glm::length(far) < 1e-9) {
        arrows_[i].hide();
        continue;
      }
      far = glm::normalize(far);
      if (glm::dot(far, side) < 0.0) far = -far;
      side = far;
      arrows_[i].show(drag.axis, (kGimbalRingRadius[rings[i]] + kTurnArrowOffset) * far, sense * kTurnArrowSpanRad);
    }
  }

  Scene& scene_;
  std::array<TurnArrow, 2> arrows_;
  std::optional<Drag> drag_;
  std::string label_ = "Turn ring";
};

}  // namespace

std::unique_ptr<Manipulator> makeGimbalManipulator(Scene& scene) { return std::make_unique<GimbalManipulator>(scene); }

}  // namespace rotlab::ui
