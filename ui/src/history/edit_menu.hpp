#pragma once
// The window's Edit menu: Undo and Redo of the model's history, each naming its step
// ("Undo Add keyframe"). Ctrl+Z undoes, Ctrl+Shift+Z (and the platform's Redo key) redoes,
// wherever the focus is in the window except in a text line, whose own text undo wins.

class QMainWindow;
class QMenu;
class QUndoStack;
class QWidget;

namespace rotlab::ui {

/// Appends the Edit menu to `window`'s menu bar. The actions also belong to the window, so
/// their shortcuts work while the menu bar is hidden (full screen, a lesson).
QMenu* addEditMenu(QMainWindow* window, QUndoStack* stack);

/// Lets Ctrl+Z / Ctrl+Shift+Z in a spin box reach the model's history instead of the box's
/// text undo (a number field has no text history worth keeping).
void passUndoKeysToWindow(QWidget* number_field);

}  // namespace rotlab::ui
