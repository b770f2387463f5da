// The Markdown subset of lesson.hpp as rich-text HTML for QTextDocument: paragraphs, ###
// headings, bullet and numbered lists, | tables |, **bold**, *italic*, `code`, $math$ and
// $$display math$$. Everything is escaped; a TeX command outside math is an error (it would
// otherwise reach the screen as source). One pass over the text, no recursion: any input costs
// time linear in its length.
#include "markup.hpp"

#include <rotlab/types.hpp>

#include <algorithm>
#include <string>
#include <vector>

namespace rotlab::lesson::detail {
namespace {

bool isAsciiPunct(char c) {
  return (c >= 0x21 && c <= 0x2F) || (c >= 0x3A && c <= 0x40) || (c >= 0x5B && c <= 0x60) || (c >= 0x7B && c <= 0x7E);
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
  return s;
}

/// Inline text (possibly several lines joined by '\n') starting at `first_line`.
class InlineRenderer {
 public:
  InlineRenderer(std::string_view text, int first_line) : s_(text), first_line_(first_line) {}

  std::string render() {
    std::string literal;  // plain text waiting to be escaped
    const auto flushText = [&] {
      if (!literal.empty()) tokens_.push_back({Kind::Html, escapeHtml(literal), 0, false, false});
      literal.clear();
    };
    std::size_t i = 0;
    while (i < s_.size()) {
      const char c = s_[i];
      if (c == '\\') {
        const char next = i + 1 < s_.size() ? s_[i + 1] : '\0';
        if (isLetter(next)) {
          std::size_t end = i + 1;
          while (end < s_.size() && isLetter(s_[end])) ++end;
          fail(i, "the TeX command \\" + std::string(s_.substr(i + 1, std::min<std::size_t>(end - i - 1, 24))) +
                      " outside math: write formulas between $...$ (or \\\\ for a backslash)");
        }
        if (isAsciiPunct(next)) {  // \* \$ \| \` \\ ... : the character itself
          literal += next;
          i += 2;
          continue;
        }
        literal += '\\';
        ++i;
        continue;
      }
      if (c == '`') {
        const std::size_t close = s_.find('`', i + 1);
        if (close == std::string_view::npos) {
          literal += '`';
          ++i;
          continue;
        }
        flushText();
        std::string code(s_.substr(i + 1, close - i - 1));
        std::replace(code.begin(), code.end(), '\n', ' ');
        tokens_.push_back({Kind::Html, "<code>" + escapeHtml(code) + "</code>", 0, false, false});
        i = close + 1;
        continue;
      }
      if (c == '$') {
        flushText();
        i = math(i);
        continue;
      }
      if (c == '*') {
        flushText();
        std::size_t run = 0;
        while (i + run < s_.size() && s_[i + run] == '*') ++run;
        const bool can_open = i + run < s_.size() && !isSpace(s_[i + run]);
        const bool can_close = i > 0 && !isSpace(s_[i - 1]);
        if (run > 3) {
          literal.append(run, '*');
        } else if (run == 3) {
          // Close the innermost first (**a *b*** ends <i> then <b>); open bold then italic.
          const bool italic_first = can_close && !stack_.empty() && tokens_[stack_.back()].length == 1;
          delimiter(italic_first ? 1 : 2, can_open, can_close);
          delimiter(italic_first ? 2 : 1, can_open, can_close);
        } else {
          delimiter(static_cast<int>(run), can_open, can_close);
        }
        i += run;
        continue;
      }
      literal += c == '\n' ? ' ' : c;
      ++i;
    }
    flushText();
    std::string out;
    for (const Token& t : tokens_) {
      if (t.kind == Kind::Html) {
        out += t.html;
      } else if (!t.paired) {
        out.append(static_cast<std::size_t>(t.length), '*');
      } else {
        const char* tag = t.length == 2 ? "b>" : "i>";
        out += t.opens ? "<" : "</";
        out += tag;
      }
    }
    return out;
  }

 private:
  enum class Kind { Html, Delimiter };
  struct Token {
    Kind kind;
    std::string html;
    int length;   // delimiter: 1 (*) or 2 (**)
    bool paired;  // delimiter: matched with a partner
    bool opens;   // delimiter: the opening one of its pair
  };

  [[noreturn]] void fail(std::size_t pos, const std::string& message) const {
    const int line = first_line_ + static_cast<int>(std::count(s_.begin(), s_.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
    throw MarkupError(line, message);
  }

  /// Pairs emphasis delimiters with a stack: a closer takes the nearest opener of its length,
  /// and openers left above it stay literal stars, so tags are always properly nested.
  void delimiter(int length, bool can_open, bool can_close) {
    const int& open_count = length == 1 ? open_italic_ : open_bold_;
    if (can_close && open_count > 0) {
      while (tokens_[stack_.back()].length != length) pop();
      tokens_[stack_.back()].paired = true;
      pop();
      tokens_.push_back({Kind::Delimiter, "", length, true, false});
      return;
    }
    tokens_.push_back({Kind::Delimiter, "", length, false, true});
    if (can_open) {
      stack_.push_back(tokens_.size() - 1);
      (length == 1 ? open_italic_ : open_bold_) += 1;
    }
  }
  void pop() {
    (tokens_[stack_.back()].length == 1 ? open_italic_ : open_bold_) -= 1;
    stack_.pop_back();
  }

  /// $...$ or $$...$$ at `pos`; returns the position after it.
  std::size_t math(std::size_t pos) {
    const bool display = pos + 1 < s_.size() && s_[pos + 1] == '$';
    const std::size_t start = pos + (display ? 2 : 1);
    std::size_t close = start;
    while (true) {
      close = s_.find('$', close);
      if (close == std::string_view::npos)
        fail(pos, std::string("a formula opened by ") + (display ? "$$" : "$") + " is not closed (write \\$ for a dollar sign)");
      // A \$ inside math is a dollar sign only if its backslash is not itself escaped.
      std::size_t backslashes = 0;
      while (close - backslashes > start && s_[close - backslashes - 1] == '\\') ++backslashes;
      if (backslashes % 2 == 1) {
        ++close;
        continue;
      }
      if (display && (close + 1 >= s_.size() || s_[close + 1] != '$')) {
        ++close;
        continue;
      }
      break;
    }
    const std::string_view tex = s_.substr(start, close - start);
    if (trim(tex).empty()) fail(pos, "an empty formula ($$ or $ $)");
    try {
      tokens_.push_back({Kind::Html, texToHtml(tex, false), 0, false, false});
    } catch (const InputError& e) {
      fail(pos, e.what());
    }
    return close + (display ? 2 : 1);
  }

  std::string_view s_;
  int first_line_;
  std::vector<Token> tokens_;
  std::vector<std::size_t> stack_;  // indices of open delimiters
  int open_italic_ = 0;
  int open_bold_ = 0;
};

std::string inlineHtml(std::string_view text, int first_line) { return InlineRenderer(text, first_line).render(); }

// ---- blocks -----------------------------------------------------------------------------------

struct Line {
  std::string_view text;
  int number;
};

int headingLevel(std::string_view t) {
  std::size_t n = 0;
  while (n < t.size() && t[n] == '#') ++n;
  if (n == 0 || n > 6 || n >= t.size() || t[n] != ' ') return 0;
  return static_cast<int>(n);
}

/// The text after a list marker ("- ", "* ", "+ ", "1. ", "1) "), or npos when not an item.
std::size_t itemStart(std::string_view t, bool& numbered) {
  if (t.size() >= 2 && (t[0] == '-' || t[0] == '*' || t[0] == '+') && t[1] == ' ') {
    // "** bold" at the start of a paragraph is not an item, "* item" is.
    numbered = false;
    return 2;
  }
  std::size_t n = 0;
  while (n < t.size() && n < 9 && isDigit(t[n])) ++n;
  if (n > 0 && n + 1 < t.size() && (t[n] == '.' || t[n] == ')') && t[n + 1] == ' ') {
    numbered = true;
    return n + 2;
  }
  return std::string_view::npos;
}

constexpr std::size_t kMaxTableColumns = 64;

bool isTableRow(std::string_view t) { return !t.empty() && t[0] == '|'; }
bool isDisplayStart(std::string_view t) { return t.size() >= 2 && t[0] == '$' && t[1] == '$'; }
bool isQuote(std::string_view t) { return !t.empty() && t[0] == '>'; }

bool startsBlock(std::string_view t) {
  bool numbered = false;
  return headingLevel(t) > 0 || itemStart(t, numbered) != std::string_view::npos || isTableRow(t) ||
         isDisplayStart(t) || isQuote(t);
}

/// Splits a table row into cells at `|` outside `code`, $math$ and \| escapes.
std::vector<std::string_view> splitRow(std::string_view row) {
  std::vector<std::string_view> cells;
  bool code = false, math = false;
  std::size_t start = 1;  // after the leading '|'
  for (std::size_t i = 1; i < row.size(); ++i) {
    const char c = row[i];
    if (c == '\\') {
      ++i;
      continue;
    }
    if (c == '`' && !math) code = !code;
    if (c == '$' && !code) math = !math;
    if (c == '|' && !code && !math) {
      cells.push_back(trim(row.substr(start, i - start)));
      start = i + 1;
    }
  }
  const std::string_view rest = trim(row.substr(std::min(start, row.size())));
  if (!rest.empty()) cells.push_back(rest);  // a row need not end with '|'
  return cells;
}

bool isSeparatorRow(const std::vector<std::string_view>& cells) {
  if (cells.empty()) return false;
  for (std::string_view cell : cells) {
    if (cell.empty()) return false;
    for (char c : cell)
      if (c != '-' && c != ':' && c != ' ') return false;
    if (cell.find('-') == std::string_view::npos) return false;
  }
  return true;
}

class BlockRenderer {
 public:
  explicit BlockRenderer(std::string_view text) {
    int number = 1;
    std::size_t start = 0;
    while (start <= text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string_view::npos) end = text.size();
      std::string_view line = text.substr(start, end - start);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      lines_.push_back({line, number++});
      if (end == text.size()) break;
      start = end + 1;
    }
  }

  std::string render() {
    std::size_t i = 0;
    while (i < lines_.size()) {
      const std::string_view t = trim(lines_[i].text);
      if (t.empty()) {
        ++i;
        continue;
      }
      bool numbered = false;
      if (isDisplayStart(t)) {
        i = display(i);
      } else if (const int level = headingLevel(t); level > 0) {
        out_ += "<h3>" + inlineHtml(trim(t.substr(static_cast<std::size_t>(level))), lines_[i].number) + "</h3>\n";
        ++i;
      } else if (itemStart(t, numbered) != std::string_view::npos) {
        i = list(i);
      } else if (isTableRow(t)) {
        i = table(i);
      } else if (isQuote(t)) {
        i = quote(i);
      } else {
        i = paragraph(i);
      }
    }
    return out_;
  }

 private:
  /// Lines i.. joined with '\n' until a blank line or the start of another block.
  std::string joinContinuation(std::size_t& i, std::string first) {
    std::string text = std::move(first);
    while (i < lines_.size()) {
      const std::string_view t = trim(lines_[i].text);
      if (t.empty() || startsBlock(t)) break;
      text += '\n';
      text += t;
      ++i;
    }
    return text;
  }

  std::size_t paragraph(std::size_t i) {
    const int first = lines_[i].number;
    std::string text(trim(lines_[i].text));
    ++i;
    text = joinContinuation(i, std::move(text));
    out_ += "<p>" + inlineHtml(text, first) + "</p>\n";
    return i;
  }

  /// > quoted lines, as one paragraph.
  std::size_t quote(std::size_t i) {
    const int first = lines_[i].number;
    std::string text;
    while (i < lines_.size() && isQuote(trim(lines_[i].text))) {
      if (!text.empty()) text += '\n';
      text += trim(trim(lines_[i].text).substr(1));
      ++i;
    }
    out_ += "<blockquote>" + inlineHtml(text, first) + "</blockquote>\n";
    return i;
  }

  std::size_t list(std::size_t i) {
    bool numbered = false;
    itemStart(trim(lines_[i].text), numbered);
    out_ += numbered ? "<ol>\n" : "<ul>\n";
    while (i < lines_.size()) {
      const std::string_view t = trim(lines_[i].text);
      bool this_numbered = false;
      const std::size_t start = t.empty() ? std::string_view::npos : itemStart(t, this_numbered);
      if (start == std::string_view::npos || this_numbered != numbered) break;
      const int first = lines_[i].number;
      ++i;
      const std::string text = joinContinuation(i, std::string(trim(t.substr(start))));
      out_ += "<li>" + inlineHtml(text, first) + "</li>\n";
    }
    out_ += numbered ? "</ol>\n" : "</ul>\n";
    return i;
  }

  std::size_t table(std::size_t i) {
    struct Row {
      std::vector<std::string_view> cells;
      int number;
    };
    std::vector<Row> rows;
    while (i < lines_.size() && isTableRow(trim(lines_[i].text))) {
      rows.push_back({splitRow(trim(lines_[i].text)), lines_[i].number});
      // Short rows are padded to the widest, so the width is capped (no rows x columns blowup).
      if (rows.back().cells.size() > kMaxTableColumns)
        throw MarkupError(lines_[i].number, "a table row with more than " + std::to_string(kMaxTableColumns) + " cells");
      ++i;
    }
    std::vector<std::string> align;
    bool header = false;
    if (rows.size() >= 2 && isSeparatorRow(rows[1].cells)) {
      header = true;
      for (std::string_view cell : rows[1].cells) {
        const bool left = cell.front() == ':', right = cell.back() == ':';
        align.push_back(left && right ? "center" : right ? "right" : left ? "left" : "");
      }
      rows.erase(rows.begin() + 1);
    }
    std::size_t columns = 0;
    for (const Row& r : rows) columns = std::max(columns, r.cells.size());
    out_ += "<table border=\"1\" cellspacing=\"0\" cellpadding=\"6\">\n";
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const bool is_header = header && r == 0;
      out_ += "<tr>";
      for (std::size_t c = 0; c < columns; ++c) {
        const std::string tag = is_header ? "th" : "td";
        out_ += "<" + tag;
        if (c < align.size() && !align[c].empty()) out_ += " align=\"" + align[c] + "\"";
        out_ += ">";
        if (c < rows[r].cells.size()) out_ += inlineHtml(rows[r].cells[c], rows[r].number);
        out_ += "</" + tag + ">";
      }
      out_ += "</tr>\n";
    }
    out_ += "</table>\n";
    return i;
  }

  /// $$ ... $$ on one line or several.
  std::size_t display(std::size_t i) {
    const int open_line = lines_[i].number;
    std::string tex;
    std::string_view rest = trim(lines_[i].text).substr(2);
    while (true) {
      const std::size_t close = rest.find("$$");
      if (close != std::string_view::npos) {
        tex += rest.substr(0, close);
        if (!trim(rest.substr(close + 2)).empty())
          throw MarkupError(lines_[i].number, "text after the closing $$ of a display formula (put it on the next line)");
        ++i;
        break;
      }
      tex += rest;
      tex += '\n';
      ++i;
      if (i >= lines_.size()) throw MarkupError(open_line, "a display formula opened by $$ is not closed by $$");
      rest = lines_[i].text;
    }
    if (trim(tex).empty()) throw MarkupError(open_line, "an empty display formula ($$ $$)");
    try {
      out_ += texToHtml(tex, true) + "\n";
    } catch (const InputError& e) {
      throw MarkupError(open_line, e.what());
    }
    return i;
  }

  std::vector<Line> lines_;
  std::string out_;
};

}  // namespace

std::string markdownBodyToHtml(std::string_view markdown) { return BlockRenderer(markdown).render(); }

std::string inlineMarkdownToHtml(std::string_view text) { return inlineHtml(text, 1); }

}  // namespace rotlab::lesson::detail
