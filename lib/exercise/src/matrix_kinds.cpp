// Kinds 2, 4 and 11, matrices: Euler angles to a matrix (the product of eq. (3)-(5)), a basic
// rotation (eq. (3)-(5)), and whether a matrix is a rotation (eq. (1)-(2)). Matrix answers are compared
// entry by entry.
#include "kinds.hpp"

#include <rotlab/angle.hpp>
#include <rotlab/interpolation.hpp>
#include <rotlab/matrix.hpp>

#include <cmath>

namespace rotlab::exercise::detail {

namespace {

/// How far a student's matrix is from the key: the rotation angle between them when the
/// answer is (nearly) a rotation, else the largest entry difference.
void describeMatrixError(Verdict& v, const std::vector<double>& answer, const std::vector<double>& key) {
  const Mat3 m = matrixFromRows({answer[0], answer[1], answer[2], answer[3], answer[4], answer[5], answer[6], answer[7], answer[8]});
  const Mat3 k = matrixFromRows({key[0], key[1], key[2], key[3], key[4], key[5], key[6], key[7], key[8]});
  if (isRotation(m, 0.01)) {
    v.error = radToDeg(angularDistance(nearestRotation(m).quaternion, matrixToQuaternion(k)));
    v.error_text = "off by " + degText(*v.error) + " (your matrix is a rotation, the angle between it and the key)";
  } else {
    v.error = componentError(answer, key);
    v.error_text = "largest entry difference " + num(*v.error, 4) + "; your matrix is not a rotation (" + notRotationFacts(m) + ")";
  }
}

/// The common part of kinds 2 and 4: nine entries, correct within the component tolerance.
/// Returns the verdict when correct; else fills in how far off the answer is.
std::optional<Verdict> matrixAnswerCorrect(const Exercise& e, const Key& key, const ParsedAnswer& a, Verdict& v) {
  requireKeyword(a, {"matrix"}, "a matrix");
  requireCount(a, 9, "nine matrix entries R11, R12, ..., R33");
  if (componentError(a.numbers, key.values) <= e.tolerance.component) return correctVerdict(e);
  describeMatrixError(v, a.numbers, key.values);
  return std::nullopt;
}

// Below this orthogonality error (||M^T M - I||_F) a matrix shown with four decimals still
// counts as orthogonal (rounding to 1e-4 gives errors of about 1e-4).
constexpr double kClassificationTolerance = 0.01;

Mat3 rounded(const Mat3& m, int decimals) {
  Mat3 out(0.0);
  const double scale = std::pow(10.0, decimals);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) set(out, r, c, std::round(at(m, r, c) * scale) / scale);
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Kind 2: Euler angles to a matrix

void validateParameters(const Exercise& e, const EulerToMatrix& p) {
  for (double a : p.angles_rad)
    if (!std::isfinite(a)) fail(e, "an Euler angle is not a finite number");
}

void generateParameters(Dice& dice, EulerToMatrix& p) {
  p.sequence = EulerSequence::all()[static_cast<std::size_t>(dice.integer(0, 23))];
  const double middle = p.sequence.isProperEuler() ? dice.multiple(5, 175, 5) : dice.multiple(-85, 85, 5);
  p.angles_rad = {degToRad(dice.multiple(-175, 180, 5)), degToRad(middle), degToRad(dice.multiple(-175, 180, 5))};
}

Key solveParameters(const Exercise&, const EulerToMatrix& p) {
  Key key;
  setMatrix(key, eulerToMatrix(p.sequence, p.angles_rad), Rotation::fromEuler(p.sequence, p.angles_rad));
  return key;
}

void stateParameters(Statement& s, const Exercise& e, const EulerToMatrix& p) {
  const bool rad = e.radians;
  s.text = "Compute the rotation matrix R of the Euler angles (α, β, γ) = (" + angle(p.angles_rad[0], rad) + ", " +
           angle(p.angles_rad[1], rad) + ", " + angle(p.angles_rad[2], rad) + ") in the sequence " + p.sequence.name() +
           " (" + p.sequence.description() + ", R = " + sequenceFormula(p.sequence) + ").";
  s.answer_format = "nine entries row by row: R11, R12, R13, R21, ..., R33";
}

Verdict checkAnswer(const Exercise& e, const EulerToMatrix& p, const Key& key, const ParsedAnswer& a) {
  Verdict v;
  if (auto correct = matrixAnswerCorrect(e, key, a, v)) return *correct;
  const double tol = e.tolerance.component;
  const auto& x = a.numbers;
  const auto matches = [&](const Mat3& m) { return componentError(x, rowsOf(m)) <= tol; };
  // A calculator in the other mode reads the angle's number in the other unit.
  const double other_unit = e.radians ? kPi / 180.0 : 180.0 / kPi;
  const EulerSequence& seq = p.sequence;
  const EulerAnglesRad& ang = p.angles_rad;
  std::vector<Candidate> c;
  const EulerSequence swapped = otherKind(seq);
  c.push_back({Mistake::IntrinsicExtrinsicSwapped,
               "you multiplied " + sequenceFormula(swapped) + " (" + swapped.description() + "); " + seq.name() +
                   " is R = " + sequenceFormula(seq) + " - the factors in reversed order",
               [&, swapped] { return matches(eulerToMatrix(swapped, ang)); }});
  static const int perms[5][3] = {{0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& perm : perms) {
    const EulerAnglesRad permuted{ang[static_cast<std::size_t>(perm[0])], ang[static_cast<std::size_t>(perm[1])],
                                  ang[static_cast<std::size_t>(perm[2])]};
    c.push_back({Mistake::AnglesInWrongOrder,
                 "you used the angles in the wrong order (" + join({radToDeg(permuted[0]), radToDeg(permuted[1]), radToDeg(permuted[2])}, 2) +
                     "°): α goes with the first axis of " + seq.name() + ", β with the second, γ with the third",
                 [&, permuted] { return matches(eulerToMatrix(seq, permuted)); }});
  }
  c.push_back({Mistake::TransposedMatrix, "your matrix is Rᵀ = R⁻¹: rows and columns swapped",
               [&] { return matches(glm::transpose(eulerToMatrix(seq, ang))); }});
  for (int mask = 1; mask < 8; ++mask) {
    EulerAnglesRad s = ang;
    std::string which;
    const char* names[3] = {"α", "β", "γ"};
    for (int i = 0; i < 3; ++i)
      if (mask & (1 << i)) {
        s[static_cast<std::size_t>(i)] = -s[static_cast<std::size_t>(i)];
        which += std::string(which.empty() ? "" : ", ") + names[i];
      }
    c.push_back({Mistake::SignOrHandedness,
                 "the basic rotation of " + which + " has the wrong sign: −sin φ stands above the diagonal in R_x and R_z, below it in R_y (eq. (3)-(5))",
                 [&, s] { return matches(eulerToMatrix(seq, s)); }});
  }
  const EulerAnglesRad mixed{ang[0] * other_unit, ang[1] * other_unit, ang[2] * other_unit};
  c.push_back({Mistake::UnitMixup,
               e.radians ? "the angles are radians but your calculator was in degree mode"
                         : "the angles are degrees but your calculator was in radian mode",
               [&, mixed] { return matches(eulerToMatrix(seq, mixed)); }});
  c.push_back(signMagnitudes(x, key.values, tol, "check each −sin against eq. (3)-(5)"));
  v.diagnosis = firstMatch(c);
  if (!v.diagnosis) v.hint = "multiply the basic rotations " + sequenceFormula(seq) + " (eq. (3)-(5)) in this order";
  finish(v, e);
  return v;
}

void workSolution(Solution& sol, const Exercise& e, const EulerToMatrix& p, const Key& key) {
  const bool rad = e.radians;
  SolutionStep s{"The product of the basic rotations (eq. (3)-(5))", {}};
  const char* names[3] = {"α", "β", "γ"};
  threeRotations(sol, s, p.sequence, p.angles_rad, rad, names);
  sol.steps.push_back(s);
  sol.answer = "R = " + join(key.values, 4);
}

// ---------------------------------------------------------------------------------------------
// Kind 4: a basic rotation

void validateParameters(const Exercise& e, const BasicRotation& p) {
  if (!std::isfinite(p.angle_rad)) fail(e, "the angle is not a finite number");
}

void generateParameters(Dice& dice, BasicRotation& p) {
  p.axis = static_cast<Axis>(dice.integer(0, 2));
  p.angle_rad = degToRad(dice.multiple(-175, 180, 5, true));
}

Key solveParameters(const Exercise&, const BasicRotation& p) {
  Key key;
  setMatrix(key, basicRotation(p.axis, p.angle_rad), Rotation::fromBasic(p.axis, p.angle_rad));
  return key;
}

void stateParameters(Statement& s, const Exercise& e, const BasicRotation& p) {
  s.text = std::string("Write down the basic rotation matrix R_") + axisLetter(p.axis) + "(φ) for φ = " +
           angle(p.angle_rad, e.radians) + ".";
  s.answer_format = "nine entries row by row: R11, R12, R13, R21, ..., R33";
}

Verdict checkAnswer(const Exercise& e, const BasicRotation& p, const Key& key, const ParsedAnswer& a) {
  Verdict v;
  if (auto correct = matrixAnswerCorrect(e, key, a, v)) return *correct;
  const double tol = e.tolerance.component;
  const auto& x = a.numbers;
  const auto matches = [&](const Mat3& m) { return componentError(x, rowsOf(m)) <= tol; };
  const Axis axis = p.axis;
  const double angle_rad = p.angle_rad;
  std::vector<Candidate> c;
  const std::string where = axis == Axis::Y ? "in R_y the −sin φ is in row 3, column 1 (eq. (4))"
                                            : std::string("in R_") + axisLetter(axis) + " the −sin φ is in row " +
                                                  (axis == Axis::X ? "2, column 3 (eq. (3))" : "1, column 2 (eq. (5))");
  c.push_back({Mistake::SignOrHandedness,
               "you wrote R_" + std::string(1, axisLetter(axis)) + "(−φ) = R_" + std::string(1, axisLetter(axis)) +
                   "(φ)ᵀ, the left-handed rotation: " + where,
               [&] { return matches(basicRotation(axis, -angle_rad)); }});
  c.push_back({Mistake::UnitMixup,
               e.radians ? "φ is in radians but your calculator was in degree mode"
                         : "φ is in degrees but your calculator was in radian mode (" + num(radToDeg(angle_rad)) + " used as radians)",
               [&] { return matches(basicRotation(axis, e.radians ? degToRad(angle_rad) : radToDeg(angle_rad))); }});
  c.push_back(signMagnitudes(x, key.values, tol, where));
  v.diagnosis = firstMatch(c);
  if (!v.diagnosis) v.hint = "compare with eq. (3)-(5): the axis' own row and column are (1, 0, 0)";
  finish(v, e);
  return v;
}

void workSolution(Solution& sol, const Exercise& e, const BasicRotation& p, const Key& key) {
  const bool rad = e.radians;
  const double c = std::cos(p.angle_rad), s = std::sin(p.angle_rad);
  SolutionStep st1{std::string("R_") + axisLetter(p.axis) + "(φ), eq. (" + std::to_string(3 + static_cast<int>(p.axis)) + ")",
                   {"cos φ = " + num(c, 6) + ",  sin φ = " + num(s, 6),
                    std::string("the ") + axisLetter(p.axis) + " row and column are those of the identity; −sin φ stands " +
                        (p.axis == Axis::Y ? "below the diagonal (row 3, column 1)" : "above the diagonal")}};
  addMatrix(st1, std::string("R_") + axisLetter(p.axis), basicRotation(p.axis, p.angle_rad), 6);
  sol.steps.push_back(st1);
  sol.stages = {*key.rotation};
  sol.stage_labels = {std::string("R_") + axisLetter(p.axis) + "(" + angle(p.angle_rad, rad, 2) + ")"};
  sol.answer = "R = " + join(key.values, 6);
}

// ---------------------------------------------------------------------------------------------
// Kind 11: is it a rotation?

void validateParameters(const Exercise& e, const IsRotation& p) {
  for (double v : matrixRows(p.matrix))
    if (!std::isfinite(v)) fail(e, "the matrix has a non-finite entry");
}

void generateParameters(Dice& dice, IsRotation& p) {
  const Mat3 r = Rotation::fromQuaternion(dice.rotation()).matrix();
  const int variant = dice.integer(0, 2);
  Mat3 m = r;
  if (variant == 1) {
    // Improper: orthogonal with det -1 (R with one column negated: in general a rotoreflection).
    const int col = dice.integer(0, 2);
    for (int row = 0; row < 3; ++row) set(m, row, col, -at(m, row, col));
  } else if (variant == 2) {
    // Not orthogonal: one column stretched by 10-50 % (still det > 0, a common trap).
    const int col = dice.integer(0, 2);
    const double s = 1.0 + 0.1 * dice.integer(1, 5);
    for (int row = 0; row < 3; ++row) set(m, row, col, s * at(m, row, col));
  }
  p.matrix = rounded(m, 4);  // what the student sees is what is classified
}

Key solveParameters(const Exercise&, const IsRotation& p) {
  Key key;
  key.shape = AnswerShape::Classification;
  key.matrix_class = classifyMatrix(p.matrix, kClassificationTolerance).matrix_class;
  key.text = matrixClassName(key.matrix_class);
  return key;
}

void stateParameters(Statement& s, const Exercise&, const IsRotation& p) {
  s.text = "Is the matrix M below a rotation, i.e. an element of SO(3)?";
  s.matrix = matrixCells(p.matrix, 4);
  s.answer_format = "“rotation” (in SO(3)), “reflection” (in O(3) with det −1: a mirror or a rotoreflection) or “not-orthogonal”; "
                  "“yes” and “no” are read as rotation / not a rotation";
}

Verdict checkAnswer(const Exercise& e, const IsRotation& p, const Key& key, const ParsedAnswer& a) {
  if (!a.numbers.empty() || a.keyword.empty())
    throw AnswerError("expected one word: rotation, reflection, not-orthogonal (or yes / no)");
  const std::string& w = a.keyword;
  enum class Claim { Rotation, Reflection, NotRotation, NotOrthogonal } claim;
  if (w == "yes" || w == "rotation" || w == "so3" || w == "proper") claim = Claim::Rotation;
  else if (w == "reflection" || w == "o3" || w == "improper") claim = Claim::Reflection;
  else if (w == "no") claim = Claim::NotRotation;
  else if (w == "not-orthogonal" || w == "non-orthogonal" || w == "notorthogonal" || w == "neither" || w == "none") claim = Claim::NotOrthogonal;
  else throw AnswerError("unknown word '" + w + "'; expected rotation, reflection, not-orthogonal, yes or no");
  const MatrixClass truth = key.matrix_class;
  Verdict v;
  v.correct = (claim == Claim::Rotation && truth == MatrixClass::Rotation) ||
              (claim == Claim::Reflection && truth == MatrixClass::Reflection) ||
              (claim == Claim::NotRotation && truth != MatrixClass::Rotation) ||
              (claim == Claim::NotOrthogonal && truth == MatrixClass::NotOrthogonal);
  const std::string facts = "‖MᵀM − I‖ = " + num(orthogonalityError(p.matrix), 4) + ", det M = " + num(determinant(p.matrix), 4);
  if (v.correct) {
    if (claim == Claim::NotRotation) v.notes.push_back("it is a " + matrixClassName(truth) + " (" + facts + ")");
    finish(v, e);
    return v;
  }
  v.error_text = "the matrix is " + std::string(truth == MatrixClass::Rotation ? "a rotation" : truth == MatrixClass::Reflection ? "improper (det −1: a reflection or a rotoreflection)" : "not orthogonal") + ": " + facts;
  const auto diag = [&](Mistake m, std::string text) { v.diagnosis = Diagnosis{m, std::move(text), info(m).equation}; };
  if (truth == MatrixClass::Reflection && claim == Claim::Rotation)
    diag(Mistake::ReflectionTakenForRotation, "MᵀM = I holds, but det M = −1: an improper matrix (a reflection or a rotoreflection) is in O(3), not in SO(3)");
  else if (truth == MatrixClass::NotOrthogonal)
    diag(Mistake::NotOrthogonal, "MᵀM ≠ I (" + facts + "): the columns are not orthonormal, so M is not in O(3) at all");
  else if (truth == MatrixClass::Rotation)
    diag(Mistake::RotationRejected, "MᵀM = I and det M = +1 (" + facts + "): M is a rotation");
  else
    v.hint = "MᵀM = I holds (it is orthogonal), but det M = −1: improper (a reflection or a rotoreflection)";
  finish(v, e);
  return v;
}

void workSolution(Solution& sol, const Exercise&, const IsRotation& p, const Key& key) {
  SolutionStep s{"Eq. (1)-(2): MᵀM = I and det M = +1", {}};
  addMatrix(s, "MᵀM", glm::transpose(p.matrix) * p.matrix);
  s.lines.push_back("‖MᵀM − I‖ = " + num(orthogonalityError(p.matrix), 4) + ",  det M = " + num(determinant(p.matrix), 4));
  s.lines.push_back(key.matrix_class == MatrixClass::Rotation ? "orthogonal with det +1: a rotation (in SO(3))"
                    : key.matrix_class == MatrixClass::Reflection ? "orthogonal but det −1: improper, in O(3) but not in SO(3) (the answer "
                                                                    "word is “reflection”: a mirror, or a rotation followed by one, a rotoreflection)"
                                                                  : "MᵀM ≠ I: not orthogonal, neither rotation nor reflection");
  sol.steps.push_back(s);
  sol.answer = matrixClassName(key.matrix_class);
}

}  // namespace rotlab::exercise::detail
