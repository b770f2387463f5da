#pragma once
// The lecture's named angle conventions, built on the general Euler code.
//
// Camera head/pitch/roll (lecture, "General Rotations", eq. (7)-(10)): head h about y, pitch p
// about x, roll r about z, applied in that order about the fixed axes:
//     E(h, p, r) = R_z(r) R_x(p) R_y(h)      = extrinsic "yxz" with angles (h, p, r)
// which is eq. (7) term by term (read left to right: intrinsic Z-X'-Y'' with (r, p, h)). Its
// extraction (8)-(10) uses p = arcsin(R32), which only recovers p in [-pi/2, pi/2]; the other
// branch (h + pi, pi - p, r + pi) is offered too. cameraAngles() reads p as
// atan2(R32, sqrt(R31^2 + R33^2)), the same angle, well conditioned near +-pi/2.
//
// Aircraft yaw/pitch/roll (figure 3, "phi (yaw), theta (pitch), psi (roll) around z-y-x"): yaw
// phi about z, then pitch theta about the new y, then roll psi about the newest x:
// R = R_z(phi) R_y(theta) R_x(psi) = intrinsic "ZYX". (Many aerospace texts swap the letters of
// yaw and roll; the names below say yaw, pitch, roll.)

#include <rotlab/euler.hpp>

namespace rotlab {

EulerSequence cameraHeadPitchRollSequence();  // extrinsic yxz
EulerSequence aircraftYawPitchRollSequence();  // intrinsic ZYX

struct HeadPitchRollRad {
  double head_rad;
  double pitch_rad;
  double roll_rad;
};

/// E(h, p, r) of eq. (7), written out entry by entry exactly as printed in the lecture.
/// Throws InputError for a NaN or infinite angle.
Mat3 cameraMatrixEq7(const HeadPitchRollRad& hpr);
/// Eq. (8)-(10) literally (with the arcsin argument clamped to [-1, 1] so rounding can never
/// give NaN). Meaningless at gimbal lock (cos p = 0), as the lecture says.
HeadPitchRollRad cameraAnglesEq8to10(const Mat3& r);
/// The robust general extraction for the camera convention (both branches, gimbal lock).
EulerSolution cameraAngles(const Mat3& r, double gimbal_tolerance_rad = kGimbalToleranceRad);

struct YawPitchRollRad {
  double yaw_rad;
  double pitch_rad;
  double roll_rad;
};
Mat3 aircraftMatrix(const YawPitchRollRad& ypr);
EulerSolution aircraftAngles(const Mat3& r, double gimbal_tolerance_rad = kGimbalToleranceRad);

}  // namespace rotlab
