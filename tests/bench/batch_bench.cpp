// rotlab_batch_bench: `rotlab convert --batch FILE --json` with its output written to a file,
// timed as whole processes, next to the physical limits of this machine.
//
//   rotlab_batch_bench [--lines=N] [--repeat=R] [--rss-lines=M] [--rotlab-cli=PATH] [--dir=DIR]
//
// For --to all and --to quat, on one thread (--threads 1) and on the default (one per core):
// the median wall time of R runs, lines/s, output MB/s, CPU time and the peak RSS of the
// process (wait4's ru_maxrss). The limits, measured in this process on the same data:
//  - write: the same number of bytes written from memory to a file in the same folder, in
//    1 MiB write(2) calls (the page cache's copy; no fsync, like the batch);
//  - formatting: the batch's own numbers (the doubles of one --to all line, for every line)
//    written as their shortest round-trip text by libstdc++'s std::to_chars, by rotlab's
//    shortestChars, and by shortestChars through the batch's cache of texts (a number repeated
//    in a line is copied): ns per double, and for all the numbers spread over the cores.
// The ratio compares the batch's wall time with the larger of the write and the formatting
// the batch does (the cached one).
// With --rss-lines=M (e.g. 1000000) one more run converts M lines --to all to /dev/null and
// prints its peak RSS: the memory of the streaming batch does not grow with the input.
#include <rotlab/rotlab.hpp>
#include <rotlab/support/shortest_double.hpp>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <utility>
#include <vector>

extern char** environ;

namespace {

using namespace rotlab;
using Clock = std::chrono::steady_clock;

struct Run {
  int exit_code = -1;
  double wall_s = 0, cpu_s = 0;
  long peak_rss_kb = 0;
};

Run spawn(const std::vector<std::string>& args, const std::string& stdout_path) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  Run run;
  pid_t pid = 0;
  const auto start = Clock::now();
  const int rc = posix_spawn(&pid, args[0].c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    std::fprintf(stderr, "rotlab_batch_bench: cannot start %s: %s\n", args[0].c_str(), std::strerror(rc));
    return run;
  }
  int status = 0;
  struct rusage usage {};
  while (::wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  run.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  run.cpu_s = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  run.peak_rss_kb = usage.ru_maxrss;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

// The numbers of one --to all line of `r`: matrix, quaternion, axis-angle, rotation vector
// and both branches of the 24 Euler conventions, in degrees.
std::vector<double> numbersOfLine(const Rotation& r) {
  std::vector<double> v;
  const Mat3 m = r.matrix();
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) v.push_back(at(m, row, col));
  const Quaternion& q = r.quaternion();
  v.insert(v.end(), {q.w, q.x, q.y, q.z});
  const AxisAngle aa = r.axisAngle();
  v.insert(v.end(), {aa.axis.x, aa.axis.y, aa.axis.z, radToDeg(aa.angle_rad)});
  const Vec3 rv = r.rotationVector();
  v.insert(v.end(), {radToDeg(rv.x), radToDeg(rv.y), radToDeg(rv.z)});
  for (const EulerSequence& s : EulerSequence::all()) {
    const EulerSolution e = r.euler(s);
    for (double a : e.angles_rad) v.push_back(radToDeg(a));
    if (e.alternative_rad)
      for (double a : *e.alternative_rad) v.push_back(radToDeg(a));
  }
  return v;
}

// Seconds to write `bytes` bytes from memory to `path` in 1 MiB writes; the best of 3.
double writeSeconds(const std::string& path, std::size_t bytes) {
  const std::string block(std::size_t{1} << 20, 'x');
  double best = 1e30;
  for (int k = 0; k < 3; ++k) {
    const auto start = Clock::now();
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) return 0;
    for (std::size_t left = bytes; left > 0;) {
      const std::size_t n = std::min(left, block.size());
      const ssize_t got = ::write(fd, block.data(), n);
      if (got <= 0) break;
      left -= static_cast<std::size_t>(got);
    }
    ::close(fd);
    best = std::min(best, std::chrono::duration<double>(Clock::now() - start).count());
  }
  std::filesystem::remove(path);
  return best;
}

enum class Formatter { ToChars, Shortest, ShortestCached };

// Seconds of `formatter` for the numbers of --to all on `lines` rotations of `seed`, made
// again block by block (so this process never holds them all: a child's peak RSS counts its
// parent's at the spawn); the best of 2 passes.
double formatSeconds(Formatter formatter, std::uint64_t seed, std::size_t lines, std::size_t& count) {
  double best = 1e30;
  std::vector<double> block;
  std::vector<char> out;
  for (int pass = 0; pass < 2; ++pass) {
    RandomRotations random(seed);
    support::ShortestCharsCache cache;
    double seconds = 0;
    count = 0;
    for (std::size_t done = 0; done < lines;) {
      block.clear();
      for (std::size_t i = 0; i < 1024 && done < lines; ++i, ++done) {
        const std::vector<double> v = numbersOfLine(Rotation::fromQuaternion(random.next()));
        block.insert(block.end(), v.begin(), v.end());
      }
      out.resize(block.size() * 25 + support::kShortestDoubleRoom);
      const auto start = Clock::now();
      const auto formatAll = [&](auto write) {  // one loop per formatter, no switch per number
        char* p = out.data();
        for (double x : block) {
          p = write(p, x);
          *p++ = ',';
        }
      };
      if (formatter == Formatter::ToChars) formatAll([](char* p, double x) { return std::to_chars(p, p + 25, x).ptr; });
      else if (formatter == Formatter::Shortest) formatAll([](char* p, double x) { return support::shortestChars(p, x); });
      else formatAll([&cache](char* p, double x) { return cache.write(p, x); });
      seconds += std::chrono::duration<double>(Clock::now() - start).count();
      count += block.size();
    }
    best = std::min(best, seconds);
  }
  return best;
}

// Writes `lines` random quaternions of `seed` in the text form, as `rotlab random` prints them.
bool writeInput(const std::string& path, std::uint64_t seed, std::size_t lines) {
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return false;
  RandomRotations random(seed);
  std::string text;
  bool ok = true;
  for (std::size_t i = 0; i < lines && ok; ++i) {
    text += formatRotation(Rotation::fromQuaternion(random.next()), RotationForm::Quaternion) + "\n";
    if (text.size() > (std::size_t{1} << 20) || i + 1 == lines) {
      ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
      text.clear();
    }
  }
  return std::fclose(f) == 0 && ok;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

long readLong(const char* text, const char* name, long lo, long hi) {
  char* end = nullptr;
  const long n = std::strtol(text, &end, 10);
  if (*end != '\0' || n < lo || n > hi) {
    std::fprintf(stderr, "rotlab_batch_bench: %s needs a whole number from %ld to %ld, got '%s'\n", name, lo, hi, text);
    std::exit(2);
  }
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t lines = 50000, rss_lines = 0;
  int repeat = 5;
  std::string cli = ROTLAB_CLI_PATH;
  if (const char* env = std::getenv("ROTLAB_CLI")) cli = env;
  std::filesystem::path dir = std::filesystem::temp_directory_path();
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--lines=", 0) == 0) lines = static_cast<std::size_t>(readLong(a.c_str() + 8, "--lines", 1, 10'000'000));
    else if (a.rfind("--repeat=", 0) == 0) repeat = static_cast<int>(readLong(a.c_str() + 9, "--repeat", 1, 100));
    else if (a.rfind("--rss-lines=", 0) == 0) rss_lines = static_cast<std::size_t>(readLong(a.c_str() + 12, "--rss-lines", 1, 100'000'000));
    else if (a.rfind("--rotlab-cli=", 0) == 0) cli = a.substr(13);
    else if (a.rfind("--dir=", 0) == 0) dir = a.substr(6);
    else {
      std::printf("rotlab_batch_bench [--lines=N] [--repeat=R] [--rss-lines=M] [--rotlab-cli=PATH] [--dir=DIR]\n"
                  "  --lines=N      random quaternion lines (default 50000)\n"
                  "  --repeat=R     runs per case, the median is printed (default 5)\n"
                  "  --rss-lines=M  also convert M lines --to all to /dev/null and print the peak RSS\n"
                  "  --rotlab-cli   the CLI (default %s, or $ROTLAB_CLI)\n"
                  "  --dir=DIR      where the input and output files go (default the temp folder)\n",
                  ROTLAB_CLI_PATH);
      return a == "--help" || a == "-h" ? 0 : 2;
    }
  }
  const std::string stem = (dir / ("rotlab_batch_bench_" + std::to_string(::getpid()))).string();
  const std::string input = stem + ".txt", output = stem + ".json";

  constexpr std::uint64_t kSeed = 20261217;
  if (!writeInput(input, kSeed, lines) || (rss_lines > 0 && !writeInput(stem + ".rss.txt", kSeed, rss_lines))) {
    std::fprintf(stderr, "rotlab_batch_bench: cannot write the input in %s\n", dir.c_str());
    return 1;
  }
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  std::printf("rotlab convert --batch FILE --json > FILE, %zu random quaternion lines, %u cores, median of %d runs\n",
              lines, cores, repeat);
  std::printf("%-10s %-8s %9s %12s %9s %9s %10s %12s\n", "--to", "threads", "wall_s", "lines/s", "out_MB", "MB/s", "cpu_s",
              "peak_rss_MB");
  int failures = 0;
  double all_wall_s = 0;
  std::size_t all_bytes = 0;
  for (const char* to : {"all", "quat"}) {
    for (const char* threads : {"1", ""}) {
      std::vector<std::string> args = {cli, "convert", "--batch", input, "--to", to, "--json"};
      if (*threads) args.insert(args.end(), {"--threads", threads});
      std::vector<double> wall, cpu;
      long rss_kb = 0;
      for (int k = 0; k < repeat; ++k) {
        // A new file each run: truncating the previous run's 227 MB (the filesystem freeing its
        // pages and blocks, ~0.05 s here) is not part of the conversion.
        std::filesystem::remove(output);
        const Run run = spawn(args, output);
        if (run.exit_code != 0) {
          std::fprintf(stderr, "rotlab_batch_bench: %s exited %d\n", cli.c_str(), run.exit_code);
          ++failures;
          break;
        }
        wall.push_back(run.wall_s);
        cpu.push_back(run.cpu_s);
        rss_kb = std::max(rss_kb, run.peak_rss_kb);
      }
      if (wall.empty()) continue;
      const std::size_t bytes = std::filesystem::file_size(output);
      const double w = median(wall);
      if (std::strcmp(to, "all") == 0 && !*threads) {
        all_wall_s = w;
        all_bytes = bytes;
      }
      std::printf("%-10s %-8s %9.3f %12.0f %9.1f %9.0f %10.3f %12.1f\n", to, *threads ? threads : "default", w,
                  static_cast<double>(lines) / w, static_cast<double>(bytes) / 1e6, static_cast<double>(bytes) / 1e6 / w,
                  median(cpu), static_cast<double>(rss_kb) / 1024.0);
    }
  }
  std::filesystem::remove(output);

  if (all_bytes > 0) {
    const double write_s = writeSeconds(output, all_bytes);
    std::size_t count = 0;
    std::printf("\nphysical limits for --to all (%.1f MB):\n", static_cast<double>(all_bytes) / 1e6);
    std::printf("  write from memory to a file: %.3f s (%.0f MB/s)\n", write_s, static_cast<double>(all_bytes) / 1e6 / write_s);
    double format_s = 0;
    for (const auto& [formatter, name] : {std::pair{Formatter::ToChars, "std::to_chars"}, std::pair{Formatter::Shortest, "rotlab shortestChars"},
                                          std::pair{Formatter::ShortestCached, "shortestChars + cache (the batch's)"}}) {
      const double cpu_s = formatSeconds(formatter, kSeed, lines, count);
      format_s = cpu_s / cores;  // the last: what the batch does
      std::printf("  %-36s %5.1f ns per double, %.3f s for the %zu numbers over %u cores\n", name,
                  cpu_s * 1e9 / static_cast<double>(count), format_s, count, cores);
    }
    const double limit_s = std::max(write_s, format_s);
    std::printf("  batch %.3f s = %.1fx the larger limit (%.3f s), %.1fx write + formatting (%.3f s)\n", all_wall_s,
                all_wall_s / limit_s, limit_s, all_wall_s / (write_s + format_s), write_s + format_s);
  }
  if (rss_lines > 0) {
    const Run run = spawn({cli, "convert", "--batch", stem + ".rss.txt", "--to", "all", "--json"}, "/dev/null");
    std::printf("\n%zu lines --to all to /dev/null: exit %d, %.2f s wall, %.0f lines/s, peak RSS %.1f MB\n", rss_lines,
                run.exit_code, run.wall_s, static_cast<double>(rss_lines) / run.wall_s, static_cast<double>(run.peak_rss_kb) / 1024.0);
    if (run.exit_code != 0) ++failures;
    std::filesystem::remove(stem + ".rss.txt");
  }
  std::filesystem::remove(input);
  return failures == 0 ? 0 : 1;
}
