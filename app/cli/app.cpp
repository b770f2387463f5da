// The rotlab command: the subcommands, the top-level help, and CLI11's errors as UsageError.
#include "cli.hpp"
#include "commands.hpp"
#ifdef ROTLAB_WITH_EXERCISES
#include "exercise/exercise_commands.hpp"
#endif
#ifdef ROTLAB_WITH_LESSONS
#include "lesson_commands.hpp"
#endif

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <utility>

namespace rotlab::cli {
namespace {

constexpr const char* kFooter = R"(Conventions: right-handed axes, column vectors, active rotations v' = R v; "first A, then B"
is B A. Quaternions are written scalar first (w, x, y, z) and printed with w >= 0. Angles are
degrees unless --rad. Euler sequences are named as in SciPy: uppercase intrinsic (ZXZ =
"Z-X'-Z''", about the moving axes), lowercase extrinsic (zxz, about the fixed axes).

The text form of a rotation (ROT, --text, --batch lines), degrees unless it ends in "rad":
  axis-angle 1,1,1 80 | quat 0.766,0.371,0.371,0.371 | euler ZXZ 70.85,63.31,-19.15
  matrix r11,r12,...,r33 (row-major) | rotvec x,y,z | identity

Examples:
  rotlab convert --axis-angle 1,1,1,80 --to euler:all
      the lecture's exercise: the Euler angles of 80 deg about (1,1,1)/sqrt(3), all 24 conventions
  rotlab convert --euler ZXZ,70,63,-19 --json
  rotlab convert --batch rotations.txt --to quat > out.jsonl
  rotlab slerp --from "axis-angle 0,0,1 0" --to "axis-angle 0,0,1 90" --t 0,0.5,1
  rotlab align --from-vector 1,0,0 --to-vector 0,1,0
  rotlab compose "axis-angle 1,0,0 90" "axis-angle 0,1,0 90"
  rotlab random --seed 7 --count 5
  rotlab gui                     (the explorer; `rotlab gui --help` lists its options)
  rotlab render --help          (pictures without a window)

Run `rotlab SUBCOMMAND --help` for each subcommand's options and examples.
Exit status: 0 success; 2 bad input or usage (a message on stderr names the problem);
1 the system refused (a file or stream could not be read or written: the message names it
and the system's reason), or an internal error; `rotlab check`: 1 = a wrong answer.)";

}  // namespace

void addOutputOptions(CLI::App& app, bool& json, bool& radians, int& precision, const char* rad_help) {
  app.add_flag("--json", json, "Print JSON instead of the readable text");
  app.add_flag("--rad", radians, rad_help);
  app.add_option("--precision", precision, "Decimals in the readable output (default 6)")
      ->check(wholeNumber(0, 17))
      ->type_name("N");
}

std::string seedProblem(const std::string& text) {
  std::uint64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  const bool digits_only = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (!digits_only) return "'" + text + "' is not a seed; expected an unsigned integer 0 ... 18446744073709551615";
  if (ec == std::errc::result_out_of_range || ptr != end)
    return "'" + text + "' is too large for a seed; expected at most 18446744073709551615 (2^64 - 1)";
  return {};
}

int run(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && (args[0] == "gui" || args[0] == "render")) return handOverToGui(args);
#ifdef ROTLAB_WITH_SERVE
  if (!args.empty() && args[0] == "serve") return handOverToServe(args);
#endif

  CLI::App app{"rotlab " ROTLAB_VERSION
               " - learn and teach 3D rotations (lecture \"Rotations in Computer Graphics\")",
               "rotlab"};
  app.set_version_flag("--version", "rotlab " ROTLAB_VERSION);
  app.require_subcommand(1);
  std::vector<std::pair<CLI::App*, Runner>> commands;
  const auto add = [&](const char* name, const char* description, Runner (*declare)(CLI::App&)) {
    CLI::App* sub = app.add_subcommand(name, description);
    commands.emplace_back(sub, declare(*sub));
  };
  add("convert", "Convert one rotation (or a file of them) into matrix, quaternion, axis-angle, "
                 "rotation vector and Euler angles", addConvert);
  add("slerp", "Interpolate between two rotations (the lecture's eq. (40) or the usual slerp)", addSlerp);
  add("align", "The minimal rotation taking one vector onto another", addAlign);
  add("compose", "Apply rotations one after another (left to right)", addCompose);
  add("random", "Uniform random rotations from a seed", addRandom);
  add("identify", "Which convention do three angles follow? Every reading that gives the rotation", addIdentify);
#ifdef ROTLAB_WITH_EXERCISES
  for (auto& command : addExerciseCommands(app)) commands.push_back(std::move(command));
#endif
#ifdef ROTLAB_WITH_LESSONS
  for (auto& command : addLessonCommands(app)) commands.push_back(std::move(command));
#endif
  // Handed over to rotlab-serve and rotlab-gui before parsing (see above); declared here for
  // the help.
#ifdef ROTLAB_WITH_SERVE
  app.add_subcommand("serve", "Serve the exercises to a class in the browser; the teacher sees the class live "
                              "(runs rotlab-serve ARGS...)");
#endif
  app.add_subcommand("gui", "Open the interactive explorer (runs rotlab-gui ARGS...)");
  app.add_subcommand("render", "Render pictures without a window (runs rotlab-gui --render ARGS...)");
  app.footer(kFooter);  // after the subcommands, which would otherwise inherit it

  if (args.empty()) {
    std::fputs(app.help().c_str(), stderr);
    return kExitBadInput;
  }
  if (args[0].empty() || args[0][0] != '-') {
    const bool known = std::any_of(commands.begin(), commands.end(),
                                   [&](const auto& command) { return command.first->get_name() == args[0]; });
    if (!known) {
      std::string names;
      for (const auto& command : commands) names += command.first->get_name() + ", ";
#ifdef ROTLAB_WITH_SERVE
      names += "serve, ";
#endif
      throw UsageError("unknown subcommand '" + args[0] + "' (expected " + names + "gui or render; see `rotlab --help`)");
    }
  }
  const bool to_run = parseArguments(app, args, [&] {
    // The innermost subcommand parsed: `rotlab exercise new`, whose --help has the option.
    std::string where = "rotlab";
    for (const CLI::App* sub = &app; !sub->get_subcommands().empty();) {
      sub = sub->get_subcommands().front();
      where += " " + sub->get_name();
    }
    return where;
  });
  if (!to_run) return kExitOk;
  for (const auto& [sub, runner] : commands)
    if (sub->parsed()) return runner();
  throw UsageError("no subcommand given (see `rotlab --help`)");
}

}  // namespace rotlab::cli
