// convert --batch on worker threads: the output, stderr and exit status are those of
// --threads 1 (every chunk converted on the main thread, in order) for any number of threads,
// on 10^5 mixed lines with bad ones (2 x 10^4 under the sanitizers), and the line numbers are
// those of the input.
#include "run_rotlab.hpp"
#include "../common/sanitized_build.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>

namespace rotlab_cli_test {
namespace {

// A 64-bit linear congruential generator (Knuth's MMIX constants): the lines are made here,
// not by rotlab.
class Lcg {
 public:
  explicit Lcg(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    state_ = state_ * 6364136223846793005ULL + 1442695040888963407ULL;
    return state_ >> 11;
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(next()) / 9007199254740992.0; }
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }

 private:
  std::uint64_t state_;
};

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

enum class Kind { Good, Bad, Skipped };

struct MixedInput {
  std::string text;
  std::vector<Kind> kinds;  // per input line
  std::vector<std::array<double, 4>> quaternions;  // of the "quat" lines, by line index (else 0)
};

MixedInput mixedLines(std::size_t count) {
  Lcg random(20261217);
  const auto sequences = allSequenceNames();
  MixedInput mixed;
  mixed.quaternions.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    std::string line;
    Kind kind = Kind::Good;
    switch (random.below(10)) {
      case 0:
      case 1:
      case 2: {
        std::array<double, 4> q{};
        for (double& c : q) c = random.uniform(-1, 1);
        mixed.quaternions[i] = q;
        line = "quat " + number(q[0]) + "," + number(q[1]) + "," + number(q[2]) + "," + number(q[3]);
        break;
      }
      case 3:
        line = "axis-angle " + number(random.uniform(0.1, 1)) + "," + number(random.uniform(-1, 1)) + ",0 " +
               number(random.uniform(-720, 720));
        break;
      case 4:
        line = "euler " + sequences[random.below(sequences.size())] + " " + number(random.uniform(-180, 180)) + "," +
               (random.below(8) == 0 ? "90" : number(random.uniform(-90, 90))) + "," + number(random.uniform(-180, 180));
        break;
      case 5:
        line = "rotvec " + number(random.uniform(-2, 2)) + ",0," + number(random.uniform(-2, 2)) + " rad\r";  // CRLF
        break;
      case 6:
        line = random.below(2) == 0 ? "matrix 1,0,0,0,0,-1,0,1,0" : "identity";
        break;
      case 7: {
        const char* bad[] = {"quat 1,2,3", "matrix 1,0,0,0,1,0,0,0,2", "quat 0,0,0,0", "turn 30",
                             "axis-angle 0,0,0 10", "euler ZXZ 1,2", "bad \xff\xfe utf-8", "quat 1,nan,0,0"};
        line = bad[random.below(std::size(bad))];
        kind = Kind::Bad;
        break;
      }
      default: {
        const char* skipped[] = {"", "   ", "# a comment", "  # indented", "\r"};
        line = skipped[random.below(std::size(skipped))];
        kind = Kind::Skipped;
      }
    }
    mixed.text += line + "\n";
    mixed.kinds.push_back(kind);
  }
  return mixed;
}

void expectSameRun(const Outcome& parallel, const Outcome& serial, const std::string& what) {
  EXPECT_EQ(parallel.exit_code, serial.exit_code) << what;
  EXPECT_EQ(parallel.err, serial.err) << what;
  EXPECT_EQ(parallel.out.size(), serial.out.size()) << what;
  EXPECT_TRUE(parallel.out == serial.out) << what << ": stdout differs";
}

TEST(BatchThreads, ManyMixedLinesGiveTheSameOutputOnAnyNumberOfThreads) {
  const std::size_t kLines = rotlab::test::sanitizedOr(100000, 20000);
  const MixedInput mixed = mixedLines(kLines);
  TempDir dir;
  const std::string path = dir.file("mixed.txt", mixed.text);
  const std::vector<std::string> to = {"--to", "quat", "--to", "euler:ZXZ,zyx", "--to", "axis-angle"};
  const auto args = [&](const std::string& input, const std::string& threads) {
    std::vector<std::string> a = {"convert", "--batch", input, "--threads", threads};
    a.insert(a.end(), to.begin(), to.end());
    return a;
  };
  const Outcome serial = runRotlab(args(path, "1"));
  expectSameRun(runRotlab(args(path, "2")), serial, "--threads 2");
  expectSameRun(runRotlab(args("-", "5"), mixed.text), serial, "--threads 5 from stdin");

  // The serial run against the input: one object per line that is not skipped, with its line
  // number, an error exactly for the bad lines, and the quaternions of the "quat" lines.
  EXPECT_EQ(serial.exit_code, 2);
  const auto out = lines(serial.out);
  std::size_t next = 0, bad = 0, good = 0;
  for (std::size_t i = 0; i < kLines; ++i) {
    if (mixed.kinds[i] == Kind::Skipped) continue;
    ASSERT_LT(next, out.size());
    const nlohmann::json json = parseJson(out[next++]);
    ASSERT_EQ(json.at("line").get<std::size_t>(), i + 1);
    ASSERT_EQ(json.contains("error"), mixed.kinds[i] == Kind::Bad) << json.dump();
    (mixed.kinds[i] == Kind::Bad ? bad : good) += 1;
    const auto& q = mixed.quaternions[i];
    if (q[0] == 0.0 && q[1] == 0.0) continue;
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    const double sign = q[0] < 0 ? -1.0 : 1.0;  // rotlab's quaternion has w >= 0
    for (std::size_t k = 0; k < 4; ++k)
      ASSERT_NEAR(json.at("quaternion").at(k).get<double>(), sign * q[k] / norm, 1e-15) << json.dump();
  }
  EXPECT_EQ(next, out.size());
  EXPECT_NE(serial.err.find(std::to_string(bad) + " of " + std::to_string(bad + good) + " lines"), std::string::npos)
      << serial.err;
}

TEST(BatchThreads, AnOverlongLineLateInTheInputStopsEveryThreadCount) {
  MixedInput mixed = mixedLines(30000);
  const std::size_t at = mixed.text.size() * 9 / 10;
  const std::size_t line_start = mixed.text.find('\n', at) + 1;
  mixed.text.insert(line_start, std::string(70000, 'x') + "\n");
  TempDir dir;
  const std::string path = dir.file("long.txt", mixed.text);
  const Outcome serial = runRotlab({"convert", "--batch", path, "--threads", "1", "--to", "rotvec"});
  EXPECT_EQ(serial.exit_code, 2);
  const std::size_t long_line = static_cast<std::size_t>(std::count(mixed.text.begin(), mixed.text.begin() + static_cast<std::ptrdiff_t>(line_start), '\n')) + 1;
  EXPECT_NE(serial.err.find("line " + std::to_string(long_line) + " of the batch input"), std::string::npos) << serial.err;
  ASSERT_FALSE(serial.out.empty());
  EXPECT_LT(parseJson(lines(serial.out).back()).at("line").get<std::size_t>(), long_line);
  for (const char* threads : {"2", "3", "8"})
    expectSameRun(runRotlab({"convert", "--batch", path, "--threads", threads, "--to", "rotvec"}), serial,
                  std::string("--threads ") + threads);
}

TEST(BatchThreads, ThreadsIsForBatchOnlyAndAtLeastOne) {
  EXPECT_EQ(runRotlab({"convert", "--quat", "1,0,0,0", "--threads", "2"}).exit_code, 2);
  EXPECT_EQ(runRotlab({"convert", "--batch", "-", "--threads", "0"}, "identity\n").exit_code, 2);
  const Outcome one = runRotlab({"convert", "--batch", "-", "--threads", "1", "--to", "quat"}, "identity\n");
  EXPECT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(parseJson(one.out).at("quaternion"), nlohmann::json::parse("[1.0, 0.0, 0.0, 0.0]"));
}

}  // namespace
}  // namespace rotlab_cli_test
