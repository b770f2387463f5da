// `rotlab lesson check|list|export`, run as the real program: exit codes, the numbered step
// titles, messages naming step, key and line, and export refusing a bad lesson before any GUI.
#include "../cli/run_rotlab.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {

using rotlab_cli_test::runRotlab;
using rotlab_cli_test::TempDir;
namespace fs = std::filesystem;

const std::string kLecture = std::string(ROTLAB_LESSON_SOURCE_DIR) + "/lessons/lecture.md";

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(LessonCli, CheckGoodFilePrintsNumberedTitles) {
  TempDir dir;
  const std::string file = dir.file("good.md",
                                    "# Two steps\n---\ntitle: First one\nrotation: basic x 30\n---\nText.\n"
                                    "---\ntitle: Second one\nkeyframes: identity; basic z 90\nplay: yes\n---\n");
  const auto run = runRotlab({"lesson", "check", file});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_TRUE(has(run.out, "\"Two steps\", 2 steps")) << run.out;
  EXPECT_TRUE(has(run.out, "  1  First one\n")) << run.out;
  EXPECT_TRUE(has(run.out, "  2  Second one\n")) << run.out;
  EXPECT_TRUE(has(run.out, "keyframes 2 (plays)")) << run.out;
}

TEST(LessonCli, CheckShippedLecture) {
  const auto run = runRotlab({"lesson", "check", kLecture});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(has(run.out, "  1  Why keyframing needs more than interpolating angles\n")) << run.out;
  EXPECT_TRUE(has(run.out, "Gimbal lock\n")) << run.out;
  EXPECT_TRUE(has(run.out, "exercise euler-80")) << run.out;
}

TEST(LessonCli, CheckBadFileNamesStepKeyAndLine) {
  TempDir dir;
  const std::string file = dir.file("bad.md", "---\ntitle: Fine\n---\n---\ntitle: Broken\nmatrix: 1,2,3\n---\n");
  const std::string before = "---\ntitle: Fine\n---\n---\ntitle: Broken\nmatrix: 1,2,3\n---\n";
  const auto run = runRotlab({"lesson", "check", file});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.out, "");
  EXPECT_TRUE(has(run.err, "bad.md: step 2 (\"Broken\"), line 6, key `matrix`: ")) << run.err;
  EXPECT_FALSE(rotlab_cli_test::mentionsNonFinite(run.err));
  std::ifstream in(file);
  const std::string after((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(after, before);  // the input is never modified
}

TEST(LessonCli, CheckMathErrorAndMissingFile) {
  TempDir dir;
  const std::string file = dir.file("tex.md", "---\ntitle: TeX\n---\nline\n$\\unknowncmd$\n");
  const auto run = runRotlab({"lesson", "check", file});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(has(run.err, "step 1 (\"TeX\"), line 5: math: unknown TeX command \\unknowncmd")) << run.err;
  const auto missing = runRotlab({"lesson", "check", dir.path() + "/none.md"});
  EXPECT_EQ(missing.exit_code, 1);  // IoError: the system cannot open it
  EXPECT_TRUE(has(missing.err, "none.md")) << missing.err;
  const auto empty = runRotlab({"lesson", "check", dir.file("empty.md", "")});
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_TRUE(has(empty.err, "no step")) << empty.err;
}

TEST(LessonCli, UsageErrors) {
  EXPECT_EQ(runRotlab({"lesson"}).exit_code, 2);
  EXPECT_EQ(runRotlab({"lesson", "check"}).exit_code, 2);
  EXPECT_EQ(runRotlab({"lesson", "frobnicate"}).exit_code, 2);
  const auto help = runRotlab({"lesson", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_TRUE(has(help.out, "check")) << help.out;
  EXPECT_TRUE(has(help.out, "export")) << help.out;
}

TEST(LessonCli, ListFindsTheShippedLesson) {
  const auto run = runRotlab({"lesson", "list"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(has(run.out, "lecture.md: \"Rotations in Computer Graphics\"")) << run.out;
}

TEST(LessonCli, ExportRefusesABadLessonBeforeAnyGui) {
  TempDir dir;
  const std::string file = dir.file("bad.md", "---\ntitle: X\nplay: yes\n---\n");
  const auto run = runRotlab({"lesson", "export", file, "--out", dir.path() + "/out"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(has(run.err, "step 1 (\"X\"), line 3, key `play`")) << run.err;
  EXPECT_FALSE(fs::exists(dir.path() + "/out"));
  const auto size = runRotlab({"lesson", "export", kLecture, "--out", dir.path() + "/out", "--size", "big"});
  EXPECT_EQ(size.exit_code, 2);
  EXPECT_TRUE(has(size.err, "'big' is not a size")) << size.err;
  const auto tiny = runRotlab({"lesson", "export", kLecture, "--out", dir.path() + "/out", "--size", "10x10"});
  EXPECT_EQ(tiny.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir.path() + "/out"));
}

// The handout's options are checked before rotlab-gui is started: --out or --pdf is needed,
// --per-page is 1 or 2, the handout's options need --pdf and --size needs --out.
TEST(LessonCli, ExportChecksTheHandoutOptions) {
  TempDir dir;
  const std::string pdf = dir.path() + "/h.pdf";
  const struct {
    std::vector<std::string> args;
    std::string must_mention;
  } cases[] = {
      {{"lesson", "export", kLecture}, "--pdf"},
      {{"lesson", "export", kLecture, "--pdf", pdf, "--per-page", "3"}, "--per-page"},
      {{"lesson", "export", kLecture, "--pdf", pdf, "--page-size", "A3"}, "--page-size"},
      {{"lesson", "export", kLecture, "--out", dir.path() + "/out", "--key"}, "--key is for the handout"},
      {{"lesson", "export", kLecture, "--out", dir.path() + "/out", "--notes"}, "--notes is for the handout"},
      {{"lesson", "export", kLecture, "--pdf", pdf, "--size", "640x360"}, "--size is for the PNGs"},
  };
  for (const auto& c : cases) {
    const auto run = runRotlab(c.args);
    EXPECT_EQ(run.exit_code, 2) << c.must_mention << ": " << run.err;
    EXPECT_TRUE(has(run.err, c.must_mention)) << run.err;
  }
  EXPECT_FALSE(fs::exists(pdf));
  EXPECT_FALSE(fs::exists(dir.path() + "/out"));
  const auto help = runRotlab({"lesson", "export", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  for (const char* option : {"--pdf", "--per-page", "--notes", "--key", "--title", "--page-size"})
    EXPECT_TRUE(has(help.out, option)) << option << " not in:\n" << help.out;
}

}  // namespace
