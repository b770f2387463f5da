#pragma once
// The explorer's first-start layout, made for small screens (1280x800 laptops and up): the
// four panes 2 x 2 on the left with the aircraft top left; on the right two tab groups that
// each show their editor whole without a scroll bar: the rotation editors (Euler angles in
// front, axis-angle, quaternion, matrix, text input) above the tasks (the Exercise panel in
// front, keyframes, presets, other tools). The tests of this promise: tests/gui/layout_fit_test.cpp.

#include <QRect>
#include <QSize>

class QMainWindow;

namespace rotlab::ui {

class DockRegistry;

/// The window's size when nothing is remembered: 1400x900, smaller to fit `available_px`
/// (the screen's work area) with room for a window manager's frame and title bar.
QSize defaultWindowSize(const QRect& available_px);

/// Docks every pane and editor of `docks` into `window` in the default arrangement and
/// gives the panes most of the window.
void applyDefaultLayout(QMainWindow& window, const DockRegistry& docks);

}  // namespace rotlab::ui
