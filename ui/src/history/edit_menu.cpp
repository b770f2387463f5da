#include "history/edit_menu.hpp"

#include <QAction>
#include <QKeyEvent>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QUndoStack>

namespace rotlab::ui {

namespace {

QList<QKeySequence> redoKeys() {
  QList<QKeySequence> keys = QKeySequence::keyBindings(QKeySequence::Redo);
  const QKeySequence ctrl_shift_z(Qt::CTRL | Qt::SHIFT | Qt::Key_Z);
  if (!keys.contains(ctrl_shift_z)) keys.append(ctrl_shift_z);
  return keys;
}

bool isUndoOrRedo(const QKeyEvent* event) {
  if (event->matches(QKeySequence::Undo) || event->matches(QKeySequence::Redo)) return true;
  const QKeySequence pressed(event->keyCombination());
  return redoKeys().contains(pressed);
}

// Declines a number field's claim on the undo keys (ShortcutOverride), so the window's
// shortcut fires; every other key is the field's.
class UndoKeysToWindow : public QObject {
 public:
  explicit UndoKeysToWindow(QObject* parent) : QObject(parent) {}

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() == QEvent::ShortcutOverride && isUndoOrRedo(static_cast<QKeyEvent*>(event))) {
      event->ignore();
      return true;
    }
    return QObject::eventFilter(watched, event);
  }
};

}  // namespace

QMenu* addEditMenu(QMainWindow* window, QUndoStack* stack) {
  QMenu* edit = window->menuBar()->addMenu(QMainWindow::tr("&Edit"));
  QAction* undo = stack->createUndoAction(window, QMainWindow::tr("&Undo"));
  undo->setObjectName(QStringLiteral("undoAction"));
  undo->setShortcuts(QKeySequence::Undo);
  undo->setStatusTip(QMainWindow::tr("Undo the last change of the rotation, the sequence or the keyframes (Ctrl+Z)"));
  QAction* redo = stack->createRedoAction(window, QMainWindow::tr("&Redo"));
  redo->setObjectName(QStringLiteral("redoAction"));
  redo->setShortcuts(redoKeys());
  redo->setStatusTip(QMainWindow::tr("Redo what was undone (Ctrl+Shift+Z)"));
  edit->addAction(undo);
  edit->addAction(redo);
  window->addAction(undo);
  window->addAction(redo);
  return edit;
}

void passUndoKeysToWindow(QWidget* number_field) { number_field->installEventFilter(new UndoKeysToWindow(number_field)); }

}  // namespace rotlab::ui
