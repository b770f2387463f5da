#include "vector/picture_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace rotlab::ui {

namespace {

double cross(const QPointF& a, const QPointF& b) { return a.x() * b.y() - a.y() * b.x(); }

// Whether an edge line of `edges_of` separates the two outlines (touching counts as apart).
bool someEdgeSeparates(const std::vector<QPointF>& edges_of, const std::vector<QPointF>& other) {
  constexpr double kTouching = 1e-6;  // px
  const std::size_t n = edges_of.size();
  for (std::size_t i = 0; i < n; ++i) {
    const QPointF a = edges_of[i], b = edges_of[(i + 1) % n];
    const QPointF axis(-(b.y() - a.y()), b.x() - a.x());
    const double length = std::hypot(axis.x(), axis.y());
    if (length < 1e-12) continue;
    double lo_a = 1e300, hi_a = -1e300, lo_b = 1e300, hi_b = -1e300;
    for (const QPointF& p : edges_of) {
      const double d = QPointF::dotProduct(p, axis) / length;
      lo_a = std::min(lo_a, d), hi_a = std::max(hi_a, d);
    }
    for (const QPointF& p : other) {
      const double d = QPointF::dotProduct(p, axis) / length;
      lo_b = std::min(lo_b, d), hi_b = std::max(hi_b, d);
    }
    if (hi_a <= lo_b + kTouching || hi_b <= lo_a + kTouching) return true;
  }
  return false;
}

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

bool convexInsidesOverlap(const std::vector<QPointF>& a, const std::vector<QPointF>& b) {
  return !someEdgeSeparates(a, b) && !someEdgeSeparates(b, a);
}

QRectF boundsOf(const std::vector<QPointF>& points) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const QPointF& q : points) x0 = std::min(x0, q.x()), y0 = std::min(y0, q.y()), x1 = std::max(x1, q.x()), y1 = std::max(y1, q.y());
  return points.empty() ? QRectF() : QRectF(QPointF(x0, y0), QPointF(x1, y1));
}

}  // namespace rotlab::ui
