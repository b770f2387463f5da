// rotlab_accuracy: the largest angle error of rotlab's, GLM's and Eigen's Euler extraction
// (matrix -> Euler and quaternion -> Euler, intrinsic ZYX and ZXZ) against a long double
// reference, over random rotations and at and near gimbal lock.
//
//   rotlab_accuracy [--markdown] [--samples=N] [--lock-samples=N]
//
// Inputs. (a) N random rotations (rotlab::RandomRotations, seeded): the double quaternion q is
// the input of quaternion -> Euler; its matrix, built in long double and rounded once to
// double, is the input of matrix -> Euler. (b) For each distance d in {0, 1e-4, ..., 1e-12}
// rad: random outer angles and the middle angle d from a singular value (pi/2 - d and
// -(pi/2 - d) for ZYX, d and pi - d for ZXZ), composed in long double and rounded once to
// double. The reference is the long double rotation before rounding, so every library starts
// from the same input error (about 1e-16).
//
// Errors. The rotation error is the angle of the rotation between the reference and the
// rotation rebuilt in long double from the library's three angles: near lock the single
// angles are not unique, but this distance is. The middle-angle error is the distance of the
// library's middle angle from the reference's, on whichever solution branch the library chose
// (b or pi - b for Tait-Bryan, b or -b for proper Euler).
//
// Before measuring, every method must rebuild the random rotations to 1e-9 rad: a convention
// mix-up (wrong order, intrinsic vs extrinsic) fails loudly instead of printing nonsense.
#include "bench_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

namespace {

using namespace rotlab;
using LD = long double;
using Angles = std::array<double, 3>;

// ---------------------------------------------------------------------------------------------
// Long double reference: basic rotations (eq. (3)-(5)) and quaternions, written out here so the
// reference shares no code with any library under test.

struct QL {
  LD w, x, y, z;
};
struct ML {
  LD a[3][3];  // row-major, a[row][col]
};

QL mul(const QL& q, const QL& p) {  // Hamilton product, eq. (23)-(26)
  return {q.w * p.w - q.x * p.x - q.y * p.y - q.z * p.z, q.w * p.x + q.x * p.w + q.y * p.z - q.z * p.y,
          q.w * p.y - q.x * p.z + q.y * p.w + q.z * p.x, q.w * p.z + q.x * p.y - q.y * p.x + q.z * p.w};
}

QL basicQ(int axis, LD angle_rad) {  // (cos(a/2), sin(a/2) e_axis), eq. (34)
  QL q{cosl(angle_rad / 2), 0, 0, 0};
  const LD s = sinl(angle_rad / 2);
  (axis == 0 ? q.x : axis == 1 ? q.y : q.z) = s;
  return q;
}

ML basicM(int axis, LD angle_rad) {  // eq. (3)-(5)
  const LD c = cosl(angle_rad), s = sinl(angle_rad);
  if (axis == 0) return {{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
  if (axis == 1) return {{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
  return {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
}

ML mul(const ML& a, const ML& b) {
  ML r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      LD s = 0;
      for (int k = 0; k < 3; ++k) s += a.a[i][k] * b.a[k][j];
      r.a[i][j] = s;
    }
  return r;
}

ML toMatrix(QL q) {  // the unit quaternion's active rotation matrix
  const LD n = sqrtl(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  q = {q.w / n, q.x / n, q.y / n, q.z / n};
  const LD w = q.w, x = q.x, y = q.y, z = q.z;
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
           {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
           {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}

// Intrinsic A-B'-C'' (a, b, c): R = R_A(a) R_B(b) R_C(c).
ML composeIntrinsic(const std::array<int, 3>& axes, const Angles& a) {
  return mul(mul(basicM(axes[0], a[0]), basicM(axes[1], a[1])), basicM(axes[2], a[2]));
}

// The angle between two rotations: ||A - B||_F = 2 sqrt(2) sin(theta / 2).
LD rotationDistance(const ML& a, const ML& b) {
  LD s = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s += (a.a[i][j] - b.a[i][j]) * (a.a[i][j] - b.a[i][j]);
  return 2 * asinl(std::min<LD>(1, sqrtl(s) / (2 * sqrtl(2))));
}

LD wrapPi(LD a) {
  const LD two_pi = 2 * std::numbers::pi_v<LD>;
  a = fmodl(a, two_pi);
  if (a > std::numbers::pi_v<LD>) a -= two_pi;
  if (a <= -std::numbers::pi_v<LD>) a += two_pi;
  return a;
}

// ---------------------------------------------------------------------------------------------
// The methods under test.

struct Sequence {
  const char* name;          // rotlab's (SciPy) name: intrinsic
  std::array<int, 3> axes;   // R = R_axes0 R_axes1 R_axes2
  bool proper;
};
const Sequence kZYX{"ZYX", {2, 1, 0}, false};
const Sequence kZXZ{"ZXZ", {2, 0, 2}, true};

struct Input {
  Mat3 m;        // rounded once from the long double reference
  Quaternion q;  // likewise
};

struct Method {
  std::string name;
  const Sequence* seq;
  bool from_matrix;  // else from quaternion
  std::function<Angles(const Input&)> extract;
};

Angles eigenAngles(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }

std::vector<Method> methods() {
  const EulerSequence zyx = EulerSequence::parse("ZYX"), zxz = EulerSequence::parse("ZXZ");
  std::vector<Method> m;
  for (const Sequence* s : {&kZYX, &kZXZ}) {
    const EulerSequence seq = s == &kZYX ? zyx : zxz;
    const std::string sq = s->name;
    const bool is_zyx = s == &kZYX;
    // matrix -> Euler
    m.push_back({"rotlab matrixToEuler", s, true, [seq](const Input& in) { return matrixToEuler(in.m, seq).angles_rad; }});
    m.push_back({"rotlab matrixToEuler, lock tolerance 0", s, true,
                 [seq](const Input& in) { return matrixToEuler(in.m, seq, 0.0).angles_rad; }});
    m.push_back({"GLM extractEulerAngle" + sq, s, true, [is_zyx](const Input& in) {
                   const glm::dmat4 g(in.m);
                   return is_zyx ? bench::glmEuler<bench::kGlmZYX>(g) : bench::glmEuler<bench::kGlmZXZ>(g);
                 }});
    m.push_back({std::string("Eigen eulerAngles") + (is_zyx ? "(2,1,0)" : "(2,0,2)"), s, true, [is_zyx](const Input& in) {
                   const Eigen::Matrix3d e = bench::toEigen(in.m);
                   return eigenAngles(is_zyx ? e.eulerAngles(2, 1, 0) : e.eulerAngles(2, 0, 2));
                 }});
    // quaternion -> Euler
    m.push_back({"rotlab quaternionToEuler", s, false,
                 [seq](const Input& in) { return quaternionToEuler(in.q, seq).angles_rad; }});
    m.push_back({"rotlab quaternionToEuler, lock tolerance 0", s, false,
                 [seq](const Input& in) { return quaternionToEuler(in.q, seq, 0.0).angles_rad; }});
    if (is_zyx)
      m.push_back({"GLM eulerAngles(q)", s, false, [](const Input& in) {
                     const glm::dvec3 pyr = glm::eulerAngles(bench::toGlm(in.q));  // R = Rz(z) Ry(y) Rx(x)
                     return Angles{pyr.z, pyr.y, pyr.x};
                   }});
    m.push_back({"GLM extractEulerAngle" + sq + "(mat4_cast(q))", s, false, [is_zyx](const Input& in) {
                   const glm::dmat4 g = glm::mat4_cast(bench::toGlm(in.q));
                   return is_zyx ? bench::glmEuler<bench::kGlmZYX>(g) : bench::glmEuler<bench::kGlmZXZ>(g);
                 }});
    m.push_back({std::string("Eigen q.toRotationMatrix().eulerAngles") + (is_zyx ? "(2,1,0)" : "(2,0,2)"), s, false,
                 [is_zyx](const Input& in) {
                   const Eigen::Matrix3d e = bench::toEigen(in.q).toRotationMatrix();
                   return eigenAngles(is_zyx ? e.eulerAngles(2, 1, 0) : e.eulerAngles(2, 0, 2));
                 }});
  }
  return m;
}

// ---------------------------------------------------------------------------------------------
// Test sets and the measurement.

struct Case {
  Input input;
  ML reference;  // long double, before rounding
  LD middle_rad;  // the reference middle angle
};

Input roundToDouble(const QL& q, const ML& m) {
  Input in;
  std::array<double, 9> rows{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rows[static_cast<std::size_t>(3 * i + j)] = static_cast<double>(m.a[i][j]);
  in.m = matrixFromRows(rows);
  in.q = Quaternion::fromWxyz(static_cast<double>(q.w), static_cast<double>(q.x), static_cast<double>(q.y),
                              static_cast<double>(q.z));
  return in;
}

LD middleFromMatrix(const Sequence& s, const ML& r) {
  if (!s.proper) return atan2l(-r.a[2][0], hypotl(r.a[0][0], r.a[1][0]));  // Rz Ry Rx: R31 = -sin b
  return atan2l(hypotl(r.a[0][2], r.a[1][2]), r.a[2][2]);                  // Rz Rx Rz: R33 = cos b
}

std::vector<Case> randomCases(const Sequence& s, std::size_t count, std::uint64_t seed) {
  std::vector<Case> cases;
  RandomRotations random(seed);
  for (std::size_t i = 0; i < count; ++i) {
    const Quaternion qd = random.next();
    const QL q{qd.w, qd.x, qd.y, qd.z};  // the double quaternion is the exact input
    const ML m = toMatrix(q);
    Case c{roundToDouble(q, m), m, middleFromMatrix(s, m)};
    c.input.q = qd;
    cases.push_back(c);
  }
  return cases;
}

std::vector<Case> lockCases(const Sequence& s, LD distance_rad, std::size_t count, std::uint64_t seed) {
  std::vector<Case> cases;
  RandomRotations random(seed);
  const LD pi = std::numbers::pi_v<LD>;
  for (std::size_t i = 0; i < count; ++i) {
    const LD a = (2 * static_cast<LD>(random.nextUniform()) - 1) * pi;
    const LD c = (2 * static_cast<LD>(random.nextUniform()) - 1) * pi;
    const bool other_side = i % 2 == 1;
    LD b;
    if (!s.proper) b = other_side ? -(pi / 2 - distance_rad) : pi / 2 - distance_rad;
    else b = other_side ? pi - distance_rad : distance_rad;
    const QL q = mul(mul(basicQ(s.axes[0], a), basicQ(s.axes[1], b)), basicQ(s.axes[2], c));
    const ML m = toMatrix(q);
    cases.push_back({roundToDouble(q, m), m, b});
  }
  return cases;
}

struct Errors {
  LD rotation = 0, middle = 0;
  std::size_t non_finite = 0;
};

Errors measure(const Method& method, const std::vector<Case>& cases) {
  Errors e;
  const LD pi = std::numbers::pi_v<LD>;
  for (const Case& c : cases) {
    const Angles a = method.extract(c.input);
    if (!std::isfinite(a[0]) || !std::isfinite(a[1]) || !std::isfinite(a[2])) {
      ++e.non_finite;
      continue;
    }
    e.rotation = std::max(e.rotation, rotationDistance(composeIntrinsic(method.seq->axes, a), c.reference));
    const LD b = a[1];
    const LD alt = method.seq->proper ? -c.middle_rad : pi - c.middle_rad;  // the other branch
    e.middle = std::max(e.middle, std::min(fabsl(wrapPi(b - c.middle_rad)), fabsl(wrapPi(b - alt))));
  }
  return e;
}

std::string cell(const Errors& e) {
  if (e.non_finite) return "NaN x" + std::to_string(e.non_finite);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1e", static_cast<double>(e.rotation));
  return buf;
}
std::string middleCell(const Errors& e) {
  if (e.non_finite) return "NaN x" + std::to_string(e.non_finite);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1e", static_cast<double>(e.middle));
  return buf;
}

bool parseCount(const char* text, std::size_t& out) {
  char* end = nullptr;
  const long long v = std::strtoll(text, &end, 10);
  if (end == text || *end != '\0' || v < 1 || v > 100'000'000) return false;
  out = static_cast<std::size_t>(v);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  bool markdown = false;
  std::size_t samples = 100000, lock_samples = 10000;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--markdown") {
      markdown = true;
    } else if (a.rfind("--samples=", 0) == 0) {
      if (!parseCount(argv[i] + 10, samples)) {
        std::fprintf(stderr, "rotlab_accuracy: --samples needs a whole number from 1 to 1e8, got '%s'\n", argv[i] + 10);
        return 2;
      }
      lock_samples = std::max<std::size_t>(2, std::min(lock_samples, samples / 10));
    } else if (a.rfind("--lock-samples=", 0) == 0) {
      if (!parseCount(argv[i] + 15, lock_samples)) {
        std::fprintf(stderr, "rotlab_accuracy: --lock-samples needs a whole number from 1 to 1e8, got '%s'\n", argv[i] + 15);
        return 2;
      }
    } else if (a == "--help" || a == "-h") {
      std::printf(
          "rotlab_accuracy [--markdown] [--samples=N] [--lock-samples=N]\n"
          "  --samples=N       random rotations (default 100000)\n"
          "  --lock-samples=N  rotations per distance from gimbal lock (default 10000)\n"
          "  --markdown        print the tables as Markdown\n");
      return 0;
    } else {
      std::fprintf(stderr, "rotlab_accuracy: unknown argument '%s' (try --help)\n", argv[i]);
      return 2;
    }
  }

  const LD distances[] = {0.0L, 1e-4L, 1e-6L, 1e-8L, 1e-10L, 1e-12L};
  const char* distance_names[] = {"lock", "1e-4", "1e-6", "1e-8", "1e-10", "1e-12"};
  const std::vector<Method> all = methods();
  struct Row {
    const Method* method;
    Errors random;
    std::vector<Errors> lock;
  };
  std::vector<Row> rows;
  bool conventions_ok = true;
  for (const Sequence* s : {&kZYX, &kZXZ}) {
    const std::vector<Case> random = randomCases(*s, samples, 1234);
    std::vector<std::vector<Case>> near;
    for (std::size_t d = 0; d < std::size(distances); ++d) near.push_back(lockCases(*s, distances[d], lock_samples, 5678 + d));
    for (const Method& m : all) {
      if (m.seq != s) continue;
      Row row{&m, measure(m, random), {}};
      if (row.random.non_finite || row.random.rotation > 1e-9L) {
        std::fprintf(stderr, "CONVENTION CHECK FAILED: %s (%s) rebuilds random rotations only to %s rad\n", m.name.c_str(),
                     s->name, cell(row.random).c_str());
        conventions_ok = false;
      }
      for (const auto& cases : near) row.lock.push_back(measure(m, cases));
      rows.push_back(row);
    }
  }

  const auto print = [&](const char* title, bool middle) {
    std::printf("\n%s\n", title);
    if (markdown) {
      std::printf("| conversion | method | random |");
      for (const char* d : distance_names) std::printf(" %s |", d);
      std::printf("\n|---|---|---:|");
      for (std::size_t i = 0; i < std::size(distance_names); ++i) std::printf("---:|");
      std::printf("\n");
    } else {
      std::printf("%-20s %-52s %9s", "conversion", "method", "random");
      for (const char* d : distance_names) std::printf(" %9s", d);
      std::printf("\n");
    }
    for (const Row& r : rows) {
      const std::string conv = std::string(r.method->from_matrix ? "matrix" : "quaternion") + " -> " + r.method->seq->name;
      const auto c = [&](const Errors& e) { return middle ? middleCell(e) : cell(e); };
      if (markdown) {
        std::printf("| %s | %s | %s |", conv.c_str(), r.method->name.c_str(), c(r.random).c_str());
        for (const Errors& e : r.lock) std::printf(" %s |", c(e).c_str());
      } else {
        std::printf("%-20s %-52s %9s", conv.c_str(), r.method->name.c_str(), c(r.random).c_str());
        for (const Errors& e : r.lock) std::printf(" %9s", c(e).c_str());
      }
      std::printf("\n");
    }
  };
  std::printf("Largest error against a long double reference, radians. Columns: %zu random rotations; then %zu "
              "rotations each at gimbal lock and 1e-4 ... 1e-12 rad from it (both singular sides). Intrinsic "
              "sequences (R = R_A R_B R_C).\n",
              samples, lock_samples);
  print("Rotation error: angle between the reference and the rotation rebuilt from the three angles (rad)", false);
  print("Middle-angle error, on the branch each library chose (rad)", true);
  std::printf("\nrotlab's default lock tolerance is %.0e rad: within it the third angle is set to 0 on purpose, so the "
              "rebuilt rotation may differ by about the distance from lock (see the 'lock tolerance 0' rows).\n",
              kGimbalToleranceRad);
  if (!conventions_ok) {
    std::fprintf(stderr, "rotlab_accuracy: a convention check failed; the tables compare unlike things\n");
    return 1;
  }
  return 0;
}
