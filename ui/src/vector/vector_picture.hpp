#pragma once
// Vector figures of the panes: the visible props of the scenes' renderers captured as flat,
// back-to-front 2D primitives (filled polygons, lines, texts) in picture pixels, then painted
// with QPainter (onto QPdfWriter or a QImage) or written as SVG and TikZ
// (vector_writers.hpp). Each renderer's capture (renderer_capture.hpp) projects every
// triangle, polygon and line with its active camera, flat-shades faces with its lights, and
// orders them back to front (depth_order.hpp), cutting faces and lines where they cross, so
// the painter's algorithm draws what the screen shows. Texts are drawn above the 3D content of
// their renderer, as VTK draws 2D actors, in the boxes VTK draws them in. An inset renderer's
// background covers its main renderer's picture, as in VTK. VTK appears only in the .cpp files.

#include "scene_render.hpp"

#include <rotlab/ui/scene.hpp>

#include <QColor>
#include <QPointF>
#include <QRectF>
#include <QString>

#include <vector>

class QPainter;

namespace rotlab::ui {

/// Screen: the panes' own colours (dark gradient background). Print: white background, dark
/// lines and text for paper (light colours darkened, hues kept).
enum class FigureTheme { Screen, Print };

struct VectorStyle {
  FigureTheme theme = FigureTheme::Screen;
  bool transparent = false;   // no background at all
  double font_size_px = 0;    // every text at this size; 0: the scene's own sizes
};

/// One flat primitive of a picture, in pixels (x right, y down) of the picture's width x height.
struct VectorPrimitive {
  enum class Kind { Polygon, Polyline, Text };
  Kind kind = Kind::Polygon;
  std::vector<QPointF> points;  // Polygon: the outline (closed); Polyline: the line; Text: one anchor
  QColor color;                 // fill (Polygon), stroke (Polyline) or text colour, alpha = opacity
  double line_width_px = 1.0;   // Polyline
  // Text: one line of text; the anchor is its baseline point, aligned as `align` says.
  QString text;
  double font_size_px = 12.0;
  bool bold = false;
  bool italic = false;
  enum class Align { Left, Center, Right };
  Align align = Align::Left;
};

/// A rectangle filled with a vertical gradient (top colour to bottom colour), or one colour.
struct VectorBackground {
  QRectF rect;
  QColor top;
  QColor bottom;
};

struct VectorPicture {
  int width = 0;
  int height = 0;
  std::vector<VectorBackground> backgrounds;  // drawn first, in order
  std::vector<VectorPrimitive> primitives;    // then these, back to front
};

/// Captures the scenes (already update()d) laid out like renderScenes() (paneGrid()): one
/// picture of options.width_px x options.height_px (options.scale is ignored: vectors scale).
/// Runs the scenes' pipelines in an off-screen render window (needs an X display, as
/// renderScenes()). Throws InputError for bad options or no scene.
VectorPicture captureVectorPicture(const std::vector<Scene*>& scenes, const RenderOptions& options,
                                   const VectorStyle& style);

/// Paints the picture scaled into `target` (QPainter onto QPdfWriter, a QImage...).
/// Needs a QGuiApplication (the texts' fonts).
void paintVectorPicture(QPainter& painter, const VectorPicture& picture, const QRectF& target);

}  // namespace rotlab::ui
