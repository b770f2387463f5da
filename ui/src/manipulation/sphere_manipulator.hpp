#pragma once
// The sphere pane's manipulator: the traced body-axis point and the keyframes' marks can be
// dragged over the sphere (sphere_geometry.hpp).
//
// Picking: the dot under the pointer (within its drawn radius on screen plus
// kDotPickTolerancePx) grabs, the traced point before a key mark when both are as near; a
// key mark only when it shows a keyframe (keyframeOfMark). Elsewhere the press is left to
// the camera.
//
// Moving: the grabbed dot's new place p_new is the sphere's point under the pointer on the
// side of the silhouette the dot was on at the press (so a dot on the far side stays there),
// or the nearest silhouette point when the pointer is off the sphere. The change is the
// shortest rotation taking the dot's place at the press p_old onto p_new (rotationBetween,
// align.hpp; its axis is perpendicular to both): the traced point sets the rotation
// R = rotationBetween(p_old, p_new) R_start (SetRotation), a key mark replaces its keyframe
// by rotationBetween(p_old, p_new) K_start (ReplaceKeyframe). While dragging, that shortest
// arc from p_old to p_new is drawn in kDragFeedbackRgb.

#include "manipulation/manipulator.hpp"

#include <memory>
#include <optional>

namespace rotlab::ui {

inline constexpr double kDotPickTolerancePx = 5.0;

struct SphereDotPick {
  /// The keyframe whose mark is grabbed; none for the traced point.
  std::optional<int> keyframe;
  Vec3 point{0.0};  // the dot's centre (world)
  double distance_px = 0.0;
};

/// The dot under the display position (device px, origin bottom left), if any.
std::optional<SphereDotPick> pickSphereDot(const Scene& scene, const ViewState& state, double x_px, double y_px);

std::unique_ptr<Manipulator> makeSphereManipulator(Scene& scene);

}  // namespace rotlab::ui
