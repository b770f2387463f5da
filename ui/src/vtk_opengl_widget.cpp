#include "vtk_opengl_widget.hpp"

#include "scenes/vtk_text_cache.hpp"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QExposeEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QResizeEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <QWindow>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>

#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace rotlab::ui {

struct VtkOpenGLWidget::Impl {
  explicit Impl(VtkOpenGLWidget* o) : owner(o) {}

  VtkOpenGLWidget* owner;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  vtkNew<vtkCallbackCommand> render_request;
  Surface* surface = nullptr;    // owned by the container
  QWidget* container = nullptr;  // a child of owner, filling it
  vtkNew<vtkCallbackCommand> make_current;  // VTK asks for its context
  vtkNew<vtkCallbackCommand> is_current;
  std::unique_ptr<QOpenGLContext> context;  // created at the first frame or grab
  std::unique_ptr<QOffscreenSurface> offscreen;  // for grabs before the window exists
  bool context_failed = false;
  bool warned_not_current = false;
  bool vtk_initialized = false;
  long long frames = 0;  // on screen
  QElapsedTimer since_last_frame;  // on screen
  QTimer still_timer;  // fires once the motion has stopped: one full-quality frame
  bool force_still = false;
  bool frame_posted = false;  // an UpdateRequest is queued for the surface

  enum class Frame { OnScreen, Grab, StillGrab };
  bool makeCurrent();
  void drawOnScreen();
  QImage drawIntoImage(Frame kind);
  void draw(QSize size_px, Frame kind);
};

// The native child window VTK draws into. It takes no input (the pointer and keys go to the
// widget under it) and draws when it is exposed and when a posted UpdateRequest arrives
// (VtkOpenGLWidget::requestFrame).
class VtkOpenGLWidget::Surface : public QWindow {
 public:
  explicit Surface(Impl* impl) : impl_(impl) {
    setSurfaceType(QSurface::OpenGLSurface);
    QSurfaceFormat format = QSurfaceFormat::defaultFormat();
    // The panes swap one after another on one thread: waiting for a vertical blank at each
    // swap would divide the frame rate by the number of panes.
    format.setSwapInterval(0);
    setFormat(format);
    setFlag(Qt::WindowTransparentForInput);
  }

 protected:
  bool event(QEvent* event) override {
    if (event->type() == QEvent::UpdateRequest) {
      impl_->drawOnScreen();
      return true;
    }
    return QWindow::event(event);
  }
  void resizeEvent(QResizeEvent*) override { impl_->owner->requestFrame(); }
  void exposeEvent(QExposeEvent*) override {
    if (isExposed()) impl_->drawOnScreen();
  }

 private:
  Impl* impl_;
};

void VtkOpenGLWidget::prepareProcess() {
  // Mesa's software renderer allocates and frees large buffers for every draw. With glibc's
  // defaults a freed block at the top of the heap goes back to the kernel and large blocks are
  // mapped and unmapped, so the next frame faults its pages in again: up to half of a pane's
  // frame here. Freed memory stays in the heap for reuse instead (up to 512 MiB is kept, e.g.
  // after a large export).
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  mallopt(M_TOP_PAD, 64 << 20);
  // The panes' contexts share their objects (as the contexts of QOpenGLWidgets in one window
  // do): VTK releases buffers and textures by name with whichever context is current.
  QCoreApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
  // Before any text is drawn: VTK's glyph cache must start empty (vtk_text_cache.hpp).
  detail::prepareVtkTextCache();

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

VtkOpenGLWidget::VtkOpenGLWidget(QWidget* parent) : QWidget(parent), impl_(std::make_unique<Impl>(this)) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(120, 120);
  setAttribute(Qt::WA_OpaquePaintEvent);  // the child window covers every pixel
  setAttribute(Qt::WA_NoSystemBackground);

  impl_->surface = new Surface(impl_.get());
  impl_->container = QWidget::createWindowContainer(impl_->surface, this);
  impl_->container->setAttribute(Qt::WA_TransparentForMouseEvents);
  impl_->container->setFocusPolicy(Qt::NoFocus);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(impl_->container);

  auto& w = *impl_->window;
  // This widget owns the GL context and binds the framebuffer; VTK renders into its own FBO
  // and blits the result into whatever framebuffer is bound at the end of Render(). When VTK
  // needs its context outside a frame (releasing resources), it asks through these events.
  w.SetOwnContext(false);
  w.SetFrameBlitModeToBlitToCurrent();
  w.SetReadyForRendering(false);
  w.SetMultiSamples(0);
  impl_->make_current->SetClientData(impl_.get());
  impl_->make_current->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    auto* impl = static_cast<Impl*>(client);
    // Before the first frame VTK holds no GL resources: nothing to make current for.
    if (impl->vtk_initialized && QOpenGLContext::currentContext() != impl->context.get()) impl->makeCurrent();
  });
  w.AddObserver(vtkCommand::WindowMakeCurrentEvent, impl_->make_current);
  impl_->is_current->SetClientData(impl_.get());
  impl_->is_current->SetCallback([](vtkObject*, unsigned long, void* client, void* call_data) {
    auto* impl = static_cast<Impl*>(client);
    *static_cast<bool*>(call_data) = impl->context != nullptr && QOpenGLContext::currentContext() == impl->context.get();
  });
  w.AddObserver(vtkCommand::WindowIsCurrentEvent, impl_->is_current);

  impl_->interactor->SetRenderWindow(impl_->window);
  impl_->interactor->SetInteractorStyle(impl_->style);
  // Frames are drawn when Qt asks for them: instead of rendering right away when the style
  // asks for a frame, the interactor schedules one.
  impl_->interactor->EnableRenderOff();
  impl_->render_request->SetClientData(this);
  impl_->render_request->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    static_cast<VtkOpenGLWidget*>(client)->requestFrame();
  });
  impl_->interactor->AddObserver(vtkCommand::RenderEvent, impl_->render_request);

  impl_->still_timer.setSingleShot(true);
  impl_->still_timer.setInterval(kStillDelayMs);
  connect(&impl_->still_timer, &QTimer::timeout, this, [this] {
    impl_->force_still = true;
    requestFrame();
  });
}

VtkOpenGLWidget::~VtkOpenGLWidget() {
  // Release VTK's GL resources while the context still exists, then the window.
  if (impl_->vtk_initialized && impl_->makeCurrent()) {
    impl_->window->Finalize();
    impl_->context->doneCurrent();
  }
  impl_->window->RemoveObserver(impl_->make_current);
  impl_->window->RemoveObserver(impl_->is_current);
  impl_->vtk_initialized = false;
  impl_->interactor->RemoveObserver(impl_->render_request);
  delete impl_->container;  // and the surface with it, before impl_ goes
}

vtkGenericOpenGLRenderWindow* VtkOpenGLWidget::renderWindow() const { return impl_->window; }
vtkGenericRenderWindowInteractor* VtkOpenGLWidget::interactor() const { return impl_->interactor; }

void VtkOpenGLWidget::addRenderer(vtkRenderer* renderer) {
  impl_->window->AddRenderer(renderer);
  requestFrame();
}

void VtkOpenGLWidget::removeRenderer(vtkRenderer* renderer) {
  impl_->window->RemoveRenderer(renderer);
  requestFrame();
}

// Posted, not QWindow::requestUpdate(): that waits 5 ms on X11 before it delivers, which in a
// drag is a third of a 60 Hz frame. A posted request is handled at the event loop's next turn,
// as QWidget::update() schedules a repaint. A frame drawn meanwhile (an expose, renderNow)
// takes the request with it.
void VtkOpenGLWidget::requestFrame() {
  if (impl_->frame_posted) return;
  impl_->frame_posted = true;
  QCoreApplication::postEvent(impl_->surface, new QEvent(QEvent::UpdateRequest), Qt::LowEventPriority);
}

void VtkOpenGLWidget::renderNow() { impl_->drawOnScreen(); }

void VtkOpenGLWidget::setCovered(bool covered) { impl_->container->setVisible(!covered); }

bool VtkOpenGLWidget::makeCurrent() { return impl_->vtk_initialized && impl_->makeCurrent(); }

void VtkOpenGLWidget::doneCurrent() {
  if (impl_->context) impl_->context->doneCurrent();
}

long long VtkOpenGLWidget::framesRendered() const { return impl_->frames; }

bool VtkOpenGLWidget::framePending() const { return impl_->frame_posted || impl_->still_timer.isActive(); }

QImage VtkOpenGLWidget::grabFramebuffer() { return impl_->drawIntoImage(Impl::Frame::Grab); }

QImage VtkOpenGLWidget::grabStillFramebuffer() { return impl_->drawIntoImage(Impl::Frame::StillGrab); }

// The context is current on the window once it exists, else on an offscreen surface (a grab
// of a pane never shown). VTK takes the context over at its first use.
bool VtkOpenGLWidget::Impl::makeCurrent() {
  if (context_failed) return false;
  if (!context) {
    context = std::make_unique<QOpenGLContext>();
    context->setFormat(surface->requestedFormat());
    context->setShareContext(QOpenGLContext::globalShareContext());
    if (!context->create()) {
      context_failed = true;
      context.reset();
      qWarning("rotlab: cannot create an OpenGL context for a pane");
      return false;
    }
  }
  bool current = false;
  if (surface->handle() != nullptr) {
    current = context->makeCurrent(surface);
  } else {
    if (!offscreen) {
      offscreen = std::make_unique<QOffscreenSurface>();
      offscreen->setFormat(context->format());
      offscreen->create();
    }
    current = offscreen->isValid() && context->makeCurrent(offscreen.get());
  }
  if (!current) {
    if (!warned_not_current) qWarning("rotlab: cannot make a pane's OpenGL context current; the pane is not drawn");
    warned_not_current = true;
    return false;
  }
  if (!vtk_initialized) {
    window->InitializeFromCurrentContext();
    interactor->Initialize();
    vtk_initialized = true;
  }
  return true;
}

namespace {

// A logical size in device pixels (at least 1 x 1: VTK refuses an empty window).
QSize devicePixels(QSize logical, qreal ratio) {
  return {std::max(1, static_cast<int>(std::lround(logical.width() * ratio))),
          std::max(1, static_cast<int>(std::lround(logical.height() * ratio)))};
}

}  // namespace

void VtkOpenGLWidget::Impl::drawOnScreen() {
  // This frame, or the expose that follows a hidden pane, shows what a pending request asked for.
  if (frame_posted) {
    QCoreApplication::removePostedEvents(surface, QEvent::UpdateRequest);
    frame_posted = false;
  }
  if (!surface->isExposed() || !makeCurrent()) return;
  context->functions()->glBindFramebuffer(GL_FRAMEBUFFER, context->defaultFramebufferObject());
  draw(devicePixels(surface->size(), surface->devicePixelRatio()), Frame::OnScreen);
  context->swapBuffers(surface);
  emit owner->frameDrawn();
}

QImage VtkOpenGLWidget::Impl::drawIntoImage(Frame kind) {
  if (!makeCurrent()) return {};
  const qreal ratio = owner->devicePixelRatioF();
  const QSize size_px = devicePixels(owner->size(), ratio);
  QOpenGLFramebufferObject target(size_px, QOpenGLFramebufferObject::CombinedDepthStencil);
  if (!target.isValid() || !target.bind()) {
    qWarning("rotlab: cannot create a %dx%d framebuffer to grab a pane", size_px.width(), size_px.height());
    return {};
  }
  draw(size_px, kind);
  QImage image = target.toImage();
  target.release();
  image.setDevicePixelRatio(ratio);
  return image;
}

// One frame into the framebuffer bound now. Only frames on screen count and set the pace of
// motion and still frames; a grab is drawn as the next frame on screen would be (StillGrab:
// always full quality).
void VtkOpenGLWidget::Impl::draw(QSize size_px, Frame kind) {
  auto& w = *window;
  if (w.GetSize()[0] != size_px.width() || w.GetSize()[1] != size_px.height()) {
    w.SetSize(size_px.width(), size_px.height());
    interactor->UpdateSize(size_px.width(), size_px.height());
  }
  // With Mesa's software renderer FXAA's full-pane pass costs about a third of a frame. While
  // frames follow each other quickly (playing, dragging) the eye does not see the jaggies, so
  // those frames skip it; the still picture after the motion is drawn with it again.
  // The pane's first frame on screen is drawn the same way, so that the window shows its
  // picture sooner (the antialiasing pass is compiled with the still frame that follows).
  const bool on_screen = kind == Frame::OnScreen;
  const bool first_on_screen = on_screen && frames == 0;
  const bool motion = kMotionFrameMs > 0 && kind != Frame::StillGrab && !force_still &&
                      (first_on_screen || (since_last_frame.isValid() && since_last_frame.elapsed() < kMotionFrameMs));
  if (on_screen) {
    force_still = false;
    since_last_frame.start();
  }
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
  w.Render();
  w.SetReadyForRendering(false);
  for (vtkRenderer* r : fxaa_skipped) r->UseFXAAOn();  // the scenes' own setting stays authoritative
  if (on_screen) {
    if (motion) still_timer.start();
    else still_timer.stop();
  }
  // VTK clears with the renderers' background alpha (0 by default); a grab would show that as
  // transparent. The pane is opaque: force alpha to 1.
  QOpenGLFunctions* gl = context->functions();
  gl->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  gl->glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  gl->glClear(GL_COLOR_BUFFER_BIT);
  gl->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  if (on_screen) ++frames;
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
  QWidget::keyPressEvent(event);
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
  QWidget::keyReleaseEvent(event);
}

void VtkOpenGLWidget::enterEvent(QEnterEvent* event) {
  impl_->interactor->EnterEvent();
  QWidget::enterEvent(event);
}

void VtkOpenGLWidget::leaveEvent(QEvent* event) {
  impl_->interactor->LeaveEvent();
  QWidget::leaveEvent(event);
}

}  // namespace rotlab::ui
