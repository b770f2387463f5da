// While an exercise is posed, no visible text of the window - labels, fields, spin boxes, lists,
// tooltips, the status bar, the title, and every text actor of every pane - shows a number of
// its answer key, for every exercise step of the shipped lecture, for every kind in the
// Exercise panel and in practice mode; once the answer is checked correct or the solution
// shown, the numbers are there (so the search can find them). The exported lesson pictures
// are read back with tesseract: no key number on an exercise step, and at least one once the
// answer is revealed (the OCR reads numbers, the check is not vacuous).
//
// The numbers searched for are the key's values (exercise::solve, the engine's public API) and,
// for the kinds whose answer may be given in any form, the key rotation's axis, angle,
// quaternion, matrix and Euler angles computed here from it; each rounded to 1 to 5 decimals
// (the panes print 1 or 3, the editors 3 to 5), with and without the degree sign. Left out:
// numbers the student is given (in the question or the step's text), near 0 or 1, and
// roundings with one significant digit ("0.5", "0.50") unless of a whole number ("8.00").
#include "gui_test_support.hpp"
#include "../../common/sanitized_build.hpp"

#include "exercise_panel.hpp"
#include "lesson/classroom_mode.hpp"
#include "lesson/lesson_controller.hpp"
#include "lesson/lesson_export.hpp"
#include <rotlab/ui/main_window.hpp>
#include <rotlab/ui/pane_widget.hpp>
#include <rotlab/ui/rotation_model.hpp>
#include <rotlab/ui/scene.hpp>

#include <rotlab/exercise/exercise.hpp>
#include <rotlab/lesson/lesson.hpp>

#include <QAbstractSpinBox>
#include <QCheckBox>
#include <QSpinBox>
#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <QTextDocumentFragment>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>
#include <string>
#include <vector>

namespace rotlab::ui {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

std::filesystem::path shippedLesson() {
  std::filesystem::path p = lesson::shippedLessonPath(QCoreApplication::applicationDirPath().toStdString());
  if (p.empty()) p = std::filesystem::path(ROTLAB_TEST_SOURCE_DIR) / "lessons" / "lecture.md";
  return p;
}

QString plain(const QString& text) {
  return Qt::mightBeRichText(text) ? QTextDocumentFragment::fromHtml(text).toPlainText() : text;
}

/// The magnitude rounded to `decimals`, as printf does (the program's formatting rounds the same).
QString rounded(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(value));
  return QString::fromLatin1(buf);
}

/// Significant digits of a rounding, trailing zeros of the decimals not counted: "0.50" 1, "40.0" 2.
int significantDigits(const QString& token) {
  QString digits = token;
  if (digits.contains(QLatin1Char('.')))
    while (digits.endsWith(QLatin1Char('0'))) digits.chop(1);
  digits.remove(QLatin1Char('.'));
  while (digits.startsWith(QLatin1Char('0'))) digits.remove(0, 1);
  return static_cast<int>(digits.size());
}

/// The key's numbers as the program could print them (see the file comment).
struct KeyNumbers {
  std::set<QString> tokens;  // e.g. "70.9", "70.85", "70.851", and "70.9°" ...
  QString describe() const {
    QStringList list(tokens.begin(), tokens.end());
    return list.join(QStringLiteral(" "));
  }
  /// One pattern for all: a token not inside a longer number ("-70.9" matches, "170.9" and
  /// "70.95" do not).
  QRegularExpression pattern() const {
    QStringList escaped;
    for (const QString& t : tokens) escaped << QRegularExpression::escape(t);
    return QRegularExpression(QStringLiteral("(?<![0-9.])(%1)(?![0-9])").arg(escaped.join(QLatin1Char('|'))));
  }
};

void addValue(KeyNumbers& numbers, double value, const QString& given) {
  if (!std::isfinite(value) || std::abs(value) < 0.05 || std::abs(std::abs(value) - 1.0) < 1e-6) return;
  const bool whole = std::abs(value - std::round(value)) < 1e-9;
  for (int decimals : {1, 2, 3, 4, 5}) {
    const QString token = rounded(value, decimals);
    if (significantDigits(token) < 2 && !(whole && decimals >= 2)) continue;
    const QRegularExpression in_given(QStringLiteral("(?<![0-9.])%1(?![0-9])").arg(QRegularExpression::escape(token)));
    if (in_given.match(given).hasMatch()) continue;  // the student is given it
    numbers.tokens.insert(token);
    numbers.tokens.insert(token + QStringLiteral("\u00b0"));
  }
}

/// The numbers of a rotation in every form the explorer shows (for answers in any form).
void addRotation(KeyNumbers& numbers, const Rotation& rotation, const QString& given) {
  const Quaternion q = rotation.quaternion();
  const double w = std::clamp(std::abs(q.w), 0.0, 1.0);
  const double angle_rad = 2.0 * std::acos(w);
  const double s = std::sqrt(std::max(0.0, 1.0 - w * w));
  addValue(numbers, angle_rad * kRadToDeg, given);
  for (double c : {q.w, q.x, q.y, q.z}) addValue(numbers, c, given);
  if (s > 1e-9)
    for (double c : {q.x, q.y, q.z}) addValue(numbers, c / s, given);
  // The matrix of eq. (25)-(26), from the quaternion.
  const double x = q.x, y = q.y, z = q.z, ww = q.w;
  const double m[9] = {1 - 2 * (y * y + z * z), 2 * (x * y - ww * z),   2 * (x * z + ww * y),
                       2 * (x * y + ww * z),   1 - 2 * (x * x + z * z), 2 * (y * z - ww * x),
                       2 * (x * z - ww * y),   2 * (y * z + ww * x),   1 - 2 * (x * x + y * y)};
  for (double e : m) addValue(numbers, e, given);
  // Z-X-Z angles (the explorer's default sequence) and Z-Y-X (the aircraft pane), eq. (6).
  addValue(numbers, std::atan2(m[2], -m[5]) * kRadToDeg, given);
  addValue(numbers, std::acos(std::clamp(m[8], -1.0, 1.0)) * kRadToDeg, given);
  addValue(numbers, std::atan2(m[6], m[7]) * kRadToDeg, given);
  addValue(numbers, std::atan2(m[3], m[0]) * kRadToDeg, given);
  addValue(numbers, std::asin(std::clamp(-m[6], -1.0, 1.0)) * kRadToDeg, given);
  addValue(numbers, std::atan2(m[7], m[8]) * kRadToDeg, given);
}

QString givenText(const exercise::Exercise& e, const QString& step_text) {
  const exercise::Statement st = exercise::statement(e);
  QString given = QString::fromStdString(st.title + "\n" + st.text + "\n" + st.answer_format) + "\n" + step_text;
  for (const auto& row : st.matrix)
    for (const auto& entry : row) given += QString::fromStdString(" " + entry);
  return given.replace(QChar(0x2212), QLatin1Char('-'));
}

KeyNumbers keyNumbers(const exercise::Exercise& e, const QString& step_text = {}) {
  const QString given = givenText(e, step_text);
  const exercise::Key key = exercise::solve(e);
  KeyNumbers numbers;
  for (double v : key.values) addValue(numbers, v, given);
  if (key.alternative)
    for (double v : *key.alternative) addValue(numbers, v, given);
  const exercise::Kind kind = e.kind();
  if ((kind == exercise::Kind::Compose || kind == exercise::Kind::VectorOntoVector || kind == exercise::Kind::Slerp) &&
      key.rotation)
    addRotation(numbers, *key.rotation, given);
  return numbers;
}

/// Every text the window shows now or behind a tab: every widget's (visible or not: a click
/// on a tab shows it), tooltips, the status bar, the title, and the text actors of the visible
/// panes. `skip` (e.g. the exercise panel) left out.
QStringList visibleTexts(const MainWindow& window, const QWidget* skip = nullptr) {
  QStringList texts{window.windowTitle(), window.statusBar()->currentMessage()};
  for (const QWidget* w : window.findChildren<QWidget*>()) {
    if (skip != nullptr && (w == skip || skip->isAncestorOf(w))) continue;
    texts << w->toolTip();
    if (const auto* label = qobject_cast<const QLabel*>(w)) texts << plain(label->text());
    if (const auto* line = qobject_cast<const QLineEdit*>(w)) texts << line->text() << line->placeholderText();
    if (const auto* spin = qobject_cast<const QAbstractSpinBox*>(w)) texts << spin->text();
    if (const auto* edit = qobject_cast<const QPlainTextEdit*>(w)) texts << edit->toPlainText();
    if (const auto* browser = qobject_cast<const QTextEdit*>(w)) texts << browser->toPlainText();
    if (const auto* combo = qobject_cast<const QComboBox*>(w)) texts << combo->currentText();
    if (const auto* list = qobject_cast<const QListWidget*>(w))
      for (int i = 0; i < list->count(); ++i) texts << list->item(i)->text() << list->item(i)->toolTip();
  }
  std::vector<PaneWidget*> panes = window.panes();
  if (window.studiedMatrixPane() != nullptr) panes.push_back(window.studiedMatrixPane());
  if (window.classroom()->cameraPane() != nullptr) panes.push_back(window.classroom()->cameraPane());
  for (const PaneWidget* pane : panes) {
    if (!pane->isVisible()) continue;
    for (const std::string& t : sceneTexts(pane->scene())) texts << QString::fromStdString(t);
  }
  return texts;
}

/// The key tokens found in `texts` ("" when none), each with where it was.
QString found(const KeyNumbers& numbers, const QStringList& texts) {
  QString hits;
  if (numbers.tokens.empty()) return hits;
  const QRegularExpression re = numbers.pattern();
  for (const QString& raw : texts) {
    QString text = raw;
    text.replace(QChar(0x2212), QLatin1Char('-'));
    const QRegularExpressionMatch m = re.match(text);
    if (m.hasMatch()) hits += QStringLiteral("'%1' in \"%2\"\n").arg(m.captured(1), text.left(160));
  }
  return hits;
}

/// The key as a student types it: its values with 3 decimals (within every tolerance), or
/// the class word.
QString typedAnswer(const exercise::Key& key) {
  if (key.values.empty()) return QString::fromStdString(key.text);
  QStringList parts;
  for (double v : key.values) parts << QString::number(v, 'f', 3);
  return parts.join(QStringLiteral(", "));
}

class AnswerHidingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window_ = test::showWindow(&model_, QSize(1600, 900));
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    ASSERT_TRUE(test::waitForEveryPane(*window_));
  }

  /// Lets the editors' throttled refresh and the panes' updates happen.
  void settle() {
    for (int i = 0; i < 4; ++i) {
      QCoreApplication::processEvents();
      QTest::qWait(10);
    }
  }

  /// What the lesson's scene carries from other steps is given too: the keyframes (as the
  /// keyframe list writes them) unless one is the key's rotation.
  QString lessonSceneText(const exercise::Exercise& e) const {
    const exercise::Key key = exercise::solve(e);
    QString text;
    for (const Rotation& k : model_.keyframes()) {
      if (key.rotation && k.isApprox(*key.rotation, 1e-6)) continue;
      const AxisAngle aa = k.axisAngle();
      text += QStringLiteral(" %1 %2 %3 %4")
                  .arg(aa.angle_rad * kRadToDeg, 0, 'f', 1)
                  .arg(aa.axis.x, 0, 'f', 3)
                  .arg(aa.axis.y, 0, 'f', 3)
                  .arg(aa.axis.z, 0, 'f', 3);
    }
    return text;
  }

  /// The rotation the key stands for on screen, in the key's Euler sequence: what a student
  /// gets by typing the question into an editor.
  void showKeyRotation(const exercise::Exercise& e) {
    const exercise::Key key = exercise::solve(e);
    model_.pause();
    if (key.sequence) model_.setSequence(*key.sequence);
    if (key.rotation) model_.setRotation(*key.rotation);
    settle();
  }

  void expectHidden(const KeyNumbers& numbers, const std::string& where) {
    EXPECT_TRUE(model_.answerHidden()) << where;
    const QString hits = found(numbers, visibleTexts(*window_));
    EXPECT_TRUE(hits.isEmpty()) << where << ": the key shows before it is earned:\n"
                                << hits.toStdString() << "key tokens: " << numbers.describe().toStdString();
  }

  ExercisePanel& panel() { return *window_->exercisePanel(); }

  RotationModel model_;
  std::unique_ptr<MainWindow> window_;
};

TEST_F(AnswerHidingTest, NoExerciseStepOfTheLectureShowsItsKeyUntilTheSolution) {
  const lesson::Lesson lecture = lesson::loadLesson(shippedLesson());
  window_->startLesson(lesson::loadLesson(shippedLesson()), 1, /*full_screen=*/false);
  int exercise_steps = 0, revealed_in_panes = 0;
  for (const lesson::Step& step : lecture.steps) exercise_steps += step.exercise ? 1 : 0;
  // Every exercise step; under the sanitizers every second one (tests/common/sanitized_build.hpp).
  const std::vector<int> walked = rotlab::test::numbersToWalk(exercise_steps, 2);
  int exercise_number = 0;
  for (const lesson::Step& step : lecture.steps) {
    if (!step.exercise) continue;
    if (std::find(walked.begin(), walked.end(), ++exercise_number) == walked.end()) continue;
    const std::string where = "step " + std::to_string(step.number) + " (" + step.exercise->id + ")";
    window_->lessonController()->goTo(step.number);
    // Stopped where the step puts the playhead: a running "u = 0.71" is no key number.
    model_.pause();
    model_.setPlayheadU(step.playhead_u.value_or(0.0));
    if (step.rotation) model_.setRotation(*step.rotation);
    settle();
    const KeyNumbers numbers = keyNumbers(
        *step.exercise, QString::fromStdString(step.text_markdown + "\n" + step.try_text) + lessonSceneText(*step.exercise));
    ASSERT_FALSE(numbers.tokens.empty() && step.exercise->kind() != exercise::Kind::IsRotation) << where;
    expectHidden(numbers, where + " as the step opens");
    showKeyRotation(*step.exercise);
    expectHidden(numbers, where + " at the key's rotation");

    // The correct answer checked (Show solution: the practice test).
    const exercise::Key key = exercise::solve(*step.exercise);
    panel().findChild<QLineEdit*>(QStringLiteral("exerciseAnswer"))->setText(typedAnswer(key));
    ASSERT_TRUE(panel().checkAnswer()) << where;
    EXPECT_TRUE(panel().lastVerdict()->correct) << where;
    showKeyRotation(*step.exercise);
    EXPECT_FALSE(model_.answerHidden()) << where;
    if (!numbers.tokens.empty()) {
      EXPECT_FALSE(found(numbers, visibleTexts(*window_)).isEmpty()) << where << ": no key number after Check";
    }
    // Where the step's panes and editors show the key's form, the numbers come back there.
    if (key.rotation && !found(numbers, visibleTexts(*window_, &panel())).isEmpty()) ++revealed_in_panes;
  }
  EXPECT_GE(exercise_steps, 8);
  EXPECT_GE(revealed_in_panes, rotlab::test::kSanitizedBuild ? 1 : 4);  // euler-80, hpr, rx-30, quat-80, s-onto-t at least
  // A step without an exercise hides nothing and withdraws the step's exercise.
  for (const lesson::Step& step : lecture.steps) {
    if (step.exercise) continue;
    window_->lessonController()->goTo(step.number);
    settle();
    EXPECT_FALSE(model_.answerHidden()) << step.number;
    EXPECT_FALSE(panel().hasExercise()) << step.number;
    break;
  }
}

TEST_F(AnswerHidingTest, EveryKindInTheExercisePanelHidesItsKeyUntilACorrectCheck) {
  for (exercise::Kind kind : exercise::allKinds()) {
    const exercise::Exercise e = exercise::generate(kind, 7);
    const std::string where = exercise::kindName(kind);
    panel().setExercise(e, QStringLiteral("test"));
    showKeyRotation(e);
    const KeyNumbers numbers = keyNumbers(e);
    expectHidden(numbers, where);

    const exercise::Key key = exercise::solve(e);
    auto* answer = panel().findChild<QLineEdit*>(QStringLiteral("exerciseAnswer"));
    ASSERT_NE(answer, nullptr);
    // A wrong answer first: its verdict, diagnosis and status line give nothing away.
    if (!key.values.empty()) {
      QStringList wrong;
      for (double v : key.values) wrong << QString::number(v + 7.0, 'f', 3);
      answer->setText(wrong.join(QStringLiteral(", ")));
      ASSERT_TRUE(panel().checkAnswer()) << where;
      EXPECT_FALSE(panel().lastVerdict()->correct) << where;
      settle();
      expectHidden(numbers, where + " after a wrong answer");
    }
    answer->setText(typedAnswer(key));
    ASSERT_TRUE(panel().checkAnswer()) << where;
    ASSERT_TRUE(panel().lastVerdict() && panel().lastVerdict()->correct) << where << " " << key.text;
    settle();
    EXPECT_FALSE(model_.answerHidden()) << where;
    if (!numbers.tokens.empty()) {
      EXPECT_FALSE(found(numbers, visibleTexts(*window_)).isEmpty()) << where << ": no key number after Check";
    }
    // The key's own form is back in the editors and panes for the kinds that hide one.
    if (key.rotation && kind != exercise::Kind::QuaternionAlgebra && kind != exercise::Kind::AxisAngleToQuaternion) {
      EXPECT_FALSE(found(numbers, visibleTexts(*window_, &panel())).isEmpty()) << where << ": not back in the panes";
    }
  }
}

TEST_F(AnswerHidingTest, PracticeModeHidesTheKeyEvenForThePresetsAndRevealsOnSolution) {
  panel().findChild<QSpinBox*>(QStringLiteral("exerciseSeed"))->setValue(11);  // the same exercises every run; seed 7 has an entry cos 40 deg, the 80 deg preset's w
  panel().findChild<QCheckBox*>(QStringLiteral("exercisePractice"))->setChecked(true);
  // The lecture's exercise in practice mode, and the "80 deg about (1,1,1)" preset.
  panel().lectureExercise();
  const exercise::Exercise lecture = panel().currentExercise();
  const KeyNumbers lecture_numbers = keyNumbers(lecture);
  model_.applyPreset(Preset::Eighty_deg_about_111);
  settle();
  expectHidden(lecture_numbers, "practice: lecture exercise, preset 80 deg about (1,1,1)");

  // A correct answer serves the next exercise, hidden again.
  auto* answer = panel().findChild<QLineEdit*>(QStringLiteral("exerciseAnswer"));
  answer->setText(typedAnswer(exercise::solve(lecture)));
  ASSERT_TRUE(panel().checkAnswer());
  for (exercise::Kind kind : {exercise::Kind::AxisAngleToQuaternion, exercise::Kind::Slerp, exercise::Kind::EulerToMatrix}) {
    const std::string where = "practice: " + exercise::kindName(kind);
    auto* kinds = panel().findChild<QComboBox*>(QStringLiteral("exerciseKind"));
    kinds->setCurrentIndex(kinds->findData(static_cast<int>(kind)));
    panel().skip();
    ASSERT_EQ(panel().currentExercise().kind(), kind);
    const KeyNumbers numbers = keyNumbers(panel().currentExercise());
    for (Preset preset : kAllPresets) {
      model_.applyPreset(preset);
      settle();
      expectHidden(numbers, where + " after preset " + presetName(preset));
    }
    showKeyRotation(panel().currentExercise());
    expectHidden(numbers, where + " at the key's rotation");
    panel().showSolution();
    model_.stopStages();
    showKeyRotation(panel().currentExercise());
    EXPECT_FALSE(found(numbers, visibleTexts(*window_, &panel())).isEmpty()) << where << ": not shown after the solution";
  }
}

// --- the exported pictures, read back by OCR ---------------------------------------------------

/// The text tesseract reads in the panes of an exported step (right of the text column, whose
/// text is the step's own and the question: given).
QString ocr(const QImage& image, const QString& dir, const QString& name) {
  const QString path = QDir(dir).filePath(name + ".png");
  const int text_w = static_cast<int>(std::lround(image.width() * kLessonTextWidthFraction));
  image.copy(text_w, 0, image.width() - text_w, image.height()).save(path);
  QProcess p;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert(QStringLiteral("OMP_THREAD_LIMIT"), QStringLiteral("1"));  // one thread: the machine is shared
  p.setProcessEnvironment(env);
  p.start(QStringLiteral("tesseract"), {path, QStringLiteral("stdout"), QStringLiteral("--psm"), QStringLiteral("11")});
  if (!p.waitForFinished(60000) || p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0) {
    ADD_FAILURE() << "tesseract failed on " << path.toStdString() << ": " << p.readAllStandardError().toStdString()
                  << " (install tesseract-ocr: scripts/install-deps.sh)";
    return {};
  }
  return QString::fromUtf8(p.readAllStandardOutput());
}

/// The 1-decimal tokens without the degree sign: what OCR reliably reads of a pane's caption.
KeyNumbers ocrTokens(const KeyNumbers& numbers) {
  KeyNumbers out;
  for (const QString& t : numbers.tokens)
    if (!t.endsWith(QChar(0x00b0))) out.tokens.insert(t);
  return out;
}

TEST(AnswerHidingExport, TheExportedExerciseStepsShowNoKeyNumberToOcr) {
  if (rotlab::test::kSanitizedBuild) GTEST_SKIP() << "the pictures are read in the release build; the export path runs under the sanitizers in gui_lesson_command_line";
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const lesson::Lesson lecture = lesson::loadLesson(shippedLesson());
  RotationModel model;
  const QSize size(1600, 900);
  int read_after_reveal = 0;
  for (const lesson::Step& step : lecture.steps) {
    if (!step.exercise) continue;
    const std::string where = "step " + std::to_string(step.number) + " (" + step.exercise->id + ")";
    LessonController::applyStepState(model, lecture, step.number);
    ASSERT_TRUE(model.answerHidden()) << where;
    const KeyNumbers numbers =
        ocrTokens(keyNumbers(*step.exercise, QString::fromStdString(step.text_markdown + "\n" + step.try_text)));
    const QString text = ocr(renderLessonStep(model, lecture, step.number, size), dir.path(), QString::number(step.number));
    EXPECT_FALSE(text.trimmed().isEmpty()) << where << ": OCR read nothing";
    const QString hits = found(numbers, {text});
    EXPECT_TRUE(hits.isEmpty()) << where << ": the exported picture shows the key:\n" << hits.toStdString();
    // The same step with the answer revealed: the pane's caption carries the key, OCR reads it.
    // (Once is enough to show that the OCR reads the panes' numbers.)
    const bool euler = step.exercise->kind() == exercise::Kind::AxisAngleToEuler ||
                       step.exercise->kind() == exercise::Kind::MatrixToHeadPitchRoll;
    if (euler && read_after_reveal == 0) {
      model.revealAnswer();
      const QString revealed = ocr(renderLessonStep(model, lecture, step.number, size), dir.path(),
                                   QString::number(step.number) + QStringLiteral("-revealed"));
      if (!found(numbers, {revealed}).isEmpty()) ++read_after_reveal;
    }
  }
  EXPECT_GE(read_after_reveal, 1) << "OCR found no key number even in a revealed step: the check would be vacuous";
}

}  // namespace
}  // namespace rotlab::ui
