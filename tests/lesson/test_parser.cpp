// The lesson file parser: every key, and every malformed case with a message that names the
// step (number and title), the key and the line.
#include <rotlab/lesson/lesson.hpp>

#include <rotlab/angle.hpp>
#include <rotlab/matrix.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace {

using namespace rotlab;
using namespace rotlab::lesson;
namespace fs = std::filesystem;

const fs::path kExamples = ROTLAB_LESSON_EXAMPLES;  // examples/exercises of the source tree

/// The message of the InputError parseLesson throws (the test fails if none is thrown).
std::string errorOf(const std::string& text, const fs::path& source = "t.md") {
  try {
    parseLesson(text, source);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return {};
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

#define EXPECT_HAS(text, part) EXPECT_TRUE(contains(text, part)) << "\"" << (text) << "\" lacks \"" << (part) << "\""

TEST(LessonParser, EveryKey) {
  const std::string text =
      "# A lesson\n"
      "\n"
      "---\n"
      "title: All keys\n"
      "rotation: axis-angle 0,0,1 90\n"
      "sequence: yxz\n"
      "keyframes: identity; basic x 30; quat 0,1,0,0\n"
      "method: Matrix-Lerp\n"
      "play: yes\n"
      "playhead: 1.5\n"
      "panes: gimbal, sphere\n"
      "editors: euler, axis-angle, quaternion, matrix, text, keyframes, exercise\n"
      "matrix: 1,0,0, 0,1,0, 0,0,-1\n"
      "exercise: generate basic-rotation 7\n"
      "try: Drag **pitch** to $90^\\circ$\n"
      "notes: say it slowly\n"
      "---\n"
      "Some *text*.\n"
      "---\n"
      "title: \"Quoted: title\"\n"
      "---\n";
  const Lesson lesson = parseLesson(text, "x/t.md");
  EXPECT_EQ(lesson.title, "A lesson");
  ASSERT_EQ(lesson.steps.size(), 2u);
  const Step& s = lesson.steps[0];
  EXPECT_EQ(s.number, 1);
  EXPECT_EQ(s.line, 3);
  EXPECT_EQ(s.title, "All keys");
  ASSERT_TRUE(s.rotation.has_value());
  EXPECT_TRUE(s.rotation->isApprox(Rotation::fromAxisAngle({0, 0, 1}, degToRad(90)), 1e-12));
  ASSERT_TRUE(s.sequence.has_value());
  EXPECT_EQ(s.sequence->name(), "yxz");
  ASSERT_EQ(s.keyframes.size(), 3u);
  EXPECT_TRUE(s.keyframes[1].isApprox(Rotation::fromBasic(Axis::X, degToRad(30)), 1e-12));
  EXPECT_TRUE(s.keyframes[2].isApprox(Rotation::fromAxisAngle({1, 0, 0}, kPi), 1e-12));
  EXPECT_EQ((s.method ? keyword(*s.method) : std::string()), "matrix-lerp");
  EXPECT_TRUE(s.play);
  EXPECT_DOUBLE_EQ(s.playhead_u.value_or(-1), 1.5);
  EXPECT_EQ(s.panes, (std::vector<Pane>{Pane::Gimbal, Pane::Sphere}));
  EXPECT_EQ(s.editors.size(), 7u);
  EXPECT_EQ(s.editors.front(), Editor::Euler);
  EXPECT_EQ(s.editors.back(), Editor::Exercise);
  ASSERT_TRUE(s.matrix.has_value());
  EXPECT_DOUBLE_EQ(s.matrix->determinant, -1.0);
  EXPECT_DOUBLE_EQ(s.matrix->orthogonality_error, 0.0);
  EXPECT_EQ(s.matrix->matrix_class, MatrixClass::Reflection);
  ASSERT_TRUE(s.exercise.has_value());
  EXPECT_EQ(s.exercise->kind(), exercise::Kind::BasicRotation);
  EXPECT_EQ(s.try_text, "Drag **pitch** to $90^\\circ$");
  EXPECT_EQ(s.try_html, "Drag <b>pitch</b> to 90°");
  EXPECT_EQ(s.notes, "say it slowly");
  EXPECT_EQ(s.text_markdown, "Some *text*.");
  EXPECT_EQ(s.text_html, "<p>Some <i>text</i>.</p>\n");
  EXPECT_EQ(lesson.steps[1].title, "Quoted: title");
  EXPECT_EQ(lesson.steps[1].line, 19);
  EXPECT_TRUE(lesson.steps[1].keyframes.empty());
  EXPECT_FALSE(lesson.steps[1].rotation.has_value());
  EXPECT_TRUE(lesson.steps[1].panes.empty());
}

TEST(LessonParser, BasicRotationWordsAndRadians) {
  const Lesson l = parseLesson("---\ntitle: b\nrotation: basic Z 0.5 rad\nkeyframes: basic y -45 deg; basic x 1\n---\n", "");
  EXPECT_TRUE(l.steps[0].rotation->isApprox(Rotation::fromBasic(Axis::Z, 0.5), 1e-15));
  EXPECT_TRUE(l.steps[0].keyframes[0].isApprox(Rotation::fromBasic(Axis::Y, degToRad(-45)), 1e-15));
  EXPECT_HAS(errorOf("---\ntitle: b\nrotation: basic w 30\n---\n"), "'w' is not an axis");
  EXPECT_HAS(errorOf("---\ntitle: b\nrotation: basic x\n---\n"), "needs an axis and an angle");
  EXPECT_HAS(errorOf("---\ntitle: b\nrotation: basic x 30 grad\n---\n"), "'grad'");
}

TEST(LessonParser, StudiedMatrixAgainstItsDefinition) {
  // A shear: det 1 but not orthogonal. M^T M - I computed here by hand: M = [[1,a,0],[0,1,0],[0,0,1]]
  // gives M^T M = [[1,a,0],[a,1+a^2,0],[0,0,1]], so the largest entry of M^T M - I is max(a, a^2).
  const double a = 0.5;
  const Lesson l = parseLesson("---\ntitle: s\nmatrix: 1 0.5 0 0 1 0 0 0 1\n---\n", "");
  const StudiedMatrix& m = *l.steps[0].matrix;
  EXPECT_DOUBLE_EQ(m.determinant, 1.0);
  EXPECT_DOUBLE_EQ(m.orthogonality_error, std::max(a, a * a));
  EXPECT_EQ(m.matrix_class, MatrixClass::NotOrthogonal);
  EXPECT_DOUBLE_EQ(at(m.matrix, 0, 1), 0.5);  // row-major as written
  EXPECT_DOUBLE_EQ(at(m.matrix, 1, 0), 0.0);
  const Lesson r = parseLesson("---\ntitle: r\nmatrix: 0,-1,0, 1,0,0, 0,0,1\n---\n", "");
  EXPECT_EQ(r.steps[0].matrix->matrix_class, MatrixClass::Rotation);
}

TEST(LessonParser, ExerciseFromAFileRelativeToTheLesson) {
  // A lesson in a folder beside examples/: ../exercises/lecture.json:ID from examples/lessons.
  const fs::path dir = fs::temp_directory_path() / ("rotlab-lesson-test-" + std::to_string(::getpid()));
  fs::create_directories(dir / "lessons");
  fs::create_directories(dir / "examples" / "exercises");
  fs::copy_file(kExamples / "lecture.json", dir / "examples" / "exercises" / "lecture.json",
                fs::copy_options::overwrite_existing);
  const fs::path lesson_file = dir / "lessons" / "l.md";
  {
    std::ofstream out(lesson_file);
    out << "---\ntitle: e\nexercise: ../examples/exercises/lecture.json:euler-80\n---\n";
  }
  const Lesson l = loadLesson(lesson_file);
  ASSERT_TRUE(l.steps[0].exercise.has_value());
  EXPECT_EQ(l.steps[0].exercise->id, "euler-80");
  EXPECT_EQ(l.source, lesson_file);
  const std::string missing = errorOf("---\ntitle: e\nexercise: ../nowhere.json:x\n---\n", dir / "lessons" / "m.md");
  EXPECT_HAS(missing, "step 1 (\"e\"), line 3, key `exercise`");
  EXPECT_HAS(missing, "does not exist");
  const std::string bad_id =
      errorOf("---\ntitle: e\nexercise: ../examples/exercises/lecture.json:nope\n---\n", dir / "lessons" / "m.md");
  EXPECT_HAS(bad_id, "key `exercise`");
  EXPECT_HAS(bad_id, "nope");
  fs::remove_all(dir);
}

TEST(LessonParser, GeneratedExerciseIsReproducible) {
  const Lesson a = parseLesson("---\ntitle: g\nexercise: generate axis-angle-to-euler 42\n---\n", "");
  const exercise::Exercise b = exercise::generate(exercise::Kind::AxisAngleToEuler, 42);
  EXPECT_DOUBLE_EQ(a.steps[0].exercise->as<exercise::AxisAngleToEuler>().angle_rad, b.as<exercise::AxisAngleToEuler>().angle_rad);
  EXPECT_EQ(a.steps[0].exercise->as<exercise::AxisAngleToEuler>().axis, b.as<exercise::AxisAngleToEuler>().axis);
  EXPECT_HAS(errorOf("---\ntitle: g\nexercise: generate nokind 1\n---\n"), "key `exercise`");
  EXPECT_HAS(errorOf("---\ntitle: g\nexercise: generate slerp -1\n---\n"), "'-1' is not a seed");
  EXPECT_HAS(errorOf("---\ntitle: g\nexercise: generate slerp\n---\n"), "needs a kind and a seed");
}

// ---- malformed files: each message names what it must ---------------------------------------

TEST(LessonErrors, EmptyFileAndNoStep) {
  EXPECT_HAS(errorOf(""), "t.md: line 1: the lesson has no step");
  EXPECT_HAS(errorOf("# Only a title\n\n"), "has no step");
}

TEST(LessonErrors, TextBeforeTheFirstStep) {
  const std::string e = errorOf("# T\nstray words\n---\ntitle: a\n---\n");
  EXPECT_HAS(e, "t.md: line 2: text before the first step");
}

TEST(LessonErrors, MissingTitle) {
  const std::string e = errorOf("---\ntitle: one\n---\n---\nrotation: identity\n---\n");
  EXPECT_HAS(e, "t.md: step 2 (untitled), line 4, key `title`");
  EXPECT_HAS(e, "no `title:`");
}

TEST(LessonErrors, UnclosedHeader) {
  EXPECT_HAS(errorOf("---\ntitle: open\nrotation: identity\n"), "step 1 (\"open\"), line 1: the header opened by `---` is not closed");
}

TEST(LessonErrors, UnknownKey) {
  const std::string e = errorOf("---\ntitle: One\n---\ntext\n---\ntitle: Two\ncolour: red\n---\n");
  EXPECT_HAS(e, "t.md: step 2 (\"Two\"), line 7, key `colour`: unknown key");
}

TEST(LessonErrors, NotAKeyValueLine) {
  EXPECT_HAS(errorOf("---\ntitle: x\njust words\n---\n"), "step 1 (\"x\"), line 3: 'just words' is not a `key: value` line");
}

TEST(LessonErrors, RepeatedKey) {
  const std::string e = errorOf("---\ntitle: Rep\nplay: no\nplay: yes\n---\n");
  EXPECT_HAS(e, "step 1 (\"Rep\"), line 4, key `play`: given twice (first at line 3)");
}

TEST(LessonErrors, BadRotation) {
  const std::string e = errorOf("---\ntitle: Quaternions\nrotation: quat 1,2,3\n---\n");
  EXPECT_HAS(e, "t.md: step 1 (\"Quaternions\"), line 3, key `rotation`: ");
  EXPECT_HAS(e, "4 numbers");
  EXPECT_HAS(errorOf("---\ntitle: K\nkeyframes: identity; quat 0,0,0,0\n---\n"), "key `keyframes`: keyframe 2:");
  EXPECT_HAS(errorOf("---\ntitle: K\nkeyframes: identity;; identity\n---\n"), "keyframe 2 is empty");
  EXPECT_HAS(errorOf("---\ntitle: K\nkeyframes: identity\n---\n"), "at least two");
  EXPECT_HAS(errorOf("---\ntitle: K\nsequence: xxz\n---\n"), "line 3, key `sequence`");
  EXPECT_HAS(errorOf("---\ntitle: K\nrotation:\n---\n"), "key `rotation`: has no value");
}

TEST(LessonErrors, BadMatrixCount) {
  const std::string e = errorOf("---\ntitle: M\n\nmatrix: 1,0,0,0,1,0,0,0\n---\n");
  EXPECT_HAS(e, "step 1 (\"M\"), line 4, key `matrix`");
  EXPECT_HAS(e, "nine numbers");
  EXPECT_HAS(errorOf("---\ntitle: M\nmatrix: 1e300,0,0,0,1,0,0,0,1\n---\n"), "too large");
}

TEST(LessonErrors, NaNAndInfinity) {
  EXPECT_HAS(errorOf("---\ntitle: N\nmatrix: 1,0,0,0,nan,0,0,0,1\n---\n"), "key `matrix`: 'nan' is NaN");
  EXPECT_HAS(errorOf("---\ntitle: N\nrotation: axis-angle 0,0,1 nan\n---\n"), "key `rotation`");
  const std::string e = errorOf("---\ntitle: N\nkeyframes: identity; basic x 1\nplayhead: inf\n---\n");
  EXPECT_HAS(e, "key `playhead`");
  EXPECT_HAS(e, "infinite");
}

TEST(LessonErrors, PlayheadOutOfRange) {
  const std::string e = errorOf("---\ntitle: P\nplayhead: 2.5\nkeyframes: identity; basic x 30; basic x 60\n---\n");
  EXPECT_HAS(e, "step 1 (\"P\"), line 3, key `playhead`: 2.5 is outside [0, 2]");
  EXPECT_HAS(errorOf("---\ntitle: P\nkeyframes: identity; basic x 30\nplayhead: -0.1\n---\n"), "outside [0, 1]");
  EXPECT_HAS(errorOf("---\ntitle: P\nplayhead: 0\n---\n"), "key `playhead`: `playhead:` needs `keyframes:`");
}

TEST(LessonErrors, PlayWithoutKeyframes) {
  const std::string e = errorOf("---\ntitle: Play\nrotation: identity\nplay: yes\n---\n");
  EXPECT_HAS(e, "step 1 (\"Play\"), line 4, key `play`: `play: yes` needs `keyframes:`");
  EXPECT_HAS(errorOf("---\ntitle: Play\nplay: maybe\n---\n"), "'maybe'; expected yes or no");
}

TEST(LessonErrors, UnknownPaneOrEditorWord) {
  const std::string e = errorOf("---\ntitle: Panes\npanes: aircraft, teapot\n---\n");
  EXPECT_HAS(e, "step 1 (\"Panes\"), line 3, key `panes`: 'teapot' is not a pane");
  EXPECT_HAS(e, "aircraft, gimbal, axis, sphere");
  EXPECT_HAS(errorOf("---\ntitle: E\neditors: euler, slider\n---\n"), "key `editors`: 'slider' is not an editor");
  EXPECT_HAS(errorOf("---\ntitle: E\npanes: axis, axis\n---\n"), "listed twice");
  EXPECT_HAS(errorOf("---\ntitle: E\npanes: axis,\n---\n"), "an empty entry");
  EXPECT_HAS(errorOf("---\ntitle: E\nmethod: cubic\n---\n"), "key `method`: 'cubic' is not a method");
}

TEST(LessonErrors, MathErrorsNameTheLineOfTheFile) {
  // Line 5 of the file is the text's second line.
  const std::string e = errorOf("---\ntitle: TeX\n---\nfirst line\nsecond $\\foo{x}$ line\n");
  EXPECT_HAS(e, "step 1 (\"TeX\"), line 5: ");
  EXPECT_HAS(e, "unknown TeX command \\foo");
  const std::string brace = errorOf("---\ntitle: Brace\n---\n\n\n$$\\frac{1}{2$$\n");
  EXPECT_HAS(brace, "step 1 (\"Brace\"), line 6: ");
  EXPECT_HAS(brace, "unbalanced brace");
  const std::string deep = errorOf("---\ntitle: Deep\n---\n$" + std::string(200, '{') + "x" + std::string(200, '}') + "$\n");
  EXPECT_HAS(deep, "step 1 (\"Deep\"), line 4: ");
  EXPECT_HAS(deep, "nested too deeply");
  EXPECT_HAS(errorOf("---\ntitle: T\ntry: see $\\bogus$\n---\n"), "line 3, key `try`: ");
}

TEST(LessonErrors, LongTitleIsCutInMessages) {
  const std::string title(300, 'x');
  const std::string e = errorOf("---\ntitle: " + title + "\nplay: x\n---\n");
  EXPECT_HAS(e, "step 1 (\"" + std::string(60, 'x') + "...\")");
}

TEST(LessonErrors, NotUtf8) {
  EXPECT_HAS(errorOf("---\ntitle: ok\n---\nbad \xff byte\n"), "t.md: line 4: not UTF-8");
  EXPECT_HAS(errorOf("---\ntitle: ok\n---\noverlong \xc0\xaf\n"), "line 4: not UTF-8");
}

TEST(LessonFormat, ByteOrderMarkIsNotText) {
  // Windows Notepad starts UTF-8 files with EF BB BF.
  const Lesson l = parseLesson("\xEF\xBB\xBF# Title\n\n---\ntitle: one\n---\nText.\n", "t.md");
  EXPECT_EQ(l.title, "Title");
  ASSERT_EQ(l.steps.size(), 1u);
  EXPECT_EQ(l.steps[0].title, "one");
}

TEST(LessonErrors, DashRuleInTheTextSaysItOpensAHeader) {
  // A Markdown rule `---` inside a step's text opens a new header: the message says so.
  EXPECT_HAS(errorOf("---\ntitle: a\n---\nabove\n\n---\n\nbelow\n"), "a step's text cannot contain one");
  EXPECT_HAS(errorOf("---\ntitle: a\n---\nabove\n---\nbelow the rule\n---\nmore\n"), "a step's text cannot contain one");
}

TEST(LessonErrors, UnreadableFile) {
  try {
    loadLesson("/nonexistent/dir/lesson.md");
    FAIL() << "no error";
  } catch (const IoError& e) {  // the system cannot open it
    EXPECT_HAS(std::string(e.what()), "/nonexistent/dir/lesson.md");
  }
  try {
    loadLesson(fs::temp_directory_path());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_HAS(std::string(e.what()), "is a folder");
  }
  // A device that never ends is refused at the size limit instead of filling the memory.
  try {
    loadLesson("/dev/zero");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_HAS(std::string(e.what()), "/dev/zero");
    EXPECT_HAS(std::string(e.what()), "larger than 64 MiB");
  }
}

TEST(LessonNames, PanesAndEditorsRoundTrip) {
  for (Pane p : {Pane::Aircraft, Pane::Gimbal, Pane::Axis, Pane::Sphere}) {
    const Lesson l = parseLesson("---\ntitle: p\npanes: " + keyword(p) + "\n---\n", "");
    EXPECT_EQ(l.steps[0].panes.at(0), p);
  }
  for (Editor e : {Editor::Euler, Editor::AxisAngle, Editor::Quaternion, Editor::Matrix, Editor::Text,
                   Editor::Keyframes, Editor::Exercise}) {
    const Lesson l = parseLesson("---\ntitle: e\neditors: " + keyword(e) + "\n---\n", "");
    EXPECT_EQ(l.steps[0].editors.at(0), e);
  }
}

TEST(LessonParser, CrlfLineEndings) {
  const Lesson l = parseLesson("---\r\ntitle: Windows\r\nplay: no\r\n---\r\nText\r\n", "");
  EXPECT_EQ(l.steps[0].title, "Windows");
  EXPECT_EQ(l.steps[0].text_html, "<p>Text</p>\n");
}

}  // namespace
