#include "refresh_throttle.hpp"

#include <rotlab/ui/rotation_model.hpp>

#include <QGuiApplication>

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

RefreshThrottle* throttledRefresh(const RotationModel* model, QObject* owner, std::function<void()> refresh) {
  auto in_motion = [model] {
    return model->isPlaying() || model->isPlayingStages() || QGuiApplication::mouseButtons() != Qt::NoButton;
  };
  return new RefreshThrottle(std::move(refresh), std::move(in_motion), owner);
}

}  // namespace rotlab::ui
