#pragma once
// VtkOpenGLWidget: the Qt6 bridge that hosts VTK rendering in a QOpenGLWidget.
//
// Debian's VTK 9.1 ships its Qt integration (QVTKOpenGLNativeWidget) for Qt5 only, so rotlab
// carries this small replacement. The recipe (tested under Xvfb with Mesa): a default
// QSurfaceFormat of OpenGL 3.2 core, RGBA8, depth 24, stencil 8, installed before the
// QApplication exists (call installDefaultSurfaceFormat()); a vtkGenericOpenGLRenderWindow
// that does not own its context and blits its frame into Qt's current framebuffer; events
// forwarded to a vtkGenericRenderWindowInteractor with a trackball-camera style.
//
// VTK types are only forward-declared here, so including this header pulls in no VTK.

#include <QOpenGLWidget>

#include <memory>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkRenderer;

namespace rotlab::ui {

class VtkOpenGLWidget : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit VtkOpenGLWidget(QWidget* parent = nullptr);
  ~VtkOpenGLWidget() override;

  /// Must run before QApplication is constructed (Qt reads the default format then).
  static void installDefaultSurfaceFormat();

  vtkGenericOpenGLRenderWindow* renderWindow() const;
  vtkGenericRenderWindowInteractor* interactor() const;

  /// Adds a renderer to the window (the window keeps a reference).
  void addRenderer(vtkRenderer* renderer);
  void removeRenderer(vtkRenderer* renderer);

  /// Number of frames drawn so far (paintGL calls that rendered); for benchmarks and tests.
  long long framesRendered() const;

  /// Draws a full-quality frame now and returns it (an export never gets a motion frame).
  QImage grabStillFramebuffer();

  /// A frame started less than this after the previous one started counts as motion
  /// (animation, slider drag, camera drag; also when a loaded machine only manages one or
  /// two frames per second): it skips the FXAA pass. Zero turns motion frames off.
  static constexpr int kMotionFrameMs = 1000;
  /// The full-quality frame follows this long after the last motion frame.
  static constexpr int kStillDelayMs = 150;

 protected:
  void initializeGL() override;
  void paintGL() override;
  void resizeGL(int width_px, int height_px) override;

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
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rotlab::ui
