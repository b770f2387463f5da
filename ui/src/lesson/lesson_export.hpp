#pragma once
// Lesson export: every step of a lesson as one PNG, as the lesson view shows it -
// the step's text on the left (without speaker notes or key hints), the step's panes on the
// right, rendered off-screen from the step's state - for the course web page
// (`rotlab-gui --export-lesson FILE --out DIR`, `rotlab lesson export`). Needs a QApplication
// and an X display (the panes are VTK renders; run under xvfb-run on a headless machine); no
// window is shown.

#include <rotlab/lesson/lesson.hpp>
#include <rotlab/ui/scene.hpp>

#include <QImage>
#include <QRect>
#include <QSize>
#include <QString>
#include <QStringList>

#include <functional>
#include <memory>
#include <vector>

namespace rotlab::ui {

class RotationModel;

/// Share of the width the text column takes.
inline constexpr double kLessonTextWidthFraction = 0.40;

/// Cells for `count` panes in `area`, as paneGrid() arranges them.
std::vector<QRect> lessonPaneCells(int count, const QRect& area);

/// The scenes of the panes step shows, in the order the lesson view lays them out: the matrix
/// under study, the camera, then the step's panes (all four when it names none). Not updated yet.
std::vector<std::unique_ptr<Scene>> lessonStepScenes(const lesson::Step& step);
/// How many scenes lessonStepScenes() makes.
int lessonStepPaneCount(const lesson::Step& step);

/// The picture of step `step_number` (1-based) at `size`, for a model already in that step's
/// state (LessonController::applyStepState). Throws std::exception with a message.
QImage renderLessonStep(const RotationModel& model, const lesson::Lesson& lesson, int step_number, const QSize& size);

/// "step-01.png" ... (two digits, more when the lesson has 100 steps or more).
QString lessonStepFileName(int step_number, int step_count);

/// Writes DIR/step-NN.png for every step (each written to a temporary file and renamed);
/// creates DIR. `written` is called after each file. Throws IoError when DIR
/// cannot be created or written to (naming it) or when writing a picture fails.
QStringList exportLesson(const lesson::Lesson& lesson, const QString& dir, const QSize& size,
                         const std::function<void(const QString&)>& written = {});

}  // namespace rotlab::ui
