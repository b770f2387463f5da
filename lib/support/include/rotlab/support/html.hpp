#pragma once
// HTML for sheets, reports and Qt rich text: escaping, and the one renderer of a matrix (or any
// grid of short texts) as a table. The callers differ only in the style options below.

#include <string>
#include <string_view>
#include <vector>

namespace rotlab::support {

/// Text made safe inside HTML (and Qt rich text): & < > " as entities, everything else kept.
std::string escapeHtml(std::string_view text);

/// How the matrix is bracketed.
enum class MatrixBrackets {
  None,    // the entries only (a style sheet may draw the brackets, e.g. table.matrix borders)
  Glyphs,  // a column of bracket pieces each side: ⎡ ⎢ ⎣ and ⎤ ⎥ ⎦ ("[" and "]" for one row)
  Rules,   // the table inside a cell with a vertical rule each side, which reads as tall [ ]
};

struct MatrixTableStyle {
  std::string table_class;   // class="..." of the entry table (e.g. "matrix"); empty: none
  std::string table_css;     // style="..." of the entry table (e.g. "font-family:monospace")
  std::string cell_css;      // style="..." of every entry cell (e.g. "padding:0px 8px")
  int cell_padding_px = -1;  // >= 0: cellspacing="0" cellpadding="N" (Qt rich text has no CSS for it)
  bool align_right = false;  // align="right" on entry cells, so numbers line up at the last digit
  MatrixBrackets brackets = MatrixBrackets::None;
  std::string bracket_css;   // Glyphs: style="..." of the bracket cells
  std::string rule_css = "border-left:3px solid; border-right:3px solid; padding:2px 4px";  // Rules: the bracketing cell
  std::string label_html;    // Rules: markup before the bracketed matrix, e.g. "<b>M</b> ="; empty: none
};

/// The rows as a <table>, one <tr> per row and one <td> per entry; entries are plain text
/// (escaped here). Rows may have different lengths.
std::string matrixTableHtml(const std::vector<std::vector<std::string>>& rows, const MatrixTableStyle& style = {});

}  // namespace rotlab::support
