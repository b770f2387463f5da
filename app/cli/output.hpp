#pragma once
// Output of rotations: which representations (--to), the readable text and the JSON object.
//
// JSON numbers are written at full precision: the shortest text that reads back as the same
// double (std::to_chars), -0 as 0. A non-finite number is never printed: JsonWriter throws
// instead (it would be a bug; the library only produces finite values for valid rotations).

#include "command_line.hpp"  // writeStdout, flushStdout
#include "input.hpp"

#include <rotlab/euler.hpp>
#include <rotlab/support/json_writer.hpp>
#include <rotlab/rotation.hpp>
#include <rotlab/tools/conventions.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace rotlab::cli {

/// The representations asked for with --to.
struct Selection {
  bool matrix = false;
  bool quaternion = false;
  bool axis_angle = false;
  bool rotvec = false;
  std::vector<EulerSequence> euler;  // in the order asked for, without repeats
  std::vector<tools::Tool> code;     // snippets for these tools (code:TOOL,...), in that order
  tools::Frame frame = tools::Frame::Same;  // --frame of the snippets

  static Selection everything();
};

/// Reads the --to values: all, matrix, quat, axis-angle, rotvec, euler:SEQ[,SEQ...], euler:all,
/// code:TOOL[,TOOL...], code:all ("all" is every representation, not the snippets).
/// No values: `fallback`. Throws UsageError naming an unknown value or sequence.
Selection parseSelection(const std::vector<std::string>& to_values, const Selection& fallback);

/// The --help text for --to.
inline constexpr const char* kToHelp =
    "Representations to print (repeatable): all (default: every representation with all 24 Euler "
    "conventions), matrix, quat, axis-angle, rotvec, euler:SEQ[,SEQ...] (e.g. euler:ZXZ,xyz), euler:all, "
    "code:TOOL[,TOOL...] (code for scipy, matlab, eigen, glm, threejs, unity, godot, blender, ros), code:all";

struct ReadableOptions {
  bool radians = false;  // angles in radians instead of degrees
  int decimals = 6;
};

/// The readable block for one rotation: aligned matrix, quaternion (w first), axis-angle,
/// rotation vector and a table of Euler angles with both branches and gimbal-lock notes.
void appendReadable(std::string& out, const Rotation& rotation, const Selection& selection,
                    const ReadableOptions& options);
/// "Input  axis-angle 1,1,1 80" plus notes on normalization or orthonormalization.
void appendInputHeader(std::string& out, const InputRotation& input, const ReadableOptions& options);

/// The JSON writer of every command (compact, one object per line in --batch).
using JsonWriter = support::JsonWriter;

/// Writes the selected representations as keys of the object being written:
/// "matrix", "quaternion", "axis_angle", "rotvec", "euler" (angles in degrees unless `radians`),
/// "code" ({"scipy": "...", ...}).
void writeRepresentations(JsonWriter& json, const Rotation& rotation, const Selection& selection, bool radians);
/// "orthonormalized": {"distance_frobenius", "input_orthogonality_error", "input_determinant"}.
void writeOrthonormalized(JsonWriter& json, const NearestRotation& report);


/// The free combination at gimbal lock, e.g. "alpha + gamma = 42 deg".
std::string freeCombination(const EulerSolution& solution, bool radians, int decimals);

}  // namespace rotlab::cli
