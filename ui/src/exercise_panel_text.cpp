#include "exercise_panel_text.hpp"
#include "monospace.hpp"

#include <rotlab/error.hpp>
#include <rotlab/lesson/lesson.hpp>
#include <rotlab/support/html.hpp>

#include <QStringList>

#include <cctype>
#include <regex>
#include <vector>

namespace rotlab::ui {

namespace {

constexpr const char* kNoBreakSpace = "\xC2\xA0";

bool isAsciiLetter(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }

/// Whether the bracket group text[open..close] belongs to a formula: it follows a name or symbol
/// directly ("cos(", "R_y(", "√("), or holds no word of two or more letters ("(1, 1, 0)",
/// "(h + r)"); "(no bank)" is prose.
bool isFormulaGroup(const std::string& text, std::size_t open, std::size_t close) {
  if (open > 0 && text[open - 1] != ' ' && text[open - 1] != '\n' && text[open - 1] != '(') return true;
  for (std::size_t i = open + 1; i + 1 < close; ++i)
    if (isAsciiLetter(text[i]) && isAsciiLetter(text[i + 1])) return false;
  return true;
}

/// The spaces inside formula brackets made non-breaking.
std::string protectBrackets(const std::string& text) {
  std::vector<bool> keep_together(text.size(), false);
  std::vector<std::size_t> open;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '(') open.push_back(i);
    if (text[i] == ')' && !open.empty()) {
      const std::size_t from = open.back();
      open.pop_back();
      if (isFormulaGroup(text, from, i))
        for (std::size_t k = from; k < i; ++k) keep_together[k] = true;
    }
  }
  std::string out;
  out.reserve(text.size() + 16);
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == ' ' && keep_together[i]) out += kNoBreakSpace;
    else out += text[i];
  }
  return out;
}

/// The lesson's rendering of one formula token; its plain text if the renderer refuses it.
QString typesetToken(const std::string& tex, const std::string& plain) {
  try {
    return QString::fromStdString(lesson::mathToHtml(tex));
  } catch (const InputError&) {
    return plainTextHtml(plain);
  }
}

bool isMatrixRow(const std::string& line, const char* bracket) { return line.find(bracket) != std::string::npos; }

constexpr const char* kTop = "\xE2\x8E\xA1";     // ⎡
constexpr const char* kMiddle = "\xE2\x8E\xA2";  // ⎢
constexpr const char* kBottom = "\xE2\x8E\xA3";  // ⎣

/// The three rows of a matrix beside its name ("R_z(α) = " on the middle row) as a table.
QString matrixTable(const std::string& top, const std::string& middle, const std::string& bottom) {
  const auto bracketed = [](const std::string& row) {
    const std::size_t at = std::min({row.find(kTop), row.find(kMiddle), row.find(kBottom)});
    return row.substr(at);
  };
  const std::size_t name_end = middle.find(kMiddle);
  const std::string name = middle.substr(0, name_end);
  QString rows;
  const std::string lines[3] = {bracketed(top), bracketed(middle), bracketed(bottom)};
  for (int r = 0; r < 3; ++r) {
    rows += QStringLiteral("<tr>");
    if (r == 0)
      rows += QStringLiteral("<td rowspan=\"3\" valign=\"middle\" style=\"white-space:nowrap\">%1</td>").arg(typesetExerciseText(name));
    rows += QStringLiteral("<td style=\"%1;white-space:pre\">%2</td></tr>").arg(QLatin1String(kMonospaceCss), plainTextHtml(lines[r]));
  }
  return QStringLiteral("<table cellspacing=\"0\" cellpadding=\"0\" style=\"margin-left:16px\">%1</table>").arg(rows);
}

}  // namespace

QString plainTextHtml(const std::string& plain) {
  return QString::fromStdString(plain).toHtmlEscaped().replace(QLatin1Char('\n'), QStringLiteral("<br>"));
}

QString typesetExerciseText(const std::string& plain) {
  // A subscripted one-letter name (R_z, q_A, d_x) or a matrix entry R11..R33.
  static const std::regex token(R"(\b([A-Za-z])_([A-Za-z0-9]+)\b|\bR([1-3][1-3])\b)");
  const std::string text = protectBrackets(plain);
  QString out;
  auto from = text.cbegin();
  for (std::sregex_iterator it(text.begin(), text.end(), token), end; it != end; ++it) {
    const std::smatch& m = *it;
    out += plainTextHtml(std::string(from, m[0].first));
    const std::string tex = m[1].matched ? m[1].str() + "_{" + m[2].str() + "}" : "R_{" + m[3].str() + "}";
    out += typesetToken(tex, m[0].str());
    from = m[0].second;
  }
  out += plainTextHtml(std::string(from, text.cend()));
  return out;
}

QString solutionHtml(const exercise::Solution& s) {
  QString out = QStringLiteral("<p><b>%1</b><br>%2</p>").arg(plainTextHtml(s.title), typesetExerciseText(s.question));
  for (const auto& step : s.steps) {
    out += QStringLiteral("<p><b>%1</b></p>").arg(typesetExerciseText(step.heading));
    QStringList lines;
    const auto& l = step.lines;
    for (std::size_t i = 0; i < l.size(); ++i) {
      if (i + 2 < l.size() && isMatrixRow(l[i], kTop) && isMatrixRow(l[i + 1], kMiddle) && isMatrixRow(l[i + 2], kBottom)) {
        if (!lines.isEmpty()) out += QStringLiteral("<p style=\"margin-left:16px\">%1</p>").arg(lines.join(QStringLiteral("<br>")));
        lines.clear();
        out += matrixTable(l[i], l[i + 1], l[i + 2]);
        i += 2;
        continue;
      }
      lines << typesetExerciseText(l[i]);
    }
    if (!lines.isEmpty()) out += QStringLiteral("<p style=\"margin-left:16px\">%1</p>").arg(lines.join(QStringLiteral("<br>")));
  }
  out += QStringLiteral("<p><b>Answer:</b> %1</p>").arg(typesetExerciseText(s.answer));
  return out;
}

QString statementHtml(const exercise::Statement& statement) {
  QString out = QStringLiteral("<p><b>%1</b></p><p>%2</p>")
                    .arg(plainTextHtml(statement.title), typesetExerciseText(statement.text));
  if (!statement.matrix.empty()) {
    // The matrix between brackets drawn with ⎡ ⎢ ⎣ (kinds 3 and 11).
    support::MatrixTableStyle style;
    style.table_css = "margin-left:16px";
    style.cell_css = std::string(kMonospaceCss) + ";padding:0px 6px";
    style.cell_padding_px = 1;
    style.align_right = true;
    style.brackets = support::MatrixBrackets::Glyphs;
    style.bracket_css = kMonospaceCss;
    out += QString::fromStdString(support::matrixTableHtml(statement.matrix, style));
  }
  return out;
}

}  // namespace rotlab::ui
