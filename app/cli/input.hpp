#pragma once
// Reading rotations and vectors from command-line arguments. The parsing of numbers and of the
// text form, and every construction of a rotation, is the library's (text_form.hpp,
// rotation.hpp); this file only routes options to it and restates the input for the header.

#include <rotlab/matrix.hpp>
#include <rotlab/rotation.hpp>
#include <rotlab/support/text.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rotlab::cli {

struct InputRotation {
  Rotation rotation;
  std::string echo;  // the input restated in the text form, e.g. "axis-angle 1,1,1 80"
  /// Set when a matrix was projected onto SO(3) (--orthonormalize): how far it moved.
  std::optional<NearestRotation> orthonormalized;
  /// |q| of a --quat input, which is normalized (reported when it was not 1). long double:
  /// |q| of four finite doubles may exceed the double range (1e308 each) or underflow its square.
  std::optional<long double> quaternion_norm;
};

/// The input options of `convert`. `radians`: the option's angles are radians.
InputRotation readAxisAngleOption(std::string_view value, bool radians);
InputRotation readQuaternionOption(std::string_view value);
InputRotation readMatrixOption(std::string_view value, bool orthonormalize);
InputRotation readEulerOption(std::string_view value, bool radians);
InputRotation readRotationVectorOption(std::string_view value, bool radians);

/// A rotation in the text form (its own unit word decides degrees or radians). With
/// `orthonormalize`, a matrix is projected onto the nearest rotation instead of being
/// refused when it is not a rotation within 1e-6.
InputRotation readRotationText(std::string_view text, bool orthonormalize = false);

/// The same for the value of `option` (e.g. "--from"), which messages then name.
InputRotation readRotationTextOption(std::string_view option, std::string_view text, bool orthonormalize = false);

/// Three finite numbers X,Y,Z; `what` names them in messages.
Vec3 readVector(std::string_view value, std::string_view what);

/// The echo of a text is its trimmed form (support's trim).
using support::trim;

}  // namespace rotlab::cli
