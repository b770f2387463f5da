#include "lesson/lesson_export.hpp"

#include "lesson/lesson_controller.hpp"
#include "lesson/lesson_theme.hpp"
#include "lesson/lesson_view.hpp"
#include "lesson/camera_scene.hpp"
#include "lesson/studied_matrix_scene.hpp"
#include "pane_grid.hpp"
#include <rotlab/ui/rotation_model.hpp>
#include "scene_render.hpp"

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QPainter>
#include <QRegularExpression>
#include <QTemporaryFile>

#include <cmath>
#include <memory>
#include <stdexcept>

namespace rotlab::ui {

std::vector<QRect> lessonPaneCells(int count, const QRect& area) {
  const PaneGrid grid = paneGrid(count);
  const int x = area.x(), y = area.y(), w = area.width(), h = area.height();
  std::vector<QRect> cells;
  for (const PaneGridCell& cell : grid.cells) {
    const int x0 = x + w * cell.column / grid.columns, x1 = x + w * (cell.column + cell.column_span) / grid.columns;
    const int y0 = y + h * cell.row / grid.rows, y1 = y + h * (cell.row + 1) / grid.rows;
    cells.emplace_back(x0, y0, x1 - x0, y1 - y0);
  }
  return cells;
}

QString lessonStepFileName(int step_number, int step_count) {
  const int digits = std::max(2, static_cast<int>(QString::number(step_count).size()));
  return QStringLiteral("step-%1.png").arg(step_number, digits, 10, QLatin1Char('0'));
}

int lessonStepPaneCount(const lesson::Step& step) {
  return (step.matrix ? 1 : 0) + (step.camera ? 1 : 0) +
         (step.panes.empty() ? static_cast<int>(std::size(kAllPanes)) : static_cast<int>(step.panes.size()));
}

std::vector<std::unique_ptr<Scene>> lessonStepScenes(const lesson::Step& step) {
  std::vector<Pane> kinds = step.panes;
  if (kinds.empty()) kinds.assign(std::begin(kAllPanes), std::end(kAllPanes));
  std::vector<std::unique_ptr<Scene>> scenes;
  if (step.matrix) scenes.push_back(std::make_unique<StudiedMatrixScene>());
  if (step.camera) scenes.push_back(std::make_unique<CameraScene>());
  for (Pane kind : kinds) scenes.push_back(makeScene(kind));
  return scenes;
}

QImage renderLessonStep(const RotationModel& model, const lesson::Lesson& lesson, int step_number, const QSize& size) {
  validateRenderOptions({size.width(), size.height(), 1, false});
  const lesson::Step& step = lesson.steps.at(static_cast<std::size_t>(step_number - 1));
  const int text_w = static_cast<int>(std::lround(size.width() * kLessonTextWidthFraction));
  const double scale = size.height() / 1080.0;

  QImage slide(size, QImage::Format_ARGB32_Premultiplied);
  slide.fill(lesson_theme::kBackground);
  QPainter painter(&slide);

  // The text column: a lesson view shown off screen (so its layout and text fitting run).
  {
    LessonView view(LessonView::Audience::Export);
    view.setAttribute(Qt::WA_DontShowOnScreen, true);
    view.setScale(scale);
    view.resize(text_w, size.height());
    view.showStep(lesson, step_number);
    view.show();
    QCoreApplication::processEvents();
    painter.drawImage(QPoint(0, 0), view.grab().toImage());
  }

  // The panes the step shows, each rendered at its cell's size.
  const ViewState state = model.viewState();
  const std::vector<std::unique_ptr<Scene>> scenes = lessonStepScenes(step);
  const QRect area(text_w, 0, size.width() - text_w, size.height());
  const std::vector<QRect> cells = lessonPaneCells(static_cast<int>(scenes.size()), area);
  constexpr int kGapPx = 4;  // a thin dark line between panes
  for (std::size_t i = 0; i < cells.size(); ++i) {
    scenes[i]->update(state);
    const QRect cell = cells[i].adjusted(kGapPx / 2, kGapPx / 2, -kGapPx / 2, -kGapPx / 2);
    const QImage pane = renderScenes({scenes[i].get()}, {cell.width(), cell.height(), 1, false});
    painter.drawImage(cell.topLeft(), pane);
  }
  painter.end();
  return slide.convertToFormat(QImage::Format_RGB32);
}

QStringList exportLesson(const lesson::Lesson& lesson, const QString& dir, const QSize& size,
                         const std::function<void(const QString&)>& written) {
  validateRenderOptions({size.width(), size.height(), 1, false});
  if (!QDir().mkpath(dir)) throw IoError("cannot create the folder '" + dir.toStdString() + "'");
  {
    // Can we write there at all? (A read-only folder should fail before any rendering.)
    QTemporaryFile probe(QDir(dir).filePath(QStringLiteral(".rotlab-write-test-XXXXXX")));
    if (!probe.open())
      throw IoError("cannot write to the folder '" + dir.toStdString() + "': " +
                                  probe.errorString().toStdString());
  }
  RotationModel model;
  const int count = static_cast<int>(lesson.steps.size());
  QStringList files;
  for (int n = 1; n <= count; ++n) {
    LessonController::applyStepState(model, lesson, n);
    const QImage image = renderLessonStep(model, lesson, n, size);
    const QString path = QDir(dir).filePath(lessonStepFileName(n, count));
    writePngAtomically(image, path);
    files << path;
    if (written) written(path);
  }
  // A re-export of a shorter lesson into the same folder: pictures of steps it no longer has
  // (or of another numbering width) would pass for its steps. Only our own names go.
  const QRegularExpression step_name(QStringLiteral("^step-([0-9]{2,})\\.png$"));
  for (const QString& name : QDir(dir).entryList(QDir::Files | QDir::Hidden)) {
    const QRegularExpressionMatch m = step_name.match(name);
    if (!m.hasMatch()) continue;
    bool ok = false;
    const int number = m.captured(1).toInt(&ok);
    if (ok && number >= 1 && number <= count && name == lessonStepFileName(number, count)) continue;
    QFile::remove(QDir(dir).filePath(name));
  }
  return files;
}

}  // namespace rotlab::ui
