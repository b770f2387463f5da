// The default layout fits small screens: at 1280x800 and 1400x900 (and at the size rotlab-gui
// opens at on a 1280x800 screen under a window manager) every editor, raised in turn, shows all its controls whole (no scroll
// bar, nothing cut by a parent's or a scroll area's edge); the Exercise panel shows its Check
// button and its feedback for every kind of exercise after a wrong answer; the panes keep most
// of the window with the aircraft pane top left; the hint on the status bar fits.
#include "gui_test_support.hpp"
#include "../common/sanitized_build.hpp"

#include "default_layout.hpp"
#include "exercise_panel.hpp"
#include "keyframe_panel.hpp"
#include <rotlab/ui/main_window.hpp>
#include <rotlab/ui/rotation_model.hpp>

#include <rotlab/exercise/exercise.hpp>

#include <QAbstractButton>
#include <QAbstractScrollArea>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QList>
#include <QScrollArea>
#include <QScrollBar>
#include <QSlider>
#include <QTest>
#include <QStatusBar>
#include <QTabBar>

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace rotlab::ui {
namespace {

using test::waitUntil;

struct WindowSize {
  int width_px;
  int height_px;
};

void PrintTo(const WindowSize& size, std::ostream* out) { *out << size.width_px << "x" << size.height_px; }

/// What rotlab-gui opens at on a 1280x800 screen under a window manager (room for its frame).
WindowSize framedOn1280x800() {
  const QSize size = defaultWindowSize(QRect(0, 0, 1280, 800));
  return {size.width(), size.height()};
}

std::string describe(const QWidget* w) {
  std::ostringstream out;
  out << w->metaObject()->className();
  if (!w->objectName().isEmpty()) out << " '" << w->objectName().toStdString() << "'";
  if (const auto* b = qobject_cast<const QAbstractButton*>(w)) out << " \"" << b->text().toStdString() << "\"";
  if (const auto* l = qobject_cast<const QLabel*>(w)) out << " \"" << l->text().left(40).toStdString() << "\"";
  return out.str();
}

/// The controls a student reads or uses. The parts inside a spin box or combo box are theirs.
bool isCheckedControl(const QWidget* w) {
  for (const QWidget* p = w->parentWidget(); p != nullptr; p = p->parentWidget())
    if (qobject_cast<const QAbstractSpinBox*>(p) || qobject_cast<const QComboBox*>(p)) return false;
  if (qobject_cast<const QTabBar*>(w->parentWidget())) return false;  // a tab bar's scroll arrows
  return qobject_cast<const QAbstractButton*>(w) || qobject_cast<const QLineEdit*>(w) ||
         qobject_cast<const QAbstractSpinBox*>(w) || qobject_cast<const QComboBox*>(w) ||
         qobject_cast<const QSlider*>(w) || qobject_cast<const QLabel*>(w);
}

/// Every visible control of `dock` lies wholly inside each of its ancestors up to the dock
/// (so inside its scroll area's viewport too); the dock's scroll area shows no scroll bar.
/// Returns the failures, one line each.
std::vector<std::string> clippedControls(const QDockWidget* dock) {
  std::vector<std::string> failures;
  const std::string where = dock->windowTitle().toStdString() + ": ";
  if (const auto* area = qobject_cast<const QAbstractScrollArea*>(dock->widget())) {
    if (area->verticalScrollBar()->isVisible()) failures.push_back(where + "needs a vertical scroll bar");
    if (area->horizontalScrollBar()->isVisible()) failures.push_back(where + "needs a horizontal scroll bar");
  }
  for (const QWidget* w : dock->widget()->findChildren<QWidget*>()) {
    if (!w->isVisible() || !isCheckedControl(w)) continue;
    // A label squeezed below the height its (wrapped) text needs shows it cut.
    if (const auto* label = qobject_cast<const QLabel*>(w);
        label != nullptr && !label->text().isEmpty() && label->heightForWidth(label->width()) > label->height()) {
      std::ostringstream out;
      out << where << describe(w) << " is " << label->height() << " px high, its text needs "
          << label->heightForWidth(label->width());
      failures.push_back(out.str());
    }
    for (const QWidget* a = w->parentWidget(); a != nullptr; a = a->parentWidget()) {
      const QRect in_ancestor(w->mapTo(a, QPoint(0, 0)), w->size());
      if (!a->rect().contains(in_ancestor)) {
        std::ostringstream out;
        out << where << describe(w) << " at " << in_ancestor.x() << "," << in_ancestor.y() << " size "
            << in_ancestor.width() << "x" << in_ancestor.height() << " is cut by " << describe(a) << " of size "
            << a->width() << "x" << a->height();
        failures.push_back(out.str());
        break;
      }
      if (a == dock) break;
    }
  }
  return failures;
}

/// A wrong answer of the right shape, for a verdict with feedback: the key's numbers in the
/// reverse order (the classic mistake for Euler angles), or another class of matrix.
QString wrongAnswer(const exercise::Key& key) {
  if (key.shape == exercise::AnswerShape::Classification)
    return key.matrix_class == MatrixClass::Rotation ? QStringLiteral("reflection") : QStringLiteral("rotation");
  QStringList numbers;
  for (auto v = key.values.rbegin(); v != key.values.rend(); ++v) numbers << QString::number(*v + 3.0, 'g', 8);
  return numbers.join(QStringLiteral(", "));
}

class LayoutFitTest : public ::testing::TestWithParam<WindowSize> {
 protected:
  void SetUp() override {
    // Away from gimbal lock, as rotlab-gui starts: the layout must leave room for the
    // Euler editor's lock note that appears later.
    model_.setEulerAnglesRad({degToRad(45.0), degToRad(30.0), degToRad(20.0)});
    ASSERT_FALSE(model_.gimbalNearLock());
    window_ = test::showWindow(&model_, QSize(GetParam().width_px, GetParam().height_px));
    ASSERT_TRUE(waitUntil([this] { return window_->isVisible() && window_->size() == expectedSize(); }))
        << "the window is " << window_->width() << "x" << window_->height();
    settle();
  }

  QSize expectedSize() const { return {GetParam().width_px, GetParam().height_px}; }

  /// Processes events until no widget of the window moves or resizes for three rounds in a
  /// row (at most 3 s): on a loaded machine the X server's replies and Qt's posted layout
  /// requests can take several rounds to arrive.
  void settle() const {
    QElapsedTimer waited;
    waited.start();
    QList<QRect> before;
    int stable_rounds = 0;
    while (stable_rounds < 3 && waited.elapsed() < 3000) {
      QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
      QList<QRect> now;
      for (const QWidget* w : window_->findChildren<QWidget*>()) now.push_back(QRect(w->mapTo(window_.get(), QPoint(0, 0)), w->size()));
      stable_rounds = now == before ? stable_rounds + 1 : 0;
      before = std::move(now);
    }
  }

  QDockWidget* raise(QDockWidget* dock) {
    dock->show();
    dock->raise();
    settle();
    return dock;
  }

  QDockWidget* exerciseDock() const { return window_->docks().editor(Editor::Exercise); }

  RotationModel model_;
  std::unique_ptr<MainWindow> window_;
};

TEST_P(LayoutFitTest, EveryEditorShowsItsControlsWhole) {
  // At the start, and at gimbal lock (the Euler editor's longest note) with keyframes.
  for (const bool at_lock : {false, true}) {
    SCOPED_TRACE(at_lock ? "at gimbal lock, with keyframes" : "at the start");
    if (at_lock) {
      window_->keyframePanel()->loadDemo();
      model_.applyPreset(Preset::GimbalLock);
      ASSERT_TRUE(model_.gimbalNearLock());
    }
    for (QDockWidget* dock : window_->docks().editorDocks()) {
      raise(dock);
      ASSERT_TRUE(dock->isVisible()) << dock->windowTitle().toStdString();
      EXPECT_TRUE(window_->rect().contains(QRect(dock->mapTo(window_.get(), QPoint(0, 0)), dock->size())))
          << dock->windowTitle().toStdString() << " lies partly outside the window";
      for (const std::string& failure : clippedControls(dock)) ADD_FAILURE() << failure;
    }
  }
}

TEST_P(LayoutFitTest, ExerciseCheckAndFeedbackShowWholeForEveryKind) {
  ExercisePanel* panel = window_->exercisePanel();
  auto* answer = panel->findChild<QLineEdit*>(QStringLiteral("exerciseAnswer"));
  auto* check = panel->findChild<QAbstractButton*>(QStringLiteral("exerciseCheck"));
  auto* verdict = panel->findChild<QLabel*>(QStringLiteral("exerciseVerdict"));
  ASSERT_TRUE(answer && check && verdict);
  const auto& kinds = exercise::allKinds();
  for (int number : rotlab::test::numbersToWalk(static_cast<int>(kinds.size()), 3)) {
    const exercise::Kind kind = kinds[static_cast<std::size_t>(number - 1)];
    SCOPED_TRACE("kind " + std::to_string(static_cast<int>(kind)));
    panel->setExercise(exercise::generate(kind, 7), QStringLiteral("seed 7"));
    answer->setText(wrongAnswer(panel->currentKey()));
    ASSERT_TRUE(panel->checkAnswer()) << "the answer was not readable: " << answer->text().toStdString();
    raise(exerciseDock());
    ASSERT_TRUE(verdict->isVisible() && check->isVisible());
    for (const std::string& failure : clippedControls(exerciseDock())) ADD_FAILURE() << failure;
    // With the worked solution shown below the feedback, everything stays whole and in view.
    panel->showSolution();
    settle();
    for (const std::string& failure : clippedControls(exerciseDock())) ADD_FAILURE() << "solution shown: " << failure;
  }
}

TEST_P(LayoutFitTest, PanesKeepMostOfTheWindowAircraftFirst) {
  long long pane_area = 0;
  const QDockWidget* aircraft = window_->docks().pane(Pane::Aircraft);
  const QPoint aircraft_at = aircraft->mapTo(window_.get(), QPoint(0, 0));
  for (const QDockWidget* dock : window_->docks().paneDocks()) {
    ASSERT_TRUE(dock->isVisible());
    pane_area += static_cast<long long>(dock->width()) * dock->height();
    const QPoint at = dock->mapTo(window_.get(), QPoint(0, 0));
    EXPECT_LE(aircraft_at.x(), at.x());
    EXPECT_LE(aircraft_at.y(), at.y());
  }
  const double window_area = static_cast<double>(window_->width()) * window_->height();
  EXPECT_GE(static_cast<double>(pane_area) / window_area, 0.5);
  for (const QDockWidget* dock : window_->docks().paneDocks()) {
    EXPECT_GE(dock->width(), 280) << dock->windowTitle().toStdString();
    EXPECT_GE(dock->height(), 250) << dock->windowTitle().toStdString();
  }
}

TEST_P(LayoutFitTest, HintFitsOnTheStatusBar) {
  auto* hint = window_->statusBar()->findChild<QLabel*>(QStringLiteral("statusHint"));
  ASSERT_NE(hint, nullptr);
  EXPECT_TRUE(hint->isVisible());
  EXPECT_TRUE(hint->text().startsWith(QStringLiteral("Drag the aircraft to turn it"))) << hint->text().toStdString();
  EXPECT_LE(hint->fontMetrics().horizontalAdvance(hint->text()), hint->contentsRect().width()) << hint->text().toStdString();
  // Left of the sequence and the rotation, not under them.
  for (const QLabel* label : window_->statusBar()->findChildren<QLabel*>()) {
    if (label == hint || !label->isVisible()) continue;
    EXPECT_LE(hint->geometry().right(), label->geometry().left()) << label->text().toStdString();
  }
  // A message covers it; when the message goes, it is back.
  window_->statusBar()->showMessage(QStringLiteral("a message"));
  EXPECT_FALSE(hint->isVisible());
  window_->statusBar()->clearMessage();
  EXPECT_TRUE(hint->isVisible());
  // A message that arrives while the bar is hidden (classroom mode hides it; leaving a lesson
  // shows it again with "Left the lesson at step ...") still covers the hint, not over it.
  window_->statusBar()->hide();
  window_->statusBar()->showMessage(QStringLiteral("Left the lesson"));
  window_->statusBar()->show();
  QCoreApplication::processEvents();
  EXPECT_FALSE(hint->isVisible());
  window_->statusBar()->clearMessage();
  EXPECT_TRUE(hint->isVisible());
}

// The session's "Restored your last session" is shown before the window is: once the window
// appears the message is on the bar alone.
TEST(LayoutFitBeforeShow, AMessageShownBeforeTheWindowCoversTheHint) {
  RotationModel model;
  MainWindow window(&model);
  window.statusBar()->showMessage(QStringLiteral("Restored your last session"));
  window.resize(1280, 800);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  auto* hint = window.statusBar()->findChild<QLabel*>(QStringLiteral("statusHint"));
  ASSERT_NE(hint, nullptr);
  EXPECT_FALSE(hint->isVisible());
  window.statusBar()->clearMessage();
  EXPECT_TRUE(hint->isVisible());
}

INSTANTIATE_TEST_SUITE_P(LayoutFit, LayoutFitTest,
                         ::testing::Values(WindowSize{1280, 800}, WindowSize{1400, 900}, framedOn1280x800()),
                         [](const ::testing::TestParamInfo<WindowSize>& info) {
                           return std::to_string(info.param.width_px) + "x" + std::to_string(info.param.height_px);
                         });

}  // namespace
}  // namespace rotlab::ui
