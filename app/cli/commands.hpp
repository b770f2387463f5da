#pragma once
// The subcommands. Each add* function declares its options on a CLI11 subcommand and returns
// the function that runs it once parsed (returning the exit status).

#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace rotlab::cli {

using Runner = std::function<int()>;

Runner addConvert(CLI::App& convert);  // convert.cpp (its --batch mode: batch.cpp)
Runner addSlerp(CLI::App& slerp);      // slerp.cpp
Runner addAlign(CLI::App& align);      // align.cpp
Runner addCompose(CLI::App& compose);  // compose.cpp
Runner addRandom(CLI::App& random);    // random.cpp
Runner addIdentify(CLI::App& identify);  // identify.cpp

/// The output options most subcommands share: --json, --rad (described by `rad_help`) and
/// --precision N (decimals of the readable output, 0..17).
void addOutputOptions(CLI::App& app, bool& json, bool& radians, int& precision,
                      const char* rad_help = "Output angles in radians");  // app.cpp

/// Checks the text of a --seed value: decimal digits of an unsigned 64-bit integer. Returns ""
/// when it is one, else the message. (CLI11 alone takes "-1" as 2^64 - 1 and 2^64 or more as
/// 2^64 - 1, so two different typos would silently give the same rotations.) For Option::check.
std::string seedProblem(const std::string& text);  // app.cpp

/// `rotlab gui ARGS...` and `rotlab render ARGS...`: replaces this process by rotlab-gui from
/// the folder of this executable (render passes "--render" first). Returns only on failure,
/// with kExitBadInput after a message on stderr.
int handOverToGui(const std::vector<std::string>& args_after_rotlab);    // handover.cpp
int handOverToServe(const std::vector<std::string>& args_after_rotlab);  // handover.cpp

/// Options of `rotlab convert`, shared with its --batch mode.
struct ConvertOptions {
  std::string axis_angle, quat, matrix, euler, rotvec, text, batch;
  std::vector<std::string> to;
  std::string frame = "same";  // --frame of code snippets: same | native
  bool radians = false;
  bool json = false;
  bool orthonormalize = false;
  int precision = 6;
  int threads = 0;  // --threads of --batch: worker threads; 0: one per core
  std::vector<std::string> given_inputs;  // the input options present, e.g. {"--quat"}
};
int runBatch(const ConvertOptions& options);  // batch.cpp
struct Selection;
/// The --to and --frame of convert (and its batch mode); throws UsageError.
Selection parseConvertSelection(const ConvertOptions& options);  // convert.cpp

}  // namespace rotlab::cli
