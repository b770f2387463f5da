#pragma once
// What every pane shows, as plain data (no Qt, no VTK). The model (RotationModel, a QObject)
// fills one ViewState and hands it to each pane's scene whenever anything changes; scenes
// never reach back into the model.

#include <rotlab/animation.hpp>
#include <rotlab/rotlab.hpp>
#include <rotlab/ui/hidden_answer.hpp>

#include <string>
#include <vector>

namespace rotlab::ui {

/// The panes' text DPI at a desk: the scenes size their texts by pixels * 72 / DPI.
inline constexpr int kDeskPaneTextDpi = 72;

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

  std::string aircraft_model_path;                     // the aircraft's model file; "" built in
  Mat3 studied_matrix{1.0};                            // a lesson's matrix under study, eq. (1)-(2)
  int pane_text_dpi = kDeskPaneTextDpi;                // the panes' text DPI (raised for a lecture)
  HiddenNumbers hidden;                                // a posed exercise's answer: shown as "?"
};

}  // namespace rotlab::ui
