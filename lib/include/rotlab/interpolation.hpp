#pragma once
// Interpolating rotations (lecture eq. (39)-(42) and the spline remark that follows).

#include <rotlab/euler.hpp>
#include <rotlab/quaternion.hpp>
#include <rotlab/rotation.hpp>
#include <rotlab/types.hpp>

#include <vector>

namespace rotlab {

enum class ShortestPath { Yes, No };

/// The lecture's form, eq. (40): s(q1, q2, t) = (q1 q2^-1)^t q2. Runs from q2 at t = 0 to q1
/// at t = 1 (eq. (41)-(42)). With ShortestPath::No it is taken literally and may go the long way
/// round (q1 and -q1 give different paths); with Yes, q1 is negated first when q1 . q2 < 0.
Quaternion slerpLecture(const Quaternion& q1, const Quaternion& q2, double t,
                        ShortestPath shortest = ShortestPath::No);

/// The usual slerp(q0, q1, t) from q0 (t = 0) to q1 (t = 1) along the great arc of angle W,
/// evaluated as cos(tW) q0 + sin(tW) p, p the unit quaternion orthogonal to q0 in the arc's
/// plane (equal to (sin((1-t)W) q0 + sin(tW) q1) / sin W), with nlerp for W < 1e-12. It stays a
/// unit quaternion for any finite t, so it extrapolates outside [0, 1] too. Throws InputError
/// for a NaN or infinite t, a zero or non-finite quaternion, and for q1 = -q0 with
/// ShortestPath::No (no unique great circle).
Quaternion slerp(const Quaternion& q0, const Quaternion& q1, double t,
                 ShortestPath shortest = ShortestPath::Yes);
/// The same slerp between two rotations (the shorter arc; nothing to normalize: a Rotation is
/// unit). Throws InputError for a NaN or infinite t.
Rotation slerp(const Rotation& r0, const Rotation& r1, double t);

/// Normalized linear interpolation: fast, on the same arc as slerp, but not at constant speed.
Quaternion nlerp(const Quaternion& q0, const Quaternion& q1, double t,
                 ShortestPath shortest = ShortestPath::Yes);

/// Linear interpolation of Euler angles (component-wise, no wrapping), for comparison.
/// Throws InputError for a NaN or infinite angle or t (lerpMatrices: entry or t).
EulerAnglesRad lerpEulerAngles(const EulerAnglesRad& a0_rad, const EulerAnglesRad& a1_rad, double t);

/// (1 - t) R0 + t R1 and how far it leaves SO(3) (eq. (39)).
struct LerpedMatrix {
  Mat3 matrix;
  double orthogonality_error;  // ||M^T M - I||_F
  double determinant;
};
LerpedMatrix lerpMatrices(const Mat3& r0, const Mat3& r1, double t);

/// The angle of the rotation taking a to b, in [0, pi]: 2 atan2(|(b a*)_v|, |(b a*)_w|).
double angularDistance(const Quaternion& a, const Quaternion& b);
double angularDistance(const Mat3& a, const Mat3& b);

/// Angular velocity (world frame, radians per unit of the path parameter) between two samples
/// of a path dt apart: log(q_next q_prev*) * 2 / dt, i.e. the constant velocity that takes
/// q_prev to q_next in time dt. Throws InputError for dt zero, non-finite, or so small that the
/// velocity overflows.
Vec3 angularVelocity(const Quaternion& q_prev, const Quaternion& q_next, double dt);

/// A C1-continuous spline through keyframe quaternions (SQUAD, Shoemake 1987): between q_i and
/// q_{i+1}, squad(t) = slerp(slerp(q_i, q_{i+1}, t), slerp(a_i, a_{i+1}, t), 2t(1-t)) with
/// inner control points a_i = q_i exp(-(log(q_i^-1 q_{i+1}) + log(q_i^-1 q_{i-1})) / 4).
/// Neighbouring keys are sign-aligned first (shortest arcs). Parameter u in [0, n-1] for n keys.
class QuaternionSpline {
 public:
  /// Throws InputError for fewer than one key or a zero / non-finite key.
  explicit QuaternionSpline(std::vector<Quaternion> keys);
  Quaternion evaluate(double u) const;
  std::size_t keyCount() const { return keys_.size(); }
  const std::vector<Quaternion>& keys() const { return keys_; }

 private:
  std::vector<Quaternion> keys_;
  std::vector<Quaternion> controls_;
};

}  // namespace rotlab
