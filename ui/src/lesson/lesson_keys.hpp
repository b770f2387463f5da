#pragma once
// LessonKeyFilter ("Presenting"): the keys a presenter remote sends move through the
// lesson wherever the keyboard focus is. Installed on the application while a lesson runs, it
// sees every key before any widget or shortcut: PageDown, Right, Down, Space -> next step;
// PageUp, Left, Up, Backspace, Shift+Space -> previous; Home, End -> first, last; Escape ->
// leave the lesson; N -> speaker notes; B or . -> black screen, W or , -> white screen (as in
// a slideshow; while the screen is blank any other key only brings the lesson back). A focused slider or spin box does not swallow them
// (that is the point: the lecturer just dragged one). Only a text field being typed into
// (a line edit outside a spin box, an editable text box) keeps the typing keys; PageUp and
// PageDown still move, and Escape there first hands the focus back to the lesson.
// Keys aimed at other windows (dialogs, message boxes) are left alone.

#include <QObject>

class QKeyEvent;
class QWidget;

namespace rotlab::ui {

class BlankScreen;

class LessonKeyFilter : public QObject {
  Q_OBJECT

 public:
  enum class Action { None, Next, Previous, First, Last, Leave, ToggleNotes, BlackScreen, WhiteScreen };

  /// `window`: keys to it (and to its floating docks) are lesson keys. `focus_home`: takes
  /// the focus when Escape is pressed in a text field.
  LessonKeyFilter(QWidget* window, QWidget* focus_home, QObject* parent = nullptr);

  /// What a key means in a lesson (modifiers other than Shift and keypad: nothing).
  static Action actionFor(int key, Qt::KeyboardModifiers modifiers);
  /// A widget that takes typed text (so Space, arrows, Backspace, Home/End, N belong to it).
  static bool isTextEntry(const QWidget* widget);
  /// While `blank` is blanking, any key to the window dismisses it and does nothing else.
  void setBlankScreen(BlankScreen* blank) { blank_ = blank; }

  bool eventFilter(QObject* watched, QEvent* event) override;

 signals:
  void next();
  void previous();
  void first();
  void last();
  void leave();
  void toggleNotes();
  void blackScreen();
  void whiteScreen();

 private:
  bool concernsWindow(const QObject* receiver) const;
  Action actionIn(const QObject* receiver, const QKeyEvent* key) const;

  QWidget* window_;
  QWidget* focus_home_;
  BlankScreen* blank_ = nullptr;
};

}  // namespace rotlab::ui
