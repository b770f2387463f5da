// The GUI tests' main: the OpenGL surface format must be installed before the QApplication
// exists (as rotlab-gui does), then GoogleTest runs inside it.
#include "vtk_opengl_widget.hpp"

#include <QApplication>
#include <QStandardPaths>

#include <gtest/gtest.h>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  rotlab::ui::VtkOpenGLWidget::prepareProcess();
  QStandardPaths::setTestModeEnabled(true);  // never touch the user's settings
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("rotlab-tests"));
  QApplication::setApplicationName(QStringLiteral("rotlab-gui-tests"));
  return RUN_ALL_TESTS();
}
