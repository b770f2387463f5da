// rotlab align: the minimal rotation taking one vector onto another (the lecture's open
// question on the slide "Rotations from One Vector to Another").
#include "cli.hpp"
#include "commands.hpp"
#include "input.hpp"
#include "output.hpp"

#include <rotlab/align.hpp>
#include <rotlab/text_form.hpp>

#include <CLI/CLI.hpp>

#include <memory>

namespace rotlab::cli {
namespace {

struct AlignOptions {
  std::string from_vector, to_vector;
  std::vector<std::string> to;
  bool json = false;
  bool radians = false;
  int precision = 6;
};

constexpr const char* kAlignFooter = R"(The minimal rotation: axis perpendicular to both vectors, angle between them; lengths are
ignored. Parallel vectors give the identity. Antiparallel vectors: every axis perpendicular to
--from-vector works; rotlab takes the 180 deg turn about the axis s of eq. (13)-(14) built from
--from-vector (ties of eq. (13) broken deterministically), so the answer is reproducible.

Examples:
  rotlab align --from-vector 1,0,0 --to-vector 0,1,0 --to axis-angle
  rotlab align --from-vector 0,0,-1 --to-vector 1,1,1 --json
  rotlab align --from-vector 1,0,0 --to-vector -1,0,0)";

std::string vectorText(const Vec3& v, int decimals) {
  return "(" + formatNumberFixed(v.x, decimals) + ", " + formatNumberFixed(v.y, decimals) + ", " +
         formatNumberFixed(v.z, decimals) + ")";
}

int runAlign(const AlignOptions& options) {
  const Selection selection = parseSelection(options.to, Selection::everything());
  const Vec3 from = readVector(options.from_vector, "--from-vector needs 3 numbers X,Y,Z");
  const Vec3 to = readVector(options.to_vector, "--to-vector needs 3 numbers X,Y,Z");
  const VectorAlignment alignment = alignVectors(from, to);  // validates both vectors
  const Rotation rotation = Rotation::fromQuaternion(alignment.rotation);
  const bool antiparallel = alignment.antiparallel;

  std::string out;
  if (options.json) {
    JsonWriter json(out);
    const double f[3] = {from.x, from.y, from.z};
    const double t[3] = {to.x, to.y, to.z};
    json.beginObject().key("from_vector").numbers(f, 3).key("to_vector").numbers(t, 3);
    json.key("antiparallel").boolean(antiparallel);
    writeRepresentations(json, rotation, selection, options.radians);
    json.endObject();
    out += '\n';
  } else {
    const int d = options.precision;
    // The vectors as given (shortest exact text: 1e-170 stays 1e-170), their directions fixed.
    const auto given = [](const Vec3& v) {
      return "(" + formatNumberExact(v.x) + ", " + formatNumberExact(v.y) + ", " + formatNumberExact(v.z) + ")";
    };
    out += "Align  " + given(from) + " onto " + given(to) + ": the minimal rotation (smallest angle, axis perpendicular to both)\n";
    out += "       check: R from/|from| = " + vectorText(rotation.apply(unitDirection(from, "from")), d) +
           ", to/|to| = " + vectorText(unitDirection(to, "to"), d) + "\n";
    if (antiparallel) {
      out += "       antiparallel: any axis perpendicular to --from-vector works; rotlab uses s of eq. (13)-(14)\n";
    }
    out += "Angles in ";
    out += options.radians ? "radians (--rad)\n" : "degrees\n";
    appendReadable(out, rotation, selection, {options.radians, d});
  }
  writeStdout(out);
  return kExitOk;
}

}  // namespace

Runner addAlign(CLI::App& app) {
  auto options = std::make_shared<AlignOptions>();
  app.footer(kAlignFooter);
  app.add_option("--from-vector", options->from_vector, "The vector to turn, X,Y,Z")->required()->type_name("X,Y,Z");
  app.add_option("--to-vector", options->to_vector, "Its target direction, X,Y,Z")->required()->type_name("X,Y,Z");
  app.add_option("--to", options->to, kToHelp)->type_name("WHAT");
  addOutputOptions(app, options->json, options->radians, options->precision);
  return [options] { return runAlign(*options); };
}

}  // namespace rotlab::cli
