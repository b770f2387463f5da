#include <rotlab/angle.hpp>
#include <rotlab/interpolation.hpp>
#include <rotlab/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace rotlab {

namespace {
void checkT(double t) {
  if (!std::isfinite(t)) throw InputError("interpolation parameter t is NaN or infinite");
}
}  // namespace

Quaternion slerpLecture(const Quaternion& q1_in, const Quaternion& q2_in, double t, ShortestPath shortest) {
  checkT(t);
  Quaternion q1 = q1_in.normalized();
  const Quaternion q2 = q2_in.normalized();
  if (shortest == ShortestPath::Yes && dot(q1, q2) < 0.0) q1 = -q1;
  // eq. (40): (q1 q2^-1)^t q2, with q^t = (cos(phi t), sin(phi t) u).
  return (q1 * q2.inverse()).normalized().pow(t) * q2;
}

Quaternion slerp(const Quaternion& q0_in, const Quaternion& q1_in, double t, ShortestPath shortest) {
  checkT(t);
  const Quaternion q0 = q0_in.normalized();
  Quaternion q1 = q1_in.normalized();
  double d = dot(q0, q1);
  if (shortest == ShortestPath::Yes && d < 0.0) {
    q1 = -q1;
    d = -d;
  }
  // The arc angle W from atan2 of |q0 - q1| and |q0 + q1|-type terms is more accurate than
  // acos(d) for nearly equal quaternions.
  const double omega = 2.0 * std::atan2((q0 - q1).norm(), (q0 + q1).norm());
  const double s = std::sin(omega);
  if (s < 1e-12 && omega > kPi / 2.0)
    throw InputError("slerp from q to -q without the shortest-path choice has no unique great circle");
  if (s < 1e-12) {
    // Nearly identical: fall back to nlerp, which agrees to rounding for small omega.
    return ((1.0 - t) * q0 + t * q1).normalized();
  }
  if (t < 0.0 || t > 1.0) {
    // Extrapolation: for large |t| the rounded angles (1 - t) W and t W no longer add up to W
    // and the formula below leaves the unit sphere; q0 (q0* q1)^t stays on it for every t.
    return q0 * (q0.conjugate() * q1).normalized().pow(t);
  }
  return (std::sin((1.0 - t) * omega) / s) * q0 + (std::sin(t * omega) / s) * q1;
}

Quaternion nlerp(const Quaternion& q0_in, const Quaternion& q1_in, double t, ShortestPath shortest) {
  checkT(t);
  const Quaternion q0 = q0_in.normalized();
  Quaternion q1 = q1_in.normalized();
  if (shortest == ShortestPath::Yes && dot(q0, q1) < 0.0) q1 = -q1;
  const Quaternion mix = (1.0 - t) * q0 + t * q1;
  if (!(mix.squaredNorm() > 1e-300)) throw InputError("nlerp of opposite quaternions at t = 0.5 is undefined");
  return mix.normalized();
}

EulerAnglesRad lerpEulerAngles(const EulerAnglesRad& a0_rad, const EulerAnglesRad& a1_rad, double t) {
  checkT(t);
  for (const EulerAnglesRad* a : {&a0_rad, &a1_rad})
    for (double v : *a)
      if (!std::isfinite(v)) throw InputError("Euler angle is NaN or infinite");
  return {(1.0 - t) * a0_rad[0] + t * a1_rad[0], (1.0 - t) * a0_rad[1] + t * a1_rad[1],
          (1.0 - t) * a0_rad[2] + t * a1_rad[2]};
}

LerpedMatrix lerpMatrices(const Mat3& r0, const Mat3& r1, double t) {
  checkT(t);
  for (const Mat3* m : {&r0, &r1})
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (!std::isfinite(at(*m, i, j))) throw InputError("matrix has a NaN or infinite entry");
  // eq. (39): alpha R1 + (1 - alpha) R2 is in general not in SO(3).
  const Mat3 m = (1.0 - t) * r0 + t * r1;
  return {m, orthogonalityError(m), determinant(m)};
}

double angularDistance(const Quaternion& a, const Quaternion& b) {
  const Quaternion d = b.normalized() * a.normalized().conjugate();
  return 2.0 * std::atan2(std::hypot(d.x, d.y, d.z), std::abs(d.w));
}

double angularDistance(const Mat3& a, const Mat3& b) {
  return angularDistance(matrixToQuaternion(a), matrixToQuaternion(b));
}

Vec3 angularVelocity(const Quaternion& q_prev, const Quaternion& q_next, double dt) {
  if (!(std::abs(dt) > 0.0) || !std::isfinite(dt)) throw InputError("angular velocity needs a non-zero finite time step");
  Quaternion d = (q_next.normalized() * q_prev.normalized().conjugate()).canonical();
  const Quaternion l = log(d);  // (0, phi u), rotation by 2 phi
  // 2 phi / dt component by component: 2/dt alone overflows for a subnormal dt (and 0 * inf
  // is NaN); a velocity beyond the double range is refused.
  const Vec3 omega(2.0 * l.x / dt, 2.0 * l.y / dt, 2.0 * l.z / dt);
  if (!std::isfinite(omega.x) || !std::isfinite(omega.y) || !std::isfinite(omega.z)) {
    std::ostringstream message;  // default precision: 1e-310, not to_string's 0.000000
    message << "time step " << dt << " is too small: the angular velocity is beyond the double range";
    throw InputError(message.str());
  }
  return omega;
}

QuaternionSpline::QuaternionSpline(std::vector<Quaternion> keys) : keys_(std::move(keys)) {
  if (keys_.empty()) throw InputError("a spline needs at least one keyframe");
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    keys_[i] = keys_[i].normalized();
    // Sign-align with the previous key so that every segment takes the shorter arc.
    if (i > 0 && dot(keys_[i], keys_[i - 1]) < 0.0) keys_[i] = -keys_[i];
  }
  const std::size_t n = keys_.size();
  controls_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    // End keys use themselves as the missing neighbour (zero tangent contribution).
    const Quaternion& prev = keys_[i == 0 ? 0 : i - 1];
    const Quaternion& next = keys_[i + 1 < n ? i + 1 : i];
    const Quaternion inv = keys_[i].conjugate();
    const Quaternion sum = log(inv * next) + log(inv * prev);
    controls_[i] = (keys_[i] * exp(-0.25 * sum)).normalized();
  }
}

Quaternion QuaternionSpline::evaluate(double u) const {
  checkT(u);
  const std::size_t n = keys_.size();
  if (n == 1) return keys_[0].canonical();
  const double max_u = static_cast<double>(n - 1);
  u = std::clamp(u, 0.0, max_u);
  std::size_t i = static_cast<std::size_t>(std::floor(u));
  if (i >= n - 1) i = n - 2;
  const double t = u - static_cast<double>(i);
  const Quaternion outer = slerp(keys_[i], keys_[i + 1], t, ShortestPath::No);
  const Quaternion inner = slerp(controls_[i], controls_[i + 1], t, ShortestPath::No);
  return slerp(outer, inner, 2.0 * t * (1.0 - t), ShortestPath::No).canonical();
}

}  // namespace rotlab
