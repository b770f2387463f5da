// A lesson leaves no trace in the explorer: every dock, editor and widget of the explorer has
// the same geometry, font and visibility after a lesson as before it (the window's state,
// toolbar and status bar included); the session file never holds the
// lesson's layout, also when the window is closed inside a lesson. And in a lesson the panes
// the step names get the screen, the editor its `try:` works with in front, sized to its content.
#include "gui_test_support.hpp"
#include "exercise_panel.hpp"

#include "lesson/classroom_mode.hpp"
#include "lesson/lesson_controller.hpp"
#include "lesson/lesson_view.hpp"
#include <rotlab/ui/main_window.hpp>
#include <rotlab/ui/pane_widget.hpp>
#include <rotlab/ui/rotation_model.hpp>
#include <rotlab/ui/session_file.hpp>
#include <rotlab/ui/session_keeper.hpp>

#include <rotlab/lesson/lesson.hpp>

#include <QApplication>
#include <QDockWidget>
#include <QFile>
#include <QFontInfo>
#include <QPointer>
#include <QScreen>
#include <QScrollArea>
#include <QStatusBar>
#include <QTabBar>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <sstream>
#include <vector>

namespace rotlab::ui {
namespace {

using test::waitUntil;

std::filesystem::path smallLesson() { return std::filesystem::path(ROTLAB_LESSON_TEST_DATA) / "small.md"; }

// What the user sees of one widget.
struct Look {
  QPointer<QWidget> widget;
  QRect rect_in_window;
  int font_px = 0;
  bool visible = false;
  bool on_screen = false;
};

std::string describe(const QWidget* w) {
  std::ostringstream out;
  out << w->metaObject()->className() << " '" << w->objectName().toStdString() << "'";
  if (const auto* dock = qobject_cast<const QDockWidget*>(w)) out << " (dock " << dock->windowTitle().toStdString() << ")";
  return out.str();
}

std::vector<Look> lookOf(QMainWindow& window) {
  std::vector<Look> looks;
  for (QWidget* w : window.findChildren<QWidget*>()) {
    if (w->isWindow()) continue;  // menus, dialogs: their own windows
    Look look;
    look.widget = w;
    look.visible = w->isVisible();
    look.rect_in_window = QRect(w->mapTo(&window, QPoint(0, 0)), w->size());
    // A dock behind a tab is "visible" but parked outside the window: only what is on screen counts.
    look.on_screen = look.visible && window.rect().intersects(look.rect_in_window);
    look.font_px = QFontInfo(w->font()).pixelSize();
    looks.push_back(look);
  }
  return looks;
}

// Every widget of `before` looks the same now (widgets made by the lesson are not in `before`).
void expectSameLook(const std::vector<Look>& before, QMainWindow& window) {
  int compared = 0;
  for (const Look& was : before) {
    ASSERT_FALSE(was.widget.isNull());
    QWidget* w = was.widget;
    const std::string name = describe(w);
    if (qobject_cast<QTabBar*>(w) != nullptr && w->parentWidget() == &window) continue;  // pooled: tabBars()
    // The lesson's exercise stays in the Exercise panel (content, like the rotation): its labels
    // are as tall as the new statement.
    bool in_exercise_panel = false;
    for (QWidget* a = w; a != nullptr && !in_exercise_panel; a = a->parentWidget())
      in_exercise_panel = qobject_cast<ExercisePanel*>(a) != nullptr;
    if (in_exercise_panel) continue;
    const bool seen = was.on_screen || (w->isVisible() && window.rect().intersects(QRect(w->mapTo(&window, QPoint(0, 0)), w->size())));
    if (seen && w->isVisible() != was.visible)  // behind a tab, off screen: not seen
      ADD_FAILURE() << name << ": visible " << w->isVisible() << ", was " << was.visible;
    const int font_px = QFontInfo(w->font()).pixelSize();
    if (font_px != was.font_px) ADD_FAILURE() << name << ": font " << font_px << " px, was " << was.font_px;
    const QRect now(w->mapTo(&window, QPoint(0, 0)), w->size());
    const bool on_screen = w->isVisible() && window.rect().intersects(now);
    if (on_screen != was.on_screen) ADD_FAILURE() << name << ": on screen " << on_screen << ", was " << was.on_screen;
    if (was.on_screen && on_screen) {
      if (now != was.rect_in_window)
        ADD_FAILURE() << name << ": at " << now.x() << "," << now.y() << " " << now.width() << "x" << now.height()
                      << ", was " << was.rect_in_window.x() << "," << was.rect_in_window.y() << " "
                      << was.rect_in_window.width() << "x" << was.rect_in_window.height();
    }
    ++compared;
  }
  EXPECT_GT(compared, 100) << "the explorer has many widgets";
}

// The window's dock tab bars on screen (QMainWindow reuses them, so they are compared by what
// they show): position, size, tab titles and the current tab.
std::vector<std::string> tabBars(QMainWindow& window) {
  std::vector<std::string> bars;
  for (QTabBar* bar : window.findChildren<QTabBar*>(Qt::FindDirectChildrenOnly)) {
    if (!bar->isVisible() || !window.rect().intersects(bar->geometry())) continue;
    std::ostringstream out;
    out << bar->x() << "," << bar->y() << " " << bar->width() << "x" << bar->height() << " current " << bar->currentIndex();
    for (int i = 0; i < bar->count(); ++i) out << " [" << bar->tabText(i).toStdString() << "]";
    bars.push_back(out.str());
  }
  std::sort(bars.begin(), bars.end());
  return bars;
}

class LessonLayoutTest : public ::testing::Test {
 protected:
  void open(int width, int height) {
    window_ = test::showWindow(&model_, QSize(width, height));
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    ASSERT_TRUE(test::waitForEveryPane(*window_));
    settle();
  }
  // Layout requests and deferred resizes run.
  void settle() { waitUntil([] { return false; }, 300); }

  RotationModel model_;
  std::unique_ptr<MainWindow> window_;
};

TEST_F(LessonLayoutTest, LeavingALessonGivesTheExplorerBackExactly) {
  open(1400, 900);
  const std::vector<Look> before = lookOf(*window_);
  const std::vector<std::string> tabs_before = tabBars(*window_);
  ASSERT_EQ(tabs_before.size(), 2u) << "the explorer's two tab groups";
  const QRect geometry = window_->geometry();
  const RotationModel::Snapshot model_before = model_.snapshot();

  window_->startLesson(lesson::loadLesson(smallLesson()), 1, /*full_screen=*/true);
  settle();
  ASSERT_NE(window_->geometry(), geometry) << "a full-screen lesson takes the screen";
  for (int n = 2; n <= window_->lessonController()->stepCount(); ++n) {
    window_->lessonController()->goTo(n);
    settle();
  }
  window_->lessonController()->goTo(2);
  settle();
  window_->leaveLesson();
  // The lesson changed the rotation and keys (they stay, on purpose): the same content again,
  // so that only the layout is compared.
  model_.restore(model_before);
  window_->statusBar()->clearMessage();  // "Left the lesson" is a message, not the layout
  settle();

  EXPECT_EQ(window_->geometry(), geometry);
  EXPECT_FALSE(window_->windowState() & Qt::WindowFullScreen);
  EXPECT_TRUE(window_->styleSheet().isEmpty());
  expectSameLook(before, *window_);
  EXPECT_EQ(tabBars(*window_), tabs_before);
}

TEST_F(LessonLayoutTest, TheSavedLayoutIsNeverTheLessonsEvenWhenClosingInALesson) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString session_path = dir.filePath(QStringLiteral("session.json"));
  auto keeper = std::make_unique<session::SessionKeeper>(&model_, session_path);
  keeper->restoreModel();  // nothing yet: the default layout
  open(1400, 900);
  keeper->attach(window_.get());
  settle();
  const QByteArray explorer_state = window_->saveState();
  const QByteArray explorer_geometry = window_->saveGeometry();

  window_->startLesson(lesson::loadLesson(smallLesson()), 3, /*full_screen=*/true);
  settle();
  ASSERT_NE(window_->saveState(), explorer_state) << "the lesson has its own layout";
  // An autosave in the lesson (what a crash leaves): the explorer's layout.
  ASSERT_TRUE(keeper->saveNow());
  session::SessionData saved = session::readSessionFile(session_path);
  EXPECT_EQ(saved.window_state, explorer_state);
  EXPECT_EQ(saved.window_geometry, explorer_geometry);

  // Quitting in the lesson: the session's last write holds the explorer's layout.
  window_->close();
  saved = session::readSessionFile(session_path);
  EXPECT_TRUE(saved.clean_exit);
  EXPECT_EQ(saved.window_state, explorer_state);
  EXPECT_EQ(saved.window_geometry, explorer_geometry);
  EXPECT_FALSE(saved.window_state.contains("lesson_text")) << "no lesson dock in a saved layout";
  EXPECT_FALSE(saved.window_state.contains("lesson_matrix"));

  // The next start (the session restored into a new window) shows the explorer: the toolbar,
  // all panes.
  window_.reset();
  keeper.reset();
  RotationModel again;
  session::SessionKeeper next_keeper(&again, session_path);
  next_keeper.restoreModel();
  MainWindow next(&again);
  next_keeper.attach(&next);
  next.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&next));
  settle();
  EXPECT_FALSE(next.windowState() & Qt::WindowFullScreen);
  EXPECT_EQ(next.size(), QSize(1400, 900));
  for (QToolBar* bar : next.findChildren<QToolBar*>()) EXPECT_TRUE(bar->isVisible()) << bar->objectName().toStdString();
  EXPECT_TRUE(next.statusBar()->isVisible());
  for (PaneWidget* p : next.panes()) EXPECT_TRUE(p->isVisible()) << keyword(p->kind());
  EXPECT_EQ(next.saveState(), explorer_state);
}

// The dock (and its tab bar) a widget is in front in: visible, its area on screen.
bool inFront(QDockWidget* dock) { return dock->isVisible() && !dock->visibleRegion().isEmpty() && dock->widget()->isVisible(); }

TEST_F(LessonLayoutTest, TheStepsPanesGetTheScreenAndTheTryEditorIsInFront) {
  open(1600, 900);
  window_->setGeometry(QRect(QPoint(0, 0), QSize(1920, 1080)));
  ASSERT_TRUE(waitUntil([this] { return window_->size() == QSize(1920, 1080); }, 30000)) << window_->width();
  // Step 1 of a two-pane lesson, then the one-pane steps: sphere, then aircraft.
  lesson::Lesson lesson = lesson::parseLesson(
      "---\ntitle: Two\npanes: sphere, aircraft\neditors: keyframes\ntry: Watch the traces\n---\nText.\n"
      "---\ntitle: Sphere\npanes: sphere\neditors: euler, keyframes\ntry: Drag a slider\n---\nText.\n"
      "---\ntitle: Exercise\npanes: aircraft\neditors: euler\nexercise: generate axis-angle-to-euler 3\n---\nText.\n",
      "inline.md");
  window_->startLesson(std::move(lesson), 1, /*full_screen=*/false);
  settle();
  const double window_area = 1920.0 * 1080.0;
  auto area = [](QWidget* w) { return static_cast<double>(w->width()) * w->height(); };
  QDockWidget* sphere = window_->docks().pane(Pane::Sphere);
  QDockWidget* aircraft = window_->docks().pane(Pane::Aircraft);
  EXPECT_GE(area(sphere) + area(aircraft), 0.5 * window_area);
  EXPECT_TRUE(inFront(window_->docks().editor(Editor::Keyframes)));

  window_->lessonController()->goTo(2);
  settle();
  ASSERT_TRUE(sphere->isVisible());
  EXPECT_GE(area(sphere), 0.5 * window_area) << sphere->width() << "x" << sphere->height();
  EXPECT_GE(std::min(sphere->width(), sphere->height()), 800) << "readable from the back of a hall";
  // The try editor (the first the step names) in front, as tall as its content asks.
  QDockWidget* euler = window_->docks().editor(Editor::Euler);
  const auto* scroll = qobject_cast<QScrollArea*>(euler->widget());
  ASSERT_NE(scroll, nullptr);
  const int content_h = scroll->widget()->sizeHint().height();
  EXPECT_GE(scroll->viewport()->height(), content_h) << "the editor shows whole";
  EXPECT_LE(euler->height(), content_h + 120) << "no more than its content (and the tab bar)";
  EXPECT_LE(area(euler), 0.2 * window_area);

  window_->lessonController()->goTo(3);
  settle();
  EXPECT_GE(area(aircraft), 0.5 * window_area);
  EXPECT_TRUE(inFront(window_->docks().editor(Editor::Exercise))) << "a step's exercise is its try";
  window_->leaveLesson();
}

}  // namespace
}  // namespace rotlab::ui
