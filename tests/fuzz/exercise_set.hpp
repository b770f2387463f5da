#pragma once
// The exercises the answer fuzzers grade against: the shipped lecture exercises
// (examples/exercises/lecture.json, path compiled in) and one generated exercise of every kind.

#include <rotlab/exercise/exercise.hpp>
#include <rotlab/exercise/io.hpp>

#include <cstdio>
#include <cstdlib>
#include <vector>

namespace rotlab::fuzz {

inline const std::vector<exercise::Exercise>& exerciseSet() {
  static const std::vector<exercise::Exercise> set = [] {
    std::vector<exercise::Exercise> all;
    try {
      all = exercise::loadExerciseFile(ROTLAB_FUZZ_LECTURE_EXERCISES).exercises;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "fuzz setup: %s\n", e.what());
      std::abort();
    }
    std::uint64_t seed = 1;
    for (const exercise::Kind kind : exercise::allKinds())
      all.push_back(exercise::generate(kind, seed++, "gen-" + exercise::kindName(kind)));
    return all;
  }();
  return set;
}

}  // namespace rotlab::fuzz
