// The one CSV record reader of the engine (RFC 4180): csv.hpp.
#include "csv.hpp"

#include <rotlab/support/text.hpp>

namespace rotlab::exercise::detail {

bool readCsvRecord(std::string_view text, std::size_t& pos, std::size_t& line, CsvFields& out, std::string& error) {
  out = {};
  std::string field;
  bool quoted_field = false;
  for (;;) {
    if (pos >= text.size() || text[pos] == '\n') {
      out.values.push_back(quoted_field ? field : std::string(support::trim(field)));
      if (pos < text.size()) ++pos;
      return true;
    }
    const char c = text[pos];
    if (c == '"' && support::trim(field).empty() && !quoted_field) {
      field.clear();
      quoted_field = true;
      out.any_quoted = true;
      ++pos;
      for (;;) {
        if (pos >= text.size()) {
          error = "unterminated quote";
          return false;
        }
        if (text[pos] == '"') {
          if (pos + 1 < text.size() && text[pos + 1] == '"') {
            field += '"';
            pos += 2;
            continue;
          }
          ++pos;
          break;
        }
        if (text[pos] == '\n') ++line;
        field += text[pos++];
      }
      // Only spaces may follow a closing quote before the comma.
      while (pos < text.size() && (text[pos] == ' ' || text[pos] == '\t' || text[pos] == '\r')) ++pos;
      if (pos < text.size() && text[pos] != ',' && text[pos] != '\n') {
        error = "text after a closing quote";
        while (pos < text.size() && text[pos] != '\n') ++pos;
        if (pos < text.size()) ++pos;
        return false;
      }
      continue;
    }
    if (c == ',') {
      out.values.push_back(quoted_field ? field : std::string(support::trim(field)));
      field.clear();
      quoted_field = false;
      ++pos;
      continue;
    }
    field += c;
    ++pos;
  }
}

}  // namespace rotlab::exercise::detail
