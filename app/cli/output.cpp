#include "output.hpp"

#include "cli.hpp"

#include <rotlab/angle.hpp>
#include <rotlab/support/text.hpp>
#include <rotlab/text_form.hpp>


#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace rotlab::cli {
namespace {

double angleOut(double angle_rad, bool radians) { return radians ? angle_rad : radToDeg(angle_rad); }
const char* unitWord(bool radians) { return radians ? "rad" : "deg"; }

std::string padLeft(const std::string& s, std::size_t width) {
  return s.size() >= width ? s : std::string(width - s.size(), ' ') + s;
}
std::string padRight(const std::string& s, std::size_t width) {
  return s.size() >= width ? s : s + std::string(width - s.size(), ' ');
}

std::string tuple(const double* values, std::size_t count, int decimals) {
  std::string text = "(";
  for (std::size_t i = 0; i < count; ++i) {
    if (i > 0) text += ", ";
    text += formatNumberFixed(values[i], decimals);
  }
  return text + ")";
}

// Three significant digits for the small diagnostic numbers of a header note.
std::string brief(double value) {
  if (!std::isfinite(value)) throw std::logic_error("non-finite value in a note");
  if (value == 0.0) return "0";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", value);
  return buffer;
}

constexpr std::size_t kLabelWidth = 28;
std::string label(const char* text) { return padRight(std::string("  ") + text, kLabelWidth); }

void appendEulerTable(std::string& out, const Rotation& rotation, const std::vector<EulerSequence>& sequences,
                      const ReadableOptions& options) {
  const bool rad = options.radians;
  out += "Euler angles (";
  out += unitWord(rad);
  out += "): alpha, beta, gamma in the order the sequence is written\n";
  out += "  intrinsic ABC (uppercase): R = R_A(alpha) R_B(beta) R_C(gamma), each turn about the moving axes\n";
  out += "  extrinsic abc (lowercase): R = R_c(gamma) R_b(beta) R_a(alpha): alpha about the fixed axis a first, then beta, gamma\n";
  out += rad ? "  ranges: alpha, gamma in (-pi, pi]; beta in [0, pi] (proper Euler) or [-pi/2, pi/2] (Tait-Bryan)\n"
             : "  ranges: alpha, gamma in (-180, 180]; beta in [0, 180] (proper Euler) or [-90, 90] (Tait-Bryan)\n";
  out += "  the other branch is the second solution; at gimbal lock gamma is set to 0 and only a combination is fixed\n\n";

  struct Row {
    std::string name, description;
    std::array<std::string, 3> angles;
    std::array<std::string, 3> other;
    std::string note;
  };
  std::vector<Row> rows;
  rows.reserve(sequences.size());
  std::size_t description_width = std::string("convention").size();
  std::size_t number_width = 1;
  for (const EulerSolution& solution : rotation.euler(sequences)) {
    const EulerSequence& sequence = solution.sequence;
    Row row;
    row.name = sequence.name();
    row.description = sequence.description();
    for (std::size_t i = 0; i < 3; ++i) {
      row.angles[i] = formatNumberFixed(angleOut(solution.angles_rad[i], rad), options.decimals);
      number_width = std::max(number_width, row.angles[i].size());
    }
    if (solution.alternative_rad) {
      for (std::size_t i = 0; i < 3; ++i) {
        row.other[i] = formatNumberFixed(angleOut((*solution.alternative_rad)[i], rad), options.decimals);
        number_width = std::max(number_width, row.other[i].size());
      }
    }
    if (solution.gimbal_lock) {
      row.note = "gimbal lock: " + freeCombination(solution, rad, options.decimals) + " (gamma set to 0)";
    }
    description_width = std::max(description_width, row.description.size());
    rows.push_back(std::move(row));
  }
  const std::size_t w = number_width + 2;
  out += "  " + padRight("seq", 5) + padRight("convention", description_width) + padLeft("alpha", w) +
         padLeft("beta", w) + padLeft("gamma", w) + "   |  other branch (alpha, beta, gamma)\n";
  for (const auto& row : rows) {
    std::string line = "  " + padRight(row.name, 5) + padRight(row.description, description_width);
    for (const auto& a : row.angles) line += padLeft(a, w);
    line += "   |";
    if (row.note.empty()) {
      for (const auto& a : row.other) line += padLeft(a, w);
    } else {
      line += "  " + row.note;
    }
    out += line + "\n";
  }
}

}  // namespace

Selection Selection::everything() {
  Selection s;
  s.matrix = s.quaternion = s.axis_angle = s.rotvec = true;
  s.euler = EulerSequence::all();
  return s;
}

Selection parseSelection(const std::vector<std::string>& to_values, const Selection& fallback) {
  if (to_values.empty()) return fallback;
  Selection s;
  const auto addSequence = [&s](const EulerSequence& sequence) {
    if (std::find(s.euler.begin(), s.euler.end(), sequence) == s.euler.end()) s.euler.push_back(sequence);
  };
  for (const auto& raw : to_values) {
    const std::string_view value = support::trim(raw);
    if (value == "all") {
      s.matrix = s.quaternion = s.axis_angle = s.rotvec = true;
      for (const auto& sequence : EulerSequence::all()) addSequence(sequence);
    } else if (value == "matrix") {
      s.matrix = true;
    } else if (value == "quat" || value == "quaternion") {
      s.quaternion = true;
    } else if (value == "axis-angle") {
      s.axis_angle = true;
    } else if (value == "rotvec") {
      s.rotvec = true;
    } else if (value == "euler:all" || value == "euler") {
      for (const auto& sequence : EulerSequence::all()) addSequence(sequence);
    } else if (value.substr(0, 6) == "euler:") {
      std::string_view list = value.substr(6);
      if (support::trim(list).empty()) throw UsageError("--to euler: needs a sequence, e.g. euler:ZXZ,xyz or euler:all");
      while (!list.empty()) {
        const auto comma = list.find(',');
        const std::string_view name = support::trim(list.substr(0, comma));
        try {
          addSequence(EulerSequence::parse(name));
        } catch (const InputError& e) {
          throw UsageError("--to " + std::string(value) + ": " + e.what());
        }
        list = comma == std::string_view::npos ? std::string_view{} : list.substr(comma + 1);
      }
    } else if (value.substr(0, 5) == "code:") {
      try {
        for (tools::Tool tool : tools::parseToolList(value.substr(5)))
          if (std::find(s.code.begin(), s.code.end(), tool) == s.code.end()) s.code.push_back(tool);
      } catch (const InputError& e) {
        throw UsageError("--to " + std::string(value) + ": " + e.what());
      }
    } else {
      throw UsageError("unknown --to value '" + std::string(value) +
                       "' (expected all, matrix, quat, axis-angle, rotvec, euler:SEQ[,SEQ...], euler:all, "
                       "code:TOOL[,TOOL...] or code:all)");
    }
  }
  return s;
}

std::string freeCombination(const EulerSolution& solution, bool radians, int decimals) {
  if (!solution.gimbal_lock) return {};
  if (!radians) return solution.freeCombinationText(decimals);
  return std::string("alpha ") + (solution.free_combination_sign < 0 ? "-" : "+") + " gamma = " +
         formatNumberFixed(solution.angles_rad[0], decimals) + " rad";
}

void appendInputHeader(std::string& out, const InputRotation& input, const ReadableOptions& options) {
  out += "Input  " + input.echo + "\n";
  if (input.quaternion_norm && std::abs(*input.quaternion_norm - 1.0L) > 1e-12L) {
    // Significant digits, not fixed decimals: |q| = 1e-320 is not "0.000000" and 4e+307 not 308 digits.
    char norm_text[48];
    std::snprintf(norm_text, sizeof norm_text, "%.*Lg", std::max(options.decimals, 1), *input.quaternion_norm);
    out += std::string("       (|q| = ") + norm_text + ", normalized to a unit quaternion)\n";
  }
  if (input.orthonormalized) {
    const auto& o = *input.orthonormalized;
    out += "       orthonormalized (--orthonormalize): moved by ||M - R||_F = " + brief(o.distance_frobenius) +
           " onto the nearest rotation\n       (input: ||M^T M - I||_F = " + brief(o.input_orthogonality_error) +
           ", det M = " + brief(o.input_determinant) + ")\n";
    if (!o.unique)
      out += "       note: the nearest rotation is not unique: other rotations are exactly as near (as for every\n"
             "       reflection, and a matrix of rank 1 or 0); the rotation below is one of them\n";
  }
  out += "Angles in ";
  out += options.radians ? "radians (--rad)\n" : "degrees\n";
}

void appendReadable(std::string& out, const Rotation& rotation, const Selection& selection,
                    const ReadableOptions& options) {
  const bool rad = options.radians;
  const int d = options.decimals;
  if (selection.matrix) {
    const auto rows = matrixRows(rotation.matrix());
    std::array<std::string, 9> cells;
    std::size_t width = 0;
    for (std::size_t i = 0; i < 9; ++i) {
      cells[i] = formatNumberFixed(rows[i], d);
      width = std::max(width, cells[i].size());
    }
    out += "\nMatrix R (active, column vectors: v' = R v)\n";
    for (std::size_t row = 0; row < 3; ++row) {
      out += "  [";
      for (std::size_t col = 0; col < 3; ++col) out += padLeft(cells[3 * row + col], width + 2);
      out += " ]\n";
    }
  }
  if (selection.quaternion || selection.axis_angle || selection.rotvec) out += "\n";
  if (selection.quaternion) {
    const auto& q = rotation.quaternion();
    const double wxyz[4] = {q.w, q.x, q.y, q.z};
    out += label("Quaternion (w, x, y, z)") + tuple(wxyz, 4, d) + "\n";
  }
  if (selection.axis_angle) {
    const AxisAngle aa = rotation.axisAngle();
    const double axis[3] = {aa.axis.x, aa.axis.y, aa.axis.z};
    out += label("Axis, angle") + "axis " + tuple(axis, 3, d) + ", angle " +
           formatNumberFixed(angleOut(aa.angle_rad, rad), d) + " " + unitWord(rad) + "\n";
  }
  if (selection.rotvec) {
    const Vec3 v = rotation.rotationVector();
    const double rv[3] = {angleOut(v.x, rad), angleOut(v.y, rad), angleOut(v.z, rad)};
    out += label("Rotation vector") + tuple(rv, 3, d) + " " + unitWord(rad) + "  (axis * angle)\n";
  }
  if (!selection.euler.empty()) {
    out += "\n";
    appendEulerTable(out, rotation, selection.euler, options);
  }
  // Snippets are printed as they are, unindented, so that they paste.
  for (std::size_t i = 0; i < selection.code.size(); ++i) {
    const tools::Tool tool = selection.code[i];
    if (i > 0 || selection.matrix || selection.quaternion || selection.axis_angle || selection.rotvec ||
        !selection.euler.empty())
      out += "\n";
    std::string heading = "--- " + tools::convention(tool).name + " (code:" + tools::keyword(tool) + ", frame " +
                          tools::keyword(selection.frame) + ") ";
    if (heading.size() < 72) heading.resize(72, '-');
    out += heading + "\n" + tools::snippet(rotation, tool, selection.frame);
  }
}

// ---- JSON ------------------------------------------------------------------------------------

void writeRepresentations(JsonWriter& json, const Rotation& rotation, const Selection& selection, bool radians) {
  if (selection.matrix) {
    const auto rows = matrixRows(rotation.matrix());
    json.key("matrix").beginArray();
    for (std::size_t row = 0; row < 3; ++row) json.numbers(rows.data() + 3 * row, 3);
    json.endArray();
  }
  if (selection.quaternion) {
    const auto& q = rotation.quaternion();
    const double wxyz[4] = {q.w, q.x, q.y, q.z};
    json.key("quaternion").numbers(wxyz, 4);
  }
  if (selection.axis_angle) {
    const AxisAngle aa = rotation.axisAngle();
    const double axis[3] = {aa.axis.x, aa.axis.y, aa.axis.z};
    json.key("axis_angle").beginObject().key("axis").numbers(axis, 3);
    json.key("angle").number(angleOut(aa.angle_rad, radians)).endObject();
  }
  if (selection.rotvec) {
    const Vec3 v = rotation.rotationVector();
    const double rv[3] = {angleOut(v.x, radians), angleOut(v.y, radians), angleOut(v.z, radians)};
    json.key("rotvec").numbers(rv, 3);
  }
  if (!selection.euler.empty()) {
    json.key("euler").beginObject();
    for (const EulerSolution& solution : rotation.euler(selection.euler)) {
      const EulerSequence& sequence = solution.sequence;
      double angles[3];
      for (std::size_t i = 0; i < 3; ++i) angles[i] = angleOut(solution.angles_rad[i], radians);
      json.key(sequence.name()).beginObject().key("angles").numbers(angles, 3);
      json.key("alternative");
      if (solution.alternative_rad) {
        for (std::size_t i = 0; i < 3; ++i) angles[i] = angleOut((*solution.alternative_rad)[i], radians);
        json.numbers(angles, 3);
      } else {
        json.null();
      }
      json.key("gimbal_lock").boolean(solution.gimbal_lock);
      if (solution.gimbal_lock) json.key("free_combination").string(freeCombination(solution, radians, 6));
      json.endObject();
    }
    json.endObject();
  }
  if (!selection.code.empty()) {
    json.key("code").beginObject();
    for (tools::Tool tool : selection.code)
      json.key(tools::keyword(tool)).string(tools::snippet(rotation, tool, selection.frame));
    json.endObject();
  }
}

void writeOrthonormalized(JsonWriter& json, const NearestRotation& report) {
  json.key("orthonormalized").beginObject();
  json.key("distance_frobenius").number(report.distance_frobenius);
  json.key("input_orthogonality_error").number(report.input_orthogonality_error);
  json.key("input_determinant").number(report.input_determinant);
  json.key("unique").boolean(report.unique);
  json.endObject();
}

}  // namespace rotlab::cli
