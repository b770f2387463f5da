#pragma once
// rotlab::detail::arctan2(y, x): atan2 for the library's conversions, inline and without branches
// on the data in its common path, so that a loop over rotations is not dominated by calls into
// libm (a glibc atan2 costs about as much as a whole matrix -> quaternion conversion).
//
// Method. With m = min(|x|, |y|) and M = max(|x|, |y|), atan(m/M) in [0, pi/4] is reduced once
// about c in {0, 1/2, 1}: atan(m/M) = atan(c) + atan(u), u = (m - c M)/(M + c m), |u| <= 7/16
// (c M and c m are exact). atan(u) is fdlibm's odd polynomial of degree 23 for |u| <= 7/16
// (coefficients of fdlibm's s_atan.c, Sun Microsystems 1993, freely redistributable); atan(c)
// and the octant offsets pi/2 and pi are carried as a high and a low double, and the high parts
// are added exactly (two-sum), so the result is rounded essentially once: within 1 ulp of the
// exact angle (tests/lib/test_arctan2.cpp compares with long double atan2l).
//
// Zeros, infinities, NaN and operands beyond 2^1000 go to std::atan2 (same results there).

#include <algorithm>
#include <cmath>

namespace rotlab::detail {

// Tables indexed by comparisons rather than ?: on doubles, which compilers turn into branches
// (mispredicted half of the time on random rotations).
struct ArctanOffset {
  double hi, lo;  // base + sign * atan(c), rounded to hi, with the remainder in lo
};
// atan(c) for c = 0, 1/2, 1 (fdlibm's atanhi / atanlo), pi/2 and pi, each as high + low.
inline constexpr double kArctanReduction[3] = {0.0, 0.5, 1.0};
inline constexpr ArctanOffset kArctanOfReduction[3] = {
    {0.0, 0.0}, {4.63647609000806093515e-01, 2.26987774529616870924e-17}, {7.85398163397448278999e-01, 3.06161699786838301793e-17}};
inline constexpr ArctanOffset kHalfPi{1.57079632679489655800e+00, 6.12323399573676603587e-17};
inline constexpr ArctanOffset kPiParts{3.14159265358979311600e+00, 1.22464679914735317720e-16};
// By octant (swapped + 2 * (x < 0)): the angle in [0, pi] is base + sign * atan(small / big):
// x >= 0: 0 + atan (not swapped), pi/2 - atan (swapped); x < 0: pi - atan or pi/2 + atan.
inline constexpr ArctanOffset kArctanBase[4] = {{0.0, 0.0}, kHalfPi, kPiParts, kHalfPi};
inline constexpr double kArctanSign[4] = {1.0, -1.0, -1.0, 1.0};

// base + sign * atan(c) for every octant and reduction, the high sum exact by two-sum (evaluated
// by the compiler in IEEE double, like the code below).
constexpr ArctanOffset arctanOffset(int octant, int reduction) {
  const double a = kArctanBase[octant].hi, b = kArctanSign[octant] * kArctanOfReduction[reduction].hi;
  const double sum = a + b, b_virtual = sum - a;
  const double err = (a - (sum - b_virtual)) + (b - b_virtual);
  return {sum, err + kArctanBase[octant].lo + kArctanSign[octant] * kArctanOfReduction[reduction].lo};
}
inline constexpr ArctanOffset kArctanOffset[12] = {
    arctanOffset(0, 0), arctanOffset(0, 1), arctanOffset(0, 2), arctanOffset(1, 0), arctanOffset(1, 1), arctanOffset(1, 2),
    arctanOffset(2, 0), arctanOffset(2, 1), arctanOffset(2, 2), arctanOffset(3, 0), arctanOffset(3, 1), arctanOffset(3, 2)};

/// The angle rounded to double and what the rounding left out: angle + residual is atan2(y, x)
/// to about 2^-60 relative, so a caller can make a second angle absorb the first one's rounding.
struct ArctanParts {
  double angle_rad;
  double residual_rad;
};

inline ArctanParts arctan2Parts(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double big = std::max(ax, ay), small = std::min(ax, ay);
  if (!(ax < 0x1p1000 && ay < 0x1p1000 && big > 0.0)) [[unlikely]]  // NaN fails too
    return {std::atan2(y, x), 0.0};
  const int octant = static_cast<int>(ay > ax) + 2 * static_cast<int>(std::signbit(x));
  const int reduction = static_cast<int>(small >= 0.4375 * big) + static_cast<int>(small >= 0.6875 * big);
  const double c = kArctanReduction[reduction];
  // small - c big is exact (Sterbenz) and c small is exact: u carries two roundings.
  const double u = (small - c * big) / (big + c * small);
  // fdlibm's polynomial, evaluated by Estrin's scheme in w = u^4 (short dependency chains).
  const double z = u * u, w = z * z, w2 = w * w, w4 = w2 * w2;
  const double s1 = z * ((3.33333333333329318027e-01 + w * 1.42857142725034663711e-01) +
                         w2 * (9.09088713343650656196e-02 + w * 6.66107313738753120669e-02) +
                         w4 * (4.97687799461593236017e-02 + w * 1.62858201153657823623e-02));
  const double s2 = w * ((-1.99999999998764832476e-01 + w * -1.11111104054623557880e-01) +
                         w2 * (-7.69187620504482999495e-02 + w * -5.83357013379057348645e-02) +
                         w4 * -3.65315727442169155270e-02);
  const double atan_u_rest = -u * (s1 + s2);  // atan(u) = u + rest
  const ArctanOffset offset = kArctanOffset[3 * octant + reduction];
  const double sign = kArctanSign[octant];
  // offset.hi + sign u by two-sum: u is not small against offset.hi when c = 0.
  const double v = sign * u;
  const double sum = offset.hi + v;
  const double v_virtual = sum - offset.hi;
  const double sum_err = (offset.hi - (sum - v_virtual)) + (v - v_virtual);
  const double low = sum_err + offset.lo + sign * atan_u_rest;
  const double angle = sum + low;
  const double residual = (sum - angle) + low;
  return {std::copysign(angle, y), std::copysign(1.0, y) * residual};
}

inline double arctan2(double y, double x) { return arctan2Parts(y, x).angle_rad; }

}  // namespace rotlab::detail
