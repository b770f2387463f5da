#include "lesson/lesson_controller.hpp"

#include "answer_hiding.hpp"
#include "exercise_panel.hpp"

#include <QString>
#include <QUndoStack>

#include <algorithm>
#include <string>

namespace rotlab::ui {

LessonController::LessonController(RotationModel& model, QObject* parent) : QObject(parent), model_(model) {}

void LessonController::checkStepNumber(const lesson::Lesson& lesson, int step_number) {
  const int count = static_cast<int>(lesson.steps.size());
  if (count == 0) throw InputError("the lesson has no steps");
  if (step_number < 1 || step_number > count)
    throw InputError("step " + std::to_string(step_number) + " is out of range: the lesson has steps 1 to " +
                     std::to_string(count));
}

void LessonController::setLesson(lesson::Lesson lesson, int step_number) {
  checkStepNumber(lesson, step_number);
  lesson_ = std::move(lesson);
  index_ = -1;
  goTo(step_number);
}

std::vector<Pane> LessonController::visiblePanes() const {
  if (!lesson_ || step().panes.empty())
    return {std::begin(kAllPanes), std::end(kAllPanes)};
  return step().panes;
}

std::vector<Editor> LessonController::visibleEditors() const {
  std::vector<Editor> editors;
  if (!lesson_) return editors;
  for (int i = index_; i >= 0; --i) {
    const auto& e = lesson_->steps[static_cast<std::size_t>(i)].editors;
    if (!e.empty()) {
      editors = e;
      break;
    }
  }
  if (step().exercise && std::find(editors.begin(), editors.end(), Editor::Exercise) == editors.end())
    editors.push_back(Editor::Exercise);
  return editors;
}

void LessonController::applyStepKeys(RotationModel& model, const lesson::Step& step) {
  // The order matters: the sequence before the rotation (so the Euler angles are extracted in
  // the step's sequence), the keyframes before the playhead, an explicit rotation last.
  if (step.sequence) model.setSequence(*step.sequence);
  if (!step.keyframes.empty()) {
    model.setKeyframes(step.keyframes);
    model.markKeyframesSaved("");  // the lesson's own set: nothing to save, closing does not ask
  }
  if (step.method) {
    model.setMethodChoice(*step.method);
  }
  if (step.playhead_u) model.setPlayheadU(*step.playhead_u);
  model.setStudiedMatrix(step.matrix ? step.matrix->matrix : Mat3(1.0));
  if (step.rotation) model.setRotation(*step.rotation);
  // The step's exercise is posed: its answer's numbers are hidden (on screen and in exports).
  if (step.exercise)
    model.hideAnswer(hiddenAnswerOf(*step.exercise));
  else
    model.clearHiddenAnswer();
}

void LessonController::applyStepState(RotationModel& model, const lesson::Lesson& lesson, int step_number) {
  model.pause();
  // A fresh model's state (the lesson starts from it).
  model.clearKeyframes();
  model.markKeyframesSaved("");
  model.setCompareAll(false);
  model.setMethod(InterpolationMethod::Slerp);
  model.setSequence(EulerSequence::parse("ZXZ"));
  model.setRotation(Rotation::identity());
  const int last = std::clamp(step_number, 1, static_cast<int>(lesson.steps.size()));
  for (int i = 0; i < last; ++i) applyStepKeys(model, lesson.steps[static_cast<std::size_t>(i)]);
}

void LessonController::goTo(int step_number) {
  if (!lesson_) return;
  index_ = std::clamp(step_number, 1, stepCount()) - 1;
  applyStepState(model_, *lesson_, index_ + 1);
  finishStep();
}

void LessonController::next() {
  if (!lesson_ || index_ + 1 >= stepCount()) return;
  ++index_;
  model_.pause();
  applyStepKeys(model_, step());
  finishStep();
}

void LessonController::previous() {
  if (!lesson_ || index_ <= 0) return;
  goTo(index_);  // index_ is the previous step's 1-based number
}

void LessonController::first() {
  if (lesson_ && index_ != 0) goTo(1);
}

void LessonController::last() {
  if (lesson_ && index_ != stepCount() - 1) goTo(stepCount());
}

void LessonController::finishStep() {
  // A step sets the scene; it is not the student's edit: each step starts a fresh history, so
  // Ctrl+Z undoes only what was done on this slide.
  model_.undoStack()->clear();
  const lesson::Step& s = step();
  if (s.play && model_.keyframes().size() >= 2) model_.play();
  if (exercise_panel_ != nullptr) {
    if (s.exercise) {
      exercise_panel_->setExercise(*s.exercise, tr("Lesson step %1: %2").arg(s.number).arg(QString::fromStdString(s.title)));
      panel_posed_by_lesson_ = true;
    } else if (panel_posed_by_lesson_) {
      exercise_panel_->clearExercise();  // the exercise belonged to its step
      panel_posed_by_lesson_ = false;
    } else {
      exercise_panel_->rehideAnswer();  // the student's own exercise stays posed
    }
  }
  emit stepChanged(index_ + 1);
}

}  // namespace rotlab::ui
