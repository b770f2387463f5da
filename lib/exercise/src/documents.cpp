// Sheets (Markdown, HTML) and class reports (HTML, CSV, JSON).
#include "format.hpp"

#include <rotlab/exercise/io.hpp>
#include <rotlab/exercise/solution.hpp>
#include <rotlab/support/html.hpp>
#include <rotlab/support/json_writer.hpp>
#include <rotlab/support/text.hpp>

#include <cmath>
#include <string_view>

namespace rotlab::exercise {

using namespace detail;

using support::escapeHtml;

namespace {

/// Formulas in HTML without MathJax: R_z(α) -> R<sub>z</sub>(α), R32 stays, ² etc. are Unicode.
std::string htmlFormula(std::string_view s) {
  std::string escaped = escapeHtml(s), out;
  for (std::size_t i = 0; i < escaped.size(); ++i) {
    if (escaped[i] == '_' && i > 0 && i + 1 < escaped.size() && std::isalpha(static_cast<unsigned char>(escaped[i - 1]))) {
      std::size_t j = i + 1;
      while (j < escaped.size() && std::isalnum(static_cast<unsigned char>(escaped[j]))) ++j;
      if (j > i + 1) {
        out += "<sub>" + escaped.substr(i + 1, j - i - 1) + "</sub>";
        i = j - 1;
        continue;
      }
    }
    out += escaped[i];
  }
  return out;
}

std::string mdEscape(std::string_view s) {
  std::string out;
  for (char c : s) {
    // Not '_': CommonMark never opens emphasis inside a word like R_z(α).
    if (c == '*' || c == '`' || c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::string pointsText(double p) { return num(p, 2) + (p == 1.0 ? " point" : " points"); }

constexpr const char* kCss = R"(body{font-family:system-ui,-apple-system,"Segoe UI",sans-serif;max-width:52em;margin:2em auto;padding:0 1em;line-height:1.5;color:#222}
h1{font-size:1.6em}h2{font-size:1.15em;margin-top:1.8em;border-bottom:1px solid #ddd}
table.matrix{border-left:2px solid #444;border-right:2px solid #444;border-collapse:separate;border-spacing:.8em .1em;margin:.6em 0;font-family:ui-monospace,monospace}
table.matrix td{text-align:right}
table.data{border-collapse:collapse;margin:.8em 0}table.data th,table.data td{border:1px solid #ccc;padding:.2em .6em;text-align:left}
.answer{color:#555;font-style:italic}.key{background:#f4f8f4;border-left:4px solid #4a4;padding:.4em .8em;margin:.6em 0}
pre{background:#f6f6f6;padding:.6em;overflow-x:auto}.ok{color:#186a1d}.bad{color:#a01818}.small{color:#666;font-size:.9em})";

std::string htmlMatrix(const std::vector<std::vector<std::string>>& rows) {
  support::MatrixTableStyle style;
  style.table_class = "matrix";  // drawn by kCss
  return support::matrixTableHtml(rows, style) + "\n";
}

std::string mdMatrix(const std::vector<std::vector<std::string>>& rows) {
  std::size_t w = 0;
  for (const auto& r : rows)
    for (const auto& c : r) w = std::max(w, c.size());
  std::string s = "```\n";
  const char* left[3] = {"⎡", "⎢", "⎣"};
  const char* right[3] = {"⎤", "⎥", "⎦"};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    s += left[i % 3];
    for (const auto& c : rows[i]) s += " " + std::string(w - c.size(), ' ') + c;
    s += std::string(" ") + right[i % 3] + "\n";
  }
  return s + "```\n";
}

/// What the checker accepts, so that students know how precisely to answer.
std::string toleranceText(const Exercise& e) {
  if (e.kind() == Kind::OrientToAnswer) return "";  // its answer format names the angle already
  const Key key = solve(e);
  switch (key.shape) {
    case AnswerShape::Angles: return "accepted within " + num(e.tolerance.angle_deg) + "° per angle (or as a rotation)";
    case AnswerShape::Rotation:
      return "accepted within " + num(e.tolerance.angle_deg) + "° as a rotation, or " + num(e.tolerance.component) + " per component";
    case AnswerShape::Classification: return "";
    default: return "accepted within " + num(e.tolerance.component) + " per number";
  }
}

std::string fileTitle(const ExerciseFile& f) { return f.title.empty() ? "Rotations: exercises" : f.title; }

}  // namespace

std::string keyLine(const Key& key) {
  std::string s = key.text;
  if (key.alternative) s += "   (other branch: " + join(*key.alternative, 4) + ")";
  if (key.gimbal_lock) s += "   (" + key.gimbal_note + ")";
  return s;
}

std::string sheetMarkdown(const ExerciseFile& file, bool with_solutions) {
  std::string s = "# " + mdEscape(fileTitle(file)) + "\n\n";
  s += "Angles are in degrees unless an exercise says otherwise. Quaternions are written scalar first, (w, x, y, z). "
       "Euler sequences: UPPERCASE intrinsic (about the moving axes), lowercase extrinsic (about the fixed axes).\n";
  int n = 0;
  for (const auto& e : file.exercises) {
    const Statement st = statement(e);
    s += "\n## " + std::to_string(++n) + ". " + mdEscape(st.title) + "\n\n";
    s += "*Exercise `" + e.id + "`, " + pointsText(e.points) + "*\n\n";
    s += mdEscape(st.text) + "\n";
    if (!st.matrix.empty()) s += "\n" + mdMatrix(st.matrix);
    const std::string tolerance = toleranceText(e);
    s += "\n*Answer:* " + mdEscape(st.answer_format) + (tolerance.empty() ? "" : "; " + tolerance) + "\n";
    if (with_solutions) {
      const Key key = solve(e);
      s += "\n**Key:** `" + keyLine(key) + "`\n\n```\n" + formatSolution(solveStepByStep(e)) + "```\n";
    }
  }
  return s;
}

std::string sheetHtml(const ExerciseFile& file, bool with_solutions) {
  std::string s = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + escapeHtml(fileTitle(file)) +
                  "</title>\n<style>" + kCss + "</style></head><body>\n<h1>" + escapeHtml(fileTitle(file)) + "</h1>\n";
  s += "<p class=\"small\">Angles are in degrees unless an exercise says otherwise. Quaternions are written scalar first, "
       "(w, x, y, z). Euler sequences: UPPERCASE intrinsic (about the moving axes), lowercase extrinsic (about the fixed axes).</p>\n";
  int n = 0;
  for (const auto& e : file.exercises) {
    const Statement st = statement(e);
    s += "<h2>" + std::to_string(++n) + ". " + escapeHtml(st.title) + "</h2>\n<p class=\"small\">Exercise <code>" + escapeHtml(e.id) +
         "</code>, " + pointsText(e.points) + "</p>\n<p>" + htmlFormula(st.text) + "</p>\n";
    if (!st.matrix.empty()) s += htmlMatrix(st.matrix);
    const std::string tolerance = toleranceText(e);
    s += "<p class=\"answer\">Answer: " + htmlFormula(st.answer_format) + (tolerance.empty() ? "" : "; " + escapeHtml(tolerance)) + "</p>\n";
    if (with_solutions) {
      const Key key = solve(e);
      s += "<div class=\"key\"><b>Key:</b> <code>" + escapeHtml(keyLine(key)) + "</code></div>\n<pre>" +
           escapeHtml(formatSolution(solveStepByStep(e))) + "</pre>\n";
    }
  }
  return s + "</body></html>\n";
}

// ---------------------------------------------------------------------------------------------
// Reports

namespace {

// The verdict's members of an answer object.
void writeVerdict(support::JsonWriter& j, const Verdict& v) {
  j.member("correct", v.correct).member("points", v.points);
  if (v.diagnosis) {
    j.member("mistake", info(v.diagnosis->mistake).id).member("mistake_title", info(v.diagnosis->mistake).title);
    j.member("explanation", v.diagnosis->explanation).member("equation", v.diagnosis->equation);
  }
  if (v.error && std::isfinite(*v.error)) j.member("error", *v.error);  // JSON has no inf
  if (!v.error_text.empty()) j.member("error_text", v.error_text);
  if (!v.hint.empty()) j.member("hint", v.hint);
  if (!v.notes.empty()) {
    j.key("notes").beginArray();
    for (const std::string& note : v.notes) j.value(note);
    j.endArray();
  }
}

void writeCounts(support::JsonWriter& j, const std::vector<MistakeCount>& counts) {
  j.beginArray();
  for (const auto& c : counts) {
    j.beginObject().member("mistake", info(c.mistake).id).member("title", info(c.mistake).title);
    j.member("equation", info(c.mistake).equation).member("count", c.count).endObject();
  }
  j.endArray();
}

// A spreadsheet reads a cell starting with = + - @ (or a tab or CR before one) as a formula.
// Names and answers come from students: such a cell gets a leading ' (shown as text), unless
// it is only numbers ("-45, 30, 20"), which a spreadsheet reads as the numbers they are.
bool spreadsheetWouldEvaluate(const std::string& s) {
  if (s.empty() || std::string_view("=+-@\t\r").find(s.front()) == std::string_view::npos) return false;
  return s.find_first_not_of("0123456789+-.,eE ") != std::string::npos;
}

std::string csvField(const std::string& text) {
  const std::string s = spreadsheetWouldEvaluate(text) ? "'" + text : text;
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string verdictWord(const GradedAnswer& g) { return !g.readable ? "unreadable" : g.verdict.correct ? "correct" : "wrong"; }

std::string detailText(const GradedAnswer& g) {
  const Verdict& v = g.verdict;
  std::string s;
  if (v.diagnosis) s = v.diagnosis->explanation + " (" + v.diagnosis->equation + ")";
  if (!g.readable) s = g.read_error;
  const auto add = [&](const std::string& x) {
    if (!x.empty()) s += (s.empty() ? "" : "; ") + x;
  };
  if (g.readable) add(v.error_text);
  add(v.hint);
  for (const auto& n : v.notes) add(n);
  return s;
}

// One answer object of a report.
void writeAnswer(support::JsonWriter& j, const GradedAnswer& g) {
  j.beginObject().member("exercise", g.row.exercise_id).member("line", g.row.line).member("answer", g.row.answer);
  j.member("verdict", verdictWord(g));
  writeVerdict(j, g.verdict);
  if (!g.readable) j.member("read_error", g.read_error);
  j.endObject();
}

}  // namespace

std::string answerJson(const GradedAnswer& answer) {
  std::string out;
  support::JsonWriter j(out);
  writeAnswer(j, answer);
  return out;
}

std::string reportJson(const ClassReport& r, const ExerciseFile& file) {
  std::string out;
  support::JsonWriter j(out, support::JsonWriter::Layout::Indented);
  j.beginObject().member("title", fileTitle(file)).member("max_points", r.max_points);
  j.key("students").beginArray();
  for (const auto& s : r.students) {
    j.beginObject().member("student", s.student).member("points", s.points).member("max_points", s.max_points);
    j.member("answered", s.answered).member("correct", s.correct);
    j.key("answers").beginArray();
    for (std::size_t i : s.answers) writeAnswer(j, r.answers[i]);
    j.endArray().endObject();
  }
  j.endArray();
  j.key("exercises").beginArray();
  for (const auto& e : r.exercises) {
    j.beginObject().member("id", e.id).member("kind", kindName(e.kind)).member("points", e.points);
    j.member("answered", e.answered).member("correct", e.correct).member("unreadable", e.unreadable);
    j.key("mistakes");
    writeCounts(j, e.mistakes);
    j.endObject();
  }
  j.endArray();
  j.key("common_mistakes");
  writeCounts(j, r.common_mistakes);
  j.key("problems").beginArray();
  for (const auto& p : r.problems) j.beginObject().member("line", p.line).member("message", p.message).endObject();
  j.endArray().endObject();
  return out + "\n";
}

std::string reportCsv(const ClassReport& r, const ExerciseFile&) {
  std::string s = "line,student,exercise,answer,verdict,points,max_points,mistake,detail\n";
  for (const auto& st : r.students)
    for (std::size_t i : st.answers) {
      const GradedAnswer& g = r.answers[i];
      const double max_points = r.exercises[g.result_index].points;
      s += std::to_string(g.row.line) + "," + csvField(g.row.student) + "," + csvField(g.row.exercise_id) + "," + csvField(g.row.answer) +
           "," + verdictWord(g) + "," + num(g.verdict.points, 4) + "," + num(max_points, 4) + "," +
           (g.verdict.diagnosis ? info(g.verdict.diagnosis->mistake).id : "") + "," + csvField(detailText(g)) + "\n";
    }
  for (const auto& p : r.problems) s += std::to_string(p.line) + ",,,,malformed,,,," + csvField(p.message) + "\n";
  return s;
}

std::string reportHtml(const ClassReport& r, const ExerciseFile& file) {
  std::string s = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>Report: " + escapeHtml(fileTitle(file)) +
                  "</title>\n<style>" + kCss + "</style></head><body>\n<h1>Report: " + escapeHtml(fileTitle(file)) + "</h1>\n";
  s += "<p>" + support::counted(r.students.size(), "student") + ", " + support::counted(r.exercises.size(), "exercise") + ", " +
       support::counted(r.answers.size(), "answer") + " graded, " + support::counted(r.problems.size(), "malformed row") + ".</p>\n";
  s += "<h2>The most common mistakes</h2>\n";
  if (r.common_mistakes.empty()) s += "<p>No diagnosed mistakes.</p>\n";
  else {
    s += "<table class=\"data\"><tr><th>Mistake</th><th>Lecture</th><th>Answers</th></tr>\n";
    for (const auto& c : r.common_mistakes)
      s += "<tr><td>" + escapeHtml(info(c.mistake).title) + "</td><td>" + escapeHtml(info(c.mistake).equation) + "</td><td>" + std::to_string(c.count) + "</td></tr>\n";
    s += "</table>\n";
  }
  s += "<h2>Per exercise</h2>\n<table class=\"data\"><tr><th>Exercise</th><th>Kind</th><th>Points</th><th>Answered</th><th>Correct</th><th>Most common mistake</th></tr>\n";
  for (const auto& e : r.exercises) {
    s += "<tr><td>" + escapeHtml(e.id) + "</td><td>" + escapeHtml(kindTitle(e.kind)) + "</td><td>" + num(e.points, 2) + "</td><td>" +
         std::to_string(e.answered) + "</td><td>" + std::to_string(e.correct) +
         (e.answered ? " (" + num(100.0 * e.correct / e.answered, 0) + " %)" : "") + "</td><td>" +
         (e.mistakes.empty() ? "" : escapeHtml(info(e.mistakes.front().mistake).title) + " (" + std::to_string(e.mistakes.front().count) + ")") + "</td></tr>\n";
  }
  s += "</table>\n<h2>Per student</h2>\n<table class=\"data\"><tr><th>Student</th><th>Points</th><th>Correct</th><th>Answered</th></tr>\n";
  for (const auto& st : r.students)
    s += "<tr><td>" + escapeHtml(st.student) + "</td><td>" + num(st.points, 2) + " / " + num(st.max_points, 2) + "</td><td>" +
         std::to_string(st.correct) + "</td><td>" + std::to_string(st.answered) + " of " + std::to_string(r.exercises.size()) + "</td></tr>\n";
  s += "</table>\n";
  if (!r.problems.empty()) {
    s += "<h2>Malformed rows (not graded)</h2>\n<ul>\n";
    for (const auto& p : r.problems) s += "<li>line " + std::to_string(p.line) + ": " + escapeHtml(p.message) + "</li>\n";
    s += "</ul>\n";
  }
  s += "<h2>Answers</h2>\n";
  for (const auto& st : r.students) {
    s += "<h3>" + escapeHtml(st.student) + "</h3>\n<table class=\"data\"><tr><th>Exercise</th><th>Answer</th><th>Verdict</th><th>Details</th></tr>\n";
    for (std::size_t i : st.answers) {
      const GradedAnswer& g = r.answers[i];
      s += "<tr><td>" + escapeHtml(g.row.exercise_id) + "</td><td><code>" + escapeHtml(g.row.answer) + "</code></td><td class=\"" +
           (g.verdict.correct ? "ok" : "bad") + "\">" + verdictWord(g) +
           (g.verdict.diagnosis ? ": " + escapeHtml(info(g.verdict.diagnosis->mistake).title) : "") + "</td><td>" + htmlFormula(detailText(g)) + "</td></tr>\n";
    }
    s += "</table>\n";
  }
  return s + "</body></html>\n";
}

}  // namespace rotlab::exercise
