#pragma once
// `rotlab-gui --render`: draws panes into a PNG, or a vector figure (SVG, PDF, TikZ: by the
// extension of --out), without showing a window.

#include "gui_options.hpp"

#include <rotlab/error.hpp>

namespace rotlab::gui {

/// A check of the render failed: it does not match --reference, the reference is missing, or
/// an --expect-color feature is not there. Exit code 1.
class ReferenceMismatch : public Error {
 public:
  using Error::Error;
  int exitCode() const noexcept override { return 1; }
};

/// Writes the picture to --out, then checks it: every --expect-color, then --reference (a
/// missing reference is never written: the message says where the render is and how to make
/// it the reference). Throws InputError for bad input, IoError when writing fails or there is
/// no X display, ReferenceMismatch naming every failed check (see above).
void runRender(const GuiOptions& options, int argc, char** argv);

}  // namespace rotlab::gui
