// rotlab identify: the convention detective. Which reading of three angles gives the rotation
// they are supposed to stand for (lib/tools identify.hpp)?
#include "cli.hpp"
#include "commands.hpp"
#include "input.hpp"
#include "output.hpp"

#include <rotlab/text_form.hpp>
#include <rotlab/tools/identify.hpp>

#include <CLI/CLI.hpp>

#include <memory>

namespace rotlab::cli {
namespace {

struct IdentifyOptions {
  std::string angles, rotation, matrix;
  double tolerance_deg = 0.01;
  int closest = 5;
  bool json = false;
};

constexpr const char* kIdentifyFooter = R"(Tries every reading of the three angles: each of the 24 Euler sequences (uppercase
intrinsic, lowercase extrinsic), degrees or radians, the angles in the written or the reversed
order, active (the sequence's matrix) or passive (its transpose), and lists those that give the
rotation within --tolerance degrees, plainest first. When none does, it lists the closest
readings with their error. Intrinsic ABC with angles (a, b, c) is extrinsic cba with (c, b, a):
both readings are listed.

--matrix takes a matrix as printed in a book (a few decimals): it is replaced by the nearest
rotation, and refused when that is farther than 0.01 (Frobenius norm).

Examples:
  rotlab identify --angles 30,20,10 --rotation "euler xyz 30,20,10"
  rotlab identify --angles 10,20,30 --matrix 0.8138,-0.4410,0.3785,0.4698,0.8826,0.0180,-0.3420,0.1632,0.9254
  rotlab identify --angles 1,2,3 --rotation "axis-angle 1,1,1 80" --json

Exit status: 0 (also when no reading fits: that is an answer), 2 bad input.)";

void readingJson(JsonWriter& json, const tools::Reading& r) {
  json.beginObject();
  json.key("sequence").string(r.sequence.name());
  json.key("intrinsic").boolean(r.sequence.isIntrinsic());
  json.key("unit").string(r.radians ? "rad" : "deg");
  json.key("order").string(r.reversed ? "reversed" : "written");
  json.key("direction").string(r.passive ? "passive" : "active");
  json.key("error_deg").number(r.error_deg);
  json.key("description").string(r.description());
  json.endObject();
}

int runIdentify(const IdentifyOptions& options) {
  if (options.rotation.empty() && options.matrix.empty())
    throw UsageError("identify needs the rotation the angles should give: --rotation TEXT or --matrix R11,...,R33");
  if (!options.rotation.empty() && !options.matrix.empty())
    throw UsageError("identify takes exactly one rotation the angles should give, got --rotation and --matrix");
  if (!(options.tolerance_deg >= 0.0) || options.tolerance_deg > 180.0)
    throw UsageError("--tolerance " + formatNumberExact(options.tolerance_deg) + " is out of range; expected 0 to 180 degrees");
  const std::vector<double> a = parseNumberList(options.angles, 3, "--angles needs 3 numbers A,B,C");
  Rotation target;
  std::string target_text;
  if (!options.matrix.empty()) {
    // The CLI's own --matrix reader, projecting onto SO(3); refused when the projection is far.
    const InputRotation input = readMatrixOption(options.matrix, /*orthonormalize=*/true);
    const NearestRotation& nearest = *input.orthonormalized;
    if (nearest.distance_frobenius > 0.01)
      throw InputError("--matrix is not a rotation: the nearest rotation is " + formatNumberFixed(nearest.distance_frobenius, 4) +
                       " away (Frobenius norm; det " + formatNumberFixed(nearest.input_determinant, 4) + ")");
    target = input.rotation;
    target_text = "the matrix";
  } else {
    target = readRotationTextOption("--rotation", options.rotation).rotation;
    target_text = options.rotation;
  }
  const std::array<double, 3> angles = {a[0], a[1], a[2]};
  const auto readings = tools::identify(angles, target, options.tolerance_deg);
  const auto matches = tools::matchingReadings(readings, options.tolerance_deg);
  const std::size_t shown = matches.empty() ? std::min<std::size_t>(static_cast<std::size_t>(options.closest), readings.size())
                                            : matches.size();

  std::string out;
  if (options.json) {
    JsonWriter json(out);
    json.beginObject().key("angles").numbers(a.data(), 3).key("tolerance_deg").number(options.tolerance_deg);
    json.key("matches").beginArray();
    for (const auto& r : matches) readingJson(json, r);
    json.endArray().key("closest").beginArray();
    if (matches.empty())
      for (std::size_t i = 0; i < shown; ++i) readingJson(json, readings[i]);
    json.endArray().endObject();
    out += '\n';
  } else {
    const std::string numbers = formatNumberExact(a[0]) + ", " + formatNumberExact(a[1]) + ", " + formatNumberExact(a[2]);
    if (!matches.empty()) {
      out += "The angles " + numbers + " give " + target_text + " read " +
             (matches.size() == 1 ? std::string("this way") : "in any of these " + std::to_string(matches.size()) + " ways") +
             " (within " + formatNumberExact(options.tolerance_deg) + " deg):\n";
    } else {
      out += "No reading of the angles " + numbers + " gives " + target_text + " within " +
             formatNumberExact(options.tolerance_deg) + " deg. The closest:\n";
    }
    for (std::size_t i = 0; i < shown; ++i) {
      const auto& r = matches.empty() ? readings[i] : matches[i];
      std::string line = "  " + std::to_string(i + 1) + ". " + r.description();
      if (line.size() < 76) line.resize(76, ' ');
      out += line + "  error " + formatNumberFixed(r.error_deg, r.error_deg < 0.01 ? 6 : 3) + " deg\n";
    }
  }
  writeStdout(out);
  return kExitOk;
}

}  // namespace

Runner addIdentify(CLI::App& app) {
  auto options = std::make_shared<IdentifyOptions>();
  app.footer(kIdentifyFooter);
  app.add_option("--angles", options->angles, "The three angles, as written")->required()->type_name("A,B,C");
  app.add_option("--rotation", options->rotation, "The rotation they should give, in the text form")->type_name("TEXT");
  app.add_option("--matrix", options->matrix, "... or as a matrix, row-major")->type_name("R11,...,R33");
  app.add_option("--tolerance", options->tolerance_deg, "Largest error of a fitting reading, degrees (default 0.01)")
      ->type_name("DEG");
  app.add_option("--closest", options->closest, "How many closest readings to list when none fits (default 5)")
      ->check(wholeNumber(1, 192))
      ->type_name("N");
  app.add_flag("--json", options->json, "Print JSON instead of the readable text");
  return [options] { return runIdentify(*options); };
}

}  // namespace rotlab::cli
