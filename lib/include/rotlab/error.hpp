#pragma once
// The one error vocabulary of rotlab. Every layer (library, exercise engine, lessons, CLI, GUI)
// throws one of these two, and both programs map them to exit codes with exitCode():
//
//   InputError  the user's value is wrong (a token, a file's content, an argument, a field):
//               the message names it and what was expected. Exit code 2; the GUI marks the field.
//   IoError     the system refused (a file cannot be read or written, a folder is missing):
//               the message names the path and the system's reason. Exit code 1; the GUI shows
//               a message box.
//
// Both derive from rotlab::Error, itself a std::runtime_error, so `catch (const Error&)` takes
// every error rotlab reports on purpose; anything else is a bug.

#include <stdexcept>
#include <string>

namespace rotlab {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  /// The process exit code this error ends a command with (InputError 2, IoError 1).
  virtual int exitCode() const noexcept = 0;
};

/// Bad input: a zero axis, NaN, a malformed text or file, not a rotation, an unknown option.
class InputError : public Error {
 public:
  using Error::Error;
  int exitCode() const noexcept override { return kExitCode; }
  static constexpr int kExitCode = 2;
};

/// The system refused: reading or writing a file failed (permission, full disk, missing folder).
class IoError : public Error {
 public:
  using Error::Error;
  int exitCode() const noexcept override { return kExitCode; }
  static constexpr int kExitCode = 1;
};

}  // namespace rotlab
