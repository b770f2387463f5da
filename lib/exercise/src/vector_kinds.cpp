// Kinds 7 and 12, vectors: rotating a vector with q x q* (eq. (35)-(37)) and completing an axis to an
// orthonormal basis (eq. (13)-(15); any right-handed completion is correct).
#include "kinds.hpp"

#include <rotlab/align.hpp>
#include <rotlab/angle.hpp>
#include <rotlab/axis_angle.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace rotlab::exercise::detail {

// ---------------------------------------------------------------------------------------------
// Kind 7: rotating a vector

void validateParameters(const Exercise& e, const RotateVector& p) {
  requireQuaternion(e, p.q, "q");
  if (std::abs(p.q.norm() - 1.0) > 1e-3)
    fail(e, "q = " + quat(p.q, 6) + " has norm " + num(p.q.norm(), 6) +
                "; q x q* rotates only for a unit quaternion (eq. (34)-(36))");
  if (!finite(p.vector)) fail(e, "the vector has a non-finite component");
}

void generateParameters(Dice& dice, RotateVector& p) {
  const auto [axis, angle_deg] = dice.axisAndAngleDeg(1, 15, 345, 15);
  p.q = Quaternion::fromAxisAngle(axis, degToRad(angle_deg));
  p.vector = dice.integerVector(3);
}

Key solveParameters(const Exercise&, const RotateVector& p) {
  Key key;
  const Vec3 v = p.q.normalized().rotateBySandwich(p.vector);  // eq. (37) literally
  key.shape = AnswerShape::Vector;
  key.values = {v.x, v.y, v.z};
  key.text = join(key.values, 6, ",");
  return key;
}

void stateParameters(Statement& s, const Exercise&, const RotateVector& p) {
  s.text = "Rotate the vector x = " + vec(p.vector) + " with the unit quaternion q = " + quat(p.q, 6) +
           " (scalar first), i.e. compute x' from q (0, x) q*.";
  s.answer_format = "three numbers: x', y', z'";
}

Verdict checkAnswer(const Exercise& e, const RotateVector& p, const Key& key, const ParsedAnswer& a) {
  requireKeyword(a, {"vector", "v"}, "a vector");
  requireCount(a, 3, "three numbers x', y', z'");
  const double tol = e.tolerance.component;
  const auto& x = a.numbers;
  const auto matches = [&](const Vec3& w) { return componentError(x, {w.x, w.y, w.z}) <= tol; };
  Verdict v;
  if (componentError(x, key.values) <= tol) return correctVerdict(e);
  const Vec3 given(x[0], x[1], x[2]), expected(key.values[0], key.values[1], key.values[2]);
  v.error = componentError(x, key.values);
  v.error_text = "largest component difference " + num(*v.error, 4);
  // hypot, not glm::length: an answer near 1e308 would overflow the squares to inf ("?").
  const double given_length = std::hypot(given.x, given.y, given.z);
  const double expected_length = std::hypot(expected.x, expected.y, expected.z);
  if (given_length > 0) {
    const Vec3 expected_unit = expected_length > 0 ? expected / expected_length : Vec3(0.0);
    const double c = std::clamp(glm::dot(given / given_length, expected_unit), -1.0, 1.0);
    v.error_text += ", direction off by " + degText(radToDeg(std::acos(c))) + ", length " + num(given_length) +
                    " instead of " + num(expected_length);
  }
  const Quaternion q = p.q.normalized();
  std::vector<Candidate> c;
  c.push_back({Mistake::TransposedMatrix, "you computed q* x q, the inverse rotation: x' = q x q* (eq. (36))",
               [&] { return matches(q.conjugate().rotate(p.vector)); }});
  c.push_back({Mistake::ScalarLast,
               "you read q as (x, y, z, w); it is written scalar first, q = (w, x, y, z) (eq. (16))",
               [&] { return matches(Quaternion{q.z, q.w, q.x, q.y}.normalized().rotate(p.vector)); }});
  c.push_back(signMagnitudes(x, key.values, tol, "check the signs in the Hamilton products (eq. (23)-(26))"));
  v.diagnosis = firstMatch(c);
  if (!v.diagnosis) v.hint = "compute q (0, x) first, then multiply by q* on the right (eq. (37)); the scalar part must come out 0";
  finish(v, e);
  return v;
}

void workSolution(Solution& sol, const Exercise&, const RotateVector& p, const Key&) {
  const Quaternion q = p.q.normalized();
  const Quaternion x = Quaternion::pure(p.vector);
  const Quaternion qx = q * x;
  const Quaternion r = qx * q.conjugate();
  SolutionStep s{"Eq. (37): x ↦ (0, x) ↦ q (0, x) q* = (0, x')",
                 {"(0, x) = " + quat(x), "q (0, x) = " + quat(qx), "q (0, x) q* = " + quat(r) + "   (scalar part 0, as it must be)",
                  "x' = " + vec(r.vector(), 6)}};
  sol.steps.push_back(s);
  sol.stages = {Rotation::fromQuaternion(q)};
  sol.stage_labels = {"q"};
  sol.answer = "x' = " + vec(r.vector(), 6);
}

// ---------------------------------------------------------------------------------------------
// Kind 12: completing a basis

void validateParameters(const Exercise& e, const CompleteBasis& p) { requireDirection(e, p.axis, "axis"); }

void generateParameters(Dice& dice, CompleteBasis& p) { p.axis = dice.integerVector(3); }

Key solveParameters(const Exercise&, const CompleteBasis& p) {
  Key key;
  const OrthonormalBasis b = completeToBasis(p.axis);
  key.shape = AnswerShape::Basis;
  key.values = {b.s.x, b.s.y, b.s.z, b.t.x, b.t.y, b.t.z};
  key.text = join(key.values, 6, ",");
  return key;
}

void stateParameters(Statement& s, const Exercise&, const CompleteBasis& p) {
  s.text = "Complete the direction r = " + direction(p.axis) +
           " to a right-handed orthonormal basis (r, s, t) as in eq. (13)-(15).";
  s.answer_format = "six numbers: s then t (s_x, s_y, s_z, t_x, t_y, t_z)";
}

Verdict checkAnswer(const Exercise& e, const CompleteBasis& p, const Key&, const ParsedAnswer& a) {
  requireKeyword(a, {}, "six numbers");
  requireCount(a, 6, "six numbers s_x, s_y, s_z, t_x, t_y, t_z");
  const double tol = e.tolerance.component;
  // hypot, not glm::length: an answer near 1e308 would overflow the squares to inf ("?").
  const auto length = [](const Vec3& x) { return std::hypot(x.x, x.y, x.z); };
  const Vec3 r = glm::normalize(p.axis);
  const Vec3 s(a.numbers[0], a.numbers[1], a.numbers[2]), t(a.numbers[3], a.numbers[4], a.numbers[5]);
  const auto close = [&](const Vec3& x, const Vec3& y) { return componentError({x.x, x.y, x.z}, {y.x, y.y, y.z}) <= tol; };
  const double s_length_error = std::abs(length(s) - 1.0), s_dot_r = std::abs(glm::dot(s, r));
  const bool s_ok = s_length_error <= tol && s_dot_r <= tol;
  Verdict v;
  if (s_ok && close(t, glm::cross(r, s))) {
    v.correct = true;
    const OrthonormalBasis b = completeToBasis(p.axis);
    if (!close(s, b.s)) v.notes.push_back("a valid basis, though not the s of eq. (13) (that is " + vec(b.s) + ")");
    finish(v, e);
    return v;
  }
  const Vec3 rs = glm::cross(r, s);
  v.error = std::max({s_length_error, s_dot_r, componentError({t.x, t.y, t.z}, {rs.x, rs.y, rs.z})});
  v.error_text = "|s| = " + num(length(s)) + ", s · r = " + num(glm::dot(s, r)) + ", |t − r × s| = " + num(length(t - rs));
  std::vector<Candidate> c;
  c.push_back({Mistake::SignOrHandedness, "t = s × r gives a left-handed basis; eq. (15) is t = r × s",
               [&] { return s_ok && close(t, glm::cross(s, r)); }});
  c.push_back({Mistake::AxisNotNormalized,
               "s is perpendicular to r but has length " + num(length(s)) + ": normalize s̃ (eq. (14))",
               [&] { return s_dot_r <= tol * std::max(1.0, length(s)) && s_length_error > tol && length(s) > tol; }});
  if (std::abs(length(p.axis) - 1.0) > 1e-9)
    c.push_back({Mistake::AxisNotNormalized,
                 "t = r × s with the unnormalized r (length " + num(length(p.axis)) + "): normalize r first",
                 [&] { return s_ok && close(t, glm::cross(p.axis, s)); }});
  v.diagnosis = firstMatch(c);
  if (!v.diagnosis)
    v.hint = "zero the smallest |component| of r, swap the other two with one sign change (eq. (13)), normalize (eq. (14)), t = r × s (eq. (15))";
  finish(v, e);
  return v;
}

void workSolution(Solution& sol, const Exercise&, const CompleteBasis& p, const Key&) {
  const Vec3 r = glm::normalize(p.axis);
  const OrthonormalBasis b = completeToBasis(p.axis);
  const char* names[3] = {"x", "y", "z"};
  SolutionStep s{"Eq. (13)-(15)", {"r = " + direction(p.axis) + " = " + vec(r)}};
  s.lines.push_back(std::string("the smallest |component| is r_") + names[b.zeroed_component] +
                    ": zero it, swap the other two and negate the first of them (eq. (13))");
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
}

}  // namespace rotlab::exercise::detail
