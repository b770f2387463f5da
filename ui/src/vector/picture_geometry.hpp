#pragma once
// Plane geometry of a picture's primitives (pixels): what a primitive paints, as a convex
// outline, and whether two such outlines overlap.

#include "vector/vector_picture.hpp"

#include <QPointF>
#include <QRectF>

#include <vector>

namespace rotlab::ui {

/// The outline a polygon or a two-point line paints: the polygon's points, or the line's
/// rectangle half its width wider on every side (round caps included). Empty for texts and
/// longer polylines.
std::vector<QPointF> paintedOutline(const VectorPrimitive& primitive);

/// Whether the points, in order, make a convex outline of some area.
bool isConvex(const std::vector<QPointF>& outline);

/// Whether the insides of two convex outlines overlap (outlines that only touch along an edge
/// or at a corner do not), by the separating axis theorem.
bool convexInsidesOverlap(const std::vector<QPointF>& a, const std::vector<QPointF>& b);

/// The bounding box of the points.
QRectF boundsOf(const std::vector<QPointF>& points);

}  // namespace rotlab::ui
