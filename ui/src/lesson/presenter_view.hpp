#pragma once
// PresenterView (classroom mode): the lecturer's own window on the laptop's screen while the
// projector shows only the slide. It shows the current step (counter, title, text), the next
// step's title and opening line, the speaker notes (N hides and shows them), a wall clock and
// the time since the lesson started, which screen is the projector, and buttons for previous /
// next / black screen / leave. It is a window of the explorer's main window (its child), so
// the lesson's keys (LessonKeyFilter) work here as on the slide. Speaker notes appear only here.

#include <rotlab/lesson/lesson.hpp>

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

class QLabel;
class QPushButton;
class QTextBrowser;

namespace rotlab::ui {

class PresenterView : public QWidget {
  Q_OBJECT

 public:
  explicit PresenterView(QWidget* main_window);

  /// Step `step_number` (1-based) of `lesson` as current, the one after it as next.
  void showStep(const lesson::Lesson& lesson, int step_number);
  void setNotesVisible(bool visible);
  bool notesVisible() const { return notes_visible_; }
  /// What the projector shows ("Projector: screen 2, 1920x1080"; "Projector: black").
  void setProjectorText(const QString& text);
  /// The elapsed time from zero again (a new lesson).
  void restartTimer();

  /// For tests.
  QLabel* currentTitleLabel() const { return current_title_; }
  QTextBrowser* currentText() const { return current_text_; }
  QLabel* nextLabel() const { return next_; }
  QLabel* notesLabel() const { return notes_; }
  QLabel* clockLabel() const { return clock_; }
  QLabel* elapsedLabel() const { return elapsed_; }
  QPushButton* nextButton() const { return next_button_; }
  QPushButton* previousButton() const { return previous_button_; }

 signals:
  void next();
  void previous();
  void blackScreen();
  void leave();

 protected:
  void closeEvent(QCloseEvent* event) override;  // hides it; the lesson goes on

 private:
  void updateClock();

  bool notes_visible_ = true;
  bool has_notes_ = false;
  // The presenter's clock display only: a wall-clock label refreshed once a second. The
  // rotation's time is the model's own clock; nothing here drives it.
  QTimer clock_timer_;
  QElapsedTimer elapsed_timer_;
  QLabel* counter_;
  QLabel* current_title_;
  QTextBrowser* current_text_;
  QLabel* next_;
  QLabel* notes_;
  QLabel* clock_;
  QLabel* elapsed_;
  QLabel* projector_;
  QPushButton* previous_button_;
  QPushButton* next_button_;
};

}  // namespace rotlab::ui
