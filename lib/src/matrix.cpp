#include <rotlab/matrix.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

namespace rotlab {

namespace {
// A NaN or infinite angle would give a matrix of NaNs (sin and cos of inf are NaN).
void checkAngle(double angle_rad) {
  if (!std::isfinite(angle_rad)) throw InputError("rotation angle is NaN or infinite");
}
}  // namespace

Mat3 rotationX(double angle_rad) {  // eq. (3)
  checkAngle(angle_rad);
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return matrixFromRows({1, 0, 0, 0, c, -s, 0, s, c});
}
Mat3 rotationY(double angle_rad) {  // eq. (4)
  checkAngle(angle_rad);
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return matrixFromRows({c, 0, s, 0, 1, 0, -s, 0, c});
}
Mat3 rotationZ(double angle_rad) {  // eq. (5)
  checkAngle(angle_rad);
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return matrixFromRows({c, -s, 0, s, c, 0, 0, 0, 1});
}
Mat3 basicRotation(Axis axis, double angle_rad) {
  switch (axis) {
    case Axis::X: return rotationX(angle_rad);
    case Axis::Y: return rotationY(angle_rad);
    case Axis::Z: break;
  }
  return rotationZ(angle_rad);
}

double orthogonalityError(const Mat3& m) {
  double sum = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double rtr = 0.0;  // (R^T R)_ij = column i . column j
      for (int k = 0; k < 3; ++k) rtr += at(m, k, i) * at(m, k, j);
      const double d = rtr - (i == j ? 1.0 : 0.0);
      sum += d * d;
    }
  return std::sqrt(sum);
}

double determinant(const Mat3& m) { return glm::determinant(m); }

double maxAbsDifference(const Mat3& a, const Mat3& b) {
  double d = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) d = std::max(d, std::abs(at(a, i, j) - at(b, i, j)));
  return d;
}

namespace {
bool allFinite(const Mat3& m) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!std::isfinite(at(m, i, j))) return false;
  return true;
}
}  // namespace

std::string matrixClassName(MatrixClass matrix_class) {
  switch (matrix_class) {
    case MatrixClass::Rotation: return "rotation";
    case MatrixClass::Reflection: return "reflection";
    case MatrixClass::NotOrthogonal: break;
  }
  return "not-orthogonal";
}

MatrixClassification classifyMatrix(const Mat3& m, double tolerance) {
  MatrixClassification c;
  c.determinant = determinant(m);
  c.orthogonality_error = orthogonalityError(m);
  // A NaN error or determinant fails the comparisons: not orthogonal.
  if (!allFinite(m) || !(c.orthogonality_error <= tolerance)) return c;
  if (c.determinant > 0.0) c.matrix_class = MatrixClass::Rotation;
  else if (c.determinant < 0.0) c.matrix_class = MatrixClass::Reflection;
  return c;
}

bool isOrthogonal(const Mat3& m, double tolerance) {
  return classifyMatrix(m, tolerance).matrix_class != MatrixClass::NotOrthogonal;
}

bool isRotation(const Mat3& m, double tolerance) {
  return classifyMatrix(m, tolerance).matrix_class == MatrixClass::Rotation;
}

namespace {

struct DominantEigen {
  std::array<double, 4> vector;  // of the largest eigenvalue
  double largest, second;        // the two largest eigenvalues
  double norm;                   // the Frobenius norm of the matrix
};

// Cyclic Jacobi eigen-decomposition of a symmetric 4x4 matrix. Jacobi is slow-ish but
// unconditionally stable and accurate to rounding.
DominantEigen dominantEigen(std::array<std::array<double, 4>, 4> a) {
  double norm2 = 0.0;
  for (const auto& row : a)
    for (const double x : row) norm2 += x * x;
  std::array<std::array<double, 4>, 4> v{};
  for (int i = 0; i < 4; ++i) v[i][i] = 1.0;
  for (int sweep = 0; sweep < 50; ++sweep) {
    double off = 0.0, diag = 0.0;
    for (int p = 0; p < 4; ++p) {
      diag += a[p][p] * a[p][p];
      for (int q = p + 1; q < 4; ++q) off += a[p][q] * a[p][q];
    }
    if (off <= 1e-34 * diag || off == 0.0) break;
    for (int p = 0; p < 3; ++p)
      for (int q = p + 1; q < 4; ++q) {
        if (a[p][q] == 0.0) continue;
        // Rotation angle that annihilates a[p][q] (Golub & Van Loan, sym.schur2).
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t = std::copysign(1.0, theta) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < 4; ++k) {  // A <- A J
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 4; ++k) {  // A <- J^T A
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 4; ++k) {  // V <- V J
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
  }
  int best = 0;
  for (int i = 1; i < 4; ++i)
    if (a[i][i] > a[best][best]) best = i;
  double second = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i)
    if (i != best) second = std::max(second, a[i][i]);
  return {{v[0][best], v[1][best], v[2][best], v[3][best]}, a[best][best], second, std::sqrt(norm2)};
}

}  // namespace

NearestRotation nearestRotation(const Mat3& m) {
  if (!allFinite(m)) throw InputError("matrix has a NaN or infinite entry");
  // tr(R(q)^T M) = q^T K q for the active rotation matrix R(q) of a unit quaternion, so the
  // rotation nearest to M in the Frobenius norm (maximal tr(R^T M)) is the dominant
  // eigenvector of K (Horn 1987, Bar-Itzhack 2000). Order (w, x, y, z).
  // The polar factor is scale invariant: work on m / max|m_ij| so K cannot overflow.
  double scale = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) scale = std::max(scale, std::abs(at(m, i, j)));
  const auto e = [&](int i, int j) { return scale > 0.0 ? at(m, i, j) / scale : 0.0; };
  const std::array<std::array<double, 4>, 4> k = {{
      {e(0, 0) + e(1, 1) + e(2, 2), e(2, 1) - e(1, 2), e(0, 2) - e(2, 0), e(1, 0) - e(0, 1)},
      {e(2, 1) - e(1, 2), e(0, 0) - e(1, 1) - e(2, 2), e(0, 1) + e(1, 0), e(0, 2) + e(2, 0)},
      {e(0, 2) - e(2, 0), e(0, 1) + e(1, 0), -e(0, 0) + e(1, 1) - e(2, 2), e(1, 2) + e(2, 1)},
      {e(1, 0) - e(0, 1), e(0, 2) + e(2, 0), e(1, 2) + e(2, 1), -e(0, 0) - e(1, 1) + e(2, 2)},
  }};
  const DominantEigen eigen = dominantEigen(k);
  const auto& v = eigen.vector;
  Quaternion q = Quaternion::fromWxyz(v[0], v[1], v[2], v[3]);
  if (!(q.squaredNorm() > 0.0)) q = Quaternion::identity();  // the zero matrix: every R is nearest
  q = q.normalized().canonical();
  NearestRotation result;
  result.quaternion = q;
  result.rotation = quaternionToMatrix(q);
  // ||m - R||_F, scaled like the hypotenuse so that huge entries do not overflow early.
  const double dscale = std::max(scale, 1.0);
  double d2 = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double d = (at(m, i, j) - at(result.rotation, i, j)) / dscale;
      d2 += d * d;
    }
  result.distance_frobenius = dscale * std::sqrt(d2);
  result.input_orthogonality_error = orthogonalityError(m);
  result.input_determinant = determinant(m);
  // The eigenvalues are those of s1 + s2 + s3 and three sign changes of the signed singular
  // values; the gap of the largest two is 2 (s2 + s3), 0 when the maximum is not unique.
  result.unique = eigen.largest - eigen.second > 1e-12 * eigen.norm;
  return result;
}

Quaternion detail::quaternionForMatrixSlow(const Quaternion& q) {
  if (!q.isFinite()) throw InputError("quaternion has a NaN or infinite component");
  // At the ends of the double range, where n(q)^2 over- or underflows, normalize robustly.
  return q.normalized();  // throws for the zero quaternion
}

Quaternion detail::matrixToQuaternionSlow(const Mat3& r_in) {
  if (!allFinite(r_in)) throw InputError("matrix has a NaN or infinite entry");
  // Entries far beyond a rotation's [-1, 1] make the sums below overflow (inf - inf = NaN).
  // The result means nothing for such a matrix, but it must be a number: scale it down.
  double largest = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) largest = std::max(largest, std::abs(at(r_in, i, j)));
  const Mat3 r = largest > 0x1p500 ? r_in * (1.0 / largest) : r_in;
  // Shepperd (1978): take the largest of 4w^2 = 1 + tr, 4x^2 = 1 + R11 - R22 - R33, ... with
  // a square root (never of a small, cancellation-prone number) and the rest by division.
  const double r00 = at(r, 0, 0), r11 = at(r, 1, 1), r22 = at(r, 2, 2);
  const double trace = r00 + r11 + r22;
  Quaternion q;
  if (trace >= r00 && trace >= r11 && trace >= r22) {
    const double w = 0.5 * std::sqrt(std::max(0.0, 1.0 + trace));
    const double f = 0.25 / w;
    q = {w, (at(r, 2, 1) - at(r, 1, 2)) * f, (at(r, 0, 2) - at(r, 2, 0)) * f, (at(r, 1, 0) - at(r, 0, 1)) * f};
  } else if (r00 >= r11 && r00 >= r22) {
    const double x = 0.5 * std::sqrt(std::max(0.0, 1.0 + r00 - r11 - r22));
    const double f = 0.25 / x;
    q = {(at(r, 2, 1) - at(r, 1, 2)) * f, x, (at(r, 0, 1) + at(r, 1, 0)) * f, (at(r, 0, 2) + at(r, 2, 0)) * f};
  } else if (r11 >= r22) {
    const double y = 0.5 * std::sqrt(std::max(0.0, 1.0 - r00 + r11 - r22));
    const double f = 0.25 / y;
    q = {(at(r, 0, 2) - at(r, 2, 0)) * f, (at(r, 0, 1) + at(r, 1, 0)) * f, y, (at(r, 1, 2) + at(r, 2, 1)) * f};
  } else {
    const double z = 0.5 * std::sqrt(std::max(0.0, 1.0 - r00 - r11 + r22));
    const double f = 0.25 / z;
    q = {(at(r, 1, 0) - at(r, 0, 1)) * f, (at(r, 0, 2) + at(r, 2, 0)) * f, (at(r, 1, 2) + at(r, 2, 1)) * f, z};
  }
  const double n = q.norm();
  if (n > 0.0 && std::isfinite(n)) q = q * (1.0 / n);
  return q.canonical();
}

}  // namespace rotlab
