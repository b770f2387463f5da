// rotlab_bench: rotlab's conversions side by side with GLM's and Eigen's nearest equivalents,
// all on the same pre-generated seeded inputs, then a summary of the ratios.
//
//   rotlab_bench [--markdown] [--rotlab-cli=PATH] [--batch-lines=N] [--items=N] [Google Benchmark flags]
//
// Each micro benchmark converts the whole input array (g_count items) per iteration into an
// output array; the input pointer escapes before and the outputs after (DoNotOptimize +
// ClobberMemory), so nothing is hoisted out of the timing loop or thrown away. Times are CPU
// time per item; without flags each benchmark is repeated 5 times and the median is used.
// GLM and Eigen are header-only and inline into the loop; rotlab is called out of line from
// its library, exactly as a user of each gets it.
#include "bench_support.hpp"

#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace {

using namespace rotlab;
using bench::Inputs;

// Items per iteration: random rotations, so that data-dependent branches (GLM's quat_cast picks
// one of four formulas) mispredict as they would on a real batch; far more than a branch
// predictor's history, and one benchmark's arrays (~100 bytes an item) still in a 1 MB L2.
std::size_t g_count = 8192;
constexpr std::uint64_t kSeed = 20240607;
std::size_t g_batch_lines = 100000;
std::string g_cli_path = ROTLAB_CLI_PATH;

const Inputs& inputs() {
  static const Inputs in = bench::makeInputs(g_count, kSeed);
  return in;
}

using Angles = std::array<double, 3>;

// One timing loop for every library: out[i] = f(i) over the whole array per iteration.
template <typename Out, typename F>
void convertAll(benchmark::State& state, F f) {
  const Inputs& in = inputs();
  std::vector<Out> out(g_count);
  for (auto _ : state) {
    benchmark::DoNotOptimize(in);  // the inputs may change: no hoisting across iterations
    for (std::size_t i = 0; i < g_count; ++i) out[i] = f(in, i);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();  // the stores to out must happen
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(g_count));
}

const EulerSequence& seqZYX() {
  static const EulerSequence s = EulerSequence::parse("ZYX");  // intrinsic, as GLM's and Eigen's
  return s;
}
const EulerSequence& seqZXZ() {
  static const EulerSequence s = EulerSequence::parse("ZXZ");
  return s;
}

Angles anglesOf(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }

// ---------------------------------------------------------------------------------------------
// matrix -> quaternion

void m2q_rotlab(benchmark::State& s) {
  convertAll<Quaternion>(s, [](const Inputs& in, std::size_t i) { return matrixToQuaternion(in.m[i]); });
}
void m2q_glm(benchmark::State& s) {
  convertAll<glm::dquat>(s, [](const Inputs& in, std::size_t i) { return glm::quat_cast(in.m[i]); });
}
void m2q_eigen(benchmark::State& s) {
  convertAll<Eigen::Quaterniond>(s, [](const Inputs& in, std::size_t i) { return Eigen::Quaterniond(in.em[i]); });
}

// quaternion -> matrix
void q2m_rotlab(benchmark::State& s) {
  convertAll<Mat3>(s, [](const Inputs& in, std::size_t i) { return quaternionToMatrix(in.q[i]); });
}
void q2m_glm(benchmark::State& s) {
  convertAll<glm::dmat3>(s, [](const Inputs& in, std::size_t i) { return glm::mat3_cast(in.gq[i]); });
}
void q2m_eigen(benchmark::State& s) {
  convertAll<Eigen::Matrix3d>(s, [](const Inputs& in, std::size_t i) { return in.eq[i].toRotationMatrix(); });
}

// Rotation -> matrix: the precondition (unit, canonical) is in the type, so nothing is
// validated. GLM and Eigen as in q2m, on the same quaternions.
std::vector<Rotation> rotationsOf(const std::vector<Quaternion>& quaternions) {
  std::vector<Rotation> v;
  for (const Quaternion& q : quaternions) v.push_back(Rotation::fromQuaternion(q));
  return v;
}
const std::vector<Rotation>& rotations() {
  static const std::vector<Rotation> r = rotationsOf(inputs().q);
  return r;
}
void r2m_rotlab(benchmark::State& s) {
  const std::vector<Rotation>& r = rotations();
  convertAll<Mat3>(s, [&r](const Inputs&, std::size_t i) { return r[i].matrix(); });
}

// quaternion -> Euler. GLM: eulerAngles(q) is its only direct one (ZYX); "glm_mat" goes
// through mat4_cast and extractEulerAngle*, as a GLM user would for any other sequence.
// Eigen has no quaternion -> Euler: toRotationMatrix().eulerAngles().
void q2e_ZYX_rotlab(benchmark::State& s) {
  convertAll<Angles>(s, [](const Inputs& in, std::size_t i) { return quaternionToEuler(in.q[i], seqZYX()).angles_rad; });
}
void q2e_ZYX_glm(benchmark::State& s) {
  convertAll<Angles>(s, [](const Inputs& in, std::size_t i) {
    const glm::dvec3 pyr = glm::eulerAngles(in.gq[i]);  // (x, y, z): R = Rz(z) Ry(y) Rx(x)
    return Angles{pyr.z, pyr.y, pyr.x};
  });
}
void q2e_ZYX_glm_mat(benchmark::State& s) {
  convertAll<Angles>(s, [](const Inputs& in, std::size_t i) { return bench::glmEuler<bench::kGlmZYX>(glm::mat4_cast(in.gq[i])); });
}
void q2e_ZYX_eigen(benchmark::State& s) {
  convertAll<Angles>(s, [](const Inputs& in, std::size_t i) { return anglesOf(in.eq[i].toRotationMatrix().eulerAngles(2, 1, 0)); });
}
void q2e_ZXZ_rotlab(benchmark::State& s) {
  convertAll<Angles>(s, [](const Inputs& in, std::size_t i) { return quaternionToEuler(in.q[i], seqZXZ()).angles_rad; });
}
void q2e_ZXZ_glm(benchmark::State& s) {
  convertAll<Angles>(s, [](const Inputs& in, std::size_t i) { return bench::glmEuler<bench::kGlmZXZ>(glm::mat4_cast(in.gq[i])); });
}
void q2e_ZXZ_eigen(benchmark::State& s) {
  convertAll<Angles>(s, [](const Inputs& in, std::size_t i) { return anglesOf(in.eq[i].toRotationMatrix().eulerAngles(2, 0, 2)); });
}

// matrix -> Euler. GLM's extraction takes a mat4 only: it gets the same matrices as dmat4.
void m2e_ZYX_rotlab(benchmark::State& s) {
  convertAll<Angles>(s, [](const Inputs& in, std::size_t i) { return matrixToEuler(in.m[i], seqZYX()).angles_rad; });
}
void m2e_ZYX_glm(benchmark::State& s) {
  convertAll<Angles>(s, [](const Inputs& in, std::size_t i) { return bench::glmEuler<bench::kGlmZYX>(in.m4[i]); });
}
void m2e_ZYX_eigen(benchmark::State& s) {
  convertAll<Angles>(s, [](const Inputs& in, std::size_t i) { return anglesOf(in.em[i].eulerAngles(2, 1, 0)); });
}
void m2e_ZXZ_rotlab(benchmark::State& s) {
  convertAll<Angles>(s, [](const Inputs& in, std::size_t i) { return matrixToEuler(in.m[i], seqZXZ()).angles_rad; });
}
void m2e_ZXZ_glm(benchmark::State& s) {
  convertAll<Angles>(s, [](const Inputs& in, std::size_t i) { return bench::glmEuler<bench::kGlmZXZ>(in.m4[i]); });
}
void m2e_ZXZ_eigen(benchmark::State& s) {
  convertAll<Angles>(s, [](const Inputs& in, std::size_t i) { return anglesOf(in.em[i].eulerAngles(2, 0, 2)); });
}

// slerp (all three take the shorter arc)
void slerp_rotlab(benchmark::State& s) {
  convertAll<Quaternion>(s, [](const Inputs& in, std::size_t i) { return slerp(in.q[i], in.q_next[i], in.t[i]); });
}
// slerp of two Rotations: unit by type, nothing normalized. The peers as in slerp.
const std::vector<Rotation>& nextRotations() {
  static const std::vector<Rotation> r = rotationsOf(inputs().q_next);
  return r;
}
void rslerp_rotlab(benchmark::State& s) {
  const std::vector<Rotation>& r0 = rotations();
  const std::vector<Rotation>& r1 = nextRotations();
  convertAll<Rotation>(s, [&r0, &r1](const Inputs& in, std::size_t i) { return slerp(r0[i], r1[i], in.t[i]); });
}
void slerp_glm(benchmark::State& s) {
  convertAll<glm::dquat>(s, [](const Inputs& in, std::size_t i) { return glm::slerp(in.gq[i], in.gq_next[i], in.t[i]); });
}
void slerp_eigen(benchmark::State& s) {
  convertAll<Eigen::Quaterniond>(s, [](const Inputs& in, std::size_t i) { return in.eq[i].slerp(in.t[i], in.eq_next[i]); });
}

// The same slerps in a chain: which pair the next slerp reads depends on the result before it
// (an offset that is always 0 but computed from w), so each waits for the one before. Next to
// rslerp this tells latency from throughput: a loop of independent slerps overlaps them.
template <class Out, class F, class W>
void chainAll(benchmark::State& state, F f, W w_of) {
  const Inputs& in = inputs();
  std::vector<Out> out(g_count);
  for (auto _ : state) {
    benchmark::DoNotOptimize(in);
    long offset = 0;
    for (std::size_t i = 0; i < g_count; ++i) {
      out[i] = f(in, i, static_cast<std::size_t>(offset));
      offset = static_cast<long>(w_of(out[i]) * 1e-300);
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(g_count));
}
void rslerp_chain_rotlab(benchmark::State& s) {
  const std::vector<Rotation>& r0 = rotations();
  const std::vector<Rotation>& r1 = nextRotations();
  chainAll<Rotation>(
      s, [&r0, &r1](const Inputs& in, std::size_t i, std::size_t offset) { return slerp(r0[i + offset], r1[i], in.t[i]); },
      [](const Rotation& r) { return r.quaternion().w; });
}
void rslerp_chain_glm(benchmark::State& s) {
  chainAll<glm::dquat>(
      s, [](const Inputs& in, std::size_t i, std::size_t offset) { return glm::slerp(in.gq[i + offset], in.gq_next[i], in.t[i]); },
      [](const glm::dquat& q) { return q.w; });
}
void rslerp_chain_eigen(benchmark::State& s) {
  chainAll<Eigen::Quaterniond>(
      s, [](const Inputs& in, std::size_t i, std::size_t offset) { return in.eq[i + offset].slerp(in.t[i], in.eq_next[i]); },
      [](const Eigen::Quaterniond& q) { return q.w(); });
}

// The divider, which matrix -> quaternion needs twice (a square root and a division): a loop
// of independent square roots and one of divisions of the inputs' w (in [0, 1]), each as fast
// as the unit accepts new work.
void divider_sqrt(benchmark::State& s) {
  convertAll<double>(s, [](const Inputs& in, std::size_t i) { return std::sqrt(in.q[i].w); });
}
void divider_division(benchmark::State& s) {
  convertAll<double>(s, [](const Inputs& in, std::size_t i) { return 1.0 / in.q[i].w; });
}

// rotating a vector
void rotate_rotlab(benchmark::State& s) {
  convertAll<Vec3>(s, [](const Inputs& in, std::size_t i) { return in.q[i].rotate(in.v[i]); });
}
void rotate_glm(benchmark::State& s) {
  convertAll<glm::dvec3>(s, [](const Inputs& in, std::size_t i) { return in.gq[i] * in.v[i]; });
}
void rotate_eigen(benchmark::State& s) {
  convertAll<Eigen::Vector3d>(s, [](const Inputs& in, std::size_t i) { return Eigen::Vector3d(in.eq[i] * in.ev[i]); });
}

// ---------------------------------------------------------------------------------------------
// Batch: 10^5 lines of text-form rotations in mixed forms.

struct BatchFile {
  std::vector<std::string> lines;
  std::filesystem::path path;
  ~BatchFile() {
    std::error_code ignored;
    if (!path.empty()) std::filesystem::remove(path, ignored);
  }
};

void fillBatchFile(BatchFile& f) {
  RandomRotations random(kSeed + 1);
  const RotationForm forms[] = {RotationForm::AxisAngle, RotationForm::Quaternion, RotationForm::Euler,
                                RotationForm::Matrix, RotationForm::RotationVector};
  const auto& sequences = EulerSequence::all();
  for (std::size_t i = 0; i < g_batch_lines; ++i) {
    const Rotation r = Rotation::fromQuaternion(random.next());
    const RotationForm form = forms[i % 5];
    FormatOptions options;
    options.radians = (i / 5) % 2 == 1;  // degrees and radians alternate per round of forms
    const std::optional<EulerSequence> seq =
        form == RotationForm::Euler ? std::optional<EulerSequence>(sequences[(i / 5) % sequences.size()]) : std::nullopt;
    f.lines.push_back(formatRotation(r, form, seq, options));
  }
  // Written whole to a temporary name, then renamed.
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const std::string stem = "rotlab_bench_batch_" + std::to_string(::getpid());
  const std::filesystem::path tmp = dir / (stem + ".tmp");
  {
    std::ofstream out(tmp);
    for (const std::string& line : f.lines) out << line << '\n';
    if (!out) throw std::runtime_error("cannot write the batch file " + tmp.string());
  }
  f.path = dir / (stem + ".txt");
  std::filesystem::rename(tmp, f.path);
}

// Made on first use (the micro benchmarks do not need it); removed at exit.
const BatchFile& batchFile() {
  static BatchFile file;
  if (file.path.empty()) fillBatchFile(file);
  return file;
}

// In-process: parseRotation and every conversion of `rotlab convert` (matrix, quaternion,
// axis-angle, rotation vector, all 24 Euler conventions), per line, without JSON or I/O.
void batch_inprocess_rotlab(benchmark::State& state) {
  const BatchFile& f = batchFile();
  const auto& sequences = EulerSequence::all();
  for (auto _ : state) {
    for (const std::string& line : f.lines) {
      const ParsedRotation p = parseRotation(line);
      const Rotation& r = p.rotation;
      Mat3 m = r.matrix();
      Quaternion q = r.quaternion();
      AxisAngle aa = r.axisAngle();
      Vec3 rv = r.rotationVector();
      benchmark::DoNotOptimize(m);
      benchmark::DoNotOptimize(q);
      benchmark::DoNotOptimize(aa);
      benchmark::DoNotOptimize(rv);
      for (const EulerSequence& seq : sequences) {
        EulerSolution e = r.euler(seq);
        benchmark::DoNotOptimize(e);
      }
    }
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(f.lines.size()));
}

struct SpawnResult {
  int exit_code = -1;  // -1: did not start or was killed
  double wall_seconds = 0.0;
  double cpu_seconds = 0.0;  // the child's user + system time
  std::string problem;
};

// Runs the CLI with stdout and stderr sent to files (or /dev/null), timing the whole process.
SpawnResult runCli(const std::vector<std::string>& args, const std::string& stdout_path, const std::string& stderr_path) {
  SpawnResult result;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const auto start = std::chrono::steady_clock::now();
  const int rc = posix_spawn(&pid, args[0].c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    result.problem = "cannot start " + args[0] + ": " + std::strerror(rc);
    return result;
  }
  int status = 0;
  struct rusage usage {};
  while (::wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  result.cpu_seconds = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  else result.problem = args[0] + " was killed by signal " + std::to_string(WTERMSIG(status));
  return result;
}

std::string readHead(const std::string& path, std::size_t max_chars) {
  std::ifstream in(path);
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return s.substr(0, max_chars);
}

// Checks once that the CLI converts every line (a process that fails at once would time
// nothing); returns an empty string when fine, else what went wrong.
std::string checkCliOnce(const BatchFile& f) {
  const std::filesystem::path out = f.path.string() + ".out", err = f.path.string() + ".err";
  const SpawnResult r = runCli({g_cli_path, "convert", "--batch", f.path.string()}, out.string(), err.string());
  std::string problem = r.problem;
  if (problem.empty()) {
    std::ifstream in(out);
    std::string line;
    std::size_t count = 0, errors = 0;
    std::string first_error;
    while (std::getline(in, line)) {
      ++count;
      if (line.find("\"error\"") != std::string::npos && errors++ == 0) first_error = line;
    }
    if (r.exit_code != 0 || count != f.lines.size() || errors > 0) {
      std::ostringstream s;
      s << "rotlab convert --batch exited " << r.exit_code << " with " << count << " output lines for "
        << f.lines.size() << " input lines, " << errors << " errors";
      if (!first_error.empty()) s << "; first: " << first_error.substr(0, 300);
      const std::string stderr_head = readHead(err.string(), 300);
      if (!stderr_head.empty()) s << "; stderr: " << stderr_head;
      problem = s.str();
    }
  }
  std::error_code ignored;
  std::filesystem::remove(out, ignored);
  std::filesystem::remove(err, ignored);
  return problem;
}

// The whole `rotlab convert --batch FILE > /dev/null` process. The time it is judged by
// (manual time) is the child's CPU time, user + system, like the CPU time of the other rows
// and robust on a shared machine; the wall-clock time is reported as the counter wall_s.
void batch_cli_rotlab(benchmark::State& state) {
  if (::access(g_cli_path.c_str(), X_OK) != 0) {
    state.SkipWithError(("skipped: no rotlab CLI at " + g_cli_path + " (build target rotlab, or pass --rotlab-cli=PATH)").c_str());
    for (auto _ : state) {
    }
    return;
  }
  const BatchFile& f = batchFile();
  static const std::string problem = checkCliOnce(f);
  if (!problem.empty()) {
    state.SkipWithError(("skipped: " + problem).c_str());
    for (auto _ : state) {
    }
    return;
  }
  double wall_seconds = 0.0;
  for (auto _ : state) {
    const SpawnResult r = runCli({g_cli_path, "convert", "--batch", f.path.string()}, "/dev/null", "/dev/null");
    if (r.exit_code != 0) {
      state.SkipWithError(("rotlab convert --batch failed: " + (r.problem.empty() ? "exit " + std::to_string(r.exit_code) : r.problem)).c_str());
      break;
    }
    state.SetIterationTime(r.cpu_seconds);
    wall_seconds += r.wall_seconds;
  }
  state.counters["wall_s"] = benchmark::Counter(wall_seconds, benchmark::Counter::kAvgIterations);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(f.lines.size()));
}

// ---------------------------------------------------------------------------------------------
// Registration: names are GROUP/LIBRARY; the summary pairs rotlab with the others by GROUP.

struct Group {
  const char* name;
  const char* what;
};
const Group kGroups[] = {
    {"m2q", "matrix -> quaternion"},
    {"q2m", "quaternion -> matrix"},
    {"r2m", "Rotation -> matrix (unit by type)"},
    {"q2e_ZYX", "quaternion -> Euler ZYX"},
    {"q2e_ZXZ", "quaternion -> Euler ZXZ"},
    {"m2e_ZYX", "matrix -> Euler ZYX"},
    {"m2e_ZXZ", "matrix -> Euler ZXZ"},
    {"slerp", "slerp"},
    {"rslerp", "slerp of two Rotations (unit by type)"},
    {"rslerp_chain", "the same, chained (each waits for the last)"},
    {"rotate", "rotate a vector"},
    {"sqrt", "a square root (the divider, alone)"},
    {"division", "a division (the divider, alone)"},
    {"batch_inprocess", "parse + all conversions, per line"},
    {"batch_cli", "`rotlab convert --batch`, per line"},
};

void registerAll() {
  using Fn = void (*)(benchmark::State&);
  // r2m and rslerp time GLM's and Eigen's q2m and slerp again, beside rotlab's Rotation rows:
  // each ratio of the summary is then of one run of the same pair of benchmarks.
  const std::pair<const char*, Fn> micro[] = {
      {"m2q/rotlab", m2q_rotlab},         {"m2q/glm", m2q_glm},           {"m2q/eigen", m2q_eigen},
      {"q2m/rotlab", q2m_rotlab},         {"q2m/glm", q2m_glm},           {"q2m/eigen", q2m_eigen},
      {"r2m/rotlab", r2m_rotlab},         {"r2m/glm", q2m_glm},           {"r2m/eigen", q2m_eigen},
      {"q2e_ZYX/rotlab", q2e_ZYX_rotlab}, {"q2e_ZYX/glm", q2e_ZYX_glm},   {"q2e_ZYX/glm_mat", q2e_ZYX_glm_mat},
      {"q2e_ZYX/eigen", q2e_ZYX_eigen},   {"q2e_ZXZ/rotlab", q2e_ZXZ_rotlab}, {"q2e_ZXZ/glm", q2e_ZXZ_glm},
      {"q2e_ZXZ/eigen", q2e_ZXZ_eigen},   {"m2e_ZYX/rotlab", m2e_ZYX_rotlab}, {"m2e_ZYX/glm", m2e_ZYX_glm},
      {"m2e_ZYX/eigen", m2e_ZYX_eigen},   {"m2e_ZXZ/rotlab", m2e_ZXZ_rotlab}, {"m2e_ZXZ/glm", m2e_ZXZ_glm},
      {"m2e_ZXZ/eigen", m2e_ZXZ_eigen},   {"slerp/rotlab", slerp_rotlab}, {"slerp/glm", slerp_glm},
      {"slerp/eigen", slerp_eigen},       {"rslerp/rotlab", rslerp_rotlab}, {"rslerp/glm", slerp_glm},
      {"rslerp/eigen", slerp_eigen},      {"rotate/rotlab", rotate_rotlab}, {"rotate/glm", rotate_glm},
      {"rotate/eigen", rotate_eigen},     {"rslerp_chain/rotlab", rslerp_chain_rotlab},
      {"rslerp_chain/glm", rslerp_chain_glm}, {"rslerp_chain/eigen", rslerp_chain_eigen},
      {"sqrt/rotlab", divider_sqrt},      {"division/rotlab", divider_division},
  };
  for (const auto& [name, fn] : micro) benchmark::RegisterBenchmark(name, fn)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("batch_inprocess/rotlab", batch_inprocess_rotlab)->Unit(benchmark::kMillisecond);
  // A few whole-process runs; repetitions come from the command line like the others.
  benchmark::RegisterBenchmark("batch_cli/rotlab", batch_cli_rotlab)
      ->UseManualTime()
      ->Iterations(1)
      ->Unit(benchmark::kMillisecond);
}

// ---------------------------------------------------------------------------------------------
// Agreement check: the three libraries must compute the same rotations from the same inputs,
// or the comparison would be of unlike things (e.g. a convention mix-up).

bool checkAgreement() {
  const Inputs& in = inputs();
  double m2q = 0, q2m = 0, e_rot = 0, sl = 0, rot = 0;
  const auto rebuilt = [](const EulerSequence& seq, const Angles& a) { return eulerToQuaternion(seq, a); };
  const auto dist = [](const Quaternion& a, const Quaternion& b) { return angularDistance(a, b); };
  for (std::size_t i = 0; i < g_count; ++i) {
    const Quaternion q = in.q[i];
    m2q = std::max({m2q, dist(q, matrixToQuaternion(in.m[i])), dist(q, Quaternion::fromGlm(glm::quat_cast(in.m[i]))),
                    dist(q, bench::fromEigen(Eigen::Quaterniond(in.em[i])))});
    const Eigen::Matrix3d em = in.eq[i].toRotationMatrix();
    const glm::dmat3 gm = glm::mat3_cast(in.gq[i]);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        q2m = std::max({q2m, std::abs(at(gm, r, c) - at(in.m[i], r, c)), std::abs(em(r, c) - at(in.m[i], r, c))});
    const glm::dvec3 pyr = glm::eulerAngles(in.gq[i]);
    for (const auto& [seq, a] : std::initializer_list<std::pair<EulerSequence, Angles>>{
             {seqZYX(), quaternionToEuler(q, seqZYX()).angles_rad},
             {seqZYX(), matrixToEuler(in.m[i], seqZYX()).angles_rad},
             {seqZYX(), Angles{pyr.z, pyr.y, pyr.x}},
             {seqZYX(), anglesOf(in.em[i].eulerAngles(2, 1, 0))},
             {seqZXZ(), quaternionToEuler(q, seqZXZ()).angles_rad},
             {seqZXZ(), matrixToEuler(in.m[i], seqZXZ()).angles_rad},
             {seqZXZ(), anglesOf(in.em[i].eulerAngles(2, 0, 2))}})
      e_rot = std::max(e_rot, dist(q, rebuilt(seq, a)));
    e_rot = std::max({e_rot, dist(q, rebuilt(seqZYX(), bench::glmEuler<bench::kGlmZYX>(in.m4[i]))),
                      dist(q, rebuilt(seqZXZ(), bench::glmEuler<bench::kGlmZXZ>(in.m4[i])))});
    const Quaternion s = slerp(in.q[i], in.q_next[i], in.t[i]);
    sl = std::max({sl, dist(s, Quaternion::fromGlm(glm::slerp(in.gq[i], in.gq_next[i], in.t[i]))),
                   dist(s, bench::fromEigen(in.eq[i].slerp(in.t[i], in.eq_next[i])))});
    const Vec3 v = q.rotate(in.v[i]);
    const glm::dvec3 gv = in.gq[i] * in.v[i];
    const Eigen::Vector3d ev = in.eq[i] * in.ev[i];
    rot = std::max({rot, glm::length(v - gv), (bench::toEigen(v) - ev).norm()});
  }
  // Random rotations are far from every singularity: all must agree to near rounding.
  const double tol = 1e-9;
  const bool ok = m2q < tol && q2m < tol && e_rot < tol && sl < tol && rot < tol;
  std::fprintf(ok ? stdout : stderr,
               "%s: rotlab, GLM and Eigen agree on %zu inputs (largest differences: m2q %.1e rad, q2m %.1e, "
               "Euler rebuilt %.1e rad, slerp %.1e rad, rotate %.1e)\n",
               ok ? "check" : "CHECK FAILED", g_count, m2q, q2m, e_rot, sl, rot);
  return ok;
}

// ---------------------------------------------------------------------------------------------
// Reporter: the usual console output, plus the per-item times collected for the summary: the
// "median" aggregate when repeated, else the single run.

class CollectingReporter : public benchmark::ConsoleReporter {
 public:
  explicit CollectingReporter(OutputOptions options) : ConsoleReporter(options) {}
  std::map<std::string, std::vector<double>> ns_per_item;  // single runs
  std::map<std::string, double> median_ns_per_item;        // from the median aggregate
  std::map<std::string, std::string> errors;
  std::size_t runs = 0;

  void ReportRuns(const std::vector<Run>& reports) override {
    ConsoleReporter::ReportRuns(reports);
    for (const Run& r : reports) {
      const std::string name = r.run_name.function_name;  // GROUP/LIBRARY, without /manual_time etc.
      if (r.error_occurred) {
        errors[name] = r.error_message;
        continue;
      }
      // items_per_second is computed from the time the benchmark is judged by (CPU time, or
      // the manual time for the CLI), so 1e9 / rate is that time per item.
      const auto items = r.counters.find("items_per_second");
      if (items == r.counters.end() || !(items->second.value > 0)) continue;
      const double ns = 1e9 / items->second.value;
      ++runs;
      if (r.run_type == Run::RT_Iteration) {
        ns_per_item[name].push_back(ns);
      } else if (r.aggregate_name == "median") {
        median_ns_per_item[name] = ns;
      }
    }
  }
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string formatTime(double ns) {
  char buf[32];
  if (ns >= 1e5) std::snprintf(buf, sizeof buf, "%.0f", ns);
  else if (ns >= 100) std::snprintf(buf, sizeof buf, "%.0f", ns);
  else std::snprintf(buf, sizeof buf, "%.1f", ns);
  return buf;
}

void printSummary(const CollectingReporter& rep, bool markdown) {
  const auto get = [&](const std::string& name) -> std::optional<double> {
    if (const auto m = rep.median_ns_per_item.find(name); m != rep.median_ns_per_item.end()) return m->second;
    const auto it = rep.ns_per_item.find(name);
    if (it == rep.ns_per_item.end() || it->second.empty()) return std::nullopt;
    return median(it->second);
  };
  const auto cell = [&](std::optional<double> v) { return v ? formatTime(*v) : std::string("-"); };
  const auto ratio = [&](std::optional<double> a, std::optional<double> b) {
    if (!a || !b) return std::string("-");
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", *a / *b);
    return std::string(buf);
  };
  struct Row {
    std::string what, rotlab, glm, eigen, r_glm, r_eigen;
  };
  std::vector<Row> rows;
  for (const Group& g : kGroups) {
    const std::string base = g.name;
    const auto r = get(base + "/rotlab");
    if (!r) continue;
    const auto gl = get(base + "/glm");
    const auto glm_mat = get(base + "/glm_mat");
    const auto e = get(base + "/eigen");
    std::string glm_cell = cell(gl);
    std::string r_glm = ratio(r, gl);
    if (glm_mat) {  // the direct eulerAngles(q) and the route through mat4_cast
      glm_cell += " / " + cell(glm_mat) + " (mat)";
      r_glm += " / " + ratio(r, glm_mat);
    }
    rows.push_back({g.what, cell(r), glm_cell, cell(e), r_glm, ratio(r, e)});
  }
  for (const auto& [name, message] : rep.errors) std::printf("%s: %s\n", name.c_str(), message.c_str());
  if (rows.empty()) return;
  const char* head[] = {"operation", "rotlab ns/item", "GLM ns/item", "Eigen ns/item", "rotlab/GLM", "rotlab/Eigen"};
  std::printf("\n");
  if (markdown) {
    std::printf("| %s | %s | %s | %s | %s | %s |\n", head[0], head[1], head[2], head[3], head[4], head[5]);
    std::printf("|---|---:|---:|---:|---:|---:|\n");
    for (const Row& r : rows)
      std::printf("| %s | %s | %s | %s | %s | %s |\n", r.what.c_str(), r.rotlab.c_str(), r.glm.c_str(), r.eigen.c_str(),
                  r.r_glm.c_str(), r.r_eigen.c_str());
  } else {
    std::printf("Summary (median over repetitions; CPU time per item, the child's CPU time for the CLI):\n");
    std::printf("%-36s %14s %22s %14s %14s %13s\n", head[0], head[1], head[2], head[3], head[4], head[5]);
    for (const Row& r : rows)
      std::printf("%-36s %14s %22s %14s %14s %13s\n", r.what.c_str(), r.rotlab.c_str(), r.glm.c_str(), r.eigen.c_str(),
                  r.r_glm.c_str(), r.r_eigen.c_str());
  }
}

bool hasFlag(const std::vector<char*>& args, const char* prefix) {
  for (char* a : args)
    if (std::strncmp(a, prefix, std::strlen(prefix)) == 0) return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  bool markdown = false;
  if (const char* env = std::getenv("ROTLAB_CLI")) g_cli_path = env;
  std::vector<char*> args{argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--markdown") {
      markdown = true;
    } else if (a.rfind("--rotlab-cli=", 0) == 0) {
      g_cli_path = a.substr(13);
    } else if (a.rfind("--batch-lines=", 0) == 0 || a.rfind("--items=", 0) == 0) {
      const std::size_t equals = a.find('=');
      const std::string name = a.substr(0, equals), value = a.substr(equals + 1);
      char* end = nullptr;
      const long n = std::strtol(value.c_str(), &end, 10);
      if (value.empty() || *end != '\0' || n < 1 || n > 10'000'000) {
        std::fprintf(stderr, "rotlab_bench: %s needs a whole number from 1 to 10000000, got '%s'\n", name.c_str(), value.c_str());
        return 2;
      }
      (name == "--items" ? g_count : g_batch_lines) = static_cast<std::size_t>(n);
    } else if (a == "--help" || a == "-h") {
      std::printf(
          "rotlab_bench [--markdown] [--rotlab-cli=PATH] [--batch-lines=N] [--items=N] [Google Benchmark flags]\n"
          "  --markdown         print the summary of ratios as a Markdown table\n"
          "  --rotlab-cli=PATH  the CLI timed by batch_cli (default %s, or $ROTLAB_CLI)\n"
          "  --batch-lines=N    lines in the batch file (default 100000)\n"
          "  --items=N          rotations each micro benchmark converts per iteration (default 8192)\n"
          "Defaults: --benchmark_repetitions=5 --benchmark_min_time=0.1\n"
          "          --benchmark_display_aggregates_only=true unless given.\n",
          ROTLAB_CLI_PATH);
      return 0;
    } else {
      args.push_back(argv[i]);
    }
  }
  // Defaults: 5 repetitions (the summary takes the median, robust on a shared machine).
  static char reps[] = "--benchmark_repetitions=5";
  static char min_time[] = "--benchmark_min_time=0.1";
  if (!hasFlag(args, "--benchmark_repetitions")) args.push_back(reps);
  static char aggregates_only[] = "--benchmark_display_aggregates_only=true";
  if (!hasFlag(args, "--benchmark_min_time")) args.push_back(min_time);
  if (!hasFlag(args, "--benchmark_display_aggregates_only") && !hasFlag(args, "--benchmark_report_aggregates_only"))
    args.push_back(aggregates_only);
  // A reporter of one's own ignores --benchmark_color: colour only on a terminal, unless off.
  bool color = ::isatty(STDOUT_FILENO) != 0;
  for (char* a : args)
    if (a && (std::strcmp(a, "--benchmark_color=false") == 0 || std::strcmp(a, "--benchmark_color=no") == 0 ||
              std::strcmp(a, "--benchmark_color=0") == 0))
      color = false;
  int n = static_cast<int>(args.size());
  args.push_back(nullptr);
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 2;

  if (!checkAgreement()) return 1;
  registerAll();
  CollectingReporter reporter(color ? benchmark::ConsoleReporter::OO_ColorTabular : benchmark::ConsoleReporter::OO_Tabular);
  const std::size_t ran = benchmark::RunSpecifiedBenchmarks(&reporter);
  printSummary(reporter, markdown);
  benchmark::Shutdown();
  if (ran == 0 || reporter.runs == 0) {
    std::fprintf(stderr, "rotlab_bench: no benchmark produced a result (the filter matched nothing, or all were skipped)\n");
    return 1;
  }
  return 0;
}
