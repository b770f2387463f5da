#include "model_checks.hpp"

#include <cmath>
#include <string>

namespace rotlab::ui {

void requireFinite(double value, const char* what) {
  if (!std::isfinite(value)) throw InputError(std::string(what) + " must be a finite number");
}

void requireIndex(int index, std::size_t size, const char* what) {
  if (index < 0 || static_cast<std::size_t>(index) >= size)
    throw InputError(std::string(what) + " " + std::to_string(index) + " does not exist (there are " +
                     std::to_string(size) + ")");
}

void checkSnapshot(const RotationModel::Snapshot& s) {
  for (double a : s.euler_angles_rad) requireFinite(a, "an Euler angle");
  // The angles must describe the rotation (they are kept as given, so a mismatch would show
  // sliders that disagree with the panes).
  if (!Rotation::fromEuler(s.sequence, s.euler_angles_rad).isApprox(s.rotation, 1e-9))
    throw InputError("the Euler angles do not describe the rotation");
  requireFinite(s.speed_segments_per_s, "the animation speed");
  if (!(s.speed_segments_per_s > 0.0)) throw InputError("the animation speed must be positive");
  requireFinite(s.gimbal_warning_band_rad, "the gimbal warning band");
  if (s.gimbal_warning_band_rad < 0.0) throw InputError("the gimbal warning band must not be negative");
  requireFinite(s.playhead_u, "the playhead position");
  const double last_u = s.keyframes.empty() ? 0.0 : static_cast<double>(s.keyframes.size() - 1);
  if (s.playhead_u < 0.0 || s.playhead_u > last_u)
    throw InputError("the playhead position " + std::to_string(s.playhead_u) + " is outside [0, " +
                     std::to_string(last_u) + "]");
  if (s.traced_body_axis != Axis::X && s.traced_body_axis != Axis::Y && s.traced_body_axis != Axis::Z)
    throw InputError("the traced body axis must be x, y or z");
  bool known_method = false;
  for (InterpolationMethod m : kAllInterpolationMethods) known_method = known_method || m == s.method;
  if (!known_method) throw InputError("unknown interpolation method");

}

}  // namespace rotlab::ui
