#include "lesson/classroom_mode.hpp"

#include <rotlab/ui/dock_registry.hpp>
#include "exercise_panel.hpp"
#include "keyframe_panel.hpp"
#include "lesson/blank_screen.hpp"
#include "lesson/lesson_controller.hpp"
#include "lesson/lesson_export.hpp"
#include "lesson/lesson_keys.hpp"
#include "lesson/lesson_theme.hpp"
#include "lesson/lesson_view.hpp"
#include "lesson/studied_matrix_scene.hpp"
#include "pane_grid.hpp"
#include <rotlab/ui/pane_widget.hpp>
#include <rotlab/ui/rotation_model.hpp>

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QFileDialog>
#include <QMainWindow>
#include <QMenu>
#include <QScreen>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <memory>
#include <string>

namespace rotlab::ui {

namespace {
constexpr Qt::Corner kCorners[] = {Qt::TopLeftCorner, Qt::TopRightCorner, Qt::BottomLeftCorner,
                                   Qt::BottomRightCorner};
}

ClassroomMode::ClassroomMode(const Explorer& explorer)
    : QObject(explorer.window), explorer_(explorer), window_(explorer.window) {
  controller_ = new LessonController(*explorer_.model, this);
  controller_->setExercisePanel(explorer_.exercise);
  connect(controller_, &LessonController::stepChanged, this, &ClassroomMode::showStep);
  createMenu();
}

ClassroomMode::~ClassroomMode() = default;

void ClassroomMode::createMenu() {
  menu_ = new QMenu(tr("&Lesson"), window_);
  auto* open = menu_->addAction(tr("&Open lesson\u2026"), this, &ClassroomMode::openWithDialog);
  open->setShortcut(QKeySequence(tr("Ctrl+L")));
  open->setStatusTip(tr("Present a lesson file (Markdown steps, see lessons/lecture.md)"));
  auto* shipped = menu_->addAction(tr("Start the shipped &lecture"), this, &ClassroomMode::startShippedLesson);
  shipped->setShortcut(QKeySequence(tr("Ctrl+Shift+L")));
  shipped->setStatusTip(tr("The lecture \"Rotations in Computer Graphics\" step by step, full screen"));
  export_action_ = menu_->addAction(tr("&Export lesson as images\u2026"), this, &ClassroomMode::exportWithDialog);
  export_action_->setStatusTip(tr("Every step of the current lesson as a 1920x1080 PNG (step-01.png, ...)"));
  export_action_->setEnabled(false);
  menu_->addSeparator();
  auto* next = menu_->addAction(tr("&Next step\t(PgDn, \u2192, Space)"), controller_, &LessonController::next);
  auto* previous =
      menu_->addAction(tr("&Previous step\t(PgUp, \u2190, Backspace)"), controller_, &LessonController::previous);
  notes_action_ = menu_->addAction(tr("Speaker &notes\t(N)"));
  notes_action_->setCheckable(true);
  notes_action_->setStatusTip(tr("Show the step's speaker notes under the text (for the presenter's screen)"));
  connect(notes_action_, &QAction::toggled, this, &ClassroomMode::setSpeakerNotesVisible);
  auto* black = menu_->addAction(tr("&Black screen\t(B, .)"), this, [this] {
    if (blank_screen_ != nullptr) blank_screen_->toggle(Qt::black);
  });
  black->setStatusTip(tr("Blank the projector while you talk or write on the board; any key brings the lesson back"));
  auto* white = menu_->addAction(tr("&White screen\t(W, ,)"), this, [this] {
    if (blank_screen_ != nullptr) blank_screen_->toggle(Qt::white);
  });
  white->setStatusTip(tr("A white screen (a light for the board); any key brings the lesson back"));
  auto* leave_action = menu_->addAction(tr("&Leave lesson\t(Esc)"), this, &ClassroomMode::leave);
  leave_action->setStatusTip(tr("Back to free exploration; the rotation stays as it is"));
  for (QAction* a : {next, previous, notes_action_, black, white, leave_action}) a->setEnabled(false);
  connect(menu_, &QMenu::aboutToShow, this, [this, next, previous, black, white, leave_action] {
    black->setEnabled(active_);
    white->setEnabled(active_);
    next->setEnabled(active_ && controller_->stepNumber() < controller_->stepCount());
    previous->setEnabled(active_ && controller_->stepNumber() > 1);
    notes_action_->setEnabled(active_);
    leave_action->setEnabled(active_);
    export_action_->setEnabled(controller_->hasLesson());
  });
}

void ClassroomMode::ensureWidgets() {
  if (text_dock_ != nullptr) return;
  auto dock = [this](const QString& title, const QString& object_name, QWidget* content) {
    auto* d = new QDockWidget(title, window_);
    d->setObjectName(object_name);
    d->setWidget(content);
    return d;
  };
  view_ = new LessonView(LessonView::Audience::Presenter, window_);
  view_->setFocusPolicy(Qt::StrongFocus);  // the keys' home while presenting
  text_dock_ = dock(tr("Lesson"), QStringLiteral("lesson_text"), view_);
  text_dock_->setFeatures(QDockWidget::NoDockWidgetFeatures);
  text_dock_->setTitleBarWidget(new QWidget(text_dock_));  // a slide, not a tool window
  matrix_pane_ = new PaneWidget(Pane::Aircraft, std::make_unique<StudiedMatrixScene>(), explorer_.model, window_);
  matrix_pane_->setMinimumSize(200, 160);
  matrix_dock_ = dock(matrix_pane_->title(), QStringLiteral("lesson_matrix"), matrix_pane_);
  matrix_dock_->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                            QDockWidget::DockWidgetClosable);
  keys_ = new LessonKeyFilter(window_, view_, this);
  connect(keys_, &LessonKeyFilter::next, controller_, &LessonController::next);
  connect(keys_, &LessonKeyFilter::previous, controller_, &LessonController::previous);
  connect(keys_, &LessonKeyFilter::first, controller_, &LessonController::first);
  connect(keys_, &LessonKeyFilter::last, controller_, &LessonController::last);
  connect(keys_, &LessonKeyFilter::leave, this, &ClassroomMode::leave);
  connect(keys_, &LessonKeyFilter::toggleNotes, notes_action_, &QAction::toggle);
  blank_screen_ = new BlankScreen(window_);
  keys_->setBlankScreen(blank_screen_);
  connect(keys_, &LessonKeyFilter::blackScreen, this, [this] { blank_screen_->toggle(Qt::black); });
  connect(keys_, &LessonKeyFilter::whiteScreen, this, [this] { blank_screen_->toggle(Qt::white); });
}

void ClassroomMode::arrangeLayout() {
  // Left, full height: the lesson text. Right: the step's panes (arrangePanes()), the step's
  // editors as tabs under them.
  const DockRegistry& docks = *explorer_.docks;
  for (QDockWidget* d : docks.paneDocks()) d->setFloating(false);
  for (QDockWidget* d : docks.editorDocks()) d->setFloating(false);
  window_->setCorner(Qt::TopLeftCorner, Qt::LeftDockWidgetArea);
  window_->setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
  window_->addDockWidget(Qt::LeftDockWidgetArea, text_dock_);
  for (QDockWidget* d : docks.paneDocks()) window_->addDockWidget(Qt::RightDockWidgetArea, d);  // placed per step
  window_->addDockWidget(Qt::RightDockWidgetArea, matrix_dock_);
  // The editors as tabs (side by side they would need more width than the panes have).
  QDockWidget* first = nullptr;
  for (Editor e : kAllEditors) {
    QDockWidget* editor = docks.editor(e);
    if (first == nullptr) {
      window_->addDockWidget(Qt::BottomDockWidgetArea, editor);
      first = editor;
    } else {
      window_->tabifyDockWidget(first, editor);
    }
  }
  docks.presets()->hide();  // not part of a lesson
  text_dock_->show();
  resizeTextColumn();
}

void ClassroomMode::arrangePanes() {
  // The step's panes (the matrix under study first) in paneGrid()'s cells, as the export
  // draws them. A dock cannot leave a hole: under a short row's missing cell the dock above
  // reaches down.
  std::vector<QDockWidget*> shown;
  if (controller_->step().matrix) shown.push_back(matrix_dock_);
  for (Pane pane : controller_->visiblePanes()) shown.push_back(explorer_.docks->pane(pane));
  for (QDockWidget* d : explorer_.docks->paneDocks())
    if (std::find(shown.begin(), shown.end(), d) == shown.end()) d->hide();
  if (std::find(shown.begin(), shown.end(), matrix_dock_) == shown.end()) matrix_dock_->hide();
  if (shown.empty()) return;
  const PaneGrid grid = paneGrid(static_cast<int>(shown.size()));
  std::vector<std::vector<QDockWidget*>> rows(static_cast<std::size_t>(grid.rows));
  std::vector<const PaneGridCell*> above(static_cast<std::size_t>(grid.columns), nullptr);
  std::vector<QDockWidget*> above_dock(static_cast<std::size_t>(grid.columns), nullptr);
  for (std::size_t i = 0; i < grid.cells.size(); ++i) {
    const PaneGridCell& cell = grid.cells[i];
    std::vector<QDockWidget*>& row = rows[static_cast<std::size_t>(cell.row)];
    const auto column = static_cast<std::size_t>(cell.column);
    if (i == 0) {
      window_->addDockWidget(Qt::RightDockWidgetArea, shown[i]);
    } else if (cell.row == 0 || (!row.empty() && above[column] != nullptr && above[column]->column_span > 1)) {
      window_->splitDockWidget(row.back(), shown[i], Qt::Horizontal);  // beside the previous one
    } else {
      window_->splitDockWidget(above_dock[column], shown[i], Qt::Vertical);  // under its column's cell
    }
    row.push_back(shown[i]);
    for (int c = cell.column; c < cell.column + cell.column_span; ++c) {
      above[static_cast<std::size_t>(c)] = &cell;
      above_dock[static_cast<std::size_t>(c)] = shown[i];
    }
  }
  for (QDockWidget* d : shown) d->show();
  // Equal cells once the docks have their geometry (a narrow pane would crop its scene), and
  // the editors under the panes at most a third of the height.
  QTimer::singleShot(0, this, [this, rows] {
    if (!active_) return;
    const int right_w = window_->width() - text_dock_->width();
    for (const std::vector<QDockWidget*>& row : rows) {
      if (row.size() < 2) continue;
      const QList<QDockWidget*> docks(row.begin(), row.end());
      window_->resizeDocks(docks, QList<int>(docks.size(), right_w / static_cast<int>(docks.size())), Qt::Horizontal);
    }
    const int h = window_->height();
    if (rows.size() > 1) window_->resizeDocks({rows[0].front(), rows[1].front()}, {h / 3, h / 3}, Qt::Vertical);
    for (QDockWidget* e : explorer_.docks->editorDocks()) {
      if (e->isVisible()) {
        window_->resizeDocks({e}, {h * 3 / 10}, Qt::Vertical);
        break;
      }
    }
  });
}

void ClassroomMode::resizeTextColumn() {
  if (!active_) return;
  // A fixed width (resizeDocks() is not reliable right after docks moved): the slide's
  // proportions, as in the export (kLessonTextWidthFraction).
  view_->setFixedWidth(static_cast<int>(window_->width() * kLessonTextWidthFraction));
}

void ClassroomMode::start(lesson::Lesson lesson, int step_number, bool full_screen) {
  LessonController::checkStepNumber(lesson, step_number);  // before anything changes
  ensureWidgets();
  if (!active_) {
    pre_lesson_state_ = window_->saveState();
    for (Qt::Corner c : kCorners) pre_lesson_corners_.push_back(window_->corner(c));
    explorer_title_ = window_->windowTitle();
    active_ = true;
    explorer_.model->pause();
    explorer_.toolbar->hide();
    window_->statusBar()->hide();
    // In a lesson Space and Home are lesson keys (LessonKeyFilter), not play and rewind.
    explorer_.play->setShortcut(QKeySequence());
    explorer_.rewind->setShortcut(QKeySequence());
    qApp->installEventFilter(keys_);
    explorer_.model->setPaneTextDpi(lesson_theme::kPaneTextDpi);
    arrangeLayout();
    scale_ = 0.0;
    applyScale();
    made_full_screen_ = full_screen && !window_->isFullScreen();
    if (made_full_screen_) {
      pre_lesson_geometry_ = window_->geometry();
      // Without a window manager (a bare X server, a kiosk) full screen alone does not resize.
      if (window_->screen() != nullptr) window_->setGeometry(window_->screen()->geometry());
      explorer_.full_screen->setChecked(true);
    }
  }
  controller_->setLesson(std::move(lesson), step_number);  // emits stepChanged -> showStep
  export_action_->setEnabled(true);
}

bool ClassroomMode::open(const QString& path, bool full_screen) {
  lesson::Lesson lesson = lesson::loadLesson(path.toStdString());
  // The lesson replaces the keyframes (applyStepState): unsaved ones are saved or given up
  // first, never lost silently. Cancel = the user keeps them and no lesson starts.
  if (!explorer_.keyframes->confirmUnsavedKeyframes()) {
    emit statusMessage(tr("Lesson not opened: the unsaved keyframes are kept"));
    return false;
  }
  start(std::move(lesson), 1, full_screen);
  return true;
}

void ClassroomMode::leave() {
  if (!active_) return;
  active_ = false;
  qApp->removeEventFilter(keys_);
  blank_screen_->dismiss();
  explorer_.model->setPaneTextDpi(kDeskPaneTextDpi);
  explorer_.play->setShortcut(QKeySequence(Qt::Key_Space));
  explorer_.rewind->setShortcut(QKeySequence(Qt::Key_Home));
  window_->setStyleSheet(QString());
  for (std::size_t i = 0; i < pre_lesson_corners_.size() && i < std::size(kCorners); ++i)
    window_->setCorner(kCorners[i], pre_lesson_corners_[i]);
  pre_lesson_corners_.clear();
  window_->restoreState(pre_lesson_state_);
  text_dock_->hide();
  matrix_dock_->hide();
  explorer_.toolbar->show();
  window_->statusBar()->show();
  if (made_full_screen_) {
    explorer_.full_screen->setChecked(false);
    window_->setGeometry(pre_lesson_geometry_);
  }
  made_full_screen_ = false;
  window_->setWindowTitle(explorer_title_);
  emit left();
  emit statusMessage(tr("Left the lesson at step %1 of %2; the rotation and keyframes stay as they are")
                         .arg(controller_->stepNumber())
                         .arg(controller_->stepCount()));
}

void ClassroomMode::showStep(int step_number) {
  if (!active_) return;
  const lesson::Step& step = controller_->step();
  view_->showStep(controller_->lesson(), step_number);
  arrangePanes();
  const std::vector<Editor> editors = controller_->visibleEditors();
  for (Editor e : kAllEditors)
    explorer_.docks->editor(e)->setVisible(std::find(editors.begin(), editors.end(), e) != editors.end());
  explorer_.docks->presets()->hide();
  // The tab in front: the exercise when the step poses one, else the first editor it names.
  if (step.exercise) {
    explorer_.docks->editor(Editor::Exercise)->raise();
  } else if (!editors.empty()) {
    explorer_.docks->editor(editors.front())->raise();
  }
  view_->setFocus(Qt::OtherFocusReason);  // not the exercise's answer field: keys move on
  const QString lesson_title = QString::fromStdString(controller_->lesson().title);
  window_->setWindowTitle(tr("rotlab \u2014 %1 \u2014 step %2 / %3")
                              .arg(lesson_title.isEmpty() ? tr("lesson") : lesson_title)
                              .arg(step_number)
                              .arg(controller_->stepCount()));
}

void ClassroomMode::applyScale() {
  if (!active_) return;
  // Type sizes follow the window height (1.0 at 1080 px): full screen on any projector.
  const double scale = std::clamp(window_->height() / 1080.0, 0.6, 3.0);
  if (scale_ > 0.0 && std::abs(scale - scale_) < 0.03) return;
  scale_ = scale;
  view_->setScale(scale);
  window_->setStyleSheet(lesson_theme::windowStyleSheet(scale));
}

void ClassroomMode::windowResized(const QSize& old_size, const QSize& new_size) {
  applyScale();
  if (active_ && old_size.width() != new_size.width()) resizeTextColumn();
}

void ClassroomMode::setSpeakerNotesVisible(bool visible) {
  if (notes_action_->isChecked() != visible) notes_action_->setChecked(visible);  // re-enters once
  if (view_ != nullptr) view_->setNotesVisible(visible);
}

void ClassroomMode::openReportingErrors(const QString& path) {
  try {
    open(path);
  } catch (const Error& e) {
    emit warning(tr("Lesson not opened"), QString::fromStdString(e.what()));
  }
}

void ClassroomMode::openWithDialog() {
  const QString path = QFileDialog::getOpenFileName(window_, tr("Open a lesson"), QString(),
                                                    tr("Lessons (*.md *.txt);;All files (*)"));
  if (!path.isEmpty()) openReportingErrors(path);
}

void ClassroomMode::startShippedLesson() {
  const std::filesystem::path path =
      lesson::shippedLessonPath(QCoreApplication::applicationDirPath().toStdString());
  if (path.empty()) {
    emit warning(tr("Lecture not found"),
                 tr("The shipped lecture (lessons/lecture.md) is neither in ../share/rotlab/lessons beside the "
                    "program nor in the source tree."));
    return;
  }
  openReportingErrors(QString::fromStdString(path.string()));
}

void ClassroomMode::exportWithDialog() {
  if (!controller_->hasLesson()) return;
  const QString dir = QFileDialog::getExistingDirectory(window_, tr("Export every step into a folder"));
  if (dir.isEmpty()) return;
  QApplication::setOverrideCursor(Qt::WaitCursor);
  try {
    const QStringList files = exportLesson(controller_->lesson(), dir, QSize(1920, 1080));
    QApplication::restoreOverrideCursor();
    emit statusMessage(tr("Exported %1 steps to %2").arg(files.size()).arg(dir));
  } catch (const Error& e) {
    QApplication::restoreOverrideCursor();
    emit warning(tr("Lesson export failed"), QString::fromStdString(e.what()));
  }
}

}  // namespace rotlab::ui
