#pragma once
// Plane geometry of a picture's primitives (pixels): what a primitive paints, as an outline,
// and whether an outline is convex.

#include "vector/vector_picture.hpp"

#include <QPointF>

#include <vector>

namespace rotlab::ui {

/// The outline a polygon or a two-point line paints: the polygon's points, or the line's
/// rectangle half its width wider on every side (round caps included). Empty for texts and
/// longer polylines.
std::vector<QPointF> paintedOutline(const VectorPrimitive& primitive);

/// Whether the points, in order, make a convex outline of some area.
bool isConvex(const std::vector<QPointF>& outline);

}  // namespace rotlab::ui
