#pragma once
// Personal variants: every student of a class gets the same kinds of exercise with their own
// numbers, so that answers cannot be copied. Reproducible: the same student id, kinds, count
// and seed give the same variants on every platform. Standard C++ only.
//
// The draws: the student's seed is splitmix64(seed XOR fnv1a64(student id)); the d-th draw
// (d = 0, 1, ...) of exercise i (0-based) is generate(kind, splitmix64(student seed + i * 2^20 + d)),
// kind = kinds[i mod kinds.size()], id "i+1". A draw is taken unless it is degenerate
// (degeneracy() below); then the next draw is tried.

#include <rotlab/exercise/check.hpp>
#include <rotlab/exercise/exercise.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rotlab::exercise {

struct VariantOptions {
  std::vector<Kind> kinds;  // cycled; all thirteen when empty
  int count = 10;           // exercises per student, 1-1000
  std::uint64_t seed = 1;   // the sheet's seed: another seed, other numbers for everyone
  bool allow_gimbal_lock = false;  // keep variants whose key is at gimbal lock (kinds 1, 3)
};

/// The answer a typical mistake gives for an exercise, as a student would type it.
struct MistakenAnswer {
  Mistake mistake;
  std::string answer;
};

/// The typical mistakes of the checker's diagnosis list that have a definite wrong answer for
/// this exercise (the intrinsic/extrinsic swap, the transposed matrix, the half angle, the
/// composition order, slerp from the wrong end, ...), each with that answer. Empty for the
/// kinds whose mistakes are not numbers (is-rotation).
std::vector<MistakenAnswer> typicalMistakeAnswers(const Exercise& exercise);

/// Why a variant would not test what it asks: "gimbal lock" (unless allowed) or "a typical
/// mistake (<title>) gives an answer the checker accepts"; nullopt for a good variant.
std::optional<std::string> degeneracy(const Exercise& exercise, bool allow_gimbal_lock);

/// The seed of a student's variants (see above).
std::uint64_t studentSeed(std::uint64_t seed, std::string_view student_id);

/// The student's variants: `options.count` exercises with ids "1", "2", ..., each with
/// Exercise::student = student_id, none degenerate. Throws InputError for a bad count and when
/// a kind has no good variant within 1000 draws.
std::vector<Exercise> personalExercises(const VariantOptions& options, const std::string& student_id);

}  // namespace rotlab::exercise
