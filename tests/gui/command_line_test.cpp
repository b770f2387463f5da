// rotlab-gui's command line, run as a separate process: bad arguments give a message naming
// the problem and exit code 2; --render writes a PNG of the requested size; a missing
// reference fails without being written; --expect-color fails a render without the feature.
#include "process_run.hpp"

#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>

#include <gtest/gtest.h>

namespace {

using rotlab::test::ProcessRun;
using rotlab::test::runGui;

TEST(CommandLine, BadArgumentsExitWith2AndNameTheProblem) {
  const struct {
    QStringList args;
    QString must_mention;
  } cases[] = {
      {{"--bogus"}, "--bogus"},
      {{"--render", "--pane", "wing", "--rotation", "identity", "--out", "x.png"}, "wing"},
      {{"--render", "--rotation", "identity"}, "--out"},
      {{"--render", "--out", "x.png"}, "--rotation"},
      {{"--render", "--rotation", "axis-angle 0,0,0 10", "--out", "x.png"}, "--rotation"},
      {{"--render", "--rotation", "identity", "--size", "800", "--out", "x.png"}, "WIDTHxHEIGHT"},
      {{"--render", "--rotation", "identity", "--size", "5x5", "--out", "x.png"}, "5x5"},
      {{"--render", "--rotation", "identity", "--scale", "3", "--out", "x.png"}, "--scale"},
      {{"--render", "--rotation", "identity", "--scale", "x2", "--out", "x.png"}, "--scale needs a whole number, got 'x2'"},
      {{"--render", "--rotation", "identity", "--scale", "+", "--out", "x.png"}, "--scale needs a whole number, got '+'"},
      {{"--render", "--rotation", "identity", "--scale", "+-1", "--out", "x.png"}, "--scale needs a whole number, got '+-1'"},
      // Beyond int, each option's own range message names the text as written.
      {{"--render", "--rotation", "identity", "--size", "99999999999x600", "--out", "x.png"},
       "--size 99999999999x600 is out of range: each side 16 to 8192 pixels"},
      {{"--render", "--rotation", "identity", "--scale", "99999999999999999999", "--out", "x.png"},
       "--scale must be 1, 2 or 4, got 99999999999999999999"},
      {{"--lesson", QStringLiteral(ROTLAB_GUI_TEST_DATA "/../lesson/data/small.md"), "--step", "99999999999"},
       "--step 99999999999 is out of range"},
      {{"--render", "--rotation", "identity", "--sequence", "ABC", "--out", "x.png"}, "ABC"},
      {{"--render", "--rotation", "identity", "--u", "1", "--out", "x.png"}, "--u"},
      // The playhead outside its keys, both numbers in their shortest form.
      {{"--render", "--keyframes", QStringLiteral(ROTLAB_GUI_TEST_DATA "/demo_keyframes.json"), "--u", "99", "--out", "x.png"},
       "--u 99 is outside [0, 3]"},
      {{"--render", "--rotation", "identity", "--method", "cubic", "--out", "x.png"}, "cubic"},
      {{"--pane", "axis"}, "--render"},
      {{"--render", "--rotation", "identity", "--out", "x.png", "--expect-color", "220,0,220"}, "MIN_PIXELS"},
      {{"--render", "--rotation", "identity", "--out", "x.png", "--expect-color", "999,0,0:5"}, "'999'"},
      {{"--expect-color", "220,0,220:5"}, "--render"},
      // A file given as such is a lesson (.md) or a keyframe set (.json), one at a time.
      {{"notes.txt"}, ".md"},
      {{"a.json", "b.json"}, "one file at a time"},
      {{QStringLiteral(ROTLAB_GUI_TEST_DATA "/../lesson/data/malformed.md")}, "colour"},  // parsed as a lesson
      {{"x.json", "--keyframes", "y.json"}, "--keyframes"},
  };
  for (const auto& c : cases) {
    const ProcessRun r = runGui(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args.join(' ').toStdString() << "\n" << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(c.must_mention)) << c.args.join(' ').toStdString() << "\n" << r.err.toStdString();
    EXPECT_FALSE(r.err.contains("nan", Qt::CaseInsensitive)) << r.err.toStdString();
  }
  // A file that cannot be read or a folder that does not exist is the system's refusal
  // (IoError, exit 1, as in the CLI), named with the path and the reason.
  const struct {
    QStringList args;
    QString must_mention;
  } refused_by_the_system[] = {
      {{"--render", "--keyframes", "/nonexistent/keys.json", "--out", "x.png"}, "No such file"},
      {{"--render", "--rotation", "identity", "--out", "/nonexistent/dir/x.png"}, "the folder '/nonexistent/dir' does not exist"},
      {{"/nonexistent/keys.json"}, "No such file"},  // read as keyframes
  };
  for (const auto& c : refused_by_the_system) {
    const ProcessRun r = runGui(c.args);
    EXPECT_EQ(r.exit_code, 1) << c.args.join(' ').toStdString() << "\n" << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(c.must_mention)) << c.args.join(' ').toStdString() << "\n" << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("/nonexistent/"))) << r.err.toStdString();  // the path named
  }
  // A folder given as a keyframe file is the user's value (InputError), as in the CLI.
  const ProcessRun folder = runGui({"--render", "--keyframes", "/tmp", "--out", "x.png"});
  EXPECT_EQ(folder.exit_code, 2) << folder.err.toStdString();
  EXPECT_TRUE(folder.err.contains(QStringLiteral("is a folder"))) << folder.err.toStdString();
}

TEST(CommandLine, RenderWritesAPngOfTheRequestedSize) {
  QTemporaryDir dir;
  const QString out = dir.filePath("axis.png");
  // "+2" is 2, as for the CLI's whole numbers.
  const ProcessRun r = runGui({"--render", "--pane", "axis", "--rotation", "axis-angle 1,1,1 80", "--size", "300x200",
                        "--scale", "+2", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err.toStdString();
  EXPECT_EQ(QImage(out).size(), QSize(600, 400));
  const ProcessRun keys = runGui({"--render", "--pane", "sphere", "--keyframes",
                           QStringLiteral(ROTLAB_GUI_TEST_DATA "/demo_keyframes.json"), "--size", "200x150", "--out",
                           dir.filePath("sphere.png")});
  ASSERT_EQ(keys.exit_code, 0) << keys.err.toStdString();
  EXPECT_EQ(QImage(dir.filePath("sphere.png")).size(), QSize(200, 150));
}

TEST(CommandLine, MissingReferenceFailsAndIsNotWritten) {
  QTemporaryDir dir;
  const QString ref = dir.filePath("ref.png");
  const QString out = dir.filePath("out.png");
  const QStringList args{"--render", "--pane", "gimbal", "--rotation", "euler ZYX 10,20,30", "--size", "160x120",
                         "--out", out, "--reference", ref};
  const ProcessRun first = runGui(args);
  EXPECT_EQ(first.exit_code, 1);
  EXPECT_TRUE(first.err.contains("missing")) << first.err.toStdString();
  EXPECT_TRUE(first.err.contains(out)) << "the message names the render: " << first.err.toStdString();
  EXPECT_FALSE(QFileInfo::exists(ref)) << "a test run must not write a reference";
  EXPECT_EQ(QImage(out).size(), QSize(160, 120));
  // Reviewed and copied as the message says, the render is the reference and matches itself.
  ASSERT_TRUE(QFile::copy(out, ref));
  EXPECT_EQ(runGui(args).exit_code, 0);
  // A different rotation does not match.
  QStringList other = args;
  other[4] = QStringLiteral("euler ZYX 100,60,-30");
  const ProcessRun differs = runGui(other);
  EXPECT_EQ(differs.exit_code, 1);
  EXPECT_TRUE(differs.err.contains("differs"));
}

TEST(CommandLine, ExpectColorFailsARenderWithoutTheFeature) {
  QTemporaryDir dir;
  // The magenta rotation axis r is drawn for a rotation, not for the identity (no unique axis).
  const auto render_axis = [&](const QString& rotation) {
    return runGui({"--render", "--pane", "axis", "--rotation", rotation, "--size", "320x240", "--out",
                   dir.filePath("axis.png"), "--expect-color", "220,0,220:300"});
  };
  EXPECT_EQ(render_axis(QStringLiteral("axis-angle 1,1,1 80")).exit_code, 0);
  const ProcessRun identity = render_axis(QStringLiteral("identity"));
  EXPECT_EQ(identity.exit_code, 1);
  EXPECT_TRUE(identity.err.contains("220,0,220")) << identity.err.toStdString();
  EXPECT_TRUE(identity.err.contains("missing")) << identity.err.toStdString();
}

}  // namespace
