// rotlab convert: one rotation in, any or all representations out.
#include "cli.hpp"
#include "commands.hpp"
#include "input.hpp"
#include "output.hpp"

#include <CLI/CLI.hpp>

#include <memory>

namespace rotlab::cli {
namespace {

constexpr const char* kConvertFooter = R"(Input (exactly one):
  --axis-angle X,Y,Z,ANGLE   any non-zero axis, angle in degrees (radians with --rad)
  --quat W,X,Y,Z             scalar first; normalized if not unit
  --matrix R11,...,R33       row-major; refused unless a rotation within 1e-6 (orthogonality
                             error and |det - 1|), unless --orthonormalize
  --euler SEQ,A,B,C          SEQ in SciPy naming: uppercase intrinsic (ZXZ = Z-X'-Z''), lowercase
                             extrinsic (zxz, fixed axes); angles in the order written
  --rotvec X,Y,Z             rotation vector: axis * angle, its length in degrees (--rad: radians)
  --text "TEXT"              the text form, e.g. "axis-angle 1,1,1 80", "quat 0.766,0.371,0.371,0.371",
                             "euler ZXZ 70.85,63.31,-19.15", "matrix r11,...,r33", "rotvec x,y,z";
                             degrees unless the text ends in "rad" (--rad does not change it)
  --batch FILE               FILE (or - for stdin) holds one text form per line; see below
Negative numbers may follow an option directly: --axis-angle -1,0,0,30.

Batch mode (--batch FILE): one JSON line per input line, in order, each the object of --json
plus "line": N (1-based line number in FILE). Blank lines and lines starting with # are
skipped. A bad line gives {"line": N, "error": "..."} and the others go on; the exit status
is then 2 (0 when every line converted). --to, --rad and --orthonormalize apply to every line.
A line longer than 65536 bytes ends the run (exit 2): a text form is one short line.
The input is streamed (any size, bounded memory); chunks of lines are converted on
--threads N worker threads (default: one per core) and written in input order, so the
output is byte for byte the same for every N; --threads 1 converts on the main thread.

JSON (--json and --batch): {"matrix": [[r11,r12,r13],[r21,r22,r23],[r31,r32,r33]],
  "quaternion": [w,x,y,z] (w >= 0), "axis_angle": {"axis": [x,y,z], "angle": A},
  "rotvec": [x,y,z], "euler": {"ZXZ": {"angles": [a,b,c], "alternative": [a2,b2,c2] or null,
  "gimbal_lock": false}, ...}} with only the keys asked for with --to (at gimbal lock also
  "free_combination"; with --orthonormalize also "orthonormalized"). Numbers at full precision
  (shortest text that reads back exactly); angles in degrees unless --rad.

Examples:
  rotlab convert --axis-angle 1,1,1,80 --to euler:all
      the lecture's exercise: Euler angles of 80 deg about (1,1,1)/sqrt(3), all 24 conventions
  rotlab convert --axis-angle 1,1,1,80 --to euler:ZXZ,zyx --to quat
  rotlab convert --quat 0.766,0.371,0.371,0.371 --to matrix --to axis-angle
  rotlab convert --euler ZYX,30,90,10 --to euler:ZYX    (gimbal lock: only yaw - roll is fixed)
  rotlab convert --matrix 1,0,0,0,0,-1,0,1,0 --json
  rotlab convert --text "rotvec 0,0,1.5708 rad" --rad
  rotlab random --seed 1 --count 1000 | rotlab convert --batch - --to quat --to euler:ZXZ

Exit status: 0 success, 2 bad input (the message on stderr names the problem).)";

}  // namespace

Selection parseConvertSelection(const ConvertOptions& options) {
  Selection selection = parseSelection(options.to, Selection::everything());
  try {
    selection.frame = tools::parseFrame(options.frame);
  } catch (const InputError& e) {
    throw UsageError(std::string("--frame: ") + e.what());
  }
  return selection;
}

namespace {

int runConvert(const ConvertOptions& options) {
  if (options.given_inputs.empty()) {
    throw UsageError("convert needs one input: --axis-angle, --quat, --matrix, --euler, --rotvec, --text or --batch");
  }
  if (options.given_inputs.size() > 1) {
    std::string list;
    for (const auto& name : options.given_inputs) list += (list.empty() ? "" : " and ") + name;
    throw UsageError("convert takes exactly one input, got " + list);
  }
  if (options.given_inputs.front() == "--batch") return runBatch(options);
  if (options.threads != 0) throw UsageError("--threads applies to --batch only");

  const Selection selection = parseConvertSelection(options);
  const std::string& which = options.given_inputs.front();
  InputRotation input = which == "--axis-angle" ? readAxisAngleOption(options.axis_angle, options.radians)
                        : which == "--quat"     ? readQuaternionOption(options.quat)
                        : which == "--matrix"   ? readMatrixOption(options.matrix, options.orthonormalize)
                        : which == "--euler"    ? readEulerOption(options.euler, options.radians)
                        : which == "--rotvec"   ? readRotationVectorOption(options.rotvec, options.radians)
                                                : readRotationTextOption("--text", options.text, options.orthonormalize);
  std::string out;
  if (options.json) {
    JsonWriter json(out);
    json.beginObject();
    writeRepresentations(json, input.rotation, selection, options.radians);
    if (input.orthonormalized) writeOrthonormalized(json, *input.orthonormalized);
    json.endObject();
    out += '\n';
  } else {
    const ReadableOptions readable{options.radians, options.precision};
    appendInputHeader(out, input, readable);
    appendReadable(out, input.rotation, selection, readable);
  }
  writeStdout(out);
  return kExitOk;
}

}  // namespace

Runner addConvert(CLI::App& convert) {
  auto options = std::make_shared<ConvertOptions>();
  convert.footer(kConvertFooter);
  std::vector<std::pair<std::string, CLI::Option*>> inputs;
  const auto input = [&](const char* name, std::string& target, const char* type, const char* help) {
    inputs.emplace_back(name, convert.add_option(name, target, help)->type_name(type));
  };
  input("--axis-angle", options->axis_angle, "X,Y,Z,ANGLE", "Axis and angle");
  input("--quat", options->quat, "W,X,Y,Z", "Quaternion (scalar first)");
  input("--matrix", options->matrix, "R11,...,R33", "Rotation matrix (row-major)");
  input("--euler", options->euler, "SEQ,A,B,C", "Euler angles (SEQ e.g. ZXZ intrinsic, zxz extrinsic)");
  input("--rotvec", options->rotvec, "X,Y,Z", "Rotation vector (axis * angle)");
  input("--text", options->text, "TEXT", "A rotation in the text form, e.g. \"axis-angle 1,1,1 80\"");
  inputs.emplace_back("--batch", convert.add_option("--batch", options->batch,
                                                    "Convert every line of FILE (- for stdin); see below")
                                     ->type_name("FILE"));
  convert.add_option("--to", options->to, kToHelp)->type_name("WHAT")->take_all();
  convert.add_option("--frame", options->frame,
                     "Frame of the code snippets: same (the tool's x, y, z are rotlab's; default) or native "
                     "(the aircraft's turn in the tool's own world)")
      ->type_name("same|native");
  convert.add_option("--threads", options->threads,
                     "Worker threads of --batch (default: one per core; 1: convert on the main thread)")
      ->check(wholeNumber(1, 256))
      ->type_name("N");
  convert.add_flag("--orthonormalize", options->orthonormalize,
                   "Accept any matrix and use the nearest rotation, reporting how far it moved");
  addOutputOptions(convert, options->json, options->radians, options->precision,
                   "Angles in radians (input options and all output)");
  return [options, inputs] {
    options->given_inputs.clear();
    for (const auto& [name, option] : inputs)
      if (option->count() > 0) options->given_inputs.push_back(name);
    return runConvert(*options);
  };
}

}  // namespace rotlab::cli
