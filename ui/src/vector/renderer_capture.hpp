#pragma once
// One VTK renderer's picture as flat vector primitives (vector_picture.hpp): every visible
// actor's triangles, polygons, lines and points taken from its polydata, put into eye
// coordinates with the renderer's active camera, flat-shaded with the renderer's lights as
// VTK's Phong does (ambient + diffuse + specular with the mean of the face's vertex normals,
// two-sided), the far side of opaque closed surfaces left out, ordered back to front by a BSP
// tree (depth_order.hpp), then projected and clipped to the near plane and the viewport.
// Texts follow the 3D content, as VTK draws 2D actors, in the boxes VTK draws them in
// (text_capture.hpp).

#include "vector/vector_picture.hpp"

#include <rotlab/types.hpp>

#include <QColor>
#include <QRectF>

#include <vector>

class vtkRenderer;

namespace rotlab::ui {

/// The renderer's viewport in picture pixels (y down) of a window `window_height` pixels high.
QRectF viewportInPicture(vtkRenderer* renderer, int window_height);

/// An RGB colour (0-1, clamped) with an opacity.
QColor colorFromRgb(const Vec3& rgb, double alpha = 1.0);

/// Print theme: light, unsaturated colours (white texts, grey grids) turn dark; vivid colours
/// keep their hue and are darkened just enough to show on white.
QColor forPaper(const QColor& c);

/// Appends the renderer's primitives (3D content back to front, then its texts) to `out`.
void captureRenderer(vtkRenderer* renderer, int window_height, const VectorStyle& style,
                     std::vector<VectorPrimitive>& out);

}  // namespace rotlab::ui
