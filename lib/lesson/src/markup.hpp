#pragma once
// Private to rotlab_lesson: the TeX and Markdown subsets of lesson.hpp, with errors that carry
// a line number so the parser can name the file's line.

#include <rotlab/error.hpp>
#include <rotlab/support/html.hpp>

#include <string>
#include <string_view>

namespace rotlab::lesson::detail {

/// Limits that keep every input cheap (the parser is fuzzed): nesting depth of math groups,
/// fractions, roots, scripts and matrices.
inline constexpr int kMaxMathDepth = 24;

/// Character classes of the Markdown and TeX scanners (ASCII only, locale-free).
inline bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
inline bool isLetter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
inline bool isDigit(char c) { return c >= '0' && c <= '9'; }

/// A problem in a step's text; `line` is 1-based, relative to the start of the text. An
/// InputError like every other problem in a lesson: catch it first where the line matters.
class MarkupError : public InputError {
 public:
  MarkupError(int line, const std::string& message) : InputError(message), line_(line) {}
  int line() const { return line_; }

 private:
  int line_;
};

/// The TeX subset as HTML; throws InputError (no line: the caller knows it).
std::string texToHtml(std::string_view tex, bool display);
/// Body text as HTML; throws MarkupError.
std::string markdownBodyToHtml(std::string_view markdown);
/// One line of inline Markdown (bold, italic, code, $math$) as HTML without <p>; throws
/// MarkupError with line 1.
std::string inlineMarkdownToHtml(std::string_view text);

/// HTML-escapes & < > " (rotlab::support, which sheets and reports use too).
using support::escapeHtml;

}  // namespace rotlab::lesson::detail
