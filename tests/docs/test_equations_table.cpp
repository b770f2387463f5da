// docs/equations.md, the table from the lecture's equations to the functions and tests of rotlab,
// checked against the tree: every equation lessons/lecture.md cites has a row, the rows cover
// the lecture's 42 equations, and every function and test the table names is declared in the
// sources (lib/ for functions, tests/ for GoogleTest tests).

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kSourceDir = ROTLAB_SOURCE_DIR;
constexpr int kLectureEquations = 42;  // the lecture numbers its equations (1) to (42)

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Every equation number in a citation list that starts right after "eq." or "eqs.":
/// "(8)-(10)", "3-5", "(8) and (10)", "11, 12", "(17)–(20)". Ranges are expanded.
std::set<int> citedEquations(const std::string& text) {
  std::set<int> cited;
  const std::regex anchor(R"(\b[Ee]qs?\.)");
  const std::regex number(R"(^\s*\(?(\d+)\)?)");
  const std::regex range_dash(R"(^\s*(-|–|to)\s*)");
  const std::regex list_separator(R"(^\s*(,|and)\s*)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), anchor); it != std::sregex_iterator(); ++it) {
    std::string rest = text.substr(static_cast<std::size_t>(it->position() + it->length()), 80);
    std::smatch m;
    while (std::regex_search(rest, m, number, std::regex_constants::match_continuous)) {
      const int first = std::stoi(m[1]);
      int last = first;
      rest = m.suffix();
      std::smatch dash, to;
      if (std::regex_search(rest, dash, range_dash, std::regex_constants::match_continuous)) {
        const std::string after = dash.suffix();
        if (std::regex_search(after, to, number, std::regex_constants::match_continuous)) {
          last = std::stoi(to[1]);
          rest = to.suffix();
        }
      }
      for (int n = first; n <= last; ++n) cited.insert(n);
      std::smatch sep;
      if (!std::regex_search(rest, sep, list_separator, std::regex_constants::match_continuous)) break;
      rest = sep.suffix();
    }
  }
  return cited;
}

/// The cells of a Markdown table row ("| a | b \| c |" -> {"a", "b | c"}).
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  for (std::size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
      cell += '|';
      ++i;
    } else if (line[i] == '|') {
      out.push_back(cell);
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  return out;
}

struct Table {
  std::map<int, int> rows_of_equation;  // equation -> number of rows that cover it
  std::set<std::string> functions;      // `isRotation`, `Quaternion::pow`, `operator*`
  std::set<std::string> tests;          // `Suite.Name`
};

Table readTable(const std::string& markdown) {
  Table table;
  std::istringstream lines(markdown);
  std::string line;
  const std::regex equation_cell(R"(^\s*eq\. \((\d+)\)(-\((\d+)\))?\s*$)");
  const std::regex code(R"(`([^`]+)`)");
  while (std::getline(lines, line)) {
    if (line.rfind("|", 0) != 0 || line.rfind("|-", 0) == 0) continue;
    const std::vector<std::string> row = cells(line);
    if (row.empty()) continue;
    std::smatch m;
    if (std::regex_match(row[0], m, equation_cell)) {
      const int first = std::stoi(m[1]);
      const int last = m[3].matched ? std::stoi(m[3]) : first;
      for (int n = first; n <= last; ++n) ++table.rows_of_equation[n];
    } else if (const std::size_t first = row[0].find_first_not_of(' ');
               first != std::string::npos && (row[0].compare(first, 3, "eq.") == 0 || row[0].compare(first, 3, "Eq.") == 0)) {
      ADD_FAILURE() << "an equation cell not written as eq. (N) or eq. (N)-(M): '" << row[0] << "'";
    }
    // Names are in the last two columns; the first ones hold the equation and prose.
    for (std::size_t c = row.size() >= 2 ? row.size() - 2 : 0; c < row.size(); ++c)
      for (auto it = std::sregex_iterator(row[c].begin(), row[c].end(), code); it != std::sregex_iterator(); ++it) {
        const std::string name = (*it)[1];
        (name.find('.') != std::string::npos ? table.tests : table.functions).insert(name);
      }
  }
  return table;
}

/// All .hpp/.cpp files under the folders, concatenated (a few MB at most).
std::string sources(const std::vector<fs::path>& folders) {
  std::string all;
  for (const fs::path& folder : folders)
    for (const auto& entry : fs::recursive_directory_iterator(kSourceDir / folder)) {
      const std::string ext = entry.path().extension().string();
      if (entry.is_regular_file() && (ext == ".hpp" || ext == ".cpp" || ext == ".h")) all += readFile(entry.path()) + "\n";
    }
  return all;
}

bool isWordChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

/// Positions where `word` stands as a whole word (plain search: the sources are megabytes).
std::vector<std::size_t> wordPositions(const std::string& text, const std::string& word) {
  std::vector<std::size_t> out;
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
    const bool starts = at == 0 || !isWordChar(text[at - 1]) || !isWordChar(word.front());
    const std::size_t end = at + word.size();
    const bool ends = end == text.size() || !isWordChar(text[end]) || !isWordChar(word.back());
    if (starts && ends) out.push_back(at);
  }
  return out;
}

std::size_t skipSpaces(const std::string& text, std::size_t at) {
  while (at < text.size() && std::isspace(static_cast<unsigned char>(text[at]))) ++at;
  return at;
}

/// `class NAME` or `struct NAME` somewhere in the text.
bool typeDeclared(const std::string& text, const std::string& name) {
  for (const std::size_t at : wordPositions(text, name)) {
    std::size_t before = at;
    while (before > 0 && std::isspace(static_cast<unsigned char>(text[before - 1]))) --before;
    for (const std::string keyword : {"class", "struct"})
      if (before >= keyword.size() && before < at && text.compare(before - keyword.size(), keyword.size(), keyword) == 0)
        return true;
  }
  return false;
}

/// A declaration of the function: a type (a word, `>`, `&` or `*`), a space, the name and `(`.
bool functionDeclared(const std::string& text, const std::string& name) {
  for (const std::size_t at : wordPositions(text, name)) {
    const std::size_t after = skipSpaces(text, at + name.size());
    if (after >= text.size() || text[after] != '(' || at < 2) continue;
    if (!std::isspace(static_cast<unsigned char>(text[at - 1]))) continue;
    std::size_t before = at - 1;
    while (before > 0 && std::isspace(static_cast<unsigned char>(text[before]))) --before;
    const char c = text[before];
    if (isWordChar(c) || c == '>' || c == '&' || c == '*') return true;
  }
  return false;
}

/// `isRotation`, `Quaternion::pow` (the class must be declared too), `operator*`, `QuaternionSpline`.
bool declared(const std::string& library_sources, const std::string& qualified) {
  const std::size_t colons = qualified.rfind("::");
  const std::string name = colons == std::string::npos ? qualified : qualified.substr(colons + 2);
  if (colons != std::string::npos && !typeDeclared(library_sources, qualified.substr(0, colons))) return false;
  return functionDeclared(library_sources, name) || typeDeclared(library_sources, name);
}

/// TEST(Suite, Name), TEST_F(Suite, Name) or TEST_P(Suite, Name).
bool testDefined(const std::string& test_sources, const std::string& suite_dot_name) {
  const std::size_t dot = suite_dot_name.find('.');
  const std::string suite = suite_dot_name.substr(0, dot), name = suite_dot_name.substr(dot + 1);
  for (const std::size_t at : wordPositions(test_sources, suite)) {
    std::size_t open = at;
    while (open > 0 && std::isspace(static_cast<unsigned char>(test_sources[open - 1]))) --open;
    if (open == 0 || test_sources[open - 1] != '(') continue;
    std::size_t macro_end = open - 1;
    std::size_t macro_begin = macro_end;
    while (macro_begin > 0 && isWordChar(test_sources[macro_begin - 1])) --macro_begin;
    const std::string macro = test_sources.substr(macro_begin, macro_end - macro_begin);
    if (macro != "TEST" && macro != "TEST_F" && macro != "TEST_P") continue;
    std::size_t p = skipSpaces(test_sources, at + suite.size());
    if (p >= test_sources.size() || test_sources[p] != ',') continue;
    p = skipSpaces(test_sources, p + 1);
    if (test_sources.compare(p, name.size(), name) != 0) continue;
    p = skipSpaces(test_sources, p + name.size());
    if (p < test_sources.size() && test_sources[p] == ')') return true;
  }
  return false;
}

class EquationsTable : public ::testing::Test {
 protected:
  Table table = readTable(readFile(kSourceDir / "docs" / "equations.md"));
};

TEST(EquationCitations, ReadsEveryForm) {
  EXPECT_EQ(citedEquations("eq. (12)"), (std::set<int>{12}));
  EXPECT_EQ(citedEquations("Eq. (8)-(10)."), (std::set<int>{8, 9, 10}));
  EXPECT_EQ(citedEquations("(eq. 3-5):"), (std::set<int>{3, 4, 5}));
  EXPECT_EQ(citedEquations("eq. (8) and (10) become"), (std::set<int>{8, 10}));
  EXPECT_EQ(citedEquations("(eq. 11, 12)"), (std::set<int>{11, 12}));
  EXPECT_EQ(citedEquations("eq. 11-15 or eq. 34"), (std::set<int>{11, 12, 13, 14, 15, 34}));
  EXPECT_EQ(citedEquations("the frequency (12) Hz, figure 3"), (std::set<int>{}));
}

TEST_F(EquationsTable, EveryEquationTheLessonCitesHasARow) {
  const std::set<int> cited = citedEquations(readFile(kSourceDir / "lessons" / "lecture.md"));
  // The lecture's lesson walks through nearly all of them; far fewer means the citations were
  // not read at all.
  EXPECT_GE(cited.size(), 30U);
  for (const int n : cited) EXPECT_EQ(table.rows_of_equation.count(n), 1U) << "lessons/lecture.md cites eq. (" << n << "), which has no row in docs/equations.md";
}

TEST_F(EquationsTable, RowsCoverEachOfTheLecturesEquationsOnce) {
  for (int n = 1; n <= kLectureEquations; ++n)
    EXPECT_EQ(table.rows_of_equation[n], 1) << "eq. (" << n << ") should have exactly one row";
  EXPECT_EQ(table.rows_of_equation.rbegin()->first, kLectureEquations) << "the lecture has no eq. (" << table.rows_of_equation.rbegin()->first << ")";
}

TEST_F(EquationsTable, EveryNamedFunctionIsDeclaredInTheLibrary) {
  ASSERT_GE(table.functions.size(), 30U);
  const std::string library = sources({"lib/include", "lib/src"});
  for (const std::string& f : table.functions) EXPECT_TRUE(declared(library, f)) << "docs/equations.md names `" << f << "`, which lib/ does not declare";
}

TEST_F(EquationsTable, EveryNamedTestIsDefined) {
  ASSERT_GE(table.tests.size(), 30U);
  const std::string tests = sources({"tests"});
  for (const std::string& t : table.tests) EXPECT_TRUE(testDefined(tests, t)) << "docs/equations.md names the test `" << t << "`, which tests/ does not define";
}

}  // namespace
