// The presenter view with two screens (an Xvfb with two X screens: the laptop 1280x800 and the
// projector 1920x1080): the slide - the lesson window, full screen - is on the projector, the
// presenter view on the screen the window started on; the speaker notes are in the presenter
// view's widgets and in none of the slide's; the keys and buttons of the presenter view move
// the slide. Skipped (visibly) when the X server has one screen.
#include "gui_test_support.hpp"

#include "lesson/blank_screen.hpp"
#include "lesson/classroom_mode.hpp"
#include "lesson/lesson_controller.hpp"
#include "lesson/lesson_screens.hpp"
#include "lesson/lesson_view.hpp"
#include "lesson/presenter_view.hpp"
#include <rotlab/ui/main_window.hpp>
#include <rotlab/ui/pane_widget.hpp>
#include <rotlab/ui/rotation_model.hpp>

#include <rotlab/lesson/lesson.hpp>

#include <QGuiApplication>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QScreen>
#include <QTest>
#include <QTextBrowser>

#include <gtest/gtest.h>

namespace rotlab::ui {
namespace {

using test::waitUntil;

// The texts of every label and text browser under `root`, except under `except`.
QStringList textsUnder(const QWidget* root, const QWidget* except) {
  QStringList texts;
  for (const QWidget* w : root->findChildren<QWidget*>()) {
    if (except != nullptr && (w == except || except->isAncestorOf(w))) continue;
    if (const auto* label = qobject_cast<const QLabel*>(w)) texts << label->text();
    if (const auto* browser = qobject_cast<const QTextBrowser*>(w)) texts << browser->toPlainText();
  }
  return texts;
}

bool anyContains(const QStringList& texts, const QString& part) {
  for (const QString& t : texts)
    if (t.contains(part)) return true;
  return false;
}

TEST(PresenterView, TheSlideOnTheProjectorTheNotesOnlyOnTheLaptop) {
  const QList<QScreen*> screens = QGuiApplication::screens();
  if (screens.size() < 2)
    GTEST_SKIP() << "one screen only; run under xvfb-run -s \"-screen 0 1280x800x24 -screen 1 1920x1080x24\"";
  QScreen* laptop = screens[0];
  QScreen* projector = screens[1];
  RotationModel model;
  MainWindow window(&model);
  window.setScreen(laptop);
  window.resize(1200, 750);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_EQ(window.screen(), laptop);
  const QRect explorer_geometry = window.geometry();

  const std::filesystem::path path = std::filesystem::path(ROTLAB_LESSON_TEST_DATA) / "small.md";
  const lesson::Lesson lesson = lesson::loadLesson(path);
  window.startLesson(lesson::loadLesson(path), 1, /*full_screen=*/true);
  LessonScreens* lesson_screens = window.classroom()->screens();
  ASSERT_NE(lesson_screens, nullptr);
  ASSERT_TRUE(waitUntil([&] { return lesson_screens->presenterShown() && window.isVisible(); }, 30000)) ;
  waitUntil([] { return false; }, 500);

  // Where each window is.
  EXPECT_EQ(lesson_screens->presenterScreen(), laptop);
  EXPECT_EQ(lesson_screens->projectorScreen(), projector);
  EXPECT_EQ(window.screen(), projector) << "the slide is on the projector";
  EXPECT_EQ(window.size(), projector->geometry().size()) << "full screen there";
  PresenterView* presenter = lesson_screens->presenter();
  ASSERT_NE(presenter, nullptr);
  EXPECT_TRUE(presenter->isWindow());
  EXPECT_EQ(presenter->screen(), laptop);
  EXPECT_TRUE(laptop->geometry().contains(presenter->geometry())) << "the presenter view is on the laptop";

  // Notes: in the presenter view only.
  const QString notes = QString::fromStdString(lesson.steps[0].notes);
  ASSERT_FALSE(notes.isEmpty());
  EXPECT_TRUE(presenter->notesLabel()->isVisible());
  EXPECT_TRUE(presenter->notesLabel()->text().contains(notes));
  EXPECT_FALSE(anyContains(textsUnder(&window, presenter), notes)) << "the projected window shows the notes";
  // Current and next step, the clock and the timer.
  EXPECT_EQ(presenter->currentTitleLabel()->text().toStdString(), lesson.steps[0].title);
  EXPECT_TRUE(presenter->nextLabel()->text().contains(QString::fromStdString(lesson.steps[1].title)));
  EXPECT_TRUE(QRegularExpression(QStringLiteral("^\\d\\d:\\d\\d$")).match(presenter->clockLabel()->text()).hasMatch())
      << presenter->clockLabel()->text().toStdString();
  EXPECT_TRUE(QRegularExpression(QStringLiteral("^\\d+:\\d\\d:\\d\\d$")).match(presenter->elapsedLabel()->text()).hasMatch())
      << presenter->elapsedLabel()->text().toStdString();

  // The presenter's keys and buttons move the slide.
  QTest::keyClick(presenter, Qt::Key_PageDown);
  QCoreApplication::processEvents();
  EXPECT_EQ(window.lessonController()->stepNumber(), 2);
  EXPECT_EQ(window.lessonView()->titleLabel()->text().toStdString(), lesson.steps[1].title);
  EXPECT_EQ(presenter->currentTitleLabel()->text().toStdString(), lesson.steps[1].title);
  presenter->nextButton()->click();
  EXPECT_EQ(window.lessonController()->stepNumber(), 3);
  presenter->previousButton()->click();
  QTest::keyClick(presenter, Qt::Key_Left);
  QCoreApplication::processEvents();
  EXPECT_EQ(window.lessonController()->stepNumber(), 1);
  EXPECT_EQ(window.lessonView()->titleLabel()->text().toStdString(), lesson.steps[0].title);
  // And the slide's keys move the presenter view.
  QTest::keyClick(window.lessonView(), Qt::Key_Space);
  QCoreApplication::processEvents();
  EXPECT_EQ(presenter->currentTitleLabel()->text().toStdString(), lesson.steps[1].title);
  QTest::keyClick(presenter, Qt::Key_Home);
  QCoreApplication::processEvents();
  // N in the presenter view: its notes off and on; never on the slide.
  QTest::keyClick(presenter, Qt::Key_N);
  QCoreApplication::processEvents();
  EXPECT_FALSE(presenter->notesLabel()->isVisible());
  QTest::keyClick(presenter, Qt::Key_N);
  QCoreApplication::processEvents();
  EXPECT_TRUE(presenter->notesLabel()->isVisible());
  EXPECT_FALSE(anyContains(textsUnder(&window, presenter), notes));
  // B blanks the projector, not the presenter view; any key brings the slide back.
  QTest::keyClick(presenter, Qt::Key_B);
  QCoreApplication::processEvents();
  EXPECT_TRUE(window.blankScreen()->isBlanking());
  EXPECT_TRUE(presenter->isVisible());
  QTest::keyClick(presenter, Qt::Key_X);
  QCoreApplication::processEvents();
  EXPECT_FALSE(window.blankScreen()->isBlanking());

  // Escape: the explorer back on the laptop, where it was; the presenter view closed.
  QTest::keyClick(presenter, Qt::Key_Escape);
  QCoreApplication::processEvents();
  EXPECT_FALSE(window.isLessonActive());
  EXPECT_FALSE(lesson_screens->presenterShown());
  ASSERT_TRUE(waitUntil([&] { return window.screen() == laptop && window.geometry() == explorer_geometry; }, 30000))
      << window.geometry().x() << "," << window.geometry().y() << " " << window.width() << "x" << window.height();
}

// The presenter view is a window of its own: File > Quit's Ctrl+Q works there too.
TEST(PresenterView, CtrlQInThePresenterViewQuits) {
  const QList<QScreen*> screens = QGuiApplication::screens();
  if (screens.size() < 2)
    GTEST_SKIP() << "one screen only; run under xvfb-run -s \"-screen 0 1280x800x24 -screen 1 1920x1080x24\"";
  RotationModel model;
  MainWindow window(&model);
  window.setScreen(screens[0]);
  window.resize(1200, 750);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  const std::filesystem::path path = std::filesystem::path(ROTLAB_LESSON_TEST_DATA) / "small.md";
  window.startLesson(lesson::loadLesson(path), 1, /*full_screen=*/true);
  LessonScreens* lesson_screens = window.classroom()->screens();
  ASSERT_NE(lesson_screens, nullptr);
  ASSERT_TRUE(waitUntil([&] { return lesson_screens->presenterShown() && window.isVisible(); }, 30000));
  PresenterView* presenter = lesson_screens->presenter();
  presenter->activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(presenter));
  QTest::keyClick(presenter, Qt::Key_Q, Qt::ControlModifier);
  QCoreApplication::processEvents();
  EXPECT_FALSE(window.isVisible()) << "the explorer closed";
  EXPECT_FALSE(presenter->isVisible()) << "and its presenter view with it";
}

}  // namespace
}  // namespace rotlab::ui
