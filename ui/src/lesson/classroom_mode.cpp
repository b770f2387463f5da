#include "lesson/classroom_mode.hpp"

#include <rotlab/ui/dock_registry.hpp>
#include "exercise_panel.hpp"
#include "keyframe_panel.hpp"
#include "lesson/blank_screen.hpp"
#include "lesson/camera_scene.hpp"
#include "lesson/lesson_controller.hpp"
#include "lesson/lesson_export.hpp"
#include "lesson/lesson_handout.hpp"
#include "lesson/lesson_keys.hpp"
#include "lesson/lesson_screens.hpp"
#include "lesson/presenter_view.hpp"
#include "lesson/lesson_theme.hpp"
#include "lesson/lesson_view.hpp"
#include "lesson/studied_matrix_scene.hpp"
#include "pane_grid.hpp"
#include <rotlab/ui/pane_widget.hpp>
#include <rotlab/ui/rotation_model.hpp>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QLayout>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QStyle>
#include <QScreen>
#include <QScrollArea>
#include <QStatusBar>
#include <QTabBar>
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
constexpr int kRestoreSettleMs = 1500;  // a window manager's full-screen exit takes a moment
constexpr Qt::Corner kCorners[] = {Qt::TopLeftCorner, Qt::TopRightCorner, Qt::BottomLeftCorner,
                                   Qt::BottomRightCorner};
}

ClassroomMode::ClassroomMode(const Explorer& explorer)
    : QObject(explorer.window), explorer_(explorer), window_(explorer.window) {
  controller_ = new LessonController(*explorer_.model, this);
  controller_->setExercisePanel(explorer_.exercise);
  connect(controller_, &LessonController::stepChanged, this, &ClassroomMode::showStep);
  screens_ = new LessonScreens(window_, this);
  connect(screens_, &LessonScreens::next, controller_, &LessonController::next);
  connect(screens_, &LessonScreens::previous, controller_, &LessonController::previous);
  connect(screens_, &LessonScreens::blackScreen, this, [this] {
    if (blank_screen_ != nullptr) blank_screen_->toggle(Qt::black);
  });
  connect(screens_, &LessonScreens::leave, this, &ClassroomMode::leave);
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
  handout_action_ = menu_->addAction(tr("Export lesson as a PDF &handout\u2026"), this, &ClassroomMode::exportHandoutWithDialog);
  handout_action_->setStatusTip(tr("The lesson as one PDF to print: a title page, then every step with its text and "
                                   "panes; speaker notes and answers only if asked for"));
  handout_action_->setEnabled(false);
  menu_->addSeparator();
  auto* next = menu_->addAction(tr("&Next step\t(PgDn, \u2192, Space)"), controller_, &LessonController::next);
  auto* previous =
      menu_->addAction(tr("&Previous step\t(PgUp, \u2190, Backspace)"), controller_, &LessonController::previous);
  notes_action_ = menu_->addAction(tr("Speaker &notes\t(N)"));
  notes_action_->setCheckable(true);
  notes_action_->setStatusTip(tr("The step's speaker notes in the presenter view (with one screen: its own window); "
                                 "never on the slide"));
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
    handout_action_->setEnabled(controller_->hasLesson());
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
  view_ = new LessonView(LessonView::Audience::Slide, window_);
  view_->setFocusPolicy(Qt::StrongFocus);  // the keys' home while presenting
  text_dock_ = dock(tr("Lesson"), QStringLiteral("lesson_text"), view_);
  text_dock_->setFeatures(QDockWidget::NoDockWidgetFeatures);
  text_dock_->setTitleBarWidget(new QWidget(text_dock_));  // a slide, not a tool window
  // The lesson's own scenes, each in a pane of its own dock (never in a saved layout).
  const auto scene_dock = [&](std::unique_ptr<Scene> scene, const QString& object_name, PaneWidget*& pane) {
    pane = new PaneWidget(Pane::Aircraft, std::move(scene), explorer_.model, window_);
    pane->setMinimumSize(200, 160);
    QDockWidget* d = dock(pane->title(), object_name, pane);
    d->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable | QDockWidget::DockWidgetClosable);
    return d;
  };
  matrix_dock_ = scene_dock(std::make_unique<StudiedMatrixScene>(), QStringLiteral("lesson_matrix"), matrix_pane_);
  camera_dock_ = scene_dock(std::make_unique<CameraScene>(), QStringLiteral("lesson_camera"), camera_pane_);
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
  connect(blank_screen_, &BlankScreen::blankingChanged, this, [this](bool blanking) {
    screens_->setProjectorBlank(!blanking ? QString() : blank_screen_->color() == Qt::black ? tr("black") : tr("white"));
  });
}

void ClassroomMode::arrangeLayout() {
  // Left, full height: the lesson text and under it the step's editors as tabs, the one its
  // `try:` works with in front (showStep()). Right: the step's panes (arrangePanes()), so a
  // step's panes get the whole right side, not what the editors leave of it.
  const DockRegistry& docks = *explorer_.docks;
  for (QDockWidget* d : docks.paneDocks()) d->setFloating(false);
  for (QDockWidget* d : docks.editorDocks()) d->setFloating(false);
  window_->setCorner(Qt::TopLeftCorner, Qt::LeftDockWidgetArea);
  window_->setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
  window_->addDockWidget(Qt::LeftDockWidgetArea, text_dock_);
  // The panes are placed per step (arrangePanes()); hidden until then, as all five stacked
  // would ask the window for more height than the screen has.
  for (QDockWidget* d : docks.paneDocks()) {
    d->hide();
    window_->addDockWidget(Qt::RightDockWidgetArea, d);
  }
  for (QDockWidget* d : {matrix_dock_, camera_dock_}) {
    d->hide();
    window_->addDockWidget(Qt::RightDockWidgetArea, d);
  }
  // The editors as tabs (one above the other they would squeeze the text).
  QDockWidget* first = nullptr;
  for (Editor e : kAllEditors) {
    QDockWidget* editor = docks.editor(e);
    if (first == nullptr) {
      window_->splitDockWidget(text_dock_, editor, Qt::Vertical);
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
  if (controller_->step().camera) shown.push_back(camera_dock_);
  for (Pane pane : controller_->visiblePanes()) shown.push_back(explorer_.docks->pane(pane));
  for (QDockWidget* d : explorer_.docks->paneDocks())
    if (std::find(shown.begin(), shown.end(), d) == shown.end()) d->hide();
  for (QDockWidget* d : {matrix_dock_, camera_dock_})
    if (std::find(shown.begin(), shown.end(), d) == shown.end()) d->hide();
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
  // Equal cells once the docks have their geometry (a narrow pane would crop its scene).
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
    fitEditorToContent();
  });
}

void ClassroomMode::setPaneHintsVisible(bool visible) {
  for (QDockWidget* dock : explorer_.docks->paneDocks())
    if (auto* pane = qobject_cast<PaneWidget*>(dock->widget())) pane->setHintVisible(visible);
  for (PaneWidget* pane : {matrix_pane_, camera_pane_})
    if (pane != nullptr) pane->setHintVisible(false);  // only ever in a lesson
}

void ClassroomMode::fitEditorToContent() {
  // The editor in front at most as tall as its content (and its tab bar) asks, and at most
  // kMaxEditorHeightFraction of the window: the lesson text takes the rest of its column. A
  // maximum height, as resizeDocks() is not kept while docks are being shown and hidden.
  constexpr double kMaxEditorHeightFraction = 0.55;
  for (QDockWidget* d : explorer_.docks->editorDocks()) {
    d->setMaximumHeight(QWIDGETSIZE_MAX);
    d->widget()->setMinimumHeight(0);
  }
  if (front_editor_ == nullptr || !front_editor_->isVisible()) return;
  int content_h = front_editor_->widget()->sizeHint().height();
  if (const auto* area = qobject_cast<QScrollArea*>(front_editor_->widget()); area != nullptr && area->widget() != nullptr)
    content_h = area->widget()->sizeHint().height() + 2 * area->frameWidth();
  const int chrome_h = front_editor_->height() - front_editor_->widget()->height();  // its title bar
  // The slide comes first: its text shows whole (at the smallest type at worst); the editor
  // scrolls in what is left.
  const int separator_px = window_->style()->pixelMetric(QStyle::PM_DockWidgetSeparatorExtent, nullptr, window_);
  const int column_h = window_->height() - window_->menuBar()->height() - separator_px;
  const int text_needed_h = view_->heightNeededAtSmallestType() + (text_dock_->height() - view_->height());
  // An exercise's question, answer line and Check always show whole: they are the step's
  // point; the slide's text then gives up room (down to its smallest type, then it scrolls).
  const int floor_px = keepTheQuestionShown();
  const int editor_h = std::min({content_h + chrome_h, static_cast<int>(window_->height() * kMaxEditorHeightFraction),
                                 column_h - text_needed_h});
  front_editor_->setMaximumHeight(std::max(editor_h, floor_px));
  // The estimate checked against the laid-out slide: while its text still lacks room, the
  // editor gives it up (a few rounds, once the layout has run).
  QTimer::singleShot(0, this, [this] { giveTheTextRoom(3); });
}

int ClassroomMode::keepTheQuestionShown() {
  const int least_px = front_editor_->minimumSizeHint().height();
  if (front_editor_ != explorer_.docks->editor(Editor::Exercise) || explorer_.exercise == nullptr) return least_px;
  int frame_px = 0;
  if (const auto* area = qobject_cast<QScrollArea*>(front_editor_->widget())) frame_px = 2 * area->frameWidth();
  const int chrome_h = front_editor_->height() - front_editor_->widget()->height();  // its title bar
  // As laid out now: the question's lines depend on the column's width, known after a layout.
  const int question_px = explorer_.exercise->questionBottomPx() + frame_px;
  front_editor_->widget()->setMinimumHeight(question_px);  // the dock layout gives it that much
  const int floor_px = std::max(least_px, question_px + chrome_h);
  if (front_editor_->maximumHeight() < floor_px) front_editor_->setMaximumHeight(floor_px);
  return floor_px;
}

void ClassroomMode::giveTheTextRoom(int rounds) {
  if (!active_ || front_editor_ == nullptr || rounds <= 0) return;
  const int floor_px = keepTheQuestionShown();
  const int missing_px = view_->missingHeightPx();
  if (missing_px <= 0 || front_editor_->height() <= floor_px) return;
  front_editor_->setMaximumHeight(std::max(floor_px, front_editor_->height() - missing_px - 8));
  QTimer::singleShot(0, this, [this, rounds] { giveTheTextRoom(rounds - 1); });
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
    // The explorer as it is: what leave() puts back and what is saved while the lesson runs.
    explorer_look_ = {};
    explorer_look_.geometry = window_->saveGeometry();
    explorer_look_.normal_geometry = window_->geometry();
    explorer_look_.window_state = window_->windowState();
    explorer_look_.state = window_->saveState();
    for (Qt::Corner c : kCorners) explorer_look_.corners.push_back(window_->corner(c));
    explorer_look_.title = window_->windowTitle();
    for (QWidget* w : window_->findChildren<QWidget*>())
      explorer_look_.fonts.push_back({w, w->testAttribute(Qt::WA_SetFont) ? std::optional<QFont>(w->font()) : std::nullopt});
    explorer_look_.toolbar_visible = !explorer_.toolbar->isHidden();
    explorer_look_.status_bar_visible = !window_->statusBar()->isHidden();
    active_ = true;
    explorer_.model->pause();
    explorer_look_.animated = window_->isAnimated();
    for (QDockWidget* d : explorer_.docks->editorDocks()) {
      explorer_look_.editor_heights.emplace_back(d->maximumHeight(), d->widget()->minimumHeight());
      d->widget()->setMinimumHeight(0);
    }
    window_->setAnimated(false);  // a step's layout at once (resizeDocks() does not wait for an animation)
    // The steps pose their exercises: the exercise panel's picker and practice mode give way to
    // the question, the answer and Check.
    if (explorer_.exercise != nullptr) explorer_.exercise->setPickerVisible(false);
    explorer_.toolbar->hide();
    window_->statusBar()->hide();
    // In a lesson Space and Home are lesson keys (LessonKeyFilter), not play and rewind.
    explorer_.play->setShortcut(QKeySequence());
    explorer_.rewind->setShortcut(QKeySequence());
    qApp->installEventFilter(keys_);
    explorer_.model->setPaneTextDpi(lesson_theme::kPaneTextDpi);
    setPaneHintsVisible(false);  // the hall reads the slide, not the mouse's hints
    arrangeLayout();
    scale_ = 0.0;
    applyScale();
    explorer_look_.screen = window_->screen();
    screens_->begin();  // the slide onto the projector, the presenter view onto the laptop
    view_->setKeyHintsVisible(!screens_->presenterShown());
    made_full_screen_ = full_screen && !window_->isFullScreen();
    if (made_full_screen_) {
      // Without a window manager (a bare X server, a kiosk) full screen alone does not resize.
      if (window_->screen() != nullptr) window_->setGeometry(window_->screen()->geometry());
      explorer_.full_screen->setChecked(true);
    }
  }
  controller_->setLesson(std::move(lesson), step_number);  // emits stepChanged -> showStep
  notes_action_->setChecked(screens_->presenterShown());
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
  front_editor_ = nullptr;
  qApp->removeEventFilter(keys_);
  blank_screen_->dismiss();
  explorer_.model->setPaneTextDpi(kDeskPaneTextDpi);
  setPaneHintsVisible(true);
  explorer_.play->setShortcut(QKeySequence(Qt::Key_Space));
  explorer_.rewind->setShortcut(QKeySequence(Qt::Key_Home));
  // The explorer's type first (no style sheet: every widget's own font again, polished now),
  // so that its docks are sized with the explorer's fonts, not the lecture hall's.
  window_->setStyleSheet(QString());
  // The style sheet's type sizes stay in some widgets (a spin box's line edit, a scroll area's
  // viewport): each widget its own font again, or none (it inherits), as before the lesson.
  // A widget with a style sheet of its own (a field marked invalid and back) keeps the lecture
  // hall's padding until its sheet is applied again.
  for (const auto& [widget, font] : explorer_look_.fonts) {
    if (widget == nullptr) continue;
    widget->setFont(font.value_or(QFont()));
    if (widget->testAttribute(Qt::WA_StyleSheet)) widget->setStyleSheet(widget->styleSheet());
    QEvent style_change(QEvent::StyleChange);  // drops size hints cached under the lesson's style
    QCoreApplication::sendEvent(widget, &style_change);
  }
  explorer_look_.fonts.clear();
  for (std::size_t i = 0; i < explorer_look_.corners.size() && i < std::size(kCorners); ++i)
    window_->setCorner(kCorners[i], explorer_look_.corners[i]);
  // The lesson's docks leave the window: no saved layout ever names them.
  for (QDockWidget* d : {text_dock_, matrix_dock_, camera_dock_}) {
    d->hide();
    window_->removeDockWidget(d);
  }
  if (made_full_screen_) explorer_.full_screen->setChecked(false);
  made_full_screen_ = false;
  screens_->end(explorer_look_.screen);
  notes_action_->setChecked(false);
  explorer_.toolbar->setVisible(explorer_look_.toolbar_visible);
  window_->statusBar()->setVisible(explorer_look_.status_bar_visible);
  if (explorer_.exercise != nullptr) explorer_.exercise->setPickerVisible(true);
  window_->setWindowTitle(explorer_look_.title);
  window_->setAnimated(explorer_look_.animated);
  for (std::size_t i = 0; i < explorer_look_.editor_heights.size(); ++i) {
    QDockWidget* d = explorer_.docks->editorDocks()[i];
    d->setMaximumHeight(explorer_look_.editor_heights[i].first);
    d->widget()->setMinimumHeight(explorer_look_.editor_heights[i].second);
  }
  restoreExplorerLayout();
  // A window manager leaves full screen when it gets round to it: the layout once more when
  // the window has its size again (windowResized()) and after the events now queued.
  restoring_layout_ = true;
  QTimer::singleShot(0, this, &ClassroomMode::restoreExplorerLayout);
  QTimer::singleShot(kRestoreSettleMs, this, [this] {
    if (!active_) restoreExplorerLayout();
    restoring_layout_ = false;
  });
  emit left();
  emit statusMessage(tr("Left the lesson at step %1 of %2; the rotation and keyframes stay as they are")
                         .arg(controller_->stepNumber())
                         .arg(controller_->stepCount()));
}

void ClassroomMode::restoreExplorerLayout() {
  if (active_) return;
  // The widgets' size hints with the explorer's fonts first: restoreState() clamps to them.
  QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
  if (QLayout* layout = window_->layout()) layout->activate();
  if (window_->windowState() != explorer_look_.window_state) window_->setWindowState(explorer_look_.window_state);
  const bool normal = !(explorer_look_.window_state & (Qt::WindowFullScreen | Qt::WindowMaximized));
  if (normal && window_->geometry() != explorer_look_.normal_geometry) window_->setGeometry(explorer_look_.normal_geometry);
  window_->restoreState(explorer_look_.state);
}

QByteArray ClassroomMode::explorerGeometry() const {
  return active_ ? explorer_look_.geometry : window_->saveGeometry();
}

QByteArray ClassroomMode::explorerState() const { return active_ ? explorer_look_.state : window_->saveState(); }

void ClassroomMode::showStep(int step_number) {
  if (!active_) return;
  const lesson::Step& step = controller_->step();
  view_->showStep(controller_->lesson(), step_number);
  screens_->showStep(controller_->lesson(), step_number);
  arrangePanes();
  const std::vector<Editor> editors = controller_->visibleEditors();
  for (Editor e : kAllEditors)
    explorer_.docks->editor(e)->setVisible(std::find(editors.begin(), editors.end(), e) != editors.end());
  explorer_.docks->presets()->hide();
  // The tab in front: the exercise when the step poses one, else the first editor it names
  // (the one its `try:` works with), sized to its content once the docks are placed.
  front_editor_ = step.exercise    ? explorer_.docks->editor(Editor::Exercise)
                  : editors.empty() ? nullptr
                                    : explorer_.docks->editor(editors.front());
  if (front_editor_ != nullptr) front_editor_->raise();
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
  if (restoring_layout_ && !active_) {
    restoreExplorerLayout();
    return;
  }
  applyScale();
  if (!active_) return;
  if (old_size.width() != new_size.width()) resizeTextColumn();
  // The question's lines and the slide's room depend on the size: fitted again once laid out.
  QTimer::singleShot(0, this, [this] {
    if (active_) fitEditorToContent();
  });
}

void ClassroomMode::setSpeakerNotesVisible(bool visible) {
  if (notes_action_->isChecked() != visible) notes_action_->setChecked(visible);  // re-enters once
  if (screens_ != nullptr && active_) screens_->setNotesVisible(visible);  // never on the slide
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

void ClassroomMode::exportHandoutWithDialog() {
  if (!controller_->hasLesson()) return;
  QDialog dialog(window_);
  dialog.setWindowTitle(tr("PDF handout"));
  auto* per_page = new QComboBox(&dialog);
  per_page->addItems({tr("One step a page"), tr("Two steps a page")});
  auto* notes = new QCheckBox(tr("The speaker notes under each step"), &dialog);
  auto* keys = new QCheckBox(tr("The answers at the end (keys and worked solutions)"), &dialog);
  auto* letter = new QCheckBox(tr("Letter paper (instead of A4)"), &dialog);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  auto* form = new QFormLayout(&dialog);
  form->addRow(tr("Layout:"), per_page);
  form->addRow(notes);
  form->addRow(keys);
  form->addRow(letter);
  form->addRow(buttons);
  if (dialog.exec() != QDialog::Accepted) return;
  QString path = QFileDialog::getSaveFileName(window_, tr("Save the handout"), QString(), tr("PDF (*.pdf)"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".pdf");
  HandoutOptions options;
  options.steps_per_page = per_page->currentIndex() + 1;
  options.notes = notes->isChecked();
  options.keys = keys->isChecked();
  options.page_size = letter->isChecked() ? QPageSize::Letter : QPageSize::A4;
  QApplication::setOverrideCursor(Qt::WaitCursor);
  try {
    const HandoutSummary done = writeLessonHandout(controller_->lesson(), path, options);
    QApplication::restoreOverrideCursor();
    emit statusMessage(tr("Wrote the handout %1 (%2 pages)").arg(path).arg(done.pages));
  } catch (const Error& e) {
    QApplication::restoreOverrideCursor();
    emit warning(tr("Handout export failed"), QString::fromStdString(e.what()));
  }
}

}  // namespace rotlab::ui
