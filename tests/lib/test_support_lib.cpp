// rotlab::support: ASCII text helpers, HTML escaping and matrix tables, bounded reading and
// the atomic writer (checked on the disk: contents, permission bits, leftovers, the errors).
#include <rotlab/error.hpp>
#include <rotlab/support/files.hpp>
#include <rotlab/support/html.hpp>
#include <rotlab/support/text.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace rotlab::support;

namespace {

/// A fresh folder per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "rotlab-support-XXXXXX").string();
    path_ = ::mkdtemp(pattern.data());
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  /// Every entry of the folder (hidden temporaries included).
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(path_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  fs::path path_;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

unsigned modeOf(const fs::path& p) {
  struct stat st {};
  EXPECT_EQ(::stat(p.c_str(), &st), 0);
  return st.st_mode & 07777;
}

}  // namespace

TEST(SupportText, LowerTrimSpace) {
  EXPECT_EQ(toLower("Axis-Angle ZXZ 1E3 °"), "axis-angle zxz 1e3 °");
  EXPECT_EQ(toLower("\xC3\x84"), "\xC3\x84") << "UTF-8 bytes are not ASCII letters";
  EXPECT_EQ(trim(" \t\r\n\f\vquat 1,0,0,0 \n"), "quat 1,0,0,0");
  EXPECT_EQ(trim("   "), "");
  EXPECT_EQ(trim(""), "");
  EXPECT_EQ(trim("a b"), "a b");
  for (int c = 0; c < 256; ++c)
    EXPECT_EQ(isAsciiSpace(static_cast<char>(c)), c == ' ' || (c >= '\t' && c <= '\r')) << c;
}

TEST(SupportText, CountedIsSingularForOne) {
  using rotlab::support::counted;
  EXPECT_EQ(counted(0, "student"), "0 students");
  EXPECT_EQ(counted(1, "student"), "1 student");
  EXPECT_EQ(counted(2, "answer"), "2 answers");
  EXPECT_EQ(counted(1, "student's variants", "students' variants"), "1 student's variants");
  EXPECT_EQ(counted(12, "student's variants", "students' variants"), "12 students' variants");
  EXPECT_EQ(counted("1", "point"), "1 point");
  EXPECT_EQ(counted("0.5", "point"), "0.5 points");
  EXPECT_EQ(counted("1.5", "point"), "1.5 points");
}

TEST(SupportText, FirstInvalidUtf8Line) {
  EXPECT_EQ(firstInvalidUtf8Line("plain\nascii\n"), 0);
  EXPECT_EQ(firstInvalidUtf8Line("R\xE1\xB5\x80R \xE2\x88\x92 I, \xF0\x9F\x98\x80"), 0);  // ᵀ − 😀
  EXPECT_EQ(firstInvalidUtf8Line("a\nb\n\xFF"), 3);                 // never a UTF-8 byte
  EXPECT_EQ(firstInvalidUtf8Line("\xC0\xAF"), 1);                   // overlong '/'
  EXPECT_EQ(firstInvalidUtf8Line("ok\n\xED\xA0\x80"), 2);           // a surrogate
  EXPECT_EQ(firstInvalidUtf8Line("\xF4\x90\x80\x80"), 1);           // above U+10FFFF
  EXPECT_EQ(firstInvalidUtf8Line("x\n\n\xE2\x88"), 3);              // cut at the end
  EXPECT_EQ(firstInvalidUtf8Line("\xE2\x28\xA1"), 1);               // a bad continuation byte
}

TEST(SupportHtml, Escape) {
  EXPECT_EQ(escapeHtml("a < b && c > \"d\" 'e'"), "a &lt; b &amp;&amp; c &gt; &quot;d&quot; 'e'");
  EXPECT_EQ(escapeHtml("−½"), "−½");
}

TEST(SupportHtml, MatrixTablePlain) {
  MatrixTableStyle style;
  style.table_class = "matrix";
  EXPECT_EQ(matrixTableHtml({{"1", "<2>"}, {"3", "&"}}, style),
            "<table class=\"matrix\"><tr><td>1</td><td>&lt;2&gt;</td></tr><tr><td>3</td><td>&amp;</td></tr></table>");
  EXPECT_EQ(matrixTableHtml({}), "<table></table>");
}

TEST(SupportHtml, MatrixTableGlyphsAndRules) {
  MatrixTableStyle glyphs;
  glyphs.brackets = MatrixBrackets::Glyphs;
  glyphs.cell_padding_px = 1;
  glyphs.align_right = true;
  glyphs.cell_css = "padding:0px 6px";
  glyphs.bracket_css = "font-family:monospace";
  const std::string g = matrixTableHtml({{"a"}, {"b"}, {"c"}}, glyphs);
  EXPECT_EQ(g.rfind("<table cellspacing=\"0\" cellpadding=\"1\">", 0), 0u) << g;
  const std::string bracket = "<td style=\"font-family:monospace\">";
  const std::string cell = "<td align=\"right\" style=\"padding:0px 6px\">";
  EXPECT_NE(g.find("<tr>" + bracket + "⎡</td>" + cell + "a</td>" + bracket + "⎤</td></tr>"), std::string::npos) << g;
  EXPECT_NE(g.find("<tr>" + bracket + "⎢</td>" + cell + "b</td>" + bracket + "⎥</td></tr>"), std::string::npos) << g;
  EXPECT_NE(g.find("<tr>" + bracket + "⎣</td>" + cell + "c</td>" + bracket + "⎦</td></tr>"), std::string::npos) << g;
  EXPECT_NE(matrixTableHtml({{"x", "y"}}, glyphs).find(bracket + "[</td>"), std::string::npos);

  MatrixTableStyle rules;
  rules.brackets = MatrixBrackets::Rules;
  rules.label_html = "<b>M</b> =";
  const std::string r = matrixTableHtml({{"1"}}, rules);
  EXPECT_EQ(r, "<table cellspacing=\"0\" cellpadding=\"0\"><tr><td style=\"vertical-align:middle; padding-right:14px\"><b>M</b> =</td>"
               "<td style=\"border-left:3px solid; border-right:3px solid; padding:2px 4px\"><table><tr><td>1</td></tr></table></td></tr></table>");
}

TEST(SupportFiles, WriteAndReplace) {
  TempDir dir;
  const fs::path p = dir.path() / "out.txt";
  writeFileAtomically(p, "first\n");
  EXPECT_EQ(slurp(p), "first\n");
  writeFileAtomically(p, "second, longer than the first\n");
  EXPECT_EQ(slurp(p), "second, longer than the first\n");
  writeFileAtomically(p, "");
  EXPECT_EQ(slurp(p), "");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.txt"}) << "no temporary is left";
  EXPECT_EQ(readTextFile(p), "");
}

TEST(SupportFiles, ExistingPermissionsKept) {
  TempDir dir;
  const fs::path p = dir.path() / "private.json";
  writeFileAtomically(p, "{}");
  ASSERT_EQ(::chmod(p.c_str(), 0600), 0);
  writeFileAtomically(p, "{\"a\": 1}");
  EXPECT_EQ(modeOf(p), 0600u);
  ASSERT_EQ(::chmod(p.c_str(), 0640), 0);
  writeFileAtomically(p, "{\"a\": 2}");
  EXPECT_EQ(modeOf(p), 0640u);
  EXPECT_EQ(slurp(p), "{\"a\": 2}");
  // A new file gets the umask's default, like any created file.
  const mode_t mask = ::umask(0022);
  ::umask(mask);
  writeFileAtomically(dir.path() / "new.txt", "x");
  EXPECT_EQ(modeOf(dir.path() / "new.txt"), 0666u & ~static_cast<unsigned>(mask));
}

TEST(SupportFiles, MissingFolderIsIoErrorAndLeavesNothing) {
  TempDir dir;
  const fs::path p = dir.path() / "no-such-folder" / "out.txt";
  try {
    writeFileAtomically(p, "x");
    FAIL() << "expected IoError";
  } catch (const rotlab::IoError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(p.string()), std::string::npos) << what;
    EXPECT_NE(what.find("does not exist"), std::string::npos) << what;
    EXPECT_EQ(e.exitCode(), 1);
  }
  EXPECT_TRUE(dir.entries().empty());
  EXPECT_THROW(writeFileAtomically(dir.path(), "x"), rotlab::IoError) << "a folder is not overwritten";
}

TEST(SupportFiles, UnwritableFolderNamesTheSystemReason) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into a read-only folder";
  TempDir dir;
  const fs::path sub = dir.path() / "ro";
  fs::create_directory(sub);
  writeFileAtomically(sub / "kept.txt", "old");
  ASSERT_EQ(::chmod(sub.c_str(), 0500), 0);
  try {
    writeFileAtomically(sub / "kept.txt", "new");
    ADD_FAILURE() << "expected IoError";
  } catch (const rotlab::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("Permission denied"), std::string::npos) << e.what();
  }
  ::chmod(sub.c_str(), 0700);
  EXPECT_EQ(slurp(sub / "kept.txt"), "old");
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(sub)) names.push_back(e.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"kept.txt"});
}

// A file size limit makes write() return short: the writer must report it, never take the
// first 4096 bytes for the file. Run in a child, whose limit cannot touch the test process.
TEST(SupportFiles, ShortWriteIsAnErrorAndKeepsTheOldFile) {
  TempDir dir;
  const fs::path p = dir.path() / "big.bin";
  writeFileAtomically(p, "old content");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{4096, 4096};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    try {
      writeFileAtomically(p, std::string(20000, 'x'));
    } catch (const rotlab::IoError& e) {
      const std::string what = e.what();
      ::_exit(what.find("File too large") != std::string::npos ? 0 : 3);
    } catch (...) {
      ::_exit(4);
    }
    ::_exit(5);  // a short write taken for a success
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "3: another message, 4: another exception, 5: no error";
  EXPECT_EQ(slurp(p), "old content");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"big.bin"});
}

TEST(SupportFiles, SeveralFilesAllOrNothing) {
  TempDir dir;
  writeFileAtomically(dir.path() / "b.json", "old b\n");
  EXPECT_THROW(writeFilesAtomically({{dir.path() / "a.md", "new a\n"},
                                     {dir.path() / "b.json", "new b\n"},
                                     {dir.path() / "missing" / "c.csv", "c\n"}}),
               rotlab::IoError);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"b.json"});
  EXPECT_EQ(slurp(dir.path() / "b.json"), "old b\n");
  writeFilesAtomically({{dir.path() / "a.md", "new a\n"}, {dir.path() / "b.json", "new b\n"}});
  EXPECT_EQ(slurp(dir.path() / "a.md"), "new a\n");
  EXPECT_EQ(slurp(dir.path() / "b.json"), "new b\n");
}

TEST(SupportFiles, ReadLimitAndErrors) {
  TempDir dir;
  writeFileAtomically(dir.path() / "exact.txt", std::string(1000, 'a'));
  EXPECT_EQ(readTextFile(dir.path() / "exact.txt", 1000).size(), 1000u) << "a file of exactly the limit is read";
  try {
    (void)readTextFile(dir.path() / "exact.txt", 999);
    ADD_FAILURE() << "expected InputError";
  } catch (const rotlab::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("larger than 999 bytes"), std::string::npos) << e.what();
  }
  try {
    (void)readTextFile("/dev/zero", std::size_t{1} << 20);
    ADD_FAILURE() << "expected InputError";
  } catch (const rotlab::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("larger than 1 MiB"), std::string::npos) << e.what();
  }
  EXPECT_EQ(readTextFile("/dev/null"), "");
  writeFileAtomically(dir.path() / "nul.txt", std::string("ab\0cd", 5));
  EXPECT_THROW((void)readTextFile(dir.path() / "nul.txt"), rotlab::InputError);
  EXPECT_THROW((void)readTextFile(dir.path()), rotlab::InputError) << "a folder";
  try {
    (void)readTextFile(dir.path() / "absent.txt");
    ADD_FAILURE() << "expected IoError";
  } catch (const rotlab::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos) << e.what();
  }
}

TEST(SupportFiles, Names) {
  EXPECT_EQ(atomicTemporaryGlob("session.json"), ".session.json.tmp-*");
  EXPECT_EQ(lowerCaseExtension("lessons/Lecture.MD"), ".md");
  EXPECT_EQ(lowerCaseExtension("noext"), "");
}
