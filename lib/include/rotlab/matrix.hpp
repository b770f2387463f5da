#pragma once
// Rotation matrices: basic rotations (eq. (3)-(5)), membership of O(3) and SO(3) (eq. (1)-(2)), the
// nearest rotation to a nearly orthogonal matrix, and conversions matrix <-> quaternion.

#include <rotlab/quaternion.hpp>
#include <rotlab/types.hpp>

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
};
NearestRotation nearestRotation(const Mat3& m);

/// Unit quaternion -> rotation matrix. A non-unit quaternion is normalized first; throws
/// InputError for zero or non-finite input.
Mat3 quaternionToMatrix(const Quaternion& q);
/// Rotation matrix -> canonical unit quaternion by Shepperd's method (the largest of the
/// four squared components is taken with a square root, the others by division): stable at
/// every angle including 180 deg. The input should be a rotation; that is not checked, but a
/// NaN or infinite entry throws InputError and any finite matrix gives a finite unit quaternion.
Quaternion matrixToQuaternion(const Mat3& r);

}  // namespace rotlab
