#include "vtk_opengl_widget.hpp"

#include <QElapsedTimer>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSurfaceFormat>
#include <QTimer>
#include <QWheelEvent>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>

#include <vector>

namespace rotlab::ui {

struct VtkOpenGLWidget::Impl {
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  vtkNew<vtkCallbackCommand> render_request;
  long long frames = 0;
  bool gl_initialized = false;
  QElapsedTimer since_last_frame;
  QTimer still_timer;       // fires once the motion has stopped: one full-quality frame
  bool force_still = false;
};

void VtkOpenGLWidget::installDefaultSurfaceFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setRedBufferSize(8);
  format.setGreenBufferSize(8);
  format.setBlueBufferSize(8);
  format.setAlphaBufferSize(8);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  QSurfaceFormat::setDefaultFormat(format);
}

VtkOpenGLWidget::VtkOpenGLWidget(QWidget* parent) : QOpenGLWidget(parent), impl_(std::make_unique<Impl>()) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(120, 120);

  auto& w = *impl_->window;
  // Qt owns the GL context and the framebuffer; VTK renders into its own FBO and blits
  // the result into whatever framebuffer is current (QOpenGLWidget's) at the end of Render().
  w.SetOwnContext(false);
  w.SetFrameBlitModeToBlitToCurrent();
  w.SetReadyForRendering(false);
  w.SetMultiSamples(0);

  impl_->interactor->SetRenderWindow(impl_->window);
  impl_->interactor->SetInteractorStyle(impl_->style);
  // A QOpenGLWidget draws only inside paintGL: instead of rendering right away when the
  // style asks for a frame, the interactor schedules a repaint.
  impl_->interactor->EnableRenderOff();
  impl_->render_request->SetClientData(this);
  impl_->render_request->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    static_cast<VtkOpenGLWidget*>(client)->update();
  });
  impl_->interactor->AddObserver(vtkCommand::RenderEvent, impl_->render_request);

  impl_->still_timer.setSingleShot(true);
  impl_->still_timer.setInterval(kStillDelayMs);
  connect(&impl_->still_timer, &QTimer::timeout, this, [this] {
    impl_->force_still = true;
    update();
  });
}

VtkOpenGLWidget::~VtkOpenGLWidget() {
  // Release VTK's GL resources while Qt's context still exists.
  if (impl_->gl_initialized && context() != nullptr) {
    makeCurrent();
    impl_->window->Finalize();
    doneCurrent();
  }
  impl_->interactor->RemoveObserver(impl_->render_request);
}

vtkGenericOpenGLRenderWindow* VtkOpenGLWidget::renderWindow() const { return impl_->window; }
vtkGenericRenderWindowInteractor* VtkOpenGLWidget::interactor() const { return impl_->interactor; }

void VtkOpenGLWidget::addRenderer(vtkRenderer* renderer) {
  impl_->window->AddRenderer(renderer);
  update();
}

void VtkOpenGLWidget::removeRenderer(vtkRenderer* renderer) {
  impl_->window->RemoveRenderer(renderer);
  update();
}

long long VtkOpenGLWidget::framesRendered() const { return impl_->frames; }

void VtkOpenGLWidget::initializeGL() {
  auto& w = *impl_->window;
  const qreal ratio = devicePixelRatioF();
  w.SetSize(static_cast<int>(width() * ratio), static_cast<int>(height() * ratio));
  w.InitializeFromCurrentContext();
  impl_->interactor->Initialize();
  impl_->interactor->SetSize(w.GetSize());
  impl_->gl_initialized = true;
}

void VtkOpenGLWidget::resizeGL(int width_px, int height_px) {
  // Qt passes device-independent pixels here; VTK wants device pixels.
  const qreal ratio = devicePixelRatioF();
  const int w = static_cast<int>(width_px * ratio);
  const int h = static_cast<int>(height_px * ratio);
  impl_->window->SetSize(w, h);
  impl_->interactor->UpdateSize(w, h);
}

QImage VtkOpenGLWidget::grabStillFramebuffer() {
  impl_->force_still = true;
  return grabFramebuffer();
}

void VtkOpenGLWidget::paintGL() {
  auto& w = *impl_->window;
  // With Mesa's software renderer FXAA's full-pane pass costs about a third of a frame. While
  // frames follow each other quickly (playing, dragging) the eye does not see the jaggies, so
  // those frames skip it; the still picture after the motion is drawn with it again.
  const bool motion = kMotionFrameMs > 0 && !impl_->force_still && impl_->since_last_frame.isValid() &&
                      impl_->since_last_frame.elapsed() < kMotionFrameMs;
  impl_->force_still = false;
  impl_->since_last_frame.start();
  std::vector<vtkRenderer*> fxaa_skipped;
  if (motion) {
    vtkRendererCollection* renderers = w.GetRenderers();
    renderers->InitTraversal();
    for (vtkRenderer* r = renderers->GetNextItem(); r != nullptr; r = renderers->GetNextItem()) {
      if (r->GetUseFXAA()) {
        r->UseFXAAOff();
        fxaa_skipped.push_back(r);
      }
    }
  }
  w.SetReadyForRendering(true);
  w.SetIsCurrent(true);
  w.Render();
  w.SetReadyForRendering(false);
  for (vtkRenderer* r : fxaa_skipped) r->UseFXAAOn();  // the scenes' own setting stays authoritative
  if (motion) impl_->still_timer.start();
  else impl_->still_timer.stop();
  // VTK clears with the renderers' background alpha (0 by default); Qt would composite that
  // as transparent (and grab() would show it). The pane is opaque: force alpha to 1.
  QOpenGLFunctions* gl = context()->functions();
  gl->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  gl->glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  gl->glClear(GL_COLOR_BUFFER_BIT);
  gl->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  ++impl_->frames;
}

namespace {

// VTK counts y from the bottom, in device pixels.
void setEventPosition(vtkGenericRenderWindowInteractor* iren, const QWidget* widget, QPointF pos,
                      Qt::KeyboardModifiers mods, int repeat = 0) {
  const qreal ratio = widget->devicePixelRatioF();
  const int x = static_cast<int>(pos.x() * ratio);
  const int y = static_cast<int>((widget->height() - pos.y()) * ratio) - 1;
  iren->SetEventInformation(x, y, (mods & Qt::ControlModifier) ? 1 : 0, (mods & Qt::ShiftModifier) ? 1 : 0,
                            0, repeat);
  iren->SetAltKey((mods & Qt::AltModifier) ? 1 : 0);
}

}  // namespace

void VtkOpenGLWidget::mousePressEvent(QMouseEvent* event) {
  auto* iren = impl_->interactor.Get();
  setEventPosition(iren, this, event->position(), event->modifiers());
  switch (event->button()) {
    case Qt::LeftButton: iren->LeftButtonPressEvent(); break;
    case Qt::MiddleButton: iren->MiddleButtonPressEvent(); break;
    case Qt::RightButton: iren->RightButtonPressEvent(); break;
    default: break;
  }
  event->accept();
}

void VtkOpenGLWidget::mouseDoubleClickEvent(QMouseEvent* event) {
  auto* iren = impl_->interactor.Get();
  setEventPosition(iren, this, event->position(), event->modifiers(), 1);
  if (event->button() == Qt::LeftButton) iren->LeftButtonPressEvent();
  event->accept();
}

void VtkOpenGLWidget::mouseReleaseEvent(QMouseEvent* event) {
  auto* iren = impl_->interactor.Get();
  setEventPosition(iren, this, event->position(), event->modifiers());
  switch (event->button()) {
    case Qt::LeftButton: iren->LeftButtonReleaseEvent(); break;
    case Qt::MiddleButton: iren->MiddleButtonReleaseEvent(); break;
    case Qt::RightButton: iren->RightButtonReleaseEvent(); break;
    default: break;
  }
  event->accept();
}

void VtkOpenGLWidget::mouseMoveEvent(QMouseEvent* event) {
  auto* iren = impl_->interactor.Get();
  setEventPosition(iren, this, event->position(), event->modifiers());
  iren->MouseMoveEvent();
  event->accept();
}

void VtkOpenGLWidget::wheelEvent(QWheelEvent* event) {
  auto* iren = impl_->interactor.Get();
  setEventPosition(iren, this, event->position(), event->modifiers());
  const int delta = event->angleDelta().y();
  if (delta > 0) iren->MouseWheelForwardEvent();
  if (delta < 0) iren->MouseWheelBackwardEvent();
  event->accept();
}

void VtkOpenGLWidget::keyPressEvent(QKeyEvent* event) {
  auto* iren = impl_->interactor.Get();
  const QByteArray text = event->text().toLatin1();
  const char key = text.isEmpty() ? '\0' : text.at(0);
  // Keys VTK's style would act on destructively ('e'/'q' quit, 'f' fly-to, ...) are ignored;
  // only camera reset ('r') is passed on. Everything else goes to Qt (shortcuts, editors).
  if (key == 'r' || key == 'R') {
    iren->SetKeyEventInformation((event->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                 (event->modifiers() & Qt::ShiftModifier) ? 1 : 0, key, event->count(),
                                 text.constData());
    iren->KeyPressEvent();
    iren->CharEvent();
    event->accept();
    return;
  }
  QOpenGLWidget::keyPressEvent(event);
}

void VtkOpenGLWidget::keyReleaseEvent(QKeyEvent* event) {
  auto* iren = impl_->interactor.Get();
  const QByteArray text = event->text().toLatin1();
  const char key = text.isEmpty() ? '\0' : text.at(0);
  if (key == 'r' || key == 'R') {
    iren->SetKeyEventInformation(0, 0, key, event->count(), text.constData());
    iren->KeyReleaseEvent();
    event->accept();
    return;
  }
  QOpenGLWidget::keyReleaseEvent(event);
}

void VtkOpenGLWidget::enterEvent(QEnterEvent* event) {
  impl_->interactor->EnterEvent();
  QOpenGLWidget::enterEvent(event);
}

void VtkOpenGLWidget::leaveEvent(QEvent* event) {
  impl_->interactor->LeaveEvent();
  QOpenGLWidget::leaveEvent(event);
}

}  // namespace rotlab::ui
