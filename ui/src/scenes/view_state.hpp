#pragma once
// What every pane shows, as plain data (no Qt, no VTK). The model (RotationModel, a QObject)
// fills one ViewState and hands it to each pane's scene whenever anything changes; scenes
// never reach back into the model.

#include <rotlab/rotlab.hpp>

#include <vector>

namespace rotlab::ui {

enum class InterpolationMethod { Slerp, Nlerp, EulerLerp, MatrixLerp, Squad };
inline constexpr InterpolationMethod kAllInterpolationMethods[] = {
    InterpolationMethod::Slerp, InterpolationMethod::Nlerp, InterpolationMethod::EulerLerp,
    InterpolationMethod::MatrixLerp, InterpolationMethod::Squad};

struct ViewState {
  Rotation rotation;                                   // the current rotation
  EulerSequence sequence = EulerSequence::parse("ZXZ"); // the chosen Euler sequence
  EulerAnglesRad euler_angles_rad{0.0, 0.0, 0.0};       // current angles in that sequence, as edited
  bool gimbal_near_lock = false;                       // middle angle within the GUI's warning band
  double gimbal_warning_band_rad = 0.0;                // that band (the model's setting)

  bool show_start_ghost = true;
  Rotation start_rotation;                             // ghost: first keyframe or identity

  std::vector<Rotation> keyframes;                     // the animation's keys, in order
  double animation_u = 0.0;                            // playhead in [0, keyframes-1]
  InterpolationMethod method = InterpolationMethod::Slerp;  // the method that drives `rotation` while playing
  std::vector<InterpolationMethod> compared_methods;   // traces drawn on the sphere
  Axis traced_body_axis = Axis::X;                     // which body axis the sphere traces (nose = x)
};

}  // namespace rotlab::ui
