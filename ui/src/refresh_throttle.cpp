#include "refresh_throttle.hpp"

#include <rotlab/ui/rotation_model.hpp>

#include <QGuiApplication>

#include <memory>
#include <utility>

namespace rotlab::ui {

RefreshThrottle::RefreshThrottle(std::function<void()> refresh, std::function<bool()> in_motion, QObject* parent,
                                 int interval_ms)
    : QObject(parent), refresh_(std::move(refresh)), in_motion_(std::move(in_motion)), interval_ms_(interval_ms) {
  trailing_.setSingleShot(true);
  connect(&trailing_, &QTimer::timeout, this, &RefreshThrottle::run);
}

void RefreshThrottle::request() {
  if (in_motion_()) {
    if (trailing_.isActive()) return;  // the pending refresh will show this change too
    const qint64 since_ms = since_run_.isValid() ? since_run_.elapsed() : interval_ms_;
    if (since_ms < interval_ms_) {
      trailing_.start(static_cast<int>(interval_ms_ - since_ms));
      return;
    }
  }
  run();
}

void RefreshThrottle::run() {
  trailing_.stop();
  since_run_.start();
  refresh_();
}

namespace {

// Which forms' numbers the model hides now, one bit per RotationForm.
unsigned hiddenForms(const RotationModel& model) {
  unsigned bits = 0;
  for (RotationForm form : {RotationForm::AxisAngle, RotationForm::Quaternion, RotationForm::Euler,
                            RotationForm::Matrix, RotationForm::RotationVector, RotationForm::Identity})
    if (model.hidesNumbers(form)) bits |= 1u << static_cast<unsigned>(form);
  return bits;
}

}  // namespace

RefreshThrottle* throttledRefresh(const RotationModel* model, QObject* owner, std::function<void()> refresh) {
  // A change of what is hidden never waits: numbers that a posed exercise hides must not stay
  // on screen for the rest of an interval (a lesson step sets the rotation, then hides it).
  auto shown_hidden = std::make_shared<unsigned>(hiddenForms(*model));
  auto in_motion = [model, shown_hidden] {
    if (hiddenForms(*model) != *shown_hidden) return false;
    return model->isPlaying() || model->isPlayingStages() || QGuiApplication::mouseButtons() != Qt::NoButton;
  };
  auto run = [model, shown_hidden, refresh = std::move(refresh)] {
    *shown_hidden = hiddenForms(*model);
    refresh();
  };
  return new RefreshThrottle(std::move(run), std::move(in_motion), owner);
}

}  // namespace rotlab::ui
