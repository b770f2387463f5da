#include "input.hpp"

#include <rotlab/support/text.hpp>
#include <rotlab/text_form.hpp>

#include <cmath>

namespace rotlab::cli {
namespace {

std::string joinNumbers(const std::vector<double>& values, std::size_t count) {
  std::string text;
  for (std::size_t i = 0; i < count; ++i) text += (i > 0 ? "," : "") + formatNumberExact(values[i]);
  return text;
}

std::string unitSuffix(bool radians) { return radians ? " rad" : ""; }

// Library errors are re-thrown with the option that carried the value, so the message names
// both the option and the offending token.
template <typename F>
InputRotation namingOption(std::string_view option, F&& read) {
  try {
    return read();
  } catch (const InputError& e) {
    throw InputError(std::string(option) + ": " + e.what());
  }
}

// An option's numbers as the words of the text form: the library builds the rotation (and
// reduces degrees, and orthonormalizes) exactly as it does for a text.
ParsedRotation fromNumbers(RotationForm form, std::vector<double> numbers, bool radians,
                           std::optional<EulerSequence> sequence = std::nullopt, bool orthonormalize = false) {
  RotationWords words;
  words.keyword = formKeyword(form);
  words.sequence = std::move(sequence);
  words.numbers = std::move(numbers);
  words.unit = radians ? AngleUnit::Radians : AngleUnit::Degrees;
  ParseOptions options;
  options.orthonormalize = orthonormalize;
  return rotationFromWords(words, options);
}

}  // namespace

InputRotation readAxisAngleOption(std::string_view value, bool radians) {
  return namingOption("--axis-angle", [&] {
    const auto v = parseNumberList(value, 4, "axis-angle needs 4 numbers X,Y,Z,ANGLE");
    return InputRotation{fromNumbers(RotationForm::AxisAngle, v, radians).rotation,
                         "axis-angle " + joinNumbers(v, 3) + " " + formatNumberExact(v[3]) + unitSuffix(radians), {}, {}};
  });
}

InputRotation readQuaternionOption(std::string_view value) {
  return namingOption("--quat", [&] {
    const auto v = parseNumberList(value, 4, "quat needs 4 numbers W,X,Y,Z (scalar first)");
    InputRotation in{fromNumbers(RotationForm::Quaternion, v, false).rotation, "quat " + joinNumbers(v, 4), {}, {}};
    // In long double (x86-64: 15-bit exponent) the sum of squares neither overflows nor
    // underflows for any finite doubles, so |q| is shown as it is, never inf or 0.
    long double squared = 0.0L;
    for (const double c : v) squared += static_cast<long double>(c) * static_cast<long double>(c);
    in.quaternion_norm = std::sqrt(squared);
    return in;
  });
}

InputRotation readMatrixOption(std::string_view value, bool orthonormalize) {
  return namingOption("--matrix", [&] {
    const auto v = parseNumberList(value, 9, "matrix needs 9 numbers R11,R12,...,R33 (row-major)");
    ParsedRotation p = fromNumbers(RotationForm::Matrix, v, false, std::nullopt, orthonormalize);
    return InputRotation{p.rotation, "matrix " + joinNumbers(v, 9), std::move(p.orthonormalized), {}};
  });
}

InputRotation readEulerOption(std::string_view value, bool radians) {
  return namingOption("--euler", [&] {
    const std::string_view text = trim(value);
    const auto end = text.find_first_of(", \t");
    const auto sequence = EulerSequence::parse(text.substr(0, end));
    const std::string_view rest = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    const auto v = parseNumberList(rest, 3, "euler needs a sequence and 3 angles SEQ,A,B,C");
    return InputRotation{fromNumbers(RotationForm::Euler, v, radians, sequence).rotation,
                         "euler " + sequence.name() + " " + joinNumbers(v, 3) + unitSuffix(radians), {}, {}};
  });
}

InputRotation readRotationVectorOption(std::string_view value, bool radians) {
  return namingOption("--rotvec", [&] {
    const auto v = parseNumberList(value, 3, "rotvec needs 3 numbers X,Y,Z (axis * angle)");
    return InputRotation{fromNumbers(RotationForm::RotationVector, v, radians).rotation,
                         "rotvec " + joinNumbers(v, 3) + unitSuffix(radians), {}, {}};
  });
}

InputRotation readRotationText(std::string_view text, bool orthonormalize) {
  const std::string_view t = trim(text);
  ParseOptions options;
  options.orthonormalize = orthonormalize;
  ParsedRotation parsed = parseRotation(t, options);
  return InputRotation{parsed.rotation, std::string(t), std::move(parsed.orthonormalized), {}};
}

InputRotation readRotationTextOption(std::string_view option, std::string_view text, bool orthonormalize) {
  return namingOption(option, [&] { return readRotationText(text, orthonormalize); });
}

Vec3 readVector(std::string_view value, std::string_view what) {
  const auto v = parseNumberList(value, 3, what);
  return {v[0], v[1], v[2]};
}

}  // namespace rotlab::cli
