#include "lesson/blank_screen.hpp"

#include <QEvent>
#include <QMouseEvent>
#include <QPainter>

namespace rotlab::ui {

BlankScreen::BlankScreen(QWidget* window) : QWidget(window) {
  hide();
  setAttribute(Qt::WA_OpaquePaintEvent);
  setFocusPolicy(Qt::NoFocus);  // the keys stay where they were (LessonKeyFilter sees them)
  // The VTK panes are native child windows: only a native window can be stacked above them.
  setAttribute(Qt::WA_DontCreateNativeAncestors);
  setAttribute(Qt::WA_NativeWindow);
  window->installEventFilter(this);
}

void BlankScreen::toggle(const QColor& color) {
  if (isVisible() && color == color_) {
    hide();
    return;
  }
  color_ = color;
  setGeometry(parentWidget()->rect());
  raise();  // above the docks and the VTK panes
  show();
  update();
}

bool BlankScreen::eventFilter(QObject* watched, QEvent* event) {
  if (watched == parentWidget() && event->type() == QEvent::Resize) setGeometry(parentWidget()->rect());
  return QWidget::eventFilter(watched, event);
}

void BlankScreen::mousePressEvent(QMouseEvent* event) {
  event->accept();
  hide();
}

void BlankScreen::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  emit blankingChanged(true);
}

void BlankScreen::hideEvent(QHideEvent* event) {
  QWidget::hideEvent(event);
  emit blankingChanged(false);
}

void BlankScreen::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), color_);
}

}  // namespace rotlab::ui
