// rotlab-gui: the explorer window, or `--render` for pictures without a window. Every error
// ends here: a rotlab::Error's message on stderr and its exitCode() (InputError 2, IoError 1).
#include "apply_options.hpp"
#include "gui_options.hpp"
#include "lesson_mode.hpp"
#include <rotlab/ui/main_window.hpp>
#include "render_mode.hpp"
#include "scenes/vtk_text_cache.hpp"
#include <rotlab/ui/rotation_model.hpp>
#include <rotlab/ui/session_keeper.hpp>
#include "vtk_opengl_widget.hpp"

#include <QApplication>
#include <QUndoStack>

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace {

using namespace rotlab;

int runWindow(const gui::GuiOptions& options, int argc, char** argv) {
  // --lesson: a malformed lesson or a wrong --step stops here, before any window.
  lesson::Lesson lesson;
  if (options.lesson_path) lesson = gui::loadLessonFor(*options.lesson_path, options.lesson_step);

  // Before the QApplication exists (the surface format is read then).
  ui::VtkOpenGLWidget::prepareProcess();
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("rotlab"));
  QApplication::setApplicationName(QStringLiteral("rotlab-gui"));
  QApplication::setApplicationVersion(QStringLiteral(ROTLAB_VERSION));

  ui::RotationModel model;
  // No lost work: the last session first, then the arguments override it.
  ui::session::SessionKeeper session(&model);
  // kill / logout / Ctrl+C: save, then quit. Installed first, so a signal during the start
  // (building the VTK panes takes a while) waits in the keeper's pipe for the event loop
  // instead of killing the program.
  session.handleTerminationSignals();
  // Without a session (the first start, --fresh, a session set aside) the window opens on an
  // inviting orientation; a restored session replaces it.
  gui::applyFirstStartState(model);
  if (!options.fresh && !ui::session::SessionKeeper::restoreDisabledByEnvironment()) session.restoreModel();
  // Restored keys in no file are copied aside before a keyframe file or a lesson replaces them.
  gui::applyOptionsToModel(model, options, [&session] { session.keepUnsavedKeyframesBeforeOverride(); });
  if (options.lesson_path) session.keepUnsavedKeyframesBeforeOverride();
  ui::MainWindow window(&model);  // the default layout; attach() restores the session's
  session.attach(&window);  // layout, status message, unsaved-keyframes prompt on close
  session.startAutosave(ui::session::SessionKeeper::autosaveIntervalFromEnvironment());
  // Test hook (tests/gui/session): the animation plays, so the state changes while autosaving.
  if (qEnvironmentVariableIsSet("ROTLAB_TEST_PLAY")) model.play();
  model.undoStack()->clear();  // the start (session, arguments) is not an undo step
  window.show();
  gui::applyPresenterOptions(window, options);
  if (options.lesson_path) window.startLesson(std::move(lesson), static_cast<int>(options.lesson_step.value_or(1)));  // full screen
  return QApplication::exec();
}

int run(int argc, char** argv) {
  const gui::GuiOptions options = gui::parseGuiOptions(std::vector<std::string>(argv + 1, argv + argc));
  if (options.help) {
    std::fputs(gui::guiUsage().c_str(), stdout);
    return 0;
  }
  if (options.version) {
    std::printf("rotlab-gui %s\n", ROTLAB_VERSION);
    return 0;
  }
  // Every mode draws texts with VTK (the window's panes, --render, --export-lesson).
  ui::detail::prepareVtkTextCache();
  if (options.render) {
    gui::runRender(options, argc, argv);
    return 0;
  }
  if (options.export_lesson_path) {
    gui::runLessonExport(options, argc, argv);
    return 0;
  }
  return runWindow(options, argc, argv);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const rotlab::Error& e) {
    std::fprintf(stderr, "rotlab-gui: error: %s\n", e.what());
    return e.exitCode();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rotlab-gui: internal error: %s\n", e.what());
    return 1;
  }
}
