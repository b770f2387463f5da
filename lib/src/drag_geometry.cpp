#include <rotlab/drag_geometry.hpp>

#include "ray_math.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotlab {

using detail::unitOrThrow;

double angleAlongScreenTangentRad(const Vec2& motion_px, const Vec2& velocity_px_per_rad) {
  const double speed2 = glm::dot(velocity_px_per_rad, velocity_px_per_rad);
  if (!(speed2 > 0.0)) return 0.0;
  return glm::dot(motion_px, velocity_px_per_rad) / speed2;
}

SphereSide sphereSideSeenFrom(const Vec3& eye, const Vec3& point, const Vec3& centre, double radius) {
  return glm::dot(point - centre, eye - centre) >= radius * radius ? SphereSide::Near : SphereSide::Far;
}

std::optional<Vec3> raySphereExitHit(const Ray& ray, const Vec3& centre, double radius) {
  const auto roots = detail::raySphereRoots(ray, centre, radius);
  if (!roots || roots->far_t < 0.0) return std::nullopt;
  return ray.origin + roots->far_t * roots->direction;
}

Vec3 nearestSilhouettePoint(const Vec3& eye, const Vec3& direction, const Vec3& centre, double radius,
                            const Vec3& fallback_up) {
  if (!(radius > 0.0)) throw InputError("the sphere's radius must be positive");
  const Vec3 u = unitOrThrow(direction, "ray direction");
  const Vec3 v = eye - centre;
  const double d2 = glm::dot(v, v);
  if (!(d2 > radius * radius)) throw InputError("the eye must lie outside the sphere to see its silhouette");
  const Vec3 axis = -v / std::sqrt(d2);  // from the eye towards the centre
  const Vec3 silhouette_centre = centre + (radius * radius / d2) * v;
  const double silhouette_radius = radius * std::sqrt(1.0 - radius * radius / d2);
  Vec3 w = u - glm::dot(u, axis) * axis;
  if (glm::length(w) < 1e-12) {
    w = fallback_up - glm::dot(fallback_up, axis) * axis;
    if (glm::length(w) < 1e-12) {  // up along the axis too: any perpendicular
      const Vec3 other = std::abs(axis.x) < 0.9 ? Vec3(1.0, 0.0, 0.0) : Vec3(0.0, 1.0, 0.0);
      w = glm::cross(axis, other);
    }
  }
  return silhouette_centre + silhouette_radius * glm::normalize(w);
}

Vec3 spherePointUnderRayOnSide(const Ray& ray, const Vec3& eye, const Vec3& centre, double radius,
                               SphereSide side) {
  if (const auto hit = side == SphereSide::Near ? raySphereHit(ray, centre, radius)
                                                : raySphereExitHit(ray, centre, radius))
    return *hit;
  return nearestSilhouettePoint(eye, ray.direction, centre, radius);
}

PolylineHit nearestOnPolyline(const Vec2& point_px, const std::vector<Vec2>& vertices_px, bool closed) {
  const std::size_t n = vertices_px.size();
  if (n < 2) throw InputError("a polyline needs at least two vertices");
  PolylineHit best;
  best.distance_px = std::numeric_limits<double>::infinity();
  const std::size_t segments = closed ? n : n - 1;
  for (std::size_t i = 0; i < segments; ++i) {
    const Vec2 a = vertices_px[i], b = vertices_px[(i + 1) % n];
    const Vec2 ab = b - a;
    const double length2 = glm::dot(ab, ab);
    const double t = length2 > 0.0 ? std::clamp(glm::dot(point_px - a, ab) / length2, 0.0, 1.0) : 0.0;
    const double distance = glm::length(point_px - (a + t * ab));
    if (distance < best.distance_px) best = {distance, i, t};
  }
  return best;
}

}  // namespace rotlab
