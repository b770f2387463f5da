// Fuzz target: lesson files (rotlab::lesson::parseLesson) and the Markdown/TeX typesetting
// (markdownToHtml, mathToHtml), the text a teacher edits by hand.
// Properties: an accepted lesson has steps numbered 1..n with titles; its rotations, keyframes
// and studied matrices are finite; its HTML never carries a raw <script> or <iframe> (text is
// escaped), nor a NaN, inf or "?" number the input did not contain.

#include "fuzz_support.hpp"

#include <rotlab/lesson/lesson.hpp>

#include <cctype>
#include <cmath>

namespace {

using namespace rotlab;

bool containsRawTag(std::string_view html) {
  std::string lower(html);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower.find("<script") != std::string::npos || lower.find("<iframe") != std::string::npos;
}

void checkHtml(std::string_view html, std::string_view input) {
  ROTLAB_FUZZ_CHECK(!containsRawTag(html), std::string(html.substr(0, 2000)));
  ROTLAB_FUZZ_CHECK(!fuzz::printsBadNumber(html, input), std::string(html.substr(0, 2000)));
}

void checkRotation(const Rotation& r, std::string_view input) {
  ROTLAB_FUZZ_CHECK(r.quaternion().isFinite(), input);
  ROTLAB_FUZZ_CHECK(std::abs(r.quaternion().norm() - 1.0) <= 1e-12, input);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::asText(data, size);
  // `exercise: FILE:ID` may name any path, devices such as /dev/zero included: readTextFile
  // stops at its size cap with an InputError.
  // Relative exercise files resolve against the shipped lessons' folder (../examples/...).
  try {
    const lesson::Lesson l = lesson::parseLesson(text, ROTLAB_FUZZ_LESSON_SOURCE);
    ROTLAB_FUZZ_CHECK(!l.steps.empty(), text);
    for (std::size_t i = 0; i < l.steps.size(); ++i) {
      const lesson::Step& s = l.steps[i];
      ROTLAB_FUZZ_CHECK(s.number == static_cast<int>(i) + 1, s.title);
      ROTLAB_FUZZ_CHECK(!s.title.empty(), "step " + std::to_string(s.number));
      ROTLAB_FUZZ_CHECK(s.line >= 1, s.title);
      checkHtml(s.text_html, text);
      if (s.rotation) checkRotation(*s.rotation, text);
      for (const Rotation& k : s.keyframes) checkRotation(k, text);
      if (s.playhead_u) {
        ROTLAB_FUZZ_CHECK(std::isfinite(*s.playhead_u), s.title);
        ROTLAB_FUZZ_CHECK(*s.playhead_u >= 0.0 && *s.playhead_u <= std::max<double>(0.0, s.keyframes.size() - 1.0),
                          s.title);
      }
      ROTLAB_FUZZ_CHECK(!s.play || s.keyframes.size() >= 2, s.title);
      if (s.matrix) {
        ROTLAB_FUZZ_CHECK(std::isfinite(s.matrix->determinant), s.title);
        ROTLAB_FUZZ_CHECK(std::isfinite(s.matrix->orthogonality_error), s.title);
      }
    }
  } catch (const InputError& e) {
    ROTLAB_FUZZ_CHECK(std::string_view(e.what()).size() > 0, text);
  }
  // The same bytes as a step's body and as a formula.
  try {
    checkHtml(lesson::markdownToHtml(text), text);
  } catch (const InputError& e) {
    ROTLAB_FUZZ_CHECK(std::string_view(e.what()).size() > 0, text);
  }
  for (const bool display : {false, true}) {
    try {
      checkHtml(lesson::mathToHtml(text, display), text);
    } catch (const InputError& e) {
      ROTLAB_FUZZ_CHECK(std::string_view(e.what()).size() > 0, text);
    }
  }
  return 0;
}
