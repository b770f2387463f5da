#pragma once
// Files of the exercise engine (target rotlab_exercise_io, on nlohmann_json): the exercise
// file (JSON, written by hand or generated), the answer key, sheets (Markdown, HTML) and class
// reports (HTML, CSV, JSON). Files are read and written with rotlab::support (files.hpp): a
// bounded read, and writes that leave a file whole or untouched.
//
// Exercise file (unknown keys are errors, so a typo is not silently ignored):
//   {
//     "title": "Rotations - exercise sheet 1",           optional
//     "defaults": {"tolerance_deg": 0.1, "tolerance": 0.002, "points": 1},   optional
//     "exercises": [
//       {"id": "euler-80", "kind": "axis-angle-to-euler", "axis": [1, 1, 1], "angle_deg": 80,
//        "sequence": "ZXZ", "points": 2},
//       {"id": "hpr", "kind": "matrix-to-head-pitch-roll", "rotation": "euler yxz 30,90,10"},
//       ...
//     ]
//   }
// Per kind (angles as "<name>_deg" or "<name>_rad"; "radians": true asks for radians):
//   axis-angle-to-euler        axis [3], angle_deg, sequence
//   euler-to-matrix            sequence, angles_deg [3]
//   matrix-to-head-pitch-roll  matrix [9] (row-major) or rotation (text form)
//   basic-rotation             axis "x"|"y"|"z", angle_deg
//   axis-angle-to-quaternion   axis [3], angle_deg
//   quaternion-algebra         operation "product"|"conjugate"|"norm"|"inverse", q [4], p [4] (product)
//   rotate-vector              q [4] (w first) or rotation (text form), vector [3]
//   compose                    first, then (text forms)
//   vector-onto-vector         from [3], to [3]
//   slerp                      from [4], to [4] (or text forms), t, shortest (default true)
//   is-rotation                matrix [9]
//   complete-basis             axis [3]
//   orient-to-answer           target (text form), or nose [3] (the nose along it, the fin up)
// Every exercise may set id (default: its 1-based position), points, tolerance_deg, tolerance.
// Orient-to-answer's tolerance_deg is 5 (kOrientToleranceDeg) unless the exercise or the
// file's "defaults" set one; it is always written.
// A personal key (rotlab::exercise::personalExercises, the CLI's `exercise sheet --students`)
// gives every exercise "student": the roster id whose variant it is; then ids are unique per
// student, and either every exercise names its student or none does.
// Written keys "key" and "statement" (as in a key file) are ignored on reading: a key file is
// also an exercise file, and its key is derived again.

#include <rotlab/exercise/exercise.hpp>
#include <rotlab/exercise/grade.hpp>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace rotlab::exercise {

struct ExerciseFile {
  std::string title;
  std::vector<Exercise> exercises;
};

/// Parses exercise-file JSON; `source` names it in messages ("lecture.json"). Throws InputError
/// with the line and column of a JSON syntax error, or the exercise (position and id) and the
/// key of a bad value. Ids must be unique.
ExerciseFile parseExerciseFile(std::string_view json_text, const std::string& source);
/// Reads and parses a file; throws IoError when it cannot be read (rotlab::support::readTextFile).
ExerciseFile loadExerciseFile(const std::filesystem::path& path);
/// "FILE:ID" -> the exercise with that id ("FILE:STUDENT/ID" in a personal key); "FILE" -> the
/// only (or, with several, an error listing the ids). A path that exists as a whole wins over
/// the FILE:ID split.
Exercise loadExercise(const std::string& file_and_id);

/// The exercise file (parameters at full precision), readable by parseExerciseFile.
std::string exerciseFileJson(const ExerciseFile& file);
/// The key: the exercise file plus, per exercise, "statement" and the derived "key" (values,
/// text, other branch, gimbal-lock note, tolerances, points).
std::string keyJson(const ExerciseFile& file);

/// A sheet to hand out, with the answer format of each exercise (and, with solutions, the key
/// and the worked solution). HTML is self-contained (inline CSS, no scripts, no network).
std::string sheetMarkdown(const ExerciseFile& file, bool with_solutions = false);
std::string sheetHtml(const ExerciseFile& file, bool with_solutions = false);
/// The key on one line as the sheets print it: its text form, then the other branch and the
/// gimbal-lock note when there are.
std::string keyLine(const Key& key);

/// Class reports.
std::string reportJson(const ClassReport& report, const ExerciseFile& file);
std::string reportCsv(const ClassReport& report, const ExerciseFile& file);
std::string reportHtml(const ClassReport& report, const ExerciseFile& file);
/// One answer (compact JSON) with the members reportJson writes in a student's "answers": exercise, line, answer,
/// verdict ("correct", "wrong", "unreadable") and the verdict's members (correct, points,
/// mistake, mistake_title, explanation, equation, error, error_text, hint, notes).
std::string answerJson(const GradedAnswer& answer);

}  // namespace rotlab::exercise
