#include <rotlab/matrix.hpp>
#include <rotlab/presets.hpp>

#include <algorithm>
#include <cmath>

namespace rotlab {

EulerSequence cameraHeadPitchRollSequence() { return EulerSequence::extrinsic(Axis::Y, Axis::X, Axis::Z); }
EulerSequence aircraftYawPitchRollSequence() { return EulerSequence::intrinsic(Axis::Z, Axis::Y, Axis::X); }

Mat3 cameraMatrixEq7(const HeadPitchRollRad& hpr) {
  for (double angle_rad : {hpr.head_rad, hpr.pitch_rad, hpr.roll_rad})
    if (!std::isfinite(angle_rad)) throw InputError("camera angle (head, pitch or roll) is NaN or infinite");
  const double ch = std::cos(hpr.head_rad), sh = std::sin(hpr.head_rad);
  const double cp = std::cos(hpr.pitch_rad), sp = std::sin(hpr.pitch_rad);
  const double cr = std::cos(hpr.roll_rad), sr = std::sin(hpr.roll_rad);
  // eq. (7), row by row as printed.
  return matrixFromRows({cr * ch - sr * sp * sh, -sr * cp, cr * sh + sr * sp * ch,
                         sr * ch + cr * sp * sh, cr * cp, sr * sh - cr * sp * ch,
                         -cp * sh, sp, cp * ch});
}

HeadPitchRollRad cameraAnglesEq8to10(const Mat3& r) {
  // eq. (8)-(10); the lecture's R_ij is at(r, i-1, j-1).
  return {std::atan2(-at(r, 2, 0), at(r, 2, 2)),
          std::asin(std::clamp(at(r, 2, 1), -1.0, 1.0)),
          std::atan2(-at(r, 0, 1), at(r, 1, 1))};
}

EulerSolution cameraAngles(const Mat3& r, double gimbal_tolerance_rad) {
  return matrixToEuler(r, cameraHeadPitchRollSequence(), gimbal_tolerance_rad);
}

Mat3 aircraftMatrix(const YawPitchRollRad& ypr) {
  return eulerToMatrix(aircraftYawPitchRollSequence(), {ypr.yaw_rad, ypr.pitch_rad, ypr.roll_rad});
}

EulerSolution aircraftAngles(const Mat3& r, double gimbal_tolerance_rad) {
  return matrixToEuler(r, aircraftYawPitchRollSequence(), gimbal_tolerance_rad);
}

}  // namespace rotlab
