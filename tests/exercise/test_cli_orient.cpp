// `rotlab check` and `rotlab grade` with an orient-to-answer exercise, answered by a rotation
// text, run as a process. The answers are made here from the question: yaw 45° puts the nose
// along (1, 1, 0); about z by −45° is the turn the wrong way.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct OrientCliResult {
  int exit_code = -1;
  std::string out;
};

std::string orientQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

fs::path orientScratch() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("rotlab-orient-cli-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

void orientWrite(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

OrientCliResult orientRun(const std::vector<std::string>& args) {
  std::string cmd = orientQuote(ROTLAB_EXERCISE_CLI);
  for (const auto& a : args) cmd += " " + orientQuote(a);
  const fs::path out = orientScratch() / "stdout.txt";
  cmd += " >" + orientQuote(out.string()) + " 2>&1";
  const int status = std::system(cmd.c_str());
  OrientCliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(out, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  r.out = text.str();
  return r;
}

TEST(OrientCli, CheckAcceptsARotationText) {
  const fs::path file = orientScratch() / "orient.json";
  orientWrite(file, R"({"exercises": [{"id": "nose", "kind": "orient-to-answer", "nose": [1, 1, 0]},
                                      {"id": "set-80", "kind": "orient-to-answer", "target": "axis-angle 1,1,1 80"}]})");
  const OrientCliResult right = orientRun({"check", "--exercise", file.string() + ":nose", "--answer", "euler ZYX 45,0,0"});
  EXPECT_EQ(right.exit_code, 0) << right.out;
  EXPECT_NE(right.out.find("correct"), std::string::npos) << right.out;
  const OrientCliResult near = orientRun({"check", "--exercise", file.string() + ":nose", "--answer", "euler ZYX 48,0,0"});
  EXPECT_EQ(near.exit_code, 0) << "3° off is within the kind's 5°: " << near.out;
  const OrientCliResult wrong = orientRun({"check", "--exercise", file.string() + ":nose", "--answer", "axis-angle 0,0,1 -45"});
  EXPECT_EQ(wrong.exit_code, 1) << wrong.out;
  EXPECT_NE(wrong.out.find("wrong way"), std::string::npos) << wrong.out;
  EXPECT_NE(wrong.out.find("90°"), std::string::npos) << "45° one way instead of the other: 90° apart\n" << wrong.out;
  const OrientCliResult axis = orientRun({"check", "--exercise", file.string() + ":set-80", "--answer", "axis-angle 1,0,0 80"});
  EXPECT_EQ(axis.exit_code, 1) << axis.out;
  EXPECT_NE(axis.out.find("wrong axis"), std::string::npos) << axis.out;
  const OrientCliResult bad = orientRun({"check", "--exercise", file.string() + ":set-80", "--answer", "axis-angle 1,1"});
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
}

TEST(OrientCli, GradeReadsRotationTexts) {
  const fs::path file = orientScratch() / "orient-grade.json", answers = orientScratch() / "orient-answers.csv";
  orientWrite(file, R"({"exercises": [{"id": "set-80", "kind": "orient-to-answer", "target": "axis-angle 1,1,1 80"}]})");
  orientWrite(answers, "student,exercise,answer\nana,set-80,\"axis-angle 1,1,1 82\"\nben,set-80,\"axis-angle 1,1,1 -80\"\n");
  const fs::path report = orientScratch() / "orient-report.csv";
  fs::remove(report);
  const OrientCliResult r = orientRun({"grade", "--exercises", file.string(), "--answers", answers.string(), "--out", report.string()});
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("a sign or handedness error"), std::string::npos) << "ben turned the wrong way\n" << r.out;
  EXPECT_NE(r.out.find("2 answers graded"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(report));
}

}  // namespace
