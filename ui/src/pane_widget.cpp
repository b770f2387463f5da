#include <rotlab/ui/pane_widget.hpp>

#include <rotlab/ui/rotation_model.hpp>
#include "vtk_opengl_widget.hpp"

#include "scenes/vtk_util.hpp"

#include <QCoreApplication>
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
// that got the press); only compared, never dereferenced.
const QObject* g_dragged_view = nullptr;

class DragWatch : public QObject {
 public:
  using QObject::QObject;
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() == QEvent::MouseButtonPress) {
      g_dragged_view = watched;
    } else if (event->type() == QEvent::MouseButtonRelease) {
      if (static_cast<QMouseEvent*>(event)->buttons() == Qt::NoButton && g_dragged_view == watched)
        g_dragged_view = nullptr;
    } else if (event->type() == QEvent::Hide && g_dragged_view == watched) {
      g_dragged_view = nullptr;
    }
    return false;
  }
};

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
  view_->setToolTip(tr("%1: drag to turn the view, right-drag or wheel to zoom, middle-drag to pan, "
                       "'r' fits the view (View > Reset views restores it)")
                        .arg(title()));

  connect(model_, &RotationModel::changed, this, &PaneWidget::refresh);
  showState(model_->viewState());  // also while still hidden: exports may use the scene
}

void PaneWidget::showState(const ViewState& state) {
  if (drag_watch_ == nullptr) {
    drag_watch_ = new DragWatch(view_);
    view_->installEventFilter(drag_watch_);
  }
  // The scenes size their texts by the pane's logical height (pixels * 72 / DPI); a lecture
  // raises the DPI (ViewState::pane_text_dpi) so that even small panes' captions are large.
  if (view_->renderWindow()->GetDPI() != state.pane_text_dpi) view_->renderWindow()->SetDPI(state.pane_text_dpi);
  scene_->update(state);
}

PaneWidget::~PaneWidget() {
  // The window holds references to the scene's renderers; let go before the scene dies, with
  // the pane's GL context current, since the renderers free their GL resources then.
  view_->makeCurrent();
  removeSceneFromWindow(*scene_, view_->renderWindow());
  view_->doneCurrent();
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
  view_->update();
}

void PaneWidget::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (stale_) refresh();
}

void PaneWidget::resetCamera() {
  scene_->resetCamera();
  view_->update();
}

QImage PaneWidget::grabImage() { return view_->grabStillFramebuffer(); }

}  // namespace rotlab::ui
