#include <rotlab/angle.hpp>
#include <rotlab/axis_angle.hpp>
#include <rotlab/matrix.hpp>

#include <algorithm>
#include <cmath>

namespace rotlab {

namespace {

Vec3 unitAxis(const Vec3& axis) {
  if (!std::isfinite(axis.x) || !std::isfinite(axis.y) || !std::isfinite(axis.z))
    throw InputError("rotation axis has a NaN or infinite component");
  const double n = std::hypot(axis.x, axis.y, axis.z);
  if (!(n > 0.0)) throw InputError("rotation axis is the zero vector; expected a non-zero axis");
  // |axis| overflows for components near the top of the range: its direction does not.
  if (!std::isfinite(n)) return glm::normalize(axis / std::max({std::abs(axis.x), std::abs(axis.y), std::abs(axis.z)}));
  return axis / n;
}

void checkAngle(double angle_rad) {
  if (!std::isfinite(angle_rad)) throw InputError("rotation angle is NaN or infinite");
}

}  // namespace

Mat3 axisAngleToMatrixRodrigues(const Vec3& axis, double angle_rad) {
  const Vec3 n = unitAxis(axis);
  checkAngle(angle_rad);
  const double s = std::sin(angle_rad), c = std::cos(angle_rad), t = 1.0 - c;
  // R = I + sin(a) K + (1 - cos(a)) K^2 = c I + s K + t n n^T.
  return matrixFromRows({c + t * n.x * n.x, t * n.x * n.y - s * n.z, t * n.x * n.z + s * n.y,
                         t * n.x * n.y + s * n.z, c + t * n.y * n.y, t * n.y * n.z - s * n.x,
                         t * n.x * n.z - s * n.y, t * n.y * n.z + s * n.x, c + t * n.z * n.z});
}

OrthonormalBasis completeToBasis(const Vec3& direction) {
  const Vec3 r = unitAxis(direction);
  const double ax = std::abs(r.x), ay = std::abs(r.y), az = std::abs(r.z);
  // eq. (13) with <= so that ties select the first smallest component (x, then y, then z).
  int zeroed;
  Vec3 s_tilde;
  if (ax <= ay && ax <= az) {
    zeroed = 0;
    s_tilde = Vec3(0.0, -r.z, r.y);
  } else if (ay <= az) {
    zeroed = 1;
    s_tilde = Vec3(-r.z, 0.0, r.x);
  } else {
    zeroed = 2;
    s_tilde = Vec3(-r.y, r.x, 0.0);
  }
  const Vec3 s = s_tilde / std::hypot(s_tilde.x, s_tilde.y, s_tilde.z);  // eq. (14)
  const Vec3 t = glm::cross(r, s);                                         // eq. (15)
  return {r, s, t, zeroed};
}

Mat3 axisAngleToMatrixBasis(const Vec3& axis, double angle_rad) {
  checkAngle(angle_rad);
  const OrthonormalBasis b = completeToBasis(axis);
  const Mat3 m(b.r, b.s, b.t);  // GLM's constructor takes columns: M = (r s t), eq. (11)
  // eq. (12) corrected: M maps rst- to xyz-coordinates, so R = M Rx(a) M^T.
  return m * rotationX(angle_rad) * glm::transpose(m);
}

AxisAngle quaternionToAxisAngle(const Quaternion& q_in) {
  const Quaternion q = q_in.normalized().canonical();  // w >= 0 -> angle in [0, pi]
  const double n = std::hypot(q.x, q.y, q.z);
  if (n == 0.0) return {Vec3(1.0, 0.0, 0.0), 0.0};  // identity: axis defined as x
  Vec3 axis(q.x / n, q.y / n, q.z / n);
  const double angle = 2.0 * std::atan2(n, q.w);  // not acos(w): accurate near 0 and pi
  // At exactly pi (w == 0) canonical() already made the first non-zero component positive.
  return {axis, angle};
}

AxisAngle matrixToAxisAngle(const Mat3& r) { return quaternionToAxisAngle(matrixToQuaternion(r)); }

Quaternion rotationVectorToQuaternion(const Vec3& rotvec_rad) {
  if (!std::isfinite(rotvec_rad.x) || !std::isfinite(rotvec_rad.y) || !std::isfinite(rotvec_rad.z))
    throw InputError("rotation vector has a NaN or infinite component");
  const double angle = std::hypot(rotvec_rad.x, rotvec_rad.y, rotvec_rad.z);
  if (!std::isfinite(angle))
    throw InputError("rotation vector is too long: its length (the angle) is beyond the double range");
  const double half = 0.5 * angle;
  // sin(angle/2)/angle; below 1e-4 rad its Taylor series 1/2 - angle^2/48 (+ angle^4/3840) is
  // exact to rounding while the quotient would lose digits (and be 0/0 at the identity).
  const double k = angle < 1e-4 ? 0.5 - angle * angle / 48.0 + angle * angle * angle * angle / 3840.0
                                : std::sin(half) / angle;
  return Quaternion{std::cos(half), k * rotvec_rad.x, k * rotvec_rad.y, k * rotvec_rad.z}.canonical();
}

Vec3 quaternionToRotationVector(const Quaternion& q_in) {
  const Quaternion q = q_in.normalized().canonical();
  const double n = std::hypot(q.x, q.y, q.z);
  // angle / sin(angle/2) = 2 atan2(n, w) / n; for tiny n its series 2/w (1 + n^2/(3w^2)...)
  // avoids 0/0 (w is then ~1).
  const double f = n < 1e-8 ? 2.0 / q.w : 2.0 * std::atan2(n, q.w) / n;
  return {f * q.x, f * q.y, f * q.z};
}

}  // namespace rotlab
