#pragma once
// The rotation-axis pane's manipulator (the pane of ui/src/scenes/axis_scene.cpp). Two things
// can be grabbed, both as the scene draws them from state.rotation.axisAngle() = (r, alpha)
// and the basis (r, s, t) of eq. (13)-(15) (completeToBasis):
// - the tip of the axis arrow, kAxisTipDistance * r: within kAxisGrabPx device pixels of the
//   projection of its last kAxisTipGrabLength (from (kAxisTipDistance - kAxisTipGrabLength) r
//   to the tip). Dragging it moves r on the sphere of that radius (the sphere point under the
//   pointer, on the side of the sphere the tip was on at the press; off the sphere, its
//   silhouette), the angle kept: SetAxisAngle{new r, alpha}.
// - the angle arc, radius kAxisAngleArcRadius from s by alpha in the plane perpendicular to
//   r (also the traced arc of p = s, radius 1): within kAxisGrabPx of it. Dragging it changes
//   the angle by the signed angle about r (right-hand rule) the pointer's point in that plane
//   has turned since the press, r kept: SetAxisAngle{r, alpha + turned}.
// The tip wins when both are near. At the identity (no axis drawn) nothing is grabbed.

#include "manipulation/manipulator.hpp"

#include <memory>

namespace rotlab::ui {

inline constexpr double kAxisTipDistance = 1.35;     // the scene's axis half length
inline constexpr double kAxisAngleArcRadius = 0.38;  // the scene's angle arc
inline constexpr double kAxisTipGrabLength = 0.3;
inline constexpr double kAxisGrabPx = 12.0;

std::unique_ptr<Manipulator> makeAxisManipulator(Scene& scene);

}  // namespace rotlab::ui
