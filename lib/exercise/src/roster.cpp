// The class roster CSV.
#include "csv.hpp"

#include <rotlab/error.hpp>
#include <rotlab/exercise/roster.hpp>
#include <rotlab/support/text.hpp>

#include <algorithm>
#include <map>
#include <optional>

namespace rotlab::exercise {

namespace {
constexpr std::size_t kMaxIdBytes = 64;
}  // namespace

std::string studentIdProblem(std::string_view id) {
  if (id.empty()) return "the id is empty";
  if (id.size() > kMaxIdBytes) return "the id is longer than " + std::to_string(kMaxIdBytes) + " bytes";
  if (id.front() == '.') return "the id '" + std::string(id) + "' starts with '.'";
  for (const char c : id) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-';
    if (!ok)
      return "the id '" + std::string(id) + "' may hold only ASCII letters, digits, '.', '_' and '-' (it names the student's sheet file)";
  }
  return "";
}

std::vector<Student> parseRoster(std::string_view text, const std::string& source) {
  const auto fail = [&](std::size_t line, const std::string& what) -> InputError {
    return InputError(source + ":" + std::to_string(line) + ": " + what);
  };
  if (const int bad = support::firstInvalidUtf8Line(text)) throw fail(static_cast<std::size_t>(bad), "not valid UTF-8");
  std::size_t pos = 0, line = 1;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") pos = 3;  // a byte order mark from spreadsheets
  std::optional<std::size_t> id_column, name_column;
  std::size_t header_fields = 0;
  bool header = false;
  std::vector<Student> students;
  std::map<std::string, std::size_t> first_line;  // lower-cased id -> its line
  while (pos < text.size()) {
    const std::size_t record_line = line;
    const std::size_t end = text.find('\n', pos);
    const std::string_view whole = support::trim(text.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos));
    if (whole.empty() || whole.front() == '#') {
      pos = end == std::string_view::npos ? text.size() : end + 1;
      ++line;
      continue;
    }
    detail::CsvFields f;
    std::string error;
    if (!detail::readCsvRecord(text, pos, line, f, error)) throw fail(record_line, error);
    ++line;
    if (!header) {
      header = true;
      header_fields = f.values.size();
      for (std::size_t i = 0; i < f.values.size(); ++i) {
        const std::string column = support::toLower(support::trim(f.values[i]));
        if (column == "id" && !id_column) id_column = i;
        if (column == "name" && !name_column) name_column = i;
      }
      if (!id_column || !name_column)
        throw fail(record_line, std::string("the header row must name the columns id and name (missing: ") +
                                    (!id_column && !name_column ? "id, name" : !id_column ? "id" : "name") + ")");
      continue;
    }
    const std::size_t needed = std::max(*id_column, *name_column) + 1;
    if (f.values.size() < needed)
      throw fail(record_line, "the row has " + std::to_string(f.values.size()) + (f.values.size() == 1 ? " field" : " fields") + ", no " +
                                  (f.values.size() <= *id_column ? "id" : "name") + " (column " +
                                  std::to_string((f.values.size() <= *id_column ? *id_column : *name_column) + 1) + " of " +
                                  std::to_string(header_fields) + " in the header)");
    Student s{std::string(support::trim(f.values[*id_column])), f.values[*name_column], record_line};
    if (const std::string problem = studentIdProblem(s.id); !problem.empty()) throw fail(record_line, problem);
    // A name heads the student's sheet: a control character (a line break in quotes) would end it.
    if (std::any_of(s.name.begin(), s.name.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }))
      throw fail(record_line, "the name of '" + s.id + "' holds a line break or another control character");
    const auto [it, fresh] = first_line.emplace(support::toLower(s.id), record_line);
    if (!fresh)
      throw fail(record_line, "the id '" + s.id + "' is used twice (first on line " + std::to_string(it->second) +
                                  "; ids are compared ignoring case, as they name files)");
    students.push_back(std::move(s));
  }
  if (!header) throw fail(1, "empty roster: expected a header row \"id,name\" and one row per student");
  if (students.empty()) throw fail(line > 1 ? line - 1 : 1, "the roster lists no students");
  return students;
}

}  // namespace rotlab::exercise
