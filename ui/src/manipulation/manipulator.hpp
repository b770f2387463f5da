#pragma once
// Direct manipulation in the panes: the one seam between a pane's mouse and the model.
//
// A PaneWidget owns at most one Manipulator (makeManipulator()). On a left press without Alt
// it asks press(); a manipulator that grabs (returns true) receives every move until the
// release, and the camera does not move. Each move may ask the model for one edit, as plain
// data (ModelEdit); the pane applies it through the model's setters (PaneWidget::applyEdit),
// so every pane and editor follows, and then repaints. release() removes the drag's feedback.
// A press the manipulator does not grab, Alt+left, right (zoom), middle (pan) and the wheel
// go to VTK's trackball camera as before: left-drag on the object turns the object, on the
// background it orbits the camera (as in Blender's and ParaView's views), Alt+left always
// orbits. A press/release pair is one gesture (one undo step, labelled gestureLabel()).
//
// Manipulators use VTK (the scene's renderer() and its active camera for picking and
// projection; their own feedback actors, added to and removed from scene.renderer()), never
// Qt. Their headers stay free of VTK includes. Coordinates: PointerEvent is in VTK display
// coordinates (device pixels, origin at the bottom left of the pane).

#include <rotlab/ui/scene.hpp>
#include <rotlab/ui/view_state.hpp>

#include <rotlab/rotlab.hpp>
#include <rotlab/views.hpp>

#include <memory>
#include <optional>
#include <string>
#include <variant>

namespace rotlab::ui {

/// One mouse position with the modifier keys held.
struct PointerEvent {
  double x_px = 0.0;  // VTK display coordinates: device pixels from the pane's left edge
  double y_px = 0.0;  // ... and from its bottom edge
  bool shift = false;
  bool ctrl = false;
  bool alt = false;
};

/// The edits a drag asks of the model (RotationModel's setters of the same names).
struct SetRotation {
  Rotation rotation;
};
struct SetEulerAngle {
  int index = 0;  // 0, 1, 2: the angle of the current sequence
  double angle_rad = 0.0;
};
struct SetAxisAngle {
  Vec3 axis{1.0, 0.0, 0.0};  // any non-zero vector (normalized by the model)
  double angle_rad = 0.0;
};
struct ReplaceKeyframe {
  int index = 0;
  Rotation rotation;
};
using ModelEdit = std::variant<SetRotation, SetEulerAngle, SetAxisAngle, ReplaceKeyframe>;

class Manipulator {
 public:
  virtual ~Manipulator();
  /// A left press (without Alt) at `event`: true when it grabs something (the drag starts,
  /// the camera does not move), false to leave the press to the camera.
  virtual bool press(const PointerEvent& event, const ViewState& state) = 0;
  /// A move while grabbed: the edit to apply, or nothing (e.g. the pointer has not moved
  /// far enough). Updates the drag's feedback.
  virtual std::optional<ModelEdit> move(const PointerEvent& event, const ViewState& state) = 0;
  /// The button went up (or the drag was cancelled): removes the drag's feedback.
  virtual void release() = 0;
  /// Whether a press here would grab (for the cursor: an open hand over grabbable things).
  virtual bool wouldGrab(const PointerEvent& event, const ViewState& state) const = 0;
  /// The gesture's name for the undo history, e.g. "Turn aircraft".
  virtual std::string gestureLabel() const = 0;
  /// One short line: what a drag does in this pane (the pane's hint and tooltip).
  virtual std::string hint() const = 0;
};

/// The manipulator of a pane, working on `scene` (which must outlive it), or nullptr for a
/// pane that has none.
std::unique_ptr<Manipulator> makeManipulator(Pane pane, Scene& scene);

/// The hint of a pane without a manipulator.
inline constexpr const char* kOrbitOnlyHint = "drag: orbit the view";

/// Colour of the drag feedback (the drag's rotation axis, its angle arc and caption, the
/// arcball circle): vivid yellow, 8-bit (255, 214, 0), hue about 50 deg; no scene object uses
/// it, so tests count its pixels.
inline constexpr Rgb kDragFeedbackRgb = {1.0, 214.0 / 255.0, 0.0};

}  // namespace rotlab::ui
