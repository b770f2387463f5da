#pragma once
// While an exercise is posed (a lesson step with `exercise:`, the Exercise panel before the
// answer is checked correct or the solution is shown, practice mode), no pane, editor, status
// line or export shows a number in the form its answer is asked in: the program does not do
// the conversion the exercise asks for. The panes still draw the rotation; the numbers show as
// kHiddenNumber with kHiddenNote. The model (RotationModel::hideAnswer) holds the one
// HiddenAnswer; every pane and editor asks it (RotationModel::hidesNumbers, ViewState::hidden)
// when it formats a number.

#include <rotlab/text_form.hpp>

#include <vector>

namespace rotlab::ui {

/// What stands in for a hidden number.
inline constexpr const char* kHiddenNumber = "?";
/// The short note beside hidden numbers.
inline constexpr const char* kHiddenNote = "hidden until you check your answer (or Show solution)";

/// The forms an exercise's answer is given in.
struct HiddenAnswer {
  /// Hidden forms (Euler: in every sequence). RotationForm::AxisAngle also covers
  /// RotationVector (the same numbers).
  std::vector<RotationForm> forms;

  /// Whether a number of `form` belongs to the answer.
  bool hides(RotationForm form) const;
  /// Whether every form is hidden: the rotation itself is the answer (kinds 8, 9, 10, 13).
  bool hidesEveryForm() const;
};

/// Which numbers the panes show as kHiddenNumber (the model fills it in ViewState::hidden).
struct HiddenNumbers {
  bool euler_angles = false;  // the gimbal pane's angles, the aircraft pane's yaw, pitch, roll
  bool axis_angle = false;    // the axis pane's axis and angle
};

}  // namespace rotlab::ui
