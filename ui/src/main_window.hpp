#pragma once
// MainWindow: assembles the explorer and nothing more. The four panes and the editors are
// dock widgets (rearrangeable; layout and geometry remembered with QSettings), plus menus,
// a toolbar, shortcuts (Space play/pause, Ctrl+E export, F11 full screen), a status bar and an
// About box. All state lives in the RotationModel.

#include "scenes/scene.hpp"

#include <QMainWindow>

#include <vector>

class QAction;
class QDockWidget;
class QLabel;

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

 protected:
  void closeEvent(QCloseEvent* event) override;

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
};

}  // namespace rotlab::ui
