#pragma once
// JSON text laid out exactly as nlohmann's dump(2) lays out a tree, written as it goes, without
// building the tree (a class report has thousands of small objects). Scalars and strings are
// dumped by nlohmann itself: its number format, its escaping, and U+FFFD for bytes that are
// not UTF-8 (names and answers come from a CSV, e.g. a spreadsheet saved as Latin-1).

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace rotlab::exercise::detail {

class PrettyJson {
 public:
  explicit PrettyJson(std::string& out) : out_(out) {}
  PrettyJson& beginObject() { return open('{'); }
  PrettyJson& endObject() { return close('}'); }
  PrettyJson& beginArray() { return open('['); }
  PrettyJson& endArray() { return close(']'); }
  PrettyJson& key(std::string_view name) {
    item();
    out_ += dump(nlohmann::ordered_json(std::string(name)));
    out_ += ": ";
    after_key_ = true;
    return *this;
  }
  template <typename T>
  PrettyJson& value(const T& scalar) {
    item();
    out_ += dump(nlohmann::ordered_json(scalar));
    return *this;
  }
  template <typename T>
  PrettyJson& member(std::string_view name, const T& scalar) {
    return key(name).value(scalar);
  }

 private:
  static std::string dump(const nlohmann::ordered_json& j) {
    return j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
  }
  // Before a value or key: a comma after the previous item, a new line and the indentation;
  // nothing right after a key.
  void item() {
    if (after_key_) {
      after_key_ = false;
      return;
    }
    if (empty_.empty()) return;
    if (!empty_.back()) out_ += ',';
    out_ += '\n';
    out_.append(2 * empty_.size(), ' ');
    empty_.back() = false;
  }
  PrettyJson& open(char bracket) {
    item();
    out_ += bracket;
    empty_.push_back(true);
    return *this;
  }
  PrettyJson& close(char bracket) {  // an empty object or array stays "{}" / "[]"
    const bool empty = empty_.back();
    empty_.pop_back();
    if (!empty) {
      out_ += '\n';
      out_.append(2 * empty_.size(), ' ');
    }
    out_ += bracket;
    return *this;
  }

  std::string& out_;
  std::vector<bool> empty_;  // per open object or array: nothing in it yet
  bool after_key_ = false;
};

}  // namespace rotlab::exercise::detail
