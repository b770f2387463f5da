#pragma once
// ASCII text helpers shared by every layer (keywords, file formats, command-line values).
// Only ASCII letters and white space are touched: UTF-8 text passes through unchanged.

#include <cstddef>
#include <string>
#include <string_view>

namespace rotlab::support {

/// ' ', '\t', '\n', '\v', '\f' or '\r' (std::isspace in the "C" locale, without its locale).
constexpr bool isAsciiSpace(char c) noexcept {
  return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
}

/// A..Z lowered to a..z; every other byte (digits, punctuation, UTF-8) kept.
std::string toLower(std::string_view text);

/// `text` without leading and trailing ASCII white space (a view into `text`).
std::string_view trim(std::string_view text);

/// What starts at byte `i` of `text` (i < text.size()): a well-formed UTF-8 sequence of
/// `length` bytes (`valid`; 1 for ASCII) and its code point, or an ill-formed one whose `length` is its maximal
/// subpart, the bytes one U+FFFD replaces (Unicode's "best practice": at least 1, never a byte
/// that could start the next sequence).
struct Utf8Sequence {
  std::size_t length = 1;
  bool valid = true;
  char32_t code_point = 0;  // when valid
};
Utf8Sequence utf8SequenceAt(std::string_view text, std::size_t i);

/// `count` and the noun, singular for 1: counted(1, "student") is "1 student", counted(2,
/// "student") "2 students"; `plural` when the plural is not the singular with "s".
std::string counted(std::size_t count, std::string_view singular, std::string_view plural = {});
/// The same for a count already written as text (points such as "0.5"): singular for "1".
std::string counted(std::string_view count_text, std::string_view singular, std::string_view plural = {});

/// Each byte of `bytes` as two lower-case hex digits ("\x0f\xa0" -> "0fa0").
std::string lowerHex(std::string_view bytes);

/// The first line (1-based) that is not valid UTF-8 (an overlong form, a surrogate, a code
/// point above U+10FFFF, a cut sequence), or 0 when all of `text` is valid.
int firstInvalidUtf8Line(std::string_view text);

}  // namespace rotlab::support
