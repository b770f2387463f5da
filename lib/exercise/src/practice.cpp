// The practice session's score and its choice of kind.
#include "kinds.hpp"

#include <rotlab/exercise/practice.hpp>

namespace rotlab::exercise {

Kind PracticeSession::kindFor(std::optional<Kind> kind, std::uint64_t seed) {
  if (kind) return *kind;
  const auto& kinds = allKinds();
  return kinds[static_cast<std::size_t>(detail::splitmix64(seed) % kinds.size())];
}

void PracticeSession::posed() {
  attempted_ = first_try_correct_ = solution_seen_ = counted_ = false;
  ++posed_count_;
}

void PracticeSession::answered(bool correct) {
  if (!attempted_) {
    attempted_ = true;
    first_try_correct_ = correct && !solution_seen_;
  }
  if (correct && !counted_) {
    counted_ = true;
    ++done_count_;
    if (first_try_correct_) ++correct_count_;
  }
}

void PracticeSession::skipped() {
  if (posed_count_ == 0 || counted_) return;
  counted_ = true;
  ++done_count_;
}

}  // namespace rotlab::exercise
