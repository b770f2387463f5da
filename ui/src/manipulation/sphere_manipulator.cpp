// The sphere pane's dot drags (sphere_manipulator.hpp).

#include "manipulation/sphere_manipulator.hpp"

#include "manipulation/pane_camera.hpp"
#include "manipulation/turn_arrow.hpp"
#include "scenes/sphere_geometry.hpp"

#include <rotlab/drag_geometry.hpp>

#include <glm/geometric.hpp>

namespace rotlab::ui {

using detail::kSphereRadius;

namespace {

constexpr double kSameDistancePx = 1.0;  // dots about as near as this: the traced point wins

// How far a dot of `radius` at `centre` reaches on the screen from its projected centre.
std::optional<double> projectedRadiusPx(const Scene& scene, const Vec3& centre, double radius, const Vec2& centre_px) {
  const PaneCamera camera = paneCamera(scene);
  const Vec3 forward = glm::normalize(camera.focal_point - camera.position);
  Vec3 up = camera.view_up - glm::dot(camera.view_up, forward) * forward;
  if (glm::length(up) < 1e-12) return std::nullopt;
  const auto edge = projectToDisplay(scene, centre + radius * glm::normalize(up));
  if (!edge) return std::nullopt;
  return glm::length(*edge - centre_px);
}

}  // namespace

std::optional<SphereDotPick> pickSphereDot(const Scene& scene, const ViewState& state, double x_px, double y_px) {
  const Vec2 pointer(x_px, y_px);
  std::optional<SphereDotPick> best;
  const auto consider = [&](std::optional<int> keyframe, const Vec3& centre, double radius) {
    const auto centre_px = projectToDisplay(scene, centre);
    if (!centre_px) return;
    const auto radius_px = projectedRadiusPx(scene, centre, radius, *centre_px);
    if (!radius_px) return;
    const double distance_px = glm::length(pointer - *centre_px);
    if (distance_px > *radius_px + kDotPickTolerancePx) return;
    // The traced point is considered first; a key mark must be clearly nearer to win.
    if (best && distance_px >= best->distance_px - (best->keyframe ? 0.0 : kSameDistancePx)) return;
    best = SphereDotPick{keyframe, centre, distance_px};
  };
  consider(std::nullopt, detail::tracedPoint(state), detail::kTracedPointRadius);
  const std::size_t marks = detail::sphereKeyRotations(state).size();
  for (std::size_t i = 0; i < marks; ++i)
    if (const auto keyframe = detail::keyframeOfMark(state, i))
      consider(keyframe, detail::keyMarkPoint(state, i), detail::kKeyMarkRadius);
  return best;
}

namespace {

class SphereManipulator final : public Manipulator {
 public:
  explicit SphereManipulator(Scene& scene) : scene_(scene), arc_(scene) {}

  bool press(const PointerEvent& event, const ViewState& state) override {
    release();
    const auto pick = pickSphereDot(scene_, state, event.x_px, event.y_px);
    if (!pick) return false;
    Drag drag;
    drag.keyframe = pick->keyframe;
    drag.start_point = pick->point;
    drag.start_rotation = pick->keyframe ? state.keyframes.at(static_cast<std::size_t>(*pick->keyframe)) : state.rotation;
    drag.side = sphereSideSeenFrom(paneCamera(scene_).position, pick->point, Vec3(0.0), kSphereRadius);
    drag_ = drag;
    label_ = pick->keyframe ? "Edit keyframe " + std::to_string(*pick->keyframe + 1) : std::string("Move traced point");
    return true;
  }

  std::optional<ModelEdit> move(const PointerEvent& event, const ViewState&) override {
    if (!drag_) return std::nullopt;
    const Drag& drag = *drag_;
    const Ray ray = pickRay(scene_, event.x_px, event.y_px);
    const Vec3 target =
        spherePointUnderRayOnSide(ray, paneCamera(scene_).position, Vec3(0.0), kSphereRadius, drag.side);
    const Rotation shortest = Rotation::fromQuaternion(rotationBetween(drag.start_point, target));
    const AxisAngle turn = shortest.axisAngle();
    if (turn.angle_rad > 0.0) arc_.show(turn.axis, drag.start_point, turn.angle_rad);
    else arc_.hide();
    const Rotation moved = shortest * drag.start_rotation;
    if (drag.keyframe) return ReplaceKeyframe{*drag.keyframe, moved};
    return SetRotation{moved};
  }

  void release() override {
    drag_.reset();
    arc_.hide();
  }

  bool wouldGrab(const PointerEvent& event, const ViewState& state) const override {
    return pickSphereDot(scene_, state, event.x_px, event.y_px).has_value();
  }

  std::string gestureLabel() const override { return label_; }
  std::string hint() const override {
    return "drag the traced axis's dot\nor a key dot to move it\nbackground, Alt: orbit";
  }

 private:
  struct Drag {
    std::optional<int> keyframe;  // none: the traced point
    Vec3 start_point{0.0};
    Rotation start_rotation;
    SphereSide side = SphereSide::Near;
  };

  Scene& scene_;
  TurnArrow arc_;
  std::optional<Drag> drag_;
  std::string label_ = "Move traced point";
};

}  // namespace

std::unique_ptr<Manipulator> makeSphereManipulator(Scene& scene) { return std::make_unique<SphereManipulator>(scene); }

}  // namespace rotlab::ui
