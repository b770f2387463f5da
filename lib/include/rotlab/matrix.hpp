#pragma once
// Rotation matrices: basic rotations (eq. (3)-(5)), membership of O(3) and SO(3) (eq. (1)-(2)), the
// nearest rotation to a nearly orthogonal matrix, and conversions matrix <-> quaternion.

#include <rotlab/quaternion.hpp>
#include <rotlab/types.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace rotlab {

/// Basic rotations; throw InputError for a NaN or infinite angle.
Mat3 rotationX(double angle_rad);  // eq. (3)
Mat3 rotationY(double angle_rad);  // eq. (4)
Mat3 rotationZ(double angle_rad);  // eq. (5)
Mat3 basicRotation(Axis axis, double angle_rad);

/// The orthogonality error of m: the Frobenius norm ||m^T m - I||_F, zero exactly for the
/// orthogonal matrices of eq. (1). The one metric of rotlab (the library, the exercises, the
/// lessons and the GUI all show and judge this number). Being a norm of the whole matrix, it
/// does not depend on the coordinate frame: ||(Q m Q^T)^T (Q m Q^T) - I||_F is the same for
/// every rotation Q, which an entry-wise maximum is not.
double orthogonalityError(const Mat3& m);
double determinant(const Mat3& m);
/// Largest absolute entry difference.
double maxAbsDifference(const Mat3& a, const Mat3& b);

/// The default tolerance of classifyMatrix(), isRotation() and isOrthogonal().
inline constexpr double kOrthogonalityTolerance = 1e-6;

/// Where a 3x3 matrix lies: in SO(3) (eq. (1) and 2), in O(3) but not SO(3), or outside O(3).
enum class MatrixClass { Rotation, Reflection, NotOrthogonal };
/// "rotation", "reflection", "not-orthogonal".
std::string matrixClassName(MatrixClass matrix_class);

struct MatrixClassification {
  MatrixClass matrix_class = MatrixClass::NotOrthogonal;
  double determinant = 0.0;
  double orthogonality_error = 0.0;  // ||m^T m - I||_F (not finite for entries near the double range)
};
/// The one classifier: NotOrthogonal when an entry is not finite or the orthogonality error
/// exceeds `tolerance` (eq. (1) fails); otherwise the sign of det m decides, Rotation for det > 0
/// (eq. (2)), Reflection for det < 0. No separate bound on |det -+ 1| is needed: the eigenvalues
/// of m^T m lie within e = orthogonalityError(m) of 1, so |det m| = sqrt(det m^T m) lies in
/// [(1 - e)^1.5, (1 + e)^1.5], within about 1.5 e of 1.
MatrixClassification classifyMatrix(const Mat3& m, double tolerance = kOrthogonalityTolerance);

/// classifyMatrix(m, tolerance) is Rotation: m is in SO(3) (eq. (2)).
bool isRotation(const Mat3& m, double tolerance = kOrthogonalityTolerance);
/// classifyMatrix(m, tolerance) is not NotOrthogonal: m is in O(3) (eq. (1)), a rotation or a reflection.
bool isOrthogonal(const Mat3& m, double tolerance = kOrthogonalityTolerance);

/// The rotation nearest to m in the Frobenius norm (the orthogonal polar factor, with det +1
/// enforced), found as the dominant eigenvector of Horn's / Bar-Itzhack's symmetric 4x4
/// matrix. Works for any finite matrix; for det < 0 it returns the best *rotation*, which is
/// far away (the report says how far).
struct NearestRotation {
  Mat3 rotation;
  Quaternion quaternion;        // canonical
  double distance_frobenius;    // ||m - rotation||_F, how far it had to move
  double input_orthogonality_error;
  double input_determinant;
  // false when other rotations are exactly as near: the two largest eigenvalues of the 4x4
  // matrix coincide (within rounding), i.e. with m's singular values s1 >= s2 >= s3,
  // s2 + sign(det m) s3 = 0, as for a reflection such as diag(1,1,-1), a rank-1 or the zero
  // matrix. `rotation` is then one of them.
  bool unique = true;
};
NearestRotation nearestRotation(const Mat3& m);

namespace detail {
/// The matrix of eq. (37) for q with s = 2 / n(q)^2 (s = 2 for a unit quaternion).
inline Mat3 rotationMatrixOf(const Quaternion& q, double s) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  // Entry by entry into the result (set(m, row, col, v)), not through GLM's nine-value
  // constructor, whose temporary compilers copy over.
  Mat3 m;
  set(m, 0, 0, 1.0 - s * (y * y + z * z));
  set(m, 1, 0, s * (x * y + w * z));
  set(m, 2, 0, s * (x * z - w * y));
  set(m, 0, 1, s * (x * y - w * z));
  set(m, 1, 1, 1.0 - s * (x * x + z * z));
  set(m, 2, 1, s * (y * z + w * x));
  set(m, 0, 2, s * (x * z + w * y));
  set(m, 1, 2, s * (y * z - w * x));
  set(m, 2, 2, 1.0 - s * (x * x + y * y));
  return m;
}
/// The cases the inline conversions below hand off: non-finite input (throws), a quaternion
/// whose n(q)^2 over- or underflows (returned normalized), a matrix with huge entries, a
/// quaternion with w == 0.
Quaternion quaternionForMatrixSlow(const Quaternion& q);
Quaternion matrixToQuaternionSlow(const Mat3& r);
}  // namespace detail

/// Unit quaternion -> rotation matrix. A non-unit quaternion is normalized first; throws
/// InputError for zero or non-finite input. Comparisons of n(q)^2 validate the input.
inline Mat3 quaternionToMatrix(const Quaternion& q) {
  const double n2 = q.squaredNorm();
  // One return of one matrix: the result is built in place, not copied from a temporary.
  // s = 2 / n2 by a division, so that every entry is what it has always been (the batch's
  // output stays byte for byte); NaN fails the comparison.
  Quaternion u = q;
  double s = 2.0 / n2;
  if (!(n2 > 0x1p-900 && n2 < 0x1p900)) [[unlikely]] {
    u = detail::quaternionForMatrixSlow(q);
    s = 2.0;
  }
  return detail::rotationMatrixOf(u, s);
}

/// Rotation matrix -> canonical unit quaternion by Shepperd's method: the largest of the four
/// squared components 4 q_k^2 (1 + tr, 1 + R11 - R22 - R33, ...) decides which sums and
/// differences of entries give 4 q_k times each component; stable at every angle including
/// 180 deg. The four values are normalized together, which also spares the square root of
/// 4 q_k^2. The input should be a rotation; that is not checked, but a NaN or infinite entry
/// throws InputError and any finite matrix gives a finite unit quaternion.
inline Quaternion matrixToQuaternion(const Mat3& r) {
  const double r00 = at(r, 0, 0), r11 = at(r, 1, 1), r22 = at(r, 2, 2);
  const double trace = r00 + r11 + r22;
  // k: 0 for w, 1 for x, 2 for y, 3 for z; ties go to the earlier one.
  int k = 0;
  double largest = trace;
  k = r00 > largest ? 1 : k;
  largest = std::max(largest, r00);
  k = r11 > largest ? 2 : k;
  largest = std::max(largest, r11);
  k = r22 > largest ? 3 : k;
  // 4 q_k^2 = 1 + sign . diagonal with the signs of case k, and 4 q_k q_i for the others.
  // (A branch per case: on random rotations its mispredictions cost less than selecting the
  // values through tables.)
  double w, x, y, z;
  switch (k) {
    case 0:
      w = 1.0 + r00 + r11 + r22;
      x = at(r, 2, 1) - at(r, 1, 2);
      y = at(r, 0, 2) - at(r, 2, 0);
      z = at(r, 1, 0) - at(r, 0, 1);
      break;
    case 1:
      w = at(r, 2, 1) - at(r, 1, 2);
      x = 1.0 + r00 - r11 - r22;
      y = at(r, 0, 1) + at(r, 1, 0);
      z = at(r, 0, 2) + at(r, 2, 0);
      break;
    case 2:
      w = at(r, 0, 2) - at(r, 2, 0);
      x = at(r, 0, 1) + at(r, 1, 0);
      y = 1.0 - r00 + r11 - r22;
      z = at(r, 1, 2) + at(r, 2, 1);
      break;
    default:
      w = at(r, 1, 0) - at(r, 0, 1);
      x = at(r, 0, 2) + at(r, 2, 0);
      y = at(r, 1, 2) + at(r, 2, 1);
      z = 1.0 - r00 - r11 + r22;
      break;
  }
  // The four add up to 4 (so 4 q_k^2 >= 1 and n2 >= 1 for every finite matrix); NaN, infinite
  // or overflowing entries fail the comparison, and w == 0 needs the canonical sign rule.
  const double n2 = w * w + x * x + y * y + z * z;
  if (!(n2 < 0x1p1000) || w == 0.0) [[unlikely]]
    return detail::matrixToQuaternionSlow(r);
  const double scale = std::copysign(1.0 / std::sqrt(n2), w);  // canonical: w > 0
  return {w * scale, x * scale, y * scale, z * scale};
}

}  // namespace rotlab
