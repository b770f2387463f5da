#pragma once
// JSON text written as it goes, without building a tree: the CLI's one-line objects (compact)
// and the class report laid out as nlohmann's dump(2) lays out a tree (indented: two spaces a
// level, `"key": value`, empty containers as {} and []). Standard C++ only.
//  - numbers: the shortest text that reads back to the same double (what std::to_chars writes,
//    by shortestChars), 0 for -0;
//    a NaN or an infinity throws std::logic_error (JSON has no such numbers, rotlab prints none);
//  - strings and keys: escaped as JSON requires (\" \\ \b \f \n \r \t, \u00XX for the other
//    control characters), UTF-8 kept as it is, each ill-formed part replaced by U+FFFD, so
//    input lines and names from a spreadsheet can be echoed safely.

#include <rotlab/support/shortest_double.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

namespace rotlab::support {

namespace detail {
// A byte that goes into a JSON string as it is: printable ASCII but the quote and the
// backslash (UTF-8 is checked separately).
constexpr bool plainJsonByte(unsigned char c) { return c >= 0x20 && c < 0x80 && c != '"' && c != '\\'; }
}  // namespace detail

/// Appends `text` as a JSON string (quotes included), escaped as above.
void appendJsonString(std::string& out, std::string_view text);

class JsonWriter {
 public:
  enum class Layout { Compact, Indented };

  explicit JsonWriter(std::string& out, Layout layout = Layout::Compact) : out_(out), layout_(layout) {}
  /// Numbers through `numbers_cache` (kept by the caller, for many writers in turn on one
  /// thread): the same text, repeated numbers copied.
  JsonWriter(std::string& out, ShortestCharsCache& numbers_cache) : out_(out), layout_(Layout::Compact), cache_(&numbers_cache) {}

  JsonWriter& beginObject() { return open('{'); }
  JsonWriter& endObject() { return close('}'); }
  JsonWriter& beginArray() { return open('['); }
  JsonWriter& endArray() { return close(']'); }
  JsonWriter& key(std::string_view name);
  JsonWriter& number(double value);
  JsonWriter& integer(long long value);
  JsonWriter& boolean(bool value);
  JsonWriter& null();
  JsonWriter& string(std::string_view text);
  /// [v0, v1, ...]: what a loop of number() writes, in one append when compact.
  JsonWriter& numbers(const double* values, std::size_t count);

  /// value(x): string() for text, boolean() for bool, integer() for integers, number() else.
  template <typename T>
  JsonWriter& value(const T& x) {
    if constexpr (std::is_convertible_v<const T&, std::string_view>) return string(x);
    else if constexpr (std::is_same_v<T, bool>) return boolean(x);
    else if constexpr (std::is_integral_v<T>) return integer(static_cast<long long>(x));
    else return number(static_cast<double>(x));
  }
  template <typename T>
  JsonWriter& member(std::string_view name, const T& x) {
    return key(name).value(x);
  }

 private:
  static constexpr std::size_t kNumberChars = kShortestDoubleChars;  // the longest number text
  // Writes the JSON number of `value` at `p` (at most kNumberChars, kShortestDoubleRoom of room
  // needed); returns its end.
  char* writeNumber(char* p, double value);
  // Before a value or a key: the comma after the previous item of the container (at `p`, for
  // the caller to append with its own text; returns the end) and, indented, the new line and
  // the indentation (appended; not right after a key).
  char* separate(char* p);
  JsonWriter& open(char bracket);
  // Appends [begin, end) (std::string's iterator append would go through its replace).
  void put(const char* begin, const char* end) { out_.append(begin, static_cast<std::size_t>(end - begin)); }
  JsonWriter& close(char bracket);

  std::string& out_;
  Layout layout_;
  bool need_comma_ = false;  // an item precedes in the open container (so it is not empty)
  bool after_key_ = false;
  std::size_t depth_ = 0;    // open objects and arrays
  ShortestCharsCache* cache_ = nullptr;
};

// The writer's own methods are inline: --batch writes millions of numbers and keys.

inline char* JsonWriter::separate(char* p) {
  const bool comma = need_comma_;
  need_comma_ = true;
  if (layout_ == Layout::Compact) {
    if (comma) *p++ = ',';
    return p;
  }
  if (comma) out_ += ',';
  if (after_key_) {
    after_key_ = false;
  } else if (depth_ > 0) {
    out_ += '\n';
    out_.append(2 * depth_, ' ');
  }
  return p;
}

inline JsonWriter& JsonWriter::open(char bracket) {
  char text[2];
  char* p = separate(text);
  *p++ = bracket;
  put(text, p);
  ++depth_;
  need_comma_ = false;
  return *this;
}

inline JsonWriter& JsonWriter::close(char bracket) {
  --depth_;
  if (layout_ == Layout::Indented && need_comma_) {  // an empty container stays {} / []
    out_ += '\n';
    out_.append(2 * depth_, ' ');
  }
  out_ += bracket;
  need_comma_ = true;
  return *this;
}

inline JsonWriter& JsonWriter::key(std::string_view name) {
  char text[64];  // the writer's own names are short and plain: one append for ,"key":
  const bool plain = name.size() + 6 <= sizeof text &&
                     std::all_of(name.begin(), name.end(), [](char c) { return detail::plainJsonByte(static_cast<unsigned char>(c)); });
  char* p = separate(text);
  if (plain) {
    *p++ = '"';
    p = std::copy(name.begin(), name.end(), p);
    *p++ = '"';
    *p++ = ':';
    if (layout_ == Layout::Indented) *p++ = ' ';
    put(text, p);
  } else {
    put(text, p);
    appendJsonString(out_, name);
    out_ += layout_ == Layout::Compact ? ":" : ": ";
  }
  need_comma_ = false;  // the value follows without one
  after_key_ = true;
  return *this;
}

inline char* JsonWriter::writeNumber(char* p, double value) {
  if (!std::isfinite(value)) throw std::logic_error("a non-finite number reached the JSON output");
  if (value == 0.0) {
    *p++ = '0';  // also -0
    return p;
  }
  return cache_ != nullptr ? cache_->write(p, value) : shortestChars(p, value);
}

inline JsonWriter& JsonWriter::number(double value) {
  char text[1 + kShortestDoubleRoom];
  put(text, writeNumber(separate(text), value));
  return *this;
}

inline JsonWriter& JsonWriter::integer(long long value) {
  char text[24];
  char* p = separate(text);
  put(text, std::to_chars(p, text + sizeof text, value).ptr);
  return *this;
}

inline JsonWriter& JsonWriter::boolean(bool value) {
  char text[1];
  put(text, separate(text));
  out_ += value ? "true" : "false";
  return *this;
}

inline JsonWriter& JsonWriter::null() {
  char text[1];
  put(text, separate(text));
  out_ += "null";
  return *this;
}

inline JsonWriter& JsonWriter::string(std::string_view text) {
  char comma[1];
  put(comma, separate(comma));
  appendJsonString(out_, text);
  return *this;
}

inline JsonWriter& JsonWriter::numbers(const double* values, std::size_t count) {
  constexpr std::size_t kBatch = 16;  // [x,y,z] of up to kBatch numbers in one append
  if (layout_ == Layout::Indented || count > kBatch) {
    beginArray();
    for (std::size_t i = 0; i < count; ++i) number(values[i]);
    return endArray();
  }
  char text[2 + (kBatch - 1) * (kNumberChars + 1) + kShortestDoubleRoom + 1];
  char* p = separate(text);
  *p++ = '[';
  for (std::size_t i = 0; i < count; ++i) {
    if (i > 0) *p++ = ',';
    p = writeNumber(p, values[i]);
  }
  *p++ = ']';
  put(text, p);
  return *this;
}

}  // namespace rotlab::support
