// rotlab_serve_bench: a class of simulated students against a real `rotlab serve`.
//
//   rotlab_serve_bench [--students=N] [--answers=A] [--interval-ms=M] [--exercises=FILE]
//                      [--dir=DIR] [--markdown]
//
// Starts the build's `rotlab serve --port 0` with a fresh --db in DIR (default: the temporary
// folder) and the exercise file (default: examples/exercises/lecture.json). N students (300)
// join, each on its own kept-alive connection and thread, and fetch the exercises; then all of
// them answer at once, A answers each (20), one answer at least M ms (60) after the previous one
// of the same student, so no student exceeds the server's 20 answers/s. Two answers in three
// are the key's own text, the others a readable wrong answer; both are made from the exercise
// file's key on this side (lib/exercise's solve and check, never the server's reply), and every
// reply's verdict, points, attempt number and diagnosis are compared with that expectation.
// Prints answers/s over the answering phase, the latency of an answer (send to the whole
// reply) at p50/p90/p99/max, errors, mismatches, the server's peak RSS (VmHWM) and its CPU
// time per answer next to this client's, and the machine's load average and CPU pressure
// before the run. Exits 1 on any error or mismatch, so its smoke run in CTest fails when the
// server answers wrongly.
#include "robust_support.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <fstream>
#include <latch>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace rotlab::serve_test;
using Clock = std::chrono::steady_clock;
using nlohmann::json;

struct Options {
  int students = 300;
  int answers = 20;
  int interval_ms = 60;
  std::string exercises = ROTLAB_SOURCE_DIR "/examples/exercises/lecture.json";
  std::string dir;
  bool markdown = false;
};

bool takeValue(const char* arg, const char* name, std::string& out) {
  const std::size_t n = std::strlen(name);
  if (std::strncmp(arg, name, n) != 0 || arg[n] != '=') return false;
  out = arg + n + 1;
  return true;
}

Options parseOptions(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    std::string v;
    if (takeValue(argv[i], "--students", v)) o.students = std::max(1, std::atoi(v.c_str()));
    else if (takeValue(argv[i], "--answers", v)) o.answers = std::max(1, std::atoi(v.c_str()));
    else if (takeValue(argv[i], "--interval-ms", v)) o.interval_ms = std::max(0, std::atoi(v.c_str()));
    else if (takeValue(argv[i], "--exercises", v)) o.exercises = v;
    else if (takeValue(argv[i], "--dir", v)) o.dir = v;
    else if (std::strcmp(argv[i], "--markdown") == 0) o.markdown = true;
    else {
      std::fprintf(stderr,
                   "usage: rotlab_serve_bench [--students=N] [--answers=A] [--interval-ms=M] [--exercises=FILE] "
                   "[--dir=DIR] [--markdown]\n");
      std::exit(2);
    }
  }
  return o;
}

std::string loadAverage() {
  std::ifstream in("/proc/loadavg");
  double one = 0, five = 0, fifteen = 0;
  in >> one >> five >> fifteen;
  // The share of the last 10 s in which some runnable task waited for a core (Linux PSI).
  std::ifstream pressure("/proc/pressure/cpu");
  std::string word, avg10;
  pressure >> word >> avg10;
  char text[96];
  std::snprintf(text, sizeof text, "%.2f, %.2f, %.2f; CPU pressure %s%%", one, five, fifteen,
                avg10.rfind("avg10=", 0) == 0 ? avg10.substr(6).c_str() : "?");
  return text;
}

// User + system CPU seconds of this process (all its threads).
double ownCpuSeconds() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

double percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0;
  const std::size_t rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return sorted[std::min(sorted.size() - 1, rank == 0 ? 0 : rank - 1)];
}

// What went wrong, counted, with the first few messages kept for the report.
class Problems {
 public:
  void add(const std::string& message) {
    std::lock_guard lock(mutex_);
    if (messages_.size() < 10) messages_.push_back(message);
    ++count_;
  }
  int count() const { return count_; }
  void print() const {
    for (const std::string& m : messages_) std::fprintf(stderr, "  %s\n", m.c_str());
  }

 private:
  mutable std::mutex mutex_;
  std::vector<std::string> messages_;
  int count_ = 0;
};

// Compares one reply to POST /api/answers with what the engine on this side expects.
std::string mismatch(const HttpResponse& r, const PlannedAnswers& p, bool right, int attempt) {
  const auto j = r.json();
  if (!j || !j->is_object()) return "reply is not a JSON object: " + r.body.substr(0, 200);
  const std::string verdict = j->value("verdict", "");
  if (verdict != (right ? "correct" : "wrong")) return p.id + ": verdict '" + verdict + "', expected " + (right ? "correct" : "wrong");
  if (!j->contains("correct") || (*j)["correct"] != right) return p.id + ": \"correct\" disagrees with the verdict";
  if (!j->contains("points") || !(*j)["points"].is_number() || std::abs((*j)["points"].get<double>() - (right ? p.points : 0.0)) > 1e-9)
    return p.id + ": points " + (j->contains("points") ? (*j)["points"].dump() : "missing");
  if (!j->contains("attempt") || (*j)["attempt"] != attempt) return p.id + ": attempt " + j->value("attempt", json()).dump() + ", expected " + std::to_string(attempt);
  const json mistake = j->value("mistake", json());
  if (!right && !p.wrong_mistake.empty() && mistake != p.wrong_mistake)
    return p.id + ": mistake " + mistake.dump() + ", expected " + p.wrong_mistake;
  if ((right || p.wrong_mistake.empty()) && !mistake.is_null()) return p.id + ": unexpected mistake " + mistake.dump();
  return "";
}

int run(const Options& o) {
  const std::vector<PlannedAnswers> plan = planAnswers(o.exercises);
  const std::filesystem::path db = (o.dir.empty() ? std::filesystem::temp_directory_path() : std::filesystem::path(o.dir)) /
                                   ("rotlab_serve_bench-" + std::to_string(::getpid()) + ".db");
  const std::string load_before = loadAverage();
  ServeProcess server({"--exercises", o.exercises, "--db", db.string()});
  const auto remove_db = [&] {
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(db.string() + suffix);
  };
  if (!server.started) {
    remove_db();
    throw std::runtime_error("rotlab serve did not start: " + server.output);
  }

  const std::size_t n = static_cast<std::size_t>(o.students);
  std::vector<std::vector<double>> latency_ms(n);
  std::vector<int> reconnects(n, 0);
  Problems errors, mismatches;
  std::latch joined(static_cast<std::ptrdiff_t>(n) + 1), go(1);
  std::atomic<int> acknowledged{0};
  std::set<std::string> plan_ids;
  for (const auto& p : plan) plan_ids.insert(p.id);

  std::vector<std::thread> threads;
  for (std::size_t s = 0; s < n; ++s)
    threads.emplace_back([&, s] {
      HttpConnection conn(server.port);
      char name[32];
      std::snprintf(name, sizeof name, "student-%03zu", s + 1);
      std::string token;
      if (auto r = conn.request("POST", "/api/join", json{{"name", name}}.dump()); r && r->status == 201 && r->json())
        token = r->json()->value("token", "");
      else
        errors.add(std::string("join ") + name + ": " + (r ? std::to_string(r->status) + " " + r->body.substr(0, 200) : "no reply"));
      if (!token.empty()) {
        const auto r = conn.request("GET", "/api/exercises", "", token);
        std::set<std::string> ids;
        const json reply = r && r->status == 200 ? r->json().value_or(json()) : json();
        if (reply.is_object() && reply.contains("exercises") && reply["exercises"].is_array())
          for (const json& e : reply["exercises"]) ids.insert(e.value("id", ""));
        if (ids != plan_ids) errors.add(std::string("exercises of ") + name + ": " + (r ? r->body.substr(0, 200) : "no reply"));
      }
      joined.count_down();
      go.wait();
      if (token.empty()) return;
      std::vector<int> attempts(plan.size(), 0);
      Clock::time_point previous_send{};
      for (int k = 0; k < o.answers; ++k) {
        const std::size_t e = (s + static_cast<std::size_t>(k)) % plan.size();
        const bool right = (s + 2 * static_cast<std::size_t>(k)) % 3 != 0;
        const std::string body = json{{"exercise", plan[e].id}, {"answer", right ? plan[e].right : plan[e].wrong}}.dump();
        std::this_thread::sleep_until(previous_send + std::chrono::milliseconds(o.interval_ms));
        previous_send = Clock::now();
        const auto r = conn.request("POST", "/api/answers", body, token);
        latency_ms[s].push_back(std::chrono::duration<double, std::milli>(Clock::now() - previous_send).count());
        if (!r || r->status != 200) {
          errors.add(std::string(name) + " " + plan[e].id + ": " + (r ? std::to_string(r->status) + " " + r->body.substr(0, 200) : "no reply"));
          continue;
        }
        ++acknowledged;
        if (const std::string m = mismatch(*r, plan[e], right, ++attempts[e]); !m.empty()) mismatches.add(std::string(name) + " " + m);
      }
      reconnects[s] = conn.reconnects();
    });

  joined.arrive_and_wait();
  const double cpu_before = cpuSeconds(server.pid);
  const double client_cpu_before = ownCpuSeconds();
  const auto start = Clock::now();
  go.count_down();
  for (std::thread& t : threads) t.join();
  const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  const double cpu_s = cpuSeconds(server.pid) - cpu_before;
  const double client_cpu_s = ownCpuSeconds() - client_cpu_before;

  // The teacher's count of the answers must be every acknowledged one.
  HttpConnection teacher(server.port);
  const auto info = teacher.request("GET", "/api/teacher/info", "", server.teacher_token);
  const long counted = info && info->status == 200 && info->json() ? info->json()->value("answers", -1L) : -1L;
  if (counted != acknowledged) errors.add("teacher info counts " + std::to_string(counted) + " answers, acknowledged " + std::to_string(acknowledged.load()));
  const long peak_rss_kb = peakRssKb(server.pid);
  teacher.close();
  const int exit_code = server.stop();
  remove_db();
  if (exit_code != 0) errors.add("SIGTERM: exit status " + std::to_string(exit_code));

  std::vector<double> all;
  for (const auto& v : latency_ms) all.insert(all.end(), v.begin(), v.end());
  std::sort(all.begin(), all.end());
  int total_reconnects = 0;
  for (int r : reconnects) total_reconnects += r;
  const double per_s = static_cast<double>(acknowledged) / wall_s;

  std::printf("rotlab_serve_bench: %d students x %d answers (one answer >= %d ms after the previous), load average before: %s\n",
              o.students, o.answers, o.interval_ms, load_before.c_str());
  std::printf("  answers acknowledged   %d of %zu in %.3f s: %.0f answers/s\n", acknowledged.load(), all.size(), wall_s, per_s);
  std::printf("  latency ms             p50 %.2f  p90 %.2f  p99 %.2f  max %.2f\n", percentile(all, 0.5), percentile(all, 0.9),
              percentile(all, 0.99), all.empty() ? 0.0 : all.back());
  std::printf("  errors %d, verdict mismatches %d, reconnects %d\n", errors.count(), mismatches.count(), total_reconnects);
  std::printf("  server peak RSS %.1f MiB, CPU %.3f s (%.0f us per answer, %.2f cores); this client's CPU %.3f s (%.2f cores)\n",
              static_cast<double>(peak_rss_kb) / 1024.0, cpu_s, acknowledged > 0 ? 1e6 * cpu_s / acknowledged : 0.0, cpu_s / wall_s,
              client_cpu_s, client_cpu_s / wall_s);
  if (o.markdown)
    std::printf("\n| students x answers | answers/s | p50 ms | p90 ms | p99 ms | max ms | errors | peak RSS MiB | load before |\n"
                "|---|---:|---:|---:|---:|---:|---:|---:|---|\n| %d x %d | %.0f | %.2f | %.2f | %.2f | %.2f | %d | %.1f | %s |\n",
                o.students, o.answers, per_s, percentile(all, 0.5), percentile(all, 0.9), percentile(all, 0.99),
                all.empty() ? 0.0 : all.back(), errors.count() + mismatches.count(), static_cast<double>(peak_rss_kb) / 1024.0,
                load_before.c_str());
  errors.print();
  mismatches.print();
  return errors.count() == 0 && mismatches.count() == 0 && acknowledged > 0 ? 0 : 1;
}
}  // namespace

int main(int argc, char** argv) {
  const Options o = parseOptions(argc, argv);
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rotlab_serve_bench: %s\n", e.what());
    return 1;
  }
}
