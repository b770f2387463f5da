// Worked solutions, step by step, with the lecture's formulas and the exercise's numbers.
#include "format.hpp"

#include <rotlab/align.hpp>
#include <rotlab/angle.hpp>
#include <rotlab/axis_angle.hpp>
#include <rotlab/exercise/solution.hpp>
#include <rotlab/interpolation.hpp>
#include <rotlab/matrix.hpp>
#include <rotlab/presets.hpp>
#include <rotlab/text_form.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace rotlab::exercise {

using namespace detail;

namespace {

std::string squared(double v) { return v < 0 ? "(" + num(v) + ")²" : num(v) + "²"; }

std::string entry(int row, int col) { return "R" + std::to_string(row + 1) + std::to_string(col + 1); }

void addMatrix(SolutionStep& step, const std::string& name, const Mat3& m, int decimals = 4) {
  const auto lines = matrixLines(m, decimals);
  const std::string pad(displayWidth(name) + 3, ' ');
  for (std::size_t i = 0; i < lines.size(); ++i) step.lines.push_back((i == 1 ? name + " = " : pad) + lines[i]);
}

Mat3 crossMatrix(const Vec3& n) {
  return matrixFromRows({0, -n.z, n.y, n.z, 0, -n.x, -n.y, n.x, 0});
}

/// The extraction formulas of an Euler sequence, derived for intrinsic i-j-k (extrinsic abc with
/// angles (α, β, γ) is intrinsic cba with (γ, β, α)). s = +1 when (i, j, k) is cyclic (xyz,
/// yzx, zxy), -1 otherwise.
///   proper Euler i-j-i:  β = atan2(√(R_ij² + R_ik²), R_ii),  first = atan2(R_ji, −s R_ki),
///                        last = atan2(R_ij, s R_ik)
///   Tait-Bryan i-j-k:    β = arcsin(s R_ik),  first = atan2(−s R_jk, R_kk),  last = atan2(−s R_ij, R_ii)
/// Returns the lines and the three angles (radians) in the order of the sequence.
struct Extraction {
  std::vector<std::string> lines;
  EulerAnglesRad angles_rad{};
};

Extraction extractWithFormulas(const Mat3& R, const EulerSequence& seq, bool radians, bool locked) {
  Extraction out;
  const bool intr = seq.isIntrinsic();
  const int i = static_cast<int>(seq.axis(intr ? 0 : 2)), j = static_cast<int>(seq.axis(1));
  const int k = seq.isProperEuler() ? 3 - i - j : static_cast<int>(seq.axis(intr ? 2 : 0));
  const double s = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;  // (i, j, k) cyclic?
  const std::string first = intr ? "α" : "γ", last = intr ? "γ" : "α";
  const std::string sneg = s > 0 ? "−" : "", spos = s > 0 ? "" : "−";
  const auto v = [&](int r, int c) { return at(R, r, c); };
  const auto value = [&](double a_rad) { return angle(a_rad, radians); };
  // At gimbal lock both arguments of the outer atan2 are 0 up to rounding: no value to print.
  const auto outer = [&](double a_rad) { return locked ? std::string("undefined (gimbal lock)") : value(a_rad); };
  double a_first, b, a_last;
  if (!intr)
    out.lines.push_back("extrinsic " + seq.name() + " with (α, β, γ) is R = " + sequenceFormula(seq) +
                        ", i.e. intrinsic " + seq.reversedKind().name() + " with the angles (γ, β, α):");
  if (seq.isProperEuler()) {
    b = std::atan2(std::hypot(v(i, j), v(i, k)), v(i, i));
    a_first = std::atan2(v(j, i), -s * v(k, i));
    a_last = std::atan2(v(i, j), s * v(i, k));
    out.lines.push_back("β = atan2(√(" + entry(i, j) + "² + " + entry(i, k) + "²), " + entry(i, i) + ") = atan2(√(" +
                        squared(v(i, j)) + " + " + squared(v(i, k)) + "), " + num(v(i, i)) + ") = " + value(b) +
                        "   (that is arccos(" + entry(i, i) + "), in [0°, 180°])");
    out.lines.push_back(first + " = atan2(" + entry(j, i) + ", " + sneg + entry(k, i) + ") = atan2(" + num(v(j, i)) + ", " +
                        num(-s * v(k, i)) + ") = " + outer(a_first));
    out.lines.push_back(last + " = atan2(" + entry(i, j) + ", " + spos + entry(i, k) + ") = atan2(" + num(v(i, j)) + ", " +
                        num(s * v(i, k)) + ") = " + outer(a_last));
  } else {
    b = std::atan2(s * v(i, k), std::hypot(v(j, k), v(k, k)));
    a_first = std::atan2(-s * v(j, k), v(k, k));
    a_last = std::atan2(-s * v(i, j), v(i, i));
    out.lines.push_back("β = arcsin(" + spos + entry(i, k) + ") = arcsin(" + num(s * v(i, k)) + ") = " + value(b) +
                        "   (in [−90°, 90°])");
    out.lines.push_back(first + " = atan2(" + sneg + entry(j, k) + ", " + entry(k, k) + ") = atan2(" + num(-s * v(j, k)) +
                        ", " + num(v(k, k)) + ") = " + outer(a_first));
    out.lines.push_back(last + " = atan2(" + sneg + entry(i, j) + ", " + entry(i, i) + ") = atan2(" + num(-s * v(i, j)) +
                        ", " + num(v(i, i)) + ") = " + outer(a_last));
  }
  out.angles_rad = intr ? EulerAnglesRad{a_first, b, a_last} : EulerAnglesRad{a_last, b, a_first};
  return out;
}

std::string anglesText(const EulerAnglesRad& a, bool radians, const char* n0 = "α", const char* n1 = "β", const char* n2 = "γ") {
  return std::string("(") + n0 + ", " + n1 + ", " + n2 + ") = (" + angle(a[0], radians) + ", " + angle(a[1], radians) + ", " +
         angle(a[2], radians) + ")";
}

/// The three rotations one after the other, with their matrices and the orientations to animate.
void threeRotations(Solution& sol, SolutionStep& step, const EulerSequence& seq, const EulerAnglesRad& a, bool radians,
                    const char* names[3]) {
  const char* primes[3] = {"", "'", "''"};
  for (int n = 0; n < 3; ++n) {
    const Axis axis = seq.axis(n);
    std::string line = std::to_string(n + 1) + ". rotate by " + names[n] + " = " + angle(a[static_cast<std::size_t>(n)], radians) + " about ";
    line += seq.isIntrinsic() ? "the " + std::string(n ? "moving " : "") + upperAxis(axis) + primes[n] + " axis"
                              : "the fixed " + std::string(1, axisLetter(axis)) + " axis";
    step.lines.push_back(line);
  }
  step.lines.push_back(seq.isIntrinsic() ? "about the moving axes each new factor multiplies on the right: R = " + sequenceFormula(seq, names[0], names[1], names[2])
                                         : "about the fixed axes each new factor multiplies on the left: R = " + sequenceFormula(seq, names[0], names[1], names[2]));
  Rotation stage;
  for (int n = 0; n < 3; ++n) {
    const Axis axis = seq.axis(n);
    const Rotation basic = Rotation::fromBasic(axis, a[static_cast<std::size_t>(n)]);
    addMatrix(step, std::string("R_") + axisLetter(axis) + "(" + names[n] + ")", basicRotation(axis, a[static_cast<std::size_t>(n)]));
    stage = seq.isIntrinsic() ? stage * basic : basic * stage;
    sol.stages.push_back(stage);
    sol.stage_labels.push_back(std::string("R_") + axisLetter(axis) + "(" + angle(a[static_cast<std::size_t>(n)], radians, 2) + ")");
  }
  addMatrix(step, "product", eulerToMatrix(seq, a));
}

void eulerFromMatrix(Solution& sol, const Mat3& R, const EulerSequence& seq, bool radians, bool camera) {
  const EulerSolution lib = camera ? cameraAngles(R) : matrixToEuler(R, seq);
  SolutionStep extract{std::string(camera ? "The angles by eq. (8)-(10)" : "The angles of " + seq.name() + " from the entries of R"), {}};
  const char* n_camera[3] = {"h", "p", "r"};
  const char* n_euler[3] = {"α", "β", "γ"};
  const char** names = camera ? n_camera : n_euler;
  if (camera) {
    const HeadPitchRollRad hpr = cameraAnglesEq8to10(R);
    extract.lines.push_back("E(h, p, r) = R_z(r) R_x(p) R_y(h) of eq. (7) has R32 = sin p, R31 = −cos p sin h, R33 = cos p cos h, R12 = −sin r cos p, R22 = cos r cos p, so");
    const auto outer = [&](double a_rad) { return lib.gimbal_lock ? std::string("undefined (gimbal lock)") : angle(a_rad, radians); };
    extract.lines.push_back("h = atan2(−R31, R33) = atan2(" + num(-at(R, 2, 0)) + ", " + num(at(R, 2, 2)) + ") = " + outer(hpr.head_rad) + "   (8)");
    extract.lines.push_back("p = arcsin(R32) = arcsin(" + num(at(R, 2, 1)) + ") = " + angle(hpr.pitch_rad, radians) + "   (9)");
    extract.lines.push_back("r = atan2(−R12, R22) = atan2(" + num(-at(R, 0, 1)) + ", " + num(at(R, 1, 1)) + ") = " + outer(hpr.roll_rad) + "   (10)");
  } else {
    const Extraction ex = extractWithFormulas(R, seq, radians, lib.gimbal_lock);
    extract.lines = ex.lines;
  }
  if (lib.gimbal_lock) {
    extract.lines.push_back("gimbal lock: the middle angle is " + angle(lib.angles_rad[1], radians) +
                            ", so the first and third rotations turn about the same axis and only their " +
                            (lib.free_combination_sign > 0 ? "sum" : "difference") + " is determined");
    extract.lines.push_back(std::string("choose ") + names[2] + " = 0; then " + names[0] + (lib.free_combination_sign > 0 ? " + " : " − ") + names[2] +
                            " = " + angle(lib.angles_rad[0], radians) + ", and every other split is just as correct");
  }
  extract.lines.push_back("answer: " + anglesText(lib.angles_rad, radians, names[0], names[1], names[2]));
  sol.steps.push_back(extract);
  if (lib.alternative_rad) {
    SolutionStep branch{"The other branch", {}};
    branch.lines.push_back(seq.isProperEuler() ? std::string("β and −β have the same cos β: (α + 180°, −β, γ + 180°) gives the same R")
                                               : std::string(names[1]) + " and 180° − " + names[1] + " have the same sin: (" + names[0] + " + 180°, 180° − " +
                                                     names[1] + ", " + names[2] + " + 180°) gives the same R");
    branch.lines.push_back("second solution: " + anglesText(*lib.alternative_rad, radians, names[0], names[1], names[2]));
    sol.steps.push_back(branch);
  }
  SolutionStep rotations{"The three rotations", {}};
  threeRotations(sol, rotations, seq, lib.angles_rad, radians, names);
  sol.steps.push_back(rotations);
  sol.answer = anglesText(lib.angles_rad, radians, names[0], names[1], names[2]) + " in " + seq.name() +
               (lib.alternative_rad ? "; or " + anglesText(*lib.alternative_rad, radians, names[0], names[1], names[2]) : "");
}

std::string quatLine(const Quaternion& q, int d = 4) { return quat(q, d); }

}  // namespace

Solution solveStepByStep(const Exercise& e) {
  const Key key = solve(e);
  Solution sol;
  const Statement st = statement(e);
  sol.title = st.title;
  sol.question = st.text;
  const bool rad = e.radians;
  switch (e.kind) {
    case Kind::AxisAngleToEuler: {
      const Vec3 n = glm::normalize(e.axis);
      const double phi = e.angle_rad;
      SolutionStep s1{"1. The unit axis", {"n = " + direction(e.axis) + " = " + vec(n) + ",  φ = " + angle(phi, rad) +
                                               ",  cos φ = " + num(std::cos(phi)) + ",  sin φ = " + num(std::sin(phi))}};
      sol.steps.push_back(s1);
      SolutionStep s2{"2. The matrix by Rodrigues' formula R = I + sin φ K + (1 − cos φ) K²", {}};
      s2.lines.push_back("K is the cross-product matrix of n (K x = n × x):");
      addMatrix(s2, "K", crossMatrix(n));
      addMatrix(s2, "K²", crossMatrix(n) * crossMatrix(n));
      const Mat3 R = axisAngleToMatrixRodrigues(n, phi);
      addMatrix(s2, "R", R);
      s2.lines.push_back("(the same as eq. (11)-(12): M R_x(φ) Mᵀ with M = (r s t) holding the basis of eq. (13)-(15) as columns)");
      sol.steps.push_back(s2);
      const std::size_t before = sol.steps.size();
      eulerFromMatrix(sol, R, e.sequence, rad, false);
      for (std::size_t i = before; i < sol.steps.size(); ++i)
        sol.steps[i].heading = std::to_string(i + 1) + ". " + sol.steps[i].heading;
      const Quaternion q = Quaternion::fromAxisAngle(n, phi);
      SolutionStep sq{std::to_string(sol.steps.size() + 1) + ". The quaternion (eq. 34)", {}};
      sq.lines.push_back("q = (cos φ/2, sin φ/2 n) = (cos " + angle(phi / 2, rad) + ", sin " + angle(phi / 2, rad) + " · " + vec(n) + ") = " + quatLine(q));
      const EulerAnglesRad key_angles = Rotation::fromQuaternion(q).euler(e.sequence).angles_rad;
      sq.lines.push_back("check: the product of the three basic quaternions (cos(a/2), sin(a/2) axis) of these angles is " +
                         quatLine(eulerToQuaternion(e.sequence, key_angles)) + " (q or −q: the same rotation)");
      sol.steps.push_back(sq);
      break;
    }
    case Kind::MatrixToHeadPitchRoll: {
      const Mat3 R = Rotation::fromMatrixOrthonormalized(e.matrix).matrix();
      SolutionStep s0{"The matrix", {}};
      addMatrix(s0, "R", e.matrix, 6);
      sol.steps.push_back(s0);
      eulerFromMatrix(sol, R, cameraHeadPitchRollSequence(), rad, true);
      break;
    }
    case Kind::EulerToMatrix: {
      SolutionStep s{"The product of the basic rotations (eq. 3-5)", {}};
      const char* names[3] = {"α", "β", "γ"};
      threeRotations(sol, s, e.sequence, e.angles_rad, rad, names);
      sol.steps.push_back(s);
      sol.answer = "R = " + join(key.values, 4);
      break;
    }
    case Kind::BasicRotation: {
      const double c = std::cos(e.angle_rad), s = std::sin(e.angle_rad);
      SolutionStep st1{std::string("R_") + axisLetter(e.basic_axis) + "(φ), eq. (" + std::to_string(3 + static_cast<int>(e.basic_axis)) + ")",
                       {"cos φ = " + num(c, 6) + ",  sin φ = " + num(s, 6),
                        std::string("the ") + axisLetter(e.basic_axis) + " row and column are those of the identity; −sin φ stands " +
                            (e.basic_axis == Axis::Y ? "below the diagonal (row 3, column 1)" : "above the diagonal")}};
      addMatrix(st1, std::string("R_") + axisLetter(e.basic_axis), basicRotation(e.basic_axis, e.angle_rad), 6);
      sol.steps.push_back(st1);
      sol.stages = {*key.rotation};
      sol.stage_labels = {std::string("R_") + axisLetter(e.basic_axis) + "(" + angle(e.angle_rad, rad, 2) + ")"};
      sol.answer = "R = " + join(key.values, 6);
      break;
    }
    case Kind::AxisAngleToQuaternion: {
      const Vec3 n = glm::normalize(e.axis);
      SolutionStep s{"Eq. (34): q = (cos φ/2, sin φ/2 n)",
                     {"n = " + direction(e.axis) + " = " + vec(n, 6),
                      "φ/2 = " + angle(e.angle_rad / 2, rad) + ",  cos φ/2 = " + num(std::cos(e.angle_rad / 2), 6) + ",  sin φ/2 = " + num(std::sin(e.angle_rad / 2), 6),
                      "q = " + quat(fromWxyzList(key.values), 6)}};
      if (key.values[0] < 0) s.lines.push_back("(−q = " + quat(-fromWxyzList(key.values), 6) + " is the same rotation)");
      sol.steps.push_back(s);
      sol.stages = {*key.rotation};
      sol.stage_labels = {angle(e.angle_rad, rad, 2) + " about " + vec(n, 3)};
      sol.answer = "q = " + quat(fromWxyzList(key.values), 6);
      break;
    }
    case Kind::QuaternionAlgebra: {
      SolutionStep s{"", {}};
      const Quaternion& q = e.q;
      const Quaternion& p = e.p;
      switch (e.operation) {
        case QuaternionOperation::Product: {
          s.heading = "The Hamilton product, eq. (27): q p = (q_s p_s − q_v · p_v, q_v × p_v + p_s q_v + q_s p_v)";
          s.lines.push_back("q = " + quat(q) + ",  p = " + quat(p));
          s.lines.push_back("q_s p_s − q_v · p_v = " + num(q.w * p.w) + " − " + num(glm::dot(q.vector(), p.vector())) + " = " + num(q.w * p.w - glm::dot(q.vector(), p.vector())));
          s.lines.push_back("q_v × p_v = " + vec(glm::cross(q.vector(), p.vector())) + ",  p_s q_v = " + vec(p.w * q.vector()) + ",  q_s p_v = " + vec(q.w * p.vector()));
          break;
        }
        case QuaternionOperation::Conjugate:
          s.heading = "The conjugate, eq. (29): q* = (q_s, −q_v)";
          break;
        case QuaternionOperation::Norm:
          s.heading = "The norm, eq. (30): n(q) = √(q q*) = √(q_s² + q_x² + q_y² + q_z²)";
          s.lines.push_back("n(q)² = " + num(q.squaredNorm()));
          break;
        case QuaternionOperation::Inverse:
          s.heading = "The inverse, eq. (31): q⁻¹ = q* / n(q)²";
          s.lines.push_back("q* = " + quat(q.conjugate()) + ",  n(q)² = " + num(q.squaredNorm()));
          break;
      }
      s.lines.push_back("result: " + (key.shape == AnswerShape::Scalar ? num(key.values[0], 6) : quat(fromWxyzList(key.values), 6)));
      sol.steps.push_back(s);
      sol.answer = s.lines.back().substr(8);
      break;
    }
    case Kind::RotateVector: {
      const Quaternion q = e.q.normalized();
      const Quaternion x = Quaternion::pure(e.vector);
      const Quaternion qx = q * x;
      const Quaternion r = qx * q.conjugate();
      SolutionStep s{"Eq. (37): x ↦ (0, x) ↦ q (0, x) q* = (0, x')",
                     {"(0, x) = " + quat(x), "q (0, x) = " + quat(qx), "q (0, x) q* = " + quat(r) + "   (scalar part 0, as it must be)",
                      "x' = " + vec(r.vector(), 6)}};
      sol.steps.push_back(s);
      sol.stages = {Rotation::fromQuaternion(q)};
      sol.stage_labels = {"q"};
      sol.answer = "x' = " + vec(r.vector(), 6);
      break;
    }
    case Kind::Compose: {
      const Rotation A = parseRotation(e.first_text).rotation, B = parseRotation(e.second_text).rotation;
      SolutionStep s{"Eq. (38): first A, then B is q_B q_A (and B A for matrices)",
                     {"q_A = " + quat(A.quaternion()), "q_B = " + quat(B.quaternion()), "q_B q_A = " + quat(B.quaternion() * A.quaternion()) +
                      "   (the order matters: q_A q_B = " + quat(A.quaternion() * B.quaternion()) + ")"}};
      if ((B.quaternion() * A.quaternion()).w < 0)
        s.lines.push_back("−(q_B q_A) = " + quat((B * A).quaternion()) + " is the same rotation (w ≥ 0 by convention)");
      addMatrix(s, "B A", (B * A).matrix());
      const AxisAngle aa = (B * A).axisAngle();
      s.lines.push_back("as axis-angle: " + angle(aa.angle_rad, false) + " about " + vec(aa.axis));
      sol.steps.push_back(s);
      sol.stages = {A, B * A};
      sol.stage_labels = {"A", "then B"};
      sol.answer = "q = " + quat((B * A).quaternion(), 6);
      break;
    }
    case Kind::VectorOntoVector: {
      const Vec3 a = glm::normalize(e.vector), b = glm::normalize(e.vector_to);
      const Vec3 c = glm::cross(a, b);
      const double theta = std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0));
      SolutionStep s{"The rotation about a × b by the angle between a and b",
                     {"a = " + vec(a) + ",  b = " + vec(b) + "   (normalized)", "cos θ = a · b = " + num(glm::dot(a, b)) + ",  θ = " + angle(theta, false),
                      "a × b = " + vec(c) + ",  n = (a × b)/|a × b| = " + (glm::length(c) > 1e-12 ? vec(glm::normalize(c)) : std::string("undefined (parallel)")),
                      "q = (cos θ/2, sin θ/2 n) = " + quat(key.rotation->quaternion()) + "   (eq. 34)",
                      "check: q (0, a) q* = (0, " + vec(key.rotation->apply(a)) + ") = (0, b)",
                      "every rotation R with R a = b is correct; this one is the smallest"}};
      sol.steps.push_back(s);
      sol.stages = {*key.rotation};
      sol.stage_labels = {"a onto b"};
      sol.answer = "q = " + quat(key.rotation->quaternion(), 6);
      break;
    }
    case Kind::Slerp: {
      const Quaternion q0 = e.q.normalized();
      Quaternion q1 = e.p.normalized();
      SolutionStep s{"slerp(q₀, q₁, t) = (sin((1−t)Ω) q₀ + sin(tΩ) q₁) / sin Ω, cos Ω = q₀ · q₁  (eq. 40 with q1, q2 renamed)", {}};
      s.lines.push_back("q₀ · q₁ = " + num(dot(q0, q1), 6));
      if (e.shortest && dot(q0, q1) < 0) {
        q1 = -q1;
        s.lines.push_back("negative: use −q₁ = " + quat(q1) + " (the same rotation, the shorter arc)");
      }
      const double omega = std::acos(std::clamp(dot(q0, q1), -1.0, 1.0));
      s.lines.push_back("Ω = " + angle(omega, false) + ",  weights sin((1−t)Ω)/sin Ω = " + (std::sin(omega) > 1e-12 ? num(std::sin((1 - e.t) * omega) / std::sin(omega), 6) : std::string("1 − t")) +
                        ",  sin(tΩ)/sin Ω = " + (std::sin(omega) > 1e-12 ? num(std::sin(e.t * omega) / std::sin(omega), 6) : std::string("t")));
      s.lines.push_back("result: " + quat(fromWxyzList(key.values), 6));
      sol.steps.push_back(s);
      sol.stages = {Rotation::fromQuaternion(q0), *key.rotation};
      sol.stage_labels = {"t = 0", "t = " + num(e.t)};
      sol.answer = "q(t) = " + quat(fromWxyzList(key.values), 6);
      break;
    }
    case Kind::IsRotation: {
      SolutionStep s{"Eq. (1)-(2): MᵀM = I and det M = +1", {}};
      addMatrix(s, "MᵀM", glm::transpose(e.matrix) * e.matrix);
      s.lines.push_back("‖MᵀM − I‖ = " + num(orthogonalityError(e.matrix), 4) + ",  det M = " + num(determinant(e.matrix), 4));
      s.lines.push_back(key.matrix_class == MatrixClass::Rotation ? "orthogonal with det +1: a rotation (in SO(3))"
                        : key.matrix_class == MatrixClass::Reflection ? "orthogonal but det −1: a reflection (in O(3), not in SO(3))"
                                                                      : "MᵀM ≠ I: not orthogonal, neither rotation nor reflection");
      sol.steps.push_back(s);
      sol.answer = matrixClassName(key.matrix_class);
      break;
    }
    case Kind::CompleteBasis: {
      const Vec3 r = glm::normalize(e.vector);
      const OrthonormalBasis b = completeToBasis(e.vector);
      const char* names[3] = {"x", "y", "z"};
      SolutionStep s{"Eq. (13)-(15)", {"r = " + direction(e.vector) + " = " + vec(r)}};
      s.lines.push_back(std::string("the smallest |component| is r_") + names[b.zeroed_component] +
                        ": zero it, swap the other two and negate the first of them (eq. 13)");
      std::array<double, 3> sorted{std::abs(r.x), std::abs(r.y), std::abs(r.z)};
      std::sort(sorted.begin(), sorted.end());
      if (sorted[0] == sorted[1])
        s.lines.push_back("(a tie: eq. (13) uses strict inequalities; any tied component works, rotlab takes the first)");
      Vec3 st(0.0);
      if (b.zeroed_component == 0) st = Vec3(0, -r.z, r.y);
      else if (b.zeroed_component == 1) st = Vec3(-r.z, 0, r.x);
      else st = Vec3(-r.y, r.x, 0);
      s.lines.push_back("s̃ = " + vec(st) + ",  s = s̃/‖s̃‖ = " + vec(b.s) + "   (14)");
      s.lines.push_back("t = r × s = " + vec(b.t) + "   (15)");
      sol.steps.push_back(s);
      sol.answer = "s = " + vec(b.s, 6) + ", t = " + vec(b.t, 6);
      break;
    }
  }
  if (sol.answer.empty()) sol.answer = key.text;
  return sol;
}

std::string formatSolution(const Solution& s) {
  std::string out = s.title + "\n" + s.question + "\n";
  for (const auto& step : s.steps) {
    out += "\n" + step.heading + "\n";
    for (const auto& line : step.lines) out += "    " + line + "\n";
  }
  out += "\nAnswer: " + s.answer + "\n";
  return out;
}

}  // namespace rotlab::exercise
