// Every number a worked solution prints, of every kind, against the test's own arithmetic
// (own_math.hpp: the basic rotations, Rodrigues, the Hamilton product of eq. (23)-(26), eq. (34),
// slerp, and the Euler extraction written out below), never against solve().
//
// Each exercise gets the quantities its solution may show, computed independently: scalars (a
// printed number must be one of them to the digits printed), matrices (a printed 3x3 block must
// be one of them entry by entry) and, for the angle kinds, the answer in order. Numbers that are
// not results (equation tags "(9)", "1." of a list, the 3 of "/√3", the 2 of "φ/2") are left out
// before reading.
#include "own_math.hpp"

#include <rotlab/exercise/exercise.hpp>
#include <rotlab/exercise/io.hpp>
#include <rotlab/exercise/solution.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <regex>
#include <string>
#include <vector>

namespace {

using namespace rotlab;
using namespace rotlab::exercise;

constexpr int kSeeds = 40;

// ---------------------------------------------------------------------------------------------
// Reading the numbers of a line

struct Printed {
  double value;
  double tolerance;  // half a unit of the last printed digit, at least that of 4 decimals
};

bool isWordByte(unsigned char c) { return std::isalnum(c) != 0 || c == '_' || c == '.'; }

/// The numbers of `line`, with their sign when it is written against them ("-0.29", "−0.29");
/// a number glued to a name (R31, q0, 2t) is not one.
std::vector<Printed> numbersIn(std::string line) {
  // Not results: equation tags and citations, list numbers, the norm of a written direction.
  line = std::regex_replace(line, std::regex(R"([Ee]qs?\. ?\(?\d+\)?((-|–)\(?\d+\)?)?)"), " ");
  line = std::regex_replace(line, std::regex(R"(\(\d+\)(-\(\d+\))?)"), " ");
  line = std::regex_replace(line, std::regex(R"(^\s*\d+\. )"), " ");
  line = std::regex_replace(line, std::regex(R"(row \d, column \d)"), " ");
  line = std::regex_replace(line, std::regex(R"(\)/(√)?\d+)"), ") ");
  std::vector<Printed> out;
  const std::string minus = "\xE2\x88\x92";  // U+2212
  for (std::size_t i = 0; i < line.size(); ++i) {
    const auto c = static_cast<unsigned char>(line[i]);
    if (!std::isdigit(c)) continue;
    if (i > 0 && isWordByte(static_cast<unsigned char>(line[i - 1]))) {
      while (i < line.size() && isWordByte(static_cast<unsigned char>(line[i]))) ++i;  // rest of a name
      continue;
    }
    std::size_t end = i;
    while (end < line.size() && std::isdigit(static_cast<unsigned char>(line[end]))) ++end;
    int decimals = 0;
    if (end + 1 < line.size() && line[end] == '.' && std::isdigit(static_cast<unsigned char>(line[end + 1]))) {
      const std::size_t dot = end++;
      while (end < line.size() && std::isdigit(static_cast<unsigned char>(line[end]))) ++end;
      decimals = static_cast<int>(end - dot - 1);
    }
    if (end < line.size() && (line[end] == 'e') && end + 1 < line.size() && (line[end + 1] == '+' || line[end + 1] == '-')) {
      end += 2;
      while (end < line.size() && std::isdigit(static_cast<unsigned char>(line[end]))) ++end;
      decimals = 12;
    }
    if (end < line.size() && std::isalpha(static_cast<unsigned char>(line[end]))) {  // "2t", "3x": not a number
      i = end;
      continue;
    }
    double v = std::strtod(line.substr(i, end - i).c_str(), nullptr);
    if (i >= 1 && line[i - 1] == '-') v = -v;
    else if (i >= 3 && line.compare(i - 3, 3, minus) == 0) v = -v;
    out.push_back({v, 0.5 * std::pow(10.0, -std::max(decimals, 4)) * (1 + 1e-9) + 1e-12});
    i = end;
  }
  return out;
}

bool isMatrixRow(const std::string& line) {
  for (const char* bracket : {"\xE2\x8E\xA1", "\xE2\x8E\xA2", "\xE2\x8E\xA3"})  // ⎡ ⎢ ⎣
    if (line.find(bracket) != std::string::npos) return true;
  return false;
}

/// The numbers between the brackets of a matrix row ("K = ⎢ 0.5774 0.0000 -0.5774 ⎥").
std::vector<Printed> rowNumbers(const std::string& line) {
  std::size_t open = std::string::npos;
  for (const char* bracket : {"\xE2\x8E\xA1", "\xE2\x8E\xA2", "\xE2\x8E\xA3"})
    open = std::min(open, line.find(bracket));
  return numbersIn(line.substr(open + 3));
}

// ---------------------------------------------------------------------------------------------
// What a solution may show

struct Expected {
  std::vector<double> scalars{0, 1, 2, -1, 90, -90, 180, 360};  // ranges, φ/2, 1 − cos φ, 180° − β
  std::vector<own::M3> matrices;
  std::vector<std::vector<double>> answers;  // the answer's numbers in order: one of these

  void add(double v) { scalars.push_back(v); }
  void add(std::initializer_list<double> vs) {
    for (double v : vs) scalars.push_back(v);
  }
  void add(const own::V3& v) { add({v[0], v[1], v[2]}); }
  void add(const own::Q4& q) { add({q[0], q[1], q[2], q[3]}); }
  void addAngle(double a_rad) {
    // As shown in degrees or radians; ±180° may print either way.
    add({own::deg(a_rad), a_rad});
    if (std::abs(std::abs(own::deg(a_rad)) - 180.0) < 1e-3) add({-own::deg(a_rad), -a_rad});
  }
  void addEntries(const own::M3& m) {
    for (const auto& row : m)
      for (double v : row) add({v, -v});
  }
  void addMatrix(const own::M3& m) {
    matrices.push_back(m);
    addEntries(m);
  }
};

bool oneOf(const Printed& p, const std::vector<double>& values) {
  for (double v : values)
    if (std::abs(p.value - v) <= p.tolerance) return true;
  return false;
}

bool sameMatrix(const std::vector<std::vector<Printed>>& rows, const own::M3& m) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (std::abs(rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)].value - m[r][c]) >
          rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)].tolerance)
        return false;
  return true;
}

own::V3 v3(const Vec3& v) { return {v.x, v.y, v.z}; }
own::Q4 q4(const Quaternion& q) { return {q.w, q.x, q.y, q.z}; }
own::M3 m3(const Mat3& m) {
  own::M3 out{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[r][c] = m[c][r];  // GLM is column-major: m[column][row]
  return out;
}
char letter(Axis a) { return a == Axis::X ? 'x' : a == Axis::Y ? 'y' : 'z'; }
double wrap(double a_rad) {
  while (a_rad <= -own::pi) a_rad += 2 * own::pi;
  while (a_rad > own::pi) a_rad -= 2 * own::pi;
  return a_rad;
}

// ---------------------------------------------------------------------------------------------
// Euler angles written out: intrinsic R = R_i(a) R_j(b) R_k(c), extrinsic abc (a, b, c) = intrinsic
// cba (c, b, a). For Tait-Bryan i-j-k with e = +1 when (i, j, k) is cyclic: R_ik = e sin b,
// a = atan2(-e R_jk, R_kk), c = atan2(-e R_ij, R_ii). For proper i-j-i with k the third axis:
// R_ii = cos b, a = atan2(R_ji, -e R_ki), c = atan2(R_ij, e R_ik). At gimbal lock the sequence's
// last angle is 0 and the first is read off the one basic rotation that is left.

struct EulerReference {
  std::array<double, 3> angles_rad{};  // in the order of the sequence
  std::optional<std::array<double, 3>> other_rad;
  bool lock = false;
};

/// The angle of the basic rotation about `axis` that m is.
double basicAngle(int axis, const own::M3& m) {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  return std::atan2(m[v][u], m[u][u]);
}

EulerReference referenceEuler(const own::M3& R, const EulerSequence& seq) {
  const bool intrinsic = seq.isIntrinsic();
  const int i = static_cast<int>(seq.axis(intrinsic ? 0 : 2)), j = static_cast<int>(seq.axis(1));
  const bool proper = seq.isProperEuler();
  const int k = proper ? 3 - i - j : static_cast<int>(seq.axis(intrinsic ? 2 : 0));
  const double e = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
  double a, b, c, distance;
  if (proper) {
    b = std::atan2(std::hypot(R[i][j], R[i][k]), R[i][i]);
    a = std::atan2(R[j][i], -e * R[k][i]);
    c = std::atan2(R[i][j], e * R[i][k]);
    distance = std::min(b, own::pi - b);
  } else {
    b = std::atan2(e * R[i][k], std::hypot(R[i][i], R[i][j]));
    a = std::atan2(-e * R[j][k], R[k][k]);
    c = std::atan2(-e * R[i][j], R[i][i]);
    distance = own::pi / 2 - std::abs(b);
  }
  EulerReference ref;
  ref.lock = distance <= 1e-9;
  std::array<double, 3> seq_angles = intrinsic ? std::array<double, 3>{a, b, c} : std::array<double, 3>{c, b, a};
  if (ref.lock) {
    // The user's third angle is 0: R = R_1(first) R_2(b) (intrinsic) or R_2(b) R_1(first) (extrinsic).
    const own::M3 middle = own::basic(letter(seq.axis(1)), b);
    const own::M3 first = intrinsic ? own::mul(R, own::transpose(middle)) : own::mul(own::transpose(middle), R);
    seq_angles = {basicAngle(static_cast<int>(seq.axis(0)), first), b, 0.0};
  } else {
    ref.other_rad = std::array<double, 3>{wrap(seq_angles[0] + own::pi), proper ? -b : wrap(own::pi - b),
                                          wrap(seq_angles[2] + own::pi)};
  }
  ref.angles_rad = {wrap(seq_angles[0]), b, wrap(seq_angles[2])};
  return ref;
}

own::M3 eulerMatrix(const EulerSequence& seq, const std::array<double, 3>& a) {
  return own::euler(seq.name(), a[0], a[1], a[2]);
}

void addEuler(Expected& x, const own::M3& R, const EulerSequence& seq) {
  const EulerReference ref = referenceEuler(R, seq);
  // The test's extraction must rebuild R, or it is no reference.
  EXPECT_LT(own::maxDiff(eulerMatrix(seq, ref.angles_rad), R), 1e-9) << seq.name();
  // The answer: the angles, then the other branch if there is one; in degrees or radians.
  std::vector<double> answer_deg, answer_rad;
  for (double a : ref.angles_rad) {
    x.addAngle(a);
    answer_deg.push_back(own::deg(a));
    answer_rad.push_back(a);
  }
  if (ref.other_rad) {
    EXPECT_LT(own::maxDiff(eulerMatrix(seq, *ref.other_rad), R), 1e-9) << seq.name();
    for (double a : *ref.other_rad) {
      x.addAngle(a);
      answer_deg.push_back(own::deg(a));
      answer_rad.push_back(a);
    }
  }
  x.answers.push_back(answer_deg);
  x.answers.push_back(answer_rad);
  // The entries the formulas read and the hypotenuses of pairs of them.
  x.addEntries(R);
  for (int r = 0; r < 3; ++r)
    for (int c1 = 0; c1 < 3; ++c1)
      for (int c2 = c1 + 1; c2 < 3; ++c2) x.add({std::hypot(R[r][c1], R[r][c2]), std::hypot(R[c1][r], R[c2][r])});
  // The three rotations and their product.
  for (int n = 0; n < 3; ++n) x.addMatrix(own::basic(letter(seq.axis(n)), ref.angles_rad[static_cast<std::size_t>(n)]));
  x.addMatrix(eulerMatrix(seq, ref.angles_rad));
}

// ---------------------------------------------------------------------------------------------
// Each kind's quantities

Expected expectedFor(const Exercise& e) {
  Expected x;
  switch (e.kind()) {
    case Kind::AxisAngleToEuler: {
      const auto& p = e.as<AxisAngleToEuler>();
      const own::V3 axis = v3(p.axis), n = own::unit(axis);
      x.add(axis);
      x.add(n);
      x.addAngle(p.angle_rad);
      x.addAngle(p.angle_rad / 2);
      x.add({std::cos(p.angle_rad), std::sin(p.angle_rad), std::cos(p.angle_rad / 2), std::sin(p.angle_rad / 2)});
      const own::M3 K = {{{0, -n[2], n[1]}, {n[2], 0, -n[0]}, {-n[1], n[0], 0}}};
      x.addMatrix(K);
      x.addMatrix(own::mul(K, K));
      const own::M3 R = own::rodrigues(axis, p.angle_rad);
      x.addMatrix(R);
      const own::Q4 q = own::fromAxisAngle(axis, p.angle_rad);
      x.add(q);
      x.add(own::neg(q));  // the check by basic quaternions may come out as −q
      addEuler(x, R, p.sequence);
      break;
    }
    case Kind::EulerToMatrix: {
      const auto& p = e.as<EulerToMatrix>();
      for (int n = 0; n < 3; ++n) {
        const double a = p.angles_rad[static_cast<std::size_t>(n)];
        x.addAngle(a);
        x.addMatrix(own::basic(letter(p.sequence.axis(n)), a));
      }
      const own::M3 R = own::euler(p.sequence.name(), p.angles_rad[0], p.angles_rad[1], p.angles_rad[2]);
      x.addMatrix(R);
      std::vector<double> answer;
      for (const auto& row : R) answer.insert(answer.end(), row.begin(), row.end());
      x.answers.push_back(answer);
      break;
    }
    case Kind::MatrixToHeadPitchRoll: {
      const own::M3 R = m3(e.as<MatrixToHeadPitchRoll>().matrix);
      x.addMatrix(R);
      // Eq. (9) as atan2 against cos p = √(R31² + R33²); eq. (8), (10) and the lock are in addEuler.
      const double cos_p = std::hypot(R[2][0], R[2][2]);
      x.add(cos_p);
      x.addAngle(std::atan2(R[2][1], cos_p));
      addEuler(x, R, EulerSequence::parse("yxz"));
      break;
    }
    case Kind::BasicRotation: {
      const auto& p = e.as<BasicRotation>();
      x.addAngle(p.angle_rad);
      x.add({std::cos(p.angle_rad), std::sin(p.angle_rad)});
      x.addMatrix(own::basic(letter(p.axis), p.angle_rad));
      break;
    }
    case Kind::AxisAngleToQuaternion: {
      const auto& p = e.as<AxisAngleToQuaternion>();
      x.add(v3(p.axis));
      x.add(own::unit(v3(p.axis)));
      x.addAngle(p.angle_rad);
      x.addAngle(p.angle_rad / 2);
      x.add({std::cos(p.angle_rad / 2), std::sin(p.angle_rad / 2)});
      x.add(own::fromAxisAngle(v3(p.axis), p.angle_rad));  // eq. (34)
      x.add(own::neg(own::fromAxisAngle(v3(p.axis), p.angle_rad)));  // −q, the sign with w ≥ 0
      break;
    }
    case Kind::QuaternionAlgebra: {
      const auto& p = e.as<QuaternionAlgebra>();
      const own::Q4 q = q4(p.q), pp = q4(p.p);
      x.add(q);
      x.add(pp);
      const own::V3 qv{q[1], q[2], q[3]}, pv{pp[1], pp[2], pp[3]};
      x.add({q[0] * pp[0], own::dot(qv, pv)});
      x.add(own::cross(qv, pv));
      x.add(own::scale(pp[0], qv));
      x.add(own::scale(q[0], pv));
      x.add(own::hamilton(q, pp));
      x.add(own::conj(q));
      const double n2 = own::qdot(q, q);
      x.add({n2, std::sqrt(n2)});
      x.add(own::qscale(1.0 / n2, own::conj(q)));  // eq. (31)
      break;
    }
    case Kind::RotateVector: {
      const auto& p = e.as<RotateVector>();
      const own::Q4 given = q4(p.q), q = own::qscale(1.0 / own::qnorm(given), given);
      x.add(given);
      x.add(q);
      const own::V3 v = v3(p.vector);
      x.add(v);
      const own::Q4 qx = own::hamilton(q, {0, v[0], v[1], v[2]});
      x.add(qx);
      x.add(own::hamilton(qx, own::conj(q)));
      break;
    }
    case Kind::Compose: {
      const auto& p = e.as<Compose>();
      // The rotations as the teacher wrote them: their own numbers appear in the question.
      for (const std::string* text : {&p.first.text, &p.then.text})
        for (const Printed& n : numbersIn(*text)) x.add(n.value);
      const own::Q4 qa = q4(p.first.rotation().quaternion()), qb = q4(p.then.rotation().quaternion());
      // The test's own check that these are the written rotations: their matrices by eq. (37).
      EXPECT_LT(own::maxDiff(own::matrixOf(qa), m3(p.first.rotation().matrix())), 1e-12);
      for (const own::Q4& q : {qa, qb, own::hamilton(qb, qa), own::hamilton(qa, qb)}) {
        x.add(q);
        x.add(own::neg(q));
      }
      const own::Q4 ba = own::hamilton(qb, qa);
      x.addMatrix(own::mul(own::matrixOf(qb), own::matrixOf(qa)));
      const own::V3 v{ba[1], ba[2], ba[3]};
      const double angle = 2 * std::atan2(own::norm(v), std::abs(ba[0]));
      x.addAngle(angle);
      if (own::norm(v) > 0) {
        x.add(own::unit(v));
        x.add(own::scale(-1, own::unit(v)));
      }
      break;
    }
    case Kind::VectorOntoVector: {
      const auto& p = e.as<VectorOntoVector>();
      const own::V3 a = own::unit(v3(p.from)), b = own::unit(v3(p.to));
      x.add(v3(p.from));
      x.add(v3(p.to));
      x.add(a);
      x.add(b);
      const double c = std::clamp(own::dot(a, b), -1.0, 1.0);
      x.add(c);
      x.addAngle(std::acos(c));
      x.addAngle(std::acos(c) / 2);
      const own::V3 axb = own::cross(a, b);
      x.add(axb);
      if (own::norm(axb) > 1e-9) {
        const own::V3 n = own::unit(axb);
        x.add(n);
        const own::Q4 q = own::fromAxisAngle(n, std::acos(c));
        x.add(q);
        x.add(own::rotate(q, a));
      } else if (c < 0) {
        // Opposite directions: a half turn about any axis n ⟂ a; the one of eq. (13), either sign.
        const double ax = std::abs(a[0]), ay = std::abs(a[1]), az = std::abs(a[2]);
        const own::V3 n = own::unit((ax <= ay && ax <= az) ? own::V3{0, -a[2], a[1]}
                                    : (ay <= az)           ? own::V3{-a[2], 0, a[0]}
                                                           : own::V3{-a[1], a[0], 0});
        for (const double sign : {1.0, -1.0}) {
          x.add(own::scale(sign, n));
          x.add(own::Q4{0, sign * n[0], sign * n[1], sign * n[2]});
        }
        x.add(b);  // the check q (0, a) q* = (0, b)
      }
      break;
    }
    case Kind::Slerp: {
      const auto& p = e.as<Slerp>();
      const own::Q4 q0 = own::qscale(1 / own::qnorm(q4(p.from)), q4(p.from)), q1 = own::qscale(1 / own::qnorm(q4(p.to)), q4(p.to));
      x.add(q4(p.from));
      x.add(q4(p.to));
      x.add(q0);
      x.add(q1);
      x.add(own::neg(q1));
      x.add(p.t);
      const double d = own::qdot(q0, q1);
      x.add(d);
      const double omega = std::acos(std::clamp(p.shortest ? std::abs(d) : d, -1.0, 1.0));
      x.addAngle(omega);
      if (std::sin(omega) > 1e-12) x.add({std::sin((1 - p.t) * omega) / std::sin(omega), std::sin(p.t * omega) / std::sin(omega)});
      x.add(own::slerp(q0, q1, p.t, p.shortest));
      x.add(own::neg(own::slerp(q0, q1, p.t, p.shortest)));  // the key: the sign with w >= 0
      break;
    }
    case Kind::IsRotation: {
      const own::M3 m = m3(e.as<IsRotation>().matrix);
      x.addEntries(m);
      const own::M3 mtm = own::mul(own::transpose(m), m);
      x.addMatrix(mtm);
      double max_error = 0, sum_squares = 0;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
          const double d = mtm[r][c] - (r == c ? 1.0 : 0.0);
          max_error = std::max(max_error, std::abs(d));
          sum_squares += d * d;
        }
      x.add({max_error, std::sqrt(sum_squares), own::det(m)});
      break;
    }
    case Kind::CompleteBasis: {
      const own::V3 axis = v3(e.as<CompleteBasis>().axis), r = own::unit(axis);
      x.add(axis);
      x.add(r);
      // Eq. (13) with ties to the first smallest |component|, then (14) and (15).
      const double ax = std::abs(r[0]), ay = std::abs(r[1]), az = std::abs(r[2]);
      const own::V3 s_tilde = (ax <= ay && ax <= az) ? own::V3{0, -r[2], r[1]}
                              : (ay <= az)           ? own::V3{-r[2], 0, r[0]}
                                                     : own::V3{-r[1], r[0], 0};
      const own::V3 s = own::unit(s_tilde), t = own::cross(r, s);
      x.add(s_tilde);
      x.add(s);
      x.add(t);
      x.answers.push_back({s[0], s[1], s[2], t[0], t[1], t[2]});
      break;
    }
    case Kind::OrientToAnswer: {
      // The orientation: nose heading then elevation, R_z(ψ) R_y(−θ); the Euler angles as
      // written (three basic turns); or the axis-angle as written. Then q and its axis-angle.
      const auto& p = e.as<OrientToAnswer>();
      own::Q4 q{1, 0, 0, 0};
      x.add(e.tolerance.angle_deg);
      if (p.nose) {
        const own::V3 d = own::unit(v3(*p.nose));
        const double heading = std::atan2(d[1], d[0]), elevation = std::atan2(d[2], std::hypot(d[0], d[1]));
        x.add(v3(*p.nose));
        x.add(d);
        x.addAngle(heading);
        x.addAngle(elevation);
        const own::M3 R = own::mul(own::rz(heading), own::ry(-elevation));
        x.addMatrix(own::rz(heading));
        x.addMatrix(own::ry(-elevation));
        x.addMatrix(R);
        x.add(own::apply(R, {1, 0, 0}));
        x.add(own::apply(R, {0, 0, 1}));
        q = own::hamilton(own::fromAxisAngle({0, 0, 1}, heading), own::fromAxisAngle({0, 1, 0}, -elevation));
      } else if (p.target.parsed.form == RotationForm::Euler) {
        const std::string seq = p.target.parsed.sequence->name();
        const auto& v = p.target.parsed.values;
        for (double a : v) x.addAngle(own::rad(a));
        for (int n = 0; n < 3; ++n) x.addMatrix(own::basic(static_cast<char>(std::tolower(seq[static_cast<std::size_t>(n)])), own::rad(v[static_cast<std::size_t>(n)])));
        x.addMatrix(own::euler(seq, own::rad(v[0]), own::rad(v[1]), own::rad(v[2])));
        for (int n = 0; n < 3; ++n) {
          const char c = static_cast<char>(std::tolower(seq[static_cast<std::size_t>(n)]));
          const own::Q4 turn = own::fromAxisAngle({c == 'x' ? 1.0 : 0.0, c == 'y' ? 1.0 : 0.0, c == 'z' ? 1.0 : 0.0}, own::rad(v[static_cast<std::size_t>(n)]));
          q = std::isupper(static_cast<unsigned char>(seq[0])) ? own::hamilton(q, turn) : own::hamilton(turn, q);
        }
      } else {
        const auto& v = p.target.parsed.values;
        x.add(own::V3{v[0], v[1], v[2]});
        x.addAngle(own::rad(v[3]));
        x.addMatrix(own::rodrigues(own::unit({v[0], v[1], v[2]}), own::rad(v[3])));
        q = own::fromAxisAngle(own::unit({v[0], v[1], v[2]}), own::rad(v[3]));
      }
      if (q[0] < 0) q = own::neg(q);
      x.add(q);
      const own::V3 qv{q[1], q[2], q[3]};
      x.addAngle(2 * std::atan2(own::norm(qv), q[0]));
      if (own::norm(qv) > 1e-12) x.add(own::unit(qv));
      break;
    }
  }
  return x;
}

// ---------------------------------------------------------------------------------------------

std::string everyLine(const Solution& s) {
  std::string out = s.question + "\n";
  for (const auto& step : s.steps) {
    out += step.heading + "\n";
    for (const auto& line : step.lines) out += "    " + line + "\n";
  }
  return out + "Answer: " + s.answer + "\n";
}

/// Checks one exercise's worked solution; returns how many numbers it read.
int checkSolution(const Exercise& e, const std::string& label) {
  SCOPED_TRACE(label);
  const Expected x = expectedFor(e);
  const Solution s = solveStepByStep(e);
  std::vector<std::string> lines = {s.question};
  for (const auto& step : s.steps) {
    lines.push_back(step.heading);
    lines.insert(lines.end(), step.lines.begin(), step.lines.end());
  }
  int read = 0;
  std::vector<std::vector<Printed>> block;  // the rows of the matrix being read
  for (const std::string& line : lines) {
    if (isMatrixRow(line)) {
      block.push_back(rowNumbers(line));
      if (block.size() == 3) {
        bool shape = true;
        for (const auto& row : block) shape = shape && row.size() == 3;
        EXPECT_TRUE(shape) << "a matrix of three rows of three\n" << everyLine(s);
        bool known = false;
        for (const own::M3& m : x.matrices) known = known || (shape && sameMatrix(block, m));
        EXPECT_TRUE(known) << "a matrix the test does not compute, ending at: " << line << "\n" << everyLine(s);
        read += 9;
        block.clear();
      }
      continue;
    }
    EXPECT_TRUE(block.empty()) << "an incomplete matrix before: " << line;
    block.clear();
    for (const Printed& p : numbersIn(line)) {
      ++read;
      EXPECT_TRUE(oneOf(p, x.scalars)) << p.value << " in \"" << line << "\" is none of the test's own values\n" << everyLine(s);
    }
  }
  const std::vector<Printed> answer = numbersIn(s.answer);
  for (const Printed& p : answer) {
    ++read;
    EXPECT_TRUE(oneOf(p, x.scalars)) << p.value << " in the answer \"" << s.answer << "\"";
  }
  if (!x.answers.empty()) {
    bool same = false;
    for (const auto& want : x.answers) {
      if (want.size() != answer.size()) continue;
      bool all = true;
      for (std::size_t i = 0; i < want.size(); ++i) all = all && std::abs(answer[i].value - want[i]) <= answer[i].tolerance;
      same = same || all;
    }
    EXPECT_TRUE(same) << "the answer \"" << s.answer << "\" is not the test's, in order";
  }
  return read;
}

TEST(WorkedSolutions, EveryNumberOfTheLecturesExercises) {
  const ExerciseFile file = loadExerciseFile(std::string(ROTLAB_EXERCISE_EXAMPLES) + "/lecture.json");
  ASSERT_GE(file.exercises.size(), 12u);
  for (const Exercise& e : file.exercises) EXPECT_GT(checkSolution(e, "lecture.json:" + e.id), 3) << e.id;
}

class WorkedSolutionsOfKind : public ::testing::TestWithParam<Kind> {};

TEST_P(WorkedSolutionsOfKind, EveryNumberOfGeneratedExercises) {
  int read = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Exercise e = generate(GetParam(), static_cast<std::uint64_t>(seed));
    read += checkSolution(e, kindName(GetParam()) + " seed " + std::to_string(seed));
  }
  EXPECT_GT(read, 4 * kSeeds) << "the solutions print numbers";
}

INSTANTIATE_TEST_SUITE_P(AllTwelve, WorkedSolutionsOfKind, ::testing::ValuesIn(allKinds()), [](const auto& info) {
  std::string name = kindName(info.param);
  for (char& c : name)
    if (c == '-') c = '_';
  return name;
});

// The edge cases of every kind: the identity, half turns (180°), gimbal lock (at both signs of
// the pitch), equal and opposite directions, the ends of an interpolation, a reflection.
const char* const kEdgeExercises = R"({"exercises": [
  {"id": "e1-identity", "kind": "axis-angle-to-euler", "axis": [1, 2, 3], "angle_deg": 0, "sequence": "ZXZ"},
  {"id": "e1-half-turn", "kind": "axis-angle-to-euler", "axis": [1, 1, 0], "angle_deg": 180, "sequence": "zyx"},
  {"id": "e1-lock-proper", "kind": "axis-angle-to-euler", "axis": [0, 0, 1], "angle_deg": 40, "sequence": "ZXZ"},
  {"id": "e1-lock-tait-bryan", "kind": "axis-angle-to-euler", "axis": [0, 1, 0], "angle_deg": 90, "sequence": "XYZ"},
  {"id": "e1-lock-minus", "kind": "axis-angle-to-euler", "axis": [0, 1, 0], "angle_deg": -90, "sequence": "xyz"},
  {"id": "e2-zero", "kind": "euler-to-matrix", "sequence": "ZXZ", "angles_deg": [0, 0, 0]},
  {"id": "e2-lock", "kind": "euler-to-matrix", "sequence": "XYZ", "angles_deg": [10, 90, 20]},
  {"id": "e2-half-turns", "kind": "euler-to-matrix", "sequence": "zxz", "angles_deg": [180, 180, 180]},
  {"id": "e3-identity", "kind": "matrix-to-head-pitch-roll", "rotation": "identity"},
  {"id": "e3-lock-up", "kind": "matrix-to-head-pitch-roll", "rotation": "euler yxz 30,90,10"},
  {"id": "e3-lock-down", "kind": "matrix-to-head-pitch-roll", "rotation": "euler yxz 30,-90,10"},
  {"id": "e3-half-turn", "kind": "matrix-to-head-pitch-roll", "rotation": "euler yxz 180,0,0"},
  {"id": "e4-half-turn", "kind": "basic-rotation", "axis": "y", "angle_deg": 180},
  {"id": "e4-zero", "kind": "basic-rotation", "axis": "x", "angle_deg": 0},
  {"id": "e5-half-turn", "kind": "axis-angle-to-quaternion", "axis": [1, 1, 0], "angle_deg": 180},
  {"id": "e5-zero", "kind": "axis-angle-to-quaternion", "axis": [0, 0, 2], "angle_deg": 0},
  {"id": "e5-full-turn", "kind": "axis-angle-to-quaternion", "axis": [0, 3, 4], "angle_deg": 360},
  {"id": "e6-identity-product", "kind": "quaternion-algebra", "operation": "product", "q": [1, 0, 0, 0], "p": [0, 1, -2, 3]},
  {"id": "e6-pure-inverse", "kind": "quaternion-algebra", "operation": "inverse", "q": [0, 0, 2, 0]},
  {"id": "e6-real-norm", "kind": "quaternion-algebra", "operation": "norm", "q": [-3, 0, 0, 0]},
  {"id": "e6-identity-conjugate", "kind": "quaternion-algebra", "operation": "conjugate", "q": [1, 0, 0, 0]},
  {"id": "e7-identity", "kind": "rotate-vector", "q": [1, 0, 0, 0], "vector": [1, 2, 3]},
  {"id": "e7-half-turn", "kind": "rotate-vector", "rotation": "axis-angle 0,0,1 180", "vector": [1, 2, 3]},
  {"id": "e7-on-axis", "kind": "rotate-vector", "rotation": "axis-angle 1,1,1 80", "vector": [2, 2, 2]},
  {"id": "e8-identity", "kind": "compose", "first": "identity", "then": "axis-angle 1,0,0 90"},
  {"id": "e8-half-turns", "kind": "compose", "first": "axis-angle 1,0,0 180", "then": "axis-angle 0,1,0 180"},
  {"id": "e9-same", "kind": "vector-onto-vector", "from": [1, 2, 2], "to": [2, 4, 4]},
  {"id": "e9-opposite", "kind": "vector-onto-vector", "from": [0, 0, 1], "to": [0, 0, -3]},
  {"id": "e9-opposite-oblique", "kind": "vector-onto-vector", "from": [1, 1, 1], "to": [-1, -1, -1]},
  {"id": "e10-start", "kind": "slerp", "from": "axis-angle 1,0,0 30", "to": "axis-angle 0,1,0 60", "t": 0},
  {"id": "e10-end", "kind": "slerp", "from": "axis-angle 1,0,0 30", "to": "axis-angle 0,1,0 60", "t": 1},
  {"id": "e10-same", "kind": "slerp", "from": [1, 0, 0, 0], "to": [1, 0, 0, 0], "t": 0.5},
  {"id": "e10-opposite-sign", "kind": "slerp", "from": [0.8, 0.6, 0, 0], "to": [-0.6, 0, 0.8, 0], "t": 0.25},
  {"id": "e10-long-arc", "kind": "slerp", "from": [0.8, 0.6, 0, 0], "to": [-0.6, 0, 0.8, 0], "t": 0.25, "shortest": false},
  {"id": "e11-identity", "kind": "is-rotation", "matrix": [1, 0, 0, 0, 1, 0, 0, 0, 1]},
  {"id": "e11-mirror", "kind": "is-rotation", "matrix": [1, 0, 0, 0, 1, 0, 0, 0, -1]},
  {"id": "e11-half-turn", "kind": "is-rotation", "matrix": [-1, 0, 0, 0, -1, 0, 0, 0, 1]},
  {"id": "e11-scaled", "kind": "is-rotation", "matrix": [2, 0, 0, 0, 1, 0, 0, 0, 1]},
  {"id": "e12-z", "kind": "complete-basis", "axis": [0, 0, 1]},
  {"id": "e12-x", "kind": "complete-basis", "axis": [5, 0, 0]},
  {"id": "e12-tie", "kind": "complete-basis", "axis": [1, 1, 1]},
  {"id": "e12-minus", "kind": "complete-basis", "axis": [0, -1, 0]},
  {"id": "e13-identity", "kind": "orient-to-answer", "target": "axis-angle 0,0,1 0"},
  {"id": "e13-half-turn", "kind": "orient-to-answer", "target": "axis-angle 1,1,0 180"},
  {"id": "e13-euler-lock", "kind": "orient-to-answer", "target": "euler ZYX 30,90,10"},
  {"id": "e13-nose-ahead", "kind": "orient-to-answer", "nose": [1, 0, 0]},
  {"id": "e13-nose-back-and-up", "kind": "orient-to-answer", "nose": [-1, 0, 20]}
]})";

TEST(WorkedSolutions, EveryNumberAtTheEdgeCasesOfEveryKind) {
  const ExerciseFile file = parseExerciseFile(kEdgeExercises, "edge cases");
  std::vector<int> per_kind(kKindCount, 0);
  for (const Exercise& e : file.exercises) {
    EXPECT_GT(checkSolution(e, "edge case " + e.id), 0) << e.id;
    ++per_kind[static_cast<std::size_t>(static_cast<int>(e.kind()) - 1)];
  }
  for (int k = 0; k < kKindCount; ++k) EXPECT_GE(per_kind[static_cast<std::size_t>(k)], 2) << kindName(static_cast<Kind>(k + 1));
}

// The reader itself: it must find the numbers, and only those.
TEST(WorkedSolutions, ReadsTheNumbersOfALine) {
  const auto values = [](const std::string& line) {
    std::vector<double> v;
    for (const Printed& p : numbersIn(line)) v.push_back(p.value);
    return v;
  };
  EXPECT_EQ(values("α = atan2(R13, −R23) = atan2(0.844, 0.2931) = 70.8481°"), (std::vector<double>{0.844, 0.2931, 70.8481}));
  EXPECT_EQ(values("p = atan2(R32, √(R31² + R33²)) = atan2(−0.4226, 0.9063) = -25°   (9)"), (std::vector<double>{-0.4226, 0.9063, -25}));
  EXPECT_EQ(values("n = (1, 1, 1)/√3 = (0.5774, 0.5774, 0.5774)"), (std::vector<double>{1, 1, 1, 0.5774, 0.5774, 0.5774}));
  EXPECT_EQ(values("1. rotate by α = 70.8481° about the Z axis (eq. (3)-(5))"), (std::vector<double>{70.8481}));
  EXPECT_EQ(values("q_s p_s − q_v · p_v = 0 − -5 = 5"), (std::vector<double>{0, -5, 5}));
  EXPECT_NEAR(numbersIn("0.844")[0].tolerance, 0.5e-4, 1e-9);
  EXPECT_NEAR(numbersIn("0.810251")[0].tolerance, 0.5e-6, 1e-9);
}

}  // namespace
