// A renderer's texts as vector primitives (text_capture.hpp).

#include "vector/text_capture.hpp"

#include "vector/renderer_capture.hpp"

#include <rotlab/types.hpp>

#include <QStringList>

#include <vtkCoordinate.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <glm/gtc/type_ptr.hpp>

namespace rotlab::ui {

double dpiOf(vtkRenderer* renderer) {
  vtkRenderWindow* window = renderer->GetRenderWindow();
  return window != nullptr ? window->GetDPI() : 72.0;
}

void appendTextLines(const char* input, vtkTextProperty* tp, const DisplayBox& box, double dpi, int window_height,
                     const VectorStyle& style, std::vector<VectorPrimitive>& out) {
  if (input == nullptr || *input == '\0') return;
  const QStringList lines = QString::fromUtf8(input).split(QLatin1Char('\n'));
  const double dpi_scale = dpi / 72.0;
  const double own_px = tp->GetFontSize() * dpi_scale;
  const double font_px = style.font_size_px > 0.0 ? style.font_size_px : own_px;
  // Picture coordinates: y down.
  const double top = window_height - box.y1, bottom = window_height - box.y0;
  const double n = static_cast<double>(lines.size());
  double line_height = style.font_size_px > 0.0 ? font_px * tp->GetLineSpacing() * 1.15 : (bottom - top) / n;
  double first_top = top;
  if (style.font_size_px > 0.0) {
    const double total = line_height * n;
    switch (tp->GetVerticalJustification()) {
      case VTK_TEXT_TOP: first_top = top; break;
      case VTK_TEXT_BOTTOM: first_top = bottom - total; break;
      default: first_top = 0.5 * (top + bottom) - 0.5 * total; break;
    }
  }
  VectorPrimitive::Align align = VectorPrimitive::Align::Left;
  double x = box.x0;
  if (tp->GetJustification() == VTK_TEXT_CENTERED) {
    align = VectorPrimitive::Align::Center;
    x = 0.5 * (box.x0 + box.x1);
  } else if (tp->GetJustification() == VTK_TEXT_RIGHT) {
    align = VectorPrimitive::Align::Right;
    x = box.x1;
  }
  Vec3 rgb{};
  tp->GetColor(glm::value_ptr(rgb));
  QColor color = colorFromRgb(rgb, tp->GetOpacity());
  if (style.theme == FigureTheme::Print) color = forPaper(color);
  const bool shadow = tp->GetShadow() != 0 && style.theme == FigureTheme::Screen;
  for (qsizetype i = 0; i < lines.size(); ++i) {
    if (lines[i].isEmpty()) continue;
    // The baseline a little below the middle of the line (measured against VTK's FreeType text).
    const double baseline = first_top + line_height * static_cast<double>(i) + 0.5 * line_height + 0.22 * font_px;
    VectorPrimitive prim;
    prim.kind = VectorPrimitive::Kind::Text;
    prim.text = lines[i];
    prim.font_size_px = font_px;
    prim.bold = tp->GetBold() != 0;
    prim.italic = tp->GetItalic() != 0;
    prim.align = align;
    if (shadow) {  // VTK's shadow: one pixel right and down, black or white by the text's lightness
      VectorPrimitive s = prim;
      s.points = {QPointF(x + 1.0, baseline + 1.0)};
      Vec3 sc{};
      tp->GetShadowColor(glm::value_ptr(sc));
      s.color = colorFromRgb(sc, tp->GetOpacity());
      out.push_back(std::move(s));
    }
    prim.points = {QPointF(x, baseline)};
    prim.color = color;
    out.push_back(std::move(prim));
  }
}

void appendTextActorLines(vtkTextActor* text, vtkRenderer* renderer, const DisplayViewport& viewport, int window_height,
                          const VectorStyle& style, std::vector<VectorPrimitive>& out) {
  if (text->GetInput() == nullptr || *text->GetInput() == '\0') return;
  double relative[4];
  text->GetBoundingBox(renderer, relative);
  const double* at = text->GetActualPositionCoordinate()->GetComputedDoubleDisplayValue(renderer);
  const DisplayBox box{at[0] + relative[0], at[0] + relative[1], at[1] + relative[2], at[1] + relative[3]};
  // A label its layout moved out of the viewport is not drawn.
  const double cx = 0.5 * (box.x0 + box.x1), cy = 0.5 * (box.y0 + box.y1);
  if (cx < viewport.x || cx > viewport.x + viewport.width || cy < viewport.y || cy > viewport.y + viewport.height) return;
  appendTextLines(text->GetInput(), text->GetTextProperty(), box, dpiOf(renderer), window_height, style, out);
}

}  // namespace rotlab::ui
