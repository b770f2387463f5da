#include "lesson/blank_screen.hpp"

#include "vtk_opengl_widget.hpp"

#include <QEvent>
#include <QMouseEvent>
#include <QPainter>

namespace rotlab::ui {

BlankScreen::BlankScreen(QWidget* window) : QWidget(window) {
  hide();
  setAttribute(Qt::WA_OpaquePaintEvent);
  setFocusPolicy(Qt::NoFocus);  // the keys stay where they were (LessonKeyFilter sees them)
  window->installEventFilter(this);
}

void BlankScreen::toggle(const QColor& color) {
  if (isVisible() && color == color_) {
    hide();
    return;
  }
  color_ = color;
  setGeometry(parentWidget()->rect());
  raise();  // above the docks and the panes' widgets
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

// The VTK panes draw into native child windows, which no widget can paint over: while the
// screen is blank they are covered (hidden).
void BlankScreen::coverPanes(bool covered) {
  for (VtkOpenGLWidget* view : parentWidget()->findChildren<VtkOpenGLWidget*>()) view->setCovered(covered);
}

void BlankScreen::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  coverPanes(true);
  emit blankingChanged(true);
}

void BlankScreen::hideEvent(QHideEvent* event) {
  QWidget::hideEvent(event);
  coverPanes(false);
  emit blankingChanged(false);
}

void BlankScreen::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), color_);
}

}  // namespace rotlab::ui
