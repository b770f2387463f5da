#include "lesson/lesson_keys.hpp"

#include "lesson/blank_screen.hpp"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTextEdit>
#include <QWidget>

namespace rotlab::ui {

namespace {

bool isModifierOnly(int key) {
  return key == Qt::Key_Shift || key == Qt::Key_Control || key == Qt::Key_Alt || key == Qt::Key_Meta ||
         key == Qt::Key_AltGr || key == Qt::Key_unknown;
}

}  // namespace

LessonKeyFilter::LessonKeyFilter(QWidget* window, QWidget* focus_home, QObject* parent)
    : QObject(parent), window_(window), focus_home_(focus_home) {}

LessonKeyFilter::Action LessonKeyFilter::actionFor(int key, Qt::KeyboardModifiers modifiers) {
  const Qt::KeyboardModifiers other = modifiers & ~(Qt::KeypadModifier | Qt::ShiftModifier);
  if (other != Qt::NoModifier) return Action::None;
  const bool shift = (modifiers & Qt::ShiftModifier) != 0;
  switch (key) {
    case Qt::Key_Space: return shift ? Action::Previous : Action::Next;
    case Qt::Key_PageDown:
    case Qt::Key_Right:
    case Qt::Key_Down:
    case Qt::Key_MediaNext: return shift ? Action::None : Action::Next;
    case Qt::Key_PageUp:
    case Qt::Key_Left:
    case Qt::Key_Up:
    case Qt::Key_Backspace:
    case Qt::Key_MediaPrevious: return shift ? Action::None : Action::Previous;
    case Qt::Key_Home: return shift ? Action::None : Action::First;
    case Qt::Key_End: return shift ? Action::None : Action::Last;
    case Qt::Key_Escape: return Action::Leave;
    case Qt::Key_N: return shift ? Action::None : Action::ToggleNotes;
    case Qt::Key_B:
    case Qt::Key_Period: return shift ? Action::None : Action::BlackScreen;
    case Qt::Key_W:
    case Qt::Key_Comma: return shift ? Action::None : Action::WhiteScreen;
    default: return Action::None;
  }
}

bool LessonKeyFilter::isTextEntry(const QWidget* widget) {
  if (widget == nullptr) return false;
  if (const auto* line = qobject_cast<const QLineEdit*>(widget)) {
    // A spin box's own line edit is not a text field here: the spin box is a control.
    for (const QWidget* p = line->parentWidget(); p != nullptr; p = p->parentWidget())
      if (qobject_cast<const QAbstractSpinBox*>(p) != nullptr) return false;
    return !line->isReadOnly();
  }
  if (const auto* text = qobject_cast<const QTextEdit*>(widget)) return !text->isReadOnly();
  if (const auto* plain = qobject_cast<const QPlainTextEdit*>(widget)) return !plain->isReadOnly();
  return false;
}

bool LessonKeyFilter::concernsWindow(const QObject* receiver) const {
  const auto* w = qobject_cast<const QWidget*>(receiver);
  if (w == nullptr || QApplication::activeModalWidget() != nullptr) return false;
  // The main window or anything in it, floating docks included (their parent chain reaches it).
  for (; w != nullptr; w = w->parentWidget())
    if (w == window_) return true;
  return false;
}

LessonKeyFilter::Action LessonKeyFilter::actionIn(const QObject* receiver, const QKeyEvent* key) const {
  const Action action = actionFor(key->key(), key->modifiers());
  if (action == Action::None || !concernsWindow(receiver)) return Action::None;
  if (isTextEntry(qobject_cast<const QWidget*>(receiver))) {
    // Typing keys stay with the text field; the remote's page keys still move.
    const bool page = key->key() == Qt::Key_PageDown || key->key() == Qt::Key_PageUp;
    if (!page && key->key() != Qt::Key_Escape) return Action::None;
  }
  return action;
}

bool LessonKeyFilter::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() != QEvent::ShortcutOverride && event->type() != QEvent::KeyPress)
    return QObject::eventFilter(watched, event);
  const auto* key = static_cast<QKeyEvent*>(event);
  const Action action = actionIn(watched, key);
  const bool blank_key = action == Action::BlackScreen || action == Action::WhiteScreen;
  if (blank_ != nullptr && blank_->isBlanking() && !blank_key && concernsWindow(watched) && !isModifierOnly(key->key())) {
    // A blank screen: the key brings the lesson back and is not also a step or a shortcut
    // (B and W still switch black <-> white, or back with the same key).
    event->accept();
    if (event->type() == QEvent::KeyPress) blank_->dismiss();
    return true;
  }
  if (action == Action::None) return QObject::eventFilter(watched, event);
  if (event->type() == QEvent::ShortcutOverride) {
    // Claim the key, so no shortcut (Space = play in the explorer, Home = rewind) takes it;
    // the KeyPress that follows comes here too.
    event->accept();
    return true;
  }
  if (action == Action::Leave && isTextEntry(qobject_cast<const QWidget*>(watched))) {
    if (focus_home_ != nullptr) focus_home_->setFocus(Qt::OtherFocusReason);
    return true;
  }
  switch (action) {
    case Action::Next: emit next(); break;
    case Action::Previous: emit previous(); break;
    case Action::First: emit first(); break;
    case Action::Last: emit last(); break;
    case Action::Leave: emit leave(); break;
    case Action::ToggleNotes: emit toggleNotes(); break;
    case Action::BlackScreen: emit blackScreen(); break;
    case Action::WhiteScreen: emit whiteScreen(); break;
    case Action::None: break;
  }
  return true;
}

}  // namespace rotlab::ui
