// The TeX math subset of lesson.hpp, typeset as rich-text HTML that QTextDocument shows:
// Unicode for Greek letters and symbols, <sub>/<sup> for scripts, an overlined radicand for
// \sqrt, and - in display math - small tables for fractions and matrices (inline they become
// a/b and (a b; c d), since QTextDocument has no inline tables). Anything not in the subset is
// an error, so no TeX source ever reaches the screen.
// The formula is parsed by tex_parse.cpp into the tree of tex_tree.hpp; this file typesets it.
#include "tex_tree.hpp"

#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace rotlab::lesson::detail {

namespace tex {
namespace {

struct Style {
  bool italic = true;  // letters in italic (math), off in \mathbf, \mathrm
  bool bold = false;
};

bool isBlockish(const Node& n) {
  if (n.kind == NodeKind::Frac || n.kind == NodeKind::Matrix) return true;
  if (n.kind == NodeKind::Script) return isBlockish(n.children[0]);
  if (n.kind == NodeKind::Seq) {
    return std::any_of(n.children.begin(), n.children.end(), [](const Node& c) { return isBlockish(c); });
  }
  return false;
}

std::string renderInline(const Node& n, const Style& style);

/// A sequence with binary operators spaced: an operator after an operand gets spaces around
/// it, a leading (unary) one does not (−sin φ, a − b). `after_operand`: what stands before the
/// sequence (a table cell, in display math) is an operand. Spaces at the edges are
/// non-breaking, since HTML drops ordinary ones at the start and end of a table cell. Inside
/// brackets no space breaks (no-break and narrow no-break spaces): a line never wraps inside
/// cos(h + r), atan2(y, x) or (1, 1, 0).
std::string renderSeqInline(const std::vector<Node>& children, const Style& style, bool after_operand = false) {
  std::string out;
  int open_brackets = 0;  // opened before children[i] and not yet closed
  const auto space = [&] { return open_brackets > 0 ? "&#160;" : " "; };
  const auto thin_space = [&] { return open_brackets > 0 ? "&#8239;" : "&#8201;"; };
  for (std::size_t i = 0; i < children.size(); ++i) {
    const Node& c = children[i];
    if (c.kind == NodeKind::Atom && c.atom == AtomKind::Operator) {
      if (after_operand) out += i == 0 ? "&#160;" : space();
      out += c.html;
      if (after_operand) out += i + 1 == children.size() ? "&#160;" : space();
      after_operand = false;
      continue;
    }
    if (c.kind == NodeKind::Atom && c.atom == AtomKind::Function) {
      // cos φ, det A, but atan2(y, x) and det = 1 without the gap.
      const bool next_is_bracket = i + 1 < children.size() && children[i + 1].kind == NodeKind::Atom &&
                                   (children[i + 1].html == "(" || children[i + 1].atom == AtomKind::Operator ||
                                    children[i + 1].atom == AtomKind::Punct);
      if (after_operand) out += thin_space();  // p sin h: a gap before the name too
      out += next_is_bracket ? c.html : c.html + thin_space();
      after_operand = true;
      continue;
    }
    if (open_brackets > 0 && c.kind == NodeKind::Atom && c.atom == AtomKind::Punct && c.html == ",&#8201;") {
      out += ",&#8239;";
    } else {
      out += renderInline(c, style);
    }
    if (c.kind == NodeKind::Atom && (c.html == "(" || c.html == "[")) ++open_brackets;
    if (c.kind == NodeKind::Atom && (c.html == ")" || c.html == "]") && open_brackets > 0) --open_brackets;
    const bool opening = c.kind == NodeKind::Atom && (c.html == "(" || c.html == "[" || c.html == "{" ||
                                                      c.html == "⟨" || c.atom == AtomKind::Punct);
    after_operand = !opening;
  }
  return out;
}

bool needsParentheses(const Node& n) {
  if (n.kind != NodeKind::Seq) return false;
  if (n.children.size() == 1) return needsParentheses(n.children[0]);
  return n.children.size() > 1;
}

bool isDegreeSign(const Node& n) {
  if (n.kind == NodeKind::Atom) return n.html == "∘" || n.atom == AtomKind::Degree;
  if (n.kind == NodeKind::Seq && n.children.size() == 1) return isDegreeSign(n.children[0]);
  return false;
}

struct Delimiters {
  const char* left_one;   // a one-row matrix
  const char* right_one;
  std::array<const char*, 4> left;   // top, middle (extension), bottom, centre (cases)
  std::array<const char*, 4> right;
};

Delimiters delimiters(const std::string& env) {
  if (env == "pmatrix") return {"(", ")", {"⎛", "⎜", "⎝", "⎜"}, {"⎞", "⎟", "⎠", "⎟"}};
  if (env == "bmatrix") return {"[", "]", {"⎡", "⎢", "⎣", "⎢"}, {"⎤", "⎥", "⎦", "⎥"}};
  if (env == "vmatrix") return {"|", "|", {"⎪", "⎪", "⎪", "⎪"}, {"⎪", "⎪", "⎪", "⎪"}};
  if (env == "Vmatrix") return {"‖", "‖", {"‖", "‖", "‖", "‖"}, {"‖", "‖", "‖", "‖"}};
  if (env == "Bmatrix") return {"{", "}", {"⎧", "⎪", "⎩", "⎨"}, {"⎫", "⎪", "⎭", "⎬"}};
  if (env == "cases") return {"{", "", {"⎧", "⎪", "⎩", "⎨"}, {"", "", "", ""}};
  return {"", "", {"", "", "", ""}, {"", "", "", ""}};  // matrix
}

std::string renderInline(const Node& n, const Style& style) {
  switch (n.kind) {
    case NodeKind::Seq: return renderSeqInline(n.children, style);
    case NodeKind::Atom: {
      if (n.atom == AtomKind::Letter && style.italic) return "<i>" + n.html + "</i>";
      if (n.atom == AtomKind::Function) return n.html + "&#8201;";
      return n.html;
    }
    case NodeKind::Script: {
      std::string out = renderInline(n.children[0], style);
      if (n.has_sub) out += "<sub>" + renderInline(n.children[1], style) + "</sub>";
      if (n.has_sup) {
        if (isDegreeSign(n.children[2])) out += "°";
        else out += "<sup>" + renderInline(n.children[2], style) + "</sup>";
      }
      return out;
    }
    case NodeKind::Frac: {
      const auto part = [&](const Node& p) {
        const std::string html = renderInline(p, style);
        return needsParentheses(p) ? "(" + html + ")" : html;
      };
      return part(n.children[0]) + "/" + part(n.children[1]);
    }
    case NodeKind::Sqrt: {
      std::string out;
      if (n.env == "index") out += "<sup>" + renderInline(n.children[1], style) + "</sup>";
      return out + "√<span style=\"text-decoration: overline;\">" + renderInline(n.children[0], style) + "</span>";
    }
    case NodeKind::Accent: {
      if (n.html.empty())
        return "<span style=\"text-decoration: overline;\">" + renderInline(n.children[0], style) + "</span>";
      return renderInline(n.children[0], style) + n.html;
    }
    case NodeKind::Style: {
      Style inner = style;
      inner.italic = !n.upright;
      inner.bold = style.bold || n.bold;
      const std::string html = renderInline(n.children[0], inner);
      return n.bold ? "<b>" + html + "</b>" : html;
    }
    case NodeKind::Matrix: {
      // Inline: (a  b; c  d), rows separated by semicolons.
      const Delimiters d = delimiters(n.env);
      std::string out = d.left_one;
      for (std::size_t r = 0; r < n.children.size(); ++r) {
        if (r > 0) out += "; ";
        const auto& cells = n.children[r].children;
        for (std::size_t c = 0; c < cells.size(); ++c) {
          if (c > 0) out += n.env == "cases" ? ",&#8195;" : "&#8194;&#8194;";
          out += renderInline(cells[c], style);
        }
      }
      return out + d.right_one;
    }
  }
  return {};
}

std::string renderBlock(const Node& n, const Style& style);

/// A cell's content: a row table when it holds a fraction or matrix, else inline HTML.
std::string renderCell(const Node& n, const Style& style) {
  return isBlockish(n) ? renderBlock(n, style) : renderInline(n, style);
}

constexpr const char* kRowTable = "<table cellspacing=\"0\" cellpadding=\"0\"><tr>";

/// Display layout: a one-row table whose cells are the inline runs, fractions and matrices.
std::string renderBlock(const Node& n, const Style& style) {
  if (n.kind == NodeKind::Frac) {
    return std::string("<table cellspacing=\"0\" cellpadding=\"1\">") +
           "<tr><td align=\"center\" style=\"border-bottom: 1px solid; border-bottom-style: solid; white-space: nowrap;\">&#8201;" +
           renderCell(n.children[0], style) + "&#8201;</td></tr><tr><td align=\"center\" style=\"white-space: nowrap;\">&#8201;" +
           renderCell(n.children[1], style) + "&#8201;</td></tr></table>";
  }
  if (n.kind == NodeKind::Matrix) {
    // Brackets of pmatrix/bmatrix/vmatrix are cell borders (a narrow column with a vertical
    // rule, and ticks at the top and bottom for brackets): they join across rows whatever the
    // font and line spacing. Braces (cases, Bmatrix) are stacked glyph pieces.
    const bool ruled = n.env == "pmatrix" || n.env == "bmatrix" || n.env == "vmatrix" || n.env == "Vmatrix";
    const bool ticks = n.env == "pmatrix" || n.env == "bmatrix";
    const char* rule = n.env == "Vmatrix" ? "3px double" : "2px solid";
    const Delimiters d = delimiters(n.env);
    const std::size_t rows = n.children.size();
    const auto bracketCell = [&](bool left, std::size_t r) {
      const std::string side = left ? "left" : "right";
      std::string style = "border-" + side + ": " + rule + "; border-" + side + "-style: " +
                          (n.env == "Vmatrix" ? "double" : "solid") + ";";
      if (ticks && r == 0) style += " border-top: 2px solid; border-top-style: solid;";
      if (ticks && r + 1 == rows) style += " border-bottom: 2px solid; border-bottom-style: solid;";
      return "<td width=\"6\" style=\"" + style + "\">&#8202;</td>";
    };
    std::string out = "<table cellspacing=\"0\" cellpadding=\"0\">";
    for (std::size_t r = 0; r < rows; ++r) {
      out += "<tr>";
      if (ruled) {
        out += bracketCell(true, r);
      } else {
        std::size_t piece = r == 0 ? 0 : (r + 1 == rows ? 2 : 1);
        if (rows > 2 && rows % 2 == 1 && r == rows / 2) piece = 3;
        const char* left = rows == 1 ? d.left_one : d.left[piece];
        if (*left != '\0') out += std::string("<td valign=\"middle\">") + left + "</td>";
      }
      const auto& cells = n.children[r].children;
      for (std::size_t c = 0; c < cells.size(); ++c) {
        out += n.env == "cases" ? "<td align=\"left\" valign=\"middle\" style=\"white-space: nowrap;\">&#160;"
                                : "<td align=\"center\" valign=\"middle\" style=\"white-space: nowrap;\">&#160;&#160;";
        out += renderCell(cells[c], style);
        out += n.env == "cases" ? "&#160;&#160;&#160;&#160;</td>" : "&#160;&#160;</td>";
      }
      if (ruled) {
        out += bracketCell(false, r);
      } else {
        std::size_t piece = r == 0 ? 0 : (r + 1 == rows ? 2 : 1);
        if (rows > 2 && rows % 2 == 1 && r == rows / 2) piece = 3;
        const char* right = rows == 1 ? d.right_one : d.right[piece];
        if (*right != '\0') out += std::string("<td valign=\"middle\">") + right + "</td>";
      }
      out += "</tr>";
    }
    return out + "</table>";
  }
  if (n.kind == NodeKind::Script && isBlockish(n.children[0])) {
    std::string out = kRowTable;
    out += "<td valign=\"middle\">" + renderBlock(n.children[0], style) + "</td><td valign=\"middle\">";
    if (n.has_sub) out += "<sub>" + renderInline(n.children[1], style) + "</sub>";
    if (n.has_sup) out += "<sup>" + renderInline(n.children[2], style) + "</sup>";
    return out + "</td></tr></table>";
  }
  if (n.kind == NodeKind::Seq && n.children.size() == 1) return renderBlock(n.children[0], style);
  if (n.kind == NodeKind::Seq && isBlockish(n)) {
    std::string out = kRowTable;
    std::vector<Node> run;
    bool after_block = false;
    const auto flush = [&] {
      if (run.empty()) return;
      std::string html = renderSeqInline(run, style, after_block);
      out += "<td valign=\"middle\" style=\"white-space: nowrap;\">" + html + "</td>";
      run.clear();
    };
    for (const Node& c : n.children) {
      if (isBlockish(c)) {
        flush();
        out += "<td valign=\"middle\">" + renderBlock(c, style) + "</td>";
        after_block = true;
        continue;
      }
      run.push_back(c);
    }
    flush();
    return out + "</tr></table>";
  }
  return renderInline(n, style);
}

}  // namespace
}  // namespace tex

std::string texToHtml(std::string_view formula, bool display) {
  if (formula.size() > 200000) throw InputError("math: a formula of more than 200000 characters");
  const tex::Node tree = tex::parse(formula);
  const tex::Style style;
  if (!display) return tex::renderInline(tree, style);
  if (tex::isBlockish(tree)) {
    std::string html = tex::renderBlock(tree, style);
    // The outer table centred on its own line.
    // Margins keep two displayed matrices in a row from reading as one bracket.
    return "<table align=\"center\" cellspacing=\"0\" cellpadding=\"0\" style=\"margin-top: 8px; margin-bottom: 8px;\">"
           "<tr><td>" + html + "</td></tr></table>";
  }
  return "<p align=\"center\">" + tex::renderInline(tree, style) + "</p>";
}

}  // namespace rotlab::lesson::detail
