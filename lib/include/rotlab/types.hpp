#pragma once
// Basic types of the rotation library.
//
// Conventions (docs/conventions.md): right-handed coordinates, column vectors, active
// rotations v' = R v. Composition "first A, then B" is B * A. All angles inside the library
// are radians; every name that holds an angle says its unit (angle_rad, angle_deg).

#include <rotlab/error.hpp>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <string>

namespace rotlab {

using Vec3 = glm::dvec3;

// A 3x3 matrix. GLM stores matrices column-major and indexes m[column][row]; never index it
// directly outside the helpers below, which speak row and column (0-based) like the lecture's
// R_{row,col} (1-based) of eq. (6).
using Mat3 = glm::dmat3;

/// Entry R_{row,col}, 0-based (the lecture's R_{row+1,col+1}).
inline double at(const Mat3& m, int row, int col) { return m[col][row]; }
inline void set(Mat3& m, int row, int col, double value) { m[col][row] = value; }

/// Builds a matrix from its nine entries in row-major order r11, r12, ..., r33.
inline Mat3 matrixFromRows(const std::array<double, 9>& r) {
  Mat3 m(0.0);
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) set(m, row, col, r[static_cast<std::size_t>(3 * row + col)]);
  return m;
}
/// The nine entries in row-major order.
inline std::array<double, 9> matrixRows(const Mat3& m) {
  std::array<double, 9> r{};
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) r[static_cast<std::size_t>(3 * row + col)] = at(m, row, col);
  return r;
}

/// The three coordinate axes, used to name basic rotations and Euler sequences.
enum class Axis { X = 0, Y = 1, Z = 2 };
inline char axisLetter(Axis a) { return "xyz"[static_cast<int>(a)]; }
inline Vec3 axisVector(Axis a) {
  Vec3 v(0.0);
  v[static_cast<int>(a)] = 1.0;
  return v;
}

}  // namespace rotlab
