#pragma once
// rotlab::Rotation - one rotation of SO(3), the value every part of rotlab passes around.
//
// It holds a canonical unit quaternion (w >= 0) and converts to and from every
// representation of the lecture. Factories validate their input and throw InputError with a
// message naming the problem; a Rotation object is therefore always a valid rotation.

#include <rotlab/axis_angle.hpp>
#include <rotlab/euler.hpp>
#include <rotlab/matrix.hpp>
#include <rotlab/quaternion.hpp>
#include <rotlab/types.hpp>

#include <vector>

namespace rotlab {

/// Default tolerance for accepting a matrix as a rotation (classifyMatrix, matrix.hpp).
inline constexpr double kMatrixTolerance = kOrthogonalityTolerance;

class Rotation {
 public:
  Rotation() = default;  // the identity

  static Rotation identity() { return {}; }
  /// Any non-zero finite quaternion; normalized here.
  static Rotation fromQuaternion(const Quaternion& q);
  /// For files that store a rotation's quaternion: a q with |(|q|^2 - 1)| <= kExactUnitTolerance
  /// is taken over bit for bit (up to the sign: canonical() negates exactly), so a saved
  /// rotation loads back identical; re-normalizing would move a component by an ulp in about
  /// 4 of 10 random unit quaternions. Any other q is normalized as by fromQuaternion.
  static Rotation fromUnitQuaternionExact(const Quaternion& q);
  /// About 45 ulps of 1: a normalized quaternion has |q|^2 - 1 of a few 1e-16, and one printed
  /// with 17 significant digits reads back within that; anything farther is normalized.
  static constexpr double kExactUnitTolerance = 1e-14;
  /// Refused (InputError, with the orthogonality error and det) unless a rotation within
  /// `tolerance`; the accepted matrix is then projected exactly onto SO(3).
  static Rotation fromMatrix(const Mat3& m, double tolerance = kMatrixTolerance);
  /// The nearest rotation to any finite matrix (see nearestRotation()).
  static Rotation fromMatrixOrthonormalized(const Mat3& m);
  static Rotation fromAxisAngle(const Vec3& axis, double angle_rad);
  static Rotation fromEuler(const EulerSequence& seq, const EulerAnglesRad& angles_rad);
  static Rotation fromRotationVector(const Vec3& rotvec_rad);
  static Rotation fromBasic(Axis axis, double angle_rad);

  const Quaternion& quaternion() const { return q_; }  // canonical, unit
  /// No validation: the quaternion is unit and finite by construction.
  Mat3 matrix() const { return detail::rotationMatrixOf(q_, 2.0 / q_.squaredNorm()); }
  AxisAngle axisAngle() const;
  Vec3 rotationVector() const;
  EulerSolution euler(const EulerSequence& seq, double gimbal_tolerance_rad = kGimbalToleranceRad) const;
  /// euler(seq) for each of `sequences`, in their order. A sequence whose other reading (see
  /// EulerSequence::reversedKind) came earlier is read off that solution (otherReading), not
  /// extracted again: all 24 conventions cost 12 extractions.
  std::vector<EulerSolution> euler(const std::vector<EulerSequence>& sequences,
                                   double gimbal_tolerance_rad = kGimbalToleranceRad) const;

  Vec3 apply(const Vec3& v) const { return q_.rotate(v); }
  Rotation inverse() const;
  /// "first *this, then next" = next * this (eq. (38)).
  Rotation then(const Rotation& next) const;
  /// The angle of this rotation, in [0, pi].
  double angleRad() const;

  bool isApprox(const Rotation& other, double tolerance = 1e-12) const;

 private:
  explicit Rotation(const Quaternion& canonical_unit) : q_(canonical_unit) {}
  friend Rotation slerp(const Rotation& r0, const Rotation& r1, double t);  // interpolation.hpp
  Quaternion q_ = Quaternion::identity();
};

/// Composition in the library's sense: a * b is "first b, then a" (matrix order).
Rotation operator*(const Rotation& a, const Rotation& b);

}  // namespace rotlab
