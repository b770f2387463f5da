// The rotation-axis pane's manipulator (axis_manipulator.hpp).

#include "manipulation/axis_manipulator.hpp"

#include "manipulation/pane_camera.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace rotlab::ui {
namespace {

constexpr double kIdentityAngleRad = 1e-9;  // as the scene: below it no axis is drawn

// Distance in px from (x, y) to the segment a-b.
double distanceToSegmentPx(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b) {
  const glm::dvec2 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

class AxisManipulator final : public Manipulator {
 public:
  explicit AxisManipulator(Scene& scene) : scene_(scene) {}

  bool press(const PointerEvent& event, const ViewState& state) override {
    grabbed_ = pick(event, state);
    if (grabbed_ == Grab::None) return false;
    const AxisAngle aa = state.rotation.axisAngle();
    axis_ = aa.axis;
    angle_rad_ = aa.angle_rad;
    if (grabbed_ == Grab::Tip) {
      const PaneCamera camera = paneCamera(scene_);
      tip_on_front_ = glm::dot(kAxisTipDistance * axis_ - camera.focal_point, camera.position - camera.focal_point) >= 0.0;
    } else {
      const auto hit = rayPlaneHit(pickRay(scene_, event.x_px, event.y_px), Vec3(0.0), axis_);
      if (!hit) {  // the plane seen edge-on
        grabbed_ = Grab::None;
        return false;
      }
      previous_in_plane_ = *hit;
      turned_rad_ = 0.0;
    }
    return true;
  }

  std::optional<ModelEdit> move(const PointerEvent& event, const ViewState&) override {
    const Ray ray = pickRay(scene_, event.x_px, event.y_px);
    if (grabbed_ == Grab::Tip) {
      const Vec3 tip = tipUnderRay(ray);
      if (!(glm::length(tip) > 0.0)) return std::nullopt;
      return SetAxisAngle{glm::normalize(tip), angle_rad_};
    }
    if (grabbed_ == Grab::Angle) {
      const auto hit = rayPlaneHit(ray, Vec3(0.0), axis_);
      if (!hit) return std::nullopt;
      // Small steps add up, so the angle may pass 180 deg and go on.
      turned_rad_ += signedAngleAboutRad(previous_in_plane_, *hit, axis_);
      previous_in_plane_ = *hit;
      return SetAxisAngle{axis_, angle_rad_ + turned_rad_};
    }
    return std::nullopt;
  }

  void release() override { grabbed_ = Grab::None; }

  bool wouldGrab(const PointerEvent& event, const ViewState& state) const override {
    return pick(event, state) != Grab::None;
  }

  std::string gestureLabel() const override { return grabbed_ == Grab::Angle ? "Change angle" : "Move axis"; }
  std::string hint() const override {
    return "drag r's tip: move the axis\ndrag the arc: the angle\nbackground, Alt: orbit";
  }

 private:
  enum class Grab { None, Tip, Angle };

  Grab pick(const PointerEvent& event, const ViewState& state) const {
    const AxisAngle aa = state.rotation.axisAngle();
    if (!(aa.angle_rad > kIdentityAngleRad)) return Grab::None;
    const glm::dvec2 pointer(event.x_px, event.y_px);
    const auto tip = projectToDisplay(scene_, kAxisTipDistance * aa.axis);
    const auto head = projectToDisplay(scene_, (kAxisTipDistance - kAxisTipGrabLength) * aa.axis);
    if (tip && head && distanceToSegmentPx(pointer, *head, *tip) <= kAxisGrabPx) return Grab::Tip;
    // The arcs as the scene draws them: from s by alpha about r.
    const OrthonormalBasis basis = completeToBasis(aa.axis);
    const Vec3 s = basis.s, t = glm::cross(basis.r, basis.s);
    for (double radius : {kAxisAngleArcRadius, 1.0}) {
      std::optional<glm::dvec2> previous;
      constexpr int kSegments = 48;
      for (int i = 0; i <= kSegments; ++i) {
        const double a = aa.angle_rad * i / kSegments;
        const auto p = projectToDisplay(scene_, radius * (std::cos(a) * s + std::sin(a) * t));
        if (p && previous && distanceToSegmentPx(pointer, *previous, *p) <= kAxisGrabPx) return Grab::Angle;
        previous = p;
      }
    }
    return Grab::None;
  }

  // The point of the tip's sphere under the ray, on the side the tip was on at the press.
  Vec3 tipUnderRay(const Ray& ray) const {
    if (tip_on_front_) return spherePointUnderRay(ray, Vec3(0.0), kAxisTipDistance);
    const Vec3 d = glm::normalize(ray.direction);
    // The far hit is the first hit of the reversed ray from beyond the sphere.
    const double beyond = glm::dot(-ray.origin, d) + 2.0 * kAxisTipDistance;
    return spherePointUnderRay({ray.origin + beyond * d, -d}, Vec3(0.0), kAxisTipDistance);
  }

  Scene& scene_;
  Grab grabbed_ = Grab::None;
  Vec3 axis_{1.0, 0.0, 0.0};
  double angle_rad_ = 0.0;
  bool tip_on_front_ = true;
  Vec3 previous_in_plane_{0.0};
  double turned_rad_ = 0.0;
};

}  // namespace

std::unique_ptr<Manipulator> makeAxisManipulator(Scene& scene) { return std::make_unique<AxisManipulator>(scene); }

}  // namespace rotlab::ui
