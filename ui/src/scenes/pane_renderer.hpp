#pragma once
// The renderer every pane's scene draws with: VTK's OpenGL renderer, except that its gradient
// background is one quad kept from frame to frame. (VTK 9.1's vtkOpenGLRenderer::Clear builds
// a new 2D actor, mapper and polydata for the gradient on every frame: new buffers and a
// shader look-up each time, about a tenth of a pane's frame with Mesa's software renderer.)

#include <vtkSmartPointer.h>

class vtkRenderer;

namespace rotlab::ui::detail {

/// A new renderer for a scene (the gradient itself is switched on by styleRenderer).
vtkSmartPointer<vtkRenderer> makePaneRenderer();

}  // namespace rotlab::ui::detail
