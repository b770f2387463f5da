// Grading a class: 300 students x 10 exercises, which must take well under a second.
// Half the answers are right (in varied correct forms), half wrong with or without a typical
// mistake, so the diagnosis search runs as it would on a real class.
#include <rotlab/exercise/grade.hpp>

#include <benchmark/benchmark.h>

#include <cstdio>

namespace {

using namespace rotlab::exercise;

struct ClassData {
  std::vector<Exercise> exercises;
  std::string csv;
};

ClassData makeClass(int students) {
  ClassData c;
  c.exercises = generateSheet({}, 10, 7);  // 10 exercises over the twelve kinds
  c.csv = "student,exercise,answer\n";
  for (int s = 0; s < students; ++s)
    for (const Exercise& e : c.exercises) {
      const Key key = solve(e);
      std::string answer = key.text;
      if ((s + static_cast<int>(e.id.size()) * 3 + std::stoi(e.id)) % 2 == 1 && !key.values.empty()) {
        // A wrong answer: the numbers reversed (often a diagnosable mistake) or shifted.
        answer.clear();
        for (std::size_t i = key.values.size(); i-- > 0;) {
          char buf[32];
          std::snprintf(buf, sizeof buf, "%.4f", key.values[i] + (s % 3 == 0 ? 0.7 : 0.0));
          answer += std::string(answer.empty() ? "" : ", ") + buf;
        }
      }
      c.csv += "student" + std::to_string(s) + "," + e.id + ",\"" + answer + "\"\n";
    }
  return c;
}

void BM_GradeClass(benchmark::State& state) {
  const ClassData c = makeClass(static_cast<int>(state.range(0)));
  std::size_t answers = 0;
  for (auto _ : state) {
    const ClassReport r = grade(c.exercises, parseAnswersCsv(c.csv));
    answers = r.answers.size();
    benchmark::DoNotOptimize(r.students.data());
  }
  state.counters["answers"] = static_cast<double>(answers);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(answers));
}
BENCHMARK(BM_GradeClass)->Arg(300)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
