#pragma once
// Shared by the fuzz targets: property checks that abort (libFuzzer then saves the input as a
// crash artifact) and the "never NaN printed" check on formatted output.

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace rotlab::fuzz {

[[noreturn]] inline void fail(const char* condition, std::string_view detail) {
  std::fprintf(stderr, "fuzz property violated: %s\n  %.*s\n", condition, static_cast<int>(detail.size()),
               detail.data());
  std::abort();
}

/// The fuzz input as text (bytes as they are: not necessarily UTF-8, may contain NUL).
inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// True when `text` contains `word` (case-insensitive) not inside a longer word: "nan", "-nan",
/// "inf" printed for a number, but not "financial" or "&infin;". The letter of an escape
/// (JSON's "\n" before "an0.5": a line break, then "an0.5") is no letter of a word.
inline bool containsWord(std::string_view text, std::string_view word) {
  const auto letter = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; };
  const auto escape = [&](std::size_t j) { return j > 0 && text[j - 1] == '\\' && letter(text[j]); };
  for (std::size_t i = 0; i + word.size() <= text.size(); ++i) {
    if (escape(i)) continue;
    bool match = true;
    for (std::size_t k = 0; k < word.size() && match; ++k)
      match = std::tolower(static_cast<unsigned char>(text[i + k])) == word[k];
    if (!match) continue;
    const bool left_ok = i == 0 || !letter(text[i - 1]) || escape(i - 1);
    const bool right_ok = i + word.size() == text.size() || !letter(text[i + word.size()]);
    if (left_ok && right_ok) return true;
  }
  return false;
}

/// Output must never show a NaN or an infinity (docs/conventions.md, Errors).
inline bool printsNonFinite(std::string_view text) {
  return containsWord(text, "nan") || containsWord(text, "inf") || containsWord(text, "infinity");
}

/// The exercise engine prints "?" for a number that is not finite (lib/exercise/src/format.hpp):
/// better than "nan", but still a computation that went wrong. A '?' after a space, '(' ',' or
/// '=' is such a number (a question mark ending a sentence follows a letter).
inline bool printsUnknownNumber(std::string_view text) {
  for (std::size_t i = 1; i < text.size(); ++i)
    if (text[i] == '?' && (text[i - 1] == ' ' || text[i - 1] == '(' || text[i - 1] == ',' || text[i - 1] == '='))
      return true;
  return false;
}

/// For texts made from an input: a NaN or infinity, or an unknown number, that the input did
/// not itself contain (a student's answer "nan" is quoted back in its message, rightly).
inline bool printsBadNumber(std::string_view output, std::string_view input) {
  // Any '?' in the input may be quoted back after a separator (a student named "?x").
  if (printsUnknownNumber(output) && input.find('?') == std::string_view::npos) return true;
  return printsNonFinite(output) && !printsNonFinite(input);
}

}  // namespace rotlab::fuzz

#define ROTLAB_FUZZ_CHECK(condition, detail)                                  \
  do {                                                                        \
    if (!(condition)) ::rotlab::fuzz::fail(#condition, (detail));             \
  } while (false)
