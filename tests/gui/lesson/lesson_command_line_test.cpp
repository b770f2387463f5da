// rotlab-gui's classroom command line, run as a separate process: --export-lesson writes
// exactly one PNG per step at the requested size; a malformed lesson or a wrong --step exits
// with 2 and a message naming the step and key (or --step), before any window.
#include "gui_test_support.hpp"
#include "process_run.hpp"
#include "../../common/sanitized_build.hpp"

#include <rotlab/ui/rotation_model.hpp>
#include <rotlab/ui/session_file.hpp>
#include <rotlab/ui/session_keeper.hpp>

#include <rotlab/lesson/lesson.hpp>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

namespace {

using rotlab::test::ProcessRun;
using rotlab::test::runGui;
using rotlab::test::runProcess;

QString data(const char* name) { return QStringLiteral(ROTLAB_LESSON_TEST_DATA "/") + QString::fromLatin1(name); }

QString shippedLesson() {
  std::filesystem::path p = rotlab::lesson::shippedLessonPath(QCoreApplication::applicationDirPath().toStdString());
  if (p.empty()) p = std::filesystem::path(ROTLAB_TEST_SOURCE_DIR) / "lessons" / "lecture.md";
  return QString::fromStdString(p.string());
}

// Checks DIR holds exactly step-01.png ... step-NN.png, each of `size` with real content.
void expectOnePngPerStep(const QString& dir, int steps, const QSize& size) {
  const QStringList files = QDir(dir).entryList({QStringLiteral("*")}, QDir::Files | QDir::Hidden, QDir::Name);
  QStringList expected;
  for (int n = 1; n <= steps; ++n) expected << QStringLiteral("step-%1.png").arg(n, 2, 10, QLatin1Char('0'));
  EXPECT_EQ(files, expected);  // nothing else: no temporary files left behind
  for (const QString& f : expected) {
    const QImage image(QDir(dir).filePath(f));
    ASSERT_FALSE(image.isNull()) << f.toStdString();
    EXPECT_EQ(image.size(), size) << f.toStdString();
    EXPECT_GT(rotlab::ui::test::distinctColours(image), 100u) << f.toStdString() << " looks blank";
  }
}

TEST(LessonCommandLine, ExportWritesOnePngPerStepOfTheRequestedSize) {
  QTemporaryDir tmp;
  const QString out = tmp.filePath(QStringLiteral("web/steps"));  // created by the export
  const ProcessRun r = runGui({"--export-lesson", data("small.md"), "--out", out, "--size", "640x360"});
  ASSERT_EQ(r.exit_code, 0) << r.err.toStdString();
  const int steps = static_cast<int>(rotlab::lesson::loadLesson(data("small.md").toStdString()).steps.size());
  expectOnePngPerStep(out, steps, QSize(640, 360));
  EXPECT_EQ(r.out.count(QStringLiteral("wrote ")), steps);
  // The steps differ from each other (each has its own text and panes).
  for (int n = 2; n <= steps; ++n) {
    const QImage a(QDir(out).filePath(QStringLiteral("step-%1.png").arg(n - 1, 2, 10, QLatin1Char('0'))));
    const QImage b(QDir(out).filePath(QStringLiteral("step-%1.png").arg(n, 2, 10, QLatin1Char('0'))));
    EXPECT_GT(rotlab::ui::test::changedFraction(a, b), 0.01) << "steps " << n - 1 << " and " << n;
  }
}

// Re-exporting into a folder that holds a longer lesson's pictures: the steps this lesson does
// not have are removed (they would pass for its steps); files not named step-NN.png stay.
TEST(LessonCommandLine, ReExportingAShorterLessonRemovesTheOldStepsOnly) {
  QTemporaryDir tmp;
  const QDir dir(tmp.path());
  const QStringList stale = {"step-06.png", "step-07.png", "step-18.png", "step-100.png", "step-003.png"};
  const QStringList foreign = {"step-6.png", "step-07.png.bak", "step-08.txt", "Step-09.png", "title.png", "step-xy.png"};
  for (const QString& name : stale + foreign) {
    QFile f(dir.filePath(name));
    ASSERT_TRUE(f.open(QIODevice::WriteOnly)) << name.toStdString();
    f.write("old");
  }
  const ProcessRun r = runGui({"--export-lesson", data("small.md"), "--out", tmp.path(), "--size", "320x180"});
  ASSERT_EQ(r.exit_code, 0) << r.err.toStdString();
  const int steps = static_cast<int>(rotlab::lesson::loadLesson(data("small.md").toStdString()).steps.size());
  ASSERT_LT(steps, 6);
  for (const QString& name : stale) EXPECT_FALSE(dir.exists(name)) << name.toStdString() << " left behind";
  for (const QString& name : foreign) EXPECT_TRUE(dir.exists(name)) << name.toStdString() << " removed";
  for (int n = 1; n <= steps; ++n) {
    const QString name = QStringLiteral("step-%1.png").arg(n, 2, 10, QLatin1Char('0'));
    EXPECT_EQ(QImage(dir.filePath(name)).size(), QSize(320, 180)) << name.toStdString();
  }
}

// rotlab-gui --lesson FILE replaces the keyframes restored from the last session: keys that
// were in no file are copied to session.json.unsaved-<time> first, as --keyframes does.
TEST(LessonCommandLine, ALessonOnTheCommandLineKeepsRestoredUnsavedKeys) {
  QTemporaryDir tmp;
  ASSERT_TRUE(QDir().mkpath(tmp.filePath("config")));
  const QString folder = tmp.filePath("data/rotlab/rotlab-gui");
  ASSERT_TRUE(QDir().mkpath(folder));
  const QString session_path = QDir(folder).filePath("session.json");
  const std::vector<rotlab::Rotation> keys = {rotlab::Rotation::fromAxisAngle(rotlab::Vec3(0.0, 0.0, 1.0), 0.25),
                                              rotlab::Rotation::fromAxisAngle(rotlab::Vec3(0.6, 0.8, 0.0), 2.0)};
  {
    rotlab::ui::RotationModel model;
    rotlab::ui::session::SessionKeeper keeper(&model, session_path);
    model.setKeyframes(keys);  // in no file
    ASSERT_TRUE(keeper.saveNow());
  }
  QProcess p;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert("XDG_DATA_HOME", tmp.filePath("data"));
  env.insert("XDG_CONFIG_HOME", tmp.filePath("config"));
  env.remove("ROTLAB_NO_RESTORE");
  p.setProcessEnvironment(env);
  p.start(QStringLiteral(ROTLAB_GUI_EXE), {"--lesson", data("small.md")});
  ASSERT_TRUE(p.waitForStarted(10000));
  QStringList copies;
  // The copy is made before the window opens; once the window is up it is there or never.
  for (int waited_ms = 0; waited_ms < 30000 && copies.isEmpty() && p.state() == QProcess::Running; waited_ms += 100) {
    QTest::qWait(100);
    copies = QDir(folder).entryList({QStringLiteral("session.json.unsaved-*")}, QDir::Files);
  }
  p.terminate();  // SIGTERM: the session is saved, then the program quits
  EXPECT_TRUE(p.waitForFinished(20000));
  ASSERT_EQ(copies.size(), 1) << QDir(folder).entryList(QDir::Files).join(' ').toStdString() << "\n"
                              << QString::fromLocal8Bit(p.readAllStandardError()).toStdString();
  const rotlab::ui::session::SessionData copy = rotlab::ui::session::readSessionFile(QDir(folder).filePath(copies.front()));
  ASSERT_EQ(copy.model.keyframes.size(), keys.size());
  for (std::size_t k = 0; k < keys.size(); ++k) EXPECT_TRUE(copy.model.keyframes[k].isApprox(keys[k], 1e-12)) << k;
}

TEST(LessonCommandLine, TheShippedLectureExportsEveryStep) {
  // Under the sanitizers the export path runs on small.md above and every step of the lecture
  // renders in gui_lesson_render: this whole-lecture export is left to the release build.
  if (rotlab::test::kSanitizedBuild) GTEST_SKIP() << "the whole lecture is exported in the release build";
  const QString lecture = shippedLesson();
  ASSERT_TRUE(QFile::exists(lecture)) << lecture.toStdString();
  QTemporaryDir tmp;
  const QSize size(960, 540);
  const QString size_text = QString::number(size.width()) + "x" + QString::number(size.height());
  const ProcessRun r = runGui({"--export-lesson", lecture, "--out", tmp.path(), "--size", size_text});
  ASSERT_EQ(r.exit_code, 0) << r.err.toStdString();
  const int steps = static_cast<int>(rotlab::lesson::loadLesson(lecture.toStdString()).steps.size());
  expectOnePngPerStep(tmp.path(), steps, size);
}

TEST(LessonCommandLine, AMalformedLessonExitsWith2NamingTheStepAndKey) {
  QTemporaryDir tmp;
  const struct {
    QStringList args;
    QStringList must_mention;
  } cases[] = {
      {{"--lesson", data("malformed.md")}, {"malformed.md", "step 2", "colour"}},
      {{"--lesson", data("step_two_bad_rotation.md")}, {"step 2", "rotation"}},
      {{"--lesson", data("small.md"), "--step", "9"}, {"--step", "9", "1 to 5"}},
      {{"--lesson", data("small.md"), "--step", "0"}, {"--step"}},
      {{"--lesson", data("small.md"), "--step", "two"}, {"--step", "two"}},
      {{"--step", "2"}, {"--step", "--lesson"}},
      {{"--export-lesson", data("malformed.md"), "--out", tmp.filePath("x")}, {"step 2", "colour"}},
      {{"--export-lesson", data("small.md")}, {"--out"}},
      {{"--export-lesson", data("small.md"), "--out", tmp.filePath("y"), "--pane", "axis"}, {"--pane"}},
      {{"--export-lesson", data("small.md"), "--out", tmp.filePath("z"), "--size", "10x10"}, {"10x10"}},
  };
  for (const auto& c : cases) {
    const ProcessRun r = runGui(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args.join(' ').toStdString() << "\n" << r.err.toStdString();
    for (const QString& word : c.must_mention)
      EXPECT_TRUE(r.err.contains(word)) << c.args.join(' ').toStdString() << "\nmissing '" << word.toStdString()
                                        << "' in: " << r.err.toStdString();
    EXPECT_FALSE(r.err.contains(QStringLiteral("nan"), Qt::CaseInsensitive)) << r.err.toStdString();
  }
  EXPECT_FALSE(QFile::exists(tmp.filePath("x/step-01.png")));  // nothing rendered for a bad lesson
  // A lesson file that cannot be read is the system's refusal (an IoError): exit 1, the path
  // and the reason named.
  const ProcessRun missing = runGui({QStringLiteral("--lesson"), QStringLiteral("/nonexistent/lesson.md")});
  EXPECT_EQ(missing.exit_code, 1) << missing.err.toStdString();
  EXPECT_TRUE(missing.err.contains(QStringLiteral("/nonexistent/lesson.md"))) << missing.err.toStdString();
  EXPECT_TRUE(missing.err.contains(QStringLiteral("No such file"))) << missing.err.toStdString();
}

TEST(LessonCommandLine, AnUnwritableFolderIsACleanError) {
  QTemporaryDir tmp;
  const QString file = tmp.filePath("not-a-folder");
  {
    QFile f(file);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  }
  const ProcessRun r = runGui({"--export-lesson", data("small.md"), "--out", file + "/steps"});
  EXPECT_EQ(r.exit_code, 1) << r.err.toStdString();  // the system refused (IoError)
  EXPECT_TRUE(r.err.contains(file)) << r.err.toStdString();
  const QString read_only = tmp.filePath("read-only");
  ASSERT_TRUE(QDir().mkpath(read_only));
  QFile::setPermissions(read_only, QFile::ReadOwner | QFile::ExeOwner);
  if (QFile probe(read_only + "/probe"); probe.open(QIODevice::WriteOnly)) {
    GTEST_SKIP() << "running as a user who may write anywhere (root)";
  }
  const ProcessRun ro = runGui({"--export-lesson", data("small.md"), "--out", read_only});
  EXPECT_EQ(ro.exit_code, 1) << ro.err.toStdString();
  EXPECT_TRUE(ro.err.contains(read_only)) << ro.err.toStdString();
  EXPECT_TRUE(QDir(read_only).entryList(QDir::Files).isEmpty());
}

#ifdef ROTLAB_CLI_EXE
// `rotlab gui --lesson ...` hands its arguments to rotlab-gui unchanged.
TEST(LessonCommandLine, RotlabGuiHandsTheLessonOver) {
  const ProcessRun r = runProcess(QStringLiteral(ROTLAB_CLI_EXE), {"gui", "--lesson", data("malformed.md")});
  EXPECT_EQ(r.exit_code, 2) << r.err.toStdString();
  EXPECT_TRUE(r.err.contains(QStringLiteral("step 2"))) << r.err.toStdString();
  EXPECT_TRUE(r.err.contains(QStringLiteral("colour"))) << r.err.toStdString();
}
#endif

}  // namespace

namespace {

// --projector-screen and --presenter: a screen number below 1 and either with --render are
// refused before any window (exit 2, the option named); --help lists both.
TEST(LessonCommandLine, PresenterOptionsAreCheckedAndDocumented) {
  ProcessRun r = runGui({"--lesson", data("small.md"), "--projector-screen", "0"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.err.contains(QStringLiteral("--projector-screen 0 is out of range"))) << r.err.toStdString();
  r = runGui({"--lesson", data("small.md"), "--projector-screen", "two"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.err.contains(QStringLiteral("--projector-screen"))) << r.err.toStdString();
  QTemporaryDir tmp;
  r = runGui({"--render", "--out", tmp.filePath(QStringLiteral("x.png")), "--presenter"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.err.contains(QStringLiteral("--presenter"))) << r.err.toStdString();
  r = runGui({"--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(r.out.contains(QStringLiteral("--projector-screen N")));
  EXPECT_TRUE(r.out.contains(QStringLiteral("--presenter")));
}

}  // namespace
