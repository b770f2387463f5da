#pragma once
// Private helpers of the exercise engine: numbers and vectors as people read them.

#include <rotlab/angle.hpp>
#include <rotlab/euler.hpp>
#include <rotlab/quaternion.hpp>
#include <rotlab/text_form.hpp>
#include <rotlab/types.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace rotlab::exercise::detail {

/// Fixed point with at most `decimals` decimals, trailing zeros dropped, never "-0" or NaN
/// (a non-finite value prints as "?" - it would be a bug, but must not print "nan").
inline std::string num(double value, int decimals = 4) {
  if (!std::isfinite(value)) return "?";
  // Beyond 1e15 fixed point is a wall of digits: a huge (wrong) answer is shown as 5.77e+304.
  if (std::abs(value) >= 1e15) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
    return buffer;
  }
  std::string s = formatNumberFixed(value, decimals);
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

inline std::string join(const std::vector<double>& values, int decimals = 4, const char* sep = ", ") {
  std::string s;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) s += sep;
    s += num(values[i], decimals);
  }
  return s;
}

inline std::string vec(const Vec3& v, int decimals = 4) {
  return "(" + num(v.x, decimals) + ", " + num(v.y, decimals) + ", " + num(v.z, decimals) + ")";
}

inline std::string quat(const Quaternion& q, int decimals = 4) {
  return "(" + num(q.w, decimals) + ", " + num(q.x, decimals) + ", " + num(q.y, decimals) + ", " +
         num(q.z, decimals) + ")";
}

inline Quaternion fromWxyzList(const std::vector<double>& v) { return Quaternion::fromWxyz(v[0], v[1], v[2], v[3]); }

inline bool isInteger(double v) { return std::isfinite(v) && std::abs(v - std::round(v)) < 1e-12 && std::abs(v) < 1e6; }

/// A direction as written by a teacher: integer vectors are shown with their normalization,
/// "(1, 1, 1)/√3" or "(1, 2, 2)/3"; unit or other vectors plainly.
inline std::string direction(const Vec3& v) {
  if (isInteger(v.x) && isInteger(v.y) && isInteger(v.z)) {
    const long n2 = std::lround(v.x * v.x + v.y * v.y + v.z * v.z);
    if (n2 == 1) return vec(v, 0);
    const long root = std::lround(std::sqrt(static_cast<double>(n2)));
    if (root * root == n2) return vec(v, 0) + "/" + std::to_string(root);
    return vec(v, 0) + "/√" + std::to_string(n2);
  }
  return vec(v, 6);
}

/// "80°" or "1.3963 rad".
inline std::string angle(double angle_rad, bool radians, int decimals = 4) {
  return radians ? num(angle_rad, decimals) + " rad" : num(radToDeg(angle_rad), decimals) + "°";
}

/// An angle in the unit a person sees for the exercise.
inline double shown(double angle_rad, bool radians) { return radians ? angle_rad : radToDeg(angle_rad); }
inline double fromShown(double value, bool radians) { return radians ? value : degToRad(value); }

/// A quaternion as 1 + 2i − j + 3k (eq. (16)).
inline std::string quatAlgebraic(const Quaternion& q, int decimals = 4) {
  std::string s;
  const double c[4] = {q.w, q.x, q.y, q.z};
  const char* unit[4] = {"", "i", "j", "k"};
  for (int i = 0; i < 4; ++i) {
    if (c[i] == 0.0) continue;
    const double a = std::abs(c[i]);
    if (s.empty())
      s += c[i] < 0 ? "−" : "";
    else
      s += c[i] < 0 ? " − " : " + ";
    if (!(i > 0 && a == 1.0)) s += num(a, decimals);
    s += unit[i];
  }
  return s.empty() ? "0" : s;
}

/// Columns on a terminal: UTF-8 code points (every character rotlab prints is one column wide).
inline std::size_t displayWidth(const std::string& s) {
  std::size_t n = 0;
  for (unsigned char c : s)
    if ((c & 0xC0) != 0x80) ++n;
  return n;
}

/// Matrix entries with a fixed number of decimals (so that columns line up), never "-0".
inline std::vector<std::vector<std::string>> matrixCells(const Mat3& m, int decimals) {
  std::vector<std::vector<std::string>> rows(3);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rows[static_cast<std::size_t>(r)].push_back(formatNumberFixed(at(m, r, c), decimals));
  return rows;
}

/// The rows of a matrix as aligned text lines, e.g. "⎡ 0.1  0.2 ⎤".
inline std::vector<std::string> matrixLines(const Mat3& m, int decimals = 4) {
  const auto cells = matrixCells(m, decimals);
  std::size_t width = 0;
  for (const auto& row : cells)
    for (const auto& c : row) width = std::max(width, c.size());
  std::vector<std::string> lines;
  const char* left[3] = {"⎡", "⎢", "⎣"};
  const char* right[3] = {"⎤", "⎥", "⎦"};
  for (int r = 0; r < 3; ++r) {
    std::string line = left[r];
    for (const auto& c : cells[static_cast<std::size_t>(r)]) line += " " + std::string(width - c.size(), ' ') + c;
    line += std::string(" ") + right[r];
    lines.push_back(line);
  }
  return lines;
}

inline std::string upperAxis(Axis a) { return std::string(1, static_cast<char>(axisLetter(a) - 'a' + 'A')); }

/// "R_z(α) R_x(β) R_z(γ)": the product of an Euler sequence with angles α, β, γ in the order
/// written (intrinsic ABC: R_A(α) R_B(β) R_C(γ); extrinsic abc: R_c(γ) R_b(β) R_a(α)).
inline std::string sequenceFormula(const EulerSequence& s, const char* a = "α", const char* b = "β", const char* c = "γ") {
  const auto r = [](Axis axis, const char* angle) { return std::string("R_") + axisLetter(axis) + "(" + angle + ")"; };
  if (s.isIntrinsic()) return r(s.axis(0), a) + " " + r(s.axis(1), b) + " " + r(s.axis(2), c);
  return r(s.axis(2), c) + " " + r(s.axis(1), b) + " " + r(s.axis(0), a);
}

}  // namespace rotlab::exercise::detail
