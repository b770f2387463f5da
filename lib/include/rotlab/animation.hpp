#pragma once
// Keyframe animation: the interpolation methods the explorer compares (lecture eq. (39)-(42)
// and the spline remark), their words, and KeyframePath, which evaluates an animation with
// any of them. Standard C++ on the rotation library; the GUI's model, its sphere scene, its
// exporters and the lesson format all use this one vocabulary.

#include <rotlab/euler.hpp>
#include <rotlab/interpolation.hpp>
#include <rotlab/rotation.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rotlab {

enum class InterpolationMethod { Slerp, Nlerp, EulerLerp, MatrixLerp, Squad };
inline constexpr InterpolationMethod kAllInterpolationMethods[] = {
    InterpolationMethod::Slerp, InterpolationMethod::Nlerp, InterpolationMethod::EulerLerp,
    InterpolationMethod::MatrixLerp, InterpolationMethod::Squad};

/// "slerp", "nlerp", "euler-lerp", "matrix-lerp", "squad": the words of keyframe files,
/// session files, lessons and `--method`.
std::string keyword(InterpolationMethod method);
/// Inverse of keyword() (exact, lower case); throws InputError naming the word and listing
/// the accepted ones.
InterpolationMethod parseInterpolationMethod(std::string_view word);

/// A `method` word of a lesson step or `--method`: one method shown alone, or "all" (every
/// method compared on the sphere, the driving method unchanged).
struct MethodChoice {
  bool compare_all = false;
  InterpolationMethod method = InterpolationMethod::Slerp;  // meaningful when !compare_all
  bool operator==(const MethodChoice&) const = default;
};
/// "all" or a method keyword (exact, lower case); throws InputError listing the words.
MethodChoice parseMethodChoice(std::string_view word);
/// "all" or keyword(choice.method).
std::string keyword(const MethodChoice& choice);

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
  ///   Slerp      slerp(q_i, q_{i+1}, t), shortest arc (eq. (40) with the sign chosen)
  ///   Nlerp      normalized (1-t) q_i + t q_{i+1}, shortest arc
  ///   EulerLerp  component-wise lerp of the keys' primary-branch Euler angles, no wrapping
  ///   MatrixLerp (1-t) R_i + t R_{i+1} (eq. (39)) projected back onto SO(3) (nearest rotation)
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

}  // namespace rotlab
