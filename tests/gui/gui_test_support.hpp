#pragma once
// Helpers for the GUI tests: waiting for panes to draw, VTK display coordinates to widget
// points, and pixel statistics.

#include "image_compare.hpp"
#include <rotlab/ui/main_window.hpp>
#include <rotlab/ui/pane_widget.hpp>
#include "vtk_opengl_widget.hpp"

#include <QColor>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QPointF>
#include <QSize>
#include <QThread>

#include <glm/vec2.hpp>

#include <array>
#include <cmath>
#include <memory>
#include <set>

namespace rotlab::ui::test {

/// Processes events until `done()` or the timeout; returns done().
template <typename Done>
bool waitUntil(Done done, int timeout_ms = 10000) {
  QElapsedTimer clock;
  clock.start();
  while (!done() && clock.elapsed() < timeout_ms) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    QThread::msleep(5);
  }
  return done();
}

/// Lets every pending repaint happen (at least one more frame of `view`).
inline bool waitForFrame(VtkOpenGLWidget* view, int timeout_ms = 10000) {
  const long long before = view->framesRendered();
  view->requestFrame();
  return waitUntil([&] { return view->framesRendered() > before; }, timeout_ms);
}

/// A main window on `model`, resized to `size_px` and shown (then waitForEveryPane).
inline std::unique_ptr<MainWindow> showWindow(RotationModel* model, QSize size_px) {
  auto window = std::make_unique<MainWindow>(model);
  window->resize(size_px);
  window->show();
  return window;
}

/// Waits until every pane of `window` has drawn its first frame.
inline bool waitForEveryPane(const MainWindow& window, int timeout_ms = 10000) {
  return waitUntil(
      [&] {
        for (PaneWidget* p : window.panes())
          if (p->view()->framesRendered() == 0) return false;
        return true;
      },
      timeout_ms);
}

/// Waits until no pane of `window` has a frame pending (a posted request, or the still frame
/// due after motion) and none has drawn for `settle_ms`.
inline bool waitUntilQuiet(const MainWindow& window, int settle_ms = 300, int timeout_ms = 30000) {
  long long seen = -1;
  QElapsedTimer since_change;
  return waitUntil(
      [&] {
        long long drawn = 0;
        bool pending = false;
        for (PaneWidget* p : window.panes()) {
          drawn += p->view()->framesRendered();
          pending = pending || p->view()->framePending();
        }
        if (pending || drawn != seen) {
          seen = drawn;
          since_change.start();
          return false;
        }
        return since_change.elapsed() >= settle_ms;
      },
      timeout_ms);
}

/// VTK's display coordinates (device pixels from the bottom left) to the widget's logical
/// point, and back.
inline QPointF widgetPointOf(const VtkOpenGLWidget* view, const glm::dvec2& display) {
  const double ratio = view->devicePixelRatioF();
  return {display.x / ratio, view->height() - (display.y + 1.0) / ratio};
}
inline glm::dvec2 displayPointOf(const VtkOpenGLWidget* view, const QPointF& widget) {
  const double ratio = view->devicePixelRatioF();
  return {widget.x() * ratio, (view->height() - widget.y()) * ratio - 1.0};
}

/// Pixels whose hue is within `hue_tolerance_deg` of `rgb`'s hue with saturation and value
/// at least `min_saturation`, `min_value` (lit surfaces vary in brightness, not in hue): the
/// count `rotlab-gui --render --expect-color` checks.
inline long long countHue(const QImage& image, const std::array<double, 3>& rgb, double hue_tolerance_deg = 10.0,
                          double min_saturation = 0.5, double min_value = 0.25) {
  const QColor target = QColor::fromRgbF(static_cast<float>(rgb[0]), static_cast<float>(rgb[1]), static_cast<float>(rgb[2]));
  return countPixelsNearHue(image, target, hue_tolerance_deg, min_saturation, min_value);
}

/// Distinct colours after quantizing each channel to 4 bits: a flat or gradient background
/// gives a few dozen at most; a scene with shaded geometry, lines and text gives hundreds.
inline std::size_t distinctColours(const QImage& image) {
  std::set<unsigned> colours;
  const QImage img = image.convertToFormat(QImage::Format_RGB32);
  for (int y = 0; y < img.height(); ++y) {
    const auto* line = reinterpret_cast<const QRgb*>(img.constScanLine(y));
    for (int x = 0; x < img.width(); ++x)
      colours.insert((static_cast<unsigned>(qRed(line[x])) >> 4) << 8 | (static_cast<unsigned>(qGreen(line[x])) >> 4) << 4 |
                     (static_cast<unsigned>(qBlue(line[x])) >> 4));
  }
  return colours.size();
}

/// Fraction of pixels whose largest channel difference exceeds `tolerance`.
inline double changedFraction(const QImage& a, const QImage& b, int tolerance = 40) {
  if (a.size() != b.size() || a.isNull()) return 1.0;
  const QImage x = a.convertToFormat(QImage::Format_RGB32);
  const QImage y = b.convertToFormat(QImage::Format_RGB32);
  long long changed = 0;
  for (int r = 0; r < x.height(); ++r) {
    const auto* lx = reinterpret_cast<const QRgb*>(x.constScanLine(r));
    const auto* ly = reinterpret_cast<const QRgb*>(y.constScanLine(r));
    for (int c = 0; c < x.width(); ++c) {
      const int d = std::max({std::abs(qRed(lx[c]) - qRed(ly[c])), std::abs(qGreen(lx[c]) - qGreen(ly[c])),
                              std::abs(qBlue(lx[c]) - qBlue(ly[c]))});
      if (d > tolerance) ++changed;
    }
  }
  return static_cast<double>(changed) / (static_cast<double>(x.width()) * x.height());
}

}  // namespace rotlab::ui::test
