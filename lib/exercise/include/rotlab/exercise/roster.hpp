#pragma once
// A class roster for personal sheets: who the students are, read from a CSV file. Standard C++.
//
// Roster CSV (UTF-8, RFC 4180 quoting, an optional byte order mark; blank lines and lines
// starting with '#' are skipped): a header row naming the columns `id` and `name` (any order,
// any case; other columns are allowed and ignored), then one student per row:
//   id,name
//   s01,Ada Lovelace
//   s02,"Noether, Emmy"
// An id is non-empty, at most 64 bytes of ASCII letters, digits, '.', '_' and '-', not starting
// with '.', and unique ignoring case: it names the student's sheet file (sheet-s01.html) and is
// what the student writes in the answers CSV. A name may be empty (the sheet shows the id).

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace rotlab::exercise {

struct Student {
  std::string id;
  std::string name;
  std::size_t line = 0;  // 1-based line of the roster
};

/// Parses roster CSV text; `source` names the file in messages. Throws InputError "source:line:
/// ..." for text that is not UTF-8, a quoting error, a header without `id` or `name`, a row with
/// too few fields, an empty, unsafe or repeated id, and for a roster without students.
std::vector<Student> parseRoster(std::string_view csv_text, const std::string& source);

/// Why `id` cannot name a student's sheet file, or "" when it can (the rules above).
std::string studentIdProblem(std::string_view id);

}  // namespace rotlab::exercise
