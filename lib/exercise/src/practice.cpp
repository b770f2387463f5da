// The practice session's score and its choice of kind.
#include <rotlab/exercise/practice.hpp>

namespace rotlab::exercise {

Kind PracticeSession::kindFor(std::optional<Kind> kind, std::uint64_t seed) {
  if (kind) return *kind;
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL;  // splitmix64
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  const auto& kinds = allKinds();
  return kinds[static_cast<std::size_t>(z % kinds.size())];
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
