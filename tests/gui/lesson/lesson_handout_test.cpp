// The lesson handout (`rotlab-gui --export-lesson FILE --pdf FILE.pdf`, `rotlab lesson export
// --pdf`), run as a separate process and read back with poppler's tools: its pages (a title
// page, one or two steps a page, the answers at the end with --key), every step's title in
// order, page numbers, no speaker notes without --notes, the exercise's key (its numbers worked
// out here) only on the answer pages with --key, vector figures (no picture in the PDF); bad
// options and folders are refused with exit 2 and no file, a failing write leaves the old
// file and no temporary, and the lesson file is left as it was.
#include "lesson/lesson_export.hpp"
#include "../../common/sanitized_build.hpp"
#include "process_run.hpp"

#include <rotlab/lesson/lesson.hpp>

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <cmath>
#include <csignal>
#include <filesystem>

namespace {

using rotlab::test::ProcessRun;
using rotlab::test::runGui;
using rotlab::test::runProcess;

QString data(const char* name) { return QStringLiteral(ROTLAB_LESSON_TEST_DATA "/") + QString::fromLatin1(name); }

// Skips the calling test when a poppler tool is missing (poppler-utils, scripts/install-deps.sh).
#define REQUIRE_POPPLER()                                                                        \
  for (const char* tool : {"pdfinfo", "pdftotext", "pdfimages"})                                 \
    if (QStandardPaths::findExecutable(QString::fromLatin1(tool)).isEmpty())                     \
      GTEST_SKIP() << tool << " (poppler-utils) is not installed: the PDF cannot be read back";

int pageCount(const QString& pdf) {
  const ProcessRun r = runProcess(QStringLiteral("pdfinfo"), {pdf});
  const QRegularExpressionMatch m = QRegularExpression(QStringLiteral("^Pages:\\s+(\\d+)"),
                                                       QRegularExpression::MultilineOption).match(r.out);
  EXPECT_TRUE(m.hasMatch()) << r.out.toStdString() << r.err.toStdString();
  return m.hasMatch() ? m.captured(1).toInt() : -1;
}

/// The text of page `page` (1-based) as pdftotext reads it.
QString pageText(const QString& pdf, int page) {
  const QString n = QString::number(page);
  return runProcess(QStringLiteral("pdftotext"), {"-f", n, "-l", n, "-enc", "UTF-8", pdf, "-"}).out;
}

/// Every page's text, each run of white space (a wrapped line) read as one space and
/// ligatures as their letters (NFKC: U+FB01 is "fi"), as a PDF viewer's search reads them.
QStringList pageTexts(const QString& pdf) {
  QStringList pages;
  const int count = pageCount(pdf);
  for (int p = 1; p <= count; ++p) pages << pageText(pdf, p).normalized(QString::NormalizationForm_KC).simplified();
  return pages;
}

/// The lines of `pdfimages -list` after its two header lines: one per image in the PDF.
QStringList imagesIn(const QString& pdf) {
  QStringList lines = runProcess(QStringLiteral("pdfimages"), {"-list", pdf}).out.split('\n', Qt::SkipEmptyParts);
  return lines.mid(2);
}

std::vector<std::string> stepTitles(const QString& lesson) {
  std::vector<std::string> titles;
  for (const auto& step : rotlab::lesson::loadLesson(lesson.toStdString()).steps) titles.push_back(step.title);
  return titles;
}

// Every title appears on the step pages (the title page lists them too), in the lesson's order,
// and (steps_per_page > 0) on page 2 + (n - 1) / steps_per_page.
void expectTitlesInOrder(const QStringList& pages, const std::vector<std::string>& titles, int steps_per_page) {
  const QString steps_text = pages.mid(1).join('\n');
  qsizetype at = 0;
  for (std::size_t i = 0; i < titles.size(); ++i) {
    const QString title = QString::fromStdString(titles[i]).normalized(QString::NormalizationForm_KC).simplified();
    const qsizetype found = steps_text.indexOf(title, at);
    EXPECT_GE(found, 0) << "step " << i + 1 << " '" << titles[i] << "' missing or out of order";
    if (found >= 0) at = found + title.size();
    if (steps_per_page == 0) continue;
    const int page = 2 + static_cast<int>(i) / steps_per_page;  // 1-based
    EXPECT_TRUE(pages[page - 1].contains(title)) << "'" << titles[i] << "' not on page " << page;
  }
}

// Page numbers "k / N" on every page after the title page (pdftotext may drop the spaces).
void expectPageNumbers(const QStringList& pages) {
  const int count = static_cast<int>(pages.size());
  for (int k = 2; k <= count; ++k) {
    const QRegularExpression number(QStringLiteral("(^|\\s)%1 ?/ ?%2(\\s|$)").arg(k).arg(count));
    EXPECT_TRUE(pages[k - 1].contains(number)) << "page " << k << ":\n" << pages[k - 1].toStdString();
  }
}

// The key of handout_exercises.json:quat-50 (50 deg about x): q = (cos 25 deg, sin 25 deg, 0, 0),
// as the first four decimals of each non-zero component.
QStringList keyNumbers() {
  const double half = 25.0 * std::acos(-1.0) / 180.0;
  return {QString::number(std::cos(half), 'f', 6).left(6), QString::number(std::sin(half), 'f', 6).left(6)};
}

const QStringList kNotes = {QStringLiteral("QUOKKANOTE"), QStringLiteral("WOMBATNOTE")};

TEST(LessonHandout, OneStepPerPageWithoutNotesOrKeys) {
  REQUIRE_POPPLER();
  QTemporaryDir tmp;
  const QString pdf = tmp.filePath(QStringLiteral("handout.pdf"));
  const ProcessRun r = runGui({"--export-lesson", data("handout.md"), "--pdf", pdf});
  ASSERT_EQ(r.exit_code, 0) << r.err.toStdString();
  EXPECT_TRUE(r.out.contains(pdf)) << r.out.toStdString();
  EXPECT_EQ(QDir(tmp.path()).entryList(QDir::Files | QDir::Hidden), QStringList{QStringLiteral("handout.pdf")});
  const std::vector<std::string> titles = stepTitles(data("handout.md"));
  ASSERT_EQ(titles.size(), 4u);
  const QStringList pages = pageTexts(pdf);
  ASSERT_EQ(pages.size(), 1 + 4);  // the title page, then one page per step
  EXPECT_TRUE(pages[0].contains(QStringLiteral("Handout test lesson"))) << pages[0].toStdString();
  EXPECT_TRUE(pages[0].contains(QStringLiteral("4 steps"))) << pages[0].toStdString();
  expectTitlesInOrder(pages, titles, 1);
  expectPageNumbers(pages);
  // The text is text: the body's words, the try line and the exercise's question.
  EXPECT_TRUE(pages[1].contains(QStringLiteral("keeps"))) << pages[1].toStdString();
  EXPECT_TRUE(pages[1].contains(QStringLiteral("Turn the aircraft slowly"))) << pages[1].toStdString();
  EXPECT_TRUE(pages[3].contains(QStringLiteral("Question"))) << pages[3].toStdString();
  const QString all = pages.join('\n');
  for (const QString& note : kNotes) EXPECT_FALSE(all.contains(note)) << note.toStdString() << " without --notes";
  for (const QString& number : keyNumbers()) EXPECT_FALSE(all.contains(number)) << number.toStdString() << " without --key";
  EXPECT_FALSE(all.contains(QStringLiteral("Answers")));
  // The panes are vectors: the PDF holds no picture at all.
  EXPECT_TRUE(imagesIn(pdf).isEmpty()) << "the figures should be vectors, but the PDF holds pictures:\n"
                                       << imagesIn(pdf).join('\n').toStdString();
}

TEST(LessonHandout, TwoStepsPerPageWithNotesAndTheKeyAtTheEnd) {
  REQUIRE_POPPLER();
  QTemporaryDir tmp;
  const QString pdf = tmp.filePath(QStringLiteral("handout.pdf"));
  const ProcessRun r = runGui({"--export-lesson", data("handout.md"), "--pdf", pdf, "--per-page", "2", "--notes", "--key",
                            "--title", "Week 3 handout"});
  ASSERT_EQ(r.exit_code, 0) << r.err.toStdString();
  const QStringList pages = pageTexts(pdf);
  ASSERT_EQ(pages.size(), 1 + 2 + 1);  // the title page, two pages of two steps, one of answers
  EXPECT_TRUE(pages[0].contains(QStringLiteral("Week 3 handout"))) << pages[0].toStdString();
  expectTitlesInOrder(pages, stepTitles(data("handout.md")), 2);
  expectPageNumbers(pages);
  // Each note under its own step: on its page, after its step's title and before the next.
  const QString step_pages = pages.mid(1, 2).join('\n');
  const qsizetype alpha = step_pages.indexOf(QStringLiteral("Alpha turns")), beta = step_pages.indexOf(QStringLiteral("Beta is"));
  const qsizetype gamma = step_pages.indexOf(QStringLiteral("Gamma asks"));
  const qsizetype quokka = step_pages.indexOf(kNotes[0]), wombat = step_pages.indexOf(kNotes[1]);
  EXPECT_TRUE(alpha < quokka && quokka < beta) << step_pages.toStdString();
  EXPECT_TRUE(beta < wombat && wombat < gamma) << step_pages.toStdString();
  EXPECT_TRUE(step_pages.contains(QStringLiteral("Speaker notes")));
  // The key only on the answer page, never on the question's.
  for (int p = 0; p < 3; ++p)
    for (const QString& number : keyNumbers())
      EXPECT_FALSE(pages[p].contains(number)) << number.toStdString() << " on page " << p + 1 << ":\n" << pages[p].toStdString();
  EXPECT_TRUE(pages[3].contains(QStringLiteral("Answers"))) << pages[3].toStdString();
  EXPECT_TRUE(pages[3].contains(QStringLiteral("Gamma asks a question"))) << pages[3].toStdString();
  for (const QString& number : keyNumbers()) EXPECT_TRUE(pages[3].contains(number)) << number.toStdString() << "\n" << pages[3].toStdString();
}

// Through the CLI, PNGs and the handout together; the lesson file is read, never written.
TEST(LessonHandout, RotlabLessonExportWritesPngsAndThePdfAndLeavesTheLesson) {
#ifndef ROTLAB_CLI_EXE
  GTEST_SKIP() << "rotlab (the CLI) is not built";
#else
  REQUIRE_POPPLER();
  QTemporaryDir tmp;
  const QString lesson = tmp.filePath(QStringLiteral("handout.md"));
  ASSERT_TRUE(QFile::copy(data("handout.md"), lesson));
  ASSERT_TRUE(QFile::copy(data("handout_exercises.json"), tmp.filePath(QStringLiteral("handout_exercises.json"))));
  QFile::setPermissions(lesson, QFile::ReadOwner | QFile::WriteOwner);
  const auto digest = [](const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256) : QByteArray();
  };
  const QByteArray before = digest(lesson);
  const QDateTime modified = QFileInfo(lesson).lastModified();
  const QString pdf = tmp.filePath(QStringLiteral("out/handout.pdf"));
  ASSERT_TRUE(QDir().mkpath(tmp.filePath(QStringLiteral("out"))));
  const ProcessRun r = runProcess(QStringLiteral(ROTLAB_CLI_EXE), {"lesson", "export", lesson, "--out", tmp.filePath(QStringLiteral("png")),
                                                           "--size", "320x180", "--pdf", pdf, "--page-size", "letter"});
  ASSERT_EQ(r.exit_code, 0) << r.err.toStdString();
  EXPECT_EQ(QDir(tmp.filePath(QStringLiteral("png"))).entryList(QDir::Files).size(), 4);
  EXPECT_EQ(pageCount(pdf), 5);
  EXPECT_TRUE(runProcess(QStringLiteral("pdfinfo"), {pdf}).out.contains(QStringLiteral("612 x 792 pts"))) << "not letter paper";
  EXPECT_EQ(digest(lesson), before);
  EXPECT_EQ(QFileInfo(lesson).lastModified(), modified);
  const ProcessRun help = runProcess(QStringLiteral(ROTLAB_CLI_EXE), {"lesson", "export", "--help"});
  for (const char* option : {"--pdf", "--per-page", "--notes", "--key", "--title", "--page-size"})
    EXPECT_TRUE(help.out.contains(QString::fromLatin1(option))) << option << " not in --help";
#endif
}

TEST(LessonHandout, BadOptionsAndFoldersAreRefusedWithNoFile) {
  QTemporaryDir tmp;
  const QString missing = tmp.filePath(QStringLiteral("no/such/folder/handout.pdf"));
  const struct {
    QStringList args;
    QStringList must_mention;
  } cases[] = {
      {{"--export-lesson", data("handout.md"), "--pdf", tmp.path()}, {"--pdf", "is a folder"}},
      {{"--export-lesson", data("handout.md"), "--pdf", tmp.filePath("h.pdf"), "--per-page", "3"}, {"--per-page", "3"}},
      {{"--export-lesson", data("handout.md"), "--pdf", tmp.filePath("h.pdf"), "--page-size", "A3"}, {"--page-size", "A3"}},
      {{"--export-lesson", data("handout.md"), "--out", tmp.filePath("png"), "--key"}, {"--key", "--pdf"}},
      {{"--export-lesson", data("handout.md"), "--pdf", tmp.filePath("h.pdf"), "--size", "640x360"}, {"--size", "--out"}},
      {{"--export-lesson", data("handout.md")}, {"--out", "--pdf"}},
      {{"--lesson", data("handout.md"), "--pdf", tmp.filePath("h.pdf")}, {"--pdf", "--export-lesson"}},
  };
  for (const auto& c : cases) {
    const ProcessRun r = runGui(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args.join(' ').toStdString() << "\n" << r.err.toStdString();
    for (const QString& word : c.must_mention)
      EXPECT_TRUE(r.err.contains(word)) << c.args.join(' ').toStdString() << "\nmissing '" << word.toStdString()
                                        << "' in: " << r.err.toStdString();
  }
  // A folder that does not exist: the system's refusal (IoError, exit 1), found before rendering.
  const ProcessRun no_folder = runGui({"--export-lesson", data("handout.md"), "--pdf", missing});
  EXPECT_EQ(no_folder.exit_code, 1) << no_folder.err.toStdString();
  for (const QString& word : {QStringLiteral("--pdf"), missing, QStringLiteral("does not exist")})
    EXPECT_TRUE(no_folder.err.contains(word)) << word.toStdString() << " in: " << no_folder.err.toStdString();
  EXPECT_FALSE(QFileInfo::exists(missing));
  // --pdf naming the lesson itself: refused, the lesson as it was.
  const QString lesson = tmp.filePath(QStringLiteral("lesson.md"));
  ASSERT_TRUE(QFile::copy(data("small.md"), lesson));
  const ProcessRun self = runGui({"--export-lesson", lesson, "--pdf", lesson});
  EXPECT_EQ(self.exit_code, 2) << self.err.toStdString();
  EXPECT_TRUE(self.err.contains(QStringLiteral("lesson file itself"))) << self.err.toStdString();
  QFile copy(lesson), original(data("small.md"));
  ASSERT_TRUE(copy.open(QIODevice::ReadOnly) && original.open(QIODevice::ReadOnly));
  EXPECT_EQ(copy.readAll(), original.readAll());
  QFile::remove(lesson);
  const ProcessRun help = runGui({"--help"});
  for (const char* option : {"--pdf FILE.pdf", "--per-page 1|2", "--notes", "--key", "--title TEXT", "--page-size A4|letter"})
    EXPECT_TRUE(help.out.contains(QString::fromLatin1(option))) << option << " not in rotlab-gui --help";
#ifdef ROTLAB_CLI_EXE
  const ProcessRun cli = runProcess(QStringLiteral(ROTLAB_CLI_EXE),
                             {"lesson", "export", data("handout.md"), "--pdf", tmp.filePath("h.pdf"), "--per-page", "3"});
  EXPECT_EQ(cli.exit_code, 2) << cli.err.toStdString();
  EXPECT_TRUE(cli.err.contains(QStringLiteral("--per-page"))) << cli.err.toStdString();
#endif
  EXPECT_TRUE(QDir(tmp.path()).entryList(QDir::Files | QDir::Hidden).isEmpty())
      << QDir(tmp.path()).entryList(QDir::Files | QDir::Hidden).join(' ').toStdString();
}

// A folder that takes no files: refused before rendering, the handout already there untouched.
TEST(LessonHandout, AFolderThatTakesNoFilesIsRefused) {
  QTemporaryDir tmp;
  const QString read_only = tmp.filePath(QStringLiteral("read-only"));
  ASSERT_TRUE(QDir().mkpath(read_only));
  {
    QFile old(read_only + "/handout.pdf");
    ASSERT_TRUE(old.open(QIODevice::WriteOnly));
    old.write("last week's");
  }
  QFile::setPermissions(read_only, QFile::ReadOwner | QFile::ExeOwner);
  if (QFile probe(read_only + "/probe"); probe.open(QIODevice::WriteOnly)) {
    QFile::setPermissions(read_only, QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    GTEST_SKIP() << "running as a user who may write anywhere (root): the read-only folder is not checked";
  }
  const ProcessRun ro = runGui({"--export-lesson", data("handout.md"), "--pdf", read_only + "/handout.pdf"});
  EXPECT_EQ(ro.exit_code, 1) << ro.err.toStdString();  // the system refused (IoError)
  EXPECT_TRUE(ro.err.contains(read_only)) << ro.err.toStdString();
  EXPECT_EQ(QDir(read_only).entryList(QDir::Files | QDir::Hidden), QStringList{QStringLiteral("handout.pdf")});
  QFile old(read_only + "/handout.pdf");
  ASSERT_TRUE(old.open(QIODevice::ReadOnly));
  EXPECT_EQ(old.readAll(), QByteArray("last week's"));
  QFile::setPermissions(read_only, QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
}

// The layout counts a step's panes before it makes them: the same count.
// The disk says no while the PDF is written (a file size limit, SIGXFSZ ignored: writes fail
// with EFBIG): exit 1 naming the file and the reason, the previous handout untouched, no
// temporary file left.
TEST(LessonHandout, AWriteFailureLeavesTheOldHandoutAndNoTemporary) {
  QTemporaryDir tmp;
  const QString pdf = tmp.filePath(QStringLiteral("handout.pdf"));
  {
    QFile old(pdf);
    ASSERT_TRUE(old.open(QIODevice::WriteOnly));
    old.write("last week's");
  }
  QProcess p;
  p.setChildProcessModifier([] {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{64 * 1024, 64 * 1024};
    ::setrlimit(RLIMIT_FSIZE, &limit);
  });
  p.start(QStringLiteral(ROTLAB_GUI_EXE), {"--export-lesson", data("handout.md"), "--pdf", pdf});
  ASSERT_TRUE(p.waitForFinished(240000));
  const QString err = QString::fromLocal8Bit(p.readAllStandardError());
  EXPECT_EQ(p.exitStatus(), QProcess::NormalExit);
  EXPECT_EQ(p.exitCode(), 1) << err.toStdString();
  EXPECT_TRUE(err.contains(pdf)) << err.toStdString();
  EXPECT_TRUE(err.contains(QStringLiteral("File too large"))) << err.toStdString();
  EXPECT_EQ(QDir(tmp.path()).entryList(QDir::Files | QDir::Hidden), QStringList{QStringLiteral("handout.pdf")});
  QFile old(pdf);
  ASSERT_TRUE(old.open(QIODevice::ReadOnly));
  EXPECT_EQ(old.readAll(), QByteArray("last week's"));
}

TEST(LessonHandout, PaneCountIsTheScenesCount) {
  std::filesystem::path lecture = std::filesystem::path(ROTLAB_TEST_SOURCE_DIR) / "lessons" / "lecture.md";
  const rotlab::lesson::Lesson lesson = rotlab::lesson::loadLesson(lecture);
  for (const auto& step : lesson.steps)
    EXPECT_EQ(static_cast<std::size_t>(rotlab::ui::lessonStepPaneCount(step)), rotlab::ui::lessonStepScenes(step).size())
        << "step " << step.number;
}

TEST(LessonHandout, TheShippedLectureTwoStepsAPageWithItsKeys) {
  if (rotlab::test::kSanitizedBuild) GTEST_SKIP() << "the whole lecture is exported in the release build";
  REQUIRE_POPPLER();
  std::filesystem::path lecture = rotlab::lesson::shippedLessonPath(QCoreApplication::applicationDirPath().toStdString());
  if (lecture.empty()) lecture = std::filesystem::path(ROTLAB_TEST_SOURCE_DIR) / "lessons" / "lecture.md";
  const QString path = QString::fromStdString(lecture.string());
  const rotlab::lesson::Lesson lesson = rotlab::lesson::loadLesson(lecture);
  const int steps = static_cast<int>(lesson.steps.size());
  QTemporaryDir tmp;
  const QString pdf = tmp.filePath(QStringLiteral("lecture.pdf"));
  const ProcessRun r = runGui({"--export-lesson", path, "--pdf", pdf, "--per-page", "2", "--key"});
  ASSERT_EQ(r.exit_code, 0) << r.err.toStdString();
  const QStringList pages = pageTexts(pdf);
  // Two steps a page, but a step too long for half a page has one of its own.
  int step_pages = 0;
  while (1 + step_pages < pages.size() && !pages[1 + step_pages].startsWith(QStringLiteral("Answers"))) ++step_pages;
  EXPECT_GE(step_pages, (steps + 1) / 2);
  EXPECT_LE(step_pages, steps * 3 / 4) << "most steps of the lecture share a page";
  ASSERT_LT(1 + step_pages, pages.size()) << "no Answers page";
  expectTitlesInOrder(pages, stepTitles(path), 0);
  expectPageNumbers(pages);
  for (int p = 0; p <= step_pages; ++p) EXPECT_FALSE(pages[p].contains(QStringLiteral("Key:"))) << "page " << p + 1;
  int keyed = 0;
  for (int p = 1 + step_pages; p < pages.size(); ++p) keyed += static_cast<int>(pages[p].count(QStringLiteral("Key:")));
  int exercises = 0;
  for (const auto& step : lesson.steps) exercises += step.exercise ? 1 : 0;
  EXPECT_EQ(keyed, exercises);  // one key per exercise step, all on the answer pages
  const QString all = pages.join('\n');
  for (const auto& step : lesson.steps)
    if (!step.notes.empty()) {
      // A note's opening words (long enough to be its own), nowhere in the handout.
      const QString opening = QString::fromStdString(step.notes).left(40);
      EXPECT_FALSE(all.contains(opening)) << "step " << step.number << "'s notes are in the handout";
    }
}

}  // namespace
