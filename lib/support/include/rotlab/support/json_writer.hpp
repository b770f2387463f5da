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
#include <cstring>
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

  /// The text goes to `out` in whole top-level values: each value written at the top (an
  /// object, an array or a scalar) is appended to `out` when it is complete; until then its
  /// text waits in the writer, which appends it in a few large pieces rather than number by
  /// number.
  explicit JsonWriter(std::string& out, Layout layout = Layout::Compact) : out_(out), layout_(layout) {}
  /// Numbers through `numbers_cache` (kept by the caller, for many writers in turn on one
  /// thread): the same text, repeated numbers copied.
  JsonWriter(std::string& out, ShortestCharsCache& numbers_cache) : out_(out), layout_(Layout::Compact), cache_(&numbers_cache) {}
  JsonWriter(const JsonWriter&) = delete;
  JsonWriter& operator=(const JsonWriter&) = delete;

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
  /// [v0, v1, ...]: what a loop of number() writes.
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
  static constexpr std::size_t kPendingBytes = 8192;
  // The most numbers() writes through the pending text in one go.
  static constexpr std::size_t kNumbersAtOnce = 16;
  static constexpr std::size_t kNumbersRoom = 3 + (kNumbersAtOnce - 1) * (kNumberChars + 1) + kShortestDoubleRoom;
  static_assert(kNumbersRoom <= kPendingBytes);

  // Where `bytes` (at most kPendingBytes) may be written next: the end of the pending text,
  // moved to `out_` first when the room is short. commit() takes the new end.
  char* room(std::size_t bytes) {
    if (kPendingBytes - pending_size_ < bytes) flushPending();
    return pending_ + pending_size_;
  }
  void commit(const char* end) { pending_size_ = static_cast<std::size_t>(end - pending_); }
  void flushPending() {
    out_.append(pending_, pending_size_);
    pending_size_ = 0;
  }
  // Any length: through the pending text.
  void put(std::string_view text);
  // Indented: a line break and the indentation of the current depth.
  void newLine() {
    put("\n");
    for (std::size_t i = 0; i < depth_; ++i) put("  ");
  }
  // After a value: a complete top-level value goes to out_.
  JsonWriter& valueDone() {
    if (depth_ == 0) flushPending();
    return *this;
  }
  // Writes the JSON number of `value` at `p` (at most kNumberChars, kShortestDoubleRoom of room
  // needed); returns its end.
  char* writeNumber(char* p, double value);
  // Before a value or a key: the comma after the previous item of the container at `p` (room
  // for 1 byte), returns the end; indented, also the new line and the indentation (put before
  // the comma's room is taken, so `p` comes from room() after this: see separated()).
  char* separated(std::size_t room_after);
  JsonWriter& open(char bracket);
  JsonWriter& close(char bracket);

  std::string& out_;
  Layout layout_;
  bool need_comma_ = false;  // an item precedes in the open container (so it is not empty)
  bool after_key_ = false;
  std::size_t depth_ = 0;    // open objects and arrays
  ShortestCharsCache* cache_ = nullptr;
  std::size_t pending_size_ = 0;
  char pending_[kPendingBytes];  // text not yet in out_
};

// The writer's own methods are inline: --batch writes millions of numbers and keys.

inline void JsonWriter::put(std::string_view text) {
  if (text.size() > kPendingBytes) {
    flushPending();
    out_.append(text);
    return;
  }
  char* p = room(text.size());
  std::memcpy(p, text.data(), text.size());
  commit(p + text.size());
}

// Returns where the item's own text goes, with `room_after` bytes of room, after its comma.
inline char* JsonWriter::separated(std::size_t room_after) {
  const bool comma = need_comma_;
  need_comma_ = true;
  if (layout_ == Layout::Compact) {
    char* p = room(room_after + 1);
    if (comma) *p++ = ',';
    return p;
  }
  if (comma) put(",");
  if (after_key_) {
    after_key_ = false;
  } else if (depth_ > 0) {
    newLine();
  }
  return room(room_after);
}

inline JsonWriter& JsonWriter::open(char bracket) {
  char* p = separated(1);
  *p++ = bracket;
  commit(p);
  ++depth_;
  need_comma_ = false;
  return *this;
}

inline JsonWriter& JsonWriter::close(char bracket) {
  --depth_;
  if (layout_ == Layout::Indented && need_comma_) {  // an empty container stays {} / []
    newLine();
  }
  char* p = room(1);
  *p++ = bracket;
  commit(p);
  need_comma_ = true;
  return valueDone();
}

inline JsonWriter& JsonWriter::key(std::string_view name) {
  constexpr std::size_t kPlainKeyBytes = 64;
  if (layout_ == Layout::Compact && name.size() <= kPlainKeyBytes) {
    // The writer's own names are short and plain: checked and copied in one pass, with quotes
    // and colon, in place (a loop that only copies would become a call to memcpy, which costs
    // more than the copy of a few bytes).
    const bool comma = need_comma_;
    char* p = separated(kPlainKeyBytes + 3);
    *p++ = '"';
    bool plain = true;
    for (const char c : name) {
      plain &= detail::plainJsonByte(static_cast<unsigned char>(c));
      *p++ = c;
    }
    if (plain) {
      *p++ = '"';
      *p++ = ':';
      commit(p);
      need_comma_ = false;  // the value follows without one
      after_key_ = true;
      return *this;
    }
    need_comma_ = comma;  // nothing committed: written escaped below
  }
  commit(separated(0));
  flushPending();
  appendJsonString(out_, name);
  out_ += layout_ == Layout::Compact ? ":" : ": ";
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
  char* p = separated(kShortestDoubleRoom);
  commit(writeNumber(p, value));
  return valueDone();
}

inline JsonWriter& JsonWriter::integer(long long value) {
  constexpr std::size_t kIntegerChars = 20;  // -9223372036854775808
  char* p = separated(kIntegerChars);
  commit(std::to_chars(p, p + kIntegerChars, value).ptr);
  return valueDone();
}

inline JsonWriter& JsonWriter::boolean(bool value) {
  char* p = separated(5);
  commit(value ? std::copy_n("true", 4, p) : std::copy_n("false", 5, p));
  return valueDone();
}

inline JsonWriter& JsonWriter::null() {
  commit(std::copy_n("null", 4, separated(4)));
  return valueDone();
}

inline JsonWriter& JsonWriter::string(std::string_view text) {
  commit(separated(0));
  flushPending();
  appendJsonString(out_, text);
  return valueDone();
}

inline JsonWriter& JsonWriter::numbers(const double* values, std::size_t count) {
  if (layout_ == Layout::Indented || count > kNumbersAtOnce) {
    beginArray();
    for (std::size_t i = 0; i < count; ++i) number(values[i]);
    return endArray();
  }
  char* p = separated(kNumbersRoom);
  *p++ = '[';
  for (std::size_t i = 0; i < count; ++i) {
    if (i > 0) *p++ = ',';
    p = writeNumber(p, values[i]);
  }
  *p++ = ']';
  commit(p);
  return valueDone();
}

}  // namespace rotlab::support
