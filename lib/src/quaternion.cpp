#include <rotlab/quaternion.hpp>
#include <rotlab/angle.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace rotlab {

namespace {

bool finite(double v) { return std::isfinite(v); }

std::string describe(const Quaternion& q) {
  std::ostringstream s;
  s << "(" << q.w << ", " << q.x << ", " << q.y << ", " << q.z << ")";
  return s.str();
}

}  // namespace

Quaternion Quaternion::fromPolar(double phi_rad, const Vec3& unit_u) {
  const double s = std::sin(phi_rad);
  return {std::cos(phi_rad), s * unit_u.x, s * unit_u.y, s * unit_u.z};
}

Quaternion Quaternion::fromAxisAngle(const Vec3& axis, double angle_rad) {
  if (!finite(axis.x) || !finite(axis.y) || !finite(axis.z))
    throw InputError("rotation axis has a NaN or infinite component");
  if (!finite(angle_rad)) throw InputError("rotation angle is NaN or infinite");
  const double length = std::hypot(axis.x, axis.y, axis.z);
  if (!(length > 0.0)) throw InputError("rotation axis is the zero vector; expected a non-zero axis");
  // |axis| overflows for components near the top of the range: its direction does not.
  const double largest = std::max({std::abs(axis.x), std::abs(axis.y), std::abs(axis.z)});
  const Vec3 r = std::isfinite(length) ? axis / length : glm::normalize(axis / largest);
  // eq. (34): the half angle.
  const double half = 0.5 * angle_rad;
  const double s = std::sin(half);
  return {std::cos(half), s * r.x, s * r.y, s * r.z};
}

bool Quaternion::isReal(double tolerance) const {
  return std::abs(x) <= tolerance && std::abs(y) <= tolerance && std::abs(z) <= tolerance;
}

bool Quaternion::isPureImaginary(double tolerance) const { return std::abs(w) <= tolerance; }

bool Quaternion::isFinite() const { return finite(w) && finite(x) && finite(y) && finite(z); }

double Quaternion::norm() const {
  // sqrt(q q*) of eq. (30). Directly where the squares can neither overflow nor underflow;
  // otherwise scaled by the largest component first.
  const double n2 = w * w + x * x + y * y + z * z;
  if (n2 > 0x1p-900 && n2 < 0x1p900) return std::sqrt(n2);
  const double m = std::max({std::abs(w), std::abs(x), std::abs(y), std::abs(z)});
  if (m == 0.0 || !std::isfinite(m)) return m;
  const double a = w / m, b = x / m, c = y / m, d = z / m;
  return m * std::sqrt(a * a + b * b + c * c + d * d);
}

namespace {
// Squared norms in this range can be formed directly: no overflow, no underflow.
bool squaresSafe(double n2) { return n2 > 0x1p-900 && n2 < 0x1p900; }
double largestMagnitude(const Quaternion& q) {
  return std::max({std::abs(q.w), std::abs(q.x), std::abs(q.y), std::abs(q.z)});
}
}  // namespace

Quaternion Quaternion::inverse() const {
  if (!isFinite()) throw InputError("quaternion " + describe(*this) + " has a NaN or infinite component");
  const double n2 = squaredNorm();
  if (squaresSafe(n2)) return conjugate() * (1.0 / n2);  // eq. (31)
  // At the ends of the double range: q^-1 = (q/m)* / (m n(q/m)^2) with n(q/m)^2 in [1, 4].
  // q/m by division (1/m overflows for a subnormal m); a huge m is divided out first, so that
  // m n^2 cannot overflow and flush a representable inverse to zero.
  const double m = largestMagnitude(*this);
  if (!(m > 0.0)) throw InputError("the zero quaternion has no inverse");
  const Quaternion c = Quaternion{w / m, x / m, y / m, z / m}.conjugate();
  const double n2_scaled = c.squaredNorm();
  const auto divide = [&](double v) { return m >= 1.0 ? v / m / n2_scaled : v / (m * n2_scaled); };
  const Quaternion inv{divide(c.w), divide(c.x), divide(c.y), divide(c.z)};
  if (!inv.isFinite())
    throw InputError("quaternion " + describe(*this) + " is so small that its inverse q*/n(q)^2 is beyond the double range");
  return inv;
}

Quaternion Quaternion::normalized() const {
  if (!isFinite()) throw InputError("quaternion " + describe(*this) + " has a NaN or infinite component");
  const double n2 = squaredNorm();
  if (squaresSafe(n2)) {
    const double inv = 1.0 / std::sqrt(n2);
    return {w * inv, x * inv, y * inv, z * inv};
  }
  // Huge or subnormal components: divide by the largest magnitude first (exact enough and
  // in range), then by the norm of the result, which lies in [1, 2].
  const double m = largestMagnitude(*this);
  if (!(m > 0.0)) throw InputError("the zero quaternion is not a rotation; expected a non-zero quaternion");
  const Quaternion scaled{w / m, x / m, y / m, z / m};
  const double n = std::sqrt(scaled.squaredNorm());
  return {scaled.w / n, scaled.x / n, scaled.y / n, scaled.z / n};
}

Quaternion detail::canonicalOfZeroScalar(const Quaternion& q) {
  const double c[4] = {q.w, q.x, q.y, q.z};
  for (double v : c) {
    if (v > 0.0) return q;
    if (v < 0.0) return -q;
  }
  return q;  // zero (or signed zeros)
}

Quaternion::Polar Quaternion::polar() const {
  const double n = std::hypot(x, y, z);
  if (n == 0.0) return {w >= 0.0 ? 0.0 : kPi, Vec3(1.0, 0.0, 0.0)};
  // atan2 rather than acos(w): accurate for phi near 0 and pi.
  return {std::atan2(n, w), Vec3(x / n, y / n, z / n)};
}

Quaternion Quaternion::pow(double t) const {
  if (!finite(t)) throw InputError("exponent t of q^t is NaN or infinite");
  if (!isFinite()) throw InputError("quaternion " + describe(*this) + " has a NaN or infinite component");
  const Polar p = polar();
  const double n = norm();
  const double scale = std::pow(n, t);  // 1 for unit quaternions
  return scale * fromPolar(p.phi_rad * t, p.unit_u);
}

Vec3 Quaternion::rotateBySandwich(const Vec3& v) const {
  const Quaternion r = (*this) * pure(v) * conjugate();  // eq. (36)-(37)
  return {r.x, r.y, r.z};
}

bool operator==(const Quaternion& q, const Quaternion& p) {
  return q.w == p.w && q.x == p.x && q.y == p.y && q.z == p.z;
}

double maxAbsDifference(const Quaternion& q, const Quaternion& p) {
  return std::max({std::abs(q.w - p.w), std::abs(q.x - p.x), std::abs(q.y - p.y), std::abs(q.z - p.z)});
}

bool sameRotation(const Quaternion& q, const Quaternion& p, double tolerance) {
  return std::min(maxAbsDifference(q, p), maxAbsDifference(q, -p)) <= tolerance;
}

Quaternion exp(const Quaternion& q) {
  const double n = std::hypot(q.x, q.y, q.z);
  const double ew = std::exp(q.w);
  // sin(n)/n by its series below 1e-4, where the quotient would lose digits.
  const double sinc = n < 1e-4 ? 1.0 - n * n / 6.0 : std::sin(n) / n;
  return {ew * std::cos(n), ew * sinc * q.x, ew * sinc * q.y, ew * sinc * q.z};
}

Quaternion log(const Quaternion& unit_q) {
  const double n = std::hypot(unit_q.x, unit_q.y, unit_q.z);
  const double qn = unit_q.norm();
  // A real quaternion: log(+r) = (ln r, 0); log(-r) = (ln r, pi u) for any unit u - rotlab
  // takes u = (1, 0, 0), as polar() does.
  if (n == 0.0) return {std::log(qn), unit_q.w >= 0.0 ? 0.0 : kPi, 0.0, 0.0};
  const double phi = std::atan2(n, unit_q.w);
  const double f = phi / n;
  return {std::log(qn), f * unit_q.x, f * unit_q.y, f * unit_q.z};
}

}  // namespace rotlab
