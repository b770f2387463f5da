#pragma once
// Lesson handout: a lesson as one PDF to print for the class (`rotlab-gui --export-lesson FILE
// --pdf FILE.pdf`, `rotlab lesson export FILE --pdf FILE.pdf`). A title page (the lesson's
// title, its number of steps, the steps with their pages), then every step - its title, its
// text and formulas typeset as in the lesson view (text stays text), the matrix under study,
// the exercise's question, the step's panes drawn from its state, its `try:` line - one or two
// steps per page (with two, a step too long for half a page gets a page of its own), page
// numbers in the footer ("3 / 17"). Speaker notes only when asked for
// (under their step, marked as notes); exercise keys only when asked for, and then on
// "Answers" pages at the end, never beside their question. Needs a QApplication and an X
// display (the panes are VTK scenes), as the PNG export.

#include <rotlab/lesson/lesson.hpp>
#include <rotlab/ui/scene.hpp>

#include <QPageSize>
#include <QRectF>
#include <QString>

#include <functional>
#include <string>
#include <vector>

class QPainter;

namespace rotlab::ui {

struct HandoutOptions {
  int steps_per_page = 1;                          // 1 or 2 (each step that fits half a page)
  bool notes = false;                              // the speaker notes under each step
  bool keys = false;                               // the exercises' keys, on pages at the end
  std::string title;                               // "": the lesson's (or the file's name)
  QPageSize::PageSizeId page_size = QPageSize::A4; // portrait
};

struct HandoutSummary {
  int pages = 0;
  int step_pages = 0;
  int answer_pages = 0;  // 0 without keys
  int exercises = 0;     // steps that pose an exercise
};

/// The scenes (already update()d), each in its own cell of `target` (in the painter's units,
/// points on the handout's pages), arranged as paneGrid() does, in a row or in a column,
/// whichever gives each pane the most room (centred in `target`): captured as vectors (captureVectorPicture) in the Print
/// theme, so a PDF keeps them as shapes and text.
void drawStepFigure(QPainter& painter, const std::vector<Scene*>& scenes, const QRectF& target);

/// The handout's title: options.title, else the lesson's, else the file's name.
QString handoutTitle(const lesson::Lesson& lesson, const HandoutOptions& options);

/// The handout of `lesson` as PDF bytes. `step_done` is called after each step. Throws
/// InputError for bad options (steps_per_page not 1 or 2) and std::exception from rendering.
QByteArray lessonHandoutPdf(const lesson::Lesson& lesson, const HandoutOptions& options,
                            const std::function<void(int step_number)>& step_done = {},
                            HandoutSummary* summary = nullptr);

/// Writes the handout to `path` whole or not at all (a temporary file beside it, renamed when
/// complete). Throws IoError naming `path` when it cannot be written.
HandoutSummary writeLessonHandout(const lesson::Lesson& lesson, const QString& path, const HandoutOptions& options,
                                  const std::function<void(int step_number)>& step_done = {});

}  // namespace rotlab::ui
