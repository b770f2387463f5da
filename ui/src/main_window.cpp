#include <rotlab/ui/main_window.hpp>
#include <rotlab/ui/pane_widget.hpp>
#include <rotlab/ui/rotation_model.hpp>

#include "axis_angle_editor.hpp"
#include "conventions_panel.hpp"
#include "default_layout.hpp"
#include "euler_editor.hpp"
#include "exercise_panel.hpp"
#include "export_dialog.hpp"
#include "exporter.hpp"
#include "help_texts.hpp"
#include "history/edit_menu.hpp"
#include "keyframe_panel.hpp"
#include "lesson/classroom_mode.hpp"
#include "matrix_view.hpp"
#include "presets_panel.hpp"
#include "quaternion_editor.hpp"
#include "refresh_throttle.hpp"
#include "text_input.hpp"
#include "vtk_opengl_widget.hpp"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QResizeEvent>
#include <QScreen>
#include <QScrollArea>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>

namespace rotlab::ui {

namespace { constexpr int kStatusTimeoutMs = 8000; }

MainWindow::MainWindow(RotationModel* model, QWidget* parent) : QMainWindow(parent), model_(model) {
  setWindowTitle(tr("rotlab \u2014 3D rotations explorer"));
  setObjectName(QStringLiteral("rotlabMainWindow"));
  setDockNestingEnabled(true);
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowNestedDocks | QMainWindow::AllowTabbedDocks);
  // No central widget: every pane is a dock, so any of them can be moved, tabbed or floated.
  setCentralWidget(nullptr);

  createPanes();
  createEditors();
  createActions();
  createMenus();
  createToolBar();
  createStatusBar();
  createClassroomMode();
  arrangeDefaultLayout();
  default_state_ = saveState();
}

MainWindow::~MainWindow() = default;

PaneWidget* MainWindow::pane(Pane kind) const {
  for (PaneWidget* p : panes_)
    if (p->kind() == kind) return p;
  return nullptr;
}

QDockWidget* MainWindow::addDock(const QString& title, const QString& object_name, QWidget* content) {
  auto* dock = new QDockWidget(title, this);
  dock->setObjectName(object_name);  // the key under which saveState() remembers it
  dock->setWidget(content);
  dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                    QDockWidget::DockWidgetClosable);
  return dock;
}

void MainWindow::createPanes() {
  for (Pane kind : kAllPanes) {
    std::unique_ptr<Scene> scene = makeScene(kind);
    if (kind == Pane::Aircraft) aircraft_scene_ = dynamic_cast<AircraftScene*>(scene.get());
    auto* pane = new PaneWidget(kind, std::move(scene), model_, this);
    pane->setMinimumSize(200, 160);
    panes_.push_back(pane);
    docks_.addPane(kind, addDock(pane->title(), QStringLiteral("pane_") + QString::fromStdString(keyword(kind)), pane));
  }
}

void MainWindow::createEditors() {
  auto scrolled = [this](QWidget* w) {
    auto* area = new QScrollArea(this);
    area->setWidget(w);
    area->setWidgetResizable(true);
    area->setFrameShape(QFrame::NoFrame);
    return area;
  };
  euler_ = new EulerEditor(model_, this);
  axis_angle_ = new AxisAngleEditor(model_, this);
  quaternion_ = new QuaternionEditor(model_, this);
  matrix_ = new MatrixView(model_, this);
  text_ = new TextInput(model_, this);
  keyframes_ = new KeyframePanel(model_, this);
  auto* presets = new PresetsPanel(model_, this);
  exercise_ = new ExercisePanel(*model_, this);  // tabbed with the keyframes; lessons pose exercises in it
  // In the View > Editors menu's order (the dock names are the keys saveState() remembers).
  docks_.addEditor(Editor::Euler, addDock(tr("Euler angles"), QStringLiteral("editor_euler"), scrolled(euler_)));
  docks_.addEditor(Editor::Text, addDock(tr("Text input"), QStringLiteral("editor_text"), scrolled(text_)));
  docks_.addEditor(Editor::AxisAngle,
                   addDock(tr("Axis-angle"), QStringLiteral("editor_axis_angle"), scrolled(axis_angle_)));
  docks_.addEditor(Editor::Quaternion,
                   addDock(tr("Quaternion"), QStringLiteral("editor_quaternion"), scrolled(quaternion_)));
  docks_.addEditor(Editor::Matrix, addDock(tr("Matrix"), QStringLiteral("editor_matrix"), scrolled(matrix_)));
  docks_.addPresets(addDock(tr("Presets"), QStringLiteral("editor_presets"), scrolled(presets)));
  docks_.addEditor(Editor::Keyframes,
                   addDock(tr("Keyframes"), QStringLiteral("editor_keyframes"), scrolled(keyframes_)));
  docks_.addEditor(Editor::Exercise, addDock(tr("Exercise"), QStringLiteral("editor_exercise"), scrolled(exercise_)));
  auto* conventions = new ConventionsPanel(model_, this);  // the rotation as code for other tools
  docks_.addEditor(Editor::Conventions,
                   addDock(tr("Other tools"), QStringLiteral("editor_conventions"), scrolled(conventions)));
  connect(conventions, &ConventionsPanel::statusMessage, this, &MainWindow::showStatus);
  connect(exercise_, &ExercisePanel::statusMessage, this, &MainWindow::showStatus);
  connect(axis_angle_, &AxisAngleEditor::statusMessage, this, &MainWindow::showStatus);
  connect(quaternion_, &QuaternionEditor::statusMessage, this, &MainWindow::showStatus);
  connect(text_, &TextInput::statusMessage, this, &MainWindow::showStatus);
  connect(keyframes_, &KeyframePanel::statusMessage, this, &MainWindow::showStatus);
}

void MainWindow::arrangeDefaultLayout() {
  resize(defaultWindowSize(screen()->availableGeometry()));  // laid out at the size a first start has
  applyDefaultLayout(*this, docks_);
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  auto* load_keys = file->addAction(tr("&Open keyframes\u2026"), keyframes_, &KeyframePanel::loadWithDialog);
  load_keys->setShortcut(QKeySequence::Open);
  load_keys->setStatusTip(tr("Load a keyframe set (JSON)"));
  auto* save_keys = file->addAction(tr("&Save keyframes\u2026"), keyframes_, &KeyframePanel::saveWithDialog);
  save_keys->setShortcut(QKeySequence::Save);
  save_keys->setStatusTip(tr("Save the keyframes as JSON"));
  file->addSeparator();
  auto* load_model = file->addAction(tr("Load aircraft &model\u2026"), this, &MainWindow::loadAircraftModelWithDialog);
  load_model->setStatusTip(tr("Show your own OBJ, STL or PLY model instead of the built-in aircraft "
                              "(nose +x, left wing +y, up +z)"));
  auto* builtin = file->addAction(tr("&Built-in aircraft"), this, [this] {
    model_->setAircraftModelPath("");
    showStatus(tr("Showing the built-in aircraft"));
  });
  builtin->setStatusTip(tr("Back to the built-in aircraft"));
  file->addSeparator();
  file->addAction(export_action_);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);
  quit->setShortcutContext(Qt::ApplicationShortcut);  // from the presenter's own window too
  addEditMenu(this, model_->undoStack());  // Undo / Redo

  QMenu* rotation = menuBar()->addMenu(tr("&Rotation"));
  for (Preset preset : kAllPresets) {
    auto* a = rotation->addAction(QString::fromStdString(presetName(preset)), model_,
                                  [this, preset] { model_->applyPreset(preset); });
    a->setStatusTip(tr("Preset: %1").arg(QString::fromStdString(presetName(preset))));
  }

  QMenu* animation = menuBar()->addMenu(tr("&Animation"));
  animation->addAction(play_action_);
  animation->addAction(loop_action_);
  animation->addAction(add_key_action_);
  auto* demo = animation->addAction(tr("&Demo animation"), keyframes_, &KeyframePanel::loadDemo);
  demo->setStatusTip(tr("Four keyframes to play with"));
  animation->addAction(rewind_action_);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  QMenu* panes_menu = view->addMenu(tr("&Panes"));
  for (QDockWidget* dock : docks_.paneDocks()) panes_menu->addAction(dock->toggleViewAction());
  QMenu* editors_menu = view->addMenu(tr("&Editors"));
  for (QDockWidget* dock : docks_.editorDocks()) editors_menu->addAction(dock->toggleViewAction());
  view->addAction(ghost_action_);
  view->addAction(reset_views_action_);
  auto* reset_layout = view->addAction(tr("Default &layout"), this, [this] {
    restoreState(default_state_);
    for (QDockWidget* d : docks_.paneDocks()) d->show();
    for (QDockWidget* d : docks_.editorDocks()) d->show();
  });
  reset_layout->setStatusTip(tr("Put the panes and editors back where they started"));
  view->addSeparator();
  view->addAction(full_screen_action_);

  help_menu_ = menuBar()->addMenu(tr("&Help"));
  help_menu_->addAction(tr("&Quick help"), this, &MainWindow::showQuickHelp)->setShortcut(QKeySequence::HelpContents);
  help_menu_->addAction(tr("&About rotlab"), this, &MainWindow::showAbout);
  help_menu_->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainWindow::createToolBar() {
  main_toolbar_ = addToolBar(tr("Main"));
  main_toolbar_->setObjectName(QStringLiteral("toolbar_main"));
  main_toolbar_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  main_toolbar_->addAction(play_action_);
  main_toolbar_->addAction(rewind_action_);
  main_toolbar_->addAction(add_key_action_);
  main_toolbar_->addSeparator();
  main_toolbar_->addAction(reset_views_action_);
  main_toolbar_->addAction(export_action_);
  main_toolbar_->addSeparator();
  auto* identity = main_toolbar_->addAction(tr("Identity"), model_, [this] { model_->applyPreset(Preset::Identity); });
  identity->setStatusTip(tr("Back to the identity rotation"));
  auto* lock = main_toolbar_->addAction(tr("Gimbal lock"), model_, [this] { model_->applyPreset(Preset::GimbalLock); });
  lock->setStatusTip(tr("Put the middle Euler angle at its singular value"));
}

void MainWindow::createStatusBar() {
  rotation_label_ = new QLabel(this);
  lock_label_ = new QLabel(this);
  statusBar()->addPermanentWidget(lock_label_);
  statusBar()->addPermanentWidget(rotation_label_);
  connect(model_, &RotationModel::changed, throttledRefresh(model_, this, [this] { refreshStatus(); }), &RefreshThrottle::request);
  refreshStatus();
  // The hint: on the status bar whenever no message covers it.
  auto* hint = new QLabel(tr("Drag the aircraft to turn it (Shift: about a world axis, Ctrl: about a body axis); "
                             "drag the background or Alt-drag to orbit the view; Ctrl+Z undoes."), this);
  hint->setObjectName(QStringLiteral("statusHint"));
  statusBar()->addWidget(hint, 1);
  // QStatusBar hides its widgets under a message only if they are visible at that moment: a
  // message shown before the window (the session's "Restored ...") or while the bar is hidden
  // (classroom mode) would be drawn over the hint once it appears. The hint follows the message.
  connect(statusBar(), &QStatusBar::messageChanged, hint, [hint](const QString& message) { hint->setVisible(message.isEmpty()); });
}

void MainWindow::createClassroomMode() {
  classroom_ = new ClassroomMode({this, model_, &docks_, exercise_, keyframes_, main_toolbar_, play_action_,
                                  rewind_action_, full_screen_action_});
  menuBar()->insertMenu(help_menu_->menuAction(), classroom_->menu());  // before Help
  connect(classroom_, &ClassroomMode::statusMessage, this, &MainWindow::showStatus);
  connect(classroom_, &ClassroomMode::warning, this, &MainWindow::warn);
  connect(classroom_, &ClassroomMode::left, this, &MainWindow::refreshStatus);
}

void MainWindow::refreshStatus() {
  const AxisAngle aa = model_->rotation().axisAngle();
  if (model_->hidesNumbers(RotationForm::AxisAngle))
    rotation_label_->setText(tr("%1\u00b0 about (%1, %1, %1)").arg(QLatin1String(kHiddenNumber)));
  else
    rotation_label_->setText(tr("%1\u00b0 about (%2, %3, %4)")
                                 .arg(radToDeg(aa.angle_rad), 0, 'f', 2)
                                 .arg(aa.axis.x, 0, 'f', 3)
                                 .arg(aa.axis.y, 0, 'f', 3)
                                 .arg(aa.axis.z, 0, 'f', 3));
  lock_label_->setText(model_->gimbalNearLock()
                           ? tr("<b style='color:#e07000'>near gimbal lock (%1)</b>")
                                 .arg(QString::fromStdString(model_->sequence().name()))
                           : QString::fromStdString(model_->sequence().name()));
  play_action_->setIcon(style()->standardIcon(model_->isPlaying() ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  play_action_->setText(model_->isPlaying() ? tr("Pause") : tr("Play"));
  play_action_->setEnabled(model_->keyframes().size() >= 2);
  if (loop_action_->isChecked() != model_->looping()) loop_action_->setChecked(model_->looping());
  if (ghost_action_->isChecked() != model_->showStartGhost()) ghost_action_->setChecked(model_->showStartGhost());
}

void MainWindow::showStatus(const QString& message) { statusBar()->showMessage(message, kStatusTimeoutMs); }

void MainWindow::warn(const QString& title, const QString& message) {
  showStatus(title + QStringLiteral(": ") + message);
  // Window-modal but not blocking: the caller returns at once (and tests are not stopped).
  auto* box = new QMessageBox(QMessageBox::Warning, title, message, QMessageBox::Ok, this);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setObjectName(QStringLiteral("warningBox"));
  box->open();
}

void MainWindow::loadAircraftModel(const QString& path) {
  aircraft_scene_->loadModel(path.toStdString());  // throws before anything changes
  model_->setAircraftModelPath(path.toStdString());
  showStatus(tr("Model loaded: %1").arg(path));
}

void MainWindow::loadAircraftModelWithDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Load a model"), QString(),
                                                    tr("Models (*.obj *.stl *.ply);;All files (*)"));
  if (path.isEmpty()) return;
  try {
    loadAircraftModel(path);
  } catch (const Error& e) {
    warn(tr("Model not loaded"), QString::fromStdString(e.what()));
  }
}

void MainWindow::showExportDialog() {
  std::vector<std::pair<Pane, QSize>> sizes;
  for (PaneWidget* p : panes_) sizes.emplace_back(p->kind(), p->view()->size());
  ExportDialog dialog(size(), sizes, model_->keyframes().size() >= 2, this);
  if (dialog.exec() != QDialog::Accepted) return;
  const ExportRequest request = dialog.request();
  QApplication::setOverrideCursor(Qt::WaitCursor);
  try {
    const QStringList written = Exporter(model_, panes_, this).run(request);
    QApplication::restoreOverrideCursor();
    showStatus(written.size() == 1 ? tr("Exported %1").arg(written.front())
                                   : tr("Exported %1 files: %2 \u2026 %3").arg(written.size()).arg(written.front(), written.back()));
  } catch (const Error& e) {
    QApplication::restoreOverrideCursor();
    warn(tr("Export failed"), QString::fromStdString(e.what()));
  }
}

void MainWindow::showQuickHelp() { QMessageBox::information(this, tr("Quick help"), quickHelpHtml()); }

void MainWindow::showAbout() { QMessageBox::about(this, tr("About rotlab"), aboutHtml()); }

void MainWindow::closeEvent(QCloseEvent* event) {
  classroom_->leave();
  model_->pause();
  event->accept();
}

void MainWindow::resizeEvent(QResizeEvent* event) {
  QMainWindow::resizeEvent(event);
  classroom_->windowResized(event->oldSize(), event->size());
}

LessonController* MainWindow::lessonController() const { return classroom_->controller(); }
LessonView* MainWindow::lessonView() const { return classroom_->view(); }
BlankScreen* MainWindow::blankScreen() const { return classroom_->blankScreen(); }
PaneWidget* MainWindow::studiedMatrixPane() const { return classroom_->studiedMatrixPane(); }
bool MainWindow::isLessonActive() const { return classroom_->isActive(); }
void MainWindow::startLesson(lesson::Lesson lesson, int step_number, bool full_screen) {
  classroom_->start(std::move(lesson), step_number, full_screen);
}
bool MainWindow::openLesson(const QString& path, bool full_screen) { return classroom_->open(path, full_screen); }
void MainWindow::leaveLesson() { classroom_->leave(); }
void MainWindow::setSpeakerNotesVisible(bool visible) { classroom_->setSpeakerNotesVisible(visible); }

}  // namespace rotlab::ui
