#include "vector/vector_picture.hpp"

#include "vector/hidden_primitives.hpp"
#include "vector/renderer_capture.hpp"

#include <rotlab/error.hpp>
#include <rotlab/types.hpp>

#include <QFont>
#include <QFontMetricsF>
#include <QLinearGradient>
#include <QPaintDevice>
#include <QPainter>
#include <QPainterPath>
#include <QPen>
#include <QPolygonF>

#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <optional>

namespace rotlab::ui {

namespace {

QFont vectorFont(const VectorPrimitive& text, const QPaintDevice* device) {
  QFont font(QStringLiteral("Arial"));
  font.setStyleHint(QFont::SansSerif);
  const double dpi = device != nullptr && device->logicalDpiY() > 0 ? device->logicalDpiY() : 96.0;
  font.setPointSizeF(std::max(0.5, text.font_size_px * 72.0 / dpi));
  font.setBold(text.bold);
  font.setItalic(text.italic);
  return font;
}

}  // namespace

VectorPicture captureVectorPicture(const std::vector<Scene*>& scenes, const RenderOptions& options,
                                   const VectorStyle& style) {
  RenderOptions capture = options;
  capture.scale = 1;  // picture pixels are window pixels
  capture.transparent = false;
  if (!(style.font_size_px >= 0.0 && style.font_size_px <= 200.0))
    throw InputError("font size must be 0 (the scene's own) to 200 px");
  VectorPicture picture;
  picture.width = capture.width_px;
  picture.height = capture.height_px;
  withRenderedScenes(scenes, capture, [&](vtkRenderWindow* window) {
    const int height = window->GetSize()[1];
    for (Scene* scene : scenes) {
      std::vector<vtkRenderer*> renderers{scene->renderer()};
      for (vtkRenderer* inset : scene->insetRenderers()) renderers.push_back(inset);
      for (std::size_t i = 0; i < renderers.size(); ++i) {
        vtkRenderer* r = renderers[i];
        if (!style.transparent) {
          Vec3 bottom{}, top{};
          r->GetBackground(glm::value_ptr(bottom));
          r->GetBackground2(glm::value_ptr(top));
          if (r->GetGradientBackground() == 0) top = bottom;
          VectorBackground bg{viewportInPicture(r, height), colorFromRgb(top), colorFromRgb(bottom)};
          if (style.theme == FigureTheme::Print) {
            bg.top = bg.bottom = i == 0 ? QColor(Qt::white) : QColor(242, 243, 246);
          }
          if (i == 0) {
            picture.backgrounds.push_back(bg);
          } else {  // an inset covers what its main renderer drew there
            VectorPrimitive rect;
            rect.kind = VectorPrimitive::Kind::Polygon;
            const QRectF v = bg.rect;
            rect.points = {v.topLeft(), v.topRight(), v.bottomRight(), v.bottomLeft()};
            rect.color = bg.bottom;
            picture.primitives.push_back(std::move(rect));
          }
        }
        captureRenderer(r, height, style, picture.primitives);
      }
    }
  });
  dropHiddenPrimitives(picture.primitives, 0, picture.width, picture.height);
  return picture;
}

void paintVectorPicture(QPainter& painter, const VectorPicture& picture, const QRectF& target) {
  if (picture.width <= 0 || picture.height <= 0) return;
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing, true);
  painter.setRenderHint(QPainter::TextAntialiasing, true);
  painter.translate(target.topLeft());
  painter.scale(target.width() / picture.width, target.height() / picture.height);
  painter.setClipRect(QRectF(0, 0, picture.width, picture.height));
  for (const VectorBackground& bg : picture.backgrounds) {
    if (bg.top == bg.bottom) {
      painter.fillRect(bg.rect, bg.top);
    } else {
      QLinearGradient gradient(bg.rect.topLeft(), bg.rect.bottomLeft());
      gradient.setColorAt(0.0, bg.top);
      gradient.setColorAt(1.0, bg.bottom);
      painter.fillRect(bg.rect, gradient);
    }
  }
  // The pen and brush change only when they differ (a PDF writes each change).
  std::optional<QPen> pen;
  std::optional<QBrush> brush;
  const auto use = [&](const QPen& p, const QBrush& b) {
    if (!pen || *pen != p) painter.setPen(*(pen = p));
    if (!brush || *brush != b) painter.setBrush(*(brush = b));
  };
  const std::vector<VectorPrimitive>& primitives = picture.primitives;
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    const VectorPrimitive& p = primitives[i];
    switch (p.kind) {
      case VectorPrimitive::Kind::Polygon: {
        // An opaque face is outlined in its own colour: antialiased neighbours would
        // otherwise let the background show through their shared edge.
        use(p.color.alpha() == 255 ? QPen(p.color, 0.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin) : QPen(Qt::NoPen),
            QBrush(p.color));
        // Consecutive faces of the same colour as one path (all counter-clockwise: their union).
        QPainterPath path;
        path.setFillRule(Qt::WindingFill);
        std::size_t j = i;
        for (; j < primitives.size() && primitives[j].kind == VectorPrimitive::Kind::Polygon &&
               primitives[j].color == p.color;
             ++j)
          path.addPolygon(QPolygonF(QList<QPointF>(primitives[j].points.begin(), primitives[j].points.end())));
        painter.drawPath(path);
        i = j - 1;
        break;
      }
      case VectorPrimitive::Kind::Polyline:
        use(QPen(p.color, p.line_width_px, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin), QBrush(Qt::NoBrush));
        painter.drawPolyline(p.points.data(), static_cast<int>(p.points.size()));
        break;
      case VectorPrimitive::Kind::Text: {
        if (p.points.empty()) break;
        const QFont font = vectorFont(p, painter.device());
        painter.setFont(font);
        use(QPen(p.color), QBrush(Qt::NoBrush));
        const double advance = QFontMetricsF(font, painter.device()).horizontalAdvance(p.text);
        double x = p.points.front().x();
        if (p.align == VectorPrimitive::Align::Center) x -= 0.5 * advance;
        if (p.align == VectorPrimitive::Align::Right) x -= advance;
        painter.drawText(QPointF(x, p.points.front().y()), p.text);
        break;
      }
    }
  }
  painter.restore();
}

}  // namespace rotlab::ui
