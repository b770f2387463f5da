// Fuzz target: a student's answer to one exercise (rotlab::exercise::check), the parser every
// typed answer goes through. The first byte picks the exercise (the lecture exercises and one
// generated exercise of every kind), the rest is the answer.
// Properties: bad answers are an AnswerError/InputError with a message; a verdict's points are
// all or nothing, a correct answer has no diagnosis, the error is finite, and nothing in the
// verdict prints NaN or inf.

#include "exercise_set.hpp"
#include "fuzz_support.hpp"

#include <rotlab/exercise/check.hpp>

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rotlab;
  if (size == 0) return 0;
  const auto& exercises = fuzz::exerciseSet();
  static const std::vector<exercise::Key> keys = [&] {
    std::vector<exercise::Key> k;
    for (const auto& e : exercises) k.push_back(exercise::solve(e));
    return k;
  }();
  const std::size_t index = data[0] % exercises.size();
  const exercise::Exercise& e = exercises[index];
  const std::string_view answer = fuzz::asText(data + 1, size - 1);

  exercise::Verdict v;
  try {
    v = exercise::check(e, keys[index], answer);
  } catch (const InputError& err) {
    ROTLAB_FUZZ_CHECK(std::string_view(err.what()).size() > 0, answer);
    return 0;
  }
  const std::string where = e.id + ": " + std::string(answer);
  ROTLAB_FUZZ_CHECK(v.points == (v.correct ? e.points : 0.0), where);
  ROTLAB_FUZZ_CHECK(!v.correct || !v.diagnosis, where);
  ROTLAB_FUZZ_CHECK(!v.error || std::isfinite(*v.error), where);
  // A "nan" or "?" the answer did not contain would be the checker's own.
  ROTLAB_FUZZ_CHECK(!fuzz::printsBadNumber(v.error_text, answer), where + " -> " + v.error_text);
  ROTLAB_FUZZ_CHECK(!fuzz::printsBadNumber(v.hint, answer), where + " -> " + v.hint);
  ROTLAB_FUZZ_CHECK(!fuzz::printsBadNumber(exercise::verdictLine(v), answer), where + " -> " + exercise::verdictLine(v));
  if (v.diagnosis) ROTLAB_FUZZ_CHECK(!fuzz::printsBadNumber(v.diagnosis->explanation, answer), where);
  for (const auto& note : v.notes) ROTLAB_FUZZ_CHECK(!fuzz::printsBadNumber(note, answer), where + " -> " + note);
  return 0;
}
