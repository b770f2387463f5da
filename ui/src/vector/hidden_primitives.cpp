#include "vector/hidden_primitives.hpp"

#include "vector/picture_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace rotlab::ui {

namespace {

constexpr int kCellsPerPixel = 4;

// A convex outline in grid cells as its edges' lines: inside where every signed distance >= 0.
class ConvexOutline {
 public:
  // False when the points do not make a convex outline of some area (then it neither covers
  // nor is tested: it is kept).
  bool set(const std::vector<QPointF>& points) {
    edges_.clear();
    if (!isConvex(points)) return false;
    lo_x_ = lo_y_ = 1e300;
    hi_x_ = hi_y_ = -1e300;
    const std::size_t n = points.size();
    double area2 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const QPointF a = points[i] * kCellsPerPixel, b = points[(i + 1) % n] * kCellsPerPixel;
      area2 += a.x() * b.y() - b.x() * a.y();
      lo_x_ = std::min(lo_x_, a.x()), hi_x_ = std::max(hi_x_, a.x());
      lo_y_ = std::min(lo_y_, a.y()), hi_y_ = std::max(hi_y_, a.y());
    }
    const double orientation = area2 > 0.0 ? 1.0 : -1.0;
    for (std::size_t i = 0; i < n; ++i) {
      const QPointF a = points[i] * kCellsPerPixel, b = points[(i + 1) % n] * kCellsPerPixel;
      const double length = std::hypot(b.x() - a.x(), b.y() - a.y());
      if (length < 1e-12) continue;
      // distance(p) = nx * px + ny * py + c, positive inside
      const double nx = -(b.y() - a.y()) / length * orientation, ny = (b.x() - a.x()) / length * orientation;
      edges_.push_back({nx, ny, -(nx * a.x() + ny * a.y())});
    }
    return edges_.size() >= 3;
  }

  // The least signed distance of a cell centre to the edges' lines (>= 0: inside).
  double inside(double x, double y) const {
    double least = 1e300;
    for (const Edge& e : edges_) least = std::min(least, e.nx * x + e.ny * y + e.c);
    return least;
  }

  double loX() const { return lo_x_; }
  double hiX() const { return hi_x_; }
  double loY() const { return lo_y_; }
  double hiY() const { return hi_y_; }

 private:
  struct Edge {
    double nx, ny, c;
  };
  std::vector<Edge> edges_;
  double lo_x_ = 0, hi_x_ = 0, lo_y_ = 0, hi_y_ = 0;
};

}  // namespace

void dropHiddenPrimitives(std::vector<VectorPrimitive>& primitives, std::size_t begin, int width, int height) {
  if (width <= 0 || height <= 0 || begin >= primitives.size()) return;
  const int grid_w = width * kCellsPerPixel, grid_h = height * kCellsPerPixel;
  // Opaque coverage sampled at the cells' corners and centres; a cell is covered when all five
  // of its samples are (so the union of a mesh's faces covers the cells along their seams).
  const std::size_t corner_row = static_cast<std::size_t>(grid_w) + 1;
  std::vector<std::uint8_t> corner(corner_row * (static_cast<std::size_t>(grid_h) + 1), 0);
  std::vector<std::uint8_t> centre(static_cast<std::size_t>(grid_w) * static_cast<std::size_t>(grid_h), 0);
  const auto cellCovered = [&](int x, int y) {
    const std::size_t c = static_cast<std::size_t>(y) * corner_row + static_cast<std::size_t>(x);
    return centre[static_cast<std::size_t>(y) * static_cast<std::size_t>(grid_w) + static_cast<std::size_t>(x)] != 0 &&
           corner[c] != 0 && corner[c + 1] != 0 && corner[c + corner_row] != 0 && corner[c + corner_row + 1] != 0;
  };
  // A primitive is tested on every cell whose centre is within half a pixel (its antialiased
  // edge and the outline opaque faces get) plus half a cell's diagonal of it.
  const double reach = 0.5 * kCellsPerPixel + 0.5 * std::sqrt(2.0);
  std::vector<bool> hidden(primitives.size(), false);
  ConvexOutline outline;
  for (std::size_t i = primitives.size(); i-- > begin;) {
    const VectorPrimitive& p = primitives[i];
    if (p.kind == VectorPrimitive::Kind::Text) continue;
    const bool is_line = p.kind == VectorPrimitive::Kind::Polyline;
    if (is_line && p.points.size() != 2) continue;
    if (!outline.set(paintedOutline(p))) continue;
    const int x0 = std::clamp(static_cast<int>(std::floor(outline.loX() - reach)), 0, grid_w - 1);
    const int x1 = std::clamp(static_cast<int>(std::ceil(outline.hiX() + reach)), 0, grid_w - 1);
    const int y0 = std::clamp(static_cast<int>(std::floor(outline.loY() - reach)), 0, grid_h - 1);
    const int y1 = std::clamp(static_cast<int>(std::ceil(outline.hiY() + reach)), 0, grid_h - 1);
    bool shows = false;
    for (int y = y0; y <= y1 && !shows; ++y)
      for (int x = x0; x <= x1 && !shows; ++x)
        shows = !cellCovered(x, y) && outline.inside(x + 0.5, y + 0.5) >= -reach;
    if (!shows) {
      hidden[i] = true;
      continue;
    }
    if (is_line || p.color.alpha() != 255) continue;  // only opaque faces hide what lies behind
    for (int y = y0; y <= y1 + 1; ++y)
      for (int x = x0; x <= x1 + 1; ++x) {
        if (outline.inside(x, y) >= 0.0) corner[static_cast<std::size_t>(y) * corner_row + static_cast<std::size_t>(x)] = 1;
        if (x <= x1 && y <= y1 && outline.inside(x + 0.5, y + 0.5) >= 0.0)
          centre[static_cast<std::size_t>(y) * static_cast<std::size_t>(grid_w) + static_cast<std::size_t>(x)] = 1;
      }
  }
  std::size_t kept = begin;
  for (std::size_t i = begin; i < primitives.size(); ++i) {
    if (hidden[i]) continue;
    if (kept != i) primitives[kept] = std::move(primitives[i]);
    ++kept;
  }
  primitives.resize(kept);
}

}  // namespace rotlab::ui
