#pragma once
// The one text form for rotations, shared by the CLI, exercise files and the GUI's input
// boxes. Words and numbers are separated by spaces and/or commas:
//
//   axis-angle X,Y,Z ANGLE        e.g. "axis-angle 1,1,1 80"    (axis need not be unit)
//   quat W,X,Y,Z                  e.g. "quat 0.766,0.371,0.371,0.371"  (scalar first)
//   euler SEQ A,B,C               e.g. "euler ZXZ 70.85,63.31,-19.15"  (SciPy names)
//   matrix R11,R12,...,R33        row-major, must be a rotation within 1e-6
//   rotvec X,Y,Z                  rotation vector, its length the angle
//   identity
//
// Angles are degrees unless the word "rad" ends the text ("deg" may be written too). Angles in
// degrees are reduced modulo 360 exactly before they become radians, so "axis-angle 0,0,1 1e12"
// is exactly -80 deg; a rotvec's components are converted, not reduced (its length is the angle).
// Errors (InputError) name the bad token and what was expected.

#include <rotlab/euler.hpp>
#include <rotlab/rotation.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rotlab {

enum class RotationForm { AxisAngle, Quaternion, Euler, Matrix, RotationVector, Identity };

/// The keyword of a form: "axis-angle", "quat", "euler", "matrix", "rotvec", "identity".
std::string formKeyword(RotationForm form);

struct ParsedRotation {
  Rotation rotation;
  RotationForm form;
  std::optional<EulerSequence> sequence;  // for euler
  bool radians = false;                   // the text said "rad"
  std::vector<double> values;             // the numbers as written
};

/// Parses the text form; throws InputError naming the offending token.
ParsedRotation parseRotation(std::string_view text);

struct FormatOptions {
  bool radians = false;  // angles in radians (and the word "rad" appended)
  int precision = 17;    // significant digits; 17 round-trips every double exactly
};
/// Prints a rotation in the text form; parseRotation(formatRotation(...)) gives it back.
std::string formatRotation(const Rotation& rotation, RotationForm form,
                           const std::optional<EulerSequence>& sequence = std::nullopt,
                           const FormatOptions& options = {});

/// Parses a comma and/or space separated list of exactly `expected_count` finite numbers.
/// `what` names the list in messages ("axis-angle needs 4 numbers X,Y,Z,ANGLE ...").
std::vector<double> parseNumberList(std::string_view text, std::size_t expected_count,
                                    std::string_view what);
/// One finite number; the message names `token` and `what` it should have been.
double parseNumber(std::string_view token, std::string_view what);

/// Shortest text that reads back as the same double (std::to_chars), with -0 printed as 0.
std::string formatNumberExact(double value);
/// Fixed-point with `decimals` decimals; values that round to zero print as 0 (never -0).
std::string formatNumberFixed(double value, int decimals);

}  // namespace rotlab
