#pragma once
// Where the gimbal pane's rings are, as plain geometry (no VTK): what the scene draws and
// what a ring drag grabs. Three nested rings, one per angle, read intrinsically
// (R = R_A(a) R_B(b) R_C(c)): ring k turns by the k-th intrinsic angle about axis A, B or C
// of its parent's frame and lies in the plane of that axis and its partner (its child's
// pivot axis), as in a physical gimbal. An extrinsic sequence abc is drawn as its intrinsic
// equivalent CBA with the angles reversed (euler.hpp), so its ring k turns the edited angle
// 2 - k.

#include <rotlab/ui/view_state.hpp>

#include <rotlab/rotlab.hpp>

#include <array>
#include <cmath>
#include <cstddef>

namespace rotlab::ui::detail {

/// The rings' radii, outer to inner (the centre line of each ring's tube).
inline constexpr std::array<double, 3> kGimbalRingRadius = {1.0, 0.86, 0.72};

/// The rotation taking local x, y, z to the coordinate axes p, q and n = p x q.
inline Mat3 planeFrame(Axis p, Axis q) {
  const Vec3 x = axisVector(p), y = axisVector(q), z = glm::cross(x, y);
  Mat3 m(1.0);
  for (int row = 0; row < 3; ++row) {
    set(m, row, 0, x[row]);
    set(m, row, 1, y[row]);
    set(m, row, 2, z[row]);
  }
  return m;
}

/// The third coordinate axis, neither a nor b (a != b).
inline Axis otherAxis(Axis a, Axis b) { return static_cast<Axis>(3 - static_cast<int>(a) - static_cast<int>(b)); }

struct GimbalPose {
  EulerSequence drawn_sequence = EulerSequence::parse("ZXZ");  // intrinsic: the chain of rings
  bool extrinsic = false;          // the state's sequence is extrinsic (drawn reversed)
  EulerAnglesRad edited_rad{};     // the angles in the state's own sequence and order
  EulerAnglesRad intrinsic_rad{};  // ring k turns by intrinsic_rad[k]
  std::array<Axis, 3> axis{};      // ring k turns about axis[k] of frame[k]
  std::array<Axis, 3> partner{};   // ring k lies in the plane (axis[k], partner[k]) of frame[k + 1]
  std::array<Mat3, 4> frame{};     // frame[0] the stand; frame[k + 1] ring k after its turn

  /// The edited angle (index into ViewState::euler_angles_rad) that ring k turns.
  int editedAngleIndex(std::size_t ring) const {
    return extrinsic ? 2 - static_cast<int>(ring) : static_cast<int>(ring);
  }
  /// Ring k's rotation axis in world coordinates (it lies in the ring's own plane).
  Vec3 turnAxis(std::size_t ring) const { return frame[ring] * axisVector(axis[ring]); }
  /// Ring k's placement: local x, y along its plane's axes, local z its normal.
  Mat3 ringFrame(std::size_t ring) const { return frame[ring + 1] * planeFrame(axis[ring], partner[ring]); }
  /// The point of ring k at angle u_rad from its rotation axis towards its partner axis.
  Vec3 ringPoint(std::size_t ring, double u_rad) const {
    return kGimbalRingRadius[ring] * (ringFrame(ring) * Vec3(std::cos(u_rad), std::sin(u_rad), 0.0));
  }
};

/// The rings for a state: the angles as edited, unless they do not describe the current
/// rotation (then the library's extraction, primary branch).
inline GimbalPose gimbalPose(const ViewState& state) {
  GimbalPose pose;
  pose.extrinsic = state.sequence.isExtrinsic();
  EulerAnglesRad edited_rad = state.euler_angles_rad;
  const bool finite = std::isfinite(edited_rad[0]) && std::isfinite(edited_rad[1]) && std::isfinite(edited_rad[2]);
  if (!finite || !Rotation::fromEuler(state.sequence, edited_rad).isApprox(state.rotation, 1e-6))
    edited_rad = state.rotation.euler(state.sequence).angles_rad;
  pose.edited_rad = edited_rad;
  pose.drawn_sequence = state.sequence.isIntrinsic() ? state.sequence : state.sequence.reversedKind();
  pose.intrinsic_rad =
      state.sequence.isIntrinsic() ? edited_rad : EulerAnglesRad{edited_rad[2], edited_rad[1], edited_rad[0]};
  const EulerSequence& seq = pose.drawn_sequence;
  pose.axis = {seq.axis(0), seq.axis(1), seq.axis(2)};
  // Ring planes: outer (A, B), middle (B, C), inner (C, the axis other than B and C).
  pose.partner = {pose.axis[1], pose.axis[2], otherAxis(pose.axis[1], pose.axis[2])};
  pose.frame[0] = Mat3(1.0);
  for (std::size_t k = 0; k < 3; ++k)
    pose.frame[k + 1] = pose.frame[k] * basicRotation(pose.axis[k], pose.intrinsic_rad[k]);
  return pose;
}

}  // namespace rotlab::ui::detail
