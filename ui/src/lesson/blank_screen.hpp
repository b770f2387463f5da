#pragma once
// BlankScreen (classroom mode): the whole window black (B or .) or white (W or ,), as a
// slideshow blanks the projector while the lecturer talks or writes on the board. It covers
// its parent window, follows its size, and any key or click brings the lesson back (the key
// is not also a step: LessonKeyFilter swallows it); B and W switch the color, the same one
// again brings the lesson back.

#include <QColor>
#include <QWidget>

namespace rotlab::ui {

class BlankScreen : public QWidget {
  Q_OBJECT

 public:
  explicit BlankScreen(QWidget* window);

  /// Covers the window in `color` (black or white); again with the same color: back.
  void toggle(const QColor& color);
  void dismiss() { hide(); }
  bool isBlanking() const { return isVisible(); }
  QColor color() const { return color_; }

 signals:
  /// Shown (true) or gone (false), by a key, a click or toggle().
  void blankingChanged(bool blanking);

 protected:
  void showEvent(QShowEvent* event) override;
  void hideEvent(QHideEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;  // the window's resize
  void mousePressEvent(QMouseEvent* event) override;
  void paintEvent(QPaintEvent* event) override;

 private:
  void coverPanes(bool covered);
  QColor color_ = Qt::black;
};

}  // namespace rotlab::ui
