#pragma once
// ClassroomMode (the Lesson menu): presents a lesson in the explorer's window. start() shows a
// lesson's text beside the panes (the lesson layout and the lecture-hall theme, full screen by
// default); each step puts its state into the model (LessonController) and shows the panes
// and editors it names (looked up in the window's DockRegistry); the presenter's keys move
// through the steps (LessonKeyFilter); leave() (Escape) puts the explorer's layout back and
// keeps the current rotation, keyframes and all. It owns every lesson widget and the state to
// restore; what the panes show for a lesson (the matrix under study, the larger pane texts)
// goes through the model's view state.

#include <rotlab/lesson/lesson.hpp>

#include <QByteArray>
#include <QFont>
#include <QPointer>
#include <QObject>
#include <QRect>
#include <QScreen>
#include <QSize>
#include <QString>

#include <optional>
#include <utility>
#include <vector>

class QAction;
class QDockWidget;
class QMainWindow;
class QMenu;
class QToolBar;

namespace rotlab::ui {

class BlankScreen;
class DockRegistry;
class ExercisePanel;
class KeyframePanel;
class LessonController;
class LessonKeyFilter;
class LessonScreens;
class LessonView;
class PaneWidget;
class RotationModel;

class ClassroomMode : public QObject {
  Q_OBJECT

 public:
  /// The explorer a lesson takes over while it runs (all owned by the window).
  struct Explorer {
    QMainWindow* window = nullptr;
    RotationModel* model = nullptr;
    const DockRegistry* docks = nullptr;
    ExercisePanel* exercise = nullptr;   // poses the steps' exercises
    KeyframePanel* keyframes = nullptr;  // asks about unsaved keyframes before a lesson
    QToolBar* toolbar = nullptr;         // hidden while presenting
    QAction* play = nullptr;             // Space and Home are lesson keys while presenting
    QAction* rewind = nullptr;
    QAction* full_screen = nullptr;
  };

  explicit ClassroomMode(const Explorer& explorer);
  ~ClassroomMode() override;

  /// The Lesson menu (the window puts it into its menu bar).
  QMenu* menu() const { return menu_; }
  LessonController* controller() const { return controller_; }
  /// The lesson text, the black / white screen and the "Matrix under study" pane: created
  /// with the first lesson (null before).
  LessonView* view() const { return view_; }
  BlankScreen* blankScreen() const { return blank_screen_; }
  PaneWidget* studiedMatrixPane() const { return matrix_pane_; }
  /// The "Camera" pane of steps with `camera: yes` (null before the first lesson).
  PaneWidget* cameraPane() const { return camera_pane_; }
  bool isActive() const { return active_; }
  /// Which screen shows the slide and which the presenter view.
  LessonScreens* screens() const { return screens_; }

  /// Starts `lesson` at `step_number` (1-based). Throws InputError naming the step number and
  /// the range when it is out of range (nothing changes then). `full_screen`: as for a
  /// lecture (off in tests).
  void start(lesson::Lesson lesson, int step_number = 1, bool full_screen = true);
  /// Loads and starts a lesson file after asking about unsaved keyframes. Throws the
  /// parser's InputError (IoError for an unreadable file); nothing changes then. Returns
  /// false when the user chose to keep the unsaved keyframes (no lesson starts).
  bool open(const QString& path, bool full_screen = true);
  /// Back to free exploration: the explorer's layout and look, the model as it is now.
  void leave();
  /// The explorer's window geometry and dock layout (QWidget::saveGeometry(),
  /// QMainWindow::saveState()): the window's own outside a lesson, the explorer's as the lesson
  /// found it while one runs. What the session saves, so that a lesson's layout
  /// is never remembered.
  QByteArray explorerGeometry() const;
  QByteArray explorerState() const;
  /// Speaker notes in the presenter view (LessonScreens::setNotesVisible()); never on the
  /// slide, never in exports.
  void setSpeakerNotesVisible(bool visible);
  /// The window's size changed: type sizes and the text column follow it.
  void windowResized(const QSize& old_size, const QSize& new_size);

 signals:
  void statusMessage(const QString& message);
  void warning(const QString& title, const QString& message);
  /// The explorer is back (the window refreshes its status bar).
  void left();

 private:
  void createMenu();
  void ensureWidgets();
  void arrangeLayout();
  void arrangePanes();
  void resizeTextColumn();
  void fitEditorToContent();
  void setPaneHintsVisible(bool visible);  // the panes' hint lines (off on a slide)
  void giveTheTextRoom(int rounds);
  // The front editor's least height, which keeps an exercise's question, answer line and
  // Check shown (set as its widget's minimum); returned in pixels.
  int keepTheQuestionShown();
  void restoreExplorerLayout();
  void showStep(int step_number);
  void applyScale();
  void openWithDialog();
  void startShippedLesson();
  void openReportingErrors(const QString& path);
  void exportWithDialog();
  void exportHandoutWithDialog();

  Explorer explorer_;
  QMainWindow* window_;
  LessonController* controller_ = nullptr;
  QMenu* menu_ = nullptr;
  QAction* notes_action_ = nullptr;
  QAction* export_action_ = nullptr;
  QAction* handout_action_ = nullptr;
  LessonKeyFilter* keys_ = nullptr;
  LessonScreens* screens_ = nullptr;
  BlankScreen* blank_screen_ = nullptr;
  LessonView* view_ = nullptr;
  QDockWidget* text_dock_ = nullptr;
  PaneWidget* matrix_pane_ = nullptr;
  QDockWidget* matrix_dock_ = nullptr;
  PaneWidget* camera_pane_ = nullptr;
  QDockWidget* camera_dock_ = nullptr;

  // What leave() puts back: the explorer as start() found it.
  struct ExplorerLook {
    QByteArray geometry;  // QWidget::saveGeometry(): position, size, screen, maximized / full screen
    QByteArray state;     // QMainWindow::saveState(): docks, their sizes, the toolbar
    QRect normal_geometry;
    QPointer<QScreen> screen;
    std::vector<std::pair<QPointer<QWidget>, std::optional<QFont>>> fonts;  // a widget's own font, or none
    Qt::WindowStates window_state;
    std::vector<Qt::DockWidgetArea> corners;
    QString title;
    bool toolbar_visible = true;
    bool status_bar_visible = true;
    bool animated = true;  // QMainWindow::isAnimated()
    // DockRegistry::editorDocks()' order: each dock's maximum height and its content's minimum
    // height (the explorer's column keeps the rotation editors whole; a slide lets them shrink).
    std::vector<std::pair<int, int>> editor_heights;
  };
  bool active_ = false;
  bool made_full_screen_ = false;
  bool restoring_layout_ = false;  // leave() waits for the window's size to come back
  double scale_ = 0.0;
  ExplorerLook explorer_look_;
  QDockWidget* front_editor_ = nullptr;  // the current step's editor in front
};

}  // namespace rotlab::ui
