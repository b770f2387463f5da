#pragma once
// Runs the rotlab executable and captures what it printed, plus the independent long double
// reference mathematics the CLI tests check its output against (deliberately not rotlab's).

#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <vector>

namespace rotlab_cli_test {

struct Outcome {
  int exit_code = -1;  // 128 + signal when the program was killed by a signal (a crash)
  std::string out;
  std::string err;
};

/// Runs `exe` (default: the built rotlab) with `args`, feeding `input` on stdin.
Outcome runRotlab(const std::vector<std::string>& args, const std::string& input = "", const std::string& exe = ROTLAB_EXE);

/// True when `text` contains the word nan or inf (any case): printed non-finite numbers.
bool mentionsNonFinite(const std::string& text);

/// Parses one JSON document, failing the test with the text when it is not JSON.
nlohmann::json parseJson(const std::string& text);
/// Splits into lines (without the newline); no final empty line.
std::vector<std::string> lines(const std::string& text);

/// A fresh temporary directory, removed by the destructor.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string file(const std::string& name, const std::string& content) const;  // writes it, returns its path

 private:
  std::string path_;
};

// ---- independent reference mathematics (long double) ------------------------------------------
using L = long double;
using M3 = std::array<std::array<L, 3>, 3>;  // m[row][col]
inline constexpr L kPiL = 3.141592653589793238462643383279502884L;
inline L degToRadL(L deg) { return deg * kPiL / 180.0L; }

M3 identityL();
M3 mul(const M3& a, const M3& b);
M3 transpose(const M3& a);
/// The basic rotation about 'x', 'y' or 'z' (either case), eq. (3)-(5).
M3 basic(char axis, L angle_rad);
/// Rodrigues' formula R = I + sin a K + (1 - cos a) K^2 for the normalized axis.
M3 rodrigues(std::array<L, 3> axis, L angle_rad);
/// Euler angles per lib/include/rotlab/euler.hpp: intrinsic "ABC" R = R_A(a) R_B(b) R_C(c);
/// extrinsic "abc" R = R_c(c) R_b(b) R_a(a).
M3 eulerMatrix(const std::string& sequence, L a_rad, L b_rad, L c_rad);
/// The rotation matrix of a unit quaternion (w, x, y, z), normalized first.
M3 quaternionMatrix(L w, L x, L y, L z);
L maxAbsDiff(const M3& a, const M3& b);
/// ||R^T R - I|| as the largest entry.
L orthogonalityErrorMax(const M3& r);
L det(const M3& r);
/// The "matrix" value of rotlab's JSON.
M3 jsonMatrix(const nlohmann::json& rows);
std::array<L, 3> applyMatrix(const M3& r, const std::array<L, 3>& v);

/// The 24 sequence names: 12 intrinsic (uppercase), 12 extrinsic (lowercase).
std::vector<std::string> allSequenceNames();
bool isProperEuler(const std::string& sequence);

}  // namespace rotlab_cli_test
