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
// degrees are reduced modulo 360 exactly before they become radians (angleRadFromText), so
// "axis-angle 0,0,1 1e12" is exactly -80 deg; a rotvec's components are converted, not reduced
// (its length is the angle). This rule holds in every dialect and for every caller (the CLI's
// options, the answer checker, lessons, the GUI).
// Errors (InputError) name the bad token and what was expected.
//
// Dialects (ParseOptions):
//   plain (the default)   exactly the grammar above; a few keyword spellings are accepted:
//                         quaternion, q; axisangle, axis_angle, aa; rotation-vector,
//                         rotvec_rad, rv; mat, m.
//   answer_spellings      what students type into an answer, in addition to the plain form:
//                         U+2212 MINUS SIGN for '-', the degree sign U+00B0 for "deg"; labels
//                         before '=' dropped ("h = 40, p = 25"); ( ) [ ] { } ; as separators;
//                         "SO(3)" and "O(3)" read as the words so3 and o3; r for matrix; the
//                         unit anywhere, also "degree(s)"/"radian(s)" and glued on ("30deg",
//                         "1.2rad"); no keyword at all (the numbers alone). Other words are
//                         kept (lowered) for the caller, e.g. "rotation" or "yes".
//   orthonormalize        a matrix is projected onto the nearest rotation (nearestRotation)
//                         instead of being refused when it is not a rotation within 1e-6.

#include <rotlab/euler.hpp>
#include <rotlab/matrix.hpp>
#include <rotlab/rotation.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rotlab {

enum class RotationForm { AxisAngle, Quaternion, Euler, Matrix, RotationVector, Identity };

/// The keyword of a form: "axis-angle", "quat", "euler", "matrix", "rotvec", "identity".
std::string formKeyword(RotationForm form);

/// The unit a text gave its angles; Unspecified reads as degrees.
enum class AngleUnit { Unspecified, Degrees, Radians };

/// An angle as written, in radians: radians kept, degrees (also Unspecified) reduced exactly
/// modulo 360 (wrapTo180) and then converted. 1e12 deg is then exactly -80 deg, where
/// 1e12 * pi/180 rad would carry the rounding of a 1.7e10 rad number.
double angleRadFromText(double angle, AngleUnit unit);

/// The largest magnitude an angle written in a text may have, in its own unit (degrees or
/// radians; a rotvec's length likewise): 2^53. Beyond it a double does not hold every whole
/// degree (or radian), so no turn can be read from the number written (the double nearest
/// 1e308 is no number one wrote). checkTextAngle throws InputError naming `what` ("angle")
/// and the value beyond it; angleRadFromText checks every angle with it.
inline constexpr double kLargestTextAngle = 0x1p53;
void checkTextAngle(double angle, AngleUnit unit, std::string_view what);

struct ParseOptions {
  bool orthonormalize = false;    // project a matrix onto SO(3) instead of refusing it
  bool answer_spellings = false;  // the answer dialect (see above)
};

/// A text read into its words, before any rotation is built.
struct RotationWords {
  /// The form's keyword as formKeyword() spells it ("quat" for "q"); empty when the text is
  /// numbers only (answer dialect); with answer spellings any other leading word, lowered.
  std::string keyword;
  std::optional<EulerSequence> sequence;  // after "euler"
  std::vector<double> numbers;            // finite, as written
  AngleUnit unit = AngleUnit::Unspecified;
};
/// Reads the words of a rotation text. The plain dialect also checks the count of numbers
/// of the form (the message names the first extra token); the answer dialect leaves counts
/// to the caller. Throws InputError naming the token that cannot be read.
RotationWords readRotationWords(std::string_view text, const ParseOptions& options = {});

struct ParsedRotation {
  Rotation rotation;
  RotationForm form = RotationForm::Identity;
  std::optional<EulerSequence> sequence;  // for euler
  bool radians = false;                   // the text said "rad"
  std::vector<double> values;             // the numbers as written
  /// With orthonormalize, for a matrix: the projection onto SO(3) and how far it moved.
  std::optional<NearestRotation> orthonormalized;
};

/// The rotation of words read by readRotationWords() (or put together by a caller, e.g. from
/// a command-line option's numbers). The keyword names the form; without one (answer
/// dialect) four numbers are a quaternion and nine a matrix. Throws InputError for a wrong
/// count, an unknown keyword, or numbers that are not that form's rotation.
ParsedRotation rotationFromWords(const RotationWords& words, const ParseOptions& options = {});

/// Parses the text form: rotationFromWords(readRotationWords(text, options), options).
ParsedRotation parseRotation(std::string_view text, const ParseOptions& options = {});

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
/// Parses a comma and/or space separated list of one or more finite numbers, any count; an
/// empty field ("0,,1", a leading or trailing comma) is refused as by parseNumberList, the
/// message starting with `what` ("--t: empty field ...").
std::vector<double> parseNumberSequence(std::string_view text, std::string_view what);
/// One finite number; the message names `token` and `what` it should have been.
double parseNumber(std::string_view token, std::string_view what);

/// Shortest text that reads back as the same double (as std::to_chars writes it), -0 as 0.
std::string formatNumberExact(double value);
/// Fixed-point with `decimals` decimals; values that round to zero print as 0 (never -0).
std::string formatNumberFixed(double value, int decimals);

}  // namespace rotlab
