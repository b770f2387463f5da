#pragma once
// RefreshThrottle: redraws a widget's numbers at most about ten times a second while the
// rotation is in motion (an animation or stage playback, or a mouse button held: a drag in a
// pane or on a slider). Outside motion every request refreshes at once, so a single edit, a
// preset or a test sees the new value immediately; in motion the first request refreshes at
// once and later ones within the interval are coalesced into one refresh at its end, so the
// value shown when the motion stops is always the exact last one.
//
//   connect(model_, &RotationModel::changed, throttledRefresh(model_, this, [this] { refresh(); }),
//           &RefreshThrottle::request);

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <functional>

namespace rotlab::ui {

class RotationModel;

class RefreshThrottle : public QObject {
  Q_OBJECT

 public:
  /// ~10 Hz: numbers that change faster cannot be read anyway.
  static constexpr int kIntervalMs = 100;

  /// `refresh` runs in `parent`'s thread; `in_motion` says whether requests are coalesced.
  RefreshThrottle(std::function<void()> refresh, std::function<bool()> in_motion, QObject* parent,
                  int interval_ms = kIntervalMs);

  /// Refreshes now, or once at the end of the current interval while in motion.
  void request();

 private:
  void run();

  std::function<void()> refresh_;
  std::function<bool()> in_motion_;
  int interval_ms_;
  QElapsedTimer since_run_;
  QTimer trailing_;
};

/// A throttle owned by `owner` whose motion is the model's playback or a held mouse button; a
/// change of which numbers the model hides refreshes at once, in motion too.
RefreshThrottle* throttledRefresh(const RotationModel* model, QObject* owner, std::function<void()> refresh);

}  // namespace rotlab::ui
