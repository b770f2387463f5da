// Kinds 5, 6 and 10, quaternions: axis-angle to a unit quaternion (eq. (34)), quaternion algebra
// (eq. (23)-(31), exact: -q is another quaternion there) and slerp (eq. (40)). Quaternions of rotations
// are compared component by component as q or -q.
#include "kinds.hpp"

#include <rotlab/angle.hpp>
#include <rotlab/interpolation.hpp>

#include <cmath>

namespace rotlab::exercise::detail {

namespace {

Quaternion fromList(const std::vector<double>& v) { return fromWxyzList(v); }

void describeQuaternionError(Verdict& v, const std::vector<double>& answer, const std::vector<double>& key) {
  const Quaternion q = fromList(answer);
  if (std::abs(q.norm() - 1.0) <= 0.01) {
    v.error = radToDeg(angularDistance(q.normalized(), fromList(key).normalized()));
    v.error_text = "off by " + degText(*v.error) + " (the angle of the rotation between your quaternion and the key)";
  } else {
    v.error = quaternionErrorUpToSign(answer, key);
    v.error_text = "largest component difference " + num(*v.error, 4) + "; your quaternion has norm " + num(q.norm(), 4) +
                   ", a rotation needs a unit quaternion";
  }
}

/// The common part of kinds 5 and 10: four numbers, correct as q or -q within the component
/// tolerance. Returns the verdict when correct; else fills in how far off the answer is and the
/// candidates every quaternion answer shares (scalar last).
std::optional<Verdict> unitQuaternionCorrect(const Exercise& e, const Key& key, const ParsedAnswer& a, Verdict& v,
                                             std::vector<Candidate>& c) {
  requireKeyword(a, {"quat"}, "a quaternion");
  requireCount(a, 4, "four numbers w, x, y, z");
  const double tol = e.tolerance.component;
  const auto& x = a.numbers;
  if (quaternionErrorUpToSign(x, key.values) <= tol) {
    Verdict ok = correctVerdict(e);
    if (componentError(x, key.values) > tol)
      ok.notes.push_back("you gave −q of the key " + quat(fromList(key.values), 4) + "; q and −q are the same rotation");
    return ok;
  }
  describeQuaternionError(v, x, key.values);
  c.push_back({Mistake::ScalarLast, "you wrote (x, y, z, w): the scalar part w comes first, q = (w, x, y, z)",
               [&x, &key, tol] { return quaternionErrorUpToSign(scalarLastReadBack(x), key.values) <= tol; }});
  return std::nullopt;
}

/// Whether the answer's four numbers are q or −q within the component tolerance (a candidate's test).
auto answerIs(const Exercise& e, const ParsedAnswer& a) {
  return [&x = a.numbers, tol = e.tolerance.component](const Quaternion& q) {
    return quaternionErrorUpToSign(x, wxyz(q)) <= tol;
  };
}

Verdict diagnose(const Exercise& e, const Key& key, const ParsedAnswer& a, Verdict& v, std::vector<Candidate>& c,
                 const std::string& hint) {
  c.push_back(signMagnitudes(a.numbers, key.values, e.tolerance.component, "check the signs of the vector part"));
  v.diagnosis = firstMatch(c);
  if (!v.diagnosis) v.hint = hint;
  finish(v, e);
  return v;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Kind 5: axis-angle to a unit quaternion

void validateParameters(const Exercise& e, const AxisAngleToQuaternion& p) {
  requireDirection(e, p.axis, "axis");
  if (!std::isfinite(p.angle_rad)) fail(e, "the angle is not a finite number");
}

void generateParameters(Dice& dice, AxisAngleToQuaternion& p) {
  p.axis = dice.integerVector(2);
  p.angle_rad = degToRad(dice.integer(10, 350));
}

Key solveParameters(const Exercise&, const AxisAngleToQuaternion& p) {
  // Eq. (34) as written is (cos(φ/2), sin(φ/2) r); for φ > 180° that has w < 0, and the key is
  // its negative, the same rotation with w >= 0 (both are accepted).
  Key key;
  setQuaternion(key, Quaternion::fromAxisAngle(p.axis, p.angle_rad), AnswerShape::Quaternion);
  return key;
}

void stateParameters(Statement& s, const Exercise& e, const AxisAngleToQuaternion& p) {
  s.text = "Find the unit quaternion q of the rotation by φ = " + angle(p.angle_rad, e.radians) + " about the axis n = " +
           direction(p.axis) + ".";
  s.answer_format = "four numbers, scalar first: w, x, y, z";
}

Verdict checkAnswer(const Exercise& e, const AxisAngleToQuaternion& p, const Key& key, const ParsedAnswer& a) {
  Verdict v;
  std::vector<Candidate> c;
  if (auto correct = unitQuaternionCorrect(e, key, a, v, c)) return *correct;
  const auto matches = answerIs(e, a);
  const Quaternion k = fromList(key.values);
  const Vec3 n = glm::normalize(p.axis);
  const double phi = p.angle_rad;
  c.push_back({Mistake::HalfAngleForgotten,
               "you used (cos φ, sin φ n); the quaternion of a rotation by φ is (cos φ/2, sin φ/2 n)",
               [&, n, phi] { return matches(Quaternion::fromScalarVector(std::cos(phi), std::sin(phi) * n)); }});
  if (std::abs(glm::length(p.axis) - 1.0) > 1e-9)
    c.push_back({Mistake::AxisNotNormalized,
                 "you used the axis " + vec(p.axis) + " as given; normalize it first (length " + num(glm::length(p.axis)) + ")",
                 [&, phi] { return matches(Quaternion::fromScalarVector(std::cos(phi / 2), std::sin(phi / 2) * p.axis)); }});
  c.push_back({Mistake::SignOrHandedness, "this is q*, the rotation by −φ: the vector part is +sin(φ/2) n",
               [&] { return matches(k.conjugate()); }});
  const double mixed = e.radians ? degToRad(phi) : radToDeg(phi);
  c.push_back({Mistake::UnitMixup,
               e.radians ? "φ is in radians but your calculator was in degree mode"
                         : "φ is in degrees but your calculator was in radian mode",
               [&, n, mixed] { return matches(Quaternion::fromAxisAngle(n, mixed)); }});
  return diagnose(e, key, a, v, c, "normalize the axis, then q = (cos φ/2, sin φ/2 n) (eq. (34))");
}

void workSolution(Solution& sol, const Exercise& e, const AxisAngleToQuaternion& p, const Key& key) {
  const bool rad = e.radians;
  const Vec3 n = glm::normalize(p.axis);
  SolutionStep s{"Eq. (34): q = (cos φ/2, sin φ/2 n)",
                 {"n = " + direction(p.axis) + " = " + vec(n, 6),
                  "φ/2 = " + angle(p.angle_rad / 2, rad) + ",  cos φ/2 = " + num(std::cos(p.angle_rad / 2), 6) + ",  sin φ/2 = " + num(std::sin(p.angle_rad / 2), 6),
                  "q = " + quat(Quaternion::fromAxisAngle(p.axis, p.angle_rad), 6)}};
  if (std::cos(p.angle_rad / 2) < 0)
    s.lines.push_back("−q = " + quat(fromWxyzList(key.values), 6) + " is the same rotation, with w ≥ 0 by convention");
  sol.steps.push_back(s);
  sol.stages = {*key.rotation};
  sol.stage_labels = {angle(p.angle_rad, rad, 2) + " about " + vec(n, 3)};
  sol.answer = "q = " + quat(fromWxyzList(key.values), 6);
}

// ---------------------------------------------------------------------------------------------
// Kind 6: quaternion algebra

void validateParameters(const Exercise& e, const QuaternionAlgebra& p) {
  if (!p.q.isFinite() || !p.p.isFinite()) fail(e, "q or p has a non-finite component");
  // The solution shows n(q)^2 and the product: components near 1e308 leave the double range.
  if (!std::isfinite(p.q.squaredNorm()) || !std::isfinite(p.p.squaredNorm()) ||
      (p.operation == QuaternionOperation::Product && !(p.q * p.p).isFinite()))
    fail(e, "q or p is too large: n(q)^2 or the product q p exceeds the double range; expected components below 1e150");
  if (p.operation == QuaternionOperation::Inverse && p.q.squaredNorm() == 0.0)
    fail(e, p.q == Quaternion::fromWxyz(0.0, 0.0, 0.0, 0.0)
                ? "the zero quaternion has no inverse (eq. (31) divides by n(q)^2)"
                : "q is too small: n(q)^2 underflows to 0, so eq. (31) cannot divide by it; expected components above 1e-150");
}

void generateParameters(Dice& dice, QuaternionAlgebra& p) {
  p.operation = static_cast<QuaternionOperation>(dice.integer(0, 3));
  const auto small = [&] {
    for (;;) {
      const Quaternion q{double(dice.integer(-3, 3)), double(dice.integer(-3, 3)), double(dice.integer(-3, 3)),
                         double(dice.integer(-3, 3))};
      if (q.squaredNorm() > 0 && !q.isReal()) return q;
    }
  };
  p.q = small();
  p.p = small();
}

Key solveParameters(const Exercise&, const QuaternionAlgebra& p) {
  Key key;
  key.shape = AnswerShape::Quaternion;
  Quaternion result;
  switch (p.operation) {
    case QuaternionOperation::Product: result = p.q * p.p; break;
    case QuaternionOperation::Conjugate: result = p.q.conjugate(); break;
    case QuaternionOperation::Inverse: result = p.q.inverse(); break;
    case QuaternionOperation::Norm:
      key.shape = AnswerShape::Scalar;
      key.values = {p.q.norm()};
      key.text = num(p.q.norm(), 6);
      return key;
  }
  key.values = wxyz(result);  // algebra, not a rotation: no key.rotation
  key.text = "quat " + join(key.values, 6, ",");
  return key;
}

void stateParameters(Statement& s, const Exercise&, const QuaternionAlgebra& algebra) {
  const std::string q = "q = " + quatAlgebraic(algebra.q), p = "p = " + quatAlgebraic(algebra.p);
  switch (algebra.operation) {
    case QuaternionOperation::Product:
      s.text = "Compute the Hamilton product q p for " + q + " and " + p + ".";
      s.answer_format = "four numbers, scalar first: w, x, y, z";
      break;
    case QuaternionOperation::Conjugate:
      s.text = "Compute the conjugate q* of " + q + ".";
      s.answer_format = "four numbers, scalar first: w, x, y, z";
      break;
    case QuaternionOperation::Norm:
      s.text = "Compute the norm n(q) of " + q + ".";
      s.answer_format = "one number";
      break;
    case QuaternionOperation::Inverse:
      s.text = "Compute the inverse q⁻¹ of " + q + ".";
      s.answer_format = "four numbers, scalar first: w, x, y, z";
      break;
  }
}

Verdict checkAnswer(const Exercise& e, const QuaternionAlgebra& p, const Key& key, const ParsedAnswer& a) {
  const double tol = e.tolerance.component;
  Verdict v;
  if (p.operation == QuaternionOperation::Norm) {
    requireKeyword(a, {}, "one number");
    requireCount(a, 1, "one number n(q)");
    const double n = key.values[0];
    const double err = componentError(a.numbers, key.values);
    if (err <= tol) return correctVerdict(e);
    v.error = std::abs(a.numbers[0] - n);
    v.error_text = "off by " + num(*v.error, 4);
    if (componentError(a.numbers, {n * n}) <= tol)
      v.diagnosis = Diagnosis{Mistake::SquareRootForgotten,
                              "you gave n(q)² = q_s² + q_x² + q_y² + q_z² = " + num(n * n) + "; the norm is its square root",
                              info(Mistake::SquareRootForgotten).equation};
    else
      v.hint = "n(q) = √(q_s² + q_x² + q_y² + q_z²) (eq. (30))";
    finish(v, e);
    return v;
  }
  requireKeyword(a, {"quat"}, "a quaternion");
  requireCount(a, 4, "four numbers w, x, y, z");
  const auto& x = a.numbers;
  const auto matches = [&](const Quaternion& q) { return componentError(x, wxyz(q)) <= tol; };
  if (componentError(x, key.values) <= tol) return correctVerdict(e);
  v.error = componentError(x, key.values);
  v.error_text = "largest component difference " + num(*v.error, 4) + " (relative to max(1, |key component|))";
  std::vector<Candidate> c;
  c.push_back({Mistake::ScalarLast, "you wrote (x, y, z, w): the scalar part comes first (eq. (16))",
               [&] { return componentError(scalarLastReadBack(x), key.values) <= tol; }});
  switch (p.operation) {
    case QuaternionOperation::Product:
      c.push_back({Mistake::CompositionOrder,
                   "you computed p q; the Hamilton product is not commutative: q p has + q_v × p_v, p q has − q_v × p_v",
                   [&] { return matches(p.p * p.q); }});
      break;
    case QuaternionOperation::Conjugate:
      c.push_back({Mistake::SignOrHandedness, "the conjugate negates only the vector part: q* = (q_s, −q_v) (eq. (29))",
                   [&] { return matches(-p.q) || matches(Quaternion{-p.q.w, p.q.x, p.q.y, p.q.z}); }});
      break;
    case QuaternionOperation::Inverse:
      c.push_back({Mistake::NormDivisionForgotten,
                   "you gave q* (or q*/n(q)); the inverse divides the conjugate by n(q)² = " + num(p.q.squaredNorm()),
                   [&] { return matches(p.q.conjugate()) || matches(p.q.conjugate() * (1.0 / p.q.norm())); }});
      c.push_back({Mistake::SignOrHandedness, "you divided q by n(q)² but did not conjugate it: q⁻¹ = (q_s, −q_v)/n(q)²",
                   [&] { return matches(p.q * (1.0 / p.q.squaredNorm())); }});
      break;
    case QuaternionOperation::Norm: break;
  }
  c.push_back(signMagnitudes(x, key.values, tol, "recheck the signs term by term"));
  v.diagnosis = firstMatch(c);
  if (!v.diagnosis)
    v.hint = p.operation == QuaternionOperation::Product
                 ? "q p = (q_s p_s − q_v · p_v, q_v × p_v + p_s q_v + q_s p_v) (eq. (27))"
                 : p.operation == QuaternionOperation::Conjugate ? "q* = (q_s, −q_v) (eq. (29))" : "q⁻¹ = q* / n(q)² (eq. (31))";
  finish(v, e);
  return v;
}

void workSolution(Solution& sol, const Exercise&, const QuaternionAlgebra& algebra, const Key& key) {
  SolutionStep s{"", {}};
  const Quaternion& q = algebra.q;
  const Quaternion& p = algebra.p;
  switch (algebra.operation) {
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
}

// ---------------------------------------------------------------------------------------------
// Kind 10: slerp

void validateParameters(const Exercise& e, const Slerp& p) {
  requireQuaternion(e, p.from, "from");
  requireQuaternion(e, p.to, "to");
  if (!std::isfinite(p.t) || p.t < 0.0 || p.t > 1.0) fail(e, "t must be in [0, 1]");
  if (!p.shortest && dot(p.from.normalized(), p.to.normalized()) < -1.0 + 1e-12)
    fail(e, "from and to are q and −q: without the shorter-arc choice there is no unique great circle between them");
}

void generateParameters(Dice& dice, Slerp& p) {
  do {  // two clearly different orientations
    const auto [axis_q, angle_q_deg] = dice.axisAndAngleDeg(1, 10, 170, 10);
    p.from = Quaternion::fromAxisAngle(axis_q, degToRad(angle_q_deg));
    const auto [axis_p, angle_p_deg] = dice.axisAndAngleDeg(1, 10, 170, 10);
    p.to = Quaternion::fromAxisAngle(axis_p, degToRad(angle_p_deg));
  } while (angularDistance(p.from, p.to) < degToRad(20.0));
  if (dice.integer(0, 2) == 0) p.to = -p.to;  // sometimes the longer arc is the obvious one
  const double ts[] = {0.25, 0.5, 0.75};
  p.t = ts[dice.integer(0, 2)];
}

Key solveParameters(const Exercise&, const Slerp& p) {
  Key key;
  setQuaternion(key, slerp(p.from.normalized(), p.to.normalized(), p.t, p.shortest ? ShortestPath::Yes : ShortestPath::No),
                AnswerShape::Quaternion);
  return key;
}

void stateParameters(Statement& s, const Exercise&, const Slerp& p) {
  s.text = "Interpolate with slerp from q₀ = " + quat(p.from, 6) + " (t = 0) to q₁ = " + quat(p.to, 6) + " (t = 1)" +
           (p.shortest ? " along the shorter arc (negate q₁ first if q₀ · q₁ < 0)"
                       : " along the arc from q₀ to q₁ as given (no sign flip)") +
           ". Give the unit quaternion at t = " + num(p.t, 6) + ".";
  s.answer_format = "four numbers, scalar first: w, x, y, z";
}

Verdict checkAnswer(const Exercise& e, const Slerp& p, const Key& key, const ParsedAnswer& a) {
  Verdict v;
  std::vector<Candidate> c;
  if (auto correct = unitQuaternionCorrect(e, key, a, v, c)) return *correct;
  const auto matches = answerIs(e, a);
  const Quaternion q0 = p.from.normalized(), q1 = p.to.normalized();
  const ShortestPath asked = p.shortest ? ShortestPath::Yes : ShortestPath::No;
  c.push_back({Mistake::InterpolationDirection,
               "you interpolated from q₁ at t = 0 (the lecture's s(q1, q2, t) of eq. (40) starts at q2): this is the value at 1 − t",
               [&, q0, q1, asked] { return matches(slerp(q0, q1, 1.0 - p.t, asked)); }});
  c.push_back({Mistake::LongArc,
               p.shortest ? "q₀ · q₁ < 0: negate q₁ first, otherwise slerp takes the longer arc"
                          : "the exercise asks for the arc from q₀ to q₁ exactly as given, without negating q₁",
               [&, q0, q1] { return dot(q0, q1) < 0 && matches(slerp(q0, q1, p.t, p.shortest ? ShortestPath::No : ShortestPath::Yes)); }});
  c.push_back({Mistake::NlerpInsteadOfSlerp,
               "you interpolated linearly and normalized (nlerp): slerp moves at constant angular speed, (sin((1−t)Ω) q₀ + sin(tΩ) q₁)/sin Ω",
               [&, q0, q1, asked] { return matches(nlerp(q0, q1, p.t, asked)); }});
  return diagnose(e, key, a, v, c,
                  "slerp(q₀, q₁, t) = (sin((1−t)Ω) q₀ + sin(tΩ) q₁)/sin Ω with cos Ω = q₀ · q₁ (eq. (40) with q1 and q2 swapped)");
}

void workSolution(Solution& sol, const Exercise&, const Slerp& p, const Key& key) {
  const Quaternion q0 = p.from.normalized();
  Quaternion q1 = p.to.normalized();
  SolutionStep s{"slerp(q₀, q₁, t) = (sin((1−t)Ω) q₀ + sin(tΩ) q₁) / sin Ω, cos Ω = q₀ · q₁  (eq. (40) with q1, q2 renamed)", {}};
  s.lines.push_back("q₀ · q₁ = " + num(dot(q0, q1), 6));
  if (p.shortest && dot(q0, q1) < 0) {
    q1 = -q1;
    s.lines.push_back("negative: use −q₁ = " + quat(q1) + " (the same rotation, the shorter arc)");
  }
  const double omega = std::acos(std::clamp(dot(q0, q1), -1.0, 1.0));
  s.lines.push_back("Ω = " + angle(omega, false) + ",  weights sin((1−t)Ω)/sin Ω = " + (std::sin(omega) > 1e-12 ? num(std::sin((1 - p.t) * omega) / std::sin(omega), 6) : std::string("1 − t")) +
                    ",  sin(tΩ)/sin Ω = " + (std::sin(omega) > 1e-12 ? num(std::sin(p.t * omega) / std::sin(omega), 6) : std::string("t")));
  const Quaternion value = slerp(q0, p.to.normalized(), p.t, p.shortest ? ShortestPath::Yes : ShortestPath::No);
  s.lines.push_back("result: " + quat(value, 6));
  if (value.w < 0)
    s.lines.push_back("−q(t) = " + quat(fromWxyzList(key.values), 6) + " is the same rotation, with w ≥ 0 by convention");
  sol.steps.push_back(s);
  sol.stages = {Rotation::fromQuaternion(q0), *key.rotation};
  sol.stage_labels = {"t = 0", "t = " + num(p.t)};
  sol.answer = "q(t) = " + quat(fromWxyzList(key.values), 6);
}

}  // namespace rotlab::exercise::detail
