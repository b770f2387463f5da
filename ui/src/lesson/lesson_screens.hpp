#pragma once
// LessonScreens (classroom mode): which screen shows what while a lesson runs. With two
// screens (a laptop and a projector) the slide - the main window, full screen - goes to the
// projector and the presenter view (PresenterView: current and next step, speaker notes,
// clock, timer) opens on the laptop: the screen the window was on when the lesson started.
// The projector is the other screen, or the one chosen (setProjectorScreen()). With one
// screen there is no presenter view unless asked for (setPresenterForced(), to rehearse):
// everything on that screen may be what the hall sees, so N then opens the presenter view as
// a window of its own, and N again closes it. Speaker notes never appear on the slide.
// Windows are placed per QScreen: within one virtual desktop by geometry, onto another X
// screen by QWidget::setScreen() (Qt makes the window anew there).

#include <rotlab/lesson/lesson.hpp>

#include <QObject>
#include <QPointer>
#include <QScreen>

class QWidget;

namespace rotlab::ui {

class PresenterView;

class LessonScreens : public QObject {
  Q_OBJECT

 public:
  explicit LessonScreens(QWidget* window, QObject* parent = nullptr);

  /// The projector: index into QGuiApplication::screens() (0-based); -1 (the default) picks the
  /// first screen other than the window's. An index out of range is ignored (the default).
  void setProjectorScreen(int index) { projector_index_ = index; }
  int projectorScreenIndex() const { return projector_index_; }
  /// The presenter view also with one screen (in its own window beside the slide).
  void setPresenterForced(bool forced) { presenter_forced_ = forced; }

  /// At the lesson's start: picks the screens, moves the window onto the projector and opens
  /// the presenter view (two screens, or forced). Call before the window goes full screen.
  void begin();
  /// At the lesson's end: the presenter view closes, the window returns to `screen` (its
  /// screen before the lesson; its geometry is the caller's).
  void end(QScreen* screen);
  /// The step to show; `lesson` must live until end().
  void showStep(const lesson::Lesson& lesson, int step_number);
  /// N: the notes in the presenter view; with one screen (not forced) the presenter view
  /// itself opens (true) or closes (false).
  void setNotesVisible(bool visible);
  /// A short description of the projector's state for the presenter ("black", ...); "" = the slide.
  void setProjectorBlank(const QString& what);

  PresenterView* presenter() const { return presenter_; }
  bool presenterShown() const;
  QScreen* projectorScreen() const { return projector_; }
  QScreen* presenterScreen() const { return presenter_screen_; }
  /// Moves a top-level widget onto `screen`, its size kept within the screen's available area.
  static void moveToScreen(QWidget* window, QScreen* screen);

 signals:
  void next();
  void previous();
  void blackScreen();
  void leave();

 private:
  void ensurePresenter();
  void showPresenter();
  void updateProjectorText();

  QWidget* window_;
  PresenterView* presenter_ = nullptr;
  QPointer<QScreen> projector_;
  QPointer<QScreen> presenter_screen_;
  int projector_index_ = -1;
  bool presenter_forced_ = false;
  bool two_screens_ = false;
  QString blank_;
  const lesson::Lesson* lesson_ = nullptr;  // the controller's, while a lesson runs
  int step_number_ = 1;
};

}  // namespace rotlab::ui
