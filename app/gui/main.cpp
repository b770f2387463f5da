// rotlab-gui: the explorer window, or `--render` for pictures without a window.
#include "gui_options.hpp"
#include "keyframe_file.hpp"
#include "lesson_mode.hpp"
#include "main_window.hpp"
#include "render_mode.hpp"
#include "rotation_model.hpp"
#include "session/session_keeper.hpp"
#include "vtk_opengl_widget.hpp"

#include <QApplication>
#include <QFileInfo>
#include <QMessageBox>

#include <cstdio>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  using namespace rotlab;
  gui::GuiOptions options;
  try {
    options = gui::parseGuiOptions(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const gui::UsageError& e) {
    std::fprintf(stderr, "rotlab-gui: error: %s\n", e.what());
    return 2;
  }
  if (options.help) {
    std::fputs(gui::guiUsage().c_str(), stdout);
    return 0;
  }
  if (options.version) {
    std::printf("rotlab-gui %s\n", ROTLAB_VERSION);
    return 0;
  }
  if (options.render) return gui::runRender(options);
  if (options.export_lesson_path) return gui::runLessonExport(options, argc, argv);
  // --lesson: a malformed lesson or a wrong --step stops here, before any window.
  lesson::Lesson lesson;
  if (options.lesson_path) {
    if (auto error = gui::loadLessonFor(*options.lesson_path, options.lesson_step, lesson)) {
      std::fprintf(stderr, "rotlab-gui: error: %s\n", error->c_str());
      return 2;
    }
  }

  // The window. The surface format must be set before the QApplication exists.
  ui::VtkOpenGLWidget::installDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("rotlab"));
  QApplication::setApplicationName(QStringLiteral("rotlab-gui"));
  QApplication::setApplicationVersion(QStringLiteral(ROTLAB_VERSION));

  ui::RotationModel model;
  // No lost work (issue 6): the last session first, then the arguments override it.
  ui::session::SessionKeeper session(&model);
  // kill / logout / Ctrl+C: save, then quit. Installed first, so a signal during the start
  // (building the VTK panes takes a while) waits in the keeper's pipe for the event loop
  // instead of killing the program.
  session.handleTerminationSignals();
  if (!options.fresh && !ui::session::SessionKeeper::restoreDisabledByEnvironment()) session.restoreModel();
  try {
    if (options.keyframes_path) {
      const ui::KeyframeSet set = ui::loadKeyframeFile(QString::fromStdString(*options.keyframes_path));
      session.keepUnsavedKeyframesBeforeOverride();  // restored keys in no file: a copy, not lost
      if (set.sequence) model.setSequence(*set.sequence);
      if (set.method) model.setMethod(*set.method);
      model.setKeyframes(set.keys);
      model.markKeyframesSaved(QFileInfo(QString::fromStdString(*options.keyframes_path)).absoluteFilePath().toStdString());
    }
    // The lesson replaces the keyframes: restored keys in no file are copied aside first.
    if (options.lesson_path) session.keepUnsavedKeyframesBeforeOverride();
    if (options.rotation_text) {
      if (auto error = model.setFromText(*options.rotation_text)) throw InputError("--rotation: " + *error);
    }
    if (options.sequence) model.setSequence(EulerSequence::parse(*options.sequence));
  } catch (const InputError& e) {
    std::fprintf(stderr, "rotlab-gui: error: %s\n", e.what());
    return 2;
  }
  ui::MainWindow window(&model);
  session.attach(&window);  // layout, status message, unsaved-keyframes prompt on close
  session.startAutosave(ui::session::SessionKeeper::autosaveIntervalFromEnvironment());
  // Test hook (tests/gui/session): the animation plays, so the state changes while autosaving.
  if (qEnvironmentVariableIsSet("ROTLAB_TEST_PLAY")) model.play();
  window.show();
  if (options.lesson_path) window.startLesson(std::move(lesson), options.lesson_step.value_or(1));  // full screen
  return QApplication::exec();
}
