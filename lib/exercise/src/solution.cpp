// Worked solutions: the dispatch to the kinds' own steps (the families' *_kinds.cpp) and the
// pieces several kinds show (a matrix, the three rotations of an Euler sequence).
#include "kinds.hpp"

#include <rotlab/exercise/solution.hpp>
#include <rotlab/matrix.hpp>

#include <variant>

namespace rotlab::exercise {

namespace detail {

void addMatrix(SolutionStep& step, const std::string& name, const Mat3& m, int decimals) {
  const auto lines = matrixLines(m, decimals);
  const std::string pad(displayWidth(name) + 3, ' ');
  for (std::size_t i = 0; i < lines.size(); ++i) step.lines.push_back((i == 1 ? name + " = " : pad) + lines[i]);
}

void threeRotations(Solution& sol, SolutionStep& step, const EulerSequence& seq, const EulerAnglesRad& a, bool radians,
                    const char* const names[3]) {
  const char* primes[3] = {"", "'", "''"};
  for (int n = 0; n < 3; ++n) {
    const Axis axis = seq.axis(n);
    std::string line = std::to_string(n + 1) + ". rotate by " + names[n] + " = " + angle(a[static_cast<std::size_t>(n)], radians) + " about ";
    line += seq.isIntrinsic() ? "the " + std::string(n ? "moving " : "") + upperAxis(axis) + primes[n] + " axis"
                              : "the fixed " + std::string(1, axisLetter(axis)) + " axis";
    step.lines.push_back(line);
  }
  step.lines.push_back(seq.isIntrinsic() ? "about the moving axes each new factor multiplies on the right: R = " + sequenceFormula(seq, names[0], names[1], names[2])
                                         : "about the fixed axes each new factor multiplies on the left: R = " + sequenceFormula(seq, names[0], names[1], names[2]));
  Rotation stage;
  for (int n = 0; n < 3; ++n) {
    const Axis axis = seq.axis(n);
    const Rotation basic = Rotation::fromBasic(axis, a[static_cast<std::size_t>(n)]);
    addMatrix(step, std::string("R_") + axisLetter(axis) + "(" + names[n] + ")", basicRotation(axis, a[static_cast<std::size_t>(n)]));
    stage = seq.isIntrinsic() ? stage * basic : basic * stage;
    sol.stages.push_back(stage);
    sol.stage_labels.push_back(std::string("R_") + axisLetter(axis) + "(" + angle(a[static_cast<std::size_t>(n)], radians, 2) + ")");
  }
  addMatrix(step, "product", eulerToMatrix(seq, a));
}

}  // namespace detail

Solution solveStepByStep(const Exercise& e) {
  const Key key = solve(e);
  Solution sol;
  const Statement st = statement(e);
  sol.title = st.title;
  sol.question = st.text;
  std::visit([&](const auto& p) { detail::workSolution(sol, e, p, key); }, e.parameters);
  if (sol.answer.empty()) sol.answer = key.text;
  return sol;
}

std::string formatSolution(const Solution& s) {
  std::string out = s.title + "\n" + s.question + "\n";
  for (const auto& step : s.steps) {
    out += "\n" + step.heading + "\n";
    for (const auto& line : step.lines) out += "    " + line + "\n";
  }
  out += "\nAnswer: " + s.answer + "\n";
  return out;
}

}  // namespace rotlab::exercise
