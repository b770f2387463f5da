// The exercise commands of `rotlab`, run as a process. Exit codes, outputs checked against
// independent numbers or properties, files written and inputs left alone.
#include "own_math.hpp"

#include <rotlab/exercise/io.hpp>
#include <rotlab/support/files.hpp>

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using namespace rotlab::exercise;
using rotlab::support::readTextFile;

const std::string kExamples = ROTLAB_EXERCISE_EXAMPLES;

struct Result {
  int exit_code = -1;
  std::string out, err;
};

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

fs::path scratch() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("rotlab-exercise-cli-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

Result run(const std::vector<std::string>& args) {
  std::string cmd = quote(ROTLAB_EXERCISE_CLI);
  for (const auto& a : args) cmd += " " + quote(a);
  const fs::path out = scratch() / "stdout.txt", err = scratch() / "stderr.txt";
  cmd += " >" + quote(out.string()) + " 2>" + quote(err.string());
  const int status = std::system(cmd.c_str());
  Result r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readTextFile(out);
  r.err = readTextFile(err);
  return r;
}

std::string fixed4(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

TEST(ExerciseCli, CheckExitCodes) {
  const std::string ex = "80 deg about (1,1,1)";
  const Result right = run({"check", "--exercise", ex, "--answer", "70.85, 63.31, -19.15"});
  EXPECT_EQ(right.exit_code, 0) << right.out << right.err;
  EXPECT_EQ(right.out.rfind("correct", 0), 0u) << right.out;
  ASSERT_EQ(Exercise{}.points, 1.0);  // a text exercise's points: "1 of 1 point", singular
  EXPECT_NE(right.out.find("(1 of 1 point)"), std::string::npos) << right.out;
  const Result branch = run({"check", "--exercise", ex, "--answer", "-109.15,-63.31,160.85"});
  EXPECT_EQ(branch.exit_code, 0);
  EXPECT_NE(branch.out.find("other branch"), std::string::npos) << branch.out;
  const Result wrong = run({"check", "--exercise", ex, "--answer", "-19.15, 63.31, 70.85"});
  EXPECT_EQ(wrong.exit_code, 1) << wrong.out << wrong.err;
  EXPECT_NE(wrong.out.find("intrinsic and extrinsic swapped"), std::string::npos) << wrong.out;
  EXPECT_NE(wrong.out.find("lecture: eq."), std::string::npos) << wrong.out;
  const Result negative_first = run({"check", "--exercise", ex, "--answer", "-19.15,63.31,70.85"});
  EXPECT_EQ(negative_first.exit_code, 1) << negative_first.err;
  const Result bad = run({"check", "--exercise", ex, "--answer", "70, sixty, 3"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("'sixty'"), std::string::npos) << bad.err;
  const Result nan = run({"check", "--exercise", ex, "--answer", "nan,1,2"});
  EXPECT_EQ(nan.exit_code, 2);
  EXPECT_TRUE(nan.out.empty()) << nan.out;
  EXPECT_NE(nan.err.find("'nan' is NaN; expected a finite number"), std::string::npos) << nan.err;
  EXPECT_EQ(run({"check", "--exercise", kExamples + "/lecture.json:nope", "--answer", "1"}).exit_code, 2);
  EXPECT_EQ(run({"check", "--exercise", kExamples + "/lecture.json", "--answer", "1"}).exit_code, 2);  // which one?
  EXPECT_EQ(run({"check", "--answer", "1"}).exit_code, 2);
  const Result file = run({"check", "--exercise", kExamples + "/lecture.json:quat-80", "--answer", "quat -0.766,-0.3711,-0.3711,-0.3711"});
  EXPECT_EQ(file.exit_code, 0) << file.out << file.err;
}

// An exercise named like a file that cannot be read gets the file's problem, not "unknown
// rotation form"; a mistyped phrase still gets the phrase's.
TEST(ExerciseCli, AMissingExerciseFileIsNamedAsAFile) {
  const std::string missing = (scratch() / "nosuch.json").string();
  for (const std::string& spec : {missing, missing + ":rx-30"}) {
    for (const std::vector<std::string>& args : {std::vector<std::string>{"check", "--exercise", spec, "--answer", "1,2,3"},
                                                 std::vector<std::string>{"exercise", "solve", spec}}) {
      const Result r = run(args);
      EXPECT_EQ(r.exit_code, 1) << spec << ": " << r.err;
      EXPECT_NE(r.err.find("cannot read '" + missing + "': No such file or directory"), std::string::npos) << r.err;
      EXPECT_EQ(r.err.find("unknown rotation form"), std::string::npos) << r.err;
    }
  }
  const Result folder = run({"check", "--exercise", scratch().string(), "--answer", "1,2,3"});
  EXPECT_EQ(folder.exit_code, 2);
  EXPECT_NE(folder.err.find("is a folder"), std::string::npos) << folder.err;
  const Result typo = run({"check", "--exercise", "80 deg abuot (1,1,1)", "--answer", "1,2,3"});
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_NE(typo.err.find("neither an exercise file"), std::string::npos) << typo.err;
}

// A usage error points to the --help of the subcommand that has the option, however deep.
TEST(ExerciseCli, AUsageErrorNamesTheHelpOfItsOwnSubcommand) {
  const Result seed = run({"exercise", "new", "--kind", "1", "--seed", "-1"});
  EXPECT_EQ(seed.exit_code, 2);
  EXPECT_NE(seed.err.find("(see `rotlab exercise new --help`)"), std::string::npos) << seed.err;
  const Result count = run({"exercise", "sheet", "--count", "0", "--out", (scratch() / "never.md").string()});
  EXPECT_EQ(count.exit_code, 2);
  EXPECT_NE(count.err.find("--count: must be a whole number from 1 to 1000, got '0'"), std::string::npos) << count.err;
  EXPECT_NE(count.err.find("(see `rotlab exercise sheet --help`)"), std::string::npos) << count.err;
  EXPECT_FALSE(fs::exists(scratch() / "never.md"));
  const Result check = run({"check", "--answer", "1"});
  EXPECT_NE(check.err.find("(see `rotlab check --help`)"), std::string::npos) << check.err;
}

TEST(ExerciseCli, SolveTheLectureExerciseStepByStep) {
  const Result r = run({"exercise", "solve", "80 deg about (1,1,1)"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* part : {"Rodrigues", "K²", "atan2", "The other branch", "The three rotations", "moving X' axis", "quaternion"})
    EXPECT_NE(r.out.find(part), std::string::npos) << part << "\n" << r.out;
  // The numbers, from the test's own arithmetic: R by Rodrigues, beta = arccos(R33),
  // alpha = atan2(R13, -R23), gamma = atan2(R31, R32) for intrinsic ZXZ; q = (cos 40, sin 40 n).
  const own::M3 R = own::rodrigues({1, 1, 1}, own::rad(80));
  const double beta = own::deg(std::acos(R[2][2])), alpha = own::deg(std::atan2(R[0][2], -R[1][2])),
               gamma = own::deg(std::atan2(R[2][0], R[2][1]));
  for (double v : {alpha, beta, gamma, alpha - 180, -beta, gamma + 180})
    EXPECT_NE(r.out.find(fixed4(v) + "°"), std::string::npos) << fixed4(v) << "\n" << r.out;
  EXPECT_NE(r.out.find(fixed4(R[0][2])), std::string::npos);
  EXPECT_NE(r.out.find(fixed4(std::cos(own::rad(40)))), std::string::npos);
  EXPECT_EQ(r.out.find("nan"), std::string::npos);
  // Other sequences and files.
  EXPECT_EQ(run({"exercise", "solve", "axis-angle 1,1,1 80", "--sequence", "yxz"}).exit_code, 0);
  const Result all = run({"exercise", "solve", kExamples + "/lecture.json"});
  EXPECT_EQ(all.exit_code, 0) << all.err;
  EXPECT_NE(all.out.find("gimbal lock"), std::string::npos);
  EXPECT_EQ(run({"exercise", "solve", "eighty degrees"}).exit_code, 2);
}

TEST(ExerciseCli, NewIsReproducibleAndReadsBackAsAnExerciseFile) {
  for (const char* kind : {"1", "matrix-to-head-pitch-roll", "slerp", "complete-basis"}) {
    const Result a = run({"exercise", "new", "--kind", kind, "--seed", "5", "--json"});
    const Result b = run({"exercise", "new", "--kind", kind, "--seed", "5", "--json"});
    ASSERT_EQ(a.exit_code, 0) << a.err;
    EXPECT_EQ(a.out, b.out);
    const ExerciseFile f = parseExerciseFile(a.out, "new.json");
    ASSERT_EQ(f.exercises.size(), 1u);
    EXPECT_EQ(f.exercises[0].kind(), parseKind(kind));
    const Result text = run({"exercise", "new", "--kind", kind, "--seed", "5"});
    EXPECT_NE(text.out.find("Answer:"), std::string::npos);
  }
  const Result bad = run({"exercise", "new", "--kind", "14"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("axis-angle-to-euler"), std::string::npos) << "lists the kinds: " << bad.err;
}

TEST(ExerciseCli, SheetWritesTheSheetAndAGradableKey) {
  const fs::path dir = scratch() / "sheet";
  fs::create_directories(dir);
  const Result r = run({"exercise", "sheet", "--count", "6", "--kinds", "1,3,5", "--seed", "42", "--out", (dir / "sheet.md").string(),
                     "--key", (dir / "key.json").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = readTextFile(dir / "sheet.md");
  EXPECT_NE(md.find("## 6."), std::string::npos);
  const ExerciseFile key = loadExerciseFile(dir / "key.json");
  ASSERT_EQ(key.exercises.size(), 6u);
  EXPECT_EQ(key.exercises[1].kind(), Kind::MatrixToHeadPitchRoll);
  // Reproducible from the seed.
  ASSERT_EQ(run({"exercise", "sheet", "--count", "6", "--kinds", "1,3,5", "--seed", "42", "--out", (dir / "again.md").string()}).exit_code, 0);
  EXPECT_EQ(readTextFile(dir / "again.md"), md);
  const Result html = run({"exercise", "sheet", "--exercises", kExamples + "/lecture.json", "--out", (dir / "lecture.html").string(), "--solutions"});
  ASSERT_EQ(html.exit_code, 0) << html.err;
  EXPECT_NE(readTextFile(dir / "lecture.html").find("<table class=\"matrix\">"), std::string::npos);
  EXPECT_EQ(run({"exercise", "sheet", "--out", (dir / "sheet.pdf").string()}).exit_code, 2);
  EXPECT_FALSE(fs::exists(dir / "sheet.pdf"));
  // A key that cannot be written (the system refuses: IoError, exit 1) and no sheet without its key.
  const Result no_key = run({"exercise", "sheet", "--out", (dir / "lonely.md").string(), "--key", (dir / "missing" / "key.json").string()});
  EXPECT_EQ(no_key.exit_code, 1);
  EXPECT_NE(no_key.err.find("missing"), std::string::npos) << no_key.err;
  EXPECT_FALSE(fs::exists(dir / "lonely.md"));
}

TEST(ExerciseCli, GradeWritesReportsAndNeverTouchesItsInputs) {
  const fs::path dir = scratch() / "grade";
  fs::create_directories(dir);
  fs::copy_file(kExamples + "/lecture.json", dir / "lecture.json", fs::copy_options::overwrite_existing);
  fs::copy_file(kExamples + "/class-answers.csv", dir / "answers.csv", fs::copy_options::overwrite_existing);
  const std::string exercises_before = readTextFile(dir / "lecture.json"), answers_before = readTextFile(dir / "answers.csv");
  const Result r = run({"grade", "--exercises", (dir / "lecture.json").string(), "--answers", (dir / "answers.csv").string(), "--out",
                     (dir / "report.html").string(), "--out", (dir / "report.csv").string(), "--out", (dir / "report.json").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("4 students"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("answers.csv:16:"), std::string::npos) << "malformed rows with their line: " << r.err;
  EXPECT_NE(r.err.find("answers.csv:17:"), std::string::npos) << r.err;
  for (const char* f : {"report.html", "report.csv", "report.json"}) EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_NE(readTextFile(dir / "report.html").find("alice"), std::string::npos);
  // An output that is an input is refused, and the input stays as it was.
  const Result clobber = run({"grade", "--exercises", (dir / "lecture.json").string(), "--answers", (dir / "answers.csv").string(), "--out",
                           (dir / "answers.csv").string()});
  EXPECT_EQ(clobber.exit_code, 2);
  EXPECT_EQ(readTextFile(dir / "lecture.json"), exercises_before);
  EXPECT_EQ(readTextFile(dir / "answers.csv"), answers_before);
  // A bad exercise file: exit 2, the line named, and no report written.
  std::ofstream(dir / "broken.json") << "{\n  \"exercises\": [\n    {\"kind\": }\n  ]\n}\n";
  const Result broken = run({"grade", "--exercises", (dir / "broken.json").string(), "--answers", (dir / "answers.csv").string(), "--out",
                          (dir / "new-report.csv").string()});
  EXPECT_EQ(broken.exit_code, 2);
  EXPECT_NE(broken.err.find("line 3"), std::string::npos) << broken.err;
  EXPECT_FALSE(fs::exists(dir / "new-report.csv"));
  EXPECT_EQ(run({"grade", "--exercises", (dir / "lecture.json").string(), "--answers", (dir / "missing.csv").string(), "--out",
                 (dir / "r.csv").string()}).exit_code, 1) << "a missing file: the system refuses (IoError)";
  // A CSV that is not UTF-8 (a Latin-1 name, as a spreadsheet may save it) is refused with its
  // line, before anything is graded or written; its names would be garbled in every report.
  std::ofstream(dir / "latin1.csv") << "student,exercise,answer\nalice,euler-80,\"70.85, 63.31, -19.15\"\n"
                                    << "M\xfcller,euler-80,\"70.85, 63.31, -19.15\"\n";
  const Result latin1 = run({"grade", "--exercises", (dir / "lecture.json").string(), "--answers", (dir / "latin1.csv").string(), "--out",
                          (dir / "latin1-report.csv").string()});
  EXPECT_EQ(latin1.exit_code, 2);
  EXPECT_NE(latin1.err.find("latin1.csv:3: not valid UTF-8"), std::string::npos) << latin1.err;
  EXPECT_TRUE(latin1.out.empty()) << latin1.out;
  EXPECT_FALSE(fs::exists(dir / "latin1-report.csv"));
  // No answers (an empty file, a header alone, or only malformed rows): nothing to grade is bad
  // input, as an exercise file without exercises is; no report.
  std::ofstream(dir / "empty.csv") << "";
  std::ofstream(dir / "header.csv") << "student,exercise,answer\n";
  std::ofstream(dir / "malformed.csv") << "student,exercise,answer\nalice,euler-80\n";
  for (const char* name : {"empty.csv", "header.csv", "malformed.csv"}) {
    SCOPED_TRACE(name);
    const Result none = run({"grade", "--exercises", (dir / "lecture.json").string(), "--answers", (dir / name).string(), "--out",
                          (dir / "none-report.csv").string()});
    EXPECT_EQ(none.exit_code, 2);
    EXPECT_TRUE(none.out.empty()) << none.out;
    EXPECT_TRUE(none.err.find("holds no answers") != std::string::npos || none.err.find("could be graded") != std::string::npos)
        << none.err;
    EXPECT_NE(none.err.find(name), std::string::npos) << none.err;
    EXPECT_FALSE(fs::exists(dir / "none-report.csv"));
  }
  const Result malformed = run({"grade", "--exercises", (dir / "lecture.json").string(), "--answers", (dir / "malformed.csv").string(),
                             "--out", (dir / "none-report.csv").string()});
  EXPECT_NE(malformed.err.find("malformed.csv:2:"), std::string::npos) << "the row's problem is still named: " << malformed.err;
  // One student, one answer: the counts are singular.
  std::ofstream(dir / "one.csv") << "student,exercise,answer\nalice,euler-80,\"70.85, 63.31, -19.15\"\n";
  const Result one = run({"grade", "--exercises", (dir / "lecture.json").string(), "--answers", (dir / "one.csv").string(), "--out",
                       (dir / "one-report.html").string()});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_NE(one.out.find("1 student, "), std::string::npos) << one.out;
  EXPECT_NE(one.out.find("1 answer graded"), std::string::npos) << one.out;
  EXPECT_EQ(one.out.find("1 students"), std::string::npos) << one.out;
  const std::string one_html = readTextFile(dir / "one-report.html");
  EXPECT_NE(one_html.find("1 student, "), std::string::npos);
  EXPECT_NE(one_html.find("1 answer graded, 0 malformed rows."), std::string::npos);
  // Reports go together: the second one unwritable, the first is not written either.
  const Result half = run({"grade", "--exercises", (dir / "lecture.json").string(), "--answers", (dir / "answers.csv").string(), "--out",
                        (dir / "first.csv").string(), "--out", (dir / "missing" / "second.json").string()});
  EXPECT_EQ(half.exit_code, 1);
  EXPECT_FALSE(fs::exists(dir / "first.csv"));
}

}  // namespace
