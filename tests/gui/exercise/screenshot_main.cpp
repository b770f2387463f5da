// exercise_screenshot OUT.png [STATE]: the explorer with the Exercise panel in front, after a
// wrong answer to the lecture's exercise and halfway through its animated solution, saved as
// a screenshot of the whole screen (run under xvfb-run). A tool for looking, not a test.
// `posed`: the lecture's exercise posed with its rotation on screen (the numbers of the answer
// hidden); `correct`: the same after the correct answer is checked (the numbers back).
#include "exercise_panel.hpp"
#include "main_window.hpp"
#include "rotation_model.hpp"
#include "vtk_opengl_widget.hpp"

#include <QApplication>
#include <QCheckBox>
#include <QDockWidget>
#include <QLineEdit>
#include <QScreen>
#include <QStandardPaths>
#include <QTest>
#include <QTimer>

#include <cstdio>

namespace {

/// The panel's widget of that type and object name (the names are listed in exercise_panel.hpp).
template <class W>
W* child(const QWidget* panel, const char* name) {
  return panel->findChild<W*>(QString::fromLatin1(name));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: exercise_screenshot OUT.png [wrong|matrix|practice|posed|correct [DOCK_HEIGHT_PX]]\n");
    return 2;
  }
  rotlab::ui::VtkOpenGLWidget::prepareProcess();
  QStandardPaths::setTestModeEnabled(true);
  QApplication app(argc, argv);
  const QString out = QString::fromLocal8Bit(argv[1]);
  const QString state = argc > 2 ? QString::fromLocal8Bit(argv[2]) : QStringLiteral("wrong");
  rotlab::ui::RotationModel model;
  rotlab::ui::MainWindow window(&model);
  window.resize(1600, 1000);
  window.show();
  auto* dock = window.findChild<QDockWidget*>(QStringLiteral("editor_exercise"));
  auto* panel = window.findChild<rotlab::ui::ExercisePanel*>();
  if (!dock || !panel) return 1;
  dock->raise();
  if (argc > 3) window.resizeDocks({dock}, {QString::fromLocal8Bit(argv[3]).toInt()}, Qt::Vertical);
  if (state == QStringLiteral("matrix")) {
    panel->setExercise(rotlab::exercise::generate(rotlab::exercise::Kind::MatrixToHeadPitchRoll, 4), "seed 4");
    QTest::keyClicks(child<QLineEdit>(panel, "exerciseAnswer"), QStringLiteral("10, 20, 30"));
    panel->checkAnswer();
  } else if (state == QStringLiteral("practice")) {
    child<QCheckBox>(panel, "exercisePractice")->setChecked(true);
    panel->lectureExercise();
    QTest::keyClicks(child<QLineEdit>(panel, "exerciseAnswer"), QStringLiteral("70.85, 63.31, -19.15"));
    panel->checkAnswer();  // correct: the next exercise is served
  } else if (state == QStringLiteral("posed") || state == QStringLiteral("correct")) {
    panel->lectureExercise();
    model.applyPreset(rotlab::ui::Preset::Eighty_deg_about_111);  // the question's rotation on screen
    if (state == QStringLiteral("correct")) {
      QTest::keyClicks(child<QLineEdit>(panel, "exerciseAnswer"), QStringLiteral("70.85, 63.31, -19.15"));
      panel->checkAnswer();
    }
  } else {
    panel->lectureExercise();
    QTest::keyClicks(child<QLineEdit>(panel, "exerciseAnswer"), QStringLiteral("-19.15, 63.31, 70.85"));
    panel->checkAnswer();
    panel->showSolution();
  }
  QTest::qWait(1700);  // into the second stage of the animation
  QScreen* screen = QGuiApplication::primaryScreen();
  const bool ok = screen->grabWindow(0).save(out);
  return ok ? 0 : 1;
}
