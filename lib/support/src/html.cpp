#include <rotlab/support/html.hpp>

namespace rotlab::support {

std::string escapeHtml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

namespace {

std::string attribute(const char* name, const std::string& value) {
  return value.empty() ? std::string() : std::string(" ") + name + "=\"" + escapeHtml(value) + "\"";
}

std::string tableTag(const std::string& css_class, const std::string& css, int cell_padding_px) {
  std::string tag = "<table" + attribute("class", css_class);
  if (cell_padding_px >= 0) tag += " cellspacing=\"0\" cellpadding=\"" + std::to_string(cell_padding_px) + "\"";
  return tag + attribute("style", css) + ">";
}

// The bracket piece of row r of n: top, middle or bottom ("[" / "]" alone for one row).
const char* bracketPiece(std::size_t r, std::size_t n, bool left) {
  if (n == 1) return left ? "[" : "]";
  if (r == 0) return left ? "\u23A1" : "\u23A4";          // ⎡ ⎤
  if (r + 1 == n) return left ? "\u23A3" : "\u23A6";      // ⎣ ⎦
  return left ? "\u23A2" : "\u23A5";                      // ⎢ ⎥
}

}  // namespace

std::string matrixTableHtml(const std::vector<std::vector<std::string>>& rows, const MatrixTableStyle& style) {
  const std::string cell_open =
      std::string("<td") + (style.align_right ? " align=\"right\"" : "") + attribute("style", style.cell_css) + ">";
  const std::string bracket_open = "<td" + attribute("style", style.bracket_css) + ">";
  std::string table = tableTag(style.table_class, style.table_css, style.cell_padding_px);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    table += "<tr>";
    if (style.brackets == MatrixBrackets::Glyphs) table += bracket_open + bracketPiece(r, rows.size(), true) + "</td>";
    for (const std::string& entry : rows[r]) table += cell_open + escapeHtml(entry) + "</td>";
    if (style.brackets == MatrixBrackets::Glyphs) table += bracket_open + bracketPiece(r, rows.size(), false) + "</td>";
    table += "</tr>";
  }
  table += "</table>";
  if (style.brackets != MatrixBrackets::Rules) return table;
  std::string out = "<table cellspacing=\"0\" cellpadding=\"0\"><tr>";
  if (!style.label_html.empty())
    out += "<td style=\"vertical-align:middle; padding-right:14px\">" + style.label_html + "</td>";
  return out + "<td" + attribute("style", style.rule_css) + ">" + table + "</td></tr></table>";
}

}  // namespace rotlab::support
