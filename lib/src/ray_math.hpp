// The checks and the ray-sphere quadratic shared by arcball.cpp and drag_geometry.cpp
// (internal to the library).
#pragma once

#include <rotlab/arcball.hpp>
#include <rotlab/error.hpp>

#include <glm/geometric.hpp>

#include <cmath>
#include <optional>
#include <string>

namespace rotlab::detail {

inline bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

/// v / |v|; InputError naming `what` when v has a NaN or infinite component or is zero.
inline Vec3 unitOrThrow(const Vec3& v, const char* what) {
  if (!finite(v)) throw InputError(std::string(what) + " has a NaN or infinite component");
  const double n = glm::length(v);
  if (!(n > 0.0)) throw InputError(std::string(what) + " is the zero vector; expected a direction");
  return v / n;
}

/// The ray parameters where |o + t d - c| = r (d = the unit direction), nearer first; none
/// when the line misses the sphere.
struct RaySphereRoots {
  Vec3 direction;  // unit
  double near_t;
  double far_t;
};

inline std::optional<RaySphereRoots> raySphereRoots(const Ray& ray, const Vec3& centre, double radius) {
  const Vec3 d = unitOrThrow(ray.direction, "ray direction");
  // |o + t d - c|^2 = r^2 with |d| = 1: t^2 + 2 b t + (|o - c|^2 - r^2) = 0, b = d . (o - c).
  const Vec3 oc = ray.origin - centre;
  const double b = glm::dot(d, oc);
  const double c = glm::dot(oc, oc) - radius * radius;
  const double disc = b * b - c;
  if (disc < 0.0) return std::nullopt;
  const double root = std::sqrt(disc);
  return RaySphereRoots{d, -b - root, -b + root};
}

}  // namespace rotlab::detail
