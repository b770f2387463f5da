#include "lesson_mode.hpp"

#include "lesson/classroom_mode.hpp"
#include "lesson/lesson_export.hpp"
#include "lesson/lesson_handout.hpp"
#include "lesson/lesson_screens.hpp"
#include <rotlab/ui/main_window.hpp>

#include <rotlab/error.hpp>

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QGuiApplication>
#include <QScreen>
#include <QSize>
#include <QTemporaryFile>

#include <cstdio>
#include <cstdlib>

namespace rotlab::gui {

lesson::Lesson loadLessonFor(const std::string& path, std::optional<long long> step) {
  lesson::Lesson lesson = lesson::loadLesson(path);
  const auto count = static_cast<long long>(lesson.steps.size());
  if (step && (*step < 1 || *step > count))
    throw InputError("--step " + std::to_string(*step) + " is out of range: " + path + " has steps 1 to " +
                     std::to_string(count));
  return lesson;
}

void applyPresenterOptions(ui::MainWindow& window, const GuiOptions& o) {
  ui::LessonScreens& screens = *window.classroom()->screens();
  screens.setPresenterForced(o.presenter);
  if (!o.projector_screen) return;
  const auto count = static_cast<int>(QGuiApplication::screens().size());
  if (*o.projector_screen > count) {
    std::fprintf(stderr, "rotlab-gui: --projector-screen %lld: there %s %d screen%s; the projector is the default one\n",
                 *o.projector_screen, count == 1 ? "is" : "are", count, count == 1 ? "" : "s");
    return;
  }
  screens.setProjectorScreen(static_cast<int>(*o.projector_screen - 1));
}

namespace {

// The handout's file: not the lesson itself (InputError), in a folder that exists and takes a
// file (IoError, as for every file written), found before any rendering.
void checkHandoutTarget(const std::string& path, const std::string& lesson_path) {
  const QFileInfo target(QString::fromStdString(path));
  if (target.isDir()) throw InputError("--pdf: '" + path + "' is a folder; give the handout's file name, e.g. handout.pdf");
  if (target.exists() && target.canonicalFilePath() == QFileInfo(QString::fromStdString(lesson_path)).canonicalFilePath())
    throw InputError("--pdf: '" + path + "' is the lesson file itself; give the handout another name, e.g. handout.pdf");
  const QString folder = target.absolutePath();
  if (!QFileInfo(folder).isDir())
    throw IoError("--pdf: cannot write '" + path + "': the folder '" + folder.toStdString() + "' does not exist");
  QTemporaryFile probe(QDir(folder).filePath(QStringLiteral(".rotlab-write-test-XXXXXX")));
  if (!probe.open())
    throw IoError("--pdf: cannot write '" + path + "': the folder '" + folder.toStdString() +
                  "' does not take files: " + probe.errorString().toStdString());
}

}  // namespace

void runLessonExport(const GuiOptions& o, int argc, char** argv) {
  const lesson::Lesson lesson = loadLessonFor(*o.export_lesson_path, std::nullopt);
  const QString dir = QString::fromStdString(o.out_path);
  // The targets first, found before any rendering: a folder the system does not let rotlab
  // create or write into is an IoError, as for every file written.
  if (!o.out_path.empty()) {
    if (!QDir().mkpath(dir)) throw IoError("--out: cannot create the folder '" + o.out_path + "'");
    QTemporaryFile probe(QDir(dir).filePath(QStringLiteral(".rotlab-write-test-XXXXXX")));
    if (!probe.open())
      throw IoError("--out: cannot write to the folder '" + o.out_path + "': " + probe.errorString().toStdString());
  }
  if (!o.pdf_path.empty()) checkHandoutTarget(o.pdf_path, *o.export_lesson_path);
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0')
    throw IoError("--export-lesson needs an X display; on a headless machine run: xvfb-run -a rotlab-gui "
                  "--export-lesson ...");

  QApplication app(argc, argv);
  if (!o.out_path.empty()) {
    const QStringList files =
        ui::exportLesson(lesson, dir, QSize(o.width_px, o.height_px), [](const QString& path) {
          std::printf("wrote %s\n", path.toLocal8Bit().constData());
          std::fflush(stdout);
        });
    std::printf("%lld steps of %s exported to %s (%dx%d)\n", static_cast<long long>(files.size()),
                o.export_lesson_path->c_str(), o.out_path.c_str(), o.width_px, o.height_px);
  }
  if (!o.pdf_path.empty()) {
    ui::HandoutOptions handout;
    handout.steps_per_page = o.per_page;
    handout.notes = o.handout_notes;
    handout.keys = o.handout_key;
    handout.title = o.handout_title;
    handout.page_size = o.letter_paper ? QPageSize::Letter : QPageSize::A4;
    const ui::HandoutSummary done = ui::writeLessonHandout(lesson, QString::fromStdString(o.pdf_path), handout);
    std::string parts = "the title page, " + std::to_string(done.step_pages) + " with the steps";
    if (o.handout_key) parts += ", " + std::to_string(done.answer_pages) + " with the answers";
    std::printf("wrote %s: %d pages (%s)\n", o.pdf_path.c_str(), done.pages, parts.c_str());
  }
}

}  // namespace rotlab::gui
