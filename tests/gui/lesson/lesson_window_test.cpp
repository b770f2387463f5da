// Classroom mode in the window: every step puts its state into the model (checked
// against the parsed Step values, not against what the window shows), the presenter's keys
// move through the steps wherever the focus is, Escape leaves with the state kept, and every
// step of the shipped lecture renders.
#include "gui_test_support.hpp"
#include "../../common/sanitized_build.hpp"

#include "euler_editor.hpp"
#include "exercise_panel.hpp"
#include "exporter.hpp"
#include "keyframe_panel.hpp"
#include "lesson/blank_screen.hpp"
#include "lesson/lesson_controller.hpp"
#include "lesson/classroom_mode.hpp"
#include "lesson/lesson_keys.hpp"
#include "lesson/lesson_screens.hpp"
#include "lesson/presenter_view.hpp"
#include "lesson/lesson_view.hpp"
#include <rotlab/ui/main_window.hpp>
#include <rotlab/ui/pane_widget.hpp>
#include <rotlab/ui/rotation_model.hpp>

#include <rotlab/lesson/lesson.hpp>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QFontInfo>
#include <QGuiApplication>
#include <QLabel>
#include <QScrollArea>
#include <QScreen>
#include <QLineEdit>
#include <QMouseEvent>
#include <QScrollBar>
#include <QDoubleSpinBox>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <QTextDocument>
#include <QTimer>
#include <QUndoStack>
#include <QRegularExpression>
#include <QToolBar>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>

namespace rotlab::ui {
namespace {

using test::changedFraction;
using test::distinctColours;
using test::waitForFrame;
using test::waitUntil;

std::filesystem::path smallLesson() { return std::filesystem::path(ROTLAB_LESSON_TEST_DATA) / "small.md"; }

std::filesystem::path shippedLesson() {
  std::filesystem::path p = lesson::shippedLessonPath(QCoreApplication::applicationDirPath().toStdString());
  if (p.empty()) p = std::filesystem::path(ROTLAB_TEST_SOURCE_DIR) / "lessons" / "lecture.md";
  return p;
}

void keep(const QImage& image, const QString& name) {
  const QString dir = qEnvironmentVariable("ROTLAB_GUI_PNG_DIR");
  if (!dir.isEmpty()) image.save(QDir(dir).filePath(name + ".png"));
}

// The lesson's words for methods, independently of the GUI's keyword parser.
InterpolationMethod methodOf(const std::string& word) {
  if (word == "slerp") return InterpolationMethod::Slerp;
  if (word == "nlerp") return InterpolationMethod::Nlerp;
  if (word == "euler-lerp") return InterpolationMethod::EulerLerp;
  if (word == "matrix-lerp") return InterpolationMethod::MatrixLerp;
  if (word == "squad") return InterpolationMethod::Squad;
  ADD_FAILURE() << "unexpected method word " << word;
  return InterpolationMethod::Slerp;
}

double det3(const Mat3& m) {
  auto a = [&](int r, int c) { return at(m, r, c); };
  return a(0, 0) * (a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1)) - a(0, 1) * (a(1, 0) * a(2, 2) - a(1, 2) * a(2, 0)) +
         a(0, 2) * (a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0));
}

class LessonWindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window_ = test::showWindow(&model_, QSize(1600, 900));
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    window_->activateWindow();
    ASSERT_TRUE(test::waitForEveryPane(*window_));
  }

  void start(const std::filesystem::path& path, int step = 1) {
    lesson_ = lesson::loadLesson(path);  // the test's own copy of the parsed values
    window_->startLesson(lesson::loadLesson(path), step, /*full_screen=*/false);
    QCoreApplication::processEvents();
  }

  LessonController& controller() { return *window_->lessonController(); }
  const lesson::Step& step(int n) { return lesson_.steps.at(static_cast<std::size_t>(n - 1)); }

  // The step's expected state: each key from the latest step up to n that sets it.
  void expectStepState(int n) {
    SCOPED_TRACE("step " + std::to_string(n) + " \"" + step(n).title + "\"");
    const lesson::Step& s = step(n);
    EXPECT_EQ(controller().stepNumber(), n);
    if (s.rotation && !s.play) {  // a playing step shows its animation instead
      EXPECT_TRUE(model_.rotation().isApprox(*s.rotation, 1e-9));
    }

    std::string sequence = "ZXZ";
    std::vector<Rotation> keys;
    std::optional<std::string> method;
    for (int i = n; i >= 1; --i) {
      if (step(i).sequence) {
        sequence = step(i).sequence->name();
        break;
      }
    }
    for (int i = n; i >= 1; --i) {
      if (!step(i).keyframes.empty()) {
        keys = step(i).keyframes;
        break;
      }
    }
    for (int i = n; i >= 1 && !method; --i)
      if (step(i).method) method = keyword(*step(i).method);
    EXPECT_EQ(model_.sequence().name(), sequence);
    ASSERT_EQ(model_.keyframes().size(), keys.size());
    for (std::size_t k = 0; k < keys.size(); ++k) EXPECT_TRUE(model_.keyframes()[k].isApprox(keys[k], 1e-9)) << k;
    if (!method || *method == "all") {
      EXPECT_EQ(model_.compareAll(), method.has_value());
      if (!method) {
        EXPECT_EQ(model_.method(), InterpolationMethod::Slerp);
      }
    } else {
      EXPECT_FALSE(model_.compareAll());
      EXPECT_EQ(model_.method(), methodOf(*method));
    }
    EXPECT_EQ(model_.isPlaying(), s.play);
    if (s.playhead_u && !s.play) {
      EXPECT_NEAR(model_.playheadU(), *s.playhead_u, 1e-12);
    }

    // Panes: those the step names (all four when none).
    for (PaneWidget* pane : window_->panes()) {
      bool expected = s.panes.empty();
      for (Pane p : s.panes) expected = expected || p == pane->kind();
      EXPECT_EQ(pane->isVisible(), expected) << keyword(pane->kind());
    }
    // Editors: the latest step's list up to n, plus the exercise panel for an exercise.
    std::vector<Editor> editors;
    for (int i = n; i >= 1 && editors.empty(); --i) editors = step(i).editors;
    auto listed = [&](Editor e) {
      return std::find(editors.begin(), editors.end(), e) != editors.end() ||
             (e == Editor::Exercise && s.exercise.has_value());
    };
    EXPECT_EQ(window_->eulerEditor()->isVisible(), listed(Editor::Euler));
    EXPECT_EQ(window_->keyframePanel()->isVisible(), listed(Editor::Keyframes));
    EXPECT_EQ(window_->exercisePanel()->isVisible(), listed(Editor::Exercise));
    if (s.exercise) {
      ASSERT_TRUE(window_->exercisePanel()->hasExercise());
      EXPECT_EQ(window_->exercisePanel()->currentExercise().id, s.exercise->id);
    }
    // The matrix under study: its pane, and the view shows the determinant computed here.
    ASSERT_NE(window_->studiedMatrixPane(), nullptr);
    EXPECT_EQ(window_->studiedMatrixPane()->isVisible(), s.matrix.has_value());
    ASSERT_NE(window_->classroom()->cameraPane(), nullptr);
    EXPECT_EQ(window_->classroom()->cameraPane()->isVisible(), s.camera);  // key `camera:`
    EXPECT_EQ(window_->lessonView()->matrixLabel()->isVisible(), s.matrix.has_value());
    if (s.matrix) {
      const double det = det3(s.matrix->matrix);
      const QString shown = QString::number(std::abs(det) < 5e-4 ? 0.0 : det, 'f', 3).replace('-', QChar(0x2212));
      EXPECT_TRUE(window_->lessonView()->matrixLabel()->text().contains(shown))
          << shown.toStdString() << " in " << window_->lessonView()->matrixLabel()->text().toStdString();
    }
    EXPECT_EQ(window_->lessonView()->counterLabel()->text(),
              QStringLiteral("Step %1 / %2").arg(n).arg(lesson_.steps.size()));
    EXPECT_EQ(window_->lessonView()->titleLabel()->text().toStdString(), s.title);
    EXPECT_EQ(window_->lessonView()->tryLabel()->isVisible(), !s.try_text.empty());
  }

  // Sends a key as the keyboard would: to the focus widget (the window when none has focus).
  void press(int key, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
    QWidget* target = QApplication::focusWidget();
    QTest::keyClick(target != nullptr ? target : window_.get(), static_cast<Qt::Key>(key), modifiers);
    QCoreApplication::processEvents();
  }

  QSlider* eulerSlider() {
    const auto sliders = window_->eulerEditor()->findChildren<QSlider*>();
    return sliders.isEmpty() ? nullptr : sliders.front();
  }

  RotationModel model_;
  std::unique_ptr<MainWindow> window_;
  lesson::Lesson lesson_;
};

TEST_F(LessonWindowTest, TheModelTakesEachStepsStateInAnyOrder) {
  start(smallLesson());
  ASSERT_TRUE(window_->isLessonActive());
  const int count = static_cast<int>(lesson_.steps.size());
  for (int n = 1; n <= count; ++n) {
    controller().goTo(n);
    QCoreApplication::processEvents();
    expectStepState(n);
  }
  for (int n = count; n >= 1; --n) {  // backwards: nothing of a later step lingers
    controller().goTo(n);
    QCoreApplication::processEvents();
    expectStepState(n);
  }
  controller().goTo(1);
  for (int n = 2; n <= count; ++n) {  // walking with next() gives the same states
    controller().next();
    QCoreApplication::processEvents();
    expectStepState(n);
  }
}

TEST_F(LessonWindowTest, TheShippedLectureTakesEachStepsState) {
  const auto path = shippedLesson();
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  start(path);
  for (int n : rotlab::test::numbersToWalk(static_cast<int>(lesson_.steps.size()))) {
    controller().goTo(n);
    QCoreApplication::processEvents();
    expectStepState(n);
    model_.pause();  // a playing step would otherwise move on under the next check
  }
}

TEST_F(LessonWindowTest, NextKeepsWhatTheLecturerChangedPreviousShowsTheStepAsPrepared) {
  start(smallLesson());
  model_.setEulerAngleRad(0, 0.5);  // the lecturer drags a slider on step 1
  const Rotation dragged = model_.rotation();
  ASSERT_FALSE(dragged.isApprox(*step(1).rotation, 1e-6));
  controller().next();  // step 2 sets only the sequence
  EXPECT_TRUE(model_.rotation().isApprox(dragged, 1e-9));
  EXPECT_EQ(model_.sequence().name(), step(2).sequence->name());
  controller().previous();
  EXPECT_TRUE(model_.rotation().isApprox(*step(1).rotation, 1e-9));
}

TEST_F(LessonWindowTest, AStepIsNoUndoStepAndUndoStaysOnTheSlide) {
  start(smallLesson());
  EXPECT_EQ(model_.undoStack()->count(), 0) << "setting up a step is not the student's edit";
  const Rotation prepared = model_.rotation();
  model_.setEulerAngleRad(0, 0.5);  // the student turns the first ring on the slide
  ASSERT_EQ(model_.undoStack()->count(), 1);
  model_.undoStack()->undo();
  EXPECT_TRUE(model_.rotation().quaternion() == prepared.quaternion()) << "undo gives back the step as prepared";
  model_.setEulerAngleRad(0, 0.5);
  controller().next();
  EXPECT_EQ(model_.undoStack()->count(), 0) << "each step starts a fresh history";
  EXPECT_EQ(controller().stepNumber(), 2);
}

TEST_F(LessonWindowTest, TheSlideShowsNoMouseHintsAndLeavingBringsThemBack) {
  for (PaneWidget* p : window_->panes()) EXPECT_TRUE(p->hintVisible()) << p->title().toStdString();
  start(smallLesson());
  for (PaneWidget* p : window_->panes()) EXPECT_FALSE(p->hintVisible()) << p->title().toStdString();
  EXPECT_FALSE(window_->studiedMatrixPane()->hintVisible());
  window_->leaveLesson();
  for (PaneWidget* p : window_->panes()) EXPECT_TRUE(p->hintVisible()) << p->title().toStdString();
}

// A step that poses an exercise shows its question, the answer line and Check without
// scrolling; the panel's own picker (kind, seed, New, Open file) and practice mode are not on
// the slide, and leaving the lesson brings them back.
TEST_F(LessonWindowTest, AStepsExerciseShowsItsQuestionAndCheckWithoutScrolling) {
  ExercisePanel* panel = window_->exercisePanel();
  EXPECT_TRUE(panel->pickerVisible());
  start(shippedLesson());
  int posed = 0;
  for (int n = 1; n <= static_cast<int>(lesson_.steps.size()); ++n) {
    if (!step(n).exercise) continue;
    SCOPED_TRACE("step " + std::to_string(n) + " \"" + step(n).title + "\"");
    ++posed;
    controller().goTo(n);
    model_.pause();
    EXPECT_FALSE(panel->pickerVisible());
    const auto* statement = panel->findChild<QLabel*>(QStringLiteral("exerciseStatement"));
    const auto* check = panel->findChild<QWidget*>(QStringLiteral("exerciseCheck"));
    const auto* answer = panel->findChild<QWidget*>(QStringLiteral("exerciseAnswer"));
    ASSERT_TRUE(statement != nullptr && check != nullptr && answer != nullptr);
    ASSERT_TRUE(statement->isVisible() && check->isVisible() && answer->isVisible());
    // Within what the dock shows: its scroll area's viewport when it has one.
    QWidget* viewport = panel->parentWidget();
    for (QWidget* w = panel; w != nullptr; w = w->parentWidget())
      if (auto* area = qobject_cast<QScrollArea*>(w)) {
        viewport = area->viewport();
        break;
      }
    const auto inside = [&](const QWidget* w) { return viewport->rect().contains(QRect(w->mapTo(viewport, QPoint(0, 0)), w->size())); };
    // The editor's height and the question's lines settle over a few layout rounds.
    test::waitUntil([&] { return inside(statement) && inside(check) && inside(answer); }, 3000);
    const QRect shown = viewport->rect();
    for (const QWidget* w : {static_cast<const QWidget*>(statement), check, answer}) {
      const QRect at(w->mapTo(viewport, QPoint(0, 0)), w->size());
      EXPECT_TRUE(shown.contains(at)) << w->objectName().toStdString() << " at x " << at.left() << ".." << at.right() << " y " << at.top() << ".." << at.bottom()
                                      << ", shown 0.." << shown.right() << " x 0.." << shown.bottom();
    }
  }
  EXPECT_GT(posed, 2);
  window_->leaveLesson();
  EXPECT_TRUE(panel->pickerVisible());
}

// The matrix pane shows R beside M (not the aircraft pane's picture): a left drag there
// orbits its camera and never turns the rotation.
TEST_F(LessonWindowTest, ADragOnTheStudiedMatrixPaneOrbitsAndLeavesTheRotation) {
  start(smallLesson());
  int matrix_step = 0;
  for (int n = 1; n <= static_cast<int>(lesson_.steps.size()) && matrix_step == 0; ++n)
    if (step(n).matrix) matrix_step = n;
  ASSERT_GT(matrix_step, 0) << "small.md has a matrix step";
  controller().goTo(matrix_step);
  QCoreApplication::processEvents();
  PaneWidget* pane = window_->studiedMatrixPane();
  ASSERT_TRUE(pane->isVisible());
  EXPECT_TRUE(pane->view()->toolTip().contains(QStringLiteral("drag: orbit the view"))) << pane->view()->toolTip().toStdString();
  const Rotation before = model_.rotation();
  const int undo_steps = model_.undoStack()->count();
  QWidget* view = pane->view();
  const QPoint centre(view->width() / 2, view->height() / 2);
  QTest::mousePress(view, Qt::LeftButton, {}, centre);
  for (int i = 1; i <= 8; ++i) {
    QMouseEvent move(QEvent::MouseMove, QPointF(centre + QPoint(6 * i, 3 * i)), view->mapToGlobal(QPointF(centre + QPoint(6 * i, 3 * i))),
                     Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(view, &move);
  }
  QTest::mouseRelease(view, Qt::LeftButton, {}, centre + QPoint(48, 24));
  EXPECT_TRUE(model_.rotation().quaternion() == before.quaternion()) << "the rotation is not dragged here";
  EXPECT_EQ(model_.undoStack()->count(), undo_steps);
}

TEST_F(LessonWindowTest, NavigationKeysMoveEvenWhenASliderHasFocus) {
  start(smallLesson());
  const int count = static_cast<int>(lesson_.steps.size());
  const struct {
    int key;
    Qt::KeyboardModifiers modifiers;
    int expected_step;
  } presses[] = {
      {Qt::Key_PageDown, Qt::NoModifier, 2}, {Qt::Key_PageUp, Qt::NoModifier, 1},
      {Qt::Key_Right, Qt::NoModifier, 2},    {Qt::Key_Left, Qt::NoModifier, 1},
      {Qt::Key_Down, Qt::NoModifier, 2},     {Qt::Key_Up, Qt::NoModifier, 1},
      {Qt::Key_Space, Qt::NoModifier, 2},    {Qt::Key_Backspace, Qt::NoModifier, 1},
      {Qt::Key_End, Qt::NoModifier, count},  {Qt::Key_Home, Qt::NoModifier, 1},
      {Qt::Key_Space, Qt::NoModifier, 2},    {Qt::Key_Space, Qt::ShiftModifier, 1},
      {Qt::Key_PageUp, Qt::NoModifier, 1},  // at the first step: stays
  };
  int hidden_steps_pressed_from = 0;
  for (const auto& p : presses) {
    QSlider* slider = eulerSlider();
    ASSERT_NE(slider, nullptr);
    ASSERT_TRUE(slider->isVisible());
    // While a step's answer is hidden the Euler sliders are disabled (their handles would read
    // the angles) and take no focus: the keys must then pass the read-only "?" box of the first
    // angle, which would take the arrows and Home and End as well.
    QWidget* focused = slider;
    if (!slider->isEnabled()) {
      EXPECT_TRUE(model_.hidesNumbers(RotationForm::Euler)) << "a disabled slider with the angles shown";
      focused = window_->eulerEditor()->spinBox(0);
      ++hidden_steps_pressed_from;
    }
    focused->setFocus(Qt::OtherFocusReason);
    ASSERT_TRUE(waitUntil([&] { return focused->hasFocus(); }, 30000)) << "the slider or box did not take the focus";
    press(p.key, p.modifiers);
    EXPECT_EQ(controller().stepNumber(), p.expected_step) << "key " << QKeySequence(p.key).toString().toStdString();
  }
  EXPECT_GT(hidden_steps_pressed_from, 0) << "no key pressed from a step whose answer is hidden";
  // End from any step, then PageDown at the last step stays.
  press(Qt::Key_End);
  press(Qt::Key_PageDown);
  EXPECT_EQ(controller().stepNumber(), count);
}

TEST_F(LessonWindowTest, BAndWBlankTheScreenAndAnyKeyBringsTheLessonBack) {
  start(smallLesson());
  // What the projector shows: the grabbed window, at its corners and in the middle.
  const auto shows_only = [this](const QColor& color) {
    const QImage shot = window_->grab().toImage();
    const int w = shot.width() - 1, h = shot.height() - 1;
    for (const QPoint p : {QPoint(0, 0), QPoint(w, 0), QPoint(0, h), QPoint(w, h), QPoint(w / 2, h / 2), QPoint(w / 3, h / 4)})
      if (shot.pixelColor(p).rgb() != color.rgb()) return false;
    return true;
  };
  // On the screen itself too: the panes are native child windows, stacked below the blank.
  const auto screen_shows_black_over_the_panes = [this] {
    const QImage screen = window_->screen()->grabWindow(0).toImage();
    int panes_seen = 0;
    for (PaneWidget* p : window_->panes()) {
      if (!p->isVisible()) continue;
      const QPoint centre = p->view()->mapToGlobal(p->view()->rect().center()) - window_->screen()->geometry().topLeft();
      if (!screen.rect().contains(centre) || screen.pixelColor(centre).rgb() != QColor(Qt::black).rgb()) return false;
      ++panes_seen;
    }
    return panes_seen > 0;
  };
  ASSERT_TRUE(waitUntil([&] { return !screen_shows_black_over_the_panes(); }, 5000)) << "the panes show on the screen";
  ASSERT_FALSE(shows_only(Qt::black));
  press(Qt::Key_B);
  BlankScreen* blank = window_->blankScreen();
  ASSERT_NE(blank, nullptr);
  EXPECT_TRUE(blank->isBlanking());
  EXPECT_EQ(blank->geometry(), window_->rect());
  EXPECT_TRUE(shows_only(Qt::black));
  EXPECT_TRUE(waitUntil(screen_shows_black_over_the_panes, 5000)) << "a pane shows through the blank screen";
  press(Qt::Key_Right);  // brings the lesson back and is not also "next"
  EXPECT_FALSE(blank->isBlanking());
  EXPECT_EQ(controller().stepNumber(), 1);
  EXPECT_FALSE(shows_only(Qt::black));

  press(Qt::Key_W);
  EXPECT_TRUE(blank->isBlanking());
  EXPECT_TRUE(shows_only(Qt::white));
  press(Qt::Key_Period);  // black from white
  EXPECT_TRUE(shows_only(Qt::black));
  press(Qt::Key_Escape);  // back to the lesson, not out of it
  EXPECT_FALSE(blank->isBlanking());
  EXPECT_TRUE(window_->isLessonActive());
  press(Qt::Key_Comma);
  EXPECT_EQ(blank->color(), QColor(Qt::white));
  press(Qt::Key_W);  // the same key again: back
  EXPECT_FALSE(blank->isBlanking());

  // The window grows (a projector's resolution): the blank screen still covers all of it.
  press(Qt::Key_B);
  window_->resize(window_->width() + 40, window_->height() + 30);
  ASSERT_TRUE(waitUntil([&] { return blank->geometry() == window_->rect(); }, 30000));
  window_->leaveLesson();  // leaving never leaves the explorer blank
  EXPECT_FALSE(blank->isBlanking());
  EXPECT_EQ(LessonKeyFilter::actionFor(Qt::Key_B, Qt::ControlModifier), LessonKeyFilter::Action::None);
}

TEST_F(LessonWindowTest, SpaceIsNextStepNotPlay) {
  start(smallLesson(), 4);  // keyframes, not playing
  ASSERT_GE(model_.keyframes().size(), 2u);
  ASSERT_FALSE(model_.isPlaying());
  eulerSlider()->setFocus(Qt::OtherFocusReason);
  press(Qt::Key_Space);
  EXPECT_EQ(controller().stepNumber(), 5);
  EXPECT_FALSE(model_.isPlaying());
  // After leaving, Space is play/pause again.
  window_->leaveLesson();
  EXPECT_EQ(window_->playAction()->shortcut(), QKeySequence(Qt::Key_Space));
}

TEST_F(LessonWindowTest, ATextFieldKeepsItsTypingKeysButPageKeysStillMove) {
  start(smallLesson(), 5);  // the exercise step: the answer field is there
  QLineEdit* answer = window_->exercisePanel()->findChild<QLineEdit*>(QStringLiteral("exerciseAnswer"));
  ASSERT_TRUE(answer->isVisible());
  answer->setFocus(Qt::OtherFocusReason);
  ASSERT_TRUE(waitUntil([&] { return answer->hasFocus(); }, 30000));
  QTest::keyClicks(answer, QStringLiteral("80 0"));
  press(Qt::Key_Space);
  press(Qt::Key_Left);
  press(Qt::Key_Backspace);
  EXPECT_EQ(controller().stepNumber(), 5);
  EXPECT_EQ(answer->text(), QStringLiteral("80  "));  // "80 0 ", cursor left, backspace: the "0" goes
  press(Qt::Key_Escape);  // first Escape: the focus back to the lesson, still presenting
  EXPECT_TRUE(window_->isLessonActive());
  EXPECT_FALSE(answer->hasFocus());
  answer->setFocus(Qt::OtherFocusReason);
  ASSERT_TRUE(waitUntil([&] { return answer->hasFocus(); }, 30000));
  press(Qt::Key_PageUp);
  EXPECT_EQ(controller().stepNumber(), 4);
}

TEST_F(LessonWindowTest, EscapeLeavesTheLessonKeepingTheRotation) {
  start(smallLesson(), 3);
  const Rotation chosen = Rotation::fromAxisAngle(Vec3(0.2, -0.5, 0.8), 1.1);
  model_.setRotation(chosen);
  eulerSlider()->setFocus(Qt::OtherFocusReason);
  press(Qt::Key_Escape);
  EXPECT_FALSE(window_->isLessonActive());
  EXPECT_TRUE(model_.rotation().isApprox(chosen, 1e-12));
  QCoreApplication::processEvents();
  // The explorer as it was: all four panes, the toolbar, no lesson text, the explorer's look.
  for (PaneWidget* pane : window_->panes()) EXPECT_TRUE(pane->isVisible()) << keyword(pane->kind());
  EXPECT_FALSE(window_->lessonView()->isVisible());
  EXPECT_FALSE(window_->studiedMatrixPane()->isVisible());
  EXPECT_TRUE(window_->styleSheet().isEmpty());
  const auto toolbars = window_->findChildren<QToolBar*>();
  ASSERT_FALSE(toolbars.isEmpty());
  EXPECT_TRUE(toolbars.front()->isVisible());
  // Keys are the explorer's again: PageDown does not move any lesson.
  press(Qt::Key_PageDown);
  EXPECT_EQ(controller().stepNumber(), 3);
}

// Opening a lesson from the window replaces the keyframes: unsaved ones are asked about first.
// Cancel keeps them and starts nothing; Discard starts the lesson, whose own keys then
// count as saved (closing does not ask about them).
TEST_F(LessonWindowTest, OpeningALessonAsksAboutUnsavedKeyframes) {
  const std::vector<Rotation> mine = {Rotation::fromAxisAngle(Vec3(0.0, 0.0, 1.0), 0.4),
                                      Rotation::fromAxisAngle(Vec3(1.0, 0.0, 0.0), 1.3),
                                      Rotation::fromAxisAngle(Vec3(0.0, 1.0, 0.0), -0.7)};
  model_.setKeyframes(mine);
  ASSERT_TRUE(model_.keyframesModified());
  int asked = 0;
  auto answer = KeyframePanel::UnsavedChoice::Cancel;
  window_->keyframePanel()->setUnsavedPrompt([&](const QString&) {
    ++asked;
    return answer;
  });
  const QString path = QString::fromStdString(smallLesson().string());
  EXPECT_FALSE(window_->openLesson(path, /*full_screen=*/false));  // Cancel: no lesson
  EXPECT_EQ(asked, 1);
  EXPECT_FALSE(window_->isLessonActive());
  ASSERT_EQ(model_.keyframes().size(), mine.size());
  for (std::size_t k = 0; k < mine.size(); ++k) EXPECT_TRUE(model_.keyframes()[k].isApprox(mine[k], 1e-12)) << k;
  EXPECT_TRUE(model_.keyframesModified());

  answer = KeyframePanel::UnsavedChoice::Discard;
  EXPECT_TRUE(window_->openLesson(path, /*full_screen=*/false));
  EXPECT_EQ(asked, 2);
  ASSERT_TRUE(window_->isLessonActive());
  lesson_ = lesson::loadLesson(smallLesson());
  expectStepState(1);
  for (int n = 2; n <= static_cast<int>(lesson_.steps.size()); ++n) {
    controller().goTo(n);
    EXPECT_FALSE(model_.keyframesModified()) << "step " << n;
  }
  // Saved keys are not asked about.
  window_->leaveLesson();
  EXPECT_TRUE(window_->openLesson(path, false));
  EXPECT_EQ(asked, 2);
  EXPECT_TRUE(window_->isLessonActive());
}

// The Lesson menu's lesson really fills the screen (the window manager's full-screen state),
// and Escape gives the explorer its normal window back.
TEST_F(LessonWindowTest, ALessonGoesFullScreenAndEscapeLeavesIt) {
  ASSERT_FALSE(window_->windowState() & Qt::WindowFullScreen);
  ASSERT_TRUE(window_->openLesson(QString::fromStdString(smallLesson().string()), /*full_screen=*/true));
  ASSERT_TRUE(window_->isLessonActive());
  EXPECT_TRUE(waitUntil([this] { return bool(window_->windowState() & Qt::WindowFullScreen); }, 30000))
      << "window state " << int(window_->windowState());
  EXPECT_TRUE(window_->isFullScreen());
  press(Qt::Key_Escape);
  EXPECT_FALSE(window_->isLessonActive());
  EXPECT_TRUE(waitUntil([this] { return !(window_->windowState() & Qt::WindowFullScreen); }, 30000))
      << "window state " << int(window_->windowState());
  EXPECT_FALSE(window_->isFullScreen());
}

// WCAG 2 relative luminance of an sRGB colour and the contrast ratio of two colours.
double relativeLuminance(const QColor& c) {
  auto linear = [](double v) { return v <= 0.03928 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); };
  return 0.2126 * linear(c.redF()) + 0.7152 * linear(c.greenF()) + 0.0722 * linear(c.blueF());
}
double contrastRatio(const QColor& a, const QColor& b) {
  const double la = relativeLuminance(a), lb = relativeLuminance(b);
  return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

// The lecture-hall theme: readable from the back row. At a 1080-px-high window the body text
// is at least 24 px, and its colour on its background (the colours the body widget really
// uses: its polished palette, and the pixels it paints) has a contrast of at least 7:1 (WCAG AAA).
TEST_F(LessonWindowTest, TheLectureHallThemeIsLargeAndHighContrast) {
  window_->resize(1600, 1080);
  ASSERT_TRUE(waitUntil([this] { return window_->height() == 1080; }, 30000)) << window_->height();
  start(smallLesson(), 1);
  QTextBrowser* body = window_->lessonView()->body();
  ASSERT_TRUE(waitUntil([&] { return body->isVisible() && body->viewport()->height() > 0; }, 30000));
  QCoreApplication::processEvents();
  EXPECT_GE(window_->lessonView()->bodyPixelSize(), 24);
  EXPECT_GE(QFontInfo(body->document()->defaultFont()).pixelSize(), 24);
  EXPECT_GE(QFontInfo(body->font()).pixelSize(), 24);

  body->ensurePolished();
  const QColor text = body->palette().color(QPalette::Text);
  const QColor base = body->palette().color(QPalette::Base);
  EXPECT_GE(contrastRatio(text, base), 7.0) << text.name().toStdString() << " on " << base.name().toStdString();
  // What is painted: the commonest colour is the background, the brightest the text.
  const QImage shot = body->viewport()->grab().toImage();
  ASSERT_FALSE(shot.isNull());
  std::map<QRgb, long> counts;
  QColor brightest = QColor(shot.pixel(0, 0));
  for (int y = 0; y < shot.height(); ++y)
    for (int x = 0; x < shot.width(); ++x) {
      const QRgb px = shot.pixel(x, y) | 0xff000000u;
      ++counts[px];
      if (relativeLuminance(QColor(px)) > relativeLuminance(brightest)) brightest = QColor(px);
    }
  QRgb commonest = 0;
  long most = 0;
  for (const auto& [rgb, n] : counts)
    if (n > most) {
      most = n;
      commonest = rgb;
    }
  EXPECT_EQ(QColor(commonest).name(), base.name());
  EXPECT_GE(contrastRatio(brightest, QColor(commonest)), 7.0)
      << brightest.name().toStdString() << " on " << QColor(commonest).name().toStdString();
  EXPECT_EQ(brightest.name(), text.name());
}

TEST_F(LessonWindowTest, StartingOutOfRangeNamesTheStepAndChangesNothing) {
  const Rotation before = Rotation::fromAxisAngle(Vec3(1.0, 0.0, 0.0), 0.3);
  model_.setRotation(before);
  try {
    window_->startLesson(lesson::loadLesson(smallLesson()), 6, false);
    FAIL() << "step 6 of 5 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("step 6 is out of range"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("1 to 5"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(window_->isLessonActive());
  EXPECT_TRUE(model_.rotation().isApprox(before, 1e-12));
}

// Does any label or text browser under `root` (not under `except`) show `text`?
bool showsText(const QWidget* root, const QString& text, const QWidget* except = nullptr) {
  for (const QWidget* w : root->findChildren<QWidget*>()) {
    if (except != nullptr && (w == except || except->isAncestorOf(w))) continue;
    if (const auto* label = qobject_cast<const QLabel*>(w); label != nullptr && label->text().contains(text)) return true;
    if (const auto* browser = qobject_cast<const QTextBrowser*>(w);
        browser != nullptr && browser->toPlainText().contains(text))
      return true;
  }
  return false;
}

// One screen (the test's X server): the slide never shows the notes; N opens them in the
// presenter view, a window of its own, and N again closes it.
TEST_F(LessonWindowTest, SpeakerNotesOnlyWhenAskedForAndNeverOnTheSlide) {
  ASSERT_EQ(QGuiApplication::screens().size(), 1);
  start(smallLesson());
  const QString notes = QString::fromStdString(step(1).notes);
  ASSERT_FALSE(notes.isEmpty());
  LessonScreens* screens = window_->classroom()->screens();
  ASSERT_NE(screens, nullptr);
  EXPECT_FALSE(screens->presenterShown()) << "one screen: no presenter view unless asked";
  press(Qt::Key_N);
  ASSERT_TRUE(screens->presenterShown());
  PresenterView* presenter = screens->presenter();
  EXPECT_TRUE(presenter->isWindow());
  EXPECT_TRUE(presenter->notesLabel()->isVisible());
  EXPECT_TRUE(presenter->notesLabel()->text().contains(notes));
  EXPECT_FALSE(showsText(window_.get(), notes, presenter)) << "the slide shows the notes";
  press(Qt::Key_N);
  EXPECT_FALSE(screens->presenterShown());
  EXPECT_FALSE(showsText(window_.get(), notes, presenter));
}

// File > Export works in a lesson as everywhere: the whole window, lesson text included, as a
// PNG of the window's size (the Export dialog runs exactly this Exporter request).
TEST_F(LessonWindowTest, ExportingTheWindowInALessonShowsTheStep) {
  start(smallLesson(), 3);
  for (PaneWidget* p : window_->panes()) {
    if (p->isVisible()) {
      ASSERT_TRUE(waitForFrame(p->view()));
    }
  }
  QTemporaryDir dir;
  ExportRequest request;
  request.whole_window = true;
  request.format = ExportFormat::Png;
  request.render.scale = 1;
  request.path = dir.filePath(QStringLiteral("step.png"));
  std::vector<PaneWidget*> panes = window_->panes();
  const QStringList written = Exporter(&model_, panes, window_.get()).run(request);
  ASSERT_EQ(written.size(), 1);
  const QImage image(request.path);
  ASSERT_EQ(image.size(), window_->size());
  // The lesson's text column: the theme's near-black background with light text on it.
  const QRect column = window_->lessonView()->geometry().translated(window_->lessonView()->mapTo(window_.get(), QPoint(0, 0)) -
                                                                   window_->lessonView()->pos());
  const QImage text = image.copy(column);
  long long dark = 0, light = 0;
  for (int y = 0; y < text.height(); ++y)
    for (int x = 0; x < text.width(); ++x) {
      const int v = qGray(text.pixel(x, y));
      dark += v < 40;
      light += v > 200;
    }
  const double n = static_cast<double>(text.width()) * text.height();
  EXPECT_GT(dark / n, 0.6);
  EXPECT_GT(light / n, 0.005);
  keep(image, QStringLiteral("lesson_window_export"));
}

// Lesson > Export lesson as a PDF handout...: the options, then the file (".pdf" added to a
// name without one); the handout is written there.
TEST_F(LessonWindowTest, TheLessonMenuWritesAPdfHandout) {
  start(smallLesson(), 1);
  QAction* action = nullptr;
  for (QAction* a : window_->findChildren<QAction*>())
    if (a->text().contains(QStringLiteral("PDF &handout"))) action = a;
  ASSERT_NE(action, nullptr);
  QTemporaryDir dir;
  const QString chosen = dir.filePath(QStringLiteral("handout"));
  bool options_answered = false, file_answered = false;
  QElapsedTimer waited;
  waited.start();
  // The two modal dialogs in turn, as they come (a timer of the test's own: it dies with it).
  QTimer poll;
  poll.setInterval(50);
  QObject::connect(&poll, &QTimer::timeout, [&] {
    QWidget* modal = QApplication::activeModalWidget();
    if (waited.elapsed() > 30000) {  // never hang: give up on whatever is open
      if (auto* open = qobject_cast<QDialog*>(modal)) open->reject();
      poll.stop();
    } else if (auto* files = qobject_cast<QFileDialog*>(modal)) {
      // Typed into the name field and confirmed, as a user does.
      auto* name = files->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
      if (name != nullptr && !file_answered) {
        name->setText(chosen);
        QTest::keyClick(name, Qt::Key_Return);
        file_answered = true;
      }
    } else if (auto* options = qobject_cast<QDialog*>(modal); options != nullptr && !options_answered) {
      if (auto* per_page = options->findChild<QComboBox*>()) per_page->setCurrentIndex(1);
      for (QCheckBox* box : options->findChildren<QCheckBox*>())
        if (box->text().contains(QStringLiteral("answers"))) box->setChecked(true);
      options->accept();
      options_answered = true;
    } else if (file_answered && modal == nullptr) {
      poll.stop();
    }
  });
  poll.start();
  action->setEnabled(true);  // as the menu's aboutToShow does with a lesson
  action->trigger();
  poll.stop();
  EXPECT_TRUE(options_answered);
  ASSERT_TRUE(file_answered) << "no file dialog (a native one cannot be driven here)";
  QFile pdf(chosen + QStringLiteral(".pdf"));
  ASSERT_TRUE(pdf.open(QIODevice::ReadOnly)) << QDir(dir.path()).entryList().join(' ').toStdString();
  EXPECT_TRUE(pdf.read(5) == "%PDF-");
  EXPECT_GT(pdf.size(), 10000);
}

// Speaker notes belong to the presenter view: no slide shows them, whatever the step has; the
// key reminder is the window's slide's only (never in an export).
TEST(LessonViewTest, NoSlideShowsNotesAndAnExportNoKeyHints) {
  const lesson::Lesson lesson = lesson::loadLesson(smallLesson());
  ASSERT_FALSE(lesson.steps.front().notes.empty());
  for (const auto audience : {LessonView::Audience::Slide, LessonView::Audience::Export}) {
    LessonView view(audience);
    view.setAttribute(Qt::WA_DontShowOnScreen, true);
    view.resize(760, 1080);
    view.showStep(lesson, 1);
    view.show();
    QCoreApplication::processEvents();
    EXPECT_FALSE(showsText(&view, QString::fromStdString(lesson.steps.front().notes)));
    const QLabel* hint = view.findChild<QLabel*>(QStringLiteral("lessonKeys"));
    ASSERT_NE(hint, nullptr);
    EXPECT_EQ(hint->isVisible(), audience == LessonView::Audience::Slide);
    // The counter, title and try box are there for both.
    EXPECT_EQ(view.counterLabel()->text(), QStringLiteral("Step 1 / %1").arg(lesson.steps.size()));
    EXPECT_TRUE(view.tryLabel()->isVisible());
  }
}

// A studied matrix with huge entries (1e90: 91 digits in fixed notation) stays in its column:
// every number shown is short, and the box is narrower than the lesson column.
TEST(LessonViewTest, HugeMatrixEntriesStayShort) {
  lesson::Lesson lesson;
  lesson.steps.resize(1);
  lesson::Step& s = lesson.steps.front();
  s.number = 1;
  s.title = "Huge";
  s.text_html = "<p>A matrix far from a rotation.</p>";
  lesson::StudiedMatrix m;
  m.matrix = Mat3{{1e90, -2.5e90, 3.0}, {0.001, -7.77e95, 12345.678}, {-1e-7, 4.0, 1e90}};
  m.determinant = det3(m.matrix);  // about 6e275: finite
  m.orthogonality_error = 6.0e191;
  m.matrix_class = MatrixClass::NotOrthogonal;
  s.matrix = m;
  ASSERT_TRUE(std::isfinite(m.determinant));
  LessonView view(LessonView::Audience::Slide);
  view.setAttribute(Qt::WA_DontShowOnScreen, true);
  view.resize(760, 1080);
  view.showStep(lesson, 1);
  view.show();
  QCoreApplication::processEvents();
  QTextDocument doc;
  doc.setHtml(view.matrixLabel()->text());
  const QString text = doc.toPlainText();
  const QRegularExpression numbers(QStringLiteral("[\\x{2212}\\-]?[0-9][0-9.e+\\x{2212}\\-]*"));
  int count = 0;
  for (auto it = numbers.globalMatch(text); it.hasNext();) {
    const QString n = it.next().captured(0);
    if (n.size() <= 1) continue;  // the T and ij indices, single digits
    ++count;
    EXPECT_LE(n.size(), 12) << n.toStdString() << " in " << text.toStdString();
  }
  EXPECT_GE(count, 9 + 2) << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("1e+90"))) << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("\u22127.77e+95"))) << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("1.235e+04"))) << text.toStdString();
  EXPECT_LE(view.matrixLabel()->sizeHint().width(), view.width()) << text.toStdString();
}

// Every step of the shipped lecture renders: real content, different from its neighbour; the
// aircraft pane changes where the rotation does; the text fits without scrolling.
TEST_F(LessonWindowTest, EveryStepOfTheShippedLectureRenders) {
  const auto path = shippedLesson();
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  start(path);
  QImage previous_window, previous_aircraft;
  std::optional<Rotation> previous_rotation;
  for (int n : rotlab::test::numbersToWalk(static_cast<int>(lesson_.steps.size()))) {
    SCOPED_TRACE("step " + std::to_string(n) + " \"" + step(n).title + "\"");
    controller().goTo(n);
    model_.pause();  // a still picture of the step as it opens
    QCoreApplication::processEvents();
    for (PaneWidget* p : window_->panes()) {
      if (p->isVisible()) {
        ASSERT_TRUE(waitForFrame(p->view()));
      }
    }
    const QImage shot = Exporter(&model_, window_->panes(), window_.get()).windowImage(1);
    keep(shot, QStringLiteral("lesson_step_%1").arg(n, 2, 10, QLatin1Char('0')));
    EXPECT_GT(distinctColours(shot), 150u);
    EXPECT_EQ(window_->lessonView()->body()->verticalScrollBar()->maximum(), 0)
        << "the text does not fit even at the smallest size";
    // Nor is anything cut off at the right (a wide formula): the laid-out text is as wide as the view.
    const QTextBrowser* body = window_->lessonView()->body();
    EXPECT_LE(body->document()->size().width(), body->viewport()->width() + 1.0) << "a line is wider than the text column";
    if (!previous_window.isNull()) {
      EXPECT_GT(changedFraction(shot, previous_window), 0.002);
    }

    PaneWidget* aircraft = window_->pane(Pane::Aircraft);
    QImage aircraft_image;
    if (aircraft->isVisible()) aircraft_image = aircraft->grabImage();
    if (!aircraft_image.isNull() && !previous_aircraft.isNull() && previous_rotation &&
        aircraft_image.size() == previous_aircraft.size() &&
        (previous_rotation->inverse() * model_.rotation()).angleRad() > 5.0 * kPi / 180.0) {
      EXPECT_GT(changedFraction(aircraft_image, previous_aircraft), 0.002) << "the aircraft did not move";
    }
    previous_window = shot;
    previous_aircraft = aircraft_image;
    previous_rotation = model_.rotation();
  }
}

}  // namespace
}  // namespace rotlab::ui
