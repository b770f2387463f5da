#pragma once
// The rotlab command line: entry point and exit codes.
//
// Errors are rotlab's one vocabulary (rotlab/error.hpp): bad input from the library and bad
// usage of the command line (UsageError, app/common/usage_error.hpp: an unknown option, two
// inputs, an unknown --to value) are InputErrors, exit status 2; a file or stream the system
// refused to read or write is an IoError, exit status 1. main() maps every rotlab::Error to
// its exitCode(); anything else is a bug, reported as an internal error with exit status 1
// (runReportingErrors, app/common/command_line.hpp).

#include "command_line.hpp"

namespace rotlab::cli {

/// Parses the arguments and runs the subcommand; returns the exit status. Throws InputError
/// (UsageError among them) for bad input and IoError when reading or writing fails.
int run(int argc, char** argv);

}  // namespace rotlab::cli
