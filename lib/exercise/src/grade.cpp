// Grading a class: the answers CSV and the statistics.
#include "csv.hpp"

#include <rotlab/exercise/grade.hpp>
#include <rotlab/support/text.hpp>

#include <algorithm>
#include <map>
#include <unordered_map>
#include <unordered_set>

namespace rotlab::exercise {

namespace {

using detail::CsvFields;
using detail::readCsvRecord;

void sortCounts(std::vector<MistakeCount>& counts) {
  std::stable_sort(counts.begin(), counts.end(), [](const MistakeCount& a, const MistakeCount& b) {
    return a.count != b.count ? a.count > b.count : static_cast<int>(a.mistake) < static_cast<int>(b.mistake);
  });
}

std::vector<MistakeCount> toCounts(const std::map<Mistake, int>& m) {
  std::vector<MistakeCount> v;
  for (const auto& [mistake, count] : m) v.push_back({mistake, count});
  sortCounts(v);
  return v;
}

}  // namespace

AnswerSheet parseAnswersCsv(std::string_view text) {
  AnswerSheet sheet;
  std::size_t pos = 0, line = 1;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") pos = 3;  // a UTF-8 byte order mark from spreadsheets
  bool first_record = true;
  while (pos < text.size()) {
    const std::size_t record_line = line;
    // Blank lines and '#' comments.
    std::size_t end = text.find('\n', pos);
    const std::string whole(support::trim(text.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos)));
    if (whole.empty() || whole[0] == '#') {
      pos = end == std::string_view::npos ? text.size() : end + 1;
      ++line;
      continue;
    }
    CsvFields f;
    std::string error;
    const bool ok = readCsvRecord(text, pos, line, f, error);
    ++line;
    if (!ok) {
      sheet.problems.push_back({record_line, "malformed row: " + error});
      if (error == "unterminated quote") break;
      continue;
    }
    if (first_record) {
      first_record = false;
      if (f.values.size() >= 2 && support::toLower(f.values[0]) == "student" &&
          (support::toLower(f.values[1]) == "exercise" || support::toLower(f.values[1]) == "exercise_id" || support::toLower(f.values[1]) == "id"))
        continue;  // the header
    }
    if (f.values.size() < 3) {
      sheet.problems.push_back({record_line, "expected student, exercise id, answer; got " + std::to_string(f.values.size()) +
                                                 " field" + (f.values.size() == 1 ? "" : "s")});
      continue;
    }
    AnswerRow row;
    row.line = record_line;
    row.student = f.values[0];
    row.exercise_id = f.values[1];
    // An unquoted answer may contain commas: everything after the second comma.
    for (std::size_t i = 2; i < f.values.size(); ++i) row.answer += (i > 2 ? "," : "") + f.values[i];
    if (row.student.empty()) {
      sheet.problems.push_back({record_line, "the student name is empty"});
      continue;
    }
    if (row.exercise_id.empty()) {
      sheet.problems.push_back({record_line, "the exercise id is empty"});
      continue;
    }
    sheet.rows.push_back(std::move(row));
  }
  return sheet;
}

namespace {
// One string per (student, exercise id): the student's length first, so no two pairs meet.
std::string answerKey(const AnswerRow& row) {
  return std::to_string(row.student.size()) + ':' + row.student + row.exercise_id;
}
}  // namespace

ClassReport grade(const std::vector<Exercise>& exercises, const AnswerSheet& sheet) {
  ClassReport report;
  report.problems = sheet.problems;
  // A personal key holds one variant of each exercise per student: rows are graded against the
  // variant of their own student, and the statistics gather the variants by exercise id.
  const bool personal = !exercises.empty() && !exercises.front().student.empty();
  std::unordered_map<std::string, std::size_t> index;         // answerKey(student, id) or id -> exercise
  std::unordered_map<std::string, std::size_t> result_index;  // id -> report.exercises
  std::map<std::string, double> student_max;                  // personal: each student's total
  std::unordered_map<std::string, std::string> key_spelling;  // personal: lower-case id -> the key's id
  std::vector<Key> keys;
  keys.reserve(exercises.size());
  for (std::size_t i = 0; i < exercises.size(); ++i) {
    const Exercise& e = exercises[i];
    index.emplace(personal ? answerKey(AnswerRow{0, e.student, e.id, ""}) : e.id, i);
    keys.push_back(solve(e));
    if (personal) {
      student_max[e.student] += e.points;
      key_spelling.emplace(support::toLower(e.student), e.student);
    }
    else report.max_points += e.points;
    if (!result_index.emplace(e.id, report.exercises.size()).second) continue;
    ExerciseResult r;
    r.id = e.id;
    r.kind = e.kind();
    r.points = e.points;
    report.exercises.push_back(r);
  }
  for (const auto& [student, total] : student_max) report.max_points = std::max(report.max_points, total);
  std::map<std::string, std::size_t> student_index;  // sorted by name
  std::unordered_set<std::string> seen;  // student and exercise id, see answerKey()
  std::vector<std::map<Mistake, int>> per_exercise(report.exercises.size());
  std::map<Mistake, int> overall;
  report.answers.reserve(sheet.rows.size());
  for (AnswerRow row : sheet.rows) {
    // A roster's ids are unique ignoring case (they name files): "S01" answers as "s01".
    if (personal)
      if (const auto it = key_spelling.find(support::toLower(row.student)); it != key_spelling.end()) row.student = it->second;
    if (personal && !student_max.count(row.student)) {
      report.problems.push_back({row.line, "the student '" + row.student + "' is not in the key (a personal key holds " +
                                               std::to_string(student_max.size()) + " students' variants)"});
      continue;
    }
    const auto it = index.find(personal ? answerKey(row) : row.exercise_id);
    if (it == index.end()) {
      report.problems.push_back({row.line, "unknown exercise id '" + row.exercise_id + "'"});
      continue;
    }
    if (!seen.insert(answerKey(row)).second) {
      report.problems.push_back({row.line, "a second answer of '" + row.student + "' to exercise '" + row.exercise_id +
                                               "' (the first one is graded)"});
      continue;
    }
    GradedAnswer g;
    g.exercise_index = it->second;
    g.result_index = result_index.at(exercises[it->second].id);
    const Exercise& e = exercises[it->second];
    student_index.emplace(row.student, 0);
    g.row = std::move(row);
    try {
      g.verdict = check(e, keys[it->second], g.row.answer);
    } catch (const InputError& err) {
      g.readable = false;
      g.read_error = err.what();
      g.verdict = Verdict{};
      g.verdict.error_text = std::string("unreadable answer: ") + err.what();
    }
    ExerciseResult& er = report.exercises[g.result_index];
    ++er.answered;
    if (g.verdict.correct) ++er.correct;
    if (!g.readable) ++er.unreadable;
    if (g.verdict.diagnosis) {
      ++per_exercise[g.result_index][g.verdict.diagnosis->mistake];
      ++overall[g.verdict.diagnosis->mistake];
    }
    report.answers.push_back(std::move(g));
  }
  // Students, sorted by name, with their answers in exercise order.
  for (auto& [name, idx] : student_index) {
    idx = report.students.size();
    StudentResult s;
    s.student = name;
    s.max_points = personal ? student_max.at(name) : report.max_points;
    report.students.push_back(s);
  }
  for (std::size_t i = 0; i < report.answers.size(); ++i) {
    const GradedAnswer& g = report.answers[i];
    StudentResult& s = report.students[student_index[g.row.student]];
    s.answers.push_back(i);
    ++s.answered;
    if (g.verdict.correct) ++s.correct;
    s.points += g.verdict.points;
  }
  for (StudentResult& s : report.students)
    std::stable_sort(s.answers.begin(), s.answers.end(), [&](std::size_t a, std::size_t b) {
      return report.answers[a].exercise_index < report.answers[b].exercise_index;
    });
  for (std::size_t i = 0; i < report.exercises.size(); ++i) report.exercises[i].mistakes = toCounts(per_exercise[i]);
  report.common_mistakes = toCounts(overall);
  std::stable_sort(report.problems.begin(), report.problems.end(),
                   [](const RowProblem& a, const RowProblem& b) { return a.line < b.line; });
  return report;
}

}  // namespace rotlab::exercise
