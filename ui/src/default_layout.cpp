#include "default_layout.hpp"

#include <rotlab/ui/dock_registry.hpp>

#include <QDockWidget>
#include <QMainWindow>
#include <QScrollArea>
#include <QTabBar>

#include <algorithm>
#include <utility>
#include <vector>

namespace rotlab::ui {

namespace {

constexpr QSize kPreferredWindowSize{1400, 900};
// A window manager's frame: borders left and right, title bar and border above and below.
constexpr int kFrameWidthPx = 8;
constexpr int kFrameHeightPx = 40;
// The editor column's share of the window's width when that is more than the editors need.
constexpr double kEditorColumnFraction = 0.3;

/// The editor a dock holds (inside its scroll area).
const QWidget* editorOf(const QDockWidget* dock) {
  const auto* area = qobject_cast<const QScrollArea*>(dock->widget());
  return area != nullptr && area->widget() != nullptr ? area->widget() : dock->widget();
}

/// The width a tab bar needs to show the titles of `group` unabridged.
int tabBarWidthPx(const QMainWindow& window, const std::vector<QDockWidget*>& group) {
  QTabBar probe;  // the style and font of the dock tab bars QMainWindow makes
  probe.setFont(window.font());
  probe.setElideMode(Qt::ElideNone);
  for (const QDockWidget* dock : group) probe.addTab(dock->windowTitle());
  return probe.sizeHint().width();
}

/// The height `dock`'s editor needs at `width_px` to show every line (wrapped labels included).
int editorHeightPx(const QDockWidget* dock, int width_px) {
  const QWidget* editor = editorOf(dock);
  const int height_px = editor->hasHeightForWidth() ? editor->heightForWidth(width_px) : editor->sizeHint().height();
  return std::max(height_px, editor->minimumSizeHint().height());
}

}  // namespace

QSize defaultWindowSize(const QRect& available_px) {
  if (available_px.isEmpty()) return kPreferredWindowSize;
  return {std::min(kPreferredWindowSize.width(), available_px.width() - kFrameWidthPx),
          std::min(kPreferredWindowSize.height(), available_px.height() - kFrameHeightPx)};
}

void applyDefaultLayout(QMainWindow& window, const DockRegistry& docks) {
  // The panes 2 x 2, the aircraft top left (a drag from its middle turns the aircraft).
  QDockWidget* aircraft = docks.pane(Pane::Aircraft);
  QDockWidget* gimbal = docks.pane(Pane::Gimbal);
  QDockWidget* axis = docks.pane(Pane::Axis);
  window.addDockWidget(Qt::LeftDockWidgetArea, aircraft);
  window.splitDockWidget(aircraft, gimbal, Qt::Horizontal);
  window.splitDockWidget(aircraft, axis, Qt::Vertical);
  window.splitDockWidget(gimbal, docks.pane(Pane::Sphere), Qt::Vertical);

  // Right: two tab groups, each tall enough for its tallest editor, so a raised tab shows
  // its editor whole (three stacked groups leave each too little height at 800 px).
  QDockWidget* euler = docks.editor(Editor::Euler);
  QDockWidget* exercise = docks.editor(Editor::Exercise);
  window.addDockWidget(Qt::RightDockWidgetArea, euler);
  window.splitDockWidget(euler, exercise, Qt::Vertical);
  std::vector<QDockWidget*> rotation_group;
  for (Editor editor : {Editor::Euler, Editor::AxisAngle, Editor::Quaternion, Editor::Matrix, Editor::Text})
    rotation_group.push_back(docks.editor(editor));
  const std::vector<QDockWidget*> task_group = {exercise, docks.editor(Editor::Keyframes), docks.presets(),
                                                docks.editor(Editor::Conventions)};
  for (const std::vector<QDockWidget*>* group : {&std::as_const(rotation_group), &task_group})
    for (std::size_t i = 1; i < group->size(); ++i) window.tabifyDockWidget((*group)[i - 1], (*group)[i]);
  // In front: the Euler angles (they go with the gimbal pane) and the Exercise panel, which a
  // student should find at once; the keyframes are one tab away (Animation > Demo fills them).
  euler->raise();
  exercise->raise();

  // No editor ever needs a scroll bar to show its controls in the default column: the
  // column is at least as wide as the widest editor's narrowest layout and both tab bars'
  // titles, and the rotation editors' group at least as high as its tallest editor (the
  // Euler angles with their gimbal-lock note). The tasks below take the rest of the height.
  int editor_width_px = std::max(tabBarWidthPx(window, rotation_group), tabBarWidthPx(window, task_group));
  for (const QDockWidget* dock : docks.editorDocks())
    editor_width_px = std::max(editor_width_px, editorOf(dock)->minimumSizeHint().width());
  for (QDockWidget* dock : docks.editorDocks()) dock->widget()->setMinimumWidth(editor_width_px);
  int rotation_height_px = 0;
  for (const QDockWidget* dock : rotation_group)
    rotation_height_px = std::max(rotation_height_px, editorHeightPx(dock, editor_width_px));
  for (QDockWidget* dock : rotation_group) dock->widget()->setMinimumHeight(rotation_height_px);

  // The panes share the rest of the width and all the height.
  const int width_px = window.width();
  const int column_px = std::max(editor_width_px, static_cast<int>(kEditorColumnFraction * width_px));
  const int pane_px = std::max(1, (width_px - column_px) / 2);
  window.resizeDocks({aircraft, gimbal, euler}, {pane_px, pane_px, column_px}, Qt::Horizontal);
  const int height_px = window.height();
  window.resizeDocks({aircraft, axis}, {height_px / 2, height_px / 2}, Qt::Vertical);
  window.resizeDocks({euler, exercise}, {rotation_height_px, std::max(1, height_px - rotation_height_px)},
                     Qt::Vertical);
}

}  // namespace rotlab::ui
