#include <rotlab/ui/pane_widget.hpp>

#include <rotlab/ui/rotation_model.hpp>
#include "manipulation/manipulator.hpp"
#include "manipulation/pane_hint.hpp"
#include "vtk_opengl_widget.hpp"

#include "scenes/vtk_util.hpp"

#include <QCoreApplication>
#include <QDebug>
#include <QMouseEvent>
#include <QPointer>
#include <QTimer>
#include <QVBoxLayout>

#include <vtkGenericOpenGLRenderWindow.h>

namespace rotlab::ui {

namespace {

// While a mouse button is held in one pane, the others follow at this pace (22 frames a
// second) so the dragged one gets the processor.
constexpr int kPacedFrameMs = 45;

// The view that holds a pressed mouse button, if any (Qt sends a drag's moves to the view
// that got the press); only compared, never dereferenced. Kept by PaneWidget::watchButtons.
const QObject* g_dragged_view = nullptr;

// One timer paces every pane.
QTimer* pacer() {
  static QPointer<QTimer> timer;
  if (timer.isNull()) {
    timer = new QTimer(QCoreApplication::instance());
    timer->setInterval(kPacedFrameMs);
  }
  return timer;
}

}  // namespace

PaneWidget::PaneWidget(Pane kind, std::unique_ptr<Scene> scene, RotationModel* model, QWidget* parent)
    : QWidget(parent), kind_(kind), scene_(std::move(scene)), model_(model), view_(new VtkOpenGLWidget(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(view_);
  addSceneToWindow(*scene_, view_->renderWindow());
  manipulator_ = makeManipulator(kind_, *scene_);
  const std::string hint = manipulator_ ? manipulator_->hint() : std::string(kOrbitOnlyHint);
  hint_ = std::make_unique<PaneHint>(*scene_, hint);
  view_->installEventFilter(this);  // the one filter: button bookkeeping, then the manipulator
  // The hint's lines, then the camera's controls.
  view_->setToolTip(tr("%1: %2.\nAlt+drag always orbits the view, right-drag or wheel zooms, middle-drag pans, "
                       "'r' fits the view (View > Reset views restores it)")
                        .arg(title(), QString::fromStdString(hint).replace(QLatin1Char('\n'), QStringLiteral("; "))));

  connect(model_, &RotationModel::changed, this, &PaneWidget::refresh);
  // Drawing itself touches the scene's times (VTK marks the window and the renderers modified
  // while rendering, an assembly pokes its parts' matrices): what a frame drew is shown.
  connect(view_, &VtkOpenGLWidget::frameDrawn, this, [this] { shown_mtime_ = detail::pictureMTime(*scene_); });
  showState(model_->viewState());  // also while still hidden: exports may use the scene
}

void PaneWidget::showState(const ViewState& state) {
  // The scenes size their texts by the pane's logical height (pixels * 72 / DPI); a lecture
  // raises the DPI (ViewState::pane_text_dpi) so that even small panes' captions are large.
  if (view_->renderWindow()->GetDPI() != state.pane_text_dpi) view_->renderWindow()->SetDPI(state.pane_text_dpi);
  scene_->update(state);
}

PaneWidget::~PaneWidget() {
  // The window holds references to the scene's renderers; let go before the scene dies, with
  // the pane's GL context current, since the renderers free their GL resources then (a pane
  // that never drew has none).
  const bool current = view_->makeCurrent();
  manipulator_.reset();
  hint_.reset();
  removeSceneFromWindow(*scene_, view_->renderWindow());
  if (current) view_->doneCurrent();
}

QString PaneWidget::title() const { return QString::fromStdString(scene_->title()); }

void PaneWidget::refresh() {
  // A closed or tabbed-away pane skips the work; showEvent() catches up.
  if (!isVisible()) {
    stale_ = true;
    return;
  }
  stale_ = false;
  // A drag in another pane: this one follows at the shared pace, the dragged one at once.
  if (g_dragged_view != nullptr && g_dragged_view != view_) {
    paced_pending_ = true;
    connect(pacer(), &QTimer::timeout, this, &PaneWidget::onPaceTick, Qt::UniqueConnection);
    if (!pacer()->isActive()) pacer()->start();  // restarting would hold the tick back
    return;
  }
  paced_pending_ = false;
  showState(model_->viewState());
  repaintIfChanged();
}

void PaneWidget::onPaceTick() {
  if (paced_pending_ && isVisible()) {
    paced_pending_ = false;
    showState(model_->viewState());
    repaintIfChanged();
  }
  if (g_dragged_view == nullptr) pacer()->stop();  // the last tick after the drag shows its end
}

void PaneWidget::repaintIfChanged() {
  // A model change that leaves this pane's picture as it is (another pane's setting) costs
  // no frame.
  const vtkMTimeType picture_mtime = detail::pictureMTime(*scene_);
  if (picture_mtime <= shown_mtime_) return;
  shown_mtime_ = picture_mtime;
  view_->requestFrame();
}

void PaneWidget::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (stale_) refresh();
}

void PaneWidget::resetCamera() {
  scene_->resetCamera();
  view_->requestFrame();
}

// ---- direct manipulation -----------------------------------------------------------------

namespace {

// The same display coordinates VtkOpenGLWidget gives VTK: device pixels, y from the bottom.
PointerEvent pointerEvent(const QWidget* view, const QPointF& position, Qt::KeyboardModifiers modifiers) {
  const double ratio = view->devicePixelRatioF();
  PointerEvent e;
  e.x_px = position.x() * ratio;
  e.y_px = (view->height() - position.y()) * ratio - 1.0;
  e.shift = modifiers.testFlag(Qt::ShiftModifier);
  e.ctrl = modifiers.testFlag(Qt::ControlModifier);
  e.alt = modifiers.testFlag(Qt::AltModifier);
  return e;
}

// The one place a manipulator's edit reaches the model.
void applyEdit(RotationModel& model, const ModelEdit& edit) {
  struct Apply {
    RotationModel& model;
    void operator()(const SetRotation& e) const { model.setRotation(e.rotation); }
    void operator()(const SetEulerAngle& e) const { model.setEulerAngleRad(e.index, e.angle_rad); }
    void operator()(const SetAxisAngle& e) const { model.setAxisAngle(e.axis, e.angle_rad); }
    void operator()(const ReplaceKeyframe& e) const { model.replaceKeyframe(e.index, e.rotation); }
  };
  std::visit(Apply{model}, edit);
}

}  // namespace

bool PaneWidget::eventFilter(QObject* watched, QEvent* event) {
  if (watched == view_) {
    watchButtons(event);  // before the manipulator: its edits already see this view as dragged
    if (manipulator_ && routeMouse(event)) return true;
  }
  return QWidget::eventFilter(watched, event);
}

// Which view holds a pressed button (the pacing of refresh()): from a press until the release
// of the last button, or until the view hides.
void PaneWidget::watchButtons(const QEvent* event) {
  switch (event->type()) {
    case QEvent::MouseButtonPress: g_dragged_view = view_; break;
    case QEvent::MouseButtonRelease:
      if (static_cast<const QMouseEvent*>(event)->buttons() == Qt::NoButton && g_dragged_view == view_)
        g_dragged_view = nullptr;
      break;
    case QEvent::Hide:
      if (g_dragged_view == view_) g_dragged_view = nullptr;
      break;
    default: break;
  }
}

// True when the event is the manipulator's (VTK does not see it).
bool PaneWidget::routeMouse(QEvent* event) {
  switch (event->type()) {
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonDblClick: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (dragging_) return true;  // other buttons while a drag is held do nothing
      if (mouse->button() != Qt::LeftButton || mouse->modifiers().testFlag(Qt::AltModifier)) return false;
      if (!manipulator_->press(pointerEvent(view_, mouse->position(), mouse->modifiers()), model_->viewState()))
        return false;
      beginDrag();
      return true;
    }
    case QEvent::MouseMove: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      const PointerEvent pointer = pointerEvent(view_, mouse->position(), mouse->modifiers());
      if (!dragging_) {
        // Hovering (no button): an open hand over what a press would grab.
        if (mouse->buttons() == Qt::NoButton) {
          const bool grabbable = !pointer.alt && manipulator_->wouldGrab(pointer, model_->viewState());
          view_->setCursor(grabbable ? Qt::OpenHandCursor : Qt::ArrowCursor);
        }
        return false;
      }
      try {
        if (const auto edit = manipulator_->move(pointer, model_->viewState())) applyEdit(*model_, *edit);
      } catch (const Error& error) {
        // A manipulator asks only for valid edits; should one be refused, the drag goes on.
        qWarning("rotlab: a drag's edit was refused: %s", error.what());
      }
      view_->requestFrame();  // the drag's feedback changed even when the model did not
      return true;
    }
    case QEvent::MouseButtonRelease: {
      if (!dragging_) return false;
      if (static_cast<QMouseEvent*>(event)->button() != Qt::LeftButton) return true;
      endDrag();
      return true;
    }
    case QEvent::Hide:
      if (dragging_) endDrag();  // a drag cannot outlive the pane's visibility
      return false;
    default: return false;
  }
}

// One gesture: press ... release (the undo history's step).
void PaneWidget::beginDrag() {
  dragging_ = true;
  if (model_->isPlaying()) model_->pause();  // the hand holds the rotation, not the playhead
  model_->beginGesture(QString::fromStdString(manipulator_->gestureLabel()));
  view_->setCursor(Qt::ClosedHandCursor);
  view_->requestFrame();
}

void PaneWidget::endDrag() {
  dragging_ = false;
  manipulator_->release();
  model_->endGesture();
  view_->setCursor(Qt::OpenHandCursor);
  view_->requestFrame();
}

void PaneWidget::setHintVisible(bool visible) {
  hint_->setVisible(visible);
  view_->requestFrame();
}

bool PaneWidget::hintVisible() const { return hint_->isVisible(); }

QImage PaneWidget::grabImage() {
  // Drawing touches the scene's times as a frame on screen does; what was shown stays shown.
  const bool up_to_date = detail::pictureMTime(*scene_) <= shown_mtime_;
  QImage image = view_->grabStillFramebuffer();
  if (up_to_date) shown_mtime_ = detail::pictureMTime(*scene_);
  return image;
}

}  // namespace rotlab::ui
