#pragma once
// Private: the one CSV record reader of the engine (RFC 4180, csv.cpp), shared by the answers
// CSV (grade.cpp) and the class roster (roster.cpp).
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace rotlab::exercise::detail {

struct CsvFields {
  std::vector<std::string> values;  // unquoted fields trimmed of ASCII spaces, quoted ones as written
  bool any_quoted = false;
};

/// Splits one record: fields separated by commas, "..." quoting with "" for a quote. Quoted
/// fields may span lines (`line` counts the line breaks inside them); `pos` advances past the
/// record's line end. Returns false with `error` set for an unterminated quote or text after a
/// closing quote.
bool readCsvRecord(std::string_view text, std::size_t& pos, std::size_t& line, CsvFields& out, std::string& error);

}  // namespace rotlab::exercise::detail
