#include "history/model_history.hpp"

#include <QScopedValueRollback>
#include <QUndoCommand>
#include <QUndoStack>

#include <utility>

namespace rotlab::ui {

namespace {

constexpr int kUndoLimitSteps = 1000;  // bounds the memory of a long lecture; older steps go

bool sameQuaternion(const Quaternion& p, const Quaternion& q) {
  return p.w == q.w && p.x == q.x && p.y == q.y && p.z == q.z;
}

// One recorded step: undo sets the state before it, redo the state after it.
class EditCommand : public QUndoCommand {
 public:
  EditCommand(ModelHistory& history, EditState before, EditState after, const QString& label)
      : QUndoCommand(label), history_(history), before_(std::move(before)), after_(std::move(after)) {}

  void undo() override { history_.applyRecorded(before_); }
  void redo() override {
    if (pushed_) {
      pushed_ = false;  // QUndoStack::push() calls redo(): the model is already there
      return;
    }
    history_.applyRecorded(after_);
  }

  template <typename Change>
  void changeStates(Change change) {
    change(before_);
    change(after_);
  }

 private:
  ModelHistory& history_;
  EditState before_;
  EditState after_;
  bool pushed_ = true;
};

}  // namespace

bool sameRotations(const std::vector<Rotation>& a, const std::vector<Rotation>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!sameQuaternion(a[i].quaternion(), b[i].quaternion())) return false;
  return true;
}

bool sameEditState(const EditState& a, const EditState& b) {
  return sameQuaternion(a.rotation.quaternion(), b.rotation.quaternion()) && a.sequence == b.sequence &&
         a.euler_angles_rad == b.euler_angles_rad && sameRotations(a.keyframes, b.keyframes) &&
         sameRotations(a.saved_keyframes, b.saved_keyframes) && a.keyframe_file_path == b.keyframe_file_path;
}

ModelHistory::ModelHistory(Capture capture, Apply apply)
    : capture_(std::move(capture)), apply_(std::move(apply)), stack_(std::make_unique<QUndoStack>()) {
  stack_->setUndoLimit(kUndoLimitSteps);
}

ModelHistory::~ModelHistory() = default;

void ModelHistory::begin(const QString& label) {
  if (depth_++ > 0) return;
  label_ = label;
  before_ = capture_();
}

void ModelHistory::end() {
  if (depth_ == 0 || --depth_ > 0) return;
  // A setter called by an observer while an undo sets the state records nothing: the undo is
  // the step.
  if (applying_) return;
  EditState after = capture_();
  if (sameEditState(before_, after)) return;
  stack_->push(new EditCommand(*this, std::move(before_), std::move(after), label_));
}

void ModelHistory::clear() {
  stack_->clear();
  if (depth_ > 0) before_ = capture_();
}

void ModelHistory::keyframesSaved(const std::string& old_path, const std::string& new_path,
                                  const std::vector<Rotation>& keys) {
  const bool renames = depth_ == 0 && !new_path.empty() && old_path != new_path;
  const auto learn = [&](EditState& s) {
    if (renames && s.keyframe_file_path == old_path) s.keyframe_file_path = new_path;
    if (!new_path.empty() && s.keyframe_file_path == new_path) s.saved_keyframes = keys;
  };
  for (int i = 0; i < stack_->count(); ++i)
    // Every command on the stack is an EditCommand, created non-const by end().
    static_cast<EditCommand*>(const_cast<QUndoCommand*>(stack_->command(i)))->changeStates(learn);
  if (depth_ > 0) learn(before_);
}

void ModelHistory::applyRecorded(const EditState& state) {
  {
    const QScopedValueRollback<bool> applying(applying_, true);
    apply_(state);
  }
  if (depth_ > 0) before_ = capture_();  // an open gesture goes on from the undone state
}

}  // namespace rotlab::ui
