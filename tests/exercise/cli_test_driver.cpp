// A private `rotlab` holding only the exercise commands, for the CLI tests before (and
// independently of) their wiring into app/cli: the same addExerciseCommands(), the same exit
// codes as app/cli/main.cpp (2 bad input, with "rotlab: error: ..." on stderr).
#include "exercise_commands.hpp"

#include <rotlab/types.hpp>

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  try {
    CLI::App app{"rotlab (exercise commands only, test driver)", "rotlab"};
    app.require_subcommand(1);
    const auto commands = rotlab::cli::addExerciseCommands(app);
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      if (e.get_exit_code() == 0) return app.exit(e);
      std::fprintf(stderr, "rotlab: error: %s\n", e.what());
      return 2;
    }
    for (const auto& [sub, run] : commands)
      if (sub->parsed()) return run();
    return 2;
  } catch (const rotlab::InputError& e) {
    std::fprintf(stderr, "rotlab: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rotlab: internal error: %s\n", e.what());
    return 3;
  }
}
