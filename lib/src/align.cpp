#include <rotlab/align.hpp>
#include <rotlab/axis_angle.hpp>

#include <algorithm>
#include <cmath>

namespace rotlab {

Vec3 unitDirection(const Vec3& v, const char* which) {
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
    throw InputError(std::string(which) + " vector has a NaN or infinite component");
  const double n = std::hypot(v.x, v.y, v.z);
  if (!(n > 0.0)) throw InputError(std::string(which) + " vector is the zero vector; expected a direction");
  // |v| overflows for components near the top of the range, and keeps few bits for subnormal
  // ones: the direction of v scaled by its largest component does neither.
  if (!std::isfinite(n) || n < 0x1p-900) return glm::normalize(v / std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}));
  return v / n;
}

namespace {

// a*b - c*d to within one rounding (Kahan's compensated difference of products): the cross
// product of nearly (anti)parallel vectors is such a cancelling difference.
double differenceOfProducts(double a, double b, double c, double d) {
  const double cd = c * d;
  const double error = std::fma(-c, d, cd);
  return std::fma(a, b, -cd) + error;
}

Vec3 accurateCross(const Vec3& a, const Vec3& b) {
  return {differenceOfProducts(a.y, b.z, a.z, b.y), differenceOfProducts(a.z, b.x, a.x, b.z),
          differenceOfProducts(a.x, b.y, a.y, b.x)};
}

}  // namespace

constexpr double kParallelSinThreshold = 4.0 * 2.220446049250313e-16;  // 4 eps

Quaternion rotationBetween(const Vec3& from, const Vec3& to) { return alignVectors(from, to).rotation; }

VectorAlignment alignVectors(const Vec3& from, const Vec3& to) {
  const Vec3 a = unitDirection(from, "from"), b = unitDirection(to, "to");
  const Vec3 c = accurateCross(a, b);
  const double sin_angle = std::hypot(c.x, c.y, c.z);
  const double cos_angle = glm::dot(a, b);
  // Below a few ulps the cross product of the normalized vectors is rounding noise (a and -3a
  // normalize to directions one ulp apart), so its direction means nothing: treat the inputs
  // as exactly parallel or antiparallel. The rotation then errs by at most that angle.
  if (sin_angle <= kParallelSinThreshold) {
    if (cos_angle > 0.0) return {Quaternion::identity(), false};  // parallel
    // Antiparallel: any axis perpendicular to a works; take s of eq. (13)-(14).
    return {Quaternion::pure(completeToBasis(a).s).canonical(), true};  // 180 deg: (0, axis)
  }
  // The angle from atan2 (accurate at both ends, unlike acos of the dot product) about the
  // unit normal of the plane of a and b; eq. (34) with the half angle.
  const double angle = std::atan2(sin_angle, cos_angle);
  return {Quaternion::fromAxisAngle(c / sin_angle, angle).canonical(), false};
}

}  // namespace rotlab
