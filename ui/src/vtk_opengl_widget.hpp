#pragma once
// VtkOpenGLWidget: the Qt6 bridge that hosts VTK rendering in a widget.
//
// Debian's VTK 9.1 ships its Qt integration (QVTKOpenGLNativeWidget) for Qt5 only, so rotlab
// carries this small replacement. VTK draws into a native child window (a QWindow with its own
// OpenGL context, embedded by QWidget::createWindowContainer) that swaps its own buffers: the
// rest of the main window stays a plain raster window whose widgets flush only their dirty
// rectangles. (A QOpenGLWidget would turn the whole top-level window into one that Qt composes
// through OpenGL on every frame: with four panes and Mesa's software renderer that compositing
// alone held the window near 20 frames a second.)
//
// The recipe (tested under Xvfb with Mesa): a default QSurfaceFormat of OpenGL 3.2 core, RGBA8,
// depth 24, stencil 8, installed before the QApplication exists (prepareProcess());
// a vtkGenericOpenGLRenderWindow that does not own its context and blits its frame into the
// framebuffer bound at the end of Render() (the window's, or an offscreen one for a grab).
// The child window is transparent for input: the pointer and keys reach this widget as they
// would any other (event filters, cursors, tool tips, QTest), and it forwards them to a
// vtkGenericRenderWindowInteractor with a trackball-camera style.
//
// VTK types are only forward-declared here, so including this header pulls in no VTK.

#include <QWidget>

#include <memory>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkRenderer;

namespace rotlab::ui {

class VtkOpenGLWidget : public QWidget {
  Q_OBJECT

 public:
  explicit VtkOpenGLWidget(QWidget* parent = nullptr);
  ~VtkOpenGLWidget() override;

  /// Must run before QApplication is constructed: installs the default surface format (Qt
  /// reads it then) and keeps the memory a frame frees mapped for the next one.
  static void prepareProcess();

  vtkGenericOpenGLRenderWindow* renderWindow() const;
  vtkGenericRenderWindowInteractor* interactor() const;

  /// Adds a renderer to the window (the window keeps a reference).
  void addRenderer(vtkRenderer* renderer);
  void removeRenderer(vtkRenderer* renderer);

  /// Schedules a frame (frames requested before it is drawn coalesce into one).
  void requestFrame();
  /// Draws a frame now when the pane is on screen (benchmarks).
  void renderNow();

  /// Makes the pane's OpenGL context current (for releasing VTK resources); false when the
  /// pane never drew (it holds no GL resources) or the context cannot be made current.
  bool makeCurrent();
  void doneCurrent();

  /// Hides (covered) or shows again the pane's native window: no widget can paint over it, so
  /// a widget that covers the pane (the lesson's blank screen) covers it this way.
  void setCovered(bool covered);

  /// Number of frames drawn on screen so far (grabs do not count); for benchmarks and tests.
  long long framesRendered() const;
  /// A frame is asked for and not drawn yet, or the still frame after motion is due.
  bool framePending() const;

 signals:
  /// A frame is on screen (emitted after its swap; grabs do not emit it).
  void frameDrawn();

 public:
  /// Draws a frame, as the next one on screen would be (a motion frame when it follows the
  /// previous one quickly), into an image of the pane's size; the screen is not touched.
  QImage grabFramebuffer();
  /// Draws a full-quality frame now and returns it (an export never gets a motion frame).
  QImage grabStillFramebuffer();

  /// A frame started less than this after the previous one started counts as motion
  /// (animation, slider drag, camera drag; also when a loaded machine only manages one or
  /// two frames per second): it skips the FXAA pass. Zero turns motion frames off.
  static constexpr int kMotionFrameMs = 1000;
  /// The full-quality frame follows this long after the last motion frame.
  static constexpr int kStillDelayMs = 150;

 protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;
  void enterEvent(QEnterEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  class Surface;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rotlab::ui
