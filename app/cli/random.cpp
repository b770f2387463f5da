// rotlab random: uniformly distributed rotations, reproducible from a seed.
#include "cli.hpp"
#include "commands.hpp"
#include "output.hpp"

#include <rotlab/random.hpp>
#include <rotlab/text_form.hpp>

#include <CLI/CLI.hpp>

#include <cstdint>
#include <memory>

namespace rotlab::cli {
namespace {

struct RandomOptions {
  std::uint64_t seed = 0;
  long long count = 0;
  std::vector<std::string> to;
  bool json = false;
  bool radians = false;
};

constexpr long long kMaxCount = 100'000'000;

constexpr const char* kRandomFooter = R"(Uniform on SO(3) (Shoemake's method); the same seed gives the same rotations on every
platform. Without --json: one line per rotation in the text form ("quat w,x,y,z", 17 digits),
ready for `rotlab convert --batch -`. With --json: one JSON object per line,
{"index": i, ...} with the representations of --to (default quat).

Examples:
  rotlab random --seed 42 --count 3
  rotlab random --seed 42 --count 3 --json --to axis-angle --to euler:ZYX
  rotlab random --seed 1 --count 100000 | rotlab convert --batch - --to euler:ZXZ)";

int runRandom(const RandomOptions& options) {
  if (!options.json && !options.to.empty()) {
    throw UsageError("random: --to applies to the --json output; the plain output is the text form \"quat w,x,y,z\"");
  }
  Selection fallback;
  fallback.quaternion = true;
  const Selection selection = parseSelection(options.to, fallback);
  RandomRotations generator(options.seed);
  std::string out;
  for (long long i = 1; i <= options.count; ++i) {
    const Rotation rotation = Rotation::fromQuaternion(generator.next());
    if (options.json) {
      JsonWriter json(out);
      json.beginObject().key("index").integer(i);
      writeRepresentations(json, rotation, selection, options.radians);
      json.endObject();
    } else {
      out += formatRotation(rotation, RotationForm::Quaternion);
    }
    out += '\n';
    if (out.size() >= (1 << 16)) {
      writeStdout(out);
      out.clear();
    }
  }
  writeStdout(out);
  return kExitOk;
}

}  // namespace

Runner addRandom(CLI::App& app) {
  auto options = std::make_shared<RandomOptions>();
  app.footer(kRandomFooter);
  app.add_option("--seed", options->seed, "Seed (an unsigned 64-bit integer)")
      ->required()
      ->type_name("N")
      ->check([](const std::string& text) { return seedProblem(text); });
  app.add_option("--count", options->count, "How many rotations")
      ->required()
      ->type_name("K")
      ->check(wholeNumber(1, kMaxCount));
  app.add_option("--to", options->to, "With --json: the representations, as for convert --to (default quat)")
      ->type_name("WHAT");
  app.add_flag("--json", options->json, "One JSON object per line");
  app.add_flag("--rad", options->radians, "Output angles in radians (--json)");
  return [options] { return runRandom(*options); };
}

}  // namespace rotlab::cli
