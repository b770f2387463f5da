#pragma once
// Euler and Tait-Bryan angles: all 12 axis sequences, each intrinsic or extrinsic (24).
//
// Names follow SciPy: three letters of x, y, z; UPPERCASE = intrinsic (each rotation about the
// moving, body-fixed axes: "Z-X'-Z''"), lowercase = extrinsic (about the fixed world axes).
// With angles (a, b, c) in the order written:
//   intrinsic "ABC":  R = R_A(a) R_B(b) R_C(c)
//   extrinsic "abc":  R = R_c(c) R_b(b) R_a(a)      (first a about fixed a, then b, then c)
// so intrinsic ABC equals extrinsic cba with the angles reversed.
// Proper Euler sequences repeat the first axis (zxz xyx yzy zyz xzx yxy); Tait-Bryan use all
// three (xyz yzx zxy xzy zyx yxz).
//
// Extraction ranges (docs/conventions.md): first and third angle in (-pi, pi]; second in [0, pi]
// for proper Euler and [-pi/2, pi/2] for Tait-Bryan. The other solution branch is returned too.
// Gimbal lock: when the second angle is within `gimbal_tolerance_rad` of its singular value
// (0 or pi for proper Euler, +-pi/2 for Tait-Bryan) only a sum or difference of the first and
// third angles is determined; then the third angle is set to 0, the first carries the free
// combination, and no alternative branch is given.

#include <rotlab/quaternion.hpp>
#include <rotlab/types.hpp>

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rotlab {

/// Default gimbal-lock tolerance: 1e-9 rad (about 5.7e-8 deg) from the singular middle angle.
/// Within it, the rotation rebuilt from the reported angles differs from the input by at most
/// about 2 * tolerance (the free split of the locked pair is lost by definition).
inline constexpr double kGimbalToleranceRad = 1e-9;

class EulerSequence {
 public:
  /// Parses "ZXZ", "zxz", "XYZ", ...; throws InputError naming the text otherwise.
  static EulerSequence parse(std::string_view name);
  static EulerSequence intrinsic(Axis first, Axis second, Axis third);
  static EulerSequence extrinsic(Axis first, Axis second, Axis third);
  /// All 24: the 12 intrinsic (proper Euler first, then Tait-Bryan), then the 12 extrinsic.
  static const std::vector<EulerSequence>& all();

  Axis axis(int index) const { return axes_[static_cast<std::size_t>(index)]; }
  bool isIntrinsic() const { return intrinsic_; }
  bool isExtrinsic() const { return !intrinsic_; }
  bool isProperEuler() const { return axes_[0] == axes_[2]; }
  bool isTaitBryan() const { return !isProperEuler(); }

  /// SciPy-style name: "ZXZ" (intrinsic) or "zxz" (extrinsic).
  std::string name() const;
  /// Spelled out: "intrinsic Z-X'-Z''" or "extrinsic z-x-z (fixed axes)".
  std::string description() const;
  /// The same rotation family read the other way: intrinsic ABC <-> extrinsic cba.
  EulerSequence reversedKind() const { return EulerSequence({axes_[2], axes_[1], axes_[0]}, !intrinsic_); }

  /// The singular values of the middle angle (where gimbal lock occurs), in radians.
  std::array<double, 2> singularMiddleAnglesRad() const;

  friend bool operator==(const EulerSequence&, const EulerSequence&) = default;

 private:
  EulerSequence(std::array<Axis, 3> axes, bool intrinsic) : axes_(axes), intrinsic_(intrinsic) {}
  std::array<Axis, 3> axes_;
  bool intrinsic_;
};

/// Three angles in the order the sequence is written, in radians.
using EulerAnglesRad = std::array<double, 3>;

Mat3 eulerToMatrix(const EulerSequence& seq, const EulerAnglesRad& angles_rad);
/// Directly as the product of three basic-rotation quaternions (no matrix detour).
Quaternion eulerToQuaternion(const EulerSequence& seq, const EulerAnglesRad& angles_rad);

struct EulerSolution {
  EulerSequence sequence;
  EulerAnglesRad angles_rad;                    // the primary branch, ranges as above
  std::optional<EulerAnglesRad> alternative_rad;  // the other branch; none at gimbal lock
  bool gimbal_lock = false;
  /// At gimbal lock: the free combination first + sign * third equals the first angle, with
  /// sign = +1 ("alpha + gamma") or -1 ("alpha - gamma"). 0 when not locked.
  int free_combination_sign = 0;
  /// Distance of the middle angle from its nearest singular value, radians.
  double distance_from_singularity_rad = 0.0;

  /// e.g. "alpha + gamma = 42 deg" (empty when not locked), degrees with `digits` decimals.
  std::string freeCombinationText(int digits = 6) const;
};

/// Extraction from a rotation matrix, directly from its entries: the middle angle from an
/// atan2 of an entry against the hypotenuse of two others (never an arcsin or arccos, so a
/// rounding error cannot push it past 1), the outer angles from atan2 pairs.
EulerSolution matrixToEuler(const Mat3& r, const EulerSequence& seq,
                            double gimbal_tolerance_rad = kGimbalToleranceRad);
/// Extraction from a unit quaternion directly (Bernardes & Viollet 2022, the method SciPy
/// uses): half-angle sums and differences from atan2 of component pairs, accurate up to and
/// at the singularity. A non-unit quaternion is normalized first.
EulerSolution quaternionToEuler(const Quaternion& q, const EulerSequence& seq,
                                double gimbal_tolerance_rad = kGimbalToleranceRad);

/// The extraction for the other reading of `s.sequence` (intrinsic ABC <-> extrinsic cba, see
/// reversedKind()) without extracting again: away from gimbal lock both extractions above
/// compute the same three angles for the two readings and only write them in the opposite
/// order, so the angles and the other branch are reversed and the rest is kept. At gimbal lock
/// the two readings zero different angles: std::nullopt (extract that reading itself).
std::optional<EulerSolution> otherReading(const EulerSolution& s);

}  // namespace rotlab
