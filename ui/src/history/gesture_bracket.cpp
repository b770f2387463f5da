#include "history/gesture_bracket.hpp"

#include <rotlab/ui/rotation_model.hpp>

#include <QEvent>
#include <QWidget>

#include <utility>

namespace rotlab::ui {

GestureBracket* GestureBracket::install(QWidget* widget, RotationModel* model, const QString& label) {
  auto* bracket = new GestureBracket(widget, model, label);
  widget->installEventFilter(bracket);
  return bracket;
}

GestureBracket::GestureBracket(QWidget* widget, RotationModel* model, QString label)
    : QObject(widget), model_(model), label_(std::move(label)) {}

GestureBracket::~GestureBracket() { close(); }

void GestureBracket::open() {
  if (open_ || !model_) return;
  open_ = true;
  model_->beginGesture(label_);
}

void GestureBracket::close() {
  if (!open_) return;
  open_ = false;
  if (model_) model_->endGesture();
}

bool GestureBracket::eventFilter(QObject* watched, QEvent* event) {
  switch (event->type()) {
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonDblClick: open(); break;
    // The release moves nothing (sliders track, spin boxes step on the press); a widget that
    // loses the mouse without a release (hidden, focus taken) ends the gesture as well.
    case QEvent::MouseButtonRelease:
    case QEvent::Hide:
    case QEvent::FocusOut: close(); break;
    default: break;
  }
  return QObject::eventFilter(watched, event);
}

}  // namespace rotlab::ui
