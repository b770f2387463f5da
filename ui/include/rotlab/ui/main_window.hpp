#pragma once
// MainWindow: assembles the explorer and nothing more. The four panes and the editors are
// dock widgets (rearrangeable; the session keeps layout and geometry), plus menus,
// a toolbar, shortcuts (Space play/pause, Ctrl+E export, F11 full screen), a status bar and an
// About box. All state lives in the RotationModel; classroom mode (the Lesson menu) is a
// ClassroomMode, which finds the docks in the window's DockRegistry.

#include <rotlab/ui/dock_registry.hpp>

#include <rotlab/lesson/lesson.hpp>
#include <rotlab/views.hpp>

#include <QMainWindow>

#include <vector>

class QAction;
class QLabel;
class QToolBar;

namespace rotlab::ui {

class AircraftScene;
class AxisAngleEditor;
class BlankScreen;
class ClassroomMode;
class EulerEditor;
class ExercisePanel;
class KeyframePanel;
class LessonController;
class LessonView;
class MatrixView;
class PaneWidget;
class QuaternionEditor;
class RotationModel;
class TextInput;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  /// Opens in the default layout; a SessionKeeper attached to it restores and saves the last one.
  explicit MainWindow(RotationModel* model, QWidget* parent = nullptr);
  ~MainWindow() override;

  RotationModel* model() const { return model_; }
  const std::vector<PaneWidget*>& panes() const { return panes_; }
  PaneWidget* pane(Pane kind) const;
  const DockRegistry& docks() const { return docks_; }
  EulerEditor* eulerEditor() const { return euler_; }
  AxisAngleEditor* axisAngleEditor() const { return axis_angle_; }
  QuaternionEditor* quaternionEditor() const { return quaternion_; }
  MatrixView* matrixView() const { return matrix_; }
  TextInput* textInput() const { return text_; }
  KeyframePanel* keyframePanel() const { return keyframes_; }
  ExercisePanel* exercisePanel() const { return exercise_; }
  QAction* playAction() const { return play_action_; }

  /// Shows an aircraft model file in the aircraft pane (the model's aircraftModelPath()).
  /// Throws IoError (unreadable) or InputError (not a usable model); the current one stays.
  void loadAircraftModel(const QString& path);

  // --- classroom mode (ClassroomMode) -----------------------------------------------------
  ClassroomMode* classroom() const { return classroom_; }
  LessonController* lessonController() const;
  LessonView* lessonView() const;
  BlankScreen* blankScreen() const;
  PaneWidget* studiedMatrixPane() const;
  bool isLessonActive() const;
  void startLesson(lesson::Lesson lesson, int step_number = 1, bool full_screen = true);
  /// ClassroomMode::open(): throws the parser's error; false when the user kept unsaved keys.
  bool openLesson(const QString& path, bool full_screen = true);
  void leaveLesson();
  void setSpeakerNotesVisible(bool visible);

 protected:
  void closeEvent(QCloseEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  QDockWidget* addDock(const QString& title, const QString& object_name, QWidget* content);
  void createPanes();
  void createEditors();
  void createActions();
  void createMenus();
  void createToolBar();
  void createStatusBar();
  void createClassroomMode();
  void arrangeDefaultLayout();
  void loadAircraftModelWithDialog();
  void showExportDialog();
  void showAbout();
  void showQuickHelp();
  void refreshStatus();
  void showStatus(const QString& message);
  void warn(const QString& title, const QString& message);

  RotationModel* model_;
  std::vector<PaneWidget*> panes_;
  DockRegistry docks_;
  AircraftScene* aircraft_scene_ = nullptr;
  EulerEditor* euler_ = nullptr;
  AxisAngleEditor* axis_angle_ = nullptr;
  QuaternionEditor* quaternion_ = nullptr;
  MatrixView* matrix_ = nullptr;
  TextInput* text_ = nullptr;
  KeyframePanel* keyframes_ = nullptr;
  ExercisePanel* exercise_ = nullptr;
  ClassroomMode* classroom_ = nullptr;

  QAction* play_action_ = nullptr;
  QAction* rewind_action_ = nullptr;
  QAction* add_key_action_ = nullptr;
  QAction* loop_action_ = nullptr;
  QAction* ghost_action_ = nullptr;
  QAction* export_action_ = nullptr;
  QAction* reset_views_action_ = nullptr;
  QAction* full_screen_action_ = nullptr;
  QMenu* help_menu_ = nullptr;
  QToolBar* main_toolbar_ = nullptr;
  QLabel* rotation_label_ = nullptr;
  QLabel* lock_label_ = nullptr;
  QByteArray default_state_;
};

}  // namespace rotlab::ui
