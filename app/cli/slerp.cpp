// rotlab slerp: interpolate between two rotations, in the lecture's form or the usual one.
#include "cli.hpp"
#include "commands.hpp"
#include "input.hpp"
#include "output.hpp"

#include <rotlab/angle.hpp>
#include <rotlab/interpolation.hpp>
#include <rotlab/text_form.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <array>
#include <memory>
#include <optional>

namespace rotlab::cli {
namespace {

struct SlerpOptions {
  std::string from, to, t, form = "standard";
  bool shortest_flag = false, no_shortest_flag = false;
  std::optional<bool> shortest;  // unset: the form's default
  bool json = false;
  bool radians = false;
  int precision = 6;
};

constexpr const char* kSlerpFooter = R"(Direction: t = 0 gives --from and t = 1 gives --to in both forms.
  standard  slerp(q0, q1, t) = (sin((1-t) W) q0 + sin(t W) q1) / sin W with q0 = --from, q1 = --to
            (default --shortest: q1 is negated first when q0 . q1 < 0, so the shorter arc is taken)
  lecture   s(q1, q2, t) = (q1 q2^-1)^t q2, eq. (40), runs from q2 at t = 0 to q1 at t = 1
            (eq. (41)-(42)), so rotlab passes q2 = --from and q1 = --to. Taken literally by default
            (--no-shortest), as in the lecture: it may go the long way round.
The quaternions used are the canonical ones (w >= 0) of --from and --to; "path_quaternion" is the
interpolated quaternion itself, "quaternion" its canonical sign. t outside [0, 1] extrapolates.

Examples:
  rotlab slerp --from "axis-angle 0,0,1 0" --to "axis-angle 0,0,1 90" --t 0,0.25,0.5,0.75,1
  rotlab slerp --from "quat 0.6,0.8,0,0" --to "quat 0.6,-0.8,0,0" --t 0.5 --form lecture
  rotlab slerp --from "euler ZXZ 10,20,30" --to "euler ZXZ 50,60,70" --t 0.5 --json)";

constexpr double kMaxAbsT = 1000.0;

std::string tupleText(std::initializer_list<double> values, int decimals) {
  std::string text;
  for (const double v : values) text += (text.empty() ? "" : ", ") + formatNumberFixed(v, decimals);
  return "(" + text + ")";
}

int runSlerp(const SlerpOptions& options) {
  const bool lecture = options.form == "lecture";
  const InputRotation from = readRotationTextOption("--from", options.from);
  const InputRotation to = readRotationTextOption("--to", options.to);
  const std::vector<double> ts = parseNumberSequence(options.t, "--t");
  for (const double t : ts) {
    // Extrapolating far beyond [0, 1] only winds round the same arc, and sin(t W) loses digits.
    if (std::abs(t) > kMaxAbsT) {
      throw UsageError("--t value " + formatNumberExact(t) + " is out of range; expected -1000 <= t <= 1000 "
                       "(0 gives --from, 1 gives --to)");
    }
  }
  const Quaternion& q_from = from.rotation.quaternion();
  const Quaternion& q_to = to.rotation.quaternion();
  const bool is_shortest = options.shortest.value_or(!lecture);
  const ShortestPath shortest = is_shortest ? ShortestPath::Yes : ShortestPath::No;

  struct Sample {
    double t;
    Quaternion path;
    Rotation rotation;
  };
  std::vector<Sample> samples;
  for (const double t : ts) {
    // Eq. (40) runs from its second argument to its first: q2 = from, q1 = to.
    const Quaternion path = lecture ? slerpLecture(q_to, q_from, t, shortest) : slerp(q_from, q_to, t, shortest);
    samples.push_back({t, path, Rotation::fromQuaternion(path)});
  }

  std::string out;
  if (options.json) {
    JsonWriter json(out);
    Selection selection;
    selection.matrix = selection.quaternion = selection.axis_angle = selection.rotvec = true;
    const double f[4] = {q_from.w, q_from.x, q_from.y, q_from.z};
    const double g[4] = {q_to.w, q_to.x, q_to.y, q_to.z};
    json.beginObject().key("form").string(options.form).key("shortest").boolean(is_shortest);
    json.key("from").numbers(f, 4).key("to").numbers(g, 4).key("samples").beginArray();
    for (const auto& s : samples) {
      const double p[4] = {s.path.w, s.path.x, s.path.y, s.path.z};
      json.beginObject().key("t").number(s.t).key("path_quaternion").numbers(p, 4);
      writeRepresentations(json, s.rotation, selection, options.radians);
      json.endObject();
    }
    json.endArray().endObject();
    out += '\n';
    writeStdout(out);
    return kExitOk;
  }

  const int d = options.precision;
  const std::string unit = options.radians ? "rad" : "deg";
  out += "From   " + from.echo + "   q = " + tupleText({q_from.w, q_from.x, q_from.y, q_from.z}, d) + "\n";
  out += "To     " + to.echo + "   q = " + tupleText({q_to.w, q_to.x, q_to.y, q_to.z}, d) + "\n";
  out += lecture ? "Form   lecture s(q1, q2, t) = (q1 q2^-1)^t q2 (eq. (40)) with q2 = --from, q1 = --to\n"
                 : "Form   standard slerp(q0, q1, t) with q0 = --from, q1 = --to\n";
  out += "       t = 0 gives --from, t = 1 gives --to; shortest path: ";
  out += is_shortest ? "yes (the far end is negated when the dot product is negative)\n"
                     : "no (taken literally: the long way round when the dot product is negative)\n";
  out += "       dot(q_from, q_to) = " + formatNumberFixed(dot(q_from, q_to), d) + "\n\n";

  constexpr std::size_t kColumns = 5;
  using Cells = std::array<std::string, kColumns>;
  const Cells header{"t", "path quaternion (w, x, y, z)", "axis", "angle (" + unit + ")", "distance to --from (" + unit + ")"};
  std::array<std::size_t, kColumns> width{};
  for (std::size_t i = 0; i < kColumns; ++i) width[i] = header[i].size();
  std::vector<Cells> rows;
  for (const auto& s : samples) {
    const AxisAngle aa = s.rotation.axisAngle();
    const double travelled_rad = angularDistance(q_from, s.rotation.quaternion());
    Cells row{formatNumberExact(s.t), tupleText({s.path.w, s.path.x, s.path.y, s.path.z}, d),
              tupleText({aa.axis.x, aa.axis.y, aa.axis.z}, d),
              formatNumberFixed(options.radians ? aa.angle_rad : radToDeg(aa.angle_rad), d),
              formatNumberFixed(options.radians ? travelled_rad : radToDeg(travelled_rad), d)};
    for (std::size_t i = 0; i < kColumns; ++i) width[i] = std::max(width[i], row[i].size());
    rows.push_back(std::move(row));
  }
  const auto line = [&](const Cells& cells) {
    std::string text = " ";
    for (std::size_t i = 0; i < kColumns; ++i) {
      const std::string pad(width[i] - cells[i].size(), ' ');
      text += "  ";
      text += (i == 1 || i == 2) ? cells[i] + pad : pad + cells[i];  // tuples left, numbers right
    }
    while (text.back() == ' ') text.pop_back();
    return text + "\n";
  };
  out += line(header);
  for (const auto& row : rows) out += line(row);
  writeStdout(out);
  return kExitOk;
}

}  // namespace

Runner addSlerp(CLI::App& app) {
  auto options = std::make_shared<SlerpOptions>();
  app.footer(kSlerpFooter);
  app.add_option("--from", options->from, "Start rotation in the text form (t = 0)")->required()->type_name("ROT");
  app.add_option("--to", options->to, "End rotation in the text form (t = 1)")->required()->type_name("ROT");
  app.add_option("--t", options->t, "Parameter values T[,T...]")->required()->type_name("T,...");
  app.add_option("--form", options->form, "lecture (eq. (40)) or standard (default)")
      ->check(CLI::IsMember({"lecture", "standard"}))
      ->type_name("FORM");
  auto* shortest = app.add_flag("--shortest", options->shortest_flag, "Take the shorter arc (default for --form standard)");
  auto* no_shortest =
      app.add_flag("--no-shortest", options->no_shortest_flag, "Take the quaternions literally (default for --form lecture)");
  shortest->excludes(no_shortest);
  addOutputOptions(app, options->json, options->radians, options->precision);
  return [options] {
    if (options->shortest_flag) options->shortest = true;
    if (options->no_shortest_flag) options->shortest = false;
    return runSlerp(*options);
  };
}

}  // namespace rotlab::cli
