// Fuzz target: exercise files (rotlab::exercise::parseExerciseFile), then everything made from
// an accepted file: the key, the worked solutions, the sheets (Markdown, HTML) and the file
// written back.
// Properties: an accepted exercise can be solved; the key's own answer text is graded correct
// (with tolerances that allow its printed digits); the written file parses back to the same
// file; nothing prints NaN or inf.

#include "fuzz_support.hpp"

#include <rotlab/exercise/check.hpp>
#include <rotlab/exercise/io.hpp>
#include <rotlab/exercise/solution.hpp>

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rotlab;
  const std::string_view text = fuzz::asText(data, size);
  exercise::ExerciseFile file;
  try {
    file = exercise::parseExerciseFile(text, "fuzz.json");
  } catch (const InputError& e) {
    ROTLAB_FUZZ_CHECK(std::string_view(e.what()).size() > 0, text);
    return 0;
  }

  for (const exercise::Exercise& e : file.exercises) {
    exercise::Key key;
    try {
      key = exercise::solve(e);
    } catch (const InputError& err) {
      fuzz::fail("an accepted exercise can be solved", e.id + ": " + err.what());
    }
    for (const double v : key.values) ROTLAB_FUZZ_CHECK(std::isfinite(v), e.id + ": " + key.text);
    ROTLAB_FUZZ_CHECK(!fuzz::printsBadNumber(key.text, text), e.id + ": " + key.text);
    ROTLAB_FUZZ_CHECK(!fuzz::printsBadNumber(key.gimbal_note, text), e.id + ": " + key.gimbal_note);
    if (e.tolerance.angle_deg >= 0.01 && e.tolerance.component >= 1e-3) {
      try {
        const exercise::Verdict v = exercise::check(e, key, key.text);
        ROTLAB_FUZZ_CHECK(v.correct, e.id + ": the key '" + key.text + "' is graded wrong: " + v.error_text);
      } catch (const InputError& err) {
        fuzz::fail("the key's text is a readable answer", e.id + ": '" + key.text + "': " + err.what());
      }
    }
    const std::string solution = exercise::formatSolution(exercise::solveStepByStep(e));
    ROTLAB_FUZZ_CHECK(!fuzz::printsBadNumber(solution, text), e.id + ":\n" + solution);
  }

  const std::string written = exercise::exerciseFileJson(file);
  exercise::ExerciseFile again;
  try {
    again = exercise::parseExerciseFile(written, "written.json");
  } catch (const InputError& e) {
    fuzz::fail("the written exercise file parses back", written + "\n" + e.what());
  }
  ROTLAB_FUZZ_CHECK(again.exercises.size() == file.exercises.size(), written);
  ROTLAB_FUZZ_CHECK(exercise::exerciseFileJson(again) == written, written);

  for (const std::string& out : {exercise::keyJson(file), exercise::sheetMarkdown(file, true),
                                 exercise::sheetHtml(file, true)})
    ROTLAB_FUZZ_CHECK(!fuzz::printsBadNumber(out, text), out.substr(0, 2000));
  return 0;
}
