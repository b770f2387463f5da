#pragma once
// The tests' own, independent rotation arithmetic: plain arrays, the lecture's formulas typed in
// again (eq. (3)-(5), Rodrigues, eq. (23)-(26), eq. (34), slerp), no rotlab code. The solvers are checked
// against these, never against their own output.

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <cmath>
#include <numbers>
#include <string>

namespace own {

using M3 = std::array<std::array<double, 3>, 3>;  // [row][col]
using V3 = std::array<double, 3>;
using Q4 = std::array<double, 4>;                 // w, x, y, z

inline constexpr double pi = std::numbers::pi;
inline double rad(double deg) { return deg * pi / 180.0; }
inline double deg(double r) { return r * 180.0 / pi; }

inline M3 rx(double a) { return {{{1, 0, 0}, {0, std::cos(a), -std::sin(a)}, {0, std::sin(a), std::cos(a)}}}; }  // eq. (3)
inline M3 ry(double a) { return {{{std::cos(a), 0, std::sin(a)}, {0, 1, 0}, {-std::sin(a), 0, std::cos(a)}}}; }  // eq. (4)
inline M3 rz(double a) { return {{{std::cos(a), -std::sin(a), 0}, {std::sin(a), std::cos(a), 0}, {0, 0, 1}}}; }  // eq. (5)
inline M3 basic(char axis, double a) {
  axis = static_cast<char>(std::tolower(axis));
  return axis == 'x' ? rx(a) : axis == 'y' ? ry(a) : rz(a);
}

inline M3 mul(const M3& a, const M3& b) {
  M3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}
inline M3 transpose(const M3& a) {
  M3 t{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t[i][j] = a[j][i];
  return t;
}
inline V3 apply(const M3& m, const V3& v) {
  V3 r{};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) r[i] += m[i][k] * v[k];
  return r;
}
inline double det(const M3& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}
inline double maxDiff(const M3& a, const M3& b) {
  double d = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) d = std::max(d, std::abs(a[i][j] - b[i][j]));
  return d;
}
inline M3 fromRows(const double* r) {
  M3 m{};
  for (int i = 0; i < 9; ++i) m[i / 3][i % 3] = r[i];
  return m;
}

inline double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const V3& a) { return std::sqrt(dot(a, a)); }
inline V3 unit(const V3& a) {
  const double n = norm(a);
  return {a[0] / n, a[1] / n, a[2] / n};
}
inline V3 scale(double s, const V3& a) { return {s * a[0], s * a[1], s * a[2]}; }

/// Rodrigues: R = I + sin a K + (1 - cos a) K^2, with the axis normalized here.
inline M3 rodrigues(const V3& axis, double a) {
  const V3 n = unit(axis);
  const M3 K = {{{0, -n[2], n[1]}, {n[2], 0, -n[0]}, {-n[1], n[0], 0}}};
  const M3 K2 = mul(K, K);
  M3 R{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R[i][j] = (i == j ? 1.0 : 0.0) + std::sin(a) * K[i][j] + (1 - std::cos(a)) * K2[i][j];
  return R;
}

/// Euler matrix from the sequence name: UPPERCASE intrinsic R_A(a) R_B(b) R_C(c); lowercase
/// extrinsic R_c(c) R_b(b) R_a(a).
inline M3 euler(const std::string& seq, double a, double b, double c) {
  const bool intrinsic = std::isupper(static_cast<unsigned char>(seq[0]));
  if (intrinsic) return mul(mul(basic(seq[0], a), basic(seq[1], b)), basic(seq[2], c));
  return mul(mul(basic(seq[2], c), basic(seq[1], b)), basic(seq[0], a));
}

/// The Hamilton product, eq. (23)-(26), typed in term by term.
inline Q4 hamilton(const Q4& q, const Q4& p) {
  const double qs = q[0], qx = q[1], qy = q[2], qz = q[3];
  const double ps = p[0], px = p[1], py = p[2], pz = p[3];
  return {qs * ps - qx * px - qy * py - qz * pz,  // (23)
          qy * pz - qz * py + ps * qx + qs * px,  // (24)
          qz * px - qx * pz + ps * qy + qs * py,  // (25)
          qx * py - qy * px + ps * qz + qs * pz}; // (26)
}
inline Q4 conj(const Q4& q) { return {q[0], -q[1], -q[2], -q[3]}; }
inline Q4 neg(const Q4& q) { return {-q[0], -q[1], -q[2], -q[3]}; }
inline double qnorm(const Q4& q) { return std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]); }
inline Q4 qscale(double s, const Q4& q) { return {s * q[0], s * q[1], s * q[2], s * q[3]}; }
inline double qdot(const Q4& a, const Q4& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]; }
/// Eq. (34).
inline Q4 fromAxisAngle(const V3& axis, double a) {
  const V3 n = unit(axis);
  return {std::cos(a / 2), std::sin(a / 2) * n[0], std::sin(a / 2) * n[1], std::sin(a / 2) * n[2]};
}
/// Eq. (37): x -> q (0, x) q*.
inline V3 rotate(const Q4& q, const V3& v) {
  const Q4 r = hamilton(hamilton(q, {0, v[0], v[1], v[2]}), conj(q));
  return {r[1], r[2], r[3]};
}
/// Unit quaternion -> matrix, by rotating the basis vectors with eq. (37).
inline M3 matrixOf(const Q4& q) {
  M3 m{};
  for (int c = 0; c < 3; ++c) {
    V3 e{0, 0, 0};
    e[c] = 1;
    const V3 r = rotate(q, e);
    for (int i = 0; i < 3; ++i) m[i][c] = r[i];
  }
  return m;
}
inline double qMaxDiffUpToSign(const Q4& a, const Q4& b) {
  double d1 = 0, d2 = 0;
  for (int i = 0; i < 4; ++i) {
    d1 = std::max(d1, std::abs(a[i] - b[i]));
    d2 = std::max(d2, std::abs(a[i] + b[i]));
  }
  return std::min(d1, d2);
}
/// slerp(q0, q1, t) = (sin((1-t)W) q0 + sin(tW) q1)/sin W, shorter arc when asked.
inline Q4 slerp(const Q4& q0, Q4 q1, double t, bool shortest) {
  if (shortest && qdot(q0, q1) < 0) q1 = neg(q1);
  const double c = std::clamp(qdot(q0, q1), -1.0, 1.0);
  const double W = std::acos(c);
  if (std::sin(W) < 1e-9) return q0;
  const double a = std::sin((1 - t) * W) / std::sin(W), b = std::sin(t * W) / std::sin(W);
  return {a * q0[0] + b * q1[0], a * q0[1] + b * q1[1], a * q0[2] + b * q1[2], a * q0[3] + b * q1[3]};
}
inline Q4 nlerp(const Q4& q0, Q4 q1, double t, bool shortest) {
  if (shortest && qdot(q0, q1) < 0) q1 = neg(q1);
  Q4 r{};
  for (int i = 0; i < 4; ++i) r[i] = (1 - t) * q0[i] + t * q1[i];
  return qscale(1.0 / qnorm(r), r);
}

/// "1, 2, 3" style list.
template <std::size_t N>
std::string list(const std::array<double, N>& v, int digits = 10) {
  std::string s;
  char buf[64];
  for (std::size_t i = 0; i < N; ++i) {
    std::snprintf(buf, sizeof buf, "%.*f", digits, v[i]);
    s += (i ? ", " : "") + std::string(buf);
  }
  return s;
}
inline std::string listM(const M3& m, int digits = 10) {
  std::array<double, 9> r{};
  for (int i = 0; i < 9; ++i) r[static_cast<std::size_t>(i)] = m[static_cast<std::size_t>(i / 3)][static_cast<std::size_t>(i % 3)];
  return list(r, digits);
}

}  // namespace own
