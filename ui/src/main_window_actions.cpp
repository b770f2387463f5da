// MainWindow's actions, the ones the menus and the toolbar share (in their own file: the window
// assembles, main_window.cpp stays short).
#include <rotlab/ui/main_window.hpp>

#include <rotlab/ui/pane_widget.hpp>
#include <rotlab/ui/rotation_model.hpp>

#include <QAction>
#include <QStyle>

namespace rotlab::ui {

void MainWindow::createActions() {
  // The actions the menus and the toolbar share.
  play_action_ = new QAction(style()->standardIcon(QStyle::SP_MediaPlay), tr("&Play / pause"), this);
  play_action_->setShortcut(QKeySequence(Qt::Key_Space));
  play_action_->setShortcutContext(Qt::ApplicationShortcut);
  play_action_->setStatusTip(tr("Play or pause the keyframe animation (Space)"));
  connect(play_action_, &QAction::triggered, model_, &RotationModel::togglePlay);
  rewind_action_ = new QAction(style()->standardIcon(QStyle::SP_MediaSkipBackward), tr("&Rewind"), this);
  rewind_action_->setShortcut(QKeySequence(Qt::Key_Home));
  connect(rewind_action_, &QAction::triggered, model_, [this] { model_->setPlayheadU(0.0); });
  add_key_action_ = new QAction(style()->standardIcon(QStyle::SP_FileDialogNewFolder), tr("&Add keyframe"), this);
  add_key_action_->setShortcut(QKeySequence(tr("Ctrl+K")));
  add_key_action_->setStatusTip(tr("Append the current rotation as a keyframe (Ctrl+K)"));
  connect(add_key_action_, &QAction::triggered, model_, &RotationModel::addKeyframe);
  loop_action_ = new QAction(tr("&Loop"), this);
  loop_action_->setCheckable(true);
  loop_action_->setChecked(model_->looping());
  connect(loop_action_, &QAction::toggled, model_, &RotationModel::setLooping);
  ghost_action_ = new QAction(tr("Show start &ghost"), this);
  ghost_action_->setCheckable(true);
  ghost_action_->setChecked(model_->showStartGhost());
  ghost_action_->setStatusTip(tr("A translucent aircraft in the start orientation (first keyframe or identity)"));
  connect(ghost_action_, &QAction::toggled, model_, &RotationModel::setShowStartGhost);
  export_action_ = new QAction(style()->standardIcon(QStyle::SP_DialogSaveButton), tr("&Export\u2026"), this);
  export_action_->setShortcut(QKeySequence(tr("Ctrl+E")));
  export_action_->setStatusTip(tr("Export a pane or the window as PNG/SVG/PDF, or the animation as frames/video"));
  connect(export_action_, &QAction::triggered, this, &MainWindow::showExportDialog);
  reset_views_action_ = new QAction(style()->standardIcon(QStyle::SP_BrowserReload), tr("&Reset views"), this);
  reset_views_action_->setStatusTip(tr("Every pane back to its default camera"));
  connect(reset_views_action_, &QAction::triggered, this, [this] { for (PaneWidget* p : panes_) p->resetCamera(); });
  full_screen_action_ = new QAction(tr("&Full screen"), this);
  full_screen_action_->setShortcut(QKeySequence(Qt::Key_F11));
  full_screen_action_->setCheckable(true);
  full_screen_action_->setStatusTip(tr("Full screen for the lecture hall (F11)"));
  connect(full_screen_action_, &QAction::toggled, this, [this](bool on) { on ? showFullScreen() : showNormal(); });
}

}  // namespace rotlab::ui
