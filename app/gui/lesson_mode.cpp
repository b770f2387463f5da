#include "lesson_mode.hpp"

#include "lesson/lesson_export.hpp"

#include <QApplication>
#include <QDir>
#include <QSize>
#include <QTemporaryFile>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace rotlab::gui {

namespace {
int fail(int code, const std::string& message) {
  std::fprintf(stderr, "rotlab-gui: error: %s\n", message.c_str());
  return code;
}
}  // namespace

std::optional<std::string> loadLessonFor(const std::string& path, std::optional<int> step, lesson::Lesson& out) {
  try {
    out = lesson::loadLesson(path);
  } catch (const std::exception& e) {
    return std::string(e.what());
  }
  const int count = static_cast<int>(out.steps.size());
  if (step && (*step < 1 || *step > count))
    return "--step " + std::to_string(*step) + " is out of range: " + path + " has steps 1 to " + std::to_string(count);
  return std::nullopt;
}

int runLessonExport(const GuiOptions& o, int argc, char** argv) {
  lesson::Lesson lesson;
  if (auto error = loadLessonFor(*o.export_lesson_path, std::nullopt, lesson)) return fail(2, *error);
  const QString dir = QString::fromStdString(o.out_path);
  // The folder first: a wrong --out is bad input, found before any rendering.
  if (!QDir().mkpath(dir)) return fail(2, "--out: cannot create the folder '" + o.out_path + "'");
  {
    QTemporaryFile probe(QDir(dir).filePath(QStringLiteral(".rotlab-write-test-XXXXXX")));
    if (!probe.open())
      return fail(2, "--out: cannot write to the folder '" + o.out_path + "': " + probe.errorString().toStdString());
  }
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0')
    return fail(1, "--export-lesson needs an X display; on a headless machine run: xvfb-run -a rotlab-gui "
                   "--export-lesson ...");

  QApplication app(argc, argv);
  try {
    const QStringList files =
        ui::exportLesson(lesson, dir, QSize(o.width_px, o.height_px), [](const QString& path) {
          std::printf("wrote %s\n", path.toLocal8Bit().constData());
          std::fflush(stdout);
        });
    std::printf("%lld steps of %s exported to %s (%dx%d)\n", static_cast<long long>(files.size()),
                o.export_lesson_path->c_str(), o.out_path.c_str(), o.width_px, o.height_px);
  } catch (const std::invalid_argument& e) {
    return fail(2, e.what());
  } catch (const std::exception& e) {
    return fail(1, e.what());
  }
  return 0;
}

}  // namespace rotlab::gui
