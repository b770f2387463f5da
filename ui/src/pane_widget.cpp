#include "pane_widget.hpp"

#include "rotation_model.hpp"
#include "vtk_opengl_widget.hpp"

#include <QVBoxLayout>

#include <vtkGenericOpenGLRenderWindow.h>

namespace rotlab::ui {

QString paneKeyword(PaneKind kind) {
  switch (kind) {
    case PaneKind::Aircraft: return QStringLiteral("aircraft");
    case PaneKind::Gimbal: return QStringLiteral("gimbal");
    case PaneKind::Axis: return QStringLiteral("axis");
    case PaneKind::Sphere: return QStringLiteral("sphere");
  }
  return {};
}

PaneWidget::PaneWidget(PaneKind kind, std::unique_ptr<Scene> scene, RotationModel* model, QWidget* parent)
    : QWidget(parent), kind_(kind), scene_(std::move(scene)), model_(model), view_(new VtkOpenGLWidget(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(view_);
  addSceneToWindow(*scene_, view_->renderWindow());
  view_->setToolTip(tr("%1: drag to turn the view, right-drag or wheel to zoom, middle-drag to pan, "
                       "'r' fits the view (View > Reset views restores it)")
                        .arg(title()));

  connect(model_, &RotationModel::changed, this, &PaneWidget::refresh);
  scene_->update(model_->viewState());  // also while still hidden: exports may use the scene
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
  scene_->update(model_->viewState());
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
