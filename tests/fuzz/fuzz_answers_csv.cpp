// Fuzz target: the answers CSV (rotlab::exercise::parseAnswersCsv), graded against the lecture
// exercises and one generated exercise of every kind, and the three class reports.
// Properties: rows and problems carry line numbers inside the text; every row has a student,
// an id and is graded at most once; points add up; no report prints NaN or inf.

#include "exercise_set.hpp"
#include "fuzz_support.hpp"

#include <rotlab/exercise/grade.hpp>
#include <rotlab/exercise/io.hpp>

#include <algorithm>
#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rotlab;
  const std::string_view text = fuzz::asText(data, size);
  const std::size_t lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;

  const exercise::AnswerSheet sheet = exercise::parseAnswersCsv(text);
  for (const auto& row : sheet.rows) {
    ROTLAB_FUZZ_CHECK(row.line >= 1 && row.line <= lines, "row line " + std::to_string(row.line));
    ROTLAB_FUZZ_CHECK(!row.student.empty() && !row.exercise_id.empty(), "row at line " + std::to_string(row.line));
  }
  for (const auto& p : sheet.problems) {
    ROTLAB_FUZZ_CHECK(p.line >= 1 && p.line <= lines, "problem line " + std::to_string(p.line));
    ROTLAB_FUZZ_CHECK(!p.message.empty(), "problem at line " + std::to_string(p.line));
  }

  // Only the exercises the rows refer to (grade() solves every exercise it is given, and the
  // solving is check_answer's target): ids found stay found, unknown ids stay unknown.
  std::vector<exercise::Exercise> exercises;
  for (const auto& e : fuzz::exerciseSet())
    if (std::any_of(sheet.rows.begin(), sheet.rows.end(), [&](const auto& row) { return row.exercise_id == e.id; }))
      exercises.push_back(e);
  const exercise::ClassReport report = exercise::grade(exercises, sheet);
  ROTLAB_FUZZ_CHECK(report.answers.size() + report.problems.size() >= sheet.rows.size(), "rows lost");
  double total_points = 0.0;
  for (const auto& g : report.answers) {
    const exercise::Exercise& e = exercises.at(g.exercise_index);
    ROTLAB_FUZZ_CHECK(g.row.exercise_id == e.id, g.row.exercise_id);
    ROTLAB_FUZZ_CHECK(g.verdict.points == (g.verdict.correct ? e.points : 0.0), g.row.answer);
    ROTLAB_FUZZ_CHECK(!g.verdict.error || std::isfinite(*g.verdict.error), g.row.answer);
    ROTLAB_FUZZ_CHECK(!g.verdict.correct || !g.verdict.diagnosis, g.row.answer);
    total_points += g.verdict.points;
  }
  double student_points = 0.0;
  for (const auto& s : report.students) {
    ROTLAB_FUZZ_CHECK(s.points <= s.max_points + 1e-9, s.student);
    student_points += s.points;
  }
  ROTLAB_FUZZ_CHECK(std::abs(student_points - total_points) <= 1e-9 * (1.0 + total_points), "points do not add up");

  const exercise::ExerciseFile file{"fuzz", exercises};
  for (const std::string& out : {exercise::reportCsv(report, file), exercise::reportHtml(report, file),
                                 exercise::reportJson(report, file)})
    ROTLAB_FUZZ_CHECK(!fuzz::printsBadNumber(out, text), out.substr(0, 4000));
  return 0;
}
