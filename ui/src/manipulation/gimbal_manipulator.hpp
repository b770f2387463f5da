#pragma once
// The gimbal pane's manipulator: a drag on a ring turns that ring, i.e. changes exactly the
// Euler angle it stands for (SetEulerAngle; the other two stay as they are).
//
// Picking: each ring's centre line (gimbal_geometry.hpp) is projected to the display; the
// ring nearest to the pointer within kRingPickTolerancePx grabs (the one nearer the eye
// when two are about as near); elsewhere the press is left to the camera.
//
// Turning: ring k turns about its axis d (in world coordinates, through the centre), so the
// grabbed point P moves on the circle about d in the plane x . d = P . d. While that plane
// faces the eye (|cos| of the angle between the pick ray and d at least kFaceOnMinCos), the
// pointer's ray meets it and the turn is the angle about d from the press's meeting point to
// the current one (the point follows the pointer), accumulated over the drag so that more
// than half a turn keeps counting. Seen nearly edge-on, the turn is the pointer's motion
// along the screen image of the point's velocity instead (angleAlongScreenTangentRad), for
// the grabbed point, or for the ring's point nearest the eye when the grabbed one moves
// mostly in depth. The angle set is the ring's angle at the press plus the turn, wrapped to
// (-180, 180] deg. An extrinsic sequence's ring k is its angle 2 - k (gimbal_geometry.hpp).
//
// Feedback: while dragging, an arrow of kDragFeedbackRgb along the dragged ring's path shows
// which way it turns: from the ring's point farthest from its axis on the grabbed point's
// side, kTurnArrowOffset outside the ring, through kTurnArrowSpanRad in the turn's sense. At
// gimbal lock (ViewState::gimbal_near_lock) the outer and the inner ring turn about one axis:
// dragging either draws that arrow on both, about the same axis in the same sense, side by
// side (the partner's from its far point on the same side as the dragged ring's).

#include "manipulation/manipulator.hpp"

#include <cstddef>
#include <memory>
#include <optional>

namespace rotlab::ui {

inline constexpr double kRingPickTolerancePx = 8.0;
inline constexpr double kFaceOnMinCos = 0.3;
/// The arrows' span along their ring's path and their distance outside the ring.
inline constexpr double kTurnArrowSpanRad = 1.0471975511965976;  // 60 deg
inline constexpr double kTurnArrowOffset = 0.05;                  // world units outside the ring

struct RingPick {
  std::size_t ring = 0;  // 0 outer, 1 middle, 2 inner
  Vec3 point{0.0};       // the grabbed point of the ring's centre line (world)
  double distance_px = 0.0;
};

/// The ring under the display position (device px, origin bottom left), if any.
std::optional<RingPick> pickGimbalRing(const Scene& scene, const ViewState& state, double x_px, double y_px);

/// "Turn ring 2 (X')": the ring by its angle's number in the Euler editor and its axis as
/// the editor writes it (primes for intrinsic sequences).
std::string ringGestureLabel(const EulerSequence& sequence, int angle_index);

std::unique_ptr<Manipulator> makeGimbalManipulator(Scene& scene);

}  // namespace rotlab::ui
