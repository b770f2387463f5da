#include <rotlab/ui/pane_widget.hpp>

#include <rotlab/ui/rotation_model.hpp>
#include "vtk_opengl_widget.hpp"

#include <QVBoxLayout>

#include <vtkGenericOpenGLRenderWindow.h>

namespace rotlab::ui {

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
  showState(model_->viewState());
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
