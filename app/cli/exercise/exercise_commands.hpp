#pragma once
// The exercise subcommands of `rotlab`:
//   rotlab exercise new --kind K [--seed N] [--json]
//   rotlab exercise solve FILE[:ID] | TEXT [--sequence SEQ]
//   rotlab exercise sheet [--count N --kinds K,... --seed S | --exercises FILE] --out sheet.md|.html [--key key.json]
//   rotlab check --exercise FILE[:ID]|TEXT --answer "..."      exit 0 correct, 1 wrong, 2 bad input
//   rotlab grade --exercises FILE --answers answers.csv --out report.html|.csv|.json
// Bad input is thrown as rotlab::InputError (main() prints it and exits 2).

#include <functional>
#include <utility>
#include <vector>

namespace CLI {
class App;
}

namespace rotlab::cli {

/// Declares `exercise` (with new, solve, sheet), `check` and `grade` as subcommands of `app`.
/// Returns each of them with the function that runs it once parsed (returning the exit status),
/// in the form app.cpp keeps its commands: append them to its list.
std::vector<std::pair<CLI::App*, std::function<int()>>> addExerciseCommands(CLI::App& app);

/// Exit status of `rotlab check` for a wrong answer (0 correct, 2 bad input).
inline constexpr int kExitWrongAnswer = 1;

}  // namespace rotlab::cli
