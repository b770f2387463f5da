#pragma once
// Lessons: a lecture as a sequence of steps in a text file a teacher edits without
// recompiling. Standard C++ on rotlab::core and rotlab::exercise only (no Qt, no VTK), so the
// parser can be fuzzed and the CLI can check a lesson without a window.
//
// The file format, "rotlab lesson 1" (Markdown with a small header per step):
//
//   # Rotations in Computer Graphics            <- the lesson's title (optional, before step 1)
//
//   ---
//   title: The basic rotations                  <- every step starts with this header block
//   rotation: basic x 30 deg                    <- any key below is optional
//   sequence: ZXZ
//   ---
//   Markdown text of the step, with formulas in $...$ (inline) or $$...$$ (display).
//
// A header block is a line that is exactly `---`, then `key: value` lines, then `---`. The
// step's text runs to the next `---` line (so a step's text cannot contain a `---` line).
// The keys (each at most once per step):
//   title:      the step's title (required)
//   rotation:   the current rotation, in the library's text form (parseRotation), or
//               `basic x|y|z ANGLE` (degrees; `ANGLE rad` for radians), eq. (3)-(5)
//   sequence:   the Euler sequence of the Euler editor and gimbal pane (SciPy name, e.g. zyx, ZXZ)
//   keyframes:  rotations as for `rotation:`, separated by ";"  (at least two)
//   method:     slerp | nlerp | euler-lerp | matrix-lerp | squad | all  (all: compare on the sphere;
//               rotlab::parseMethodChoice)
//   play:       yes | no      (start the keyframe animation when the step opens; needs keyframes)
//   playhead:   u in [0, keys-1]  (where the animation stands when the step opens)
//   panes:      a comma list of aircraft, gimbal, axis, sphere  (the panes shown; default all;
//               rotlab::parsePane)
//   editors:    a comma list of euler, axis-angle, quaternion, matrix, text, keyframes, exercise,
//               conventions (rotlab::parseEditor)
//   matrix:     nine numbers row-major (a matrix under study, need not be a rotation: the step
//               shows its determinant and orthogonality error, eq. (1)-(2))
//   camera:     yes | no  (yes: a camera pane first, before the step's panes: a camera turned by
//               the current rotation, its frustum looking along its own -z, its up vector y;
//               for the camera's E(h, p, r) of eq. (7), where an aircraft would mislead)
//   exercise:   FILE:ID (relative to the lesson file; rotlab::exercise::loadExercise) or
//               `generate KIND SEED` (rotlab::exercise::generate): the question for the audience
//   try:        one line for the audience, shown boxed under the text ("Drag the pitch slider
//               to 90 deg and watch two rings line up")
//   notes:      speaker notes, shown to the presenter only (not in exports)
// A value may be put in double quotes ("Exercise: 80°"); they are removed.
// Unknown keys, a repeated key and bad values are errors naming the step (number and title),
// the key and the line.
//
// The text: paragraphs, `### heading`, `- ` bullet lists, `1. ` numbered lists, `> ` quotes, **bold**,
// *italic*, `code`, tables of `| a | b |` rows, and math. Math is a small TeX subset typeset
// as rich-text HTML (never shown as TeX source): Greek letters (\alpha ... \Omega), \cdot,
// \times, \pm, \le, \ge, \ne, \approx, \to, \infty, \circ, \sqrt{...}, \frac{a}{b}, \|,
// \langle \rangle, sub/superscripts (x_1, e^{i\theta}, R^T), \mathbf{...}, \text{...},
// \hat{...} and matrices \begin{pmatrix} a & b \\ c & d \end{pmatrix} (also bmatrix, vmatrix).
// Also: \mathrm \mathit \mathbb{R} (R N Z Q C H P) \operatorname{atan2} \textbf \textit, the
// functions \sin \cos \tan \arcsin \arccos \arctan \det \exp \log \ln \min \max ..., accents
// \bar \vec \tilde \dot \overline, \sqrt[n]{...}, \left( \right) (and \big...: sizes are
// ignored), spaces \, \; \quad \qquad, relations \in \notin \subset \mid \mapsto \Rightarrow
// \equiv \sim \perp ..., \{ \} \% \& \#, and the environments cases, matrix, Vmatrix, Bmatrix.
// Inline, \frac is a/b and a matrix (a b; c d); in $$display$$ math they are small tables.
// An unknown command is an error naming the step, the line and the command.

#include <rotlab/animation.hpp>
#include <rotlab/matrix.hpp>
#include <rotlab/rotation.hpp>
#include <rotlab/euler.hpp>
#include <rotlab/types.hpp>
#include <rotlab/views.hpp>
#include <rotlab/exercise/exercise.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rotlab::lesson {

/// A matrix under study (key `matrix:`) and what the library says about it.
struct StudiedMatrix {
  Mat3 matrix{1.0};
  double determinant = 1.0;
  double orthogonality_error = 0.0;  // max |(M^T M - I)_ij|, the figure the lecture shows
  MatrixClass matrix_class = MatrixClass::Rotation;  // classifyMatrix's verdict: SO(3), O(3) \ SO(3) or neither
};

struct Step {
  int number = 0;              // 1-based position in the lesson
  int line = 0;                // line of the header's first `---` in the file (for messages)
  std::string title;
  std::string text_markdown;   // the step's body as written
  std::string text_html;       // the body typeset (rich-text HTML that QTextDocument shows)

  std::optional<Rotation> rotation;
  std::optional<EulerSequence> sequence;
  std::vector<Rotation> keyframes;
  std::optional<MethodChoice> method;  // one method, or all compared
  bool play = false;
  std::optional<double> playhead_u;
  std::vector<rotlab::Pane> panes;     // empty: all four
  std::vector<rotlab::Editor> editors; // empty: leave the editors as they are
  std::optional<StudiedMatrix> matrix;
  bool camera = false;                 // a camera pane before the step's panes (key `camera:`)
  std::optional<exercise::Exercise> exercise;
  std::string try_text;                // "" if none (plain text, as written)
  std::string try_html;                // try_text typeset (inline Markdown and $math$, no <p>)
  std::string notes;                   // speaker notes, "" if none
};

struct Lesson {
  std::string title;                   // "" if the file has none
  std::filesystem::path source;        // the file it came from ("" when parsed from text)
  std::vector<Step> steps;             // at least one
};

/// Parses lesson text. `source` names the file in messages and is the base for relative
/// exercise files. Throws InputError: "lesson.md: step 3 (\"Quaternions\"), line 57, key
/// `rotation`: ..." for the first problem found. A lesson without any step is an error.
Lesson parseLesson(std::string_view text, const std::filesystem::path& source);
/// Reads (never modifies) and parses a file; throws InputError naming the file if unreadable.
Lesson loadLesson(const std::filesystem::path& path);

/// The math subset above as HTML (for a `$...$` body, without the dollars); `display` centres
/// it on its own line. Throws InputError naming the unknown command or unbalanced brace.
std::string mathToHtml(std::string_view tex, bool display = false);
/// The body text (Markdown subset with math) as HTML. Throws InputError with the line
/// (relative to the start of `markdown`, 1-based) of a math error.
std::string markdownToHtml(std::string_view markdown);

/// The lesson shipped with rotlab (the lecture in its order): looked up beside the executable
/// (`<prefix>/share/rotlab/lessons/lecture.md` from `<prefix>/bin`) and in the source tree's
/// `lessons/` for an uninstalled build. Empty if not found.
std::filesystem::path shippedLessonPath(const std::filesystem::path& executable_dir);

}  // namespace rotlab::lesson
