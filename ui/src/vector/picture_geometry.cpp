#include "vector/picture_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace rotlab::ui {

namespace {

double cross(const QPointF& a, const QPointF& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

std::vector<QPointF> paintedOutline(const VectorPrimitive& primitive) {
  switch (primitive.kind) {
    case VectorPrimitive::Kind::Polygon: return primitive.points;
    case VectorPrimitive::Kind::Polyline: {
      if (primitive.points.size() != 2) return {};
      const QPointF a = primitive.points[0], b = primitive.points[1];
      const double half = 0.5 * std::max(primitive.line_width_px, 1.0);
      QPointF along = b - a;
      const double length = std::hypot(along.x(), along.y());
      along = length > 1e-12 ? along / length * half : QPointF(half, 0.0);
      const QPointF across(-along.y(), along.x());
      return {a - along - across, b + along - across, b + along + across, a - along + across};
    }
    case VectorPrimitive::Kind::Text: return {};
  }
  return {};
}

bool isConvex(const std::vector<QPointF>& outline) {
  const std::size_t n = outline.size();
  if (n < 3) return false;
  double area2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) area2 += cross(outline[i], outline[(i + 1) % n]);
  if (!(std::abs(area2) > 1e-9)) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const QPointF a = outline[i], b = outline[(i + 1) % n], c = outline[(i + 2) % n];
    if (cross(b - a, c - b) * area2 < -1e-9) return false;
  }
  return true;
}

}  // namespace rotlab::ui
