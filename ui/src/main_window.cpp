#include "main_window.hpp"

#include "axis_angle_editor.hpp"
#include "euler_editor.hpp"
#include "exercise_panel.hpp"
#include "export_dialog.hpp"
#include "exporter.hpp"
#include "keyframe_panel.hpp"
#include "lesson/blank_screen.hpp"
#include "lesson/lesson_controller.hpp"
#include "lesson/lesson_export.hpp"
#include "lesson/lesson_keys.hpp"
#include "lesson/lesson_theme.hpp"
#include "lesson/lesson_view.hpp"
#include "lesson/studied_matrix_scene.hpp"
#include "matrix_view.hpp"
#include "pane_widget.hpp"
#include "presets_panel.hpp"
#include "quaternion_editor.hpp"
#include "rotation_model.hpp"
#include "text_input.hpp"
#include "vtk_opengl_widget.hpp"

#include <vtkGenericOpenGLRenderWindow.h>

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
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QTimer>
#include <QToolBar>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

namespace rotlab::ui {

namespace {
constexpr int kStatusTimeoutMs = 8000;
}

MainWindow::MainWindow(RotationModel* model, bool remember_layout, QWidget* parent)
    : QMainWindow(parent), model_(model), remember_layout_(remember_layout) {
  setWindowTitle(tr("rotlab \u2014 3D rotations explorer"));
  setObjectName(QStringLiteral("rotlabMainWindow"));
  setDockNestingEnabled(true);
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowNestedDocks | QMainWindow::AllowTabbedDocks);
  // No central widget: every pane is a dock, so any of them can be moved, tabbed or floated.
  setCentralWidget(nullptr);

  createPanes();
  createEditors();
  createActions();
  createLessonActions();
  arrangeDefaultLayout();
  default_state_ = saveState();

  rotation_label_ = new QLabel(this);
  lock_label_ = new QLabel(this);
  statusBar()->addPermanentWidget(lock_label_);
  statusBar()->addPermanentWidget(rotation_label_);
  connect(model_, &RotationModel::changed, this, &MainWindow::refreshStatus);
  refreshStatus();
  showStatus(tr("Drag the Euler sliders or type a rotation; Animation > Demo shows keyframing."));

  if (remember_layout_) readSettings();
}

MainWindow::~MainWindow() = default;

PaneWidget* MainWindow::pane(PaneKind kind) const {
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
  const PaneKind kinds[] = {PaneKind::Aircraft, PaneKind::Gimbal, PaneKind::Axis, PaneKind::Sphere};
  for (PaneKind kind : kinds) {
    std::unique_ptr<Scene> scene;
    if (kind == PaneKind::Aircraft) {
      auto aircraft = std::make_unique<AircraftScene>();
      aircraft_scene_ = aircraft.get();
      scene = std::move(aircraft);
    } else {
      scene = makeScene(kind);
    }
    auto* pane = new PaneWidget(kind, std::move(scene), model_, this);
    pane->setMinimumSize(200, 160);
    panes_.push_back(pane);
    pane_docks_.push_back(addDock(pane->title(), QStringLiteral("pane_") + paneKeyword(kind), pane));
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
  auto* exercise = new ExercisePanel(*model_, this);  // issue 4: tabbed with the keyframes
  exercise_ = exercise;  // lessons pose their exercises in it
  editor_docks_ = {
      addDock(tr("Euler angles"), QStringLiteral("editor_euler"), scrolled(euler_)),
      addDock(tr("Text input"), QStringLiteral("editor_text"), scrolled(text_)),
      addDock(tr("Axis-angle"), QStringLiteral("editor_axis_angle"), scrolled(axis_angle_)),
      addDock(tr("Quaternion"), QStringLiteral("editor_quaternion"), scrolled(quaternion_)),
      addDock(tr("Matrix"), QStringLiteral("editor_matrix"), scrolled(matrix_)),
      addDock(tr("Presets"), QStringLiteral("editor_presets"), scrolled(presets)),
      addDock(tr("Keyframes"), QStringLiteral("editor_keyframes"), scrolled(keyframes_)),
      addDock(tr("Exercise"), QStringLiteral("editor_exercise"), scrolled(exercise)),
  };
  connect(exercise, &ExercisePanel::statusMessage, this, &MainWindow::showStatus);
  connect(axis_angle_, &AxisAngleEditor::statusMessage, this, &MainWindow::showStatus);
  connect(quaternion_, &QuaternionEditor::statusMessage, this, &MainWindow::showStatus);
  connect(text_, &TextInput::statusMessage, this, &MainWindow::showStatus);
  connect(keyframes_, &KeyframePanel::statusMessage, this, &MainWindow::showStatus);
}

void MainWindow::arrangeDefaultLayout() {
  // Panes 2 x 2 on the left; editors stacked on the right.
  QDockWidget* aircraft = pane_docks_[0];
  QDockWidget* gimbal = pane_docks_[1];
  QDockWidget* axis = pane_docks_[2];
  QDockWidget* sphere = pane_docks_[3];
  addDockWidget(Qt::LeftDockWidgetArea, aircraft);
  splitDockWidget(aircraft, gimbal, Qt::Horizontal);
  splitDockWidget(aircraft, axis, Qt::Vertical);
  splitDockWidget(gimbal, sphere, Qt::Vertical);

  QDockWidget* euler = editor_docks_[0];
  QDockWidget* text = editor_docks_[1];
  QDockWidget* axis_angle = editor_docks_[2];
  QDockWidget* quaternion = editor_docks_[3];
  QDockWidget* matrix = editor_docks_[4];
  QDockWidget* presets = editor_docks_[5];
  QDockWidget* keys = editor_docks_[6];
  addDockWidget(Qt::RightDockWidgetArea, euler);
  splitDockWidget(euler, text, Qt::Vertical);
  splitDockWidget(text, keys, Qt::Vertical);
  splitDockWidget(text, axis_angle, Qt::Vertical);  // between the text input and the keyframes
  tabifyDockWidget(axis_angle, quaternion);
  tabifyDockWidget(quaternion, matrix);
  tabifyDockWidget(matrix, presets);
  axis_angle->raise();
  tabifyDockWidget(keys, editor_docks_[7]);  // the Exercise panel, behind the Keyframes tab
  keys->raise();
  resizeDocks({euler, text, axis_angle, keys}, {235, 125, 150, 330}, Qt::Vertical);
  resizeDocks({aircraft, gimbal, euler}, {480, 480, 440}, Qt::Horizontal);
  resizeDocks({aircraft, axis}, {420, 420}, Qt::Vertical);
}

void MainWindow::createActions() {
  // --- File ---
  QMenu* file = menuBar()->addMenu(tr("&File"));
  auto* load_keys = file->addAction(tr("&Open keyframes\u2026"), keyframes_, &KeyframePanel::loadWithDialog);
  load_keys->setShortcut(QKeySequence::Open);
  load_keys->setStatusTip(tr("Load a keyframe set (JSON)"));
  auto* save_keys = file->addAction(tr("&Save keyframes\u2026"), keyframes_, &KeyframePanel::saveWithDialog);
  save_keys->setShortcut(QKeySequence::Save);
  save_keys->setStatusTip(tr("Save the keyframes as JSON"));
  file->addSeparator();
  auto* load_model = file->addAction(tr("Load aircraft &model\u2026"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Load a model"), QString(),
                                                      tr("Models (*.obj *.stl *.ply);;All files (*)"));
    if (!path.isEmpty()) loadAircraftModel(path);
  });
  load_model->setStatusTip(tr("Show your own OBJ, STL or PLY model instead of the built-in aircraft "
                              "(nose +x, left wing +y, up +z)"));
  auto* builtin = file->addAction(tr("&Built-in aircraft"), this, [this] {
    aircraft_scene_->useBuiltInModel();
    pane(PaneKind::Aircraft)->view()->update();
    showStatus(tr("Showing the built-in aircraft"));
  });
  builtin->setStatusTip(tr("Back to the built-in aircraft"));
  file->addSeparator();
  auto* export_action = file->addAction(tr("&Export\u2026"), this, &MainWindow::showExportDialog);
  export_action->setShortcut(QKeySequence(tr("Ctrl+E")));
  export_action->setStatusTip(tr("Export a pane or the window as PNG/SVG/PDF, or the animation as frames/video"));
  export_action->setIcon(style()->standardIcon(QStyle::SP_DialogSaveButton));
  file->addSeparator();
  auto* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  // --- Rotation (presets) ---
  QMenu* rotation = menuBar()->addMenu(tr("&Rotation"));
  for (Preset preset : kAllPresets) {
    auto* a = rotation->addAction(QString::fromStdString(presetName(preset)), model_,
                                  [this, preset] { model_->applyPreset(preset); });
    a->setStatusTip(tr("Preset: %1").arg(QString::fromStdString(presetName(preset))));
  }

  // --- Animation ---
  QMenu* animation = menuBar()->addMenu(tr("&Animation"));
  play_action_ = animation->addAction(tr("&Play / pause"), model_, &RotationModel::togglePlay);
  play_action_->setShortcut(QKeySequence(Qt::Key_Space));
  play_action_->setShortcutContext(Qt::ApplicationShortcut);
  play_action_->setStatusTip(tr("Play or pause the keyframe animation (Space)"));
  play_action_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  loop_action_ = animation->addAction(tr("&Loop"));
  loop_action_->setCheckable(true);
  loop_action_->setChecked(model_->looping());
  connect(loop_action_, &QAction::toggled, model_, &RotationModel::setLooping);
  auto* add_key = animation->addAction(tr("&Add keyframe"), model_, &RotationModel::addKeyframe);
  add_key->setShortcut(QKeySequence(tr("Ctrl+K")));
  add_key->setStatusTip(tr("Append the current rotation as a keyframe (Ctrl+K)"));
  add_key->setIcon(style()->standardIcon(QStyle::SP_FileDialogNewFolder));
  auto* demo = animation->addAction(tr("&Demo animation"), keyframes_, &KeyframePanel::loadDemo);
  demo->setStatusTip(tr("Four keyframes to play with"));
  auto* rewind = animation->addAction(tr("&Rewind"), model_, [this] { model_->setPlayheadU(0.0); });
  rewind->setShortcut(QKeySequence(Qt::Key_Home));
  rewind->setIcon(style()->standardIcon(QStyle::SP_MediaSkipBackward));
  rewind_action_ = rewind;

  // --- View ---
  QMenu* view = menuBar()->addMenu(tr("&View"));
  QMenu* panes_menu = view->addMenu(tr("&Panes"));
  for (QDockWidget* dock : pane_docks_) panes_menu->addAction(dock->toggleViewAction());
  QMenu* editors_menu = view->addMenu(tr("&Editors"));
  for (QDockWidget* dock : editor_docks_) editors_menu->addAction(dock->toggleViewAction());
  ghost_action_ = view->addAction(tr("Show start &ghost"));
  ghost_action_->setCheckable(true);
  ghost_action_->setChecked(model_->showStartGhost());
  ghost_action_->setStatusTip(tr("A translucent aircraft in the start orientation (first keyframe or identity)"));
  connect(ghost_action_, &QAction::toggled, model_, &RotationModel::setShowStartGhost);
  auto* reset_views = view->addAction(tr("&Reset views"), this, [this] {
    for (PaneWidget* p : panes_) p->resetCamera();
  });
  reset_views->setStatusTip(tr("Every pane back to its default camera"));
  reset_views->setIcon(style()->standardIcon(QStyle::SP_BrowserReload));
  auto* reset_layout = view->addAction(tr("Default &layout"), this, [this] {
    restoreState(default_state_);
    for (QDockWidget* d : pane_docks_) d->show();
    for (QDockWidget* d : editor_docks_) d->show();
  });
  reset_layout->setStatusTip(tr("Put the panes and editors back where they started"));
  view->addSeparator();
  auto* full_screen = view->addAction(tr("&Full screen"));
  full_screen->setShortcut(QKeySequence(Qt::Key_F11));
  full_screen->setCheckable(true);
  full_screen->setStatusTip(tr("Full screen for the lecture hall (F11)"));
  full_screen_action_ = full_screen;
  connect(full_screen, &QAction::toggled, this, [this](bool on) {
    if (on) {
      showFullScreen();
    } else {
      showNormal();
    }
  });

  // --- Help ---
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  auto* quick = help->addAction(tr("&Quick help"), this, &MainWindow::showQuickHelp);
  quick->setShortcut(QKeySequence::HelpContents);
  help->addAction(tr("&About rotlab"), this, &MainWindow::showAbout);
  help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);

  // --- Toolbar ---
  QToolBar* tools = addToolBar(tr("Main"));
  tools->setObjectName(QStringLiteral("toolbar_main"));
  main_toolbar_ = tools;
  tools->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  tools->addAction(play_action_);
  tools->addAction(rewind);
  tools->addAction(add_key);
  tools->addSeparator();
  tools->addAction(reset_views);
  tools->addAction(export_action);
  tools->addSeparator();
  auto* identity = tools->addAction(tr("Identity"), model_, [this] { model_->applyPreset(Preset::Identity); });
  identity->setStatusTip(tr("Back to the identity rotation"));
  auto* lock = tools->addAction(tr("Gimbal lock"), model_, [this] { model_->applyPreset(Preset::GimbalLock); });
  lock->setStatusTip(tr("Put the middle Euler angle at its singular value"));
}

void MainWindow::refreshStatus() {
  const AxisAngle aa = model_->rotation().axisAngle();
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

bool MainWindow::loadAircraftModel(const QString& path) {
  try {
    aircraft_scene_->loadModel(path.toStdString());
    aircraft_scene_->update(model_->viewState());
    pane(PaneKind::Aircraft)->view()->update();
    showStatus(tr("Model loaded: %1").arg(path));
    return true;
  } catch (const std::exception& e) {
    warn(tr("Model not loaded"), QString::fromStdString(e.what()));
    return false;
  }
}

void MainWindow::showExportDialog() {
  std::vector<std::pair<PaneKind, QSize>> sizes;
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
  } catch (const std::exception& e) {
    QApplication::restoreOverrideCursor();
    warn(tr("Export failed"), QString::fromStdString(e.what()));
  }
}

void MainWindow::showQuickHelp() {
  QMessageBox::information(
      this, tr("Quick help"),
      tr("<p><b>One rotation, four pictures.</b> Every editor on the right changes the same rotation; every "
         "pane shows it.</p>"
         "<ul><li><b>Aircraft</b>: body axes x' (nose), y' (left wing), z' (up) and the world axes "
         "(x red, y green, z blue).</li>"
         "<li><b>Euler gimbals</b>: one ring per angle, outermost = first rotation. Near the singular middle "
         "angle two rings align and turn the aircraft about the same axis: gimbal lock.</li>"
         "<li><b>Rotation axis</b>: Euler's rotation theorem - every rotation turns about one axis "
         "(eq. 11-15).</li>"
         "<li><b>Sphere</b>: where the traced body axis goes during the animation, for each interpolation "
         "method; marks at equal time steps show the speed.</li></ul>"
         "<p>Mouse in a pane: drag to turn the view, wheel to zoom, middle-drag to pan, 'r' to fit. "
         "Space plays the animation, Ctrl+K adds a keyframe, Ctrl+E exports, F11 full screen.</p>"));
}

void MainWindow::showAbout() {
  QMessageBox::about(this, tr("About rotlab"),
                     tr("<h3>rotlab %1</h3><p>Learn and teach 3D rotations: rotation matrices, Euler angles "
                        "(all 24 conventions), axis-angle, quaternions and their interpolation, after the "
                        "lecture \"Rotations in Computer Graphics\".</p>"
                        "<p>Conventions: right-handed, column vectors, active rotations v' = R v; "
                        "quaternions scalar first (w, x, y, z); angles in degrees.</p>"
                        "<p>Built with Qt %2 and VTK.</p>")
                         .arg(QStringLiteral(ROTLAB_GUI_VERSION), QString::fromLatin1(qVersion())));
}

void MainWindow::readSettings() {
  QSettings settings;
  const QByteArray geometry = settings.value(QStringLiteral("window/geometry")).toByteArray();
  if (geometry.isEmpty()) {
    resize(1400, 900);
  } else {
    restoreGeometry(geometry);
  }
  const QByteArray state = settings.value(QStringLiteral("window/state")).toByteArray();
  if (!state.isEmpty()) restoreState(state);
}

void MainWindow::writeSettings() {
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState());
}

void MainWindow::closeEvent(QCloseEvent* event) {
  leaveLesson();  // the explorer's layout is what gets remembered, not the lesson's
  if (remember_layout_) writeSettings();
  model_->pause();
  event->accept();
}

// --- classroom mode (issue 5) ------------------------------------------------------------

namespace {
// The editor docks by lesson word (indices into editor_docks_, see createEditors()).
int editorDockIndex(lesson::Editor editor) {
  switch (editor) {
    case lesson::Editor::Euler: return 0;
    case lesson::Editor::Text: return 1;
    case lesson::Editor::AxisAngle: return 2;
    case lesson::Editor::Quaternion: return 3;
    case lesson::Editor::Matrix: return 4;
    case lesson::Editor::Keyframes: return 6;
    case lesson::Editor::Exercise: return 7;
  }
  return 0;
}
}  // namespace

void MainWindow::createLessonActions() {
  lesson_ = new LessonController(*model_, this);
  lesson_->setExercisePanel(exercise_);
  connect(lesson_, &LessonController::stepChanged, this, &MainWindow::showLessonStep);

  QMenu* menu = new QMenu(tr("&Lesson"), this);
  // Before Help (the last menu).
  menuBar()->insertMenu(menuBar()->actions().isEmpty() ? nullptr : menuBar()->actions().last(), menu);
  auto* open = menu->addAction(tr("&Open lesson\u2026"), this, &MainWindow::openLessonWithDialog);
  open->setShortcut(QKeySequence(tr("Ctrl+L")));
  open->setStatusTip(tr("Present a lesson file (Markdown steps, see lessons/lecture.md)"));
  auto* shipped = menu->addAction(tr("Start the shipped &lecture"), this, &MainWindow::startShippedLesson);
  shipped->setShortcut(QKeySequence(tr("Ctrl+Shift+L")));
  shipped->setStatusTip(tr("The lecture \"Rotations in Computer Graphics\" step by step, full screen"));
  export_lesson_action_ = menu->addAction(tr("&Export lesson as images\u2026"), this, &MainWindow::exportLessonWithDialog);
  export_lesson_action_->setStatusTip(tr("Every step of the current lesson as a 1920x1080 PNG (step-01.png, ...)"));
  export_lesson_action_->setEnabled(false);
  menu->addSeparator();
  auto* next = menu->addAction(tr("&Next step\t(PgDn, \u2192, Space)"), lesson_, &LessonController::next);
  auto* previous = menu->addAction(tr("&Previous step\t(PgUp, \u2190, Backspace)"), lesson_, &LessonController::previous);
  notes_action_ = menu->addAction(tr("Speaker &notes\t(N)"));
  notes_action_->setCheckable(true);
  notes_action_->setStatusTip(tr("Show the step's speaker notes under the text (for the presenter's screen)"));
  connect(notes_action_, &QAction::toggled, this, &MainWindow::setSpeakerNotesVisible);
  auto* black = menu->addAction(tr("&Black screen\t(B, .)"), this, [this] {
    if (blank_screen_ != nullptr) blank_screen_->toggle(Qt::black);
  });
  black->setStatusTip(tr("Blank the projector while you talk or write on the board; any key brings the lesson back"));
  auto* white = menu->addAction(tr("&White screen\t(W, ,)"), this, [this] {
    if (blank_screen_ != nullptr) blank_screen_->toggle(Qt::white);
  });
  white->setStatusTip(tr("A white screen (a light for the board); any key brings the lesson back"));
  leave_lesson_action_ = menu->addAction(tr("&Leave lesson\t(Esc)"), this, &MainWindow::leaveLesson);
  leave_lesson_action_->setStatusTip(tr("Back to free exploration; the rotation stays as it is"));
  for (QAction* a : {next, previous, notes_action_, black, white, leave_lesson_action_}) a->setEnabled(false);
  connect(menu, &QMenu::aboutToShow, this, [this, next, previous, black, white] {
    black->setEnabled(lesson_active_);
    white->setEnabled(lesson_active_);
    next->setEnabled(lesson_active_ && lesson_->stepNumber() < lesson_->stepCount());
    previous->setEnabled(lesson_active_ && lesson_->stepNumber() > 1);
    notes_action_->setEnabled(lesson_active_);
    leave_lesson_action_->setEnabled(lesson_active_);
    export_lesson_action_->setEnabled(lesson_->hasLesson());
  });
}

void MainWindow::ensureLessonWidgets() {
  if (lesson_dock_ != nullptr) return;
  lesson_view_ = new LessonView(LessonView::Audience::Presenter, this);
  lesson_view_->setFocusPolicy(Qt::StrongFocus);  // the keys' home while presenting
  lesson_dock_ = addDock(tr("Lesson"), QStringLiteral("lesson_text"), lesson_view_);
  lesson_dock_->setFeatures(QDockWidget::NoDockWidgetFeatures);
  lesson_dock_->setTitleBarWidget(new QWidget(lesson_dock_));  // a slide, not a tool window
  auto scene = std::make_unique<StudiedMatrixScene>();
  matrix_scene_ = scene.get();
  matrix_pane_ = new PaneWidget(PaneKind::Aircraft, std::move(scene), model_, this);
  matrix_pane_->setMinimumSize(200, 160);
  matrix_dock_ = addDock(matrix_pane_->title(), QStringLiteral("lesson_matrix"), matrix_pane_);
  lesson_keys_ = new LessonKeyFilter(this, lesson_view_, this);
  connect(lesson_keys_, &LessonKeyFilter::next, lesson_, &LessonController::next);
  connect(lesson_keys_, &LessonKeyFilter::previous, lesson_, &LessonController::previous);
  connect(lesson_keys_, &LessonKeyFilter::first, lesson_, &LessonController::first);
  connect(lesson_keys_, &LessonKeyFilter::last, lesson_, &LessonController::last);
  connect(lesson_keys_, &LessonKeyFilter::leave, this, &MainWindow::leaveLesson);
  connect(lesson_keys_, &LessonKeyFilter::toggleNotes, notes_action_, &QAction::toggle);
  blank_screen_ = new BlankScreen(this);
  lesson_keys_->setBlankScreen(blank_screen_);
  connect(lesson_keys_, &LessonKeyFilter::blackScreen, this, [this] { blank_screen_->toggle(Qt::black); });
  connect(lesson_keys_, &LessonKeyFilter::whiteScreen, this, [this] { blank_screen_->toggle(Qt::white); });
}

void MainWindow::arrangeLessonLayout() {
  // Left, full height: the lesson text. Right: the step's panes (arrangeLessonPanes()), the
  // step's editors as tabs under them.
  for (QDockWidget* d : pane_docks_) d->setFloating(false);
  for (QDockWidget* d : editor_docks_) d->setFloating(false);
  setCorner(Qt::TopLeftCorner, Qt::LeftDockWidgetArea);
  setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
  addDockWidget(Qt::LeftDockWidgetArea, lesson_dock_);
  for (QDockWidget* d : pane_docks_) addDockWidget(Qt::RightDockWidgetArea, d);  // placed per step
  addDockWidget(Qt::RightDockWidgetArea, matrix_dock_);
  // The editors as tabs (side by side they would need more width than the panes have).
  QDockWidget* first = nullptr;
  for (int i : {0, 1, 2, 3, 4, 6, 7}) {
    QDockWidget* editor = editor_docks_[static_cast<std::size_t>(i)];
    if (first == nullptr) {
      addDockWidget(Qt::BottomDockWidgetArea, editor);
      first = editor;
    } else {
      tabifyDockWidget(first, editor);
    }
  }
  editor_docks_[5]->hide();  // presets: not part of a lesson
  lesson_dock_->show();
  resizeLessonColumn();
}

void MainWindow::arrangeLessonPanes() {
  // The step's panes (the matrix under study first) in the grid the export uses
  // (lessonPaneCells): 1 fills the area, 2 stacked, 3 one on top and two below, 4 as 2 x 2,
  // 5 as 3 + 2.
  std::vector<QDockWidget*> shown;
  if (lesson_->step().matrix) shown.push_back(matrix_dock_);
  for (PaneKind kind : lesson_->visiblePanes())
    for (std::size_t i = 0; i < panes_.size(); ++i)
      if (panes_[i]->kind() == kind) shown.push_back(pane_docks_[i]);
  for (QDockWidget* d : pane_docks_)
    if (std::find(shown.begin(), shown.end(), d) == shown.end()) d->hide();
  if (std::find(shown.begin(), shown.end(), matrix_dock_) == shown.end()) matrix_dock_->hide();
  if (shown.empty()) return;
  const std::size_t n = shown.size();
  addDockWidget(Qt::RightDockWidgetArea, shown[0]);
  std::vector<QDockWidget*> top{shown[0]}, bottom;
  if (n == 2) {
    splitDockWidget(shown[0], shown[1], Qt::Vertical);
    bottom = {shown[1]};
  } else if (n == 3) {
    splitDockWidget(shown[0], shown[1], Qt::Vertical);
    splitDockWidget(shown[1], shown[2], Qt::Horizontal);
    bottom = {shown[1], shown[2]};
  } else if (n >= 4) {
    const std::size_t cols = n == 4 ? 2 : 3;
    for (std::size_t c = 1; c < cols && c < n; ++c) {
      splitDockWidget(top.back(), shown[c], Qt::Horizontal);
      top.push_back(shown[c]);
    }
    for (std::size_t c = 0; cols + c < n; ++c) {
      splitDockWidget(top[c], shown[cols + c], Qt::Vertical);
      bottom.push_back(shown[cols + c]);
    }
  }
  for (QDockWidget* d : shown) d->show();
  // Equal cells once the docks have their geometry (a narrow pane would crop its scene), and
  // the editors under the panes at most a third of the height.
  QTimer::singleShot(0, this, [this, top, bottom] {
    if (!lesson_active_) return;
    const int right_w = width() - lesson_dock_->width();
    for (const std::vector<QDockWidget*>& row : {top, bottom}) {
      if (row.size() < 2) continue;
      const QList<QDockWidget*> docks(row.begin(), row.end());
      resizeDocks(docks, QList<int>(docks.size(), right_w / static_cast<int>(docks.size())), Qt::Horizontal);
    }
    if (!bottom.empty()) resizeDocks({top.front(), bottom.front()}, {height() / 3, height() / 3}, Qt::Vertical);
    for (QDockWidget* e : editor_docks_) {
      if (e->isVisible()) {
        resizeDocks({e}, {height() * 3 / 10}, Qt::Vertical);
        break;
      }
    }
  });
}

void MainWindow::resizeLessonColumn() {
  if (!lesson_active_) return;
  // A fixed width (resizeDocks() is not reliable right after docks moved): the slide's
  // proportions, as in the export (kLessonTextWidthFraction).
  lesson_view_->setFixedWidth(static_cast<int>(width() * kLessonTextWidthFraction));
}

void MainWindow::startLesson(lesson::Lesson lesson, int step_number, bool full_screen) {
  const int count = static_cast<int>(lesson.steps.size());
  if (count == 0) throw InputError("the lesson has no steps");
  if (step_number < 1 || step_number > count)
    throw InputError("--step " + std::to_string(step_number) + " is out of range: the lesson has steps 1 to " +
                     std::to_string(count));
  ensureLessonWidgets();
  if (!lesson_active_) {
    pre_lesson_state_ = saveState();
    for (Qt::Corner c : {Qt::TopLeftCorner, Qt::TopRightCorner, Qt::BottomLeftCorner, Qt::BottomRightCorner})
      pre_lesson_corners_.push_back(corner(c));
    explorer_title_ = windowTitle();
    lesson_active_ = true;
    model_->pause();
    main_toolbar_->hide();
    statusBar()->hide();
    // In a lesson Space and Home are lesson keys (LessonKeyFilter), not play and rewind.
    play_action_->setShortcut(QKeySequence());
    rewind_action_->setShortcut(QKeySequence());
    qApp->installEventFilter(lesson_keys_);
    setPaneTextZoom(true);
    arrangeLessonLayout();
    lesson_scale_ = 0.0;
    applyLessonScale();
    lesson_made_full_screen_ = full_screen && !isFullScreen();
    if (lesson_made_full_screen_) {
      pre_lesson_geometry_ = geometry();
      // Without a window manager (a bare X server, a kiosk) full screen alone does not resize.
      if (screen() != nullptr) setGeometry(screen()->geometry());
      full_screen_action_->setChecked(true);
    }
  }
  lesson_->setLesson(std::move(lesson), step_number);  // emits stepChanged -> showLessonStep
  export_lesson_action_->setEnabled(true);
}

std::optional<QString> MainWindow::openLesson(const QString& path, bool full_screen) {
  try {
    lesson::Lesson lesson = lesson::loadLesson(path.toStdString());
    // The lesson replaces the keyframes (applyStepState): unsaved ones are saved or given up
    // first, never lost silently (issue 6). Cancel = the user keeps them and no lesson starts.
    if (!keyframes_->confirmUnsavedKeyframes()) {
      showStatus(tr("Lesson not opened: the unsaved keyframes are kept"));
      return std::nullopt;
    }
    startLesson(std::move(lesson), 1, full_screen);
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  }
  return std::nullopt;
}

void MainWindow::leaveLesson() {
  if (!lesson_active_) return;
  lesson_active_ = false;
  qApp->removeEventFilter(lesson_keys_);
  blank_screen_->dismiss();
  setPaneTextZoom(false);
  play_action_->setShortcut(QKeySequence(Qt::Key_Space));
  rewind_action_->setShortcut(QKeySequence(Qt::Key_Home));
  setStyleSheet(QString());
  const Qt::Corner corners[] = {Qt::TopLeftCorner, Qt::TopRightCorner, Qt::BottomLeftCorner, Qt::BottomRightCorner};
  for (std::size_t i = 0; i < pre_lesson_corners_.size() && i < 4; ++i) setCorner(corners[i], pre_lesson_corners_[i]);
  pre_lesson_corners_.clear();
  restoreState(pre_lesson_state_);
  lesson_dock_->hide();
  matrix_dock_->hide();
  main_toolbar_->show();
  statusBar()->show();
  if (lesson_made_full_screen_) {
    full_screen_action_->setChecked(false);
    setGeometry(pre_lesson_geometry_);
  }
  lesson_made_full_screen_ = false;
  setWindowTitle(explorer_title_);
  refreshStatus();
  showStatus(tr("Left the lesson at step %1 of %2; the rotation and keyframes stay as they are")
                 .arg(lesson_->stepNumber())
                 .arg(lesson_->stepCount()));
}

void MainWindow::showLessonStep(int step_number) {
  if (!lesson_active_) return;
  const lesson::Step& step = lesson_->step();
  lesson_view_->showStep(lesson_->lesson(), step_number);
  if (step.matrix) {
    matrix_scene_->setMatrix(step.matrix->matrix);
    matrix_scene_->update(model_->viewState());
    matrix_pane_->view()->update();
  }
  arrangeLessonPanes();
  std::vector<bool> editor_shown(editor_docks_.size(), false);
  for (lesson::Editor e : lesson_->visibleEditors()) editor_shown[static_cast<std::size_t>(editorDockIndex(e))] = true;
  for (std::size_t i = 0; i < editor_docks_.size(); ++i) editor_docks_[i]->setVisible(editor_shown[i]);
  // The tab in front: the exercise when the step poses one, else the first editor it names.
  const std::vector<lesson::Editor> editors = lesson_->visibleEditors();
  if (step.exercise) {
    editor_docks_[7]->raise();
  } else if (!editors.empty()) {
    editor_docks_[static_cast<std::size_t>(editorDockIndex(editors.front()))]->raise();
  }
  lesson_view_->setFocus(Qt::OtherFocusReason);  // not the exercise's answer field: keys move on
  const QString lesson_title = QString::fromStdString(lesson_->lesson().title);
  setWindowTitle(tr("rotlab \u2014 %1 \u2014 step %2 / %3")
                     .arg(lesson_title.isEmpty() ? tr("lesson") : lesson_title)
                     .arg(step_number)
                     .arg(lesson_->stepCount()));
}

void MainWindow::setPaneTextZoom(bool lecture) {
  // The scenes size their texts by the pane's logical height (pixels * 72 / DPI), from 60 % of
  // the base size in small panes to 130 % in tall ones. For the hall the window's DPI is raised
  // so that even a small pane's captions reach the 130 % (lesson_theme::kPaneTextDpi), and
  // tall panes grow from there.
  std::vector<PaneWidget*> all = panes_;
  if (matrix_pane_ != nullptr) all.push_back(matrix_pane_);
  for (PaneWidget* pane : all) {
    pane->view()->renderWindow()->SetDPI(lecture ? lesson_theme::kPaneTextDpi : 72);
    pane->view()->update();
  }
}

void MainWindow::applyLessonScale() {
  if (!lesson_active_) return;
  // Type sizes follow the window height (1.0 at 1080 px): full screen on any projector.
  const double scale = std::clamp(height() / 1080.0, 0.6, 3.0);
  if (lesson_scale_ > 0.0 && std::abs(scale - lesson_scale_) < 0.03) return;
  lesson_scale_ = scale;
  lesson_view_->setScale(scale);
  setStyleSheet(lesson_theme::windowStyleSheet(scale));
}

void MainWindow::resizeEvent(QResizeEvent* event) {
  QMainWindow::resizeEvent(event);
  applyLessonScale();
  if (lesson_active_ && event->oldSize().width() != event->size().width()) resizeLessonColumn();
}

void MainWindow::setSpeakerNotesVisible(bool visible) {
  if (notes_action_->isChecked() != visible) notes_action_->setChecked(visible);  // re-enters once
  if (lesson_view_ != nullptr) lesson_view_->setNotesVisible(visible);
}

void MainWindow::openLessonWithDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open a lesson"), QString(),
                                                    tr("Lessons (*.md *.txt);;All files (*)"));
  if (path.isEmpty()) return;
  if (auto error = openLesson(path)) warn(tr("Lesson not opened"), *error);
}

void MainWindow::startShippedLesson() {
  const std::filesystem::path path =
      lesson::shippedLessonPath(QCoreApplication::applicationDirPath().toStdString());
  if (path.empty()) {
    warn(tr("Lecture not found"),
         tr("The shipped lecture (lessons/lecture.md) is neither in ../share/rotlab/lessons beside the program "
            "nor in the source tree."));
    return;
  }
  if (auto error = openLesson(QString::fromStdString(path.string()))) warn(tr("Lesson not opened"), *error);
}

void MainWindow::exportLessonWithDialog() {
  if (!lesson_->hasLesson()) return;
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Export every step into a folder"));
  if (dir.isEmpty()) return;
  QApplication::setOverrideCursor(Qt::WaitCursor);
  try {
    const QStringList files = exportLesson(lesson_->lesson(), dir, QSize(1920, 1080));
    QApplication::restoreOverrideCursor();
    showStatus(tr("Exported %1 steps to %2").arg(files.size()).arg(dir));
  } catch (const std::exception& e) {
    QApplication::restoreOverrideCursor();
    warn(tr("Lesson export failed"), QString::fromStdString(e.what()));
  }
}

}  // namespace rotlab::ui
