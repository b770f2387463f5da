#pragma once
// ModelHistory: RotationModel's undo/redo (a QUndoStack). A step holds the edited state before
// and after it: the rotation, the Euler sequence and the angles exactly as they were, the
// keyframes and the keyframe file they belong to. Steps nest: only the outermost one records,
// so a gesture (a drag, a slider press..release) and a setter calling other setters are one
// step each; a step that changed nothing records nothing.

#include <rotlab/rotlab.hpp>

#include <QString>

#include <functional>
#include <memory>
#include <string>
#include <vector>

class QUndoStack;

namespace rotlab::ui {

/// What one undo step restores.
struct EditState {
  Rotation rotation;
  EulerSequence sequence = EulerSequence::parse("ZXZ");
  EulerAnglesRad euler_angles_rad{0.0, 0.0, 0.0};
  std::vector<Rotation> keyframes;
  std::vector<Rotation> saved_keyframes;  // what keyframe_file_path holds
  std::string keyframe_file_path;
};

/// Exact (bitwise) equality: an edit of the last bit is still an edit.
bool sameRotations(const std::vector<Rotation>& a, const std::vector<Rotation>& b);
bool sameEditState(const EditState& a, const EditState& b);

class ModelHistory {
 public:
  using Capture = std::function<EditState()>;
  using Apply = std::function<void(const EditState&)>;
  /// `capture` reads the model's state; `apply` sets it (an undo or redo).
  ModelHistory(Capture capture, Apply apply);
  ~ModelHistory();
  ModelHistory(const ModelHistory&) = delete;
  ModelHistory& operator=(const ModelHistory&) = delete;

  QUndoStack* stack() const { return stack_.get(); }

  /// Opens a step named `label` (the outermost name wins); calls nest.
  void begin(const QString& label);
  /// Closes one begin(); the last one records the step if the state changed. Without an open
  /// step it does nothing.
  void end();
  bool isStepOpen() const { return depth_ > 0; }

  /// A begin() .. end() pair for a scope (a setter).
  class Step {
   public:
    Step(ModelHistory& history, const QString& label) : history_(history) { history_.begin(label); }
    ~Step() { history_.end(); }
    Step(const Step&) = delete;
    Step& operator=(const Step&) = delete;

   private:
    ModelHistory& history_;
  };
  Step step(const QString& label) { return Step(*this, label); }

  /// Forgets every step (a session was loaded); an open step goes on from the current state.
  void clear();

  /// The keyframes `keys` are now what file `new_path` holds (a load or a save; `old_path` is
  /// the file before). Every recorded state of that file learns its new content; outside a
  /// step (a save, "Save as") the states of `old_path` move to `new_path` too, as a text
  /// editor's undo keeps the document's new name.
  void keyframesSaved(const std::string& old_path, const std::string& new_path, const std::vector<Rotation>& keys);

  /// Sets a recorded state (the commands' undo and redo call it).
  void applyRecorded(const EditState& state);

 private:
  Capture capture_;
  Apply apply_;
  std::unique_ptr<QUndoStack> stack_;
  int depth_ = 0;
  bool applying_ = false;
  QString label_;
  EditState before_;
};

}  // namespace rotlab::ui
