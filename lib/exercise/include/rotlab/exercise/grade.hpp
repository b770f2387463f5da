#pragma once
// Grading a class: the answers CSV, one verdict per answer, statistics per student, per
// exercise and the most common mistakes of the class. Standard C++ only.
//
// Answers CSV (UTF-8, RFC 4180 quoting): student (the roster id for a personal key), exercise id, answer. An optional header row
// "student,exercise,answer" is skipped, as are blank lines and lines starting with '#'.
// Because answers contain commas, an unquoted row with more than three fields takes everything
// after the second comma as the answer:  alice,euler-80,70.85,63.31,-19.15
// Malformed rows (too few fields, empty student or id, unknown exercise, an unterminated quote,
// a second answer of the same student to the same exercise) are reported with their line
// number and left out; every other row is graded.

#include <rotlab/exercise/check.hpp>
#include <rotlab/exercise/exercise.hpp>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace rotlab::exercise {

struct AnswerRow {
  std::size_t line = 0;  // 1-based line in the CSV
  std::string student;
  std::string exercise_id;
  std::string answer;
};

struct RowProblem {
  std::size_t line = 0;
  std::string message;
};

struct AnswerSheet {
  std::vector<AnswerRow> rows;
  std::vector<RowProblem> problems;
};

/// Parses the CSV text (never throws for bad rows: they go to `problems`).
AnswerSheet parseAnswersCsv(std::string_view text);

struct GradedAnswer {
  AnswerRow row;
  std::size_t exercise_index = 0;  // into the exercise list (a personal key: the student's own variant)
  std::size_t result_index = 0;    // into ClassReport::exercises (equal to exercise_index unless the key is personal)
  Verdict verdict;
  bool readable = true;      // false: the answer could not be read (counts as wrong)
  std::string read_error;    // why, when not readable
};

struct MistakeCount {
  Mistake mistake;
  int count = 0;
};

struct StudentResult {
  std::string student;
  double points = 0.0;
  double max_points = 0.0;  // of all exercises, answered or not
  int answered = 0;
  int correct = 0;
  std::vector<std::size_t> answers;  // indices into ClassReport::answers, in exercise order
};

struct ExerciseResult {
  std::string id;  // a personal key: the variants of all students with this id
  Kind kind = Kind::AxisAngleToEuler;
  double points = 0.0;   // what the exercise is worth
  int answered = 0;
  int correct = 0;
  int unreadable = 0;
  std::vector<MistakeCount> mistakes;  // most common first
};

struct ClassReport {
  std::vector<GradedAnswer> answers;     // every graded row, in CSV order
  std::vector<StudentResult> students;   // sorted by name
  std::vector<ExerciseResult> exercises; // in exercise-file order
  std::vector<MistakeCount> common_mistakes;  // the whole class, most common first
  std::vector<RowProblem> problems;      // malformed rows
  double max_points = 0.0;
};

/// Grades every row against the exercises (unknown ids and duplicates become problems).
/// Each exercise is solved once. A personal key (every Exercise::student set, see variants.hpp)
/// grades each row against the variant of the row's student; a row whose student has no
/// variant in the key is a problem naming the student. Its ClassReport::exercises gather the
/// variants by id, and each student's max_points are those of their own variants.
ClassReport grade(const std::vector<Exercise>& exercises, const AnswerSheet& sheet);

}  // namespace rotlab::exercise
