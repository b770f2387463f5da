// Shoemake's arcball and the ray geometry of the panes' direct manipulation (arcball.hpp).

#include <rotlab/arcball.hpp>

#include <rotlab/error.hpp>

#include "ray_math.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace rotlab {
using detail::finite;
using detail::unitOrThrow;

Vec3 arcballPoint(double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y)) throw InputError("arcball point has a NaN or infinite coordinate");
  const double r2 = x * x + y * y;
  if (r2 <= 1.0) return {x, y, std::sqrt(1.0 - r2)};
  const double r = std::sqrt(r2);
  return {x / r, y / r, 0.0};
}

Vec3 constrainToAxis(const Vec3& point, const Vec3& axis) {
  const Vec3 u = unitOrThrow(axis, "constraint axis");
  if (!finite(point)) throw InputError("arcball point has a NaN or infinite component");
  Vec3 on_plane = point - glm::dot(u, point) * u;
  const double n = glm::length(on_plane);
  if (n > 1e-12) {
    if (on_plane.z < 0.0) on_plane = -on_plane;
    return on_plane / n;
  }
  if (u.z >= 1.0) return {1.0, 0.0, 0.0};
  // u has z < 1, so (x, y) != 0 for the unit vector u.
  return glm::normalize(Vec3(-u.y, u.x, 0.0));
}

Rotation arcballRotation(const Vec3& from, const Vec3& to) {
  const Vec3 a = unitOrThrow(from, "arcball start point");
  const Vec3 b = unitOrThrow(to, "arcball end point");
  const Vec3 c = glm::cross(a, b);
  return Rotation::fromQuaternion(Quaternion::fromWxyz(glm::dot(a, b), c.x, c.y, c.z));
}

Rotation rotationInFrame(const Rotation& a, const Mat3& world_to_frame) {
  const Quaternion& q = a.quaternion();
  // c^T a c turns about c^T u by the same angle: the vector part maps like a vector.
  const Vec3 v = glm::transpose(world_to_frame) * q.vector();
  return Rotation::fromQuaternion(Quaternion::fromScalarVector(q.w, v));
}

double signedAngleAboutRad(const Vec3& from, const Vec3& to, const Vec3& axis) {
  const Vec3 u = unitOrThrow(axis, "rotation axis");
  if (!finite(from) || !finite(to)) throw InputError("angle vectors have a NaN or infinite component");
  const Vec3 f = from - glm::dot(u, from) * u;
  const Vec3 t = to - glm::dot(u, to) * u;
  if (!(glm::length(f) > 0.0) || !(glm::length(t) > 0.0)) return 0.0;
  return std::atan2(glm::dot(u, glm::cross(f, t)), glm::dot(f, t));
}

int nearestAxisIndex(const Vec3& direction, const std::array<Vec3, 3>& candidates) {
  const Vec3 d = unitOrThrow(direction, "direction");
  int best = 0;
  double best_cos = -1.0;
  for (int i = 0; i < 3; ++i) {
    const Vec3 c = unitOrThrow(candidates[static_cast<std::size_t>(i)], "candidate axis");
    const double cos_abs = std::abs(glm::dot(d, c));
    if (cos_abs > best_cos) {
      best_cos = cos_abs;
      best = i;
    }
  }
  return best;
}

std::optional<Vec3> raySphereHit(const Ray& ray, const Vec3& centre, double radius) {
  const auto roots = detail::raySphereRoots(ray, centre, radius);
  if (!roots) return std::nullopt;
  double t = roots->near_t;
  if (t < 0.0) t = roots->far_t;  // the origin is inside the sphere
  if (t < 0.0) return std::nullopt;
  return ray.origin + t * roots->direction;
}

Vec3 spherePointUnderRay(const Ray& ray, const Vec3& centre, double radius) {
  if (!(radius > 0.0) || !std::isfinite(radius)) throw InputError("sphere radius must be finite and > 0");
  if (auto hit = raySphereHit(ray, centre, radius)) return *hit;
  const Vec3 d = unitOrThrow(ray.direction, "ray direction");
  // The ray's point nearest the centre, then onto the sphere along the line from the centre.
  const double t = std::max(0.0, glm::dot(d, centre - ray.origin));
  const Vec3 nearest = ray.origin + t * d;
  const Vec3 out = nearest - centre;
  const double n = glm::length(out);
  if (!(n > 0.0)) return centre + radius * Vec3(1.0, 0.0, 0.0);  // unreachable for a miss
  return centre + (radius / n) * out;
}

std::optional<Vec3> rayPlaneHit(const Ray& ray, const Vec3& point, const Vec3& normal) {
  const Vec3 d = unitOrThrow(ray.direction, "ray direction");
  const Vec3 n = unitOrThrow(normal, "plane normal");
  const double cos_angle = glm::dot(d, n);
  if (std::abs(cos_angle) < 1e-9) return std::nullopt;
  const double t = glm::dot(point - ray.origin, n) / cos_angle;
  if (t < 0.0) return std::nullopt;
  return ray.origin + t * d;
}

}  // namespace rotlab
