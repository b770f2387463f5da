#pragma once
// `rotlab-gui --export-lesson FILE [--out DIR [--size WxH]] [--pdf FILE.pdf ...]`: every step
// of a lesson as DIR/step-01.png ... and/or a PDF handout, without showing a window; and the
// checks `--lesson` needs before the window opens.

#include "gui_options.hpp"

#include <rotlab/lesson/lesson.hpp>

#include <optional>
#include <string>

namespace rotlab::ui {
class MainWindow;
}

namespace rotlab::gui {

/// --projector-screen N and --presenter for the window's lessons. A screen number beyond the
/// screens there are is reported on stderr and the default projector is used.
void applyPresenterOptions(ui::MainWindow& window, const GuiOptions& options);

/// Loads the lesson of --lesson / --export-lesson and checks --step against it. Throws the
/// parser's InputError (naming the file, step and key) or one naming --step and the range.
lesson::Lesson loadLessonFor(const std::string& path, std::optional<long long> step);

/// Writes every step (the PNGs, then the handout). Throws InputError for bad input (the
/// lesson, DIR not creatable or not writable, the handout's folder missing or not writable),
/// IoError when no X display is set or writing a picture or the PDF fails. Creates its own
/// QApplication.
void runLessonExport(const GuiOptions& options, int argc, char** argv);

}  // namespace rotlab::gui
