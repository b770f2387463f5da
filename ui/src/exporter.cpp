#include "exporter.hpp"

#include "vector/vector_writers.hpp"

#include <rotlab/ui/pane_widget.hpp>
#include <rotlab/ui/rotation_model.hpp>
#include "vtk_opengl_widget.hpp"

#include <QPainter>
#include <QWidget>

#include <memory>
#include <stdexcept>

namespace rotlab::ui {

namespace {

// A fresh copy of a pane's scene showing `state` (the aircraft's model file included) through
// the pane's camera.
std::unique_ptr<Scene> cloneScene(const PaneWidget& pane, const ViewState& state) {
  std::unique_ptr<Scene> scene = makeScene(pane.kind());
  scene->update(state);
  copyCamera(pane.scene(), *scene);
  return scene;
}

}  // namespace

Exporter::Exporter(RotationModel* model, std::vector<PaneWidget*> panes, QWidget* window)
    : model_(model), panes_(std::move(panes)), window_(window) {}

QImage Exporter::windowImage(int scale) const {
  QImage image(window_->size() * scale, QImage::Format_ARGB32_Premultiplied);
  image.setDevicePixelRatio(scale);
  image.fill(Qt::white);
  {
    QPainter painter(&image);
    window_->render(&painter);
  }
  image.setDevicePixelRatio(1.0);
  {
    // QWidget::render draws the widgets but not the VTK panes (native child windows): each
    // visible pane is rendered off-screen at the export's scale and drawn at its place.
    const ViewState state = model_->viewState();
    QPainter painter(&image);
    for (const PaneWidget* pane : panes_) {
      const QWidget* view = pane->view();
      // Floating panes are windows of their own, not part of this window's picture.
      if (!view->isVisible() || view->window() != window_ || view->width() < 16 || view->height() < 16) continue;
      const std::unique_ptr<Scene> scene = cloneScene(*pane, state);
      const QImage pane_image = renderScenes({scene.get()}, {view->width(), view->height(), scale, false});
      painter.drawImage(view->mapTo(window_, QPoint(0, 0)) * scale, pane_image);
    }
  }
  return image;
}

QStringList Exporter::run(const ExportRequest& request) const {
  if (request.path.isEmpty()) throw InputError("no output file given");

  if (request.whole_window) {
    if (request.format != ExportFormat::Png) throw InputError("the whole window exports as PNG only");
    validateRenderOptions({std::max(16, window_->width()), std::max(16, window_->height()), request.render.scale, false});
    writePngAtomically(windowImage(request.render.scale), request.path);
    return {request.path};
  }

  // The panes to draw: one, or all four in a grid.
  std::vector<const PaneWidget*> chosen;
  for (const PaneWidget* pane : panes_)
    if (!request.pane || pane->kind() == *request.pane) chosen.push_back(pane);
  if (chosen.empty()) throw InputError("that pane does not exist");

  const ViewState state = model_->viewState();
  std::vector<std::unique_ptr<Scene>> scenes;
  std::vector<Scene*> raw;
  for (const PaneWidget* pane : chosen) {
    scenes.push_back(cloneScene(*pane, state));
    raw.push_back(scenes.back().get());
  }

  switch (request.format) {
    case ExportFormat::Png:
      writePngAtomically(renderScenes(raw, request.render), request.path);
      return {request.path};
    case ExportFormat::Svg:
    case ExportFormat::Pdf:
    case ExportFormat::Tikz:
      exportVector(raw, request.render,
                   request.format == ExportFormat::Svg   ? VectorFormat::Svg
                   : request.format == ExportFormat::Pdf ? VectorFormat::Pdf
                                                         : VectorFormat::Tikz,
                   request.path, request.vector_style);
      return {request.path};
    case ExportFormat::PngSequence:
    case ExportFormat::OggTheora: {
      if (model_->keyframes().size() < 2)
        throw InputError("an animation export needs at least two keyframes");
      const int frames = request.frame_count;
      const double last_u = model_->lastU();
      auto prepare = [&](int i) {
        const double u = frames > 1 ? last_u * static_cast<double>(i) / (frames - 1) : 0.0;
        const ViewState frame_state = model_->viewStateAt(u);
        for (Scene* scene : raw) scene->update(frame_state);
      };
      return exportAnimation(raw, request.render, frames, request.fps, prepare,
                             request.format == ExportFormat::PngSequence ? AnimationFormat::PngSequence
                                                                         : AnimationFormat::OggTheora,
                             request.path);
    }
  }
  return {};
}

}  // namespace rotlab::ui
