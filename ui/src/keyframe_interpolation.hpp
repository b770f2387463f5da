#pragma once
// Evaluating a keyframe animation with each interpolation method the explorer compares
// (lecture eq. 39-42 and the spline remark). Plain C++ on top of lib/: no Qt, no VTK, so the
// model, the sphere scene and the exporters all evaluate the very same path.

#include "scenes/view_state.hpp"

#include <rotlab/rotlab.hpp>

#include <optional>
#include <vector>

namespace rotlab::ui {

/// The animation's keys with what the methods need precomputed (the SQUAD spline, each key's
/// Euler angles in the chosen sequence). Build once per change of keys or sequence.
class KeyframePath {
 public:
  /// Throws InputError for an empty key list.
  KeyframePath(std::vector<Rotation> keys, const EulerSequence& sequence);

  std::size_t keyCount() const { return keys_.size(); }
  /// The playhead's range is [0, lastU()] with lastU() = keys - 1.
  double lastU() const { return static_cast<double>(keys_.size() - 1); }

  /// The rotation at playhead u (clamped to [0, lastU()]): key i at u = i, and between keys
  /// i and i+1 at local parameter t = u - i:
  ///   Slerp      slerp(q_i, q_{i+1}, t), shortest arc (eq. 40 with the sign chosen)
  ///   Nlerp      normalized (1-t) q_i + t q_{i+1}, shortest arc
  ///   EulerLerp  component-wise lerp of the keys' primary-branch Euler angles, no wrapping
  ///   MatrixLerp (1-t) R_i + t R_{i+1} (eq. 39) projected back onto SO(3) (nearest rotation)
  ///   Squad      the C1 SQUAD spline through all keys
  Rotation evaluate(InterpolationMethod method, double u) const;

  /// For EulerLerp: the lerped angles themselves (what the Euler sliders show while playing).
  EulerAnglesRad eulerAnglesAt(double u) const;

  const std::vector<Rotation>& keys() const { return keys_; }

 private:
  std::vector<Rotation> keys_;
  EulerSequence sequence_;
  std::vector<EulerAnglesRad> key_euler_rad_;
  std::optional<QuaternionSpline> spline_;
};

}  // namespace rotlab::ui
