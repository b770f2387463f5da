#pragma once
// Rotation about an arbitrary axis (lecture eq. (11)-(15), Euler's rotation theorem) and rotation
// vectors (axis * angle) with their exponential and logarithm.

#include <rotlab/quaternion.hpp>
#include <rotlab/types.hpp>

namespace rotlab {

struct AxisAngle {
  Vec3 axis;         // unit vector
  double angle_rad;  // in [0, pi] when produced by the library
};

/// Rodrigues' formula R = I + sin(a) K + (1 - cos(a)) K^2, K the cross-product matrix of the
/// normalized axis. Throws InputError for a zero or non-finite axis, or a non-finite angle.
Mat3 axisAngleToMatrixRodrigues(const Vec3& axis, double angle_rad);

/// The orthonormal basis (r, s, t) of eq. (13)-(15) for a direction r (normalized here).
/// Eq. (13) uses strict inequalities and selects nothing when the two smallest |components|
/// tie (as for (1,1,1)/sqrt(3)); rotlab breaks ties deterministically by zeroing the
/// component of the *first* smallest |component| (x before y before z).
struct OrthonormalBasis {
  Vec3 r, s, t;
  int zeroed_component;  // 0, 1 or 2: which case of eq. (13) applied (after tie-breaking)
};
OrthonormalBasis completeToBasis(const Vec3& direction);

/// The lecture's construction, eq. (11)-(12), made exact: with M = (r s t) holding r, s, t as
/// *columns*, the rotation by alpha about r is M R_x(alpha) M^T. (Eq. (12) prints
/// M^T R_x M, which is right only when M's rows are r, s, t.)
Mat3 axisAngleToMatrixBasis(const Vec3& axis, double angle_rad);

/// Axis-angle of a unit quaternion: angle in [0, pi], axis a unit vector. For the identity
/// the axis is (1, 0, 0) by definition; at exactly pi the axis is canonical (first non-zero
/// component positive), since axis and -axis are then the same rotation.
AxisAngle quaternionToAxisAngle(const Quaternion& q);
AxisAngle matrixToAxisAngle(const Mat3& r);

/// Rotation vectors omega = angle * axis.
/// exp: omega -> unit quaternion (cos(|w|/2), sin(|w|/2) w/|w|), with a Taylor series for
/// small |omega| where sin(x)/x would lose digits. Throws InputError for non-finite input and
/// for a vector whose length (the angle) overflows.
Quaternion rotationVectorToQuaternion(const Vec3& rotvec_rad);
/// log: unit quaternion -> rotation vector with |omega| in [0, pi] (canonical sign of q; at
/// exactly pi the sign of omega follows the canonical quaternion).
Vec3 quaternionToRotationVector(const Quaternion& q);

}  // namespace rotlab
