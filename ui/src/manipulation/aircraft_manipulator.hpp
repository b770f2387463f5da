#pragma once
// The aircraft pane's manipulator: Shoemake's arcball (rotlab/arcball.hpp) around the
// aircraft. The ball's circle on screen is centred on the display projection of the world
// origin (the aircraft's centre); its radius is the distance, in device pixels, from there to
// the projection of the point kAircraftBallRadius world units from the origin along the
// camera's right direction. A left press inside the circle grabs. A drag from ball point p0
// to p (arcballPoint of the pointer's offset from the centre divided by the radius, x right,
// y up) turns by A = arcballRotation(p0, p) in camera coordinates, so the new rotation
// (body to world, docs/conventions.md) is R = C^T A C R_start, C the camera's view rotation
// (PaneCamera::worldToCamera). Shift constrains the turn to the world axis, Ctrl to the body
// axis (of R_start), nearest to the drag's arc axis p0 x p, chosen once the pointer has moved
// kConstraintChoiceDistancePx from the press (Shoemake's constrainToAxis on both points).
// While dragging, the turn's axis (a line through the centre), its angle (an arc and a
// caption such as "37.5°") and the ball's circle are drawn in kDragFeedbackRgb.

#include "manipulation/manipulator.hpp"

#include <memory>

namespace rotlab::ui {

inline constexpr double kAircraftBallRadius = 0.8;  // world units: covers the aircraft and its body axes
inline constexpr double kConstraintChoiceDistancePx = 4.0;

/// The arcball's circle on screen, in display coordinates (device px, origin bottom left).
struct BallCircle {
  double centre_x_px = 0.0;
  double centre_y_px = 0.0;
  double radius_px = 0.0;
};
/// The aircraft pane's ball circle for the scene's current camera (see above).
BallCircle aircraftBallCircle(const Scene& scene);

std::unique_ptr<Manipulator> makeAircraftManipulator(Scene& scene);

}  // namespace rotlab::ui
