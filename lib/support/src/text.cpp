#include <rotlab/support/text.hpp>

namespace rotlab::support {

namespace {
constexpr char lowerAscii(char c) noexcept { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }
}  // namespace

std::string toLower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = lowerAscii(c);
  return out;
}

std::string_view trim(std::string_view text) {
  while (!text.empty() && isAsciiSpace(text.front())) text.remove_prefix(1);
  while (!text.empty() && isAsciiSpace(text.back())) text.remove_suffix(1);
  return text;
}

int firstInvalidUtf8Line(std::string_view text) {
  int line = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      if (c == '\n') ++line;
      ++i;
      continue;
    }
    std::size_t length = 0;
    unsigned smallest = 0;  // the smallest code point of that length (shorter forms are overlong)
    if (c >= 0xC2 && c <= 0xDF) length = 2, smallest = 0x80;
    else if (c >= 0xE0 && c <= 0xEF) length = 3, smallest = 0x800;
    else if (c >= 0xF0 && c <= 0xF4) length = 4, smallest = 0x10000;
    else return line;
    if (i + length > text.size()) return line;
    unsigned code = c & (0xFFu >> (length + 1));
    for (std::size_t k = 1; k < length; ++k) {
      const auto cc = static_cast<unsigned char>(text[i + k]);
      if ((cc & 0xC0) != 0x80) return line;
      code = (code << 6) | (cc & 0x3Fu);
    }
    if (code < smallest || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return line;
    i += length;
  }
  return 0;
}

}  // namespace rotlab::support
