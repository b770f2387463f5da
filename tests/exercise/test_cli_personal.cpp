// `rotlab exercise sheet --students` and `rotlab grade` with a personal key, run as a process:
// byte-identical files on a second run, one sheet per student, bad rosters refused with
// file:line and nothing written, each row graded against its own student's variant.
#include <rotlab/exercise/exercise.hpp>
#include <rotlab/exercise/io.hpp>
#include <rotlab/support/files.hpp>

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace personal_cli_test {

namespace fs = std::filesystem;
using rotlab::support::readTextFile;

struct CliRun {
  int exit_code = -1;
  std::string out, err;
};

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

fs::path personalScratchRoot() { return fs::temp_directory_path() / ("rotlab-personal-cli-" + std::to_string(::getpid())); }

/// The scratch folders are removed when the tests end.
class PersonalScratchCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(personalScratchRoot(), ec);
  }
};
::testing::Environment* const kPersonalScratchCleanup = ::testing::AddGlobalTestEnvironment(new PersonalScratchCleanup);

fs::path personalScratch(const std::string& name) {
  const fs::path d = personalScratchRoot() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// Runs rotlab in `dir` (relative paths are the folder's).
CliRun runIn(const fs::path& dir, const std::vector<std::string>& args) {
  std::string cmd = "cd " + shellQuote(dir.string()) + " && " + shellQuote(ROTLAB_EXERCISE_CLI);
  for (const auto& a : args) cmd += " " + shellQuote(a);
  const fs::path out = dir.parent_path() / (dir.filename().string() + ".stdout"), err = dir.parent_path() / (dir.filename().string() + ".stderr");
  cmd += " >" + shellQuote(out.string()) + " 2>" + shellQuote(err.string());
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readTextFile(out);
  r.err = readTextFile(err);
  return r;
}

void writeText(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

/// Every file under `dir`, by relative path, with its bytes.
std::map<std::string, std::string> filesUnder(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file()) out[fs::relative(entry.path(), dir).string()] = readTextFile(entry.path());
  return out;
}

bool hasNan(const std::string& s) { return std::regex_search(s, std::regex(R"(\bnan\b)", std::regex::icase)); }

const std::string kRoster = "id,name\ns01,Ada Lovelace\ns02,\"Noether, Emmy\"\ns03,Carl Gauss\n";
const std::vector<std::string> kSheetArgs = {"exercise", "sheet", "--students", "roster.csv", "--kinds", "1,3,5,10",
                                             "--count", "4", "--seed", "7", "--out", "sheets/week.md",
                                             "--out", "sheets/week.html", "--key", "key.json"};

fs::path makeClass(const std::string& name) {
  const fs::path dir = personalScratch(name);
  writeText(dir / "roster.csv", kRoster);
  fs::create_directories(dir / "sheets");
  return dir;
}

TEST(PersonalSheetsCli, OneSheetPerStudentAndByteIdenticalOnASecondRun) {
  const fs::path a = makeClass("a"), b = makeClass("b");
  const CliRun ra = runIn(a, kSheetArgs), rb = runIn(b, kSheetArgs);
  ASSERT_EQ(ra.exit_code, 0) << ra.err;
  ASSERT_EQ(rb.exit_code, 0) << rb.err;
  EXPECT_EQ(ra.out, rb.out);
  const auto files_a = filesUnder(a), files_b = filesUnder(b);
  EXPECT_EQ(files_a, files_b);
  for (const char* id : {"s01", "s02", "s03"})
    for (const char* ext : {".md", ".html"}) {
      const std::string path = std::string("sheets/week-") + id + ext;
      ASSERT_TRUE(files_a.count(path)) << path << "\n" << ra.out;
      EXPECT_FALSE(hasNan(files_a.at(path))) << path;
      EXPECT_NE(ra.out.find("wrote " + path), std::string::npos) << ra.out;
    }
  EXPECT_NE(files_a.at("sheets/week-s02.md").find("Noether, Emmy (s02)"), std::string::npos);
  // The questions differ from student to student (the title aside).
  const auto body = [](const std::string& md) { return md.substr(md.find('\n')); };
  EXPECT_NE(body(files_a.at("sheets/week-s01.md")), body(files_a.at("sheets/week-s02.md")));
  // The key: four variants per student, each naming its student.
  std::map<std::string, int> per_student;
  for (const auto& e : rotlab::exercise::loadExerciseFile(a / "key.json").exercises) ++per_student[e.student];
  EXPECT_EQ(per_student, (std::map<std::string, int>{{"s01", 4}, {"s02", 4}, {"s03", 4}}));
  // Another seed: other numbers.
  std::vector<std::string> other = kSheetArgs;
  other[9] = "8";
  const fs::path c = makeClass("c");
  ASSERT_EQ(runIn(c, other).exit_code, 0);
  EXPECT_NE(filesUnder(c).at("key.json"), files_a.at("key.json"));
}

TEST(PersonalSheetsCli, BadRostersExitTwoWithFileLineAndWriteNothing) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"id,name\ns01,Ada\ns01,Bob\n", "roster.csv:3:"},
      {"student,name\ns01,Ada\n", "roster.csv:1:"},
      {"id,name\ns01,Ada\n,Bob\n", "roster.csv:3:"},
      {"id,name\ns01,\"Ada\n", "roster.csv:2:"},
      {"id,name\ns01,Ad\xFF" "a\n", "roster.csv:2:"},
  };
  for (const auto& [roster, where] : cases) {
    const fs::path dir = makeClass("bad");
    writeText(dir / "roster.csv", roster);
    const CliRun r = runIn(dir, kSheetArgs);
    EXPECT_EQ(r.exit_code, 2) << roster;
    EXPECT_NE(r.err.find(where), std::string::npos) << r.err;
    EXPECT_EQ(filesUnder(dir).size(), 1u) << "only the roster: " << r.out;
  }
  // A sheet folder that does not exist: no sheet and no key (all or nothing).
  const fs::path dir = makeClass("nofolder");
  fs::remove(dir / "sheets");
  const CliRun r = runIn(dir, kSheetArgs);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(filesUnder(dir).size(), 1u);
  // Personal sheets need their key; they draw their own exercises.
  EXPECT_EQ(runIn(makeClass("nokey"), {"exercise", "sheet", "--students", "roster.csv", "--out", "s.md"}).exit_code, 2);
  EXPECT_EQ(runIn(makeClass("flag"), {"exercise", "sheet", "--allow-gimbal-lock", "--out", "s.md"}).exit_code, 2);
}

TEST(PersonalSheetsCli, GradeChecksEachRowAgainstItsOwnStudentsVariant) {
  const fs::path dir = makeClass("grade");
  ASSERT_EQ(runIn(dir, kSheetArgs).exit_code, 0);
  // s01's right answers (the key's answer texts), handed in by s01 and copied by s02.
  std::string csv = "student,exercise,answer\n";
  for (const auto& e : rotlab::exercise::loadExerciseFile(dir / "key.json").exercises)
    if (e.student == "s01")
      for (const char* who : {"s01", "s02"}) csv += std::string(who) + "," + e.id + ",\"" + rotlab::exercise::solve(e).text + "\"\n";
  csv += "zed,1,\"10, 20, 30\"\n";
  // One variant by STUDENT/ID, for check and solve.
  const auto s01 = rotlab::exercise::loadExerciseFile(dir / "key.json").exercises.front();
  ASSERT_EQ(s01.student, "s01");
  const std::string answer = rotlab::exercise::solve(s01).text;
  EXPECT_EQ(runIn(dir, {"check", "--exercise", "key.json:s01/" + s01.id, "--answer", answer}).exit_code, 0);
  EXPECT_EQ(runIn(dir, {"check", "--exercise", "key.json:s02/" + s01.id, "--answer", answer}).exit_code, 1);
  const CliRun plain_id = runIn(dir, {"check", "--exercise", "key.json:" + s01.id, "--answer", answer});
  EXPECT_EQ(plain_id.exit_code, 2);
  EXPECT_NE(plain_id.err.find("s03/4"), std::string::npos) << plain_id.err;
  writeText(dir / "answers.csv", csv);
  const CliRun r = runIn(dir, {"grade", "--exercises", "key.json", "--answers", "answers.csv", "--out", "report.csv", "--out", "report.html"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("2 students, 4 exercises, 8 answers graded"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("answers.csv:10:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'zed'"), std::string::npos) << r.err;
  // report.csv: line,student,exercise,answer,verdict,... (the answer quoted)
  std::map<std::string, int> correct, wrong;
  const std::string report = readTextFile(dir / "report.csv");
  const std::regex row(R"(^\d+,(s0\d),\d,"[^"]*",(correct|wrong),)");
  std::istringstream lines(report);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_search(line, m, row)) ++(m[2] == "correct" ? correct : wrong)[m[1]];
  }
  EXPECT_EQ(correct, (std::map<std::string, int>{{"s01", 4}})) << report;
  EXPECT_EQ(wrong, (std::map<std::string, int>{{"s02", 4}})) << report;
  EXPECT_FALSE(hasNan(report));
  EXPECT_FALSE(hasNan(readTextFile(dir / "report.html")));
  EXPECT_FALSE(hasNan(r.out + r.err));
}

}  // namespace personal_cli_test
