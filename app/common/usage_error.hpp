#pragma once
// Bad usage of a rotlab program's command line (an unknown option, two inputs, a value out of
// range), shared by rotlab and rotlab-gui. It is an InputError, so both programs report it
// like any bad input: the message on stderr, exit code 2 (rotlab/error.hpp).

#include <rotlab/error.hpp>

namespace rotlab {

/// The message says what was wrong with the arguments and what was expected.
class UsageError : public InputError {
 public:
  using InputError::InputError;
};

}  // namespace rotlab
