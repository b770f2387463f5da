#pragma once
// Quaternions as in the lecture, eq. (16)-(38).
//
// A quaternion q = q_s + i q_x + j q_y + k q_z (eq. (16)) is stored and printed scalar first,
// (w, x, y, z) with w = q_s. Unit quaternions represent rotations: (cos(phi/2), sin(phi/2) r)
// rotates by phi about the unit axis r (eq. (34)) - the half angle. q and -q are the same
// rotation (the double cover of SO(3)); canonical() picks w >= 0 (for w == 0 the first
// non-zero component positive), and sameRotation() compares up to that sign.
// Composition "first q1, then q2" is q2 * q1 (eq. (38)). The Hamilton product is not
// commutative.

#include <rotlab/types.hpp>

#include <glm/gtc/quaternion.hpp>

#include <cmath>

namespace rotlab {

struct Quaternion {
  double w = 1.0;  // scalar (real) part q_s
  double x = 0.0;  // vector (imaginary) part q_v = (x, y, z)
  double y = 0.0;
  double z = 0.0;

  // Named factories: the meaning never depends on the argument count or order.
  static constexpr Quaternion identity() { return {1.0, 0.0, 0.0, 0.0}; }
  static constexpr Quaternion fromWxyz(double w, double x, double y, double z) { return {w, x, y, z}; }
  static constexpr Quaternion fromScalarVector(double scalar, const Vec3& vector) {
    return {scalar, vector.x, vector.y, vector.z};
  }
  /// The pure imaginary quaternion (0, v) of eq. (37).
  static constexpr Quaternion pure(const Vec3& v) { return {0.0, v.x, v.y, v.z}; }
  /// Polar form (cos phi, sin phi u) of eq. (32)-(33); u must be a unit vector.
  static Quaternion fromPolar(double phi_rad, const Vec3& unit_u);
  /// (cos(angle/2), sin(angle/2) axis/|axis|) of eq. (34). Throws InputError for a zero or
  /// non-finite axis or angle.
  static Quaternion fromAxisAngle(const Vec3& axis, double angle_rad);

  // The one place that talks to GLM's quaternion, whose storage is x,y,z,w but whose
  // four-argument constructor takes w,x,y,z.
  static Quaternion fromGlm(const glm::dquat& q) { return {q.w, q.x, q.y, q.z}; }
  glm::dquat toGlm() const { return glm::dquat(w, x, y, z); }  // GLM 0.9.9: (w, x, y, z)

  double scalar() const { return w; }
  Vec3 vector() const { return {x, y, z}; }

  bool isReal(double tolerance = 0.0) const;           // vector part zero
  bool isPureImaginary(double tolerance = 0.0) const;  // scalar part zero
  bool isFinite() const;

  Quaternion conjugate() const { return {w, -x, -y, -z}; }  // eq. (29)
  double norm() const;                                       // n(q), eq. (30)
  double squaredNorm() const { return w * w + x * x + y * y + z * z; }
  /// q^-1 = q* / n(q)^2, eq. (31). Throws InputError for the zero quaternion, a NaN or
  /// infinite component, and a quaternion so small (|q| < ~1e-308) that its inverse overflows.
  Quaternion inverse() const;
  /// q / n(q). Throws InputError for a zero or non-finite quaternion.
  Quaternion normalized() const;
  /// The representative of {q, -q} with w >= 0 (w == 0: first non-zero component > 0).
  Quaternion canonical() const;  // inline below

  /// Polar form of a unit quaternion: phi in [0, pi] and unit u with q = (cos phi, sin phi u).
  /// For a real quaternion u is (1, 0, 0) by definition.
  struct Polar {
    double phi_rad;
    Vec3 unit_u;
  };
  Polar polar() const;
  /// q^t = (cos(phi t), sin(phi t) u) for a unit quaternion (lecture, slide on slerp).
  /// Throws InputError for a NaN or infinite t or component.
  Quaternion pow(double t) const;

  /// Rotates v by the unit quaternion: x -> q (0, x) q* (eq. (35)-(37)), evaluated in the
  /// equivalent closed form v + 2 w (q_v x v) + 2 q_v x (q_v x v).
  Vec3 rotate(const Vec3& v) const {
    const Vec3 u(x, y, z);
    const Vec3 c = glm::cross(u, v);
    return v + 2.0 * (w * c + glm::cross(u, c));
  }
  /// The same through two explicit Hamilton products, literally eq. (37).
  Vec3 rotateBySandwich(const Vec3& v) const;
};

// The arithmetic is inline: it is the inner loop of slerp, the spline and composition.
inline Quaternion operator+(const Quaternion& q, const Quaternion& p) {  // eq. (21)
  return {q.w + p.w, q.x + p.x, q.y + p.y, q.z + p.z};
}
inline Quaternion operator-(const Quaternion& q, const Quaternion& p) {
  return {q.w - p.w, q.x - p.x, q.y - p.y, q.z - p.z};
}
inline Quaternion operator-(const Quaternion& q) { return {-q.w, -q.x, -q.y, -q.z}; }
inline Quaternion operator*(double lambda, const Quaternion& q) {  // eq. (22)
  return {lambda * q.w, lambda * q.x, lambda * q.y, lambda * q.z};
}
inline Quaternion operator*(const Quaternion& q, double lambda) { return lambda * q; }
/// The Hamilton product, eq. (23)-(27).
inline Quaternion operator*(const Quaternion& q, const Quaternion& p) {
  // eq. (23)-(26), term by term.
  return {q.w * p.w - q.x * p.x - q.y * p.y - q.z * p.z,
          q.y * p.z - q.z * p.y + p.w * q.x + q.w * p.x,
          q.z * p.x - q.x * p.z + p.w * q.y + q.w * p.y,
          q.x * p.y - q.y * p.x + p.w * q.z + q.w * p.z};
}
bool operator==(const Quaternion& q, const Quaternion& p);  // component-wise, exact

namespace detail {
Quaternion canonicalOfZeroScalar(const Quaternion& q);  // w == +-0 or NaN: the rule's slow part
}
inline Quaternion Quaternion::canonical() const {
  // Almost always decided by w, whose sign is random for random input: a sign product, not a
  // branch the CPU mispredicts half the time. NaN fails the comparison and goes the long way.
  if (std::abs(w) > 0.0) [[likely]] return std::copysign(1.0, w) * *this;
  return detail::canonicalOfZeroScalar(*this);
}

/// 4D dot product q . p.
inline double dot(const Quaternion& q, const Quaternion& p) { return q.w * p.w + q.x * p.x + q.y * p.y + q.z * p.z; }
/// Largest component-wise difference, exact sign (q and -q differ).
double maxAbsDifference(const Quaternion& q, const Quaternion& p);
/// True when q and p are the same rotation within the tolerance, up to sign.
bool sameRotation(const Quaternion& q, const Quaternion& p, double tolerance = 1e-12);

/// Quaternion exponential and logarithm (exp of a pure quaternion (0, v) is
/// (cos|v|, sin|v| v/|v|)); log of a unit quaternion is (0, phi u).
Quaternion exp(const Quaternion& q);
Quaternion log(const Quaternion& unit_q);

}  // namespace rotlab
