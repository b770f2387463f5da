#pragma once
// `rotlab-gui --render`: draws panes into a PNG without showing a window.

#include "gui_options.hpp"

namespace rotlab::gui {

/// Returns the exit code: 0 written (and matching the reference, if given), 1 rendering failed
/// or the reference differs / was missing, 2 bad input (message on stderr).
int runRender(const GuiOptions& options);

}  // namespace rotlab::gui
