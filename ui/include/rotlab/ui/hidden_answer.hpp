#pragma once
// While an exercise is posed (a lesson step with `exercise:`, the Exercise panel before the
// answer is checked correct or the solution is shown, practice mode), no pane, editor, status
// line or export shows a number in the form its answer is asked in: the program does not do
// the conversion the exercise asks for. The panes still draw the rotation; the numbers show as
// kHiddenNumber with kHiddenNote. The model (RotationModel::hideAnswer) holds the one
// HiddenAnswer; every pane and editor asks it (RotationModel::hidesNumbers, ViewState::hidden)
// when it formats a number.

#include <rotlab/euler.hpp>
#include <rotlab/text_form.hpp>

#include <optional>
#include <vector>

namespace rotlab::ui {

/// What stands in for a hidden number.
inline constexpr const char* kHiddenNumber = "?";
/// The short note beside hidden numbers.
inline constexpr const char* kHiddenNote = "hidden until you check your answer (or Show solution)";

/// The forms an exercise's answer is given in.
struct HiddenAnswer {
  /// Hidden forms. RotationForm::AxisAngle also covers RotationVector (the same numbers).
  std::vector<RotationForm> forms;
  /// For RotationForm::Euler: the sequence asked; the angles are hidden in it and in its
  /// reversedKind() (the same angles in reverse order). None: hidden in every sequence.
  std::optional<EulerSequence> euler_sequence;

  /// Whether a number of `form` (Euler angles in `sequence`) belongs to the answer.
  bool hides(RotationForm form, const EulerSequence& sequence) const;
};

/// Which numbers the panes show as kHiddenNumber (the model fills it in ViewState::hidden).
struct HiddenNumbers {
  bool euler_angles = false;     // in ViewState::sequence: the gimbal pane
  bool aircraft_angles = false;  // yaw, pitch, roll Z-Y'-X'' (figure 3): the aircraft pane
  bool axis_angle = false;       // the axis pane's axis and angle
  bool any() const { return euler_angles || aircraft_angles || axis_angle; }
};

}  // namespace rotlab::ui
