// rotlab exercise new|solve|sheet, rotlab check, rotlab grade: the exercise engine's commands.
// Argument handling and printing only; everything else is rotlab::exercise.
#include "exercise_commands.hpp"

#include "../commands.hpp"
#include "../output.hpp"

#include <rotlab/angle.hpp>
#include <rotlab/exercise/check.hpp>
#include <rotlab/exercise/exercise.hpp>
#include <rotlab/exercise/grade.hpp>
#include <rotlab/exercise/io.hpp>
#include <rotlab/exercise/phrase.hpp>
#include <rotlab/exercise/roster.hpp>
#include <rotlab/exercise/variants.hpp>
#include <rotlab/exercise/solution.hpp>
#include <rotlab/support/files.hpp>
#include <rotlab/support/text.hpp>
#include <rotlab/text_form.hpp>

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <random>

namespace rotlab::cli {
namespace {

using namespace rotlab::exercise;
namespace fs = std::filesystem;

/// At most two decimals, trailing zeros dropped: points and means.
std::string numText(double v) {
  std::string s = formatNumberFixed(v, 2);
  while (s.find('.') != std::string::npos && (s.back() == '0' || s.back() == '.')) {
    const bool dot = s.back() == '.';
    s.pop_back();
    if (dot) break;
  }
  return s;
}

/// "1 point", "2.5 points": numText and the noun.
std::string pointsText(double points) { return support::counted(numText(points), "point"); }

/// An exercise named on the command line: FILE, FILE:ID, or a text such as
/// "80 deg about (1,1,1)" / "axis-angle 1,1,1 80" (the lecture's exercise in `sequence`).
std::vector<Exercise> resolveExercises(const std::string& spec, const std::string& sequence, bool all_if_many) {
  std::error_code ec;
  const auto colon = spec.rfind(':');
  const bool is_file = fs::is_regular_file(spec, ec) ||
                       (colon != std::string::npos && colon > 0 && fs::is_regular_file(spec.substr(0, colon), ec));
  if (is_file) {
    if (all_if_many && fs::is_regular_file(spec, ec)) return loadExerciseFile(spec).exercises;
    return {loadExercise(spec)};
  }
  // "80 deg about (1,1,1)", "80° around 1,1,1", "1.396 rad about (1, 1, 1)", or a text form
  AxisAnglePhrase phrase;
  try {
    phrase = parseRotationPhrase(spec);
  } catch (const InputError& err) {
    // Named like a file (a .json name, a path without spaces, an existing folder): the file's
    // own problem ("cannot read 'x.json': No such file or directory", "'/tmp' is a folder").
    const std::string file = colon != std::string::npos && colon > 0 && !fs::exists(spec, ec) ? spec.substr(0, colon) : spec;
    const bool path_like = file.find('/') != std::string::npos && file.find(' ') == std::string::npos;
    if (support::lowerCaseExtension(file) == ".json" || path_like || fs::exists(file, ec))
      (void)support::readTextFile(file);
    throw InputError("'" + spec + "' is neither an exercise file (FILE or FILE:ID) nor a rotation: " + err.what());
  }
  Exercise e;
  e.id = "text";
  e.radians = phrase.radians;
  e.parameters = AxisAngleToEuler{phrase.axis, phrase.angle_rad, EulerSequence::parse(sequence)};
  validate(e);
  return {e};
}

std::string statementText(const Exercise& e) {
  const Statement st = statement(e);
  std::string s = st.title + "  [" + kindName(e.kind()) + ", id " + e.id + "]\n" + st.text + "\n";
  if (!st.matrix.empty()) {
    std::size_t w = 0;
    for (const auto& r : st.matrix)
      for (const auto& c : r) w = std::max(w, c.size());
    for (const auto& r : st.matrix) {
      s += "    ";
      for (const auto& c : r) s += " " + std::string(w - c.size(), ' ') + c;
      s += "\n";
    }
  }
  s += "Answer: " + st.answer_format + "\n";
  return s;
}

// ---------------------------------------------------------------------------------------------

struct NewOptions {
  std::string kind;
  std::optional<std::uint64_t> seed;
  std::string id;
  bool json = false;
  bool radians = false;
};

int runNew(const NewOptions& o) {
  const Kind kind = parseKind(o.kind);
  const std::uint64_t seed = o.seed.value_or(std::random_device{}() ^ static_cast<std::uint64_t>(
                                                 std::chrono::steady_clock::now().time_since_epoch().count()));
  Exercise e = generate(kind, seed, o.id);
  if (o.radians) {
    if (kind != Kind::AxisAngleToEuler && kind != Kind::EulerToMatrix && kind != Kind::MatrixToHeadPitchRoll &&
        kind != Kind::BasicRotation && kind != Kind::AxisAngleToQuaternion)
      throw InputError("--radians applies to the kinds 1-5 only (they give or ask for angles)");
    e.radians = true;
  }
  if (o.json) {
    writeStdout(exerciseFileJson({"", {e}}));
  } else {
    writeStdout(statementText(e));
    writeStdout("(seed " + std::to_string(seed) + "; `--json` prints it as an exercise file)\n");
  }
  return 0;
}

struct SolveOptions {
  std::string target;
  std::string sequence = "ZXZ";
};

int runSolve(const SolveOptions& o) {
  const auto exercises = resolveExercises(o.target, o.sequence, true);
  for (std::size_t i = 0; i < exercises.size(); ++i) {
    if (i) writeStdout("\n" + std::string(72, '-') + "\n\n");
    writeStdout(formatSolution(solveStepByStep(exercises[i])));
  }
  return 0;
}

struct SheetOptions {
  int count = 10;
  std::vector<std::string> kinds, out;
  std::uint64_t seed = 1;
  std::string exercises, key, save_exercises, title, students;
  bool solutions = false, allow_gimbal_lock = false;
};

std::string sheetText(const ExerciseFile& file, const std::string& out, bool solutions) {
  const std::string ext = support::lowerCaseExtension(out);
  if (ext == ".md" || ext == ".markdown") return sheetMarkdown(file, solutions);
  if (ext == ".html" || ext == ".htm") return sheetHtml(file, solutions);
  throw InputError("--out '" + out + "': the sheet is written as .md or .html, by the extension");
}

/// A student's sheet: the --out path with "-ID" before its extension (sheets/week3.md -> sheets/week3-s01.md).
fs::path personalPath(const fs::path& out, const std::string& student_id) {
  return out.parent_path() / (out.stem().string() + "-" + student_id + out.extension().string());
}

void refuseInputs(const std::vector<std::pair<fs::path, std::string>>& files, const std::vector<std::string>& inputs) {
  std::error_code ec;
  for (const auto& [path, text] : files)
    for (const auto& in : inputs)
      if (!in.empty() && fs::exists(path, ec) && fs::equivalent(path, in, ec))
        throw InputError("'" + path.string() + "' is an input file; inputs are never overwritten");
}

int runSheet(const SheetOptions& o) {
  std::vector<Kind> kinds;
  for (const auto& k : o.kinds) kinds.push_back(parseKind(k));
  for (const auto& out : o.out) (void)sheetText({}, out, false);  // the extensions, before any work
  std::vector<std::pair<fs::path, std::string>> files;
  std::string report;
  ExerciseFile file;  // the key and the saved exercises: every exercise of every sheet
  if (!o.students.empty()) {
    if (!o.exercises.empty()) throw InputError("--students draws each student's own variants; it cannot be combined with --exercises");
    if (o.key.empty()) throw InputError("--students needs --key FILE: grading needs the key of every student's variants");
    const std::vector<Student> roster = parseRoster(support::readTextFile(o.students), fs::path(o.students).filename().string());
    const VariantOptions options{kinds, o.count, o.seed, o.allow_gimbal_lock};
    file.title = o.title.empty() ? "Rotations: exercise sheet (seed " + std::to_string(o.seed) + ")" : o.title;
    for (const Student& student : roster) {
      ExerciseFile own{file.title + " - " + (student.name.empty() ? student.id : student.name + " (" + student.id + ")"),
                       personalExercises(options, student.id)};
      for (const auto& out : o.out) {
        files.emplace_back(personalPath(out, student.id), sheetText(own, out, o.solutions));
        report += "wrote " + files.back().first.string() + " (" + (student.name.empty() ? student.id : student.name) + ", " +
                  support::counted(own.exercises.size(), "exercise") + ")\n";
      }
      file.exercises.insert(file.exercises.end(), own.exercises.begin(), own.exercises.end());
    }
    report += "wrote " + o.key + " (the key of " + support::counted(roster.size(), "student's variants", "students' variants") + "; rotlab grade --exercises " + o.key +
              " grades each answer against its student's own variant)\n";
  } else {
    if (o.allow_gimbal_lock) throw InputError("--allow-gimbal-lock applies to personal sheets (--students) only");
    if (!o.exercises.empty()) {
      file = loadExerciseFile(o.exercises);
    } else {
      file.exercises = generateSheet(kinds, o.count, o.seed);
      file.title = "Rotations: exercise sheet (seed " + std::to_string(o.seed) + ")";
    }
    if (!o.title.empty()) file.title = o.title;
    for (const auto& out : o.out) {
      files.emplace_back(out, sheetText(file, out, o.solutions));
      report += "wrote " + out + " (" + support::counted(file.exercises.size(), "exercise") + ")\n";
    }
    if (!o.key.empty())
      report += "wrote " + o.key + " (the key; it is also an exercise file: rotlab grade --exercises " + o.key + " ...)\n";
  }
  // Everything is generated before anything is written, and written all or nothing: a key that
  // cannot be written leaves no sheet without its key behind.
  if (!o.key.empty()) files.emplace_back(o.key, keyJson(file));
  if (!o.save_exercises.empty()) {
    files.emplace_back(o.save_exercises, exerciseFileJson(file));
    report += "wrote " + o.save_exercises + " (the exercise file)\n";
  }
  refuseInputs(files, {o.exercises, o.students});
  support::writeFilesAtomically(files);
  writeStdout(report);
  return 0;
}

struct CheckOptions {
  std::string exercise, answer, sequence = "ZXZ";
  bool json = false;
};

int runCheck(const CheckOptions& o) {
  const Exercise e = resolveExercises(o.exercise, o.sequence, false).front();
  const Key key = solve(e);
  const Verdict v = check(e, key, o.answer);  // AnswerError (bad input) propagates: exit 2
  std::string s;
  s += (v.correct ? "correct" : "wrong") + std::string(" (") + numText(v.points) + " of " + pointsText(e.points) + ")\n";
  for (const auto& n : v.notes) s += "  note: " + n + "\n";
  if (v.diagnosis)
    s += "  mistake: " + std::string(info(v.diagnosis->mistake).title) + "\n  why: " + v.diagnosis->explanation + "\n  lecture: " +
         v.diagnosis->equation + "\n";
  if (!v.correct && !v.error_text.empty()) s += "  how far: " + v.error_text + "\n";
  if (!v.hint.empty()) s += "  hint: " + v.hint + "\n";
  writeStdout(s);
  return v.correct ? 0 : kExitWrongAnswer;
}

struct GradeOptions {
  std::string exercises, answers;
  std::vector<std::string> out;
};

int runGrade(const GradeOptions& o) {
  const ExerciseFile file = loadExerciseFile(o.exercises);
  const std::string csv = support::readTextFile(o.answers);
  // A file saved in another encoding (Latin-1 from a spreadsheet) would grade and report its
  // names garbled: refused, the line named, nothing graded.
  if (const int bad = support::firstInvalidUtf8Line(csv))
    throw InputError(o.answers + ":" + std::to_string(bad) + ": not valid UTF-8; the answers CSV must be UTF-8 " +
                     "(a spreadsheet's \"CSV UTF-8\"), nothing was graded");
  std::error_code ec;
  for (const auto& out : o.out) {
    const std::string ext = support::lowerCaseExtension(out);
    if (ext != ".html" && ext != ".htm" && ext != ".csv" && ext != ".json")
      throw InputError("--out '" + out + "': a report is .html, .csv or .json, by the extension");
    for (const auto& in : {o.exercises, o.answers})
      if (fs::exists(out, ec) && fs::equivalent(out, in, ec))
        throw InputError("--out '" + out + "' is an input file; inputs are never overwritten");
  }
  const ClassReport report = grade(file.exercises, parseAnswersCsv(csv));
  const auto reportProblems = [&] {
    for (const auto& p : report.problems)
      std::fprintf(stderr, "rotlab grade: %s:%zu: %s (row not graded)\n", o.answers.c_str(), p.line, p.message.c_str());
  };
  if (report.answers.empty()) {
    reportProblems();
    throw InputError(report.problems.empty()
                         ? "'" + o.answers + "' holds no answers (expected rows: student, exercise id, answer); no report written"
                         : "no row of '" + o.answers + "' could be graded (the rows are listed above); no report written");
  }
  std::vector<std::pair<fs::path, std::string>> contents;
  for (const auto& out : o.out) {
    const std::string ext = support::lowerCaseExtension(out);
    contents.emplace_back(out, ext == ".json" ? reportJson(report, file) : ext == ".csv" ? reportCsv(report, file) : reportHtml(report, file));
  }
  support::writeFilesAtomically(contents);  // all reports or none

  std::string s = support::counted(report.students.size(), "student") + ", " + support::counted(report.exercises.size(), "exercise") +
                  ", " + support::counted(report.answers.size(), "answer") + " graded";
  if (!report.students.empty()) {
    double total = 0;
    for (const auto& st : report.students) total += st.points;
    s += "; mean " + numText(total / static_cast<double>(report.students.size())) + " of " + pointsText(report.max_points);
  }
  s += "\n";
  if (!report.common_mistakes.empty()) {
    s += "most common mistakes:\n";
    for (std::size_t i = 0; i < report.common_mistakes.size() && i < 5; ++i)
      s += "  " + std::to_string(report.common_mistakes[i].count) + " x " + info(report.common_mistakes[i].mistake).title + " (" +
           info(report.common_mistakes[i].mistake).equation + ")\n";
  }
  for (const auto& [path, text] : contents) s += "wrote " + path.string() + "\n";
  writeStdout(s);
  reportProblems();
  return 0;
}

}  // namespace

std::vector<std::pair<CLI::App*, std::function<int()>>> addExerciseCommands(CLI::App& app) {
  std::vector<std::pair<CLI::App*, std::function<int()>>> commands;

  CLI::App* exercise = app.add_subcommand("exercise", "Exercises: make one (new), solve one step by step (solve), make a sheet (sheet)");
  exercise->require_subcommand(1);

  auto new_options = std::make_shared<NewOptions>();
  CLI::App* make = exercise->add_subcommand("new", "Print a new random exercise of a kind");
  make->add_option("--kind", new_options->kind, "Kind: 1-13 or " + kindNameList())->required()->type_name("K");
  make->add_option("--seed", new_options->seed, "Seed (unsigned 64-bit); without it a random one, printed")
      ->type_name("N")
      ->check([](const std::string& text) { return seedProblem(text); });
  make->add_option("--id", new_options->id, "The exercise id (default KIND-SEED)")->type_name("ID");
  make->add_flag("--json", new_options->json, "Print it as an exercise file (JSON)");
  make->add_flag("--radians", new_options->radians, "Angles in radians (kinds 1-5)");
  make->footer("Example:\n  rotlab exercise new --kind axis-angle-to-euler --seed 7\n  rotlab exercise new --kind 3 --seed 2 --json > hpr.json");

  auto solve_options = std::make_shared<SolveOptions>();
  CLI::App* solve_cmd = exercise->add_subcommand("solve", "Print the worked solution, step by step");
  solve_cmd->add_option("exercise", solve_options->target,
                        "An exercise file (all its exercises), FILE:ID, or a rotation text such as \"80 deg about (1,1,1)\" "
                        "or \"axis-angle 1,1,1 80\" (its Euler angles are asked for)")
      ->required()->type_name("FILE|TEXT");
  solve_cmd->add_option("--sequence", solve_options->sequence, "For a TEXT: the Euler sequence (default ZXZ)")->type_name("SEQ");
  solve_cmd->footer("Example:\n  rotlab exercise solve \"80 deg about (1,1,1)\"\n  rotlab exercise solve lecture.json:euler-80-xyz");

  auto sheet_options = std::make_shared<SheetOptions>();
  CLI::App* sheet = exercise->add_subcommand("sheet", "Write an exercise sheet (Markdown or HTML) and its key (JSON)");
  sheet->add_option("--count", sheet_options->count, "How many exercises (default 10)")->type_name("N")->check(wholeNumber(1, kMaxSheetExercises));
  sheet->add_option("--kinds", sheet_options->kinds, "Kinds, cycled (default all thirteen)")->delimiter(',')->type_name("K,...");
  sheet->add_option("--seed", sheet_options->seed, "Seed (default 1)")->type_name("S")->check([](const std::string& text) { return seedProblem(text); });
  sheet->add_option("--exercises", sheet_options->exercises, "Use this exercise file instead of generating")->type_name("FILE");
  sheet->add_option("--out", sheet_options->out, "The sheet: .md or .html (repeatable: both); with --students each student's is FILE-ID.ext")
      ->required()->type_name("FILE");
  sheet->add_option("--key", sheet_options->key, "Also write the key (JSON; it is also an exercise file for grading)")->type_name("FILE");
  sheet->add_option("--save-exercises", sheet_options->save_exercises, "Also write the exercise file (JSON, without key)")->type_name("FILE");
  sheet->add_option("--title", sheet_options->title, "The sheet's title")->type_name("TEXT");
  sheet->add_flag("--solutions", sheet_options->solutions, "Include the key and the worked solutions in the sheet");
  sheet->add_option("--students", sheet_options->students,
                    "Personal sheets: a roster CSV (header id,name); each student gets the same kinds with their own numbers "
                    "(drawn from --seed and the id), one sheet each and one key for all")
      ->type_name("ROSTER");
  sheet->add_flag("--allow-gimbal-lock", sheet_options->allow_gimbal_lock,
                  "With --students: keep variants at gimbal lock (left out by default, like variants a typical mistake answers right)");
  sheet->footer("Example:\n  rotlab exercise sheet --count 6 --kinds 1,3,5 --seed 42 --out sheet.md --key key.json\n"
                "  rotlab exercise sheet --students roster.csv --kinds 1,3,10 --count 3 --seed 7 --out sheets/week3.html --key key.json");

  commands.emplace_back(exercise, [=]() -> int {
    if (make->parsed()) return runNew(*new_options);
    if (solve_cmd->parsed()) return runSolve(*solve_options);
    if (sheet->parsed()) return runSheet(*sheet_options);
    throw InputError("rotlab exercise needs new, solve or sheet (see `rotlab exercise --help`)");
  });

  auto check_options = std::make_shared<CheckOptions>();
  CLI::App* check_cmd = app.add_subcommand("check", "Check an answer: the verdict and the diagnosis (exit 0 correct, 1 wrong, 2 bad input)");
  check_cmd->add_option("--exercise", check_options->exercise, "FILE[:ID], or a rotation text (its Euler angles are asked for)")
      ->required()->type_name("FILE[:ID]|TEXT");
  check_cmd->add_option("--answer", check_options->answer, "The answer, e.g. \"70.85, 63.31, -19.15\" or \"quat 0.77,0.37,0.37,0.37\"")
      ->required()->type_name("TEXT");
  check_cmd->add_option("--sequence", check_options->sequence, "For a TEXT exercise: the Euler sequence (default ZXZ)")->type_name("SEQ");
  check_cmd->footer("Angles are degrees unless the exercise says radians; end the answer with \"rad\" (or \"deg\") to say.\n"
                    "Example:\n  rotlab check --exercise \"80 deg about (1,1,1)\" --answer \"70.85, 63.31, -19.15\"");
  commands.emplace_back(check_cmd, [=] { return runCheck(*check_options); });

  auto grade_options = std::make_shared<GradeOptions>();
  CLI::App* grade_cmd = app.add_subcommand("grade", "Grade a class: answers CSV against an exercise file; reports per student and exercise");
  grade_cmd->add_option("--exercises", grade_options->exercises, "The exercise file (or a key file)")->required()->type_name("FILE");
  grade_cmd->add_option("--answers", grade_options->answers, "CSV rows: student (the roster id for a personal key), exercise id, answer")->required()->type_name("FILE");
  grade_cmd->add_option("--out", grade_options->out, "Report(s): .html, .csv or .json (repeatable)")->required()->type_name("FILE");
  grade_cmd->footer("Malformed rows are reported with their line number on stderr and left out; the rest is graded.\n"
                    "A personal key (exercise sheet --students) grades each row against its student's own variant.\n"
                    "Reports are written whole or not at all; inputs are never modified.\n"
                    "Example:\n  rotlab grade --exercises key.json --answers class.csv --out report.html --out report.csv");
  commands.emplace_back(grade_cmd, [=] { return runGrade(*grade_options); });
  return commands;
}

}  // namespace rotlab::cli
