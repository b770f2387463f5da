#pragma once
// The command line's state for the model, one function for the window and for --render.

#include "gui_options.hpp"

#include <functional>

namespace rotlab::ui {
class RotationModel;
}

namespace rotlab::gui {

/// The orientation of a start without a session (the first start, --fresh, a session set
/// aside): intrinsic ZXZ with the angles kFirstStartEulerDeg, see applyFirstStartState().
inline constexpr const char* kFirstStartSequence = "ZXZ";
inline constexpr double kFirstStartEulerDeg[3] = {45.0, 30.0, 20.0};

/// Puts the first start's orientation into the model. Call it before the session is restored
/// (a restored session replaces it) and before applyOptionsToModel() (the options win).
void applyFirstStartState(ui::RotationModel& model);

/// Puts what the options name into the model, in this order: the keyframe file (its keys,
/// sequence and method; marked as saved under its absolute path; for --render every method is
/// then compared on the sphere), --method, --rotation, --sequence, --u. `before_keyframes`
/// runs just before the file's keys replace the model's (the window keeps unsaved ones).
/// Throws InputError naming the option (or the file) for a bad value; what was applied before
/// stays.
void applyOptionsToModel(ui::RotationModel& model, const GuiOptions& options,
                         const std::function<void()>& before_keyframes = {});

}  // namespace rotlab::gui
