#pragma once
// A practice session: exercise after exercise, with a score. Standard C++ (the GUI's Exercise
// panel shows it; any front end can keep one).
//
// An exercise counts once done (answered correctly or skipped); it counts as correct when its
// first readable answer was right and the solution had not been looked at before.

#include <rotlab/exercise/exercise.hpp>

#include <cstdint>
#include <optional>

namespace rotlab::exercise {

class PracticeSession {
 public:
  /// The kind of the exercise generated from `seed`: `kind` itself, or without one a kind of
  /// the thirteen derived from the seed by one splitmix64 step (so consecutive seeds give
  /// unrelated kinds, and "any kind, seed N" is reproducible).
  static Kind kindFor(std::optional<Kind> kind, std::uint64_t seed);

  /// A new exercise is posed: its attempt starts afresh.
  void posed();
  /// A readable answer was checked.
  void answered(bool correct);
  /// The worked solution of the current exercise was shown.
  void solutionShown() { solution_seen_ = true; }
  /// The current exercise is given up (counts as done, not correct). Nothing before the first.
  void skipped();

  int posedCount() const { return posed_count_; }
  int doneCount() const { return done_count_; }
  int correctCount() const { return correct_count_; }

 private:
  bool attempted_ = false;
  bool first_try_correct_ = false;
  bool solution_seen_ = false;
  bool counted_ = false;
  int posed_count_ = 0;
  int done_count_ = 0;
  int correct_count_ = 0;
};

}  // namespace rotlab::exercise
