#pragma once
// Rotation matrices: basic rotations (eq. 3-5), membership of O(3) and SO(3) (eq. 1-2), the
// nearest rotation to a nearly orthogonal matrix, and conversions matrix <-> quaternion.

#include <rotlab/quaternion.hpp>
#include <rotlab/types.hpp>

namespace rotlab {

/// Basic rotations; throw InputError for a NaN or infinite angle.
Mat3 rotationX(double angle_rad);  // eq. (3)
Mat3 rotationY(double angle_rad);  // eq. (4)
Mat3 rotationZ(double angle_rad);  // eq. (5)
Mat3 basicRotation(Axis axis, double angle_rad);

/// Frobenius norm ||R^T R - I||_F: zero exactly for orthogonal matrices (eq. 1).
double orthogonalityError(const Mat3& m);
double determinant(const Mat3& m);
/// Largest absolute entry difference.
double maxAbsDifference(const Mat3& a, const Mat3& b);

/// Membership of SO(3) (eq. 2): orthogonality error and |det - 1| both within tolerance.
bool isRotation(const Mat3& m, double tolerance = 1e-6);
/// Membership of O(3) (eq. 1) only: a reflection (det -1) passes, a rotation too.
bool isOrthogonal(const Mat3& m, double tolerance = 1e-6);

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
