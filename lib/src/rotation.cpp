#include <rotlab/interpolation.hpp>
#include <rotlab/rotation.hpp>

#include <cmath>
#include <optional>
#include <sstream>

namespace rotlab {

Rotation Rotation::fromQuaternion(const Quaternion& q) { return Rotation(q.normalized().canonical()); }

Rotation Rotation::fromUnitQuaternionExact(const Quaternion& q) {
  // NaN and inf fail the comparison and zero is far from unit: fromQuaternion refuses them.
  if (std::abs(q.squaredNorm() - 1.0) <= kExactUnitTolerance) return Rotation(q.canonical());
  return fromQuaternion(q);
}

Rotation Rotation::fromMatrix(const Mat3& m, double tolerance) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!std::isfinite(at(m, i, j))) throw InputError("matrix has a NaN or infinite entry");
  const MatrixClassification c = classifyMatrix(m, tolerance);
  const double err = c.orthogonality_error, det = c.determinant;
  if (!std::isfinite(err) || !std::isfinite(det))
    throw InputError("matrix is not a rotation: its entries are far too large (a rotation's entries lie in [-1, 1])");
  if (c.matrix_class != MatrixClass::Rotation) {
    std::ostringstream s;
    s.precision(3);
    s << "matrix is not a rotation: ||R^T R - I|| = " << err << ", det = " << det << " (needs ||R^T R - I|| within "
      << tolerance << " and det > 0";
    if (c.matrix_class == MatrixClass::Reflection) s << "; det < 0 means it includes a reflection, it is in O(3) but not SO(3)";
    s << ")";
    throw InputError(s.str());
  }
  return Rotation(nearestRotation(m).quaternion);
}

Rotation Rotation::fromMatrixOrthonormalized(const Mat3& m) { return Rotation(nearestRotation(m).quaternion); }

Rotation Rotation::fromAxisAngle(const Vec3& axis, double angle_rad) {
  return Rotation(Quaternion::fromAxisAngle(axis, angle_rad).normalized().canonical());
}

Rotation Rotation::fromEuler(const EulerSequence& seq, const EulerAnglesRad& angles_rad) {
  return Rotation(eulerToQuaternion(seq, angles_rad).normalized().canonical());
}

Rotation Rotation::fromRotationVector(const Vec3& rotvec_rad) {
  return Rotation(rotationVectorToQuaternion(rotvec_rad).normalized().canonical());
}

Rotation Rotation::fromBasic(Axis axis, double angle_rad) { return fromAxisAngle(axisVector(axis), angle_rad); }

AxisAngle Rotation::axisAngle() const { return quaternionToAxisAngle(q_); }
Vec3 Rotation::rotationVector() const { return quaternionToRotationVector(q_); }
EulerSolution Rotation::euler(const EulerSequence& seq, double gimbal_tolerance_rad) const {
  return quaternionToEuler(q_, seq, gimbal_tolerance_rad);
}

std::vector<EulerSolution> Rotation::euler(const std::vector<EulerSequence>& sequences, double gimbal_tolerance_rad) const {
  std::vector<EulerSolution> solutions;
  solutions.reserve(sequences.size());
  for (const EulerSequence& seq : sequences) {
    const EulerSequence other = seq.reversedKind();
    std::optional<EulerSolution> read;
    for (const EulerSolution& earlier : solutions)
      if (earlier.sequence == other && (read = otherReading(earlier))) break;
    solutions.push_back(read ? *read : euler(seq, gimbal_tolerance_rad));
  }
  return solutions;
}

Rotation Rotation::inverse() const { return Rotation(q_.conjugate().canonical()); }
Rotation Rotation::then(const Rotation& next) const { return next * *this; }
double Rotation::angleRad() const { return 2.0 * std::atan2(std::hypot(q_.x, q_.y, q_.z), q_.w); }

bool Rotation::isApprox(const Rotation& other, double tolerance) const {
  return sameRotation(q_, other.q_, tolerance);
}

Rotation operator*(const Rotation& a, const Rotation& b) {
  return Rotation::fromQuaternion(a.quaternion() * b.quaternion());  // eq. (38)
}

}  // namespace rotlab
