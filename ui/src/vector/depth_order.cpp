#include "vector/depth_order.hpp"

#include "vector/depth_planes.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace rotlab::ui::depth {

using namespace detail;

std::vector<Primitive> backToFront(std::vector<Primitive> primitives, Projection projection, const ToPicture& to_picture,
                                   const FromPicture& from_picture) {
  double extent = 0.0;
  for (const Primitive& p : primitives)
    for (const Vec3& q : p.points) extent = std::max({extent, std::abs(q.x), std::abs(q.y), std::abs(q.z)});
  if (!(extent > 0.0) || !std::isfinite(extent)) extent = 1.0;
  const double tolerance = 1e-9 * extent;
  const double least_area2 = 1e-20 * extent * extent;  // twice a face's area, below which it draws nothing
  const auto drawsNothing = [&](const Primitive& p) {
    if (p.kind != Kind::Face) return p.points.empty();
    return p.points.size() < 3 || !(glm::length(newellNormal(p.points)) > least_area2);
  };
  primitives.erase(std::remove_if(primitives.begin(), primitives.end(), drawsNothing), primitives.end());

  // The tree's pieces carry the index of the primitive they come from in `look`. A face whose
  // corners are not in one plane (a bent quad) goes in as a fan of triangles: each face of
  // the tree must lie in its own plane.
  std::vector<Primitive> pieces;
  pieces.reserve(primitives.size());
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    const Primitive& p = primitives[i];
    if (p.kind == Kind::Face && p.points.size() > 3) {
      const Plane plane = planeOf(p);
      const bool planar = std::all_of(p.points.begin(), p.points.end(),
                                      [&](const Vec3& q) { return std::abs(plane.distance(q)) <= tolerance; });
      if (!planar) {
        for (std::size_t k = 1; k + 1 < p.points.size(); ++k) {
          Primitive triangle{Kind::Face, {p.points[0], p.points[k], p.points[k + 1]}, i, p.reach_px};
          if (!drawsNothing(triangle)) pieces.push_back(std::move(triangle));
        }
        continue;
      }
    }
    pieces.push_back({p.kind, p.points, i, p.reach_px});
  }

  // Everything in front of the eye: the depth sort; otherwise, or when it gives up, the tree.
  const bool in_front = std::all_of(pieces.begin(), pieces.end(), [&](const Primitive& p) {
    return std::all_of(p.points.begin(), p.points.end(), [&](const Vec3& q) { return q.z < -tolerance; });
  });
  if (in_front) {
    std::optional<std::vector<Primitive>> sorted = orderByDepthSort(pieces, projection, to_picture, from_picture, tolerance);
    if (sorted) {
      for (Primitive& p : *sorted) p.look = primitives[p.look].look;
      return std::move(*sorted);
    }
  }
  std::vector<Primitive> ordered = orderByTree(std::move(pieces), projection, tolerance);
  for (Primitive& p : ordered) p.look = primitives[p.look].look;
  return ordered;
}

}  // namespace rotlab::ui::depth
