#pragma once
// MainWindow: assembles the explorer and nothing more. The four panes and the editors are
// dock widgets (rearrangeable; layout and geometry remembered with QSettings), plus menus,
// a toolbar, shortcuts (Space play/pause, Ctrl+E export, F11 full screen), a status bar and an
// About box. All state lives in the RotationModel.
//
// Classroom mode (issue 5, Lesson menu): startLesson() shows a lesson's text beside the
// panes (the lesson layout and the lecture-hall theme, full screen by default), each step
// puts its state into the model (LessonController); the presenter's keys move through the
// steps (LessonKeyFilter); leaveLesson() (Escape) puts the explorer's layout back and keeps
// the current rotation, keyframes and all.

#include "scenes/scene.hpp"

#include <QMainWindow>

#include <vector>

#include <rotlab/lesson/lesson.hpp>

#include <optional>

class QAction;
class QDockWidget;
class QLabel;
class QToolBar;

namespace rotlab::ui {

class AircraftScene;
class KeyframePanel;
class PaneWidget;
class RotationModel;
class EulerEditor;
class AxisAngleEditor;
class QuaternionEditor;
class MatrixView;
class TextInput;
class ExercisePanel;
class BlankScreen;
class LessonController;
class LessonKeyFilter;
class LessonView;
class StudiedMatrixScene;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  /// `remember_layout`: read and write QSettings (off in tests, so they start from the default).
  explicit MainWindow(RotationModel* model, bool remember_layout = true, QWidget* parent = nullptr);
  ~MainWindow() override;

  RotationModel* model() const { return model_; }
  const std::vector<PaneWidget*>& panes() const { return panes_; }
  PaneWidget* pane(PaneKind kind) const;
  EulerEditor* eulerEditor() const { return euler_; }
  AxisAngleEditor* axisAngleEditor() const { return axis_angle_; }
  QuaternionEditor* quaternionEditor() const { return quaternion_; }
  MatrixView* matrixView() const { return matrix_; }
  TextInput* textInput() const { return text_; }
  KeyframePanel* keyframePanel() const { return keyframes_; }
  QAction* playAction() const { return play_action_; }

  /// Loads an aircraft model file into the aircraft pane; false (message on the status bar).
  bool loadAircraftModel(const QString& path);

  // --- classroom mode (issue 5) -----------------------------------------------------------
  ExercisePanel* exercisePanel() const { return exercise_; }
  LessonController* lessonController() const { return lesson_; }
  LessonView* lessonView() const { return lesson_view_; }
  /// The black / white screen of a lesson (B, W; created with the first lesson; null before).
  BlankScreen* blankScreen() const { return blank_screen_; }
  /// The "Matrix under study" pane (created with the first lesson; null before).
  PaneWidget* studiedMatrixPane() const { return matrix_pane_; }
  bool isLessonActive() const { return lesson_active_; }
  /// Starts `lesson` at `step_number` (1-based): lesson layout and theme, the step's state.
  /// Throws InputError naming the step number and the range when it is out of range
  /// (nothing changes then). `full_screen`: as for a lecture (off in tests).
  void startLesson(lesson::Lesson lesson, int step_number = 1, bool full_screen = true);
  /// Loads and starts a lesson file; the parser's message on failure (nothing changes).
  std::optional<QString> openLesson(const QString& path, bool full_screen = true);
  /// Back to free exploration: the explorer's layout and look, the model as it is now.
  void leaveLesson();
  /// Speaker notes in the lesson view (presenter only; never in exports).
  void setSpeakerNotesVisible(bool visible);

 protected:
  void closeEvent(QCloseEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  QDockWidget* addDock(const QString& title, const QString& object_name, QWidget* content);
  void createPanes();
  void createEditors();
  void createActions();
  void arrangeDefaultLayout();
  void readSettings();
  void writeSettings();
  void showExportDialog();
  void showAbout();
  void showQuickHelp();
  void refreshStatus();
  void showStatus(const QString& message);
  void warn(const QString& title, const QString& message);
  void createLessonActions();
  void ensureLessonWidgets();
  void arrangeLessonLayout();
  void resizeLessonColumn();
  void arrangeLessonPanes();
  void showLessonStep(int step_number);
  void applyLessonScale();
  void setPaneTextZoom(bool lecture);
  void openLessonWithDialog();
  void startShippedLesson();
  void exportLessonWithDialog();

  RotationModel* model_;
  bool remember_layout_;
  std::vector<PaneWidget*> panes_;
  std::vector<QDockWidget*> pane_docks_;
  std::vector<QDockWidget*> editor_docks_;
  AircraftScene* aircraft_scene_ = nullptr;
  EulerEditor* euler_ = nullptr;
  AxisAngleEditor* axis_angle_ = nullptr;
  QuaternionEditor* quaternion_ = nullptr;
  MatrixView* matrix_ = nullptr;
  TextInput* text_ = nullptr;
  KeyframePanel* keyframes_ = nullptr;
  QAction* play_action_ = nullptr;
  QAction* loop_action_ = nullptr;
  QAction* ghost_action_ = nullptr;
  QLabel* rotation_label_ = nullptr;
  QLabel* lock_label_ = nullptr;
  QByteArray default_state_;

  // classroom mode
  ExercisePanel* exercise_ = nullptr;
  QToolBar* main_toolbar_ = nullptr;
  QAction* rewind_action_ = nullptr;
  QAction* full_screen_action_ = nullptr;
  QAction* leave_lesson_action_ = nullptr;
  QAction* notes_action_ = nullptr;
  QAction* export_lesson_action_ = nullptr;
  LessonController* lesson_ = nullptr;
  LessonKeyFilter* lesson_keys_ = nullptr;
  BlankScreen* blank_screen_ = nullptr;
  LessonView* lesson_view_ = nullptr;
  QDockWidget* lesson_dock_ = nullptr;
  PaneWidget* matrix_pane_ = nullptr;
  StudiedMatrixScene* matrix_scene_ = nullptr;
  QDockWidget* matrix_dock_ = nullptr;
  bool lesson_active_ = false;
  bool lesson_made_full_screen_ = false;
  double lesson_scale_ = 0.0;
  QByteArray pre_lesson_state_;
  QRect pre_lesson_geometry_;
  std::vector<Qt::DockWidgetArea> pre_lesson_corners_;
  QString explorer_title_;
};

}  // namespace rotlab::ui
