#pragma once
// The lesson subcommands of `rotlab`:
//   rotlab lesson check FILE                         parse it; print the numbered steps; exit 0
//   rotlab lesson list                               the shipped lesson (the lecture) and its steps
//   rotlab lesson export FILE --out DIR [--size WxH] check it, then run
//                                                    rotlab-gui --export-lesson FILE --out DIR [--size WxH]
// Bad input is thrown as rotlab::InputError (main() prints it and exits 2).

#include <functional>
#include <utility>
#include <vector>

namespace CLI {
class App;
}

namespace rotlab::cli {

/// Declares `lesson` (with check, list, export) on `app`; returns it with the function that
/// runs it once parsed, in the form app.cpp keeps its commands.
std::vector<std::pair<CLI::App*, std::function<int()>>> addLessonCommands(CLI::App& app);

}  // namespace rotlab::cli
