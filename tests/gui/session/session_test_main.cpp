// The session tests' main: the OpenGL surface format before the QApplication (as rotlab-gui
// does), test-mode standard paths (never the user's own files), then GoogleTest.
#include "vtk_opengl_widget.hpp"

#include <QApplication>
#include <QStandardPaths>

#include <gtest/gtest.h>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  rotlab::ui::VtkOpenGLWidget::prepareProcess();
  QStandardPaths::setTestModeEnabled(true);
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("rotlab-tests"));
  QApplication::setApplicationName(QStringLiteral("rotlab-gui-session-tests"));
  return RUN_ALL_TESTS();
}
