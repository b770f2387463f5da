#pragma once
// The rotlab command line: entry point, exit codes and the error type for bad usage.
//
// Exit status: 0 success, 2 bad input (a message on stderr names the problem), 1 an internal
// error (a bug: please report it). Bad rotation input from the library arrives as
// rotlab::InputError; bad usage of the command line (unknown option, two inputs, an unknown
// --to value) as UsageError. main() maps both to exit status 2.

#include <stdexcept>
#include <string>

namespace rotlab::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;
inline constexpr int kExitBadInput = 2;

/// Bad usage of the command line; the message says what was wrong and what was expected.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses the arguments and runs the subcommand; returns the exit status. Throws UsageError or
/// rotlab::InputError for bad input.
int run(int argc, char** argv);

}  // namespace rotlab::cli
