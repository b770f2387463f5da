#include <rotlab/support/json_writer.hpp>
#include <rotlab/support/text.hpp>

namespace rotlab::support {

namespace {

void appendEscaped(std::string& out, unsigned char c) {
  switch (c) {
    case '"': out += "\\\""; return;
    case '\\': out += "\\\\"; return;
    case '\b': out += "\\b"; return;
    case '\f': out += "\\f"; return;
    case '\n': out += "\\n"; return;
    case '\r': out += "\\r"; return;
    case '\t': out += "\\t"; return;
    default: {
      constexpr char kHex[] = "0123456789abcdef";
      const char text[] = {'\\', 'u', '0', '0', kHex[c >> 4], kHex[c & 0xF]};
      out.append(text, sizeof text);
    }
  }
}

}  // namespace

void appendJsonString(std::string& out, std::string_view text) {
  out += '"';
  std::size_t plain_from = 0;  // start of the bytes not yet appended, all plain
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (detail::plainJsonByte(c)) {
      ++i;
      continue;
    }
    if (c >= 0x80) {
      const Utf8Sequence sequence = utf8SequenceAt(text, i);
      if (sequence.valid) {
        i += sequence.length;
        continue;
      }
      out.append(text.substr(plain_from, i - plain_from));
      out += "\xEF\xBF\xBD";  // U+FFFD
      i += sequence.length;
    } else {
      out.append(text.substr(plain_from, i - plain_from));
      appendEscaped(out, c);
      ++i;
    }
    plain_from = i;
  }
  out.append(text.substr(plain_from));
  out += '"';
}

}  // namespace rotlab::support
