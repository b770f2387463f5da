#include "run_rotlab.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

extern char** environ;

namespace rotlab_cli_test {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

TempDir::TempDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "rotlab-cli-test-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string TempDir::file(const std::string& name, const std::string& content) const {
  const std::string path = path_ + "/" + name;
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

Outcome runRotlab(const std::vector<std::string>& args, const std::string& input, const std::string& exe) {
  TempDir dir;
  const std::string in_path = dir.file("stdin", input);
  const std::string out_path = dir.path() + "/stdout";
  const std::string err_path = dir.path() + "/stderr";

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, in_path.c_str(), O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);

  std::vector<std::string> argv_strings{exe};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_strings) argv.push_back(a.data());
  argv.push_back(nullptr);

  Outcome run;
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    ADD_FAILURE() << "could not start " << exe;
    return run;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
  }
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  run.out = readFile(out_path);
  run.err = readFile(err_path);
  return run;
}

bool mentionsNonFinite(const std::string& text) {
  static const std::regex non_finite(R"(\b(nan|inf|infinity)\b)", std::regex::icase);
  return std::regex_search(text, non_finite);
}

nlohmann::json parseJson(const std::string& text) {
  try {
    return nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not JSON (" << e.what() << "):\n" << text;
    return nullptr;
  }
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> result;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) result.push_back(line);
  return result;
}

M3 identityL() { return M3{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}; }

M3 mul(const M3& a, const M3& b) {
  M3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}

M3 transpose(const M3& a) {
  M3 t{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t[i][j] = a[j][i];
  return t;
}

M3 basic(char axis, L angle_rad) {
  const L c = std::cos(angle_rad), s = std::sin(angle_rad);
  switch (axis) {
    case 'x':
    case 'X': return M3{{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
    case 'y':
    case 'Y': return M3{{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
    case 'z':
    case 'Z': return M3{{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
  }
  throw std::invalid_argument("bad axis");
}

M3 rodrigues(std::array<L, 3> axis, L angle_rad) {
  const L n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  for (auto& v : axis) v /= n;
  const M3 k{{{0, -axis[2], axis[1]}, {axis[2], 0, -axis[0]}, {-axis[1], axis[0], 0}}};
  const M3 k2 = mul(k, k);
  M3 r = identityL();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] += std::sin(angle_rad) * k[i][j] + (1 - std::cos(angle_rad)) * k2[i][j];
  return r;
}

M3 eulerMatrix(const std::string& seq, L a, L b, L c) {
  const bool intrinsic = std::isupper(static_cast<unsigned char>(seq[0])) != 0;
  if (intrinsic) return mul(mul(basic(seq[0], a), basic(seq[1], b)), basic(seq[2], c));
  return mul(mul(basic(seq[2], c), basic(seq[1], b)), basic(seq[0], a));
}

M3 quaternionMatrix(L w, L x, L y, L z) {
  const L n = std::sqrt(w * w + x * x + y * y + z * z);
  w /= n, x /= n, y /= n, z /= n;
  return M3{{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
             {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
             {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}

L maxAbsDiff(const M3& a, const M3& b) {
  L d = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) d = std::max(d, std::abs(a[i][j] - b[i][j]));
  return d;
}

L orthogonalityErrorMax(const M3& r) { return maxAbsDiff(mul(transpose(r), r), identityL()); }

L det(const M3& r) {
  return r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
         r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
}

M3 jsonMatrix(const nlohmann::json& rows) {
  M3 m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = rows.at(i).at(j).get<double>();
  return m;
}

std::array<L, 3> applyMatrix(const M3& r, const std::array<L, 3>& v) {
  std::array<L, 3> out{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out[i] += r[i][j] * v[j];
  return out;
}

std::vector<std::string> allSequenceNames() {
  std::vector<std::string> names;
  for (const char* s : {"zxz", "xyx", "yzy", "zyz", "xzx", "yxy", "xyz", "yzx", "zxy", "xzy", "zyx", "yxz"}) {
    std::string upper(s);
    for (auto& ch : upper) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    names.push_back(upper);
  }
  for (const char* s : {"zxz", "xyx", "yzy", "zyz", "xzx", "yxy", "xyz", "yzx", "zxy", "xzy", "zyx", "yxz"})
    names.emplace_back(s);
  return names;
}

bool isProperEuler(const std::string& sequence) {
  return std::tolower(static_cast<unsigned char>(sequence[0])) == std::tolower(static_cast<unsigned char>(sequence[2]));
}

}  // namespace rotlab_cli_test
