#pragma once
// Exporter: File > Export without the dialog - what to export, in which format, at which
// scale, where. Panes are re-rendered off-screen from the model's state with the pane's own
// camera (so a 4x export is sharp, not an upscaled screenshot); the whole window is drawn
// with QWidget::render and its panes (native windows, which that leaves out) rendered the same
// way at their places.

#include "scene_render.hpp"
#include "vector/vector_picture.hpp"

#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

class QWidget;

namespace rotlab::ui {

class PaneWidget;
class RotationModel;

enum class ExportFormat { Png, Svg, Pdf, Tikz, PngSequence, OggTheora };

struct ExportRequest {
  /// The pane to export, or none for the whole window (PNG) / all four panes in a grid.
  std::optional<Pane> pane;
  bool whole_window = false;  // PNG only: the window as it looks, menus and editors included
  ExportFormat format = ExportFormat::Png;
  RenderOptions render;       // size at scale 1, scale, transparency
  VectorStyle vector_style;   // SVG, PDF, TikZ: theme and transparency
  int frame_count = 60;       // animations
  double fps = 30.0;
  QString path;
};

class Exporter {
 public:
  Exporter(RotationModel* model, std::vector<PaneWidget*> panes, QWidget* window);
  /// Runs the export; returns the files written. Throws std::exception with a message.
  QStringList run(const ExportRequest& request) const;
  /// The whole window as it looks, at `scale` (validated by run()).
  QImage windowImage(int scale) const;

 private:
  RotationModel* model_;
  std::vector<PaneWidget*> panes_;
  QWidget* window_;
};

}  // namespace rotlab::ui
