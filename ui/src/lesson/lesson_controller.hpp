#pragma once
// LessonController (classroom mode): walks through a lesson's steps and puts each
// step's state into the one RotationModel. No widgets: the main window observes
// stepChanged() and shows the panes and editors the step asks for (visiblePanes(),
// visibleEditors()); the lesson view shows its text.
//
// What a step does to the model. A key the step leaves out keeps the value of the previous
// step, so a step's state is that of walking through steps 1..N without touching anything:
// goTo(N) (a jump, Home/End, previous, the start) starts from a fresh model (identity, ZXZ,
// no keyframes, slerp) and applies the keys of steps 1..N in order. next() applies only the
// new step's keys on top of the current state, so what the lecturer did on a step (dragged a
// slider, ...) carries over in everything the next step does not set. `play:` and the
// exercise belong to their own step only (its answer's numbers are hidden while the step is
// shown, RotationModel::hideAnswer); `panes:` too (empty: all four), while `editors:`
// holds until a later step names others.

#include <rotlab/ui/rotation_model.hpp>
#include <rotlab/ui/scene.hpp>

#include <rotlab/lesson/lesson.hpp>

#include <QObject>

#include <optional>
#include <vector>

namespace rotlab::ui {

class ExercisePanel;

class LessonController : public QObject {
  Q_OBJECT

 public:
  explicit LessonController(RotationModel& model, QObject* parent = nullptr);

  /// Takes a lesson (at least one step, as the parser guarantees) and goes to `step_number`
  /// (1-based). Throws InputError naming the number and the range if it is out of range.
  void setLesson(lesson::Lesson lesson, int step_number = 1);
  /// Throws InputError unless the lesson has steps and `step_number` is one of them.
  static void checkStepNumber(const lesson::Lesson& lesson, int step_number);
  bool hasLesson() const { return lesson_.has_value(); }
  const lesson::Lesson& lesson() const { return *lesson_; }
  int stepCount() const { return lesson_ ? static_cast<int>(lesson_->steps.size()) : 0; }
  /// The current step, 1-based (0 without a lesson).
  int stepNumber() const { return index_ + 1; }
  const lesson::Step& step() const { return lesson_->steps.at(static_cast<std::size_t>(index_)); }

  /// The exercise panel that takes each step's `exercise:` (optional).
  void setExercisePanel(ExercisePanel* panel) { exercise_panel_ = panel; }

  /// Panes to show for the current step (all four when the step names none).
  std::vector<Pane> visiblePanes() const;
  /// Editors to show: those of the latest step up to the current one that names editors
  /// (none before), plus the exercise panel when the step poses an exercise.
  std::vector<Editor> visibleEditors() const;

  /// Applies the state of steps 1..N to the model (see the file comment).
  static void applyStepState(RotationModel& model, const lesson::Lesson& lesson, int step_number);
  /// Applies one step's own keys on top of the model's current state.
  static void applyStepKeys(RotationModel& model, const lesson::Step& step);

 public slots:
  /// 1-based; out-of-range numbers are clamped (keys at the ends do nothing).
  void goTo(int step_number);
  void next();
  void previous();
  void first();
  void last();

 signals:
  /// The step changed (also when the same step is re-applied by goTo()).
  void stepChanged(int step_number);

 private:
  void finishStep();  // play, exercise, signal

  RotationModel& model_;
  std::optional<lesson::Lesson> lesson_;
  int index_ = -1;
  ExercisePanel* exercise_panel_ = nullptr;
  bool panel_posed_by_lesson_ = false;  // the panel's exercise is a step's (withdrawn on a step without one)
};

}  // namespace rotlab::ui
