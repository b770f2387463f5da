#pragma once
// Running a program from a GUI test (rotlab-gui, rotlab, poppler's tools): its exit code (-1
// when it crashed or did not end in time), its stdout and its stderr (as UTF-8).

#include <QProcess>
#include <QString>
#include <QStringList>

#include <gtest/gtest.h>

namespace rotlab::test {

struct ProcessRun {
  int exit_code = -1;
  QString out;
  QString err;
};

inline ProcessRun runProcess(const QString& program, const QStringList& args, int timeout_ms = 240000) {
  QProcess p;
  p.start(program, args);
  EXPECT_TRUE(p.waitForFinished(timeout_ms)) << program.toStdString() << " " << args.join(' ').toStdString();
  return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAllStandardOutput()),
          QString::fromUtf8(p.readAllStandardError())};
}

#ifdef ROTLAB_GUI_EXE
/// rotlab-gui of this build.
inline ProcessRun runGui(const QStringList& args, int timeout_ms = 240000) {
  return runProcess(QStringLiteral(ROTLAB_GUI_EXE), args, timeout_ms);
}
#endif

}  // namespace rotlab::test
