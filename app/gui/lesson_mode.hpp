#pragma once
// `rotlab-gui --export-lesson FILE --out DIR [--size WxH]` (issue 5): every step of a lesson
// as DIR/step-01.png ... without showing a window; and the checks `--lesson` needs before the
// window opens.

#include "gui_options.hpp"

#include <rotlab/lesson/lesson.hpp>

#include <optional>
#include <string>

namespace rotlab::gui {

/// Loads the lesson of --lesson / --export-lesson and checks --step against it; the message
/// (the parser's, naming the file, step and key; or naming --step and the range) on failure.
std::optional<std::string> loadLessonFor(const std::string& path, std::optional<int> step,
                                         lesson::Lesson& out);

/// Exit code: 0 every step written, 2 bad input (lesson, --size, DIR not creatable or not
/// writable), 1 rendering failed or no X display. Creates its own QApplication.
int runLessonExport(const GuiOptions& options, int argc, char** argv);

}  // namespace rotlab::gui
