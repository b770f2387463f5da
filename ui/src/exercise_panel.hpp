#pragma once
// ExercisePanel: pick or generate an exercise, type the answer, Check -> verdict and diagnosis in
// the lecture's words; "Show solution" prints the worked steps and animates the solution's
// stages in the panes (Euler exercises: the three rotations one after the other, with the
// model's sequence set to the exercise's so the gimbal shows them); a practice mode serves a new
// exercise after each correct answer (or Skip) and shows the score of its
// exercise::PracticeSession. Plain Qt widgets on the model and lib/exercise; no VTK.
// While its exercise is posed, the model hides the answer's numbers everywhere
// (RotationModel::hideAnswer, answer_hiding.hpp) until a correct Check or Show solution.
//
// Its widgets have object names (tests find them with findChild): exerciseKind, exerciseSeed,
// exerciseSequence, exerciseFileExercises, exerciseOrigin, exerciseStatement, exerciseAnswer,
// exerciseAnswerError, exerciseVerdict, exerciseDetails, exerciseScore, exerciseStage,
// exerciseSolution, exerciseCheck, exerciseShowSolution, exerciseSkip, exercisePractice.

#include <rotlab/exercise/check.hpp>
#include <rotlab/exercise/exercise.hpp>
#include <rotlab/exercise/practice.hpp>
#include <rotlab/exercise/solution.hpp>

#include <QWidget>

#include <cstdint>
#include <optional>
#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QTextBrowser;
class QPushButton;
class QSpinBox;

namespace rotlab::ui {

class RotationModel;

class ExercisePanel : public QWidget {
  Q_OBJECT

 public:
  explicit ExercisePanel(RotationModel& model, QWidget* parent = nullptr);
  ~ExercisePanel() override;

  /// Seconds each stage of the solution animation takes.
  static constexpr double kStageSeconds = 1.0;

  // --- actions (the buttons call these; tests too) --------------------------------------
  /// Generates an exercise of the selected kind (or a random kind) with the seed in the seed
  /// box, then advances the seed box by one.
  void newExercise();
  /// The lecture's "80 deg about (1,1,1)/sqrt(3)" in the selected sequence.
  void lectureExercise();
  /// Loads an exercise file and shows its first exercise. Throws InputError (naming the file
  /// and line) or IoError when it cannot, with nothing changed.
  void openExerciseFile(const QString& path);
  /// Poses the exercise (solving it once); `origin` says where it came from. The rotation shown
  /// stays (a lesson's step sets its own). False, with a status message and the current
  /// exercise kept, when it cannot be posed.
  bool setExercise(const exercise::Exercise& exercise, const QString& origin);
  /// Checks the answer line. False when there is no exercise or the answer is unreadable (then
  /// the message is shown next to the field and no attempt is counted). Orient to answer (kind
  /// 13): an empty line checks the aircraft's current orientation (posing it resets the
  /// aircraft to the identity).
  bool checkAnswer();
  /// Shows the worked solution and starts the animation of its stages.
  void showSolution();
  /// Practice mode: counts the exercise as not solved and serves the next one.
  void skip();
  /// No exercise any more (a lesson moved on from the step that posed it): the panel is empty
  /// and the model hides nothing.
  void clearExercise();
  /// Poses the current exercise's hidden answer in the model again unless it was revealed
  /// (after something else, e.g. a lesson step, changed what the model hides).
  void rehideAnswer();
  /// The answer was checked correct or the solution shown.
  bool answerRevealed() const { return revealed_; }

  // --- state, for tests -----------------------------------------------------------------
  bool hasExercise() const { return exercise_.has_value(); }
  const exercise::Exercise& currentExercise() const { return *exercise_; }
  const exercise::Key& currentKey() const { return *key_; }
  const std::optional<exercise::Verdict>& lastVerdict() const { return verdict_; }
  /// The model plays this panel's solution animation (its clock drives it: advanceClock).
  bool isAnimating() const;
  /// The running (or last) solution animation turns the Euler angles one at a time (kinds 1-3).
  bool animatesRingByRing() const { return ring_by_ring_; }
  /// Shows or hides the controls that pick or generate an exercise (kind, seed, New, Lecture
  /// exercise, Open file), practice mode and the line naming where the exercise comes from: a
  /// lesson poses its own exercises (its slide names them) and hides them. Practice mode is off
  /// while they are hidden and comes back as it was.
  void setPickerVisible(bool visible);
  bool pickerVisible() const { return !picker_->isHidden(); }
  /// The height the panel needs to show everything down to its answer line and Check (the
  /// question above them included), as laid out now.
  int questionBottomPx() const;
  /// The score of this panel's exercises (each New, file pick, practice step is one posed).
  const exercise::PracticeSession& session() const { return session_; }

 signals:
  void statusMessage(const QString& message);

 private:
  // setExercise, then the panes on the rotation the question gives (New, Lecture exercise, a
  // file's exercise).
  void poseInTheExplorer(const exercise::Exercise& exercise, const QString& origin);
  void openExerciseFileDialog();
  void pickFileExercise(int index);
  void refreshScore();
  void clearFeedback();
  void stopAnimation();
  void showStageLabel();
  std::uint64_t takeSeed();

  RotationModel& model_;
  std::optional<exercise::Exercise> exercise_;
  std::optional<exercise::Key> key_;
  std::optional<exercise::Verdict> verdict_;
  bool revealed_ = false;
  std::vector<exercise::Exercise> file_list_;
  QString file_name_;

  exercise::PracticeSession session_;

  // The solution animation the model plays (kStageSeconds a stage): its stages' labels, and
  // whether it is this panel's (the model may play another's) and turns ring by ring.
  std::vector<std::string> anim_labels_;
  bool animation_ours_ = false;
  bool ring_by_ring_ = false;

  QWidget* picker_;
  // The explorer's exercise, practice mode and score while a lesson (picker hidden) poses and
  // scores its own.
  struct ExplorerPractice {
    bool practising;
    exercise::PracticeSession session;
    std::optional<exercise::Exercise> exercise;
    QString origin;
  };
  std::optional<ExplorerPractice> explorer_practice_;
  QComboBox* kind_;
  QSpinBox* seed_;
  QComboBox* sequence_;
  QComboBox* file_exercises_;
  QLabel* origin_;
  QLabel* statement_;
  QLineEdit* answer_;
  QLabel* answer_error_;
  QLabel* verdict_label_;
  QLabel* details_;
  QLabel* score_;
  QLabel* stage_label_;
  QTextBrowser* solution_text_;
  QPushButton* check_button_;
  QPushButton* solution_button_;
  QPushButton* skip_button_;
  QCheckBox* practice_;
};

}  // namespace rotlab::ui
