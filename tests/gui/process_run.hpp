#pragma once
// Running a program from a GUI test (rotlab-gui, rotlab, poppler's tools): its exit code (-1
// when it crashed or did not end in time), its stdout and its stderr (as UTF-8).

#include "../common/sanitized_build.hpp"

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

/// Under the sanitizers the leak check runs at exit, and its own tracer can crash on a loaded
/// machine ("Tracer caught signal 11 ... LeakSanitizer has encountered a fatal error"): exit
/// code 1 with neither a leak nor a fault of the program.
inline bool leakCheckFailedItself(const QString& err) {
  return kSanitizedBuild && err.contains(QLatin1String("LeakSanitizer has encountered a fatal error"));
}

inline ProcessRun runProcessOnce(const QString& program, const QStringList& args, int timeout_ms) {
  QProcess p;
  p.start(program, args);
  EXPECT_TRUE(p.waitForFinished(timeout_ms)) << program.toStdString() << " " << args.join(' ').toStdString();
  return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAllStandardOutput()),
          QString::fromUtf8(p.readAllStandardError())};
}

/// A run the leak check's own failure spoiled says nothing about the program: it runs once more.
inline ProcessRun runProcess(const QString& program, const QStringList& args, int timeout_ms = 240000) {
  ProcessRun run = runProcessOnce(program, args, timeout_ms);
  if (run.exit_code != 0 && leakCheckFailedItself(run.err)) run = runProcessOnce(program, args, timeout_ms);
  return run;
}

#ifdef ROTLAB_GUI_EXE
/// rotlab-gui of this build.
inline ProcessRun runGui(const QStringList& args, int timeout_ms = 240000) {
  return runProcess(QStringLiteral(ROTLAB_GUI_EXE), args, timeout_ms);
}
#endif

}  // namespace rotlab::test
