#pragma once
// A renderer's texts as vector primitives (vector_picture.hpp): one Text primitive per line, in
// the box VTK draws the text in, with its font, colour (the print theme's on paper) and, on
// screen, VTK's one-pixel shadow.

#include "vector/vector_picture.hpp"

#include <vector>

class vtkRenderer;
class vtkTextActor;
class vtkTextProperty;

namespace rotlab::ui {

/// A box in VTK's display pixels (origin bottom left).
struct DisplayBox {
  double x0, x1, y0, y1;
};

/// The DPI texts are drawn at in the renderer's window (72 without a window).
double dpiOf(vtkRenderer* renderer);

/// Appends the lines of `input` (split at '\n'), drawn with `tp` in `box`, to `out` in picture
/// pixels (y down) of a window `window_height` pixels high. A one-point box (x0 == x1,
/// y0 == y1) is an anchor: the text is justified about it.
void appendTextLines(const char* input, vtkTextProperty* tp, const DisplayBox& box, double dpi, int window_height,
                     const VectorStyle& style, std::vector<VectorPrimitive>& out);

/// A renderer's viewport in display pixels.
struct DisplayViewport {
  int x, y, width, height;
};

/// A 2D text actor's lines where VTK draws them; none when its label layout moved it out of
/// the viewport.
void appendTextActorLines(vtkTextActor* text, vtkRenderer* renderer, const DisplayViewport& viewport, int window_height,
                          const VectorStyle& style, std::vector<VectorPrimitive>& out);

}  // namespace rotlab::ui
