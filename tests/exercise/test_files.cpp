// Exercise files (JSON), keys, the answers CSV, grading a small class with known results,
// reports and atomic writing.
#include "own_math.hpp"

#include <rotlab/exercise/io.hpp>
#include <rotlab/support/files.hpp>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace {

using namespace rotlab;
using namespace rotlab::exercise;
using rotlab::support::readTextFile;
namespace fs = std::filesystem;

const std::string kExamples = ROTLAB_EXERCISE_EXAMPLES;

std::string messageOf(const std::string& json_text) {
  try {
    parseExerciseFile(json_text, "test.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ExerciseFiles, TheLectureExampleLoads) {
  const ExerciseFile f = loadExerciseFile(kExamples + "/lecture.json");
  ASSERT_EQ(f.exercises.size(), 16u);
  EXPECT_EQ(f.exercises[0].id, "euler-80");
  EXPECT_EQ(f.exercises[0].kind(), Kind::AxisAngleToEuler);
  EXPECT_EQ(f.exercises[0].points, 2.0);
  // The lecture's exercise, checked with the test's own arithmetic: 80 deg about (1,1,1).
  const Key key = solve(f.exercises[0]);
  const own::M3 R = own::rodrigues({1, 1, 1}, own::rad(80));
  EXPECT_LT(own::maxDiff(own::euler("ZXZ", own::rad(key.values[0]), own::rad(key.values[1]), own::rad(key.values[2])), R), 1e-9);
  // "rotation" as a text form for the gimbal-lock exercise.
  const Exercise& lock = f.exercises[5];
  EXPECT_EQ(lock.id, "hpr-gimbal-lock");
  EXPECT_EQ(lock.title, "At gimbal lock: only h + r is determined");
  EXPECT_EQ(statement(lock).title, lock.title) << "the teacher's title is shown";
  EXPECT_TRUE(solve(lock).gimbal_lock);
  std::set<Kind> kinds;
  for (const auto& e : f.exercises) kinds.insert(e.kind());
  EXPECT_EQ(kinds.size(), 12u) << "the example shows every kind";
}

TEST(ExerciseFiles, WrittenFilesReadBackToTheSameExercises) {
  ExerciseFile f;
  f.title = "round trip";
  f.exercises = generateSheet({}, 48, 2024);
  f.exercises[3].points = 2.5;
  f.exercises[0].radians = true;
  f.exercises[1].title = "a title";
  for (const std::string& text : {exerciseFileJson(f), keyJson(f)}) {
    const ExerciseFile back = parseExerciseFile(text, "round-trip.json");
    ASSERT_EQ(back.exercises.size(), f.exercises.size());
    EXPECT_EQ(back.title, "round trip");
    for (std::size_t i = 0; i < f.exercises.size(); ++i) {
      EXPECT_EQ(back.exercises[i].id, f.exercises[i].id);
      EXPECT_EQ(back.exercises[i].kind(), f.exercises[i].kind());
      EXPECT_EQ(back.exercises[i].points, f.exercises[i].points);
      EXPECT_EQ(back.exercises[i].radians, f.exercises[i].radians);
      EXPECT_EQ(back.exercises[i].title, f.exercises[i].title);
      const Key a = solve(f.exercises[i]), b = solve(back.exercises[i]);
      ASSERT_EQ(a.values.size(), b.values.size());
      for (std::size_t j = 0; j < a.values.size(); ++j) EXPECT_NEAR(a.values[j], b.values[j], 1e-9) << kindName(f.exercises[i].kind());
      EXPECT_EQ(a.matrix_class, b.matrix_class);
    }
  }
}

TEST(ExerciseFiles, TheKeyIsDerivedNotRead) {
  // A key file whose "key" was tampered with is read as an exercise file: the key is derived again.
  ExerciseFile f;
  f.exercises = {lectureEulerExercise()};
  nlohmann::json j = nlohmann::json::parse(keyJson(f));
  j["exercises"][0]["key"]["answer"] = "euler ZXZ 1,2,3";
  const ExerciseFile back = parseExerciseFile(j.dump(), "key.json");
  EXPECT_NE(solve(back.exercises[0]).text, "euler ZXZ 1,2,3");
  EXPECT_FALSE(check(back.exercises[0], "1, 2, 3").correct);
}

TEST(ExerciseFiles, MalformedFilesGiveClearErrors) {
  const struct {
    const char* json;
    const char* expected;
  } cases[] = {
      {"{\n  \"exercises\": [\n    {\"kind\": \"basic-rotation\",, }\n  ]\n}", "line 3"},
      {"{\"exercises\": []}", "empty"},
      {"{\"exercise\": [{}]}", "missing \"exercises\""},
      {"{\"exercises\": [{\"kind\": \"nope\"}]}", "unknown exercise kind 'nope'"},
      {"{\"exercises\": [{\"kind\": \"basic-rotation\", \"axis\": \"w\", \"angle_deg\": 30}]}", "\"axis\" must be \"x\", \"y\" or \"z\""},
      {"{\"exercises\": [{\"kind\": \"basic-rotation\", \"axis\": \"x\"}]}", "missing \"angle_deg\""},
      {"{\"exercises\": [{\"kind\": \"basic-rotation\", \"axis\": \"x\", \"angle_deg\": 3, \"angle_rad\": 1}]}", "not both"},
      {"{\"exercises\": [{\"kind\": \"basic-rotation\", \"axis\": \"x\", \"angle_deg\": 30, \"tolerence\": 1}]}", "unknown key \"tolerence\""},
      {"{\"exercises\": [{\"kind\": \"axis-angle-to-euler\", \"axis\": [0, 0, 0], \"angle_deg\": 30, \"sequence\": \"ZXZ\"}]}", "zero vector"},
      {"{\"exercises\": [{\"kind\": \"axis-angle-to-euler\", \"axis\": [1, 2], \"angle_deg\": 30, \"sequence\": \"ZXZ\"}]}", "array of 3 numbers"},
      {"{\"exercises\": [{\"kind\": \"axis-angle-to-euler\", \"axis\": [1, 2, 3], \"angle_deg\": 30, \"sequence\": \"ZZX\"}]}", "ZZX"},
      {"{\"exercises\": [{\"kind\": \"matrix-to-head-pitch-roll\", \"matrix\": [1, 0, 0, 0, 2, 0, 0, 0, 1]}]}", "not a rotation"},
      {"{\"exercises\": [{\"id\": \"a\", \"kind\": \"is-rotation\", \"matrix\": [1, 0, 0, 0, 1, 0, 0, 0, 1]},"
       " {\"id\": \"a\", \"kind\": \"is-rotation\", \"matrix\": [1, 0, 0, 0, 1, 0, 0, 0, 1]}]}", "used twice"},
      {"{\"exercises\": [{\"kind\": \"compose\", \"first\": \"axis-angle 1,0,0\", \"then\": \"identity\"}]}", "axis-angle"},
      {"{\"exercises\": [{\"kind\": \"slerp\", \"from\": [1, 0, 0, 0], \"to\": [0, 0, 0, 0], \"t\": 0.5}]}", "zero quaternion"},
      {"{\"exercises\": [{\"kind\": \"slerp\", \"from\": [1, 0, 0, 0], \"to\": [0, 1, 0, 0], \"t\": 2}]}", "t must be in [0, 1]"},
      {"{\"exercises\": [{\"kind\": \"quaternion-algebra\", \"operation\": \"inverse\", \"q\": [0, 0, 0, 0]}]}", "no inverse"},
      {"{\"exercises\": [{\"kind\": \"rotate-vector\", \"q\": [2, 0, 0, 0], \"vector\": [1, 0, 0]}]}", "unit quaternion"},
      {"{\"exercises\": [{\"kind\": \"basic-rotation\", \"axis\": \"x\", \"angle_deg\": \"30\"}]}", "must be a number"},
      {"[1, 2]", "expected a JSON object"},
      // Found in review: nlohmann's out_of_range escaped as an internal error (exit 1).
      {"{\"exercises\": [{\"kind\": \"basic-rotation\", \"axis\": \"x\", \"angle_deg\": 1e400}]}", "1e400"},
      // Found by fuzzing: n(q)^2 overflowed (the solution printed "n(q)² = ?") or underflowed.
      {"{\"exercises\": [{\"kind\": \"quaternion-algebra\", \"operation\": \"norm\", \"q\": [1e300, 1e300, 0, 0]}]}", "too large"},
      {"{\"exercises\": [{\"kind\": \"quaternion-algebra\", \"operation\": \"product\", \"q\": [1e200, 0, 0, 0], \"p\": [1e200, 0, 0, 0]}]}", "too large"},
      {"{\"exercises\": [{\"kind\": \"quaternion-algebra\", \"operation\": \"inverse\", \"q\": [1e-200, 0, 0, 0]}]}", "too small"},
  };
  for (const auto& c : cases) {
    const std::string m = messageOf(c.json);
    EXPECT_NE(m.find(c.expected), std::string::npos) << "for " << c.json << "\n  got: '" << m << "'";
    EXPECT_NE(m.find("test.json"), std::string::npos) << "the message names the file: " << m;
  }
  // The position of the exercise and its id are named.
  const std::string m = messageOf("{\"exercises\": [{\"kind\": \"is-rotation\", \"matrix\": [1,0,0,0,1,0,0,0,1]}, "
                                  "{\"id\": \"q7\", \"kind\": \"basic-rotation\", \"axis\": \"x\"}]}");
  EXPECT_NE(m.find("exercise 2 (id \"q7\")"), std::string::npos) << m;
  EXPECT_THROW(loadExerciseFile("/nonexistent/file.json"), IoError);
}

TEST(ExerciseFiles, LoadExerciseByFileAndId) {
  EXPECT_EQ(loadExercise(kExamples + "/lecture.json:quat-80").kind(), Kind::AxisAngleToQuaternion);
  EXPECT_THROW(loadExercise(kExamples + "/lecture.json"), InputError);  // 16 exercises: which one?
  try {
    loadExercise(kExamples + "/lecture.json:nope");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("euler-80"), std::string::npos) << "lists the ids: " << e.what();
  }
}

// ---------------------------------------------------------------------------------------------
// The answers CSV

TEST(AnswersCsv, QuotingCommasHeaderCommentsAndLineNumbers) {
  const std::string csv =
      "\xEF\xBB\xBFstudent,exercise,answer\n"
      "# a comment\n"
      "\n"
      "alice,e1,\"70.85, 63.31, -19.15\"\n"
      "bob,e1,70.85,63.31,-19.15\r\n"
      "\"o'neil, pat\",e2,\"say \"\"yes\"\"\"\n"
      "carol,e1\n"
      ",e1,1\n"
      "dave,,1\n"
      "erin,e1,\"multi\nline\"\n"
      "frank,e1,2\n"
      "gina,e1,\"unterminated\n";
  const AnswerSheet s = parseAnswersCsv(csv);
  ASSERT_EQ(s.rows.size(), 5u);
  EXPECT_EQ(s.rows[0].student, "alice");
  EXPECT_EQ(s.rows[0].answer, "70.85, 63.31, -19.15");
  EXPECT_EQ(s.rows[0].line, 4u);
  EXPECT_EQ(s.rows[1].answer, "70.85,63.31,-19.15");
  EXPECT_EQ(s.rows[2].student, "o'neil, pat");
  EXPECT_EQ(s.rows[2].answer, "say \"yes\"");
  EXPECT_EQ(s.rows[3].answer, "multi\nline");
  EXPECT_EQ(s.rows[3].line, 10u);
  EXPECT_EQ(s.rows[4].student, "frank");
  EXPECT_EQ(s.rows[4].line, 12u);
  ASSERT_EQ(s.problems.size(), 4u);
  EXPECT_EQ(s.problems[0].line, 7u);
  EXPECT_EQ(s.problems[1].line, 8u);
  EXPECT_NE(s.problems[1].message.find("student"), std::string::npos);
  EXPECT_EQ(s.problems[2].line, 9u);
  EXPECT_EQ(s.problems[3].line, 13u);
  EXPECT_NE(s.problems[3].message.find("unterminated"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Grading a small class with known results (examples/exercises/class-answers.csv: every row's
// verdict is known by construction, see the comments in the expectations).

TEST(Grading, TheExampleClassHasItsKnownResults) {
  const ExerciseFile f = loadExerciseFile(kExamples + "/lecture.json");
  const std::string csv_text = readTextFile(kExamples + "/class-answers.csv");
  const ClassReport r = grade(f.exercises, parseAnswersCsv(csv_text));

  // alice's two numeric answers, confirmed by the test's own arithmetic first.
  {
    const own::M3 R = own::rodrigues({1, 1, 1}, own::rad(80));
    const own::M3 alice = own::euler("ZXZ", own::rad(70.85), own::rad(63.31), own::rad(-19.15));
    const own::M3 d = own::mul(own::transpose(alice), R);
    EXPECT_LT(own::deg(std::acos(std::clamp((d[0][0] + d[1][1] + d[2][2] - 1) / 2, -1.0, 1.0))), 0.1);
    EXPECT_LT(own::qMaxDiffUpToSign({0.7660, 0.3711, 0.3711, 0.3711}, own::fromAxisAngle({1, 1, 1}, own::rad(80))), 0.002);
    // compose: first R_x(90), then R_y(90) = q_y q_x
    EXPECT_LT(own::qMaxDiffUpToSign({0.5, 0.5, 0.5, -0.5}, own::hamilton(own::fromAxisAngle({0, 1, 0}, own::rad(90)),
                                                                         own::fromAxisAngle({1, 0, 0}, own::rad(90)))),
              1e-12);
  }
  const std::map<std::pair<std::string, std::string>, std::string> expected = {
      {{"alice", "euler-80"}, "correct"},
      {{"alice", "quat-80"}, "correct"},
      {{"alice", "compose"}, "correct"},
      {{"alice", "rx-30"}, "correct"},
      {{"bob", "euler-80"}, "intrinsic-extrinsic-swapped"},  // (gamma, beta, alpha)
      {{"bob", "quat-80"}, "half-angle-forgotten"},          // (cos 80, sin 80 n)
      {{"bob", "compose"}, "composition-order"},             // q_x q_y
      {{"bob", "rx-30"}, "sign-or-handedness"},              // R_x(-30)
      {{"carol", "euler-80"}, "correct"},                    // the other branch
      {{"carol", "quat-80"}, "scalar-last"},
      {{"carol", "compose"}, "correct"},                     // 120 deg about (1,1,-1)
      {{"carol", "is-rotation"}, "reflection-taken-for-rotation"},
      {{"dave", "euler-80"}, "unit-mixup"},                  // radians without "rad"
      {{"dave", "compose"}, "unreadable"},
  };
  ASSERT_EQ(r.answers.size(), expected.size());
  for (const GradedAnswer& g : r.answers) {
    const auto it = expected.find({g.row.student, g.row.exercise_id});
    ASSERT_NE(it, expected.end()) << g.row.student << " " << g.row.exercise_id;
    const std::string got = !g.readable ? "unreadable" : g.verdict.correct ? "correct" : g.verdict.diagnosis ? info(g.verdict.diagnosis->mistake).id : "wrong";
    EXPECT_EQ(got, it->second) << g.row.student << " " << g.row.exercise_id << " line " << g.row.line;
  }
  ASSERT_EQ(r.students.size(), 4u);
  EXPECT_EQ(r.students[0].student, "alice");
  EXPECT_EQ(r.students[0].points, 5.0);  // 2 + 1 + 1 + 1
  EXPECT_EQ(r.students[1].points, 0.0);
  EXPECT_EQ(r.students[2].points, 3.0);  // 2 + 1
  EXPECT_EQ(r.students[3].points, 0.0);
  EXPECT_EQ(r.max_points, 17.0);
  // Malformed rows: line 16 (no answer) and 17 (unknown exercise); the rest graded.
  ASSERT_EQ(r.problems.size(), 2u);
  EXPECT_EQ(r.problems[0].line, 16u);
  EXPECT_EQ(r.problems[1].line, 17u);
  EXPECT_NE(r.problems[1].message.find("no-such-exercise"), std::string::npos);
  // Per exercise.
  const ExerciseResult& euler = r.exercises[0];
  EXPECT_EQ(euler.answered, 4);
  EXPECT_EQ(euler.correct, 2);
  ASSERT_EQ(euler.mistakes.size(), 2u);
  EXPECT_EQ(r.common_mistakes.size(), 7u);  // seven different mistakes, once each
  for (const auto& c : r.common_mistakes) EXPECT_EQ(c.count, 1);

  // Reports: the JSON reads back with the same totals; the CSV has one row per answer and per
  // malformed row; nothing prints NaN.
  const nlohmann::json j = nlohmann::json::parse(reportJson(r, f));
  EXPECT_EQ(j["students"].size(), 4u);
  EXPECT_EQ(j["students"][0]["points"].get<double>(), 5.0);
  EXPECT_EQ(j["problems"].size(), 2u);
  EXPECT_EQ(j["common_mistakes"].size(), 7u);
  const std::string csv = reportCsv(r, f);
  const AnswerSheet back = parseAnswersCsv(csv);  // the report's quoting is RFC 4180 too
  // Its header ("line,student,...") reads as one more row here.
  EXPECT_EQ(back.rows.size() + back.problems.size(), 1 + r.answers.size() + r.problems.size());
  EXPECT_EQ(back.problems.size(), r.problems.size()) << "the malformed rows are listed with an empty student";
  const std::string html = reportHtml(r, f);
  for (const char* name : {"alice", "bob", "carol", "dave", "line 16", "line 17"}) EXPECT_NE(html.find(name), std::string::npos) << name;
  for (const std::string& out : {csv, html, reportJson(r, f)}) {
    EXPECT_EQ(out.find("nan"), std::string::npos);
    EXPECT_EQ(out.find("http"), std::string::npos) << "no network references";
  }
}

TEST(Grading, ReportsOfACsvThatIsNotUtf8) {
  // Found by fuzzing: a Latin-1 name made reportJson throw nlohmann's type_error (exit 1).
  const std::vector<Exercise> ex = {lectureEulerExercise()};
  const ClassReport r = grade(ex, parseAnswersCsv("M\xfcller,lecture-euler,70.85,63.31,-19.15\n"));
  ASSERT_EQ(r.answers.size(), 1u);
  const ExerciseFile f{"t", ex};
  std::string report;
  ASSERT_NO_THROW(report = reportJson(r, f));
  EXPECT_NE(report.find("M\xef\xbf\xbdller"), std::string::npos) << report;  // U+FFFD
  EXPECT_NE(reportCsv(r, f).find("M\xfcller"), std::string::npos);
}

// The report's rows split into fields by RFC 4180 (quotes doubled inside quoted fields).
std::vector<std::vector<std::string>> csvRecords(const std::string& csv) {
  std::vector<std::vector<std::string>> records(1, std::vector<std::string>(1));
  bool quoted = false;
  for (std::size_t i = 0; i < csv.size(); ++i) {
    const char c = csv[i];
    if (quoted) {
      if (c == '"' && i + 1 < csv.size() && csv[i + 1] == '"') records.back().back() += csv[++i];
      else if (c == '"') quoted = false;
      else records.back().back() += c;
    } else if (c == '"') quoted = true;
    else if (c == ',') records.back().emplace_back();
    else if (c == '\n') records.emplace_back(1);
    else records.back().back() += c;
  }
  if (records.back().size() == 1 && records.back()[0].empty()) records.pop_back();
  return records;
}

TEST(Grading, TheCsvReportNeverHandsASpreadsheetAFormula) {
  // A name or an answer typed by a student that starts like a formula (= + - @) is written
  // with a leading ' so a spreadsheet shows it as text; numbers stay numbers.
  const std::vector<Exercise> ex = {lectureEulerExercise()};
  const ClassReport r = grade(ex, parseAnswersCsv("=HYPERLINK(\"x\"),lecture-euler,70.85,63.31,-19.15\n"
                                                  "@SUM(A1),lecture-euler,=1+2\n"
                                                  "-carol,lecture-euler,-70.85,63.31,-19.15\n"));
  ASSERT_EQ(r.answers.size(), 3u);
  const auto records = csvRecords(reportCsv(r, ExerciseFile{"t", ex}));
  ASSERT_EQ(records.size(), 4u);
  std::set<std::string> students, answers;
  for (std::size_t i = 1; i < records.size(); ++i) {
    ASSERT_EQ(records[i].size(), 9u);
    students.insert(records[i][1]);
    answers.insert(records[i][3]);
  }
  EXPECT_EQ(students, (std::set<std::string>{"'=HYPERLINK(\"x\")", "'@SUM(A1)", "'-carol"}));
  EXPECT_EQ(answers, (std::set<std::string>{"70.85,63.31,-19.15", "'=1+2", "-70.85,63.31,-19.15"}));
}

TEST(Grading, DuplicateAnswersKeepTheFirst) {
  const std::vector<Exercise> ex = {lectureEulerExercise()};
  const ClassReport r = grade(ex, parseAnswersCsv("a,lecture-euler,1,2,3\na,lecture-euler,70.85,63.31,-19.15\n"));
  ASSERT_EQ(r.answers.size(), 1u);
  EXPECT_FALSE(r.answers[0].verdict.correct);
  ASSERT_EQ(r.problems.size(), 1u);
  EXPECT_EQ(r.problems[0].line, 2u);
}

// ---------------------------------------------------------------------------------------------
// Sheets and atomic writing

TEST(Sheets, MarkdownAndHtmlShowEveryExerciseWithoutNetwork) {
  ExerciseFile f = loadExerciseFile(kExamples + "/lecture.json");
  for (bool solutions : {false, true}) {
    const std::string md = sheetMarkdown(f, solutions), html = sheetHtml(f, solutions);
    for (const auto& e : f.exercises) {
      EXPECT_NE(md.find("`" + e.id + "`"), std::string::npos) << e.id;
      EXPECT_NE(html.find("<code>" + e.id + "</code>"), std::string::npos) << e.id;
    }
    EXPECT_NE(html.find("<table class=\"matrix\">"), std::string::npos);
    EXPECT_NE(html.find("R<sub>z</sub>"), std::string::npos) << "formulas with subscripts";
    for (const std::string& s : {md, html}) {
      EXPECT_EQ(s.find("nan"), std::string::npos);
      EXPECT_EQ(s.find("http"), std::string::npos);
      EXPECT_EQ(s.find("<script"), std::string::npos);
      EXPECT_EQ(s.find("Key:") != std::string::npos, solutions);
    }
  }
}

}  // namespace
