#pragma once
// Worked solutions: the steps a student can follow, with the lecture's formulas and the numbers
// of the exercise, plus the intermediate orientations a GUI can animate ("Show solution").

#include <rotlab/exercise/exercise.hpp>

#include <string>
#include <vector>

namespace rotlab::exercise {

struct SolutionStep {
  std::string heading;             // e.g. "1. The matrix by Rodrigues' formula"
  std::vector<std::string> lines;  // plain Unicode text, one formula or sentence a line
};

struct Solution {
  std::string title;
  std::string question;             // statement(exercise).text
  std::vector<SolutionStep> steps;
  std::string answer;               // the final answer in one line
  /// Orientations to animate one after the other, starting from the identity: for Euler
  /// angles the orientation after the first, second and third rotation (intrinsic: about the
  /// moving axes); for compositions after A, then after B; otherwise just the result.
  /// Empty for kinds without a rotation (6, 11, 12).
  std::vector<Rotation> stages;
  std::vector<std::string> stage_labels;  // e.g. "R_z(70.85°)", same length as stages
};

Solution solveStepByStep(const Exercise& exercise);

/// The solution as plain text for a terminal (headings, indented lines).
std::string formatSolution(const Solution& solution);

}  // namespace rotlab::exercise
