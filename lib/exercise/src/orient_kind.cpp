// Kind 13, orient to answer: turn the aircraft (nose +x, fin +z) to an orientation, given as a
// rotation (axis-angle, Euler angles, any text form) or as "the nose along d with the fin up".
// The answer is the orientation reached (the explorer: dragged; the CLI and files: any rotation
// text), scored by the angle of the rotation between it and the key (a geodesic on SO(3),
// 2 atan2(|v|, |w|) of the difference quaternion, stable near 0 and 180 degrees).
#include "kinds.hpp"

#include <rotlab/angle.hpp>
#include <rotlab/matrix.hpp>

#include <algorithm>
#include <cmath>

namespace rotlab::exercise::detail {

namespace {

/// Heading ψ (about the fixed z axis) and elevation θ of the nose direction (radians).
struct NoseAngles {
  double heading_rad = 0.0;
  double elevation_rad = 0.0;
};
NoseAngles noseAngles(const Vec3& nose) {
  const Vec3 d = glm::normalize(nose);
  return {std::atan2(d.y, d.x), std::atan2(d.z, std::hypot(d.x, d.y))};
}

/// R_z(ψ), then the nose raised by θ about the aircraft's own y axis: R = R_z(ψ) R_y(−θ)
/// (R_y(+θ) turns +x towards −z, eq. (4)).
Rotation noseRotation(const NoseAngles& a) {
  return Rotation::fromBasic(Axis::Z, a.heading_rad) * Rotation::fromBasic(Axis::Y, -a.elevation_rad);
}
/// The same two turns in the other order: the heading about z, then the nose raised about the
/// fixed y instead of the aircraft's own (or raised first, then turned about its tilted z).
Rotation noseRotationSwapped(const NoseAngles& a) {
  return Rotation::fromBasic(Axis::Y, -a.elevation_rad) * Rotation::fromBasic(Axis::Z, a.heading_rad);
}

Rotation keyRotation(const OrientToAnswer& p) {
  return p.nose ? noseRotation(noseAngles(*p.nose)) : p.target.rotation();
}

/// The Euler angles of the target as written (radians), when it is an Euler text.
std::optional<EulerAnglesRad> writtenEulerAngles(const WrittenRotation& w) {
  const ParsedRotation& p = w.parsed;
  if (p.form != RotationForm::Euler || !p.sequence || p.values.size() != 3) return std::nullopt;
  EulerAnglesRad a{};
  for (std::size_t i = 0; i < 3; ++i) a[i] = p.radians ? p.values[i] : angleRadFromText(p.values[i], AngleUnit::Degrees);
  return a;
}

std::string eulerText(double yaw_deg, double pitch_deg, double roll_deg) {
  return "euler ZYX " + num(yaw_deg, 0) + "," + num(pitch_deg, 0) + "," + num(roll_deg, 0);
}

}  // namespace

std::optional<Rotation> orientSwappedOrder(const OrientToAnswer& p) {
  if (p.nose) return noseRotationSwapped(noseAngles(*p.nose));
  if (const auto a = writtenEulerAngles(p.target)) return Rotation::fromEuler(otherKind(*p.target.parsed.sequence), *a);
  return std::nullopt;
}

void validateParameters(const Exercise& e, const OrientToAnswer& p) {
  if (!p.nose) return;  // the target was parsed when written
  requireDirection(e, *p.nose, "nose");
  const Vec3 d = glm::normalize(*p.nose);
  if (std::hypot(d.x, d.y) < 1e-9) fail(e, "the nose points straight up or down, so \"fin up\" does not fix the orientation");
}

void generateParameters(Dice& dice, OrientToAnswer& p) {
  const int form = dice.integer(0, 2);
  if (form == 0) {
    // A nose direction off the x axis and not vertical (then "fin up" says nothing).
    Vec3 nose;
    do nose = dice.integerVector(1);
    while ((nose.x == 0 && nose.y == 0) || (nose.y == 0 && nose.z == 0));
    p.nose = nose;
    return;
  }
  p.nose.reset();
  if (form == 1) {
    const auto [axis, angle_deg] = dice.axisAndAngleDeg(1, 30, 150, 10);
    p.target = WrittenRotation::parse(axisAngleText(axis, angle_deg));
    return;
  }
  // Yaw, pitch, roll of the aircraft (intrinsic Z-Y'-X''), far from their extrinsic reading so
  // that a student who swaps the order is told so.
  do {
    const double yaw_deg = dice.multiple(-150, 150, 10, true);
    const double pitch_deg = dice.multiple(-60, 60, 10, true);
    const double roll_deg = dice.multiple(-150, 150, 10, true);
    p.target = WrittenRotation::parse(eulerText(yaw_deg, pitch_deg, roll_deg));
  } while (rotationDistanceDeg(*orientSwappedOrder(p), p.target.rotation()) < 3 * kOrientToleranceDeg);
}

Key solveParameters(const Exercise&, const OrientToAnswer& p) {
  Key key;
  setQuaternion(key, keyRotation(p).quaternion(), AnswerShape::Rotation);
  return key;
}

void stateParameters(Statement& s, const Exercise& e, const OrientToAnswer& p) {
  if (p.nose) {
    s.text = "Turn the aircraft so that its nose points along " + direction(*p.nose) + " with the fin up (no bank).";
  } else if (const auto a = writtenEulerAngles(p.target); a && p.target.parsed.sequence->name() == "ZYX") {
    s.text = "Turn the aircraft to yaw " + angle((*a)[0], e.radians) + ", pitch " + angle((*a)[1], e.radians) + ", roll " +
             angle((*a)[2], e.radians) + ": first the yaw about z, then the pitch about the new y, then the roll about the newest x.";
  } else {
    s.text = "Turn the aircraft from the identity to the orientation " + rotationTextForPeople(p.target) + ".";
  }
  s.answer_format = "the orientation reached: drag the aircraft and press Check, or any rotation text such as "
                    "“axis-angle 1,1,1 80” (within " + degText(e.tolerance.angle_deg) + ")";
}

Verdict checkAnswer(const Exercise& e, const OrientToAnswer& p, const Key& key, const ParsedAnswer& a) {
  const double tol_deg = e.tolerance.angle_deg;
  const Rotation target = *key.rotation;
  const std::function<bool(const Rotation&)> acceptable = [&](const Rotation& r) {
    return rotationDistanceDeg(r, target) <= tol_deg;
  };
  const RotationAnswer answer = readRotationAnswer(e, key, a, acceptable);
  const StudentRotation& s = answer.student;
  if (answer.correct) {
    Verdict v = correctVerdict(e);
    if (s.rotation) v.notes.push_back(degText(rotationDistanceDeg(*s.rotation, target)) + " from the orientation asked");
    return v;
  }
  Verdict v;
  if (s.rotation) {
    v.error = rotationDistanceDeg(*s.rotation, target);
    v.error_text = "your orientation is " + degText(*v.error) + " from the one asked (the angle of the rotation between them; " +
                   degText(tol_deg) + " counts as reached)";
  } else {
    v.error_text = s.problem;
  }
  const auto rotationIs = [&](const Rotation& r) { return s.rotation && rotationDistanceDeg(*s.rotation, r) <= tol_deg; };
  std::vector<Candidate> c;
  addScalarLast(c, s, acceptable);
  c.push_back({Mistake::SignOrHandedness,
               "you turned the wrong way: your orientation is the inverse of the one asked; a positive angle turns "
               "counterclockwise seen from the tip of the axis (right-hand rule)",
               [&] { return rotationIs(target.inverse()); }});
  const std::optional<Rotation> swapped = orientSwappedOrder(p);
  if (swapped)
    c.push_back({Mistake::IntrinsicExtrinsicSwapped,
                 p.nose ? "you raised the nose about the fixed y axis after the heading (or raised it first and then turned "
                          "about the aircraft's tilted z axis): turn the heading first, then raise the nose about the "
                          "aircraft's own y axis"
                        : "you made the turns in the reversed order (about the fixed axes instead of the aircraft's own, "
                          "or the other way round)",
                 [&] { return rotationIs(*swapped); }});
  const double target_angle_deg = radToDeg(target.angleRad());
  c.push_back({Mistake::WrongAxis,
               "you turned by the right angle, " + degText(target_angle_deg) + ", but about " +
                   (s.rotation ? vec(s.rotation->axisAngle().axis, 3) : std::string("another axis")) +
                   ", not about the axis the question asks for",
               [&] {
                 return s.rotation && target_angle_deg > tol_deg &&
                        std::abs(radToDeg(s.rotation->angleRad()) - target_angle_deg) <= tol_deg;
               }});
  v.diagnosis = firstMatch(c);
  if (!v.diagnosis) v.hint = "compare the aircraft with the question: where must the nose point, and which way is the fin?";
  finish(v, e);
  return v;
}

void workSolution(Solution& sol, const Exercise& e, const OrientToAnswer& p, const Key& key) {
  const Rotation& R = *key.rotation;
  if (p.nose) {
    const Vec3 d = glm::normalize(*p.nose);
    const NoseAngles a = noseAngles(*p.nose);
    SolutionStep s{"Heading, then elevation: R = R_z(ψ) R_y(−θ)",
                   {"d = " + vec(d) + "   (the nose direction, normalized)",
                    "heading ψ = atan2(d_y, d_x) = " + angle(a.heading_rad, e.radians),
                    "elevation θ = atan2(d_z, √(d_x² + d_y²)) = " + angle(a.elevation_rad, e.radians),
                    "1. turn by ψ about the fixed z axis (the fin stays up)",
                    "2. raise the nose by θ about the aircraft's own y axis: R_y(−θ), since R_y(+θ) turns x towards −z (eq. (4))"}};
    addMatrix(s, "R_z(ψ)", basicRotation(Axis::Z, a.heading_rad));
    addMatrix(s, "R_y(−θ)", basicRotation(Axis::Y, -a.elevation_rad));
    addMatrix(s, "R", R.matrix());
    s.lines.push_back("check: R x̂ = " + vec(R.apply(Vec3(1, 0, 0))) + " = d, fin R ẑ = " + vec(R.apply(Vec3(0, 0, 1))) +
                      " (its z ≥ 0: up)");
    sol.steps.push_back(s);
    sol.stages = {Rotation::fromBasic(Axis::Z, a.heading_rad), R};
    sol.stage_labels = {"heading ψ", "then elevation θ"};
  } else if (const auto angles = writtenEulerAngles(p.target)) {
    SolutionStep s{"The three turns one after the other", {}};
    static const char* const names[3] = {"α", "β", "γ"};
    threeRotations(sol, s, *p.target.parsed.sequence, *angles, e.radians, names);
    sol.steps.push_back(s);
  } else {
    SolutionStep s{"The orientation asked for", {"R = " + rotationTextForPeople(p.target)}};
    addMatrix(s, "R", R.matrix());
    sol.steps.push_back(s);
    sol.stages = {R};
    sol.stage_labels = {"the orientation"};
  }
  const AxisAngle aa = R.axisAngle();
  sol.steps.push_back({"The same orientation in other forms",
                       {"q = " + quat(R.quaternion()) + "   (eq. (34))", "axis-angle: " + angle(aa.angle_rad, e.radians) + " about " + vec(aa.axis),
                        "any orientation within " + degText(e.tolerance.angle_deg) + " of it counts"}});
  sol.answer = "q = " + quat(R.quaternion(), 6);
}

}  // namespace rotlab::exercise::detail
