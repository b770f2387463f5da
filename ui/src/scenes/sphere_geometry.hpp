#pragma once
// Where the sphere pane's grabbable points are, as plain geometry (no VTK): what the scene
// draws and what a drag on the sphere grabs. The traced body axis (ViewState::
// traced_body_axis) of the current rotation is a white dot on the unit sphere; the keys the
// paths run through are smaller white dots: the keyframes when there are two or more,
// otherwise the start rotation (the one keyframe, or the identity) and the current rotation.

#include <rotlab/ui/view_state.hpp>

#include <rotlab/rotlab.hpp>

#include <optional>
#include <vector>

namespace rotlab::ui::detail {

/// The sphere the paths lie on, centred at the origin.
inline constexpr double kSphereRadius = 1.0;
/// The dot of the traced body axis now, and the dots of the keys.
inline constexpr double kTracedPointRadius = 0.05;
inline constexpr double kKeyMarkRadius = 0.038;

/// The traced body axis at the current rotation: R e_axis.
inline Vec3 tracedPoint(const ViewState& state) {
  return kSphereRadius * state.rotation.apply(axisVector(state.traced_body_axis));
}

/// The rotations the paths run through, in order (one key mark each).
inline std::vector<Rotation> sphereKeyRotations(const ViewState& state) {
  return state.keyframes.size() >= 2 ? state.keyframes : std::vector<Rotation>{state.start_rotation, state.rotation};
}

/// Key mark i: the traced body axis at key i.
inline Vec3 keyMarkPoint(const ViewState& state, std::size_t mark) {
  return kSphereRadius * sphereKeyRotations(state).at(mark).apply(axisVector(state.traced_body_axis));
}

/// The keyframe that key mark i shows, if it shows one: mark i is keyframe i with two or more
/// keyframes; with a single keyframe, mark 0 (the start) is it; otherwise none.
inline std::optional<int> keyframeOfMark(const ViewState& state, std::size_t mark) {
  if (state.keyframes.size() >= 2 && mark < state.keyframes.size()) return static_cast<int>(mark);
  if (state.keyframes.size() == 1 && mark == 0) return 0;
  return std::nullopt;
}

}  // namespace rotlab::ui::detail
