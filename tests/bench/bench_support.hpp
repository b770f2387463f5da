#pragma once
// Shared by rotlab_bench and rotlab_accuracy: the one place that moves numbers between
// rotlab's, GLM's and Eigen's types, so every library sees exactly the same values.
//
// Conventions of the two other libraries, read from their headers (GLM 0.9.9.8, Eigen 3.4):
//  - glm::dquat stores x,y,z,w but its 4-argument constructor takes (w, x, y, z); rotlab's
//    Quaternion::toGlm() is the wrapper. Eigen::Quaterniond(w, x, y, z) takes w first too.
//  - glm::dmat3 is column-major, m[col][row] (rotlab::Mat3 is the same type); Eigen's
//    Matrix3d is indexed (row, col).
//  - GLM's eulerAngleX/Y/Z are the active basic rotations of eq. (3)-(5), and
//    eulerAngleZYX(t1, t2, t3) = Rz(t1) Ry(t2) Rx(t3): extractEulerAngleZYX returns the angles
//    of rotlab's *intrinsic* "ZYX" (SciPy's uppercase), likewise ZXZ = Rz Rx Rz -> "ZXZ".
//  - glm::eulerAngles(q) returns (pitch, yaw, roll) = (x, y, z) with R = Rz(z) Ry(y) Rx(x):
//    intrinsic "ZYX" with the angles in reverse order.
//  - Eigen's m.eulerAngles(2, 1, 0) returns (a, b, c) with R = Rz(a) Ry(b) Rx(c), i.e.
//    intrinsic "ZYX" too, but its first angle in [0, pi] (the other branch half of the time).
// rotlab_accuracy verifies all of this numerically before it measures anything.

#include <rotlab/rotlab.hpp>

#include <Eigen/Geometry>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace rotlab::bench {

inline glm::dquat toGlm(const Quaternion& q) { return q.toGlm(); }
inline Eigen::Quaterniond toEigen(const Quaternion& q) { return Eigen::Quaterniond(q.w, q.x, q.y, q.z); }
inline Quaternion fromEigen(const Eigen::Quaterniond& q) { return Quaternion::fromWxyz(q.w(), q.x(), q.y(), q.z()); }

inline Eigen::Matrix3d toEigen(const Mat3& m) {
  Eigen::Matrix3d e;
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) e(row, col) = at(m, row, col);
  return e;
}
inline Eigen::Vector3d toEigen(const Vec3& v) { return {v.x, v.y, v.z}; }

/// GLM's Euler extraction (out-parameters) as a value; a template parameter, so it inlines.
using GlmExtract = void (*)(const glm::dmat4&, double&, double&, double&);
template <GlmExtract extract>
std::array<double, 3> glmEuler(const glm::dmat4& m) {
  std::array<double, 3> a{};
  extract(m, a[0], a[1], a[2]);
  return a;
}
inline constexpr GlmExtract kGlmZYX = &glm::extractEulerAngleZYX<double>;
inline constexpr GlmExtract kGlmZXZ = &glm::extractEulerAngleZXZ<double>;

/// The seeded inputs every benchmark uses: the same rotations in each library's own type.
struct Inputs {
  std::vector<Quaternion> q;            // canonical unit quaternions (RandomRotations)
  std::vector<Quaternion> q_next;       // a second set, for slerp
  std::vector<double> t;                // slerp parameters in [0, 1)
  std::vector<Mat3> m;                  // quaternionToMatrix(q): also GLM's dmat3
  std::vector<glm::dmat4> m4;           // the same matrices for GLM's mat4-only Euler API
  std::vector<glm::dquat> gq, gq_next;
  std::vector<Eigen::Quaterniond> eq, eq_next;
  std::vector<Eigen::Matrix3d> em;
  std::vector<Vec3> v;                  // vectors to rotate, components in [-1, 1)
  std::vector<Eigen::Vector3d> ev;
};

inline Inputs makeInputs(std::size_t count, std::uint64_t seed) {
  Inputs in;
  RandomRotations random(seed);
  for (std::size_t i = 0; i < count; ++i) {
    const Quaternion q = random.next();
    const Quaternion q_next = random.next();
    const Mat3 m = quaternionToMatrix(q);
    const Vec3 v(2.0 * random.nextUniform() - 1.0, 2.0 * random.nextUniform() - 1.0, 2.0 * random.nextUniform() - 1.0);
    in.q.push_back(q);
    in.q_next.push_back(q_next);
    in.t.push_back(random.nextUniform());
    in.m.push_back(m);
    in.m4.push_back(glm::dmat4(m));
    in.gq.push_back(toGlm(q));
    in.gq_next.push_back(toGlm(q_next));
    in.eq.push_back(toEigen(q));
    in.eq_next.push_back(toEigen(q_next));
    in.em.push_back(toEigen(m));
    in.v.push_back(v);
    in.ev.push_back(toEigen(v));
  }
  return in;
}

}  // namespace rotlab::bench
