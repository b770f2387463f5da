#include "exercise_panel.hpp"

#include "answer_hiding.hpp"
#include "exercise_panel_text.hpp"
#include "rotation_model.hpp"

#include <rotlab/exercise/io.hpp>
#include <rotlab/interpolation.hpp>

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFrame>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QTextBrowser>
#include <QPushButton>
#include <QRandomGenerator>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <limits>

namespace rotlab::ui {

namespace {

constexpr int kRandomKindIndex = 0;  // first entry of the kind box
constexpr const char* kGreen = "#1b7a1b";
constexpr const char* kRed = "#b00020";

void setColoredText(QLabel* label, const QString& text, const char* color, bool bold) {
  label->setText(text);
  label->setStyleSheet(QStringLiteral("color:%1;%2").arg(QLatin1String(color),
                                                        bold ? QStringLiteral("font-weight:bold;") : QString()));
}

bool isOrientKind(const exercise::Exercise& e) { return e.kind() == exercise::Kind::OrientToAnswer; }

bool isEulerKind(exercise::Kind kind) {
  return kind == exercise::Kind::AxisAngleToEuler || kind == exercise::Kind::EulerToMatrix ||
         kind == exercise::Kind::MatrixToHeadPitchRoll;
}

}  // namespace

ExercisePanel::ExercisePanel(RotationModel& model, QWidget* parent) : QWidget(parent), model_(model) {
  auto* layout = new QVBoxLayout(this);
  layout->setSpacing(4);

  // --- pick or generate (one widget: a lesson, which poses its own exercises, hides it) ----
  picker_ = new QWidget(this);
  picker_->setObjectName(QStringLiteral("exercisePicker"));
  auto* pick = new QGridLayout(picker_);
  pick->setContentsMargins(0, 0, 0, 0);
  kind_ = new QComboBox(this);
  kind_->setObjectName(QStringLiteral("exerciseKind"));
  kind_->addItem(tr("Random kind"));
  for (exercise::Kind k : exercise::allKinds())
    kind_->addItem(QStringLiteral("%1. %2").arg(static_cast<int>(k)).arg(QString::fromStdString(exercise::kindTitle(k))),
                   static_cast<int>(k));
  kind_->setCurrentIndex(1);
  // As wide as the row beside New: the kinds' titles are long (the popup shows them whole).
  kind_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  kind_->setMinimumContentsLength(12);
  kind_->setToolTip(tr("The kind of exercise New (and practice mode) generates; \"Random kind\" picks one of "
                       "the thirteen from the seed"));
  auto* new_button = new QPushButton(tr("New"), this);
  new_button->setToolTip(tr("Generate a new exercise of the chosen kind with the seed below"));
  seed_ = new QSpinBox(this);
  seed_->setObjectName(QStringLiteral("exerciseSeed"));
  seed_->setRange(0, std::numeric_limits<int>::max());
  seed_->setValue(static_cast<int>(QRandomGenerator::global()->bounded(1, 100000)));
  seed_->setPrefix(tr("seed "));
  // Room for six digits, not for the largest seed (its box would widen the whole panel).
  seed_->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
  seed_->setMinimumWidth(seed_->fontMetrics().horizontalAdvance(tr("seed 000000")) + 40);
  seed_->setToolTip(tr("Seed of the next generated exercise: the same kind and seed give the same exercise "
                       "(tell a classmate the seed). Advances by one after each New."));
  // The kind and New on the first row, so that the kind's title shows whole at 1280 x 720; the
  // seed, the lecture's exercise and a teacher's file under them (the file's exercises on a row
  // of their own once one is open).
  pick->addWidget(kind_, 0, 0, 1, 3);
  pick->addWidget(new_button, 0, 3);
  pick->addWidget(seed_, 1, 0);

  auto* lecture_button = new QPushButton(tr("Lecture exercise"), this);
  lecture_button->setToolTip(tr("The lecture's question: the Euler angles of a rotation of 80° about "
                                "(1,1,1)/√3, in the sequence on the right"));
  sequence_ = new QComboBox(this);
  sequence_->setObjectName(QStringLiteral("exerciseSequence"));
  for (const EulerSequence& seq : EulerSequence::all()) sequence_->addItem(QString::fromStdString(seq.name()));
  sequence_->setCurrentText(QStringLiteral("ZXZ"));
  sequence_->setToolTip(tr("Euler sequence of the lecture exercise: UPPERCASE intrinsic (moving axes, "
                           "Z-X'-Z''), lowercase extrinsic (fixed axes)"));
  pick->addWidget(lecture_button, 1, 1);
  pick->addWidget(sequence_, 1, 2);

  auto* open_button = new QPushButton(tr("Open file..."), this);
  open_button->setToolTip(tr("Load a teacher's exercise file (JSON) and pick one of its exercises"));
  file_exercises_ = new QComboBox(this);
  file_exercises_->setObjectName(QStringLiteral("exerciseFileExercises"));
  file_exercises_->setEnabled(false);
  file_exercises_->hide();  // until a file is open: an empty box names nothing
  file_exercises_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  file_exercises_->setMinimumContentsLength(5);
  file_exercises_->setToolTip(tr("The exercises of the opened file"));
  pick->addWidget(open_button, 1, 3);
  pick->addWidget(file_exercises_, 2, 0, 1, 4);
  pick->setColumnStretch(1, 1);
  layout->addWidget(picker_);

  origin_ = new QLabel(tr("No exercise yet: press New, Lecture exercise or open a file."), this);
  origin_->setObjectName(QStringLiteral("exerciseOrigin"));
  origin_->setWordWrap(true);
  origin_->setStyleSheet(QStringLiteral("color:gray;"));
  origin_->setToolTip(tr("Where the current exercise came from (kind and seed, or file and id)"));
  auto* origin_row = new QHBoxLayout;
  origin_row->addWidget(origin_, 1);
  layout->addLayout(origin_row);

  // --- the question -----------------------------------------------------------------------
  statement_ = new QLabel(this);
  statement_->setObjectName(QStringLiteral("exerciseStatement"));
  statement_->setTextFormat(Qt::RichText);
  statement_->setWordWrap(true);
  statement_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  statement_->setFrameShape(QFrame::StyledPanel);
  statement_->setMargin(6);
  statement_->setMinimumHeight(60);
  statement_->setToolTip(tr("The question"));
  layout->addWidget(statement_);

  // --- the answer -------------------------------------------------------------------------
  auto* answer_row = new QHBoxLayout;
  answer_ = new QLineEdit(this);
  answer_->setObjectName(QStringLiteral("exerciseAnswer"));
  answer_->setClearButtonEnabled(true);
  answer_->setToolTip(tr("Type your answer as the grey text says: plain numbers separated by commas; "
                         "angles in degrees unless the exercise says radians (or write 'rad'). Enter checks."));
  check_button_ = new QPushButton(tr("Check"), this);
  check_button_->setObjectName(QStringLiteral("exerciseCheck"));
  check_button_->setToolTip(tr("Check the answer (Enter): verdict, and what went wrong if it is wrong"));
  check_button_->setDefault(true);
  answer_row->addWidget(answer_, 1);
  answer_row->addWidget(check_button_);
  layout->addLayout(answer_row);
  answer_error_ = new QLabel(this);
  answer_error_->setObjectName(QStringLiteral("exerciseAnswerError"));
  answer_error_->setWordWrap(true);
  answer_error_->setStyleSheet(QStringLiteral("color:%1;").arg(QLatin1String(kRed)));
  answer_error_->setToolTip(tr("Why the answer could not be read (not counted as an attempt)"));
  answer_error_->hide();
  layout->addWidget(answer_error_);

  verdict_label_ = new QLabel(this);
  verdict_label_->setObjectName(QStringLiteral("exerciseVerdict"));
  verdict_label_->setWordWrap(true);
  verdict_label_->setToolTip(tr("The verdict on the last answer checked"));
  layout->addWidget(verdict_label_);
  details_ = new QLabel(this);
  details_->setObjectName(QStringLiteral("exerciseDetails"));
  details_->setTextFormat(Qt::RichText);
  details_->setWordWrap(true);
  details_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  details_->setToolTip(tr("Remarks, the typical mistake that explains a wrong answer (with the lecture's "
                          "equation), how far off it is, and a hint"));
  layout->addWidget(details_);
  verdict_label_->hide();  // shown once there is a verdict
  details_->hide();

  // --- solution and practice --------------------------------------------------------------
  solution_button_ = new QPushButton(tr("Show solution"), this);
  solution_button_->setObjectName(QStringLiteral("exerciseShowSolution"));
  solution_button_->setToolTip(tr("The worked solution step by step, animated in the panes (Euler angles: the "
                                  "three rotations one after the other on the gimbal). Press again to replay."));
  skip_button_ = new QPushButton(tr("Skip"), this);
  skip_button_->setObjectName(QStringLiteral("exerciseSkip"));
  skip_button_->setToolTip(tr("Practice mode: give up on this one (counts as not solved) and get the next"));
  practice_ = new QCheckBox(tr("Practice mode"), this);
  practice_->setObjectName(QStringLiteral("exercisePractice"));
  practice_->setToolTip(tr("After each correct answer (or Skip) a new random exercise of the chosen kind is "
                           "served, and the score is kept"));
  // Compact for an 800-px screen: Show solution beside Check, practice mode beside the origin.
  answer_row->addWidget(solution_button_);
  origin_row->addWidget(practice_);
  origin_row->addWidget(skip_button_);
  score_ = new QLabel(this);
  score_->setObjectName(QStringLiteral("exerciseScore"));
  score_->setToolTip(tr("Exercises solved at the first try without looking at the solution, of those done"));
  score_->hide();
  layout->addWidget(score_);

  stage_label_ = new QLabel(this);
  stage_label_->setObjectName(QStringLiteral("exerciseStage"));
  stage_label_->setTextFormat(Qt::RichText);
  stage_label_->setToolTip(tr("The rotation the panes are showing now"));
  stage_label_->hide();
  layout->addWidget(stage_label_);
  // Typeset like the lesson (exercise_panel_text.hpp); lines wrap, never inside a formula's brackets.
  solution_text_ = new QTextBrowser(this);
  solution_text_->setObjectName(QStringLiteral("exerciseSolution"));
  solution_text_->setReadOnly(true);
  solution_text_->setPlaceholderText(tr("Show solution writes the worked steps here."));
  solution_text_->setToolTip(tr("The worked solution, with the lecture's equations"));
  // Three lines at least, and whatever height the panel has left (the text scrolls, the panel
  // does not): its size hint must not make the panel's scroll area scroll.
  solution_text_->setMinimumHeight(3 * solution_text_->fontMetrics().lineSpacing() + 8);
  solution_text_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Ignored);
  solution_text_->hide();  // until Show solution: keeps the panel short in a small dock
  layout->addWidget(solution_text_, 10);
  layout->addStretch(1);  // extra height below the last line, not between the lines

  connect(new_button, &QPushButton::clicked, this, &ExercisePanel::newExercise);
  connect(lecture_button, &QPushButton::clicked, this, &ExercisePanel::lectureExercise);
  connect(open_button, &QPushButton::clicked, this, &ExercisePanel::openExerciseFileDialog);
  connect(file_exercises_, &QComboBox::activated, this, &ExercisePanel::pickFileExercise);
  connect(answer_, &QLineEdit::returnPressed, this, &ExercisePanel::checkAnswer);
  connect(answer_, &QLineEdit::textEdited, this, [this] { answer_error_->hide(); });
  connect(check_button_, &QPushButton::clicked, this, &ExercisePanel::checkAnswer);
  connect(solution_button_, &QPushButton::clicked, this, &ExercisePanel::showSolution);
  connect(skip_button_, &QPushButton::clicked, this, &ExercisePanel::skip);
  connect(practice_, &QCheckBox::toggled, this, &ExercisePanel::refreshScore);

  connect(&model_, &RotationModel::changed, this, &ExercisePanel::showStageLabel);

  check_button_->setEnabled(false);
  solution_button_->setEnabled(false);
  refreshScore();
}

ExercisePanel::~ExercisePanel() = default;

// --- pick or generate ----------------------------------------------------------------------

std::uint64_t ExercisePanel::takeSeed() {
  const auto seed = static_cast<std::uint64_t>(seed_->value());
  seed_->setValue(seed_->value() < seed_->maximum() ? seed_->value() + 1 : 0);
  return seed;
}

void ExercisePanel::newExercise() {
  const std::uint64_t seed = takeSeed();
  const std::optional<exercise::Kind> chosen =
      kind_->currentIndex() == kRandomKindIndex ? std::nullopt
                                                : std::optional(static_cast<exercise::Kind>(kind_->currentData().toInt()));
  const exercise::Kind kind = exercise::PracticeSession::kindFor(chosen, seed);
  try {
    poseInTheExplorer(exercise::generate(kind, seed, std::to_string(seed)),
                tr("Generated: %1, seed %2").arg(QString::fromStdString(exercise::kindTitle(kind))).arg(seed));
  } catch (const std::exception& e) {
    // Not expected (generators pose valid exercises), but never let it escape a slot.
    emit statusMessage(tr("Could not generate an exercise: %1").arg(QString::fromUtf8(e.what())));
  }
}

void ExercisePanel::lectureExercise() {
  const std::string name = sequence_->currentText().toStdString();
  const EulerSequence seq = EulerSequence::parse(name);
  poseInTheExplorer(exercise::lectureEulerExercise(seq),
              tr("The lecture's exercise, sequence %1").arg(QString::fromStdString(name)));
}

void ExercisePanel::openExerciseFile(const QString& path) {
  std::vector<exercise::Exercise> list = exercise::loadExerciseFile(path.toStdString()).exercises;
  for (const auto& e : list) exercise::validate(e);
  if (list.empty()) throw InputError(tr("%1 holds no exercises").arg(path).toStdString());
  file_list_ = std::move(list);
  file_name_ = QFileInfo(path).fileName();
  file_exercises_->clear();
  for (const auto& e : file_list_) {
    const std::string title = e.title.empty() ? exercise::kindTitle(e.kind()) : e.title;
    file_exercises_->addItem(QStringLiteral("%1 \u2014 %2").arg(QString::fromStdString(e.id), QString::fromStdString(title)));
    file_exercises_->setItemData(file_exercises_->count() - 1, QString::fromStdString(title), Qt::ToolTipRole);
  }
  file_exercises_->setEnabled(true);
  file_exercises_->show();
  file_exercises_->setCurrentIndex(0);
  pickFileExercise(0);
  emit statusMessage(tr("%1: %2 exercises").arg(file_name_).arg(file_list_.size()));
}

void ExercisePanel::openExerciseFileDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open exercise file"), QString(),
                                                    tr("Exercise files (*.json);;All files (*)"));
  if (path.isEmpty()) return;
  try {
    openExerciseFile(path);
  } catch (const Error& e) {
    const QString message = QString::fromUtf8(e.what());
    QMessageBox::warning(this, tr("Cannot open exercise file"), message);
    emit statusMessage(message);
  }
}

void ExercisePanel::pickFileExercise(int index) {
  if (index < 0 || index >= static_cast<int>(file_list_.size())) return;
  const auto& e = file_list_[static_cast<std::size_t>(index)];
  poseInTheExplorer(e, tr("%1, exercise %2").arg(file_name_, QString::fromStdString(e.id)));
}

void ExercisePanel::poseInTheExplorer(const exercise::Exercise& e, const QString& origin) {
  if (!setExercise(e, origin) || !key_->rotation) return;
  // The panes show the rotation the question gives (its answer's numbers hidden), unless that
  // rotation is itself the answer.
  if (!hiddenAnswerOf(e).hidesEveryForm() && !isOrientKind(e)) model_.setRotation(*key_->rotation);
}

bool ExercisePanel::setExercise(const exercise::Exercise& e, const QString& origin) {
  exercise::Key key;
  try {
    key = exercise::solve(e);
  } catch (const std::exception& error) {
    // solve() validates: an exercise that cannot be posed is refused, the current one stays.
    emit statusMessage(tr("Cannot pose this exercise: %1").arg(QString::fromUtf8(error.what())));
    return false;
  }
  stopAnimation();
  exercise_ = e;
  key_ = std::move(key);
  verdict_.reset();
  revealed_ = false;
  session_.posed();
  model_.hideAnswer(hiddenAnswerOf(e));
  // Orient to answer: the student turns the aircraft from the identity, never from the key.
  if (isOrientKind(e)) model_.setRotation(Rotation());

  const exercise::Statement st = exercise::statement(e);
  origin_->setText(origin);
  statement_->setText(statementHtml(st));
  answer_->clear();
  answer_->setPlaceholderText(isOrientKind(e) ? tr("drag the aircraft, then Check (or type a rotation)")
                                              : QString::fromStdString(st.answer_format));
  answer_->setToolTip(tr("Answer: %1. Enter checks.").arg(QString::fromStdString(st.answer_format)));
  clearFeedback();
  solution_text_->clear();
  solution_text_->hide();
  stage_label_->clear();
  stage_label_->hide();
  check_button_->setEnabled(true);
  solution_button_->setEnabled(true);
  answer_->setFocus();
  return true;
}

void ExercisePanel::clearExercise() {
  stopAnimation();
  exercise_.reset();
  key_.reset();
  verdict_.reset();
  revealed_ = false;
  model_.clearHiddenAnswer();
  origin_->setText(tr("No exercise yet: press New, Lecture exercise or open a file."));
  statement_->clear();
  answer_->clear();
  answer_->setPlaceholderText(QString());
  clearFeedback();
  solution_text_->clear();
  solution_text_->hide();
  stage_label_->clear();
  stage_label_->hide();
  check_button_->setEnabled(false);
  solution_button_->setEnabled(false);
}

void ExercisePanel::rehideAnswer() {
  if (exercise_ && !revealed_) model_.hideAnswer(hiddenAnswerOf(*exercise_));
}

void ExercisePanel::clearFeedback() {
  answer_error_->hide();
  answer_error_->clear();
  verdict_label_->clear();
  verdict_label_->hide();
  details_->clear();
  details_->hide();
}

// --- check ---------------------------------------------------------------------------------

bool ExercisePanel::checkAnswer() {
  if (!exercise_) return false;
  std::string text = answer_->text().trimmed().toStdString();
  // Orient to answer: an empty line checks the orientation the aircraft has now.
  if (text.empty() && isOrientKind(*exercise_)) text = formatRotation(model_.rotation(), RotationForm::Quaternion);
  if (text.empty()) {
    answer_error_->setText(tr("Type an answer first: %1").arg(answer_->placeholderText()));
    answer_error_->show();
    return false;
  }
  exercise::Verdict v;
  try {
    v = exercise::check(*exercise_, *key_, text);
  } catch (const std::exception& e) {
    // AnswerError (unreadable numbers, wrong count, unknown word): not an attempt.
    answer_error_->setText(QString::fromUtf8(e.what()));
    answer_error_->show();
    return false;
  }
  answer_error_->hide();
  verdict_ = v;
  session_.answered(v.correct);
  if (v.correct) {
    revealed_ = true;
    model_.revealAnswer();
  }

  QString line = QString::fromStdString(exercise::verdictLine(v));
  if (!line.isEmpty()) line[0] = line[0].toUpper();
  setColoredText(verdict_label_, (v.correct ? QStringLiteral("\u2714 ") : QStringLiteral("\u2718 ")) + line,
                 v.correct ? kGreen : kRed, true);

  QStringList parts;
  for (const auto& note : v.notes)
    parts << QStringLiteral("<span style='color:%1'>%2</span>").arg(QLatin1String(kGreen), plainTextHtml(note));
  if (v.diagnosis) {
    const auto& d = *v.diagnosis;
    // The verdict line above already names the mistake; repeat the title only if it does not.
    const QString title = QString::fromUtf8(exercise::info(d.mistake).title);
    const QString lead = line.contains(title, Qt::CaseInsensitive) ? QString()
                                                                   : QStringLiteral("<b>%1</b>: ").arg(title.toHtmlEscaped());
    std::string plain = d.explanation;
    if (!plain.empty()) plain[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(plain[0])));
    const QString explanation = typesetExerciseText(plain);
    parts << QStringLiteral("%1%2<br><i>%3</i>").arg(lead, explanation, typesetExerciseText(d.equation));
  }
  if (!v.correct && !v.error_text.empty()) parts << plainTextHtml(v.error_text);
  if (!v.correct && !v.hint.empty()) parts << QStringLiteral("Hint: %1").arg(typesetExerciseText(v.hint));
  details_->setText(parts.join(QStringLiteral("<br>")));
  details_->setVisible(!parts.isEmpty());
  verdict_label_->show();

  refreshScore();
  emit statusMessage(line);

  if (v.correct && practice_->isChecked()) {
    // Serve the next one; the verdict on this one stays visible above the new question.
    const QString previous = verdict_label_->text();
    const QString previous_details = details_->text();
    newExercise();
    setColoredText(verdict_label_, tr("%1 \u2014 here is the next one.").arg(previous), kGreen, true);
    details_->setText(previous_details);
    details_->setVisible(!previous_details.isEmpty());
    verdict_label_->show();
  }
  return true;
}

void ExercisePanel::skip() {
  session_.skipped();
  refreshScore();
  newExercise();
}

int ExercisePanel::questionBottomPx() const {
  const int answer_bottom = answer_->mapTo(this, QPoint(0, answer_->height())).y();
  const int check_bottom = check_button_->mapTo(this, QPoint(0, check_button_->height())).y();
  return std::max(answer_bottom, check_bottom) + layout()->contentsMargins().bottom();
}

void ExercisePanel::setPickerVisible(bool visible) {
  picker_->setVisible(visible);
  practice_->setVisible(visible);
  origin_->setVisible(visible);  // "Lesson step N: ..." repeats the slide's title
  // A lesson's exercises are its own: while the picker is hidden the explorer's exercise is
  // put aside, practice mode is off and the score starts at nothing; when the picker shows
  // again the lesson's last exercise goes and the explorer's comes back as it was posed, with
  // its score (its answer line and verdict start afresh).
  if (!visible && explorer_practice_ == std::nullopt) {
    explorer_practice_ = ExplorerPractice{practice_->isChecked(), session_, exercise_, origin_->text()};
    practice_->setChecked(false);
    clearExercise();
    session_ = {};
  } else if (visible && explorer_practice_) {
    ExplorerPractice back = std::move(*explorer_practice_);
    explorer_practice_.reset();
    clearExercise();
    if (back.exercise) setExercise(*back.exercise, back.origin);
    session_ = back.session;  // after setExercise: the explorer's attempt at it goes on
    practice_->setChecked(back.practising);
  }
  refreshScore();
}

void ExercisePanel::refreshScore() {
  skip_button_->setVisible(practice_->isChecked());
  score_->setVisible(practice_->isChecked() || session_.doneCount() > 0);
  if (session_.doneCount() == 0) {
    score_->setText(tr("Score: nothing done yet"));
    return;
  }
  score_->setText(tr("Score: %1 of %2 correct at the first try").arg(session_.correctCount()).arg(session_.doneCount()));
}

// --- solution and its animation ------------------------------------------------------------

void ExercisePanel::showSolution() {
  if (!exercise_) return;
  exercise::Solution s;
  try {
    s = exercise::solveStepByStep(*exercise_);
  } catch (const std::exception& e) {
    emit statusMessage(tr("No solution: %1").arg(QString::fromUtf8(e.what())));
    return;
  }
  session_.solutionShown();
  revealed_ = true;
  model_.revealAnswer();
  solution_text_->setHtml(solutionHtml(s));
  solution_text_->show();
  stage_label_->show();

  stopAnimation();
  anim_labels_ = s.stage_labels;
  ring_by_ring_ = false;
  if (s.stages.empty()) {
    stage_label_->setText(tr("Nothing to animate for this kind of exercise."));
    return;
  }
  std::vector<AnimationStage> stages;
  for (const Rotation& to : s.stages) stages.push_back({to, std::nullopt});
  anim_labels_.resize(stages.size());

  // Euler exercises: the three rotations one after the other, so the gimbal of the exercise's
  // sequence turns one ring at a time. Stage k has the first k angles (eq. (6): for the moving
  // axes R = R1 R2 R3); used only when these agree with the engine's stages.
  std::optional<EulerSequence> seq;
  EulerAnglesRad angles_rad{0.0, 0.0, 0.0};
  if (exercise_->kind() == exercise::Kind::EulerToMatrix) {
    seq = exercise_->as<exercise::EulerToMatrix>().sequence;
    angles_rad = exercise_->as<exercise::EulerToMatrix>().angles_rad;
  } else if (isEulerKind(exercise_->kind()) && key_->sequence && key_->values.size() == 3) {
    const double to_rad = exercise_->radians ? 1.0 : std::numbers::pi / 180.0;
    seq = *key_->sequence;
    angles_rad = {key_->values[0] * to_rad, key_->values[1] * to_rad, key_->values[2] * to_rad};
  }
  if (seq && s.stages.size() == 3) {
    EulerAnglesRad a{0.0, 0.0, 0.0};
    bool agrees = true;
    for (std::size_t k = 0; k < 3; ++k) {
      a[k] = angles_rad[k];
      stages[k].euler_angles_rad = a;
      agrees = agrees && angularDistance(Rotation::fromEuler(*seq, a).quaternion(), s.stages[k].quaternion()) < 1e-7;
    }
    ring_by_ring_ = agrees;
    if (!agrees)
      for (AnimationStage& stage : stages) stage.euler_angles_rad.reset();
  }
  animation_ours_ = true;
  model_.playStages(std::move(stages), kStageSeconds, ring_by_ring_ ? seq : std::nullopt);
}

bool ExercisePanel::isAnimating() const { return animation_ours_ && model_.isPlayingStages(); }

void ExercisePanel::stopAnimation() {
  if (isAnimating()) model_.stopStages();
  animation_ours_ = false;
}

void ExercisePanel::showStageLabel() {
  if (!animation_ours_) return;
  const RotationModel::StageProgress progress = model_.stageProgress();
  if (progress.stage_index < 0 || progress.stage_count != static_cast<int>(anim_labels_.size())) return;
  stage_label_->setText(tr("Step %1 of %2: %3%4")
                            .arg(progress.stage_index + 1)
                            .arg(progress.stage_count)
                            .arg(typesetExerciseText(anim_labels_[static_cast<std::size_t>(progress.stage_index)]))
                            .arg(progress.finished ? tr(" (done)") : QString()));
}

}  // namespace rotlab::ui
