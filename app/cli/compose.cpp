// rotlab compose: several rotations applied one after another.
#include "cli.hpp"
#include "commands.hpp"
#include "input.hpp"
#include "output.hpp"

#include <CLI/CLI.hpp>

#include <memory>

namespace rotlab::cli {
namespace {

struct ComposeOptions {
  std::vector<std::string> rotations;
  std::vector<std::string> to;
  bool json = false;
  bool radians = false;
  bool orthonormalize = false;
  int precision = 6;
};

constexpr const char* kComposeFooter = R"(Applied left to right: first the first ROT, then the second, ... The result is
R = R_n ... R_2 R_1 as matrices (q_n ... q_2 q_1 as quaternions, eq. (38)), for column vectors
v' = R v. Each ROT is one argument in the text form, so quote it.

Examples:
  rotlab compose "axis-angle 1,0,0 90" "axis-angle 0,1,0 90" --to matrix
      (first 90 deg about x, then 90 deg about y: R = Ry(90) Rx(90))
  rotlab compose "euler ZXZ 30,40,50" "quat 0,0,0,1" --to euler:ZXZ --json)";

int runCompose(const ComposeOptions& options) {
  if (options.rotations.size() < 2) {
    throw UsageError("compose needs at least two rotations ROT ROT [ROT...], got " +
                     std::to_string(options.rotations.size()));
  }
  const Selection selection = parseSelection(options.to, Selection::everything());
  std::vector<InputRotation> inputs;
  for (std::size_t i = 0; i < options.rotations.size(); ++i) {
    try {
      inputs.push_back(readRotationText(options.rotations[i], options.orthonormalize));
    } catch (const InputError& e) {
      throw InputError("rotation " + std::to_string(i + 1) + ": " + e.what());
    }
  }
  Rotation result = inputs.front().rotation;
  for (std::size_t i = 1; i < inputs.size(); ++i) result = result.then(inputs[i].rotation);  // first, then next

  std::string out;
  if (options.json) {
    JsonWriter json(out);
    json.beginObject().key("applied").beginArray();
    for (const auto& in : inputs) json.string(in.echo);
    json.endArray();
    json.key("order").string("left to right: first applied[0], then applied[1], ...; matrix R = R_n ... R_2 R_1");
    writeRepresentations(json, result, selection, options.radians);
    json.endObject();
    out += '\n';
  } else {
    out += "Applied left to right: first (1), then (2), ...\n";
    for (std::size_t i = 0; i < inputs.size(); ++i) out += "  (" + std::to_string(i + 1) + ")  " + inputs[i].echo + "\n";
    std::string product;
    for (std::size_t i = inputs.size(); i >= 1; --i) product += "R" + std::to_string(i) + (i > 1 ? " " : "");
    out += "Result R = " + product + " (v' = R v)\nAngles in ";
    out += options.radians ? "radians (--rad)\n" : "degrees\n";
    appendReadable(out, result, selection, {options.radians, options.precision});
  }
  writeStdout(out);
  return kExitOk;
}

}  // namespace

Runner addCompose(CLI::App& app) {
  auto options = std::make_shared<ComposeOptions>();
  app.footer(kComposeFooter);
  app.add_option("ROT", options->rotations, "Rotations in the text form, applied left to right")->required();
  app.add_option("--to", options->to, kToHelp)->type_name("WHAT");
  app.add_flag("--orthonormalize", options->orthonormalize, "Accept matrices that are nearly rotations");
  addOutputOptions(app, options->json, options->radians, options->precision);
  return [options] { return runCompose(*options); };
}

}  // namespace rotlab::cli
