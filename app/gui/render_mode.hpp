#pragma once
// `rotlab-gui --render`: draws panes into a PNG without showing a window.

#include "gui_options.hpp"

#include <rotlab/error.hpp>

namespace rotlab::gui {

/// The render does not match --reference (or the reference was missing and has now been
/// written): the check failed, exit code 1.
class ReferenceMismatch : public Error {
 public:
  using Error::Error;
  int exitCode() const noexcept override { return 1; }
};

/// Writes the picture (and compares it with --reference). Throws InputError for bad input,
/// IoError when writing fails or there is no X display, ReferenceMismatch (see above).
void runRender(const GuiOptions& options);

}  // namespace rotlab::gui
