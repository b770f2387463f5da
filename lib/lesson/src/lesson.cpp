// Lesson files (lesson.hpp): the step headers, their values (through the library's own parsers
// and checks), and the file's location rules. Every problem names the step, the key and the
// line; nothing is looked up on the network, nothing is written.
#include "markup.hpp"

#include <rotlab/lesson/lesson.hpp>

#include <rotlab/angle.hpp>
#include <rotlab/exercise/io.hpp>
#include <rotlab/support/files.hpp>
#include <rotlab/matrix.hpp>
#include <rotlab/support/text.hpp>
#include <rotlab/text_form.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#ifndef ROTLAB_SOURCE_DIR
#define ROTLAB_SOURCE_DIR ""
#endif

namespace rotlab::lesson {
namespace {

namespace fs = std::filesystem;
using detail::MarkupError;

constexpr std::size_t kMaxKeyframes = 1000;
constexpr std::size_t kMaxTitleInMessage = 60;

/// Quoted for a message: control characters dropped, long text cut.
std::string quoteForMessage(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out += c;
  }
  if (out.size() > kMaxTitleInMessage) {
    out.resize(kMaxTitleInMessage);
    while (!out.empty() && (static_cast<unsigned char>(out.back()) & 0xC0) == 0x80) out.pop_back();
    if (!out.empty() && static_cast<unsigned char>(out.back()) >= 0xC0) out.pop_back();
    out += "...";
  }
  return "\"" + out + "\"";
}

struct Context {
  std::string source;  // name in messages
  fs::path base_dir;   // for relative exercise files
};

[[noreturn]] void failAt(const Context& ctx, const Step* step, int line, const std::string& key,
                         const std::string& message) {
  std::string where = ctx.source + ": ";
  if (step != nullptr) {
    where += "step " + std::to_string(step->number) + " (" +
             (step->title.empty() ? std::string("untitled") : quoteForMessage(step->title)) + "), ";
  }
  where += "line " + std::to_string(line);
  if (!key.empty()) where += ", key `" + key + "`";
  throw InputError(where + ": " + message);
}

/// `basic x 30`, `basic y -45 deg`, `basic z 0.5 rad`, else the library's text form.
Rotation parseRotationValue(std::string_view text) {
  const std::string_view t = support::trim(text);
  if (support::toLower(t.substr(0, 6)) == "basic " || support::toLower(t) == "basic") {
    std::istringstream words{std::string(t.substr(5))};
    std::string axis_word, angle_word, unit_word, extra;
    words >> axis_word >> angle_word >> unit_word >> extra;
    if (axis_word.empty() || angle_word.empty())
      throw InputError("`basic` needs an axis and an angle, e.g. `basic x 30` (degrees) or `basic z 0.5 rad`");
    const std::string axis = support::toLower(axis_word);
    if (axis != "x" && axis != "y" && axis != "z")
      throw InputError("'" + axis_word + "' is not an axis; expected x, y or z after `basic`");
    const double value = parseNumber(angle_word, "the angle of `basic`");
    const std::string unit = support::toLower(unit_word);
    if (!unit.empty() && unit != "deg" && unit != "rad")
      throw InputError("'" + unit_word + "' after the angle of `basic`; expected deg, rad or nothing (degrees)");
    if (!extra.empty()) throw InputError("'" + extra + "' after `basic " + axis_word + " " + angle_word + " " + unit_word + "`");
    const Axis a = axis == "x" ? Axis::X : axis == "y" ? Axis::Y : Axis::Z;
    return Rotation::fromBasic(a, unit == "rad" ? value : degToRad(value));
  }
  return parseRotation(t).rotation;
}

std::vector<std::string_view> splitList(std::string_view text, char separator) {
  std::vector<std::string_view> items;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(separator, start);
    items.push_back(support::trim(text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start)));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return items;
}

/// A comma list of words, each parsed by `parse` (which throws InputError for an unknown
/// word); `known` lists the words for the message about an empty entry.
template <typename Enum, typename Parse>
std::vector<Enum> parseWordList(std::string_view value, Parse parse, const std::string& known, const std::string& what) {
  std::vector<Enum> result;
  for (std::string_view item : splitList(value, ',')) {
    if (item.empty()) throw InputError("an empty entry in the comma list; expected " + what + " words: " + known);
    const Enum e = parse(support::toLower(item));
    if (std::find(result.begin(), result.end(), e) != result.end())
      throw InputError("'" + std::string(item) + "' is listed twice");
    result.push_back(e);
  }
  return result;
}

StudiedMatrix studyMatrix(std::string_view value) {
  const std::vector<double> v = parseNumberList(value, 9, "`matrix:` needs nine numbers r11,r12,...,r33 (row-major)");
  std::array<double, 9> rows{};
  double largest = 0.0;
  for (std::size_t k = 0; k < 9; ++k) {
    rows[k] = v[k];
    largest = std::max(largest, std::abs(v[k]));
  }
  // Entries beyond this make M^T M overflow; no lecture matrix comes near it.
  if (largest > 1e100)
    throw InputError("an entry of " + formatNumberExact(largest) + " is too large for a matrix under study (at most 1e100)");
  StudiedMatrix studied;
  studied.matrix = matrixFromRows(rows);
  const MatrixClassification c = classifyMatrix(studied.matrix);
  studied.determinant = c.determinant;
  studied.matrix_class = c.matrix_class;
  // The figure the step shows, as the lecture writes eq. (1): max |(M^T M - I)_ij|.
  const Mat3 gram = glm::transpose(studied.matrix) * studied.matrix;
  double error = 0.0;
  for (int r = 0; r < 3; ++r)
    for (int col = 0; col < 3; ++col) error = std::max(error, std::abs(at(gram, r, col) - (r == col ? 1.0 : 0.0)));
  studied.orthogonality_error = error;
  return studied;
}

exercise::Exercise parseExerciseValue(std::string_view value, const fs::path& base_dir) {
  const std::string v(support::trim(value));
  if (support::toLower(v.substr(0, 9)) == "generate " || support::toLower(v) == "generate") {
    std::istringstream words{v.substr(8)};
    std::string kind_word, seed_word, extra;
    words >> kind_word >> seed_word >> extra;
    if (kind_word.empty() || seed_word.empty())
      throw InputError("`generate` needs a kind and a seed, e.g. `generate axis-angle-to-euler 7` (kinds: " +
                       exercise::kindNameList() + ")");
    if (!extra.empty()) throw InputError("'" + extra + "' after `generate KIND SEED`");
    const exercise::Kind kind = exercise::parseKind(kind_word);
    std::uint64_t seed = 0;
    const char* end = seed_word.data() + seed_word.size();
    const auto [ptr, ec] = std::from_chars(seed_word.data(), end, seed);
    const bool digits = std::all_of(seed_word.begin(), seed_word.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (!digits || ec != std::errc() || ptr != end)
      throw InputError("'" + seed_word + "' is not a seed; expected an unsigned integer 0 ... 18446744073709551615");
    return exercise::generate(kind, seed, "generated-" + exercise::kindName(kind) + "-" + seed_word);
  }
  // FILE:ID or FILE, the file relative to the lesson's folder.
  std::string file = v, id;
  const std::size_t colon = v.rfind(':');
  if (colon != std::string::npos && colon > 0) {
    file = v.substr(0, colon);
    id = v.substr(colon + 1);
    if (support::trim(id).empty()) throw InputError("'" + v + "' ends with `:` but no exercise id; expected FILE:ID");
  }
  fs::path path(file);
  if (path.is_relative()) path = base_dir / path;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw InputError("the exercise file " + path.lexically_normal().string() + " does not exist (`exercise:` takes " +
                     "FILE:ID relative to the lesson's folder, or `generate KIND SEED`)");
  const exercise::Exercise e = exercise::loadExercise(id.empty() ? path.string() : path.string() + ":" + id);
  exercise::validate(e);
  return e;
}

void setKey(const Context& ctx, Step& step, int line, const std::string& key, std::string_view value,
            std::vector<std::string>& seen, std::vector<int>& seen_lines) {
  if (const auto it = std::find(seen.begin(), seen.end(), key); it != seen.end())
    failAt(ctx, &step, line, key, "given twice (first at line " +
                                      std::to_string(seen_lines[static_cast<std::size_t>(it - seen.begin())]) +
                                      "); each key at most once per step");
  seen.push_back(key);
  seen_lines.push_back(line);
  std::string v(support::trim(value));
  // A value may be quoted ("Exercise: 80°"), as in YAML; the quotes are not part of it.
  if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = std::string(support::trim(std::string_view(v).substr(1, v.size() - 2)));
  if (v.empty() && key != "notes" && key != "try")
    failAt(ctx, &step, line, key, "has no value");
  try {
    if (key == "title") {
      step.title = v;
    } else if (key == "rotation") {
      step.rotation = parseRotationValue(v);
    } else if (key == "sequence") {
      step.sequence = EulerSequence::parse(v);
    } else if (key == "keyframes") {
      const auto items = splitList(v, ';');
      if (items.size() > kMaxKeyframes)
        throw InputError("more than " + std::to_string(kMaxKeyframes) + " keyframes");
      for (std::size_t k = 0; k < items.size(); ++k) {
        if (items[k].empty())
          throw InputError("keyframe " + std::to_string(k + 1) + " is empty (rotations are separated by `;`)");
        try {
          step.keyframes.push_back(parseRotationValue(items[k]));
        } catch (const InputError& e) {
          throw InputError("keyframe " + std::to_string(k + 1) + ": " + e.what());
        }
      }
      if (step.keyframes.size() < 2)
        throw InputError("needs at least two rotations separated by `;` (an animation runs between keyframes)");
    } else if (key == "method") {
      step.method = parseMethodChoice(support::toLower(v));
    } else if (key == "play") {
      const std::string w = support::toLower(v);
      if (w != "yes" && w != "no") throw InputError("'" + v.substr(0, 40) + "'; expected yes or no");
      step.play = w == "yes";
    } else if (key == "camera") {
      const std::string w = support::toLower(v);
      if (w != "yes" && w != "no") throw InputError("'" + v.substr(0, 40) + "'; expected yes or no");
      step.camera = w == "yes";
    } else if (key == "playhead") {
      step.playhead_u = parseNumber(v, "the playhead u (a number from 0 to the number of keyframes - 1)");
    } else if (key == "panes") {
      step.panes = parseWordList<Pane>(v, parsePane, paneKeywordList(), "pane");
    } else if (key == "editors") {
      step.editors = parseWordList<Editor>(v, parseEditor, editorKeywordList(), "editor");
    } else if (key == "matrix") {
      step.matrix = studyMatrix(v);
    } else if (key == "exercise") {
      step.exercise = parseExerciseValue(v, ctx.base_dir);
    } else if (key == "try") {
      step.try_text = v;
      step.try_html = detail::inlineMarkdownToHtml(v);
    } else if (key == "notes") {
      step.notes = v;
    } else {
      failAt(ctx, &step, line, key,
             "unknown key; expected title, rotation, sequence, keyframes, method, play, playhead, panes, editors, "
             "matrix, camera, exercise, try or notes");
    }
  } catch (const MarkupError& e) {
    failAt(ctx, &step, line, key, e.what());
  } catch (const InputError& e) {
    const std::string message = e.what();
    if (message.rfind(ctx.source + ": ", 0) == 0) throw;  // already placed (failAt above)
    failAt(ctx, &step, line, key, message);
  }
}

bool isHeaderRule(std::string_view line) { return support::trim(line) == "---"; }

}  // namespace

Lesson parseLesson(std::string_view text, const fs::path& source) {
  Context ctx;
  ctx.source = source.empty() ? std::string("lesson") : source.string();
  ctx.base_dir = source.empty() ? fs::path(".") : source.parent_path();
  if (ctx.base_dir.empty()) ctx.base_dir = ".";
  // Windows editors (Notepad) start UTF-8 files with a byte order mark: not text of the lesson.
  constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";
  if (text.substr(0, kUtf8Bom.size()) == kUtf8Bom) text.remove_prefix(kUtf8Bom.size());
  if (const int bad = support::firstInvalidUtf8Line(text); bad > 0)
    failAt(ctx, nullptr, bad, "", "not UTF-8 text (save the lesson as UTF-8)");

  std::vector<std::string_view> lines;
  for (std::size_t start = 0; start <= text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    lines.push_back(text.substr(start, end - start));
    if (end == text.size()) break;
    start = end + 1;
  }

  Lesson lesson;
  lesson.source = source;
  std::size_t i = 0;
  // Before step 1: blank lines and at most one `# title`.
  for (; i < lines.size() && !isHeaderRule(lines[i]); ++i) {
    const std::string_view t = support::trim(lines[i]);
    if (t.empty()) continue;
    const int line = static_cast<int>(i) + 1;
    if (t.size() >= 2 && t[0] == '#' && t[1] == ' ' && lesson.title.empty()) {
      lesson.title = std::string(support::trim(t.substr(2)));
      continue;
    }
    failAt(ctx, nullptr, line, "",
           "text before the first step; a lesson starts with an optional `# Title` line, then each step with a "
           "`---` header (`---`, `title: ...`, `---`)");
  }
  if (i >= lines.size())
    failAt(ctx, nullptr, static_cast<int>(lines.size()), "",
           "the lesson has no step; each step starts with a header: a `---` line, `title: ...`, then `---`");

  while (i < lines.size()) {
    Step step;
    step.number = static_cast<int>(lesson.steps.size()) + 1;
    step.line = static_cast<int>(i) + 1;
    std::vector<std::string> seen;
    std::vector<int> seen_lines;
    // Find the title first, so every message about this step can name it.
    std::size_t close = i + 1;
    while (close < lines.size() && !isHeaderRule(lines[close])) ++close;
    for (std::size_t k = i + 1; k < close; ++k) {
      const std::string_view t = support::trim(lines[k]);
      if (t.substr(0, 6) == "title:") {
        step.title = std::string(support::trim(t.substr(6)));
        if (step.title.size() >= 2 && step.title.front() == '"' && step.title.back() == '"')
          step.title = step.title.substr(1, step.title.size() - 2);
        break;
      }
    }
    if (close >= lines.size())
      failAt(ctx, &step, step.line, "", "the header opened by `---` is not closed by a `---` line (a `---` line always opens a step's "
             "header: a step's text cannot contain one)");
    int play_line = 0, playhead_line = 0;
    for (std::size_t k = i + 1; k < close; ++k) {
      const int line = static_cast<int>(k) + 1;
      const std::string_view t = support::trim(lines[k]);
      if (t.empty()) continue;
      const std::size_t colon = t.find(':');
      if (colon == std::string_view::npos || colon == 0)
        failAt(ctx, &step, line, "",
               "'" + std::string(t.substr(0, 40)) + "' is not a `key: value` line (did a step's text start without "
               "the closing `---` of its header? A `---` line always opens a step's header: a step's text "
               "cannot contain one)");
      const std::string key = support::toLower(support::trim(t.substr(0, colon)));
      if (key == "play") play_line = line;
      if (key == "playhead") playhead_line = line;
      setKey(ctx, step, line, key, t.substr(colon + 1), seen, seen_lines);
    }
    if (std::find(seen.begin(), seen.end(), "title") == seen.end())
      failAt(ctx, &step, step.line, "title", "the step's header has no `title:` (every step needs one)");
    if (step.play && step.keyframes.empty())
      failAt(ctx, &step, play_line, "play", "`play: yes` needs `keyframes:` (at least two) in the same step");
    if (step.playhead_u) {
      if (step.keyframes.empty())
        failAt(ctx, &step, playhead_line, "playhead", "`playhead:` needs `keyframes:` in the same step");
      const double last = static_cast<double>(step.keyframes.size() - 1);
      if (*step.playhead_u < 0.0 || *step.playhead_u > last)
        failAt(ctx, &step, playhead_line, "playhead",
               formatNumberExact(*step.playhead_u) + " is outside [0, " + formatNumberExact(last) + "] (u runs from 0 at " +
                   "the first keyframe to " + formatNumberExact(last) + " at the last)");
    }
    // The body: up to the next header.
    std::size_t end = close + 1;
    while (end < lines.size() && !isHeaderRule(lines[end])) ++end;
    std::string body;
    for (std::size_t k = close + 1; k < end; ++k) {
      body += lines[k];
      if (k + 1 < end) body += '\n';
    }
    // Trailing blank lines are not part of the text.
    while (!body.empty() && support::isAsciiSpace(body.back())) body.pop_back();
    step.text_markdown = body;
    try {
      step.text_html = detail::markdownBodyToHtml(body);
    } catch (const MarkupError& e) {
      failAt(ctx, &step, static_cast<int>(close) + 1 + e.line(), "", e.what());
    } catch (const InputError& e) {
      failAt(ctx, &step, static_cast<int>(close) + 2, "", e.what());
    }
    lesson.steps.push_back(std::move(step));
    i = end;
  }
  return lesson;
}

Lesson loadLesson(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path.string() + " is a folder; expected a lesson file (.md)");
  return parseLesson(support::readTextFile(path), path);
}

std::string mathToHtml(std::string_view tex, bool display) { return detail::texToHtml(tex, display); }

std::string markdownToHtml(std::string_view markdown) {
  try {
    return detail::markdownBodyToHtml(markdown);
  } catch (const MarkupError& e) {
    throw InputError("line " + std::to_string(e.line()) + ": " + e.what());
  }
}

fs::path shippedLessonPath(const fs::path& executable_dir) {
  std::error_code ec;
  if (!executable_dir.empty()) {
    const fs::path installed = executable_dir / ".." / "share" / "rotlab" / "lessons" / "lecture.md";
    if (fs::is_regular_file(installed, ec)) return installed.lexically_normal();
  }
  const std::string source_dir = ROTLAB_SOURCE_DIR;
  if (!source_dir.empty()) {
    const fs::path in_tree = fs::path(source_dir) / "lessons" / "lecture.md";
    if (fs::is_regular_file(in_tree, ec)) return in_tree.lexically_normal();
  }
  return {};
}

}  // namespace rotlab::lesson
