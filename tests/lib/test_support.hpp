#pragma once
// Helpers shared by the library tests. Everything here is an INDEPENDENT reference: built
// from Eigen or written out from the lecture in the test, never by calling the library's own
// conversion code, so a test compares two separate computations.

#include <rotlab/rotlab.hpp>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace rotlab_test {

using rotlab::Mat3;
using rotlab::Quaternion;
using rotlab::Vec3;

inline constexpr double kPi = 3.14159265358979323846;

// ---- conversions between rotlab and Eigen (storage order spelled out) ----

inline Eigen::Matrix3d toEigen(const Mat3& m) {
  Eigen::Matrix3d e;
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) e(row, col) = rotlab::at(m, row, col);
  return e;
}
inline Mat3 fromEigen(const Eigen::Matrix3d& e) {
  Mat3 m(0.0);
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) rotlab::set(m, row, col, e(row, col));
  return m;
}
inline Eigen::Vector3d toEigen(const Vec3& v) { return {v.x, v.y, v.z}; }
inline Vec3 fromEigen(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
// Eigen::Quaterniond's four-argument constructor is (w, x, y, z); coeffs() is x, y, z, w.
inline Eigen::Quaterniond toEigen(const Quaternion& q) { return Eigen::Quaterniond(q.w, q.x, q.y, q.z); }
inline Quaternion fromEigen(const Eigen::Quaterniond& q) {
  return Quaternion::fromWxyz(q.w(), q.x(), q.y(), q.z());
}

// ---- comparisons ----

inline double maxAbsDiff(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return (a - b).cwiseAbs().maxCoeff();
}
inline double maxAbsDiff(const Mat3& a, const Mat3& b) { return maxAbsDiff(toEigen(a), toEigen(b)); }
inline double maxAbsDiff(const Mat3& a, const Eigen::Matrix3d& b) { return maxAbsDiff(toEigen(a), b); }
inline double maxAbsDiff(const Vec3& a, const Vec3& b) {
  return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}
inline double maxAbsDiffSigned(const Quaternion& a, const Quaternion& b) {
  return std::max({std::abs(a.w - b.w), std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}
/// Component difference up to the sign of the double cover (q and -q are one rotation).
inline double maxAbsDiffUpToSign(const Quaternion& a, const Quaternion& b) {
  const Quaternion nb{-b.w, -b.x, -b.y, -b.z};
  return std::min(maxAbsDiffSigned(a, b), maxAbsDiffSigned(a, nb));
}
inline double quatNorm(const Quaternion& q) { return std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z); }

/// a - b wrapped into (-pi, pi]: the difference of two angles modulo 2 pi.
inline double angleDiff(double a_rad, double b_rad) {
  double d = std::remainder(a_rad - b_rad, 2.0 * kPi);
  return d;
}

inline std::string str(const Quaternion& q) {
  std::ostringstream os;
  os.precision(17);
  os << "(" << q.w << ", " << q.x << ", " << q.y << ", " << q.z << ")";
  return os.str();
}
inline std::string str(const Vec3& v) {
  std::ostringstream os;
  os.precision(17);
  os << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return os.str();
}
inline std::string str(const rotlab::EulerAnglesRad& a) {
  std::ostringstream os;
  os.precision(17);
  os << "(" << a[0] << ", " << a[1] << ", " << a[2] << ") rad";
  return os.str();
}

// ---- independent references ----

inline Eigen::Vector3d unitAxis(rotlab::Axis a) { return Eigen::Vector3d::Unit(static_cast<int>(a)); }
inline int idx(rotlab::Axis a) { return static_cast<int>(a); }

/// Reference for eulerToMatrix, from the definition in euler.hpp / docs/conventions.md with Eigen:
/// intrinsic ABC: R = R_A(a) R_B(b) R_C(c); extrinsic abc: R = R_c(c) R_b(b) R_a(a).
inline Eigen::Matrix3d eulerReference(const rotlab::EulerSequence& seq, const rotlab::EulerAnglesRad& ang) {
  const Eigen::Matrix3d r0 = Eigen::AngleAxisd(ang[0], unitAxis(seq.axis(0))).toRotationMatrix();
  const Eigen::Matrix3d r1 = Eigen::AngleAxisd(ang[1], unitAxis(seq.axis(1))).toRotationMatrix();
  const Eigen::Matrix3d r2 = Eigen::AngleAxisd(ang[2], unitAxis(seq.axis(2))).toRotationMatrix();
  return seq.isIntrinsic() ? Eigen::Matrix3d(r0 * r1 * r2) : Eigen::Matrix3d(r2 * r1 * r0);
}
inline Eigen::Quaterniond eulerReferenceQuat(const rotlab::EulerSequence& seq, const rotlab::EulerAnglesRad& ang) {
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(ang[0], unitAxis(seq.axis(0))));
  const Eigen::Quaterniond q1(Eigen::AngleAxisd(ang[1], unitAxis(seq.axis(1))));
  const Eigen::Quaterniond q2(Eigen::AngleAxisd(ang[2], unitAxis(seq.axis(2))));
  return seq.isIntrinsic() ? Eigen::Quaterniond(q0 * q1 * q2) : Eigen::Quaterniond(q2 * q1 * q0);
}

/// The same reference written with plain arrays (eq. (3)-(5) by hand, no Eigen), for the big
/// loops: Eigen in a Debug + sanitizer build is ~50x slower. Checked against eulerReference
/// in test_euler.cpp.
inline Eigen::Matrix3d eulerReferenceFast(const rotlab::EulerSequence& seq, const rotlab::EulerAnglesRad& ang) {
  using M = std::array<std::array<double, 3>, 3>;
  const auto basic = [](int axis, double t) {
    const double c = std::cos(t), s = std::sin(t);
    M m{};
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;  // the plane of rotation, cyclic order
    m[static_cast<std::size_t>(axis)][static_cast<std::size_t>(axis)] = 1.0;
    m[static_cast<std::size_t>(i)][static_cast<std::size_t>(i)] = c;
    m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = -s;
    m[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)] = s;
    m[static_cast<std::size_t>(j)][static_cast<std::size_t>(j)] = c;
    return m;
  };
  const auto mul = [](const M& a, const M& b) {
    M r{};
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
    return r;
  };
  const M r0 = basic(idx(seq.axis(0)), ang[0]), r1 = basic(idx(seq.axis(1)), ang[1]), r2 = basic(idx(seq.axis(2)), ang[2]);
  const M r = seq.isIntrinsic() ? mul(mul(r0, r1), r2) : mul(mul(r2, r1), r0);
  Eigen::Matrix3d e;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) e(i, j) = r[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  return e;
}

/// Parity of the permutation (i, j, k) of (0, 1, 2): +1 cyclic (xyz, yzx, zxy), -1 otherwise.
inline int parity(int i, int j, int k) {
  (void)k;
  return ((j - i + 3) % 3 == 1) ? 1 : -1;
}

/// Our own extraction (primary branch) for an INTRINSIC sequence (i, j, k), derived in the test
/// by multiplying out R_i(a) R_j(b) R_k(c) (s = parity of (i, j, k)):
///   Tait-Bryan: R[i][k] = s sin b, R[j][k] = -s sin a cos b, R[k][k] = cos a cos b,
///               R[i][j] = -s cos b sin c, R[i][i] = cos b cos c.
///   proper (k = i, m the remaining axis, s = parity of (i, j, m)): R[i][i] = cos b,
///               R[j][i] = sin a sin b, R[m][i] = -s cos a sin b, R[i][j] = sin b sin c,
///               R[i][m] = s sin b cos c.
/// Plain asin/acos on purpose (a different method from the library's); use away from lock.
inline rotlab::EulerAnglesRad ownIntrinsicExtraction(const Eigen::Matrix3d& R, int i, int j, int k) {
  if (i != k) {
    const int s = parity(i, j, k);
    const double b = std::asin(std::clamp(s * R(i, k), -1.0, 1.0));
    const double a = std::atan2(-s * R(j, k), R(k, k));
    const double c = std::atan2(-s * R(i, j), R(i, i));
    return {a, b, c};
  }
  const int m = 3 - i - j;
  const int s = parity(i, j, m);
  const double b = std::acos(std::clamp(R(i, i), -1.0, 1.0));
  const double a = std::atan2(R(j, i), -s * R(m, i));
  const double c = std::atan2(R(i, j), s * R(i, m));
  return {a, b, c};
}
/// Extrinsic abc (a, b, c) is intrinsic CBA with (c, b, a).
inline rotlab::EulerAnglesRad ownExtraction(const Eigen::Matrix3d& R, const rotlab::EulerSequence& seq) {
  const int a0 = idx(seq.axis(0)), a1 = idx(seq.axis(1)), a2 = idx(seq.axis(2));
  if (seq.isIntrinsic()) return ownIntrinsicExtraction(R, a0, a1, a2);
  const auto r = ownIntrinsicExtraction(R, a2, a1, a0);
  return {r[2], r[1], r[0]};
}

/// The other solution branch, derived independently (R_A(a+pi) R_B(pm b') R_C(c+pi) with
/// R_A(pi) R_B(x) R_A(pi)^-1 = R_B(-x) for A perpendicular to B): Tait-Bryan (a+pi, pi-b, c+pi),
/// proper Euler (a+pi, -b, c+pi); compare modulo 2 pi.
inline rotlab::EulerAnglesRad otherBranch(const rotlab::EulerSequence& seq, const rotlab::EulerAnglesRad& a) {
  if (seq.isProperEuler()) return {a[0] + kPi, -a[1], a[2] + kPi};
  return {a[0] + kPi, kPi - a[1], a[2] + kPi};
}

/// Largest difference of two angle triples, modulo 2 pi each.
inline double maxAngleDiff(const rotlab::EulerAnglesRad& a, const rotlab::EulerAnglesRad& b) {
  return std::max({std::abs(angleDiff(a[0], b[0])), std::abs(angleDiff(a[1], b[1])),
                   std::abs(angleDiff(a[2], b[2]))});
}

/// Seeded random numbers of the tests' own (not rotlab::RandomRotations, so the test inputs
/// do not depend on the code under test).
class TestRng {
 public:
  explicit TestRng(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  Vec3 direction() {
    for (;;) {
      Vec3 v{uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
      const double n2 = v.x * v.x + v.y * v.y + v.z * v.z;
      if (n2 > 1e-4 && n2 <= 1.0) return v / std::sqrt(n2);
    }
  }
  /// A quaternion with arbitrary (non-unit) components in [-2, 2].
  Quaternion anyQuaternion() {
    return Quaternion::fromWxyz(uniform(-2, 2), uniform(-2, 2), uniform(-2, 2), uniform(-2, 2));
  }
  /// A unit quaternion (normalized Gaussian; uniform on S^3).
  Quaternion unitQuaternion() {
    std::normal_distribution<double> n;
    for (;;) {
      const double w = n(engine_), x = n(engine_), y = n(engine_), z = n(engine_);
      const double len = std::sqrt(w * w + x * x + y * y + z * z);
      if (len > 1e-3) return Quaternion::fromWxyz(w / len, x / len, y / len, z / len);
    }
  }

 private:
  std::mt19937_64 engine_;
};

/// Random Euler angles in the primary range, the middle angle at least `margin_rad` from its
/// singular values, so the primary branch is the unique answer and well conditioned.
inline rotlab::EulerAnglesRad randomPrimaryAngles(TestRng& rng, const rotlab::EulerSequence& seq,
                                                  double margin_rad) {
  const double a = rng.uniform(-kPi, kPi);
  const double c = rng.uniform(-kPi, kPi);
  const double b = seq.isProperEuler() ? rng.uniform(margin_rad, kPi - margin_rad)
                                       : rng.uniform(-kPi / 2 + margin_rad, kPi / 2 - margin_rad);
  return {a, b, c};
}

/// Checks the documented ranges of a primary branch: first and third in (-pi, pi], second in
/// [0, pi] (proper Euler) or [-pi/2, pi/2] (Tait-Bryan).
inline ::testing::AssertionResult inPrimaryRange(const rotlab::EulerSequence& seq,
                                                 const rotlab::EulerAnglesRad& a) {
  for (double v : a)
    if (!std::isfinite(v)) return ::testing::AssertionFailure() << "non-finite angle " << str(a);
  if (!(a[0] > -kPi && a[0] <= kPi)) return ::testing::AssertionFailure() << "first angle outside (-pi, pi]: " << str(a);
  if (!(a[2] > -kPi && a[2] <= kPi)) return ::testing::AssertionFailure() << "third angle outside (-pi, pi]: " << str(a);
  if (seq.isProperEuler()) {
    if (!(a[1] >= 0.0 && a[1] <= kPi)) return ::testing::AssertionFailure() << "second angle outside [0, pi]: " << str(a);
  } else {
    if (!(a[1] >= -kPi / 2 && a[1] <= kPi / 2))
      return ::testing::AssertionFailure() << "second angle outside [-pi/2, pi/2]: " << str(a);
  }
  return ::testing::AssertionSuccess();
}

/// Rotation angle in [0, pi] of a unit quaternion, computed the stable way.
inline double rotationAngleOf(const Quaternion& q) {
  const double vn = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  return 2.0 * std::atan2(vn, std::abs(q.w));
}

}  // namespace rotlab_test
