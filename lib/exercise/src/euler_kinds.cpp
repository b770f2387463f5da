// Kinds 1 and 3, Euler angles of a rotation: axis-angle to Euler angles (any of the 24
// sequences) and a matrix to the camera's head, pitch and roll (eq. (8)-(10)). Both answers are three
// angles compared as rotations, so both branches and every split at gimbal lock pass.
#include "kinds.hpp"

#include <rotlab/angle.hpp>
#include <rotlab/axis_angle.hpp>
#include <rotlab/matrix.hpp>
#include <rotlab/presets.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace rotlab::exercise::detail {

namespace {

std::vector<double> shownAngles(const EulerAnglesRad& a, bool radians) {
  return {shown(a[0], radians), shown(a[1], radians), shown(a[2], radians)};
}

void fillEuler(Key& key, const EulerSolution& sol, bool radians, const char* first, const char* third) {
  key.shape = AnswerShape::Angles;
  key.sequence = sol.sequence;
  key.values = shownAngles(sol.angles_rad, radians);
  if (sol.alternative_rad) key.alternative = shownAngles(*sol.alternative_rad, radians);
  key.gimbal_lock = sol.gimbal_lock;
  if (sol.gimbal_lock) {
    const std::string sign = sol.free_combination_sign > 0 ? " + " : " − ";
    key.gimbal_note = std::string("gimbal lock: only ") + first + sign + third + " = " +
                      angle(sol.angles_rad[0], radians) + " is determined; every split of it is correct (" +
                      third + " = 0 shown)";
  }
  key.text = "euler " + sol.sequence.name() + " " + join(key.values, 6, ",") + (radians ? " rad" : "");
}

// ---------------------------------------------------------------------------------------------
// Checking: the answer is compared as a rotation.

/// Kind 1 only: the rotation a calculator in radian mode gives for the exercise's angle.
struct RadianModeReading {
  Rotation rotation;
  double angle_deg;
};

Verdict checkAngles(const Exercise& e, const Key& key, const ParsedAnswer& a, bool camera,
                    const std::optional<RadianModeReading>& radian_mode) {
  requireKeyword(a, {"euler"}, "three angles");
  requireCount(a, 3, camera ? "three angles h, p, r" : "three angles α, β, γ");
  const EulerSequence seq = *key.sequence;
  const Rotation target = *key.rotation;
  const double tol = e.tolerance.angle_deg;
  const bool answer_rad = a.unit == Unit::Unspecified ? e.radians : a.unit == Unit::Radians;
  // As every angle of a text (text_form.hpp): degrees reduced modulo 360 exactly, and beyond
  // 2^53 refused (no turn can be read from such a number).
  const auto toRad = [](const std::vector<double>& v, bool rad) {
    try {
      const AngleUnit unit = rad ? AngleUnit::Radians : AngleUnit::Degrees;
      return EulerAnglesRad{angleRadFromText(v[0], unit), angleRadFromText(v[1], unit), angleRadFromText(v[2], unit)};
    } catch (const InputError& err) {
      throw AnswerError(err.what());
    }
  };
  const EulerAnglesRad ang = toRad(a.numbers, answer_rad);
  const auto gives = [&](const EulerSequence& s, const EulerAnglesRad& x, const Rotation& r) {
    return rotationDistanceDeg(Rotation::fromEuler(s, x), r) <= tol;
  };
  const char* names[3] = {camera ? "h" : "α", camera ? "p" : "β", camera ? "r" : "γ"};

  Verdict v;
  const Rotation given = Rotation::fromEuler(seq, ang);
  const double distance = rotationDistanceDeg(given, target);
  if (a.sequence && !(*a.sequence == seq)) {
    // The numbers are meant for the sequence the student wrote: judge them there only.
    const double theirs = rotationDistanceDeg(Rotation::fromEuler(*a.sequence, ang), target);
    v.error = theirs;
    if (theirs <= tol) {
      v.diagnosis = Diagnosis{Mistake::WrongSequence,
                              "your angles describe the right rotation in " + a.sequence->name() + " (" +
                                  a.sequence->description() + "), but the exercise asks for " + seq.name() + " (" +
                                  seq.description() + ")",
                              info(Mistake::WrongSequence).equation};
      v.error_text = "the right rotation, in the wrong sequence";
    } else {
      v.error_text = "your angles in " + a.sequence->name() + " are off by " + degText(theirs) + " (and " + a.sequence->name() +
                     " is not the sequence asked for)";
    }
    v.hint = "give the angles of " + seq.name() + " (" + seq.description() + "), R = " + sequenceFormula(seq);
    finish(v, e);
    return v;
  }
  // Correct when the rotation is within the tolerance, or (away from gimbal lock, where single
  // angles are well defined) when each angle is within it of the key's angles on either branch:
  // three angles rounded to 0.05° each may be a little more than 0.1° off as a rotation.
  const auto eachAngleWithin = [&](const std::vector<double>& key_values) {
    for (std::size_t i = 0; i < 3; ++i)
      if (std::abs(wrapTo180(radToDeg(ang[i] - fromShown(key_values[i], e.radians)))) > tol) return false;
    return true;
  };
  const bool per_angle = !key.gimbal_lock && (eachAngleWithin(key.values) || (key.alternative && eachAngleWithin(*key.alternative)));
  if (distance <= tol || per_angle) {
    v.correct = true;
    // Which of the equivalent forms was given (all are correct).
    if (key.gimbal_lock) {
      v.notes.push_back(key.gimbal_note);
    } else if (!eachAngleWithin(key.values) && key.alternative && eachAngleWithin(*key.alternative)) {
      v.notes.push_back("you gave the other branch of the angles (" + join(*key.alternative, 4) + "); both are correct");
    } else if (!eachAngleWithin(key.values)) {
      v.notes.push_back("an equivalent form of the key " + join(key.values, 4) + " (angles differ by multiples of 360°)");
    }
    const double range = (answer_rad ? kPi : 180.0) + (answer_rad ? degToRad(tol) : tol);  // as written
    if (std::any_of(a.numbers.begin(), a.numbers.end(), [&](double x) { return std::abs(x) > range; }))
      v.notes.push_back("angles wrapped by 360° (the key gives them in (−180°, 180°])");
    if (a.unit == Unit::Radians && !e.radians) v.notes.push_back("read as radians, as your answer says");
    if (a.unit == Unit::Degrees && e.radians) v.notes.push_back("read as degrees, as your answer says");
    finish(v, e);
    return v;
  }

  v.error = distance;
  v.error_text = "off by " + degText(distance) + " (the angle of the rotation between your answer and the key)";
  const EulerAnglesRad other_unit = toRad(a.numbers, !answer_rad);
  std::vector<Candidate> c;
  const EulerSequence swapped = otherKind(seq);
  c.push_back({Mistake::IntrinsicExtrinsicSwapped,
               "these are the angles of " + swapped.name() + " (" + swapped.description() + "); " + seq.name() + " is " +
                   seq.description() + " - intrinsic ABC equals extrinsic cba, the same factors in reversed order",
               [&] { return gives(swapped, ang, target); }});
  static const int perms[5][3] = {{0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& p : perms) {
    // The student wrote the right angles at positions p: a = (x[p0], x[p1], x[p2]) of the key x.
    EulerAnglesRad reordered{};
    for (int i = 0; i < 3; ++i) reordered[static_cast<std::size_t>(p[i])] = ang[static_cast<std::size_t>(i)];
    std::string order;
    for (int i = 0; i < 3; ++i) order += std::string(i ? ", " : "") + names[p[i]];
    c.push_back({Mistake::AnglesInWrongOrder,
                 "your numbers are (" + order + ") - the right angles, but in the wrong order; write " + names[0] +
                     ", " + names[1] + ", " + names[2],
                 [&, reordered] { return gives(seq, reordered, target); }});
  }
  // Other arcsin/arccos branch for the middle angle with the outer angles kept (eq. (9)).
  {
    const double mid = seq.isTaitBryan() ? kPi - ang[1] : -ang[1];
    const std::string mid_text = seq.isTaitBryan() ? std::string("180° − ") + names[1] : std::string("−") + names[1];
    const std::string expl =
        std::string("you took the other solution ") + mid_text + " of the middle angle but kept " + names[0] + " and " +
        names[2] + "; on that branch both must change by 180° too (" + names[0] + " + 180°, " + mid_text + ", " +
        names[2] + " + 180°)";
    for (const auto& shift : {std::array<double, 2>{0, 0}, {kPi, 0}, {0, kPi}}) {
      const EulerAnglesRad x{ang[0] - shift[0], mid, ang[2] - shift[1]};
      // x is what the student's angles correspond to on the key's branch.
      c.push_back({Mistake::OtherArcsinBranch, expl, [&, x] { return gives(seq, x, target); }});
    }
  }
  for (int mask = 1; mask < 8; ++mask) {
    EulerAnglesRad x = ang;
    std::string which;
    for (int i = 0; i < 3; ++i)
      if (mask & (1 << i)) {
        x[static_cast<std::size_t>(i)] = -x[static_cast<std::size_t>(i)];
        which += std::string(which.empty() ? "" : ", ") + names[i];
      }
    c.push_back({Mistake::SignOrHandedness,
                 "the sign of " + which + " is wrong - check the right-hand rule and where −sin stands in eq. (3)-(5)",
                 [&, x] { return gives(seq, x, target); }});
  }
  c.push_back({Mistake::TransposedMatrix,
               camera ? std::string("your angles belong to Rᵀ, the inverse rotation: read the entries of R, not of its transpose")
                      : std::string("your angles belong to the inverse rotation (Rᵀ, or the angle −φ): check the signs in Rodrigues' formula and read R, not Rᵀ"),
               [&] { return gives(seq, ang, target.inverse()); }});
  c.push_back({Mistake::UnitMixup,
               answer_rad ? "your numbers are degrees but were read as radians: write \"deg\" or give radians"
                          : "your numbers are radians written as degrees: convert them (× 180/π) or write \"rad\"",
               [&] { return gives(seq, other_unit, target); }});
  if (radian_mode) {
    c.push_back({Mistake::UnitMixup,
                 "your calculator was in radian mode: φ = " + num(radian_mode->angle_deg) + " was used as " +
                     num(radian_mode->angle_deg) + " rad",
                 [&] { return gives(seq, ang, radian_mode->rotation); }});
  }
  v.diagnosis = firstMatch(c);
  if (!v.diagnosis)
    v.hint = camera ? "use eq. (8)-(10): h = atan2(−R31, R33), p = arcsin(R32), r = atan2(−R12, R22); check by "
                      "multiplying R_z(r) R_x(p) R_y(h) back"
                    : "build R (Rodrigues' formula or eq. (11)-(12)), read the angles of " + seq.name() +
                          " from its entries, and check by multiplying " + sequenceFormula(seq) + " back";
  finish(v, e);
  return v;
}

// ---------------------------------------------------------------------------------------------
// Worked solutions

std::string entry(int row, int col) { return "R" + std::to_string(row + 1) + std::to_string(col + 1); }

std::string squared(double v) { return v < 0 ? "(" + num(v) + ")²" : num(v) + "²"; }

Mat3 crossMatrix(const Vec3& n) { return matrixFromRows({0, -n.z, n.y, n.z, 0, -n.x, -n.y, n.x, 0}); }

/// The extraction formulas of an Euler sequence, derived for intrinsic i-j-k (extrinsic abc with
/// angles (α, β, γ) is intrinsic cba with (γ, β, α)). s = +1 when (i, j, k) is cyclic (xyz,
/// yzx, zxy), -1 otherwise.
///   proper Euler i-j-i:  β = atan2(√(R_ij² + R_ik²), R_ii),  first = atan2(R_ji, −s R_ki),
///                        last = atan2(R_ij, s R_ik)
///   Tait-Bryan i-j-k:    β = atan2(s R_ik, √(R_jk² + R_kk²)) (= arcsin(s R_ik)),  first = atan2(−s R_jk, R_kk),  last = atan2(−s R_ij, R_ii)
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
    out.lines.push_back("β = atan2(" + spos + entry(i, k) + ", √(" + entry(j, k) + "² + " + entry(k, k) + "²)) = atan2(" +
                        num(s * v(i, k)) + ", " + num(std::hypot(v(j, k), v(k, k))) + ") = " + value(b) +
                        "   (that is arcsin(" + spos + entry(i, k) + "), in [−90°, 90°], but accurate near ±90°)");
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
    // Eq. (9) as the library reads it: cos p = √(R31² + R33²) ≥ 0, so atan2 gives arcsin(R32).
    const double cos_p = std::hypot(at(R, 2, 0), at(R, 2, 2));
    extract.lines.push_back("p = atan2(R32, √(R31² + R33²)) = atan2(" + num(at(R, 2, 1)) + ", " + num(cos_p) + ") = " +
                            angle(std::atan2(at(R, 2, 1), cos_p), radians) + "   (9): arcsin(R32), but accurate near ±90°");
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

}  // namespace

// ---------------------------------------------------------------------------------------------
// Kind 1: axis-angle to Euler angles

void validateParameters(const Exercise& e, const AxisAngleToEuler& p) {
  requireDirection(e, p.axis, "axis");
  if (!std::isfinite(p.angle_rad)) fail(e, "the angle is not a finite number");
}

void generateParameters(Dice& dice, AxisAngleToEuler& p) {
  p.axis = dice.integer(0, 3) == 0 ? Vec3(1, 1, 1) : dice.integerVector(2);
  p.angle_rad = degToRad(dice.integer(10, 170));
  p.sequence = EulerSequence::all()[static_cast<std::size_t>(dice.integer(0, 23))];
}

Key solveParameters(const Exercise& e, const AxisAngleToEuler& p) {
  Key key;
  const Rotation r = Rotation::fromAxisAngle(p.axis, p.angle_rad);
  key.rotation = r;
  fillEuler(key, r.euler(p.sequence), e.radians, "α", "γ");
  return key;
}

void stateParameters(Statement& s, const Exercise& e, const AxisAngleToEuler& p) {
  s.text = "Find the Euler angles α, β, γ of the sequence " + p.sequence.name() + " (" + p.sequence.description() +
           ", R = " + sequenceFormula(p.sequence) + ") for the rotation by φ = " + angle(p.angle_rad, e.radians) +
           " about the axis n = " + direction(p.axis) + ".";
  s.answer_format = std::string("three angles in ") + (e.radians ? "radians" : "degrees") + ": α, β, γ";
}

Verdict checkAnswer(const Exercise& e, const AxisAngleToEuler& p, const Key& key, const ParsedAnswer& a) {
  std::optional<RadianModeReading> radian_mode;
  if (!e.radians) radian_mode = RadianModeReading{Rotation::fromAxisAngle(p.axis, radToDeg(p.angle_rad)), radToDeg(p.angle_rad)};
  return checkAngles(e, key, a, false, radian_mode);
}

void workSolution(Solution& sol, const Exercise& e, const AxisAngleToEuler& p, const Key&) {
  const bool rad = e.radians;
  const Vec3 n = glm::normalize(p.axis);
  const double phi = p.angle_rad;
  SolutionStep s1{"1. The unit axis", {"n = " + direction(p.axis) + " = " + vec(n) + ",  φ = " + angle(phi, rad) +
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
  eulerFromMatrix(sol, R, p.sequence, rad, false);
  for (std::size_t i = before; i < sol.steps.size(); ++i)
    sol.steps[i].heading = std::to_string(i + 1) + ". " + sol.steps[i].heading;
  const Quaternion q = Quaternion::fromAxisAngle(n, phi);
  SolutionStep sq{std::to_string(sol.steps.size() + 1) + ". The quaternion (eq. (34))", {}};
  sq.lines.push_back("q = (cos φ/2, sin φ/2 n) = (cos " + angle(phi / 2, rad) + ", sin " + angle(phi / 2, rad) + " · " + vec(n) + ") = " + quat(q));
  const EulerAnglesRad key_angles = Rotation::fromQuaternion(q).euler(p.sequence).angles_rad;
  sq.lines.push_back("check: the product of the three basic quaternions (cos(a/2), sin(a/2) axis) of these angles is " +
                     quat(eulerToQuaternion(p.sequence, key_angles)) + " (q or −q: the same rotation)");
  sol.steps.push_back(sq);
}

// ---------------------------------------------------------------------------------------------
// Kind 3: matrix to head, pitch and roll

void validateParameters(const Exercise& e, const MatrixToHeadPitchRoll& p) {
  if (!isRotation(p.matrix, 1e-3))
    fail(e, "the matrix is not a rotation (orthogonality error " + num(orthogonalityError(p.matrix), 6) + ", det " +
                num(determinant(p.matrix), 6) + "); head/pitch/roll need a rotation matrix");
}

void generateParameters(Dice& dice, MatrixToHeadPitchRoll& p) {
  const double h = dice.multiple(-170, 170, 5), r = dice.multiple(-170, 170, 5);
  const int variant = dice.integer(0, 2);
  const double sign = dice.integer(0, 1) ? 1.0 : -1.0;
  // Regular, at gimbal lock (p = ±90°: only h ± r is determined) or near it (p = ±89.9°).
  const double pitch = variant == 0 ? dice.multiple(-80, 80, 5) : variant == 1 ? sign * 90.0 : sign * 89.9;
  p.matrix = eulerToMatrix(cameraHeadPitchRollSequence(), {degToRad(h), degToRad(pitch), degToRad(r)});
}

Key solveParameters(const Exercise& e, const MatrixToHeadPitchRoll& p) {
  Key key;
  const Rotation r = Rotation::fromMatrixOrthonormalized(p.matrix);
  key.rotation = r;
  fillEuler(key, cameraAngles(r.matrix()), e.radians, "h", "r");
  return key;
}

void stateParameters(Statement& s, const Exercise& e, const MatrixToHeadPitchRoll& p) {
  s.text = "A camera has the orientation R below. Find its head h, pitch p and roll r (the y-x-z rotation "
           "E(h, p, r) = R_z(r) R_x(p) R_y(h) of eq. (7)).";
  s.matrix = matrixCells(p.matrix, 6);
  s.answer_format = std::string("three angles in ") + (e.radians ? "radians" : "degrees") + ": h, p, r";
}

Verdict checkAnswer(const Exercise& e, const MatrixToHeadPitchRoll&, const Key& key, const ParsedAnswer& a) {
  return checkAngles(e, key, a, true, std::nullopt);
}

void workSolution(Solution& sol, const Exercise& e, const MatrixToHeadPitchRoll& p, const Key&) {
  const bool rad = e.radians;
  const Mat3 R = Rotation::fromMatrixOrthonormalized(p.matrix).matrix();
  SolutionStep s0{"The matrix", {}};
  addMatrix(s0, "R", p.matrix, 6);
  sol.steps.push_back(s0);
  eulerFromMatrix(sol, R, cameraHeadPitchRollSequence(), rad, true);
}

}  // namespace rotlab::exercise::detail
