#include <rotlab/angle.hpp>
#include <rotlab/interpolation.hpp>
#include <rotlab/matrix.hpp>
#include <rotlab/rotation.hpp>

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

namespace {

// Two doubles, one SSE2 (or NEON) register: slerp's four-component sums and products and its
// two polynomials take about half the instructions (a loop of slerps is bound by their number).
using Lanes = double __attribute__((vector_size(16)));

// sin and cos of x in [0, pi/2] without a call into libm: fdlibm's kernels (polynomials of
// degree 13 and 14, Sun Microsystems 1993, freely redistributable) at h = x / 2 in [0, pi/4],
// then sin x = 2 sin h cos h and cos x = (cos h - sin h)(cos h + sin h). The two polynomials
// in z = h^2 are evaluated side by side by Horner's rule, the sine's in the first lane.
struct SinCos {
  double sin, cos;
};
SinCos sinCosFirstQuadrant(double x) {
  const double h = 0.5 * x, z = h * h, v = z * h;
  const Lanes zz = {z, z};
  Lanes p = Lanes{1.58969099521155010221e-10, -1.13596475577881948265e-11} * zz +
            Lanes{-2.50507602534068634195e-08, 2.08757232129817482790e-09};
  p = p * zz + Lanes{2.75573137070700676789e-06, -2.75573143513906633035e-07};
  p = p * zz + Lanes{-1.98412698298579493134e-04, 2.48015872894767294178e-05};
  p = p * zz + Lanes{8.33333333332248946124e-03, -1.38888888888741095749e-03};
  p = p * zz + Lanes{-1.66666666666666324348e-01, 4.16666666666666019037e-02};
  const double sin_h = h + v * p[0];
  const double rc = z * p[1];
  const double half_z = 0.5 * z, one_minus = 1.0 - half_z;
  const double cos_h = one_minus + (((1.0 - one_minus) - half_z) + z * rc);
  return {2.0 * sin_h * cos_h, (cos_h - sin_h) * (cos_h + sin_h)};
}

// 1 / sqrt(n2) for n2 > 0. Near 1, where every unit input lies, by its series
// 1 - e/2 + 3e^2/8 in e = n2 - 1 (the next term, 5|e|^3/16 < 2^-61, is below the rounding, and
// the result is rounded once); elsewhere by a square root and a division.
double inverseSqrt(double n2) {
  const double e = n2 - 1.0;
  if (std::abs(e) < 0x1p-20) [[likely]]
    return 1.0 + e * (-0.5 + 0.375 * e);
  return 1.0 / std::sqrt(n2);
}

}  // namespace

namespace {

// A quaternion as two pairs of lanes, (w, x) and (y, z).
struct QuaternionLanes {
  Lanes wx, yz;
};
QuaternionLanes lanesOf(const Quaternion& q) { return {Lanes{q.w, q.x}, Lanes{q.y, q.z}}; }
Quaternion quaternionOf(const QuaternionLanes& q) { return {q.wx[0], q.wx[1], q.yz[0], q.yz[1]}; }
QuaternionLanes operator+(const QuaternionLanes& a, const QuaternionLanes& b) { return {a.wx + b.wx, a.yz + b.yz}; }
QuaternionLanes operator-(const QuaternionLanes& a, const QuaternionLanes& b) { return {a.wx - b.wx, a.yz - b.yz}; }
QuaternionLanes operator*(double k, const QuaternionLanes& a) { return {k * a.wx, k * a.yz}; }
double dot(const QuaternionLanes& a, const QuaternionLanes& b) {
  const Lanes products = a.wx * b.wx + a.yz * b.yz;  // (w w' + y y', x x' + z z')
  return products[0] + products[1];
}

// slerp of unit q0 and q1: the arc angle, then cos(tW) q0 + sin(tW) p.
inline Quaternion slerpOfUnit(const QuaternionLanes& q0, QuaternionLanes q1, double t, ShortestPath shortest) {
  const double d = dot(q0, q1);
  if (shortest == ShortestPath::Yes) q1 = std::copysign(1.0, d) * q1;
  // The arc angle W from the shorter of the chords |q1 - q0| = 2 sin(W/2) and
  // |q1 + q0| = 2 cos(W/2), accurate for nearly equal quaternions where acos(d) is not (and
  // for nearly opposite ones without the shortest path).
  // On the shorter arc (q1 . q0 >= 0 after the sign choice) the difference is always the
  // shorter chord, W <= pi/2.
  const QuaternionLanes difference = q1 - q0, sum = q1 + q0;
  const double difference2 = dot(difference, difference);
  const double sum2 = shortest == ShortestPath::Yes ? difference2 : dot(sum, sum);
  const bool near = difference2 <= sum2;
  const double half_chord = std::asin(0.5 * std::sqrt(near ? difference2 : sum2));
  const double omega = near ? 2.0 * half_chord : kPi - 2.0 * half_chord;
  // slerp = cos(tW) q0 + sin(tW) p with p the unit quaternion orthogonal to q0 in the plane of
  // the arc (one sine and one cosine; unit for every t, extrapolation too). p is the shorter
  // chord minus its part along q0: a small chord carries no cancellation, unlike q1 - d q0 with
  // d rounded.
  const QuaternionLanes& chord = near ? difference : sum;
  const QuaternionLanes orthogonal = chord - dot(chord, q0) * q0;  // sin W * p
  const double sin_omega = std::sqrt(dot(orthogonal, orthogonal));
  if (sin_omega < 1e-12) [[unlikely]] {
    if (omega > kPi / 2.0) throw InputError("slerp from q to -q without the shortest-path choice has no unique great circle");
    // Nearly identical: nlerp agrees with slerp to rounding for W < 1e-12.
    return quaternionOf((1.0 - t) * q0 + t * q1).normalized();
  }
  const double phi = t * omega;
  const SinCos sc = phi >= 0.0 && phi <= kPi / 2.0 ? sinCosFirstQuadrant(phi) : SinCos{std::sin(phi), std::cos(phi)};
  return quaternionOf(sc.cos * q0 + (sc.sin / sin_omega) * orthogonal);
}

}  // namespace

Quaternion slerp(const Quaternion& q0_in, const Quaternion& q1_in, double t, ShortestPath shortest) {
  checkT(t);
  const QuaternionLanes q0 = lanesOf(q0_in), q1 = lanesOf(q1_in);
  const double n0 = dot(q0, q0), n1 = dot(q1, q1);
  if (!(n0 > 0x1p-900 && n0 < 0x1p900 && n1 > 0x1p-900 && n1 < 0x1p900)) [[unlikely]]
    return slerp(q0_in.normalized(), q1_in.normalized(), t, shortest);  // throws for 0, NaN, inf
  return slerpOfUnit(inverseSqrt(n0) * q0, inverseSqrt(n1) * q1, t, shortest);
}

Rotation slerp(const Rotation& r0, const Rotation& r1, double t) {
  checkT(t);
  // Both are unit by type: nothing to normalize. The result is unit to a few ulps (cos^2 +
  // sin^2 of two orthonormal quaternions), within the type's kExactUnitTolerance.
  const Quaternion q = slerpOfUnit(lanesOf(r0.q_), lanesOf(r1.q_), t, ShortestPath::Yes);
  return Rotation(q.canonical());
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
