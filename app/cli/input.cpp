#include "input.hpp"

#include <rotlab/angle.hpp>
#include <rotlab/text_form.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace rotlab::cli {
namespace {

constexpr std::string_view kSpace = " \t\r\n\f\v";

std::string joinNumbers(const double* values, std::size_t count) {
  std::string text;
  for (std::size_t i = 0; i < count; ++i) {
    if (i > 0) text += ',';
    text += formatNumberExact(values[i]);
  }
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

// The nine numbers of a matrix input; refused unless a rotation within 1e-6, or projected
// onto the nearest rotation with `orthonormalize` (recording how far it moved).
InputRotation readMatrixNumbers(std::string_view value, bool orthonormalize) {
  const auto v = parseNumberList(value, 9, "matrix needs 9 numbers R11,R12,...,R33 (row-major)");
  std::array<double, 9> rows{};
  std::copy(v.begin(), v.end(), rows.begin());
  const Mat3 m = matrixFromRows(rows);
  InputRotation in{Rotation::identity(), "matrix " + joinNumbers(v.data(), 9), {}, {}};
  if (orthonormalize) {
    in.orthonormalized = nearestRotation(m);
    const NearestRotation& n = *in.orthonormalized;
    // Entries near the double range overflow inside the projection (seen with 1e308).
    if (!n.quaternion.isFinite() || !std::isfinite(n.distance_frobenius) || !std::isfinite(n.input_orthogonality_error) ||
        !std::isfinite(n.input_determinant)) {
      throw InputError("matrix '" + joinNumbers(v.data(), 9) +
                       "' is too large to orthonormalize; expected entries of a nearly orthogonal matrix");
    }
    in.rotation = Rotation::fromQuaternion(n.quaternion);
  } else {
    in.rotation = Rotation::fromMatrix(m);
  }
  return in;
}

}  // namespace

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(kSpace);
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(kSpace);
  return text.substr(first, last - first + 1);
}

InputRotation readAxisAngleOption(std::string_view value, bool radians) {
  return namingOption("--axis-angle", [&] {
    const auto v = parseNumberList(value, 4, "axis-angle needs 4 numbers X,Y,Z,ANGLE");
    // Degrees are reduced exactly before they become radians, as in the text form: 1e12 deg
    // is exactly -80 deg, not 4e-7 off it.
    const double angle_rad = radians ? v[3] : degToRad(wrapTo180(v[3]));
    InputRotation in{Rotation::fromAxisAngle(Vec3(v[0], v[1], v[2]), angle_rad), {}, {}, {}};
    in.echo = "axis-angle " + joinNumbers(v.data(), 3) + " " + formatNumberExact(v[3]) + unitSuffix(radians);
    return in;
  });
}

InputRotation readQuaternionOption(std::string_view value) {
  return namingOption("--quat", [&] {
    const auto v = parseNumberList(value, 4, "quat needs 4 numbers W,X,Y,Z (scalar first)");
    const auto q = Quaternion::fromWxyz(v[0], v[1], v[2], v[3]);
    InputRotation in{Rotation::fromQuaternion(q), "quat " + joinNumbers(v.data(), 4), {}, {}};
    // In long double (x86-64: 15-bit exponent) the sum of squares neither overflows nor
    // underflows for any finite doubles, so |q| is shown as it is, never inf or 0.
    long double squared = 0.0L;
    for (const double c : v) squared += static_cast<long double>(c) * static_cast<long double>(c);
    in.quaternion_norm = std::sqrt(squared);
    return in;
  });
}

InputRotation readMatrixOption(std::string_view value, bool orthonormalize) {
  return namingOption("--matrix", [&] { return readMatrixNumbers(value, orthonormalize); });
}

InputRotation readEulerOption(std::string_view value, bool radians) {
  return namingOption("--euler", [&] {
    const std::string_view text = trim(value);
    const auto end = text.find_first_of(", \t");
    const std::string_view name = text.substr(0, end);
    const auto sequence = EulerSequence::parse(name);
    const std::string_view rest = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    const auto v = parseNumberList(rest, 3, "euler needs a sequence and 3 angles SEQ,A,B,C");
    EulerAnglesRad angles_rad{};
    for (std::size_t i = 0; i < 3; ++i) angles_rad[i] = radians ? v[i] : degToRad(wrapTo180(v[i]));
    return InputRotation{Rotation::fromEuler(sequence, angles_rad),
                         "euler " + sequence.name() + " " + joinNumbers(v.data(), 3) + unitSuffix(radians),
                         {},
                         {}};
  });
}

InputRotation readRotationVectorOption(std::string_view value, bool radians) {
  return namingOption("--rotvec", [&] {
    const auto v = parseNumberList(value, 3, "rotvec needs 3 numbers X,Y,Z (axis * angle)");
    Vec3 rotvec_rad(v[0], v[1], v[2]);
    if (!radians) rotvec_rad *= degToRad(1.0);
    return InputRotation{Rotation::fromRotationVector(rotvec_rad),
                         "rotvec " + joinNumbers(v.data(), 3) + unitSuffix(radians), {}, {}};
  });
}

InputRotation readRotationText(std::string_view text, bool orthonormalize) {
  const std::string_view t = trim(text);
  constexpr std::string_view kMatrixWord = "matrix";
  const bool is_matrix = t.substr(0, kMatrixWord.size()) == kMatrixWord &&
                         (t.size() == kMatrixWord.size() || t[kMatrixWord.size()] == ',' ||
                          kSpace.find(t[kMatrixWord.size()]) != std::string_view::npos);
  if (orthonormalize && is_matrix) {
    std::string_view numbers = t.substr(kMatrixWord.size());
    if (!numbers.empty() && numbers.front() == ',') numbers.remove_prefix(1);
    InputRotation in = readMatrixNumbers(numbers, true);
    in.echo = std::string(t);
    return in;
  }
  ParsedRotation parsed = parseRotation(t);
  return InputRotation{parsed.rotation, std::string(t), {}, {}};
}

InputRotation readRotationTextOption(std::string_view option, std::string_view text, bool orthonormalize) {
  return namingOption(option, [&] { return readRotationText(text, orthonormalize); });
}

Vec3 readVector(std::string_view value, std::string_view what) {
  const auto v = parseNumberList(value, 3, what);
  return {v[0], v[1], v[2]};
}

std::vector<double> readNumberSequence(std::string_view value, std::string_view what) {
  std::vector<double> numbers;
  std::size_t pos = 0;
  const std::string_view separators = ", \t";
  while (pos < value.size()) {
    const auto start = value.find_first_not_of(separators, pos);
    if (start == std::string_view::npos) break;
    const auto end = std::min(value.find_first_of(separators, start), value.size());
    numbers.push_back(parseNumber(value.substr(start, end - start), what));
    pos = end;
  }
  if (numbers.empty()) throw InputError(std::string(what) + ": expected at least one number, got '" + std::string(value) + "'");
  return numbers;
}

}  // namespace rotlab::cli
