// Kinds 8 and 9, rotations in any form: composing two rotations (eq. (38)) and a rotation taking
// one direction onto another; and reading a rotation answer (also kind 13). The answer may be any text form of a rotation, or 4 (quaternion)
// or 9 (matrix) plain numbers; kind 9 accepts every rotation taking a onto b.
#include "kinds.hpp"

#include <rotlab/align.hpp>
#include <rotlab/angle.hpp>
#include <rotlab/matrix.hpp>
#include <rotlab/presets.hpp>

#include <algorithm>
#include <cmath>

namespace rotlab::exercise::detail {

// ---------------------------------------------------------------------------------------------
// Reading a rotation answer (kinds 8, 9 and 13)

// A student's quaternion or matrix may be rounded: it is taken within 0.01 of a unit
// quaternion or of SO(3), and what keeps it from being a rotation is said. Every other form is
// built by the library's parser from the words (degrees reduced exactly, as everywhere).
StudentRotation readRotation(const ParsedAnswer& a) {
  StudentRotation s;
  const auto& x = a.numbers;
  std::string kw = a.keyword;
  if (kw.empty() && (x.size() == 4 || x.size() == 9)) kw = x.size() == 4 ? "quat" : "matrix";
  if (kw == "quat") {
    requireCount(a, 4, "four numbers w, x, y, z after 'quat'");
    const Quaternion q = fromWxyzList(x);
    s.quaternion = q;
    if (std::abs(q.norm() - 1.0) <= 0.01) s.rotation = Rotation::fromQuaternion(q);
    else s.problem = "your quaternion has norm " + num(q.norm(), 4) + ", a rotation needs a unit quaternion";
  } else if (kw == "matrix") {
    requireCount(a, 9, "nine entries after 'matrix'");
    s.matrix_rows = x;
    const Mat3 m = matrixFromRows({x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8]});
    if (isRotation(m, 0.01)) s.rotation = Rotation::fromMatrixOrthonormalized(m);
    else s.problem = "your matrix is not a rotation (" + notRotationFacts(m) + ")";
  } else {
    try {
      s.rotation = rotationFromWords(a, ParseOptions{.orthonormalize = false, .answer_spellings = true}).rotation;
    } catch (const AnswerError&) {
      throw;
    } catch (const InputError& e) {
      throw AnswerError(e.what());
    }
  }
  return s;
}

RotationAnswer readRotationAnswer(const Exercise& e, const Key& key, const ParsedAnswer& a,
                                  const std::function<bool(const Rotation&)>& acceptable) {
  RotationAnswer r{readRotation(a), false};
  const Rotation& target = *key.rotation;
  const StudentRotation& s = r.student;
  r.correct = s.rotation && acceptable(*s.rotation);
  // A quaternion or matrix rounded to a few decimals may be a little more than tol_deg off as a
  // rotation while every component is within the component tolerance: also correct.
  // (For kind 9 this compares with the minimal rotation, the one students usually give.)
  const double tol = e.tolerance.component;
  if (!r.correct && s.quaternion) r.correct = quaternionErrorUpToSign(wxyz(*s.quaternion), wxyz(target.quaternion())) <= tol;
  if (!r.correct && s.matrix_rows) r.correct = componentError(*s.matrix_rows, rowsOf(target.matrix())) <= tol;
  return r;
}

/// "you wrote (x, y, z, w)": the quaternion read scalar last is acceptable.
void addScalarLast(std::vector<Candidate>& c, const StudentRotation& s, const std::function<bool(const Rotation&)>& acceptable) {
  if (!s.quaternion) return;
  const std::vector<double> read_back = scalarLastReadBack(wxyz(*s.quaternion));
  c.push_back({Mistake::ScalarLast, "you wrote (x, y, z, w): the scalar part w comes first (eq. (16))", [&acceptable, read_back] {
               const Quaternion q = fromWxyzList(read_back);
               if (std::abs(q.norm() - 1.0) > 0.01) return false;
               return acceptable(Rotation::fromQuaternion(q));
             }});
}

std::string axisAngleText(const Vec3& axis, double angle_deg) {
  return "axis-angle " + num(axis.x, 0) + "," + num(axis.y, 0) + "," + num(axis.z, 0) + " " + num(angle_deg, 0);
}

std::string rotationTextForPeople(const WrittenRotation& w) {
  const ParsedRotation& p = w.parsed;
  if (p.form == RotationForm::AxisAngle && p.values.size() == 4) {
    const Vec3 axis(p.values[0], p.values[1], p.values[2]);
    return angle(p.radians ? p.values[3] : degToRad(p.values[3]), p.radians) + " about " + direction(axis);
  }
  return "“" + w.text + "”";
}

// ---------------------------------------------------------------------------------------------
// Kind 8: composing two rotations

void validateParameters(const Exercise&, const Compose&) {}  // both rotations are parsed when written

void generateParameters(Dice& dice, Compose& p) {
  const auto one = [&] {
    if (dice.integer(0, 1)) {
      const double angle_deg = dice.multiple(30, 180, 30);  // the angle first, as in axisAndAngleDeg
      return axisAngleText(axisVector(static_cast<Axis>(dice.integer(0, 2))), angle_deg);
    }
    const auto [axis, angle_deg] = dice.axisAndAngleDeg(1, 30, 180, 30);
    return axisAngleText(axis, angle_deg);
  };
  do {
    p.first = WrittenRotation::parse(one());
    p.then = WrittenRotation::parse(one());
    // Pick rotations that do not commute, so the order matters (eq. (38)).
  } while (p.first.rotation().then(p.then.rotation()).isApprox(p.then.rotation().then(p.first.rotation()), 1e-6));
}

Key solveParameters(const Exercise&, const Compose& p) {
  Key key;
  // First A, then B = B A (eq. (38)).
  setQuaternion(key, (p.then.rotation() * p.first.rotation()).quaternion(), AnswerShape::Rotation);
  return key;
}

void stateParameters(Statement& s, const Exercise&, const Compose& p) {
  s.text = "First rotate by A = " + rotationTextForPeople(p.first) + ", then by B = " + rotationTextForPeople(p.then) +
           ". Give the combined rotation.";
  s.answer_format = "a rotation: a quaternion w, x, y, z, a matrix (nine entries), or a text form such as "
                    "“axis-angle 1,0,0 90”";
}

Verdict checkAnswer(const Exercise& e, const Compose& p, const Key& key, const ParsedAnswer& a) {
  const double tol_deg = e.tolerance.angle_deg;
  const Rotation target = *key.rotation;
  const std::function<bool(const Rotation&)> acceptable = [&](const Rotation& r) {
    return rotationDistanceDeg(r, target) <= tol_deg;
  };
  const RotationAnswer answer = readRotationAnswer(e, key, a, acceptable);
  if (answer.correct) return correctVerdict(e);
  const StudentRotation& s = answer.student;
  Verdict v;
  if (s.rotation) {
    v.error = rotationDistanceDeg(*s.rotation, target);
    v.error_text = "off by " + degText(*v.error) + " (the angle of the rotation between your answer and the key)";
  } else {
    v.error_text = s.problem;
  }
  const auto rotationIs = [&](const Rotation& r) { return s.rotation && rotationDistanceDeg(*s.rotation, r) <= tol_deg; };
  std::vector<Candidate> c;
  addScalarLast(c, s, acceptable);
  const Rotation& A = p.first.rotation();
  const Rotation& B = p.then.rotation();
  c.push_back({Mistake::CompositionOrder, "you computed A B (first B, then A); first A, then B is B A (eq. (38))",
               [&] { return rotationIs(A * B); }});
  c.push_back({Mistake::TransposedMatrix, "your rotation is the inverse (B A)⁻¹ = Aᵀ Bᵀ of the answer",
               [&] { return rotationIs(target.inverse()); }});
  v.diagnosis = firstMatch(c);
  if (!v.diagnosis) v.hint = "first A, then B is B A for matrices and q_B q_A for quaternions (eq. (38))";
  finish(v, e);
  return v;
}

void workSolution(Solution& sol, const Exercise&, const Compose& p, const Key&) {
  const Rotation& A = p.first.rotation();
const Rotation& B = p.then.rotation();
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
}

// ---------------------------------------------------------------------------------------------
// Kind 9: one direction onto another

void validateParameters(const Exercise& e, const VectorOntoVector& p) {
  requireDirection(e, p.from, "from");
  requireDirection(e, p.to, "to");
}

void generateParameters(Dice& dice, VectorOntoVector& p) {
  do {
    p.from = dice.integerVector(2);
    p.to = dice.integerVector(2);
  } while (glm::length(glm::cross(glm::normalize(p.from), glm::normalize(p.to))) < 0.1);
}

Key solveParameters(const Exercise&, const VectorOntoVector& p) {
  Key key;
  setQuaternion(key, Rotation::fromQuaternion(rotationBetween(p.from, p.to)).quaternion(), AnswerShape::Rotation);
  return key;
}

void stateParameters(Statement& s, const Exercise&, const VectorOntoVector& p) {
  s.text = "Give a rotation that turns the direction a = " + direction(p.from) + " onto the direction b = " +
           direction(p.to) + ".";
  s.answer_format = "a rotation: a quaternion w, x, y, z, a matrix (nine entries), or a text form";
}

Verdict checkAnswer(const Exercise& e, const VectorOntoVector& p, const Key& key, const ParsedAnswer& a) {
  const double tol_deg = e.tolerance.angle_deg, tol = e.tolerance.component;
  const Rotation target = *key.rotation;
  const Vec3 from = glm::normalize(p.from), to = glm::normalize(p.to);
  const auto directionErrorDeg = [&](const Rotation& r) {
    return radToDeg(std::acos(std::clamp(glm::dot(r.apply(from), to), -1.0, 1.0)));
  };
  // Every rotation taking a onto b is correct, not only the minimal one.
  const std::function<bool(const Rotation&)> acceptable = [&](const Rotation& r) { return directionErrorDeg(r) <= tol_deg; };
  const RotationAnswer answer = readRotationAnswer(e, key, a, acceptable);
  const StudentRotation& s = answer.student;
  Verdict v;
  if (answer.correct) {
    v = correctVerdict(e);
    if (s.rotation && rotationDistanceDeg(*s.rotation, target) > tol_deg)
      v.notes.push_back("not the minimal rotation (" + degText(radToDeg(target.angleRad())) + " about a × b), but it does take a onto b");
    return v;
  }
  if (s.rotation) {
    v.error = directionErrorDeg(*s.rotation);
    v.error_text = "your rotation turns a to a direction " + degText(*v.error) + " away from b";
  } else {
    v.error_text = s.problem;
  }
  const auto rotationIs = [&](const Rotation& r) { return s.rotation && rotationDistanceDeg(*s.rotation, r) <= tol_deg; };
  std::vector<Candidate> c;
  addScalarLast(c, s, acceptable);
  const Vec3 a_cross_b = glm::cross(from, to);
  const double theta = std::acos(std::clamp(glm::dot(from, to), -1.0, 1.0));
  c.push_back({Mistake::SignOrHandedness, "your rotation turns b onto a: use the axis a × b (not b × a) with the angle +θ",
               [&] { return s.rotation && radToDeg(std::acos(std::clamp(glm::dot(s.rotation->apply(to), from), -1.0, 1.0))) <= tol_deg; }});
  // For (anti)parallel a and b, a × b = 0 has no direction (normalizing it gives NaN, which
  // the library refuses as an axis): there is no "2θ about n" to compare with.
  const double cross_length = glm::length(a_cross_b);
  if (cross_length > 1e-12) {
    const Vec3 n = a_cross_b / cross_length;
    c.push_back({Mistake::HalfAngleForgotten,
                 "your quaternion (cos θ, sin θ n) rotates by 2θ; use the half angle, (cos θ/2, sin θ/2 n) with cos θ = a · b",
                 [&, n, theta] { return rotationIs(Rotation::fromAxisAngle(n, 2 * theta)); }});
  }
  if (s.quaternion) {
    const Vec3 raw = glm::cross(p.from, p.to), unit_vectors = glm::cross(from, to);
    c.push_back({Mistake::AxisNotNormalized,
                 "your quaternion is (cos θ/2, sin θ/2 (a × b)) with |a × b| ≠ 1: normalize the axis a × b (eq. (34))",
                 [&, raw, unit_vectors, theta] {
                   const auto x = wxyz(*s.quaternion);
                   for (const Vec3& axis : {raw, unit_vectors})
                     if (quaternionErrorUpToSign(x, wxyz(Quaternion::fromScalarVector(std::cos(theta / 2), std::sin(theta / 2) * axis))) <= tol)
                       return true;
                   return false;
                 }});
  }
  v.diagnosis = firstMatch(c);
  if (!v.diagnosis) v.hint = "axis n = a × b / |a × b|, angle θ with cos θ = a · b (unit a, b), q = (cos θ/2, sin θ/2 n)";
  finish(v, e);
  return v;
}

void workSolution(Solution& sol, const Exercise&, const VectorOntoVector& p, const Key& key) {
  const Vec3 a = glm::normalize(p.from), b = glm::normalize(p.to);
  const Vec3 c = glm::cross(a, b);
  const double theta = std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0));
  SolutionStep s{"The rotation about a × b by the angle between a and b",
                 {"a = " + vec(a) + ",  b = " + vec(b) + "   (normalized)", "cos θ = a · b = " + num(glm::dot(a, b)) + ",  θ = " + angle(theta, false),
                  "a × b = " + vec(c) + ",  n = (a × b)/|a × b| = " + (glm::length(c) > 1e-12 ? vec(glm::normalize(c)) : std::string("undefined (parallel)")),
                  "q = (cos θ/2, sin θ/2 n) = " + quat(key.rotation->quaternion()) + "   (eq. (34))",
                  "check: q (0, a) q* = (0, " + vec(key.rotation->apply(a)) + ") = (0, b)",
                  "every rotation R with R a = b is correct; this one is the smallest"}};
  sol.steps.push_back(s);
  sol.stages = {*key.rotation};
  sol.stage_labels = {"a onto b"};
  sol.answer = "q = " + quat(key.rotation->quaternion(), 6);
}

}  // namespace rotlab::exercise::detail
