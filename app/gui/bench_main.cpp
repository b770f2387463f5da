// rotlab-gui-bench: how smooth the explorer is on this machine (for example under Xvfb with
// Mesa's software renderer). Measures the time from program start to the first frame of every
// pane, then the frames per second of each pane alone and of the whole window while the demo
// animation plays (all interpolation methods traced on the sphere), then, during a drag in each
// pane (synthetic mouse events: a press on what the pane lets you grab, moves round a circle),
// the frames per second of the dragged pane and of each other pane following it. Not a test:
// it prints figures and always exits 0 unless the window cannot be shown.
//
//   xvfb-run -a -s "-screen 0 1920x1200x24" rotlab-gui-bench [--seconds S] [--size WxH] [--only PART]
//
// --only panes|window|drag runs one of the three measurements, --only drag:PANE (aircraft,
// gimbal, axis, sphere) the drag in one pane (for profiling one scenario).

#include "keyframe_panel.hpp"
#include <rotlab/ui/main_window.hpp>
#include <rotlab/ui/pane_widget.hpp>
#include <rotlab/ui/rotation_model.hpp>
#include "vtk_opengl_widget.hpp"

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QLineF>
#include <QTest>
#include <QUndoStack>
#include <QThread>
#include <QTimer>
#include <QWindow>

#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace {

using namespace rotlab;
using namespace rotlab::ui;

constexpr double kAnimationStepS = 1.0 / 60.0;  // the model advances as at 60 Hz per frame
constexpr int kMouseReportHz = 250;  // a drag's moves: a common mouse's report rate

// CPU time of the whole process (every thread, so also Mesa's rasterizer threads), in s.
double processCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return s(usage.ru_utime) + s(usage.ru_stime);
}

struct Figures {
  long long frames = 0;
  double seconds = 0.0;
  double cpu_seconds = 0.0;
  double fps() const { return seconds > 0.0 ? static_cast<double>(frames) / seconds : 0.0; }
  // Less sensitive than fps to other programs sharing the cores.
  double cpuMsPerFrame() const { return frames > 0 ? 1e3 * cpu_seconds / static_cast<double>(frames) : 0.0; }
};

// Counts the frames of `counted`, the wall time and the process's CPU time from its making
// until figures().
class Tally {
 public:
  explicit Tally(const VtkOpenGLWidget* counted)
      : counted_(counted), frames_before_(counted->framesRendered()), cpu_before_(processCpuSeconds()) {
    clock_.start();
  }
  double elapsedSeconds() const { return static_cast<double>(clock_.nsecsElapsed()) * 1e-9; }
  Figures figures() const {
    return {counted_->framesRendered() - frames_before_, elapsedSeconds(), processCpuSeconds() - cpu_before_};
  }

 private:
  const VtkOpenGLWidget* counted_;
  long long frames_before_;
  double cpu_before_;
  QElapsedTimer clock_;
};

// Repaints `target` synchronously after each animation step for `duration_s`.
template <typename Repaint>
Figures measure(RotationModel& model, double duration_s, VtkOpenGLWidget* counted, Repaint repaint) {
  const Tally tally(counted);
  while (tally.elapsedSeconds() < duration_s) {
    model.advanceSeconds(kAnimationStepS);
    repaint();
    QCoreApplication::processEvents();
  }
  return tally.figures();
}

// Plays the animation as the Play button does for `duration_s`: the model's own clock steps it
// (about 60 Hz), its editors refresh as in playback (about 10 Hz), and each pane draws when its
// picture changed, as often as the event loop gets to it.
Figures measurePlaying(RotationModel& model, double duration_s, VtkOpenGLWidget* counted) {
  const Tally tally(counted);
  QEventLoop loop;
  QTimer::singleShot(static_cast<int>(std::lround(duration_s * 1e3)), Qt::PreciseTimer, &loop, &QEventLoop::quit);
  model.play();
  loop.exec();
  model.pause();
  return tally.figures();
}

void waitForFirstFrame(VtkOpenGLWidget* view) {
  const long long before = view->framesRendered();
  view->requestFrame();
  QElapsedTimer wait;
  wait.start();
  while (view->framesRendered() == before && wait.elapsed() < 30000) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    QThread::msleep(1);
  }
}

// A mouse event at `at` (in `view`'s coordinates) handed to Qt as the window system hands one
// over: to the nearest native window, through QGuiApplication's handling of window-system
// events (QTest's window-level events, delivered at once), so Qt routes it to the widget under
// it and knows which buttons are held, as in a real drag. Qt drops moves to the pixel the
// pointer is already on, and moves the pointer to a release's position before the release.
void sendMouse(QWidget* view, QEvent::Type type, QPointF at, Qt::MouseButton button) {
  QWidget* native = view;
  while (native->windowHandle() == nullptr) native = native->parentWidget();
  QWindow* top = native->windowHandle();
  const QPoint in_top = view->mapTo(native, at.toPoint());
  switch (type) {
    case QEvent::MouseButtonPress: QTest::mousePress(top, button, Qt::NoModifier, in_top); break;
    case QEvent::MouseButtonRelease: QTest::mouseRelease(top, button, Qt::NoModifier, in_top); break;
    default: QTest::mouseMove(top, in_top); break;
  }
}

// The point nearest the view's centre, on a grid, where a press would grab something: the pane
// shows the open hand there when the pointer hovers (nullopt: nothing to grab).
std::optional<QPointF> grabPoint(VtkOpenGLWidget* view) {
  constexpr int kStepPx = 8;
  const QPointF centre(0.5 * view->width(), 0.5 * view->height());
  std::vector<QPointF> grid;
  for (int y = kStepPx / 2; y < view->height(); y += kStepPx)
    for (int x = kStepPx / 2; x < view->width(); x += kStepPx) grid.emplace_back(x, y);
  std::stable_sort(grid.begin(), grid.end(), [&centre](const QPointF& a, const QPointF& b) {
    return QLineF(a, centre).length() < QLineF(b, centre).length();
  });
  for (const QPointF& at : grid) {
    sendMouse(view, QEvent::MouseMove, at, Qt::NoButton);
    if (view->cursor().shape() == Qt::OpenHandCursor) return at;
  }
  return std::nullopt;
}

// A left drag in `dragged`'s view for `duration_s`: a press where the pane grabs (nearest its
// centre), then moves round a circle (a turn every two seconds) at a mouse's report rate, then
// the release. Prints the frames per second of every pane meanwhile (each pane repaints when the
// model changes).
void measureDrag(const std::vector<PaneWidget*>& panes, PaneWidget* dragged, RotationModel& model, double duration_s) {
  VtkOpenGLWidget* view = dragged->view();
  const std::optional<QPointF> grab = grabPoint(view);
  if (!grab) {
    std::printf("drag in the %s pane: WARNING: nothing to grab in the pane\n", keyword(dragged->kind()).c_str());
    return;
  }
  const QPointF centre = *grab;
  const double radius = 0.15 * std::min(view->width(), view->height());
  const int steps_before = model.undoStack()->index();
  std::map<PaneWidget*, Tally> tallies;
  for (PaneWidget* p : panes) tallies.emplace(p, Tally(p->view()));
  sendMouse(view, QEvent::MouseMove, centre, Qt::NoButton);
  sendMouse(view, QEvent::MouseButtonPress, centre, Qt::LeftButton);
  // A move every 1/kMouseReportHz s, or at the loop's next turn when a frame took longer (a
  // real mouse's moves would queue up meanwhile and Qt would merge them); between moves the
  // event loop draws and runs its timers as in use.
  const Tally& clock = tallies.at(dragged);
  long long moves = 0;
  QPointF at = centre;
  QEventLoop loop;
  QTimer mouse;
  mouse.setTimerType(Qt::PreciseTimer);
  mouse.setInterval(1000 / kMouseReportHz);
  QObject::connect(&mouse, &QTimer::timeout, &loop, [&] {
    const double elapsed_s = clock.elapsedSeconds();
    if (elapsed_s >= duration_s) {
      loop.quit();
      return;
    }
    const double a = kPi * elapsed_s;  // half a turn per second
    at = centre + QPointF(radius * (std::cos(a) - 1.0), radius * std::sin(a));
    sendMouse(view, QEvent::MouseMove, at, Qt::NoButton);
    ++moves;
  });
  mouse.start();
  loop.exec();
  std::map<PaneWidget*, Figures> figures;
  for (const auto& [p, tally] : tallies) figures[p] = tally.figures();
  sendMouse(view, QEvent::MouseButtonRelease, at, Qt::LeftButton);  // where the last move went
  QCoreApplication::processEvents();
  // A drag that edited the rotation or a keyframe is one step in the history.
  const bool edited = model.undoStack()->index() > steps_before;
  const std::string step = edited ? model.undoStack()->text(model.undoStack()->index() - 1).toStdString() : "";
  std::printf("drag in the %s pane (%lld mouse moves, %s%s)\n", keyword(dragged->kind()).c_str(), moves,
              edited ? "one undo step: " : "WARNING: the press did not grab, the camera moved instead", step.c_str());
  std::printf("%-10s %10s %8s %8s %12s\n", "pane", "size", "frames", "fps", "cpu ms/frame");
  for (PaneWidget* p : panes) {
    const Figures& f = figures[p];
    if (p == dragged) {  // the whole process's CPU, per frame of the dragged pane
      std::printf("%-10s %5dx%-4d %8lld %8.1f %12.1f   (dragged)\n", keyword(p->kind()).c_str(), p->view()->width(),
                  p->view()->height(), f.frames, f.fps(), f.cpuMsPerFrame());
    } else {
      std::printf("%-10s %5dx%-4d %8lld %8.1f %12s   (following)\n", keyword(p->kind()).c_str(), p->view()->width(),
                  p->view()->height(), f.frames, f.fps(), "-");
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  QElapsedTimer since_start;
  since_start.start();
  double seconds = 3.0;
  int width = 1600, height = 1000;
  std::string only;  // empty: every measurement
  std::optional<Pane> drag_only;  // --only drag:PANE
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--seconds") == 0 && i + 1 < argc) {
      seconds = std::atof(argv[++i]);
    } else if (std::strcmp(argv[i], "--size") == 0 && i + 1 < argc) {
      if (std::sscanf(argv[++i], "%dx%d", &width, &height) != 2 || width < 200 || height < 200 || width > 8192 ||
          height > 8192) {
        std::fprintf(stderr, "rotlab-gui-bench: error: --size needs WxH, each from 200 to 8192 pixels\n");
        return 2;
      }
    } else if (std::strcmp(argv[i], "--only") == 0 && i + 1 < argc) {
      only = argv[++i];
      if (only.rfind("drag:", 0) == 0) {
        try {
          drag_only = parsePane(only.substr(5));
        } catch (const Error&) {  // named in the message below
        }
      }
      if (only != "panes" && only != "window" && only != "drag" && !drag_only) {
        std::fprintf(stderr, "rotlab-gui-bench: error: --only needs panes, window, drag or drag:PANE\n");
        return 2;
      }
    } else {
      std::fprintf(stderr, "usage: rotlab-gui-bench [--seconds S] [--size WxH] [--only panes|window|drag|drag:PANE]\n");
      return 2;
    }
  }
  if (!(seconds > 0.0 && seconds < 600.0)) {
    std::fprintf(stderr, "rotlab-gui-bench: error: --seconds must be in (0, 600)\n");
    return 2;
  }

  VtkOpenGLWidget::prepareProcess();
  QApplication app(argc, argv);
  RotationModel model;
  MainWindow window(&model);
  window.resize(width, height);
  window.show();

  // Time to first frame: until every pane has drawn once.
  auto all_drawn = [&] {
    for (PaneWidget* p : window.panes())
      if (p->view()->framesRendered() == 0) return false;
    return true;
  };
  QElapsedTimer wait;
  wait.start();
  while (!all_drawn() && wait.elapsed() < 30000) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    QThread::msleep(1);
  }
  if (!all_drawn()) {
    std::fprintf(stderr, "rotlab-gui-bench: error: the panes did not draw within 30 s\n");
    return 1;
  }
  const double first_frame_ms = static_cast<double>(since_start.nsecsElapsed()) * 1e-6;

  // The per-pane measurements use the size the panes have in the window.
  const int pane_width = window.panes().front()->view()->width();
  const int pane_height = window.panes().front()->view()->height();
  window.keyframePanel()->loadDemo();
  model.setCompareAll(true);
  model.setLooping(true);

  std::printf("rotlab-gui-bench: window %dx%d, %.1f s per measurement, demo animation (4 keys, all methods)\n",
              window.width(), window.height(), seconds);
  if (window.width() != width || window.height() != height)
    std::printf("note: asked for %dx%d; the window's minimum size or the screen gave %dx%d\n", width, height,
                window.width(), window.height());
  std::printf("time from start to the first frame of every pane: %.0f ms\n", first_frame_ms);
  // Cost of one animation step without drawing: the model, every editor and every scene's update().
  {
    QElapsedTimer step;
    step.start();
    constexpr int kSteps = 20;
    for (int i = 0; i < kSteps; ++i) model.advanceSeconds(kAnimationStepS);
    std::printf("one animation step (model, editors, scene updates, no drawing): %.1f ms\n",
                static_cast<double>(step.nsecsElapsed()) * 1e-6 / kSteps);
  }
  std::printf("%-10s %10s %8s %8s %12s\n", "pane", "size", "frames", "fps", "cpu ms/frame");
  // Each pane alone, in its own window of the same size (the main window hidden, so nothing
  // else draws), then the whole window.
  auto runs = [&only](const char* part) { return only.empty() || only == part; };
  window.hide();
  QCoreApplication::processEvents();
  for (Pane kind : kAllPanes) {
    if (!runs("panes")) break;
    PaneWidget pane(kind, makeScene(kind), &model);
    pane.resize(pane_width, pane_height);
    pane.show();
    VtkOpenGLWidget* view = pane.view();
    waitForFirstFrame(view);
    const Figures f = measure(model, seconds, view, [view] { view->renderNow(); });
    std::printf("%-10s %5dx%-4d %8lld %8.1f %12.1f\n", keyword(kind).c_str(), view->width(),
                view->height(), f.frames, f.fps(), f.cpuMsPerFrame());
  }
  window.show();
  window.resize(width, height);  // a window manager may have placed it anew
  // The whole window: every pane and every editor follow each animation step.
  VtkOpenGLWidget* first = window.panes().front()->view();
  waitForFirstFrame(first);
  if (runs("window")) {
    const Figures whole = measurePlaying(model, seconds, first);
    std::printf("%-10s %5dx%-4d %8lld %8.1f %12.1f   (playing: all four panes and the editors)\n", "window",
                window.width(), window.height(), whole.frames, whole.fps(), whole.cpuMsPerFrame());
  }

  // A drag in each pane while nothing plays.
  model.pause();
  model.setCompareAll(false);
  QCoreApplication::processEvents();
  for (Pane kind : kAllPanes)
    if (runs("drag") || drag_only == kind) measureDrag(window.panes(), window.pane(kind), model, seconds);
  return 0;
}
