#include <rotlab/align.hpp>
#include <rotlab/axis_angle.hpp>

#include <cmath>

namespace rotlab {

namespace {
Vec3 unitVector(const Vec3& v, const char* which) {
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
    throw InputError(std::string(which) + " vector has a NaN or infinite component");
  const double n = std::hypot(v.x, v.y, v.z);
  if (!(n > 0.0)) throw InputError(std::string(which) + " vector is the zero vector; expected a direction");
  return v / n;
}
}  // namespace

Quaternion rotationBetween(const Vec3& from, const Vec3& to) {
  const Vec3 a = unitVector(from, "from"), b = unitVector(to, "to");
  const Vec3 sum = a + b;
  const double sum_length = std::hypot(sum.x, sum.y, sum.z);
  if (sum_length <= 1e-12) {
    // Antiparallel: any axis perpendicular to a works; take s of eq. (13)-(14).
    const Vec3 axis = completeToBasis(a).s;
    return Quaternion::pure(axis).canonical();  // 180 deg: (0, axis)
  }
  // h halves the angle between a and b; the rotation by 2*angle(a,h) about a x h takes a to b,
  // and its quaternion is (cos, sin * axis) = (a.h, a x h) exactly (eq. 34).
  const Vec3 h = sum / sum_length;
  const Vec3 c = glm::cross(a, h);
  return Quaternion::fromScalarVector(glm::dot(a, h), c).normalized().canonical();
}

}  // namespace rotlab
