#pragma once
// The two orderings behind depth::backToFront (depth_order.hpp) and the plane geometry they
// share. Internal to ui/src/vector.

#include "vector/depth_order.hpp"

#include <glm/geometric.hpp>

#include <optional>
#include <vector>

namespace rotlab::ui::depth::detail {

using Kind = Primitive::Kind;

// A plane dot(normal, x) + offset = 0 with a unit normal; "front" is where the normal points.
struct Plane {
  Vec3 normal{0.0};
  double offset = 0.0;
  double distance(const Vec3& p) const { return glm::dot(normal, p) + offset; }
};

// Newell's normal of a polygon: twice its area times its unit normal (exact for planar ones).
inline Vec3 newellNormal(const std::vector<Vec3>& points) {
  Vec3 n{0.0};
  for (std::size_t i = 0; i < points.size(); ++i) n += glm::cross(points[i], points[(i + 1) % points.size()]);
  return n;
}

inline Plane planeOf(const Primitive& face) {
  const Vec3 n = newellNormal(face.points);
  Vec3 centre{0.0};
  for (const Vec3& p : face.points) centre += p;
  centre *= 1.0 / static_cast<double>(face.points.size());
  Plane plane;
  plane.normal = n * (1.0 / glm::length(n));
  plane.offset = -glm::dot(plane.normal, centre);
  return plane;
}

// A primitive cut by a plane, given its points' signed distances and sides (+1, 0, -1): the
// piece on the front side and the piece on the back side (empty when too small to draw).
inline void cutAt(const Primitive& p, const std::vector<double>& distances, const std::vector<int>& sides, Primitive& front,
           Primitive& back) {
  front = {p.kind, {}, p.look, p.reach_px};
  back = {p.kind, {}, p.look, p.reach_px};
  const std::size_t n = p.points.size();
  const std::size_t edges = p.kind == Kind::Face ? n : n - 1;  // a segment is not closed
  for (std::size_t i = 0; i < n; ++i) {
    if (sides[i] >= 0) front.points.push_back(p.points[i]);
    if (sides[i] <= 0) back.points.push_back(p.points[i]);
    if (i >= edges) continue;
    const std::size_t j = (i + 1) % n;
    if (sides[i] * sides[j] < 0) {
      const double t = distances[i] / (distances[i] - distances[j]);
      const Vec3 cut = p.points[i] + (p.points[j] - p.points[i]) * t;
      front.points.push_back(cut);
      back.points.push_back(cut);
    }
  }
  const std::size_t least = p.kind == Kind::Face ? 3 : 2;
  if (front.points.size() < least) front.points.clear();
  if (back.points.size() < least) back.points.clear();
}

/// The BSP tree's order (always found): every face's plane cuts what crosses it.
std::vector<Primitive> orderByTree(std::vector<Primitive> pieces, Projection projection, double tolerance);

/// Newell, Newell and Sancha's depth sort, or nothing when it gives up (too much work, a
/// cycle it cannot open). Every point must lie in front of the eye.
std::optional<std::vector<Primitive>> orderByDepthSort(std::vector<Primitive> pieces, Projection projection,
                                                       const ToPicture& to_picture, const FromPicture& from_picture,
                                                       double tolerance);

}  // namespace rotlab::ui::depth::detail
