// What the shipped lesson teaches, item by item: the smaller corrections (linear maps, the
// exercise step's pointers, the rotation angle against the half angle, gimbal lock at both
// signs of p, s = t, SQUAD's log and exp, improper matrices), the lecture's topics that the
// slides teach, the camera steps' pane, and the euler-80 exercises the checker tells apart.
// Every number is computed here with the test's own arithmetic (tests/exercise/own_math.hpp).
#include "../exercise/own_math.hpp"

#include <rotlab/exercise/check.hpp>
#include <rotlab/exercise/io.hpp>
#include <rotlab/lesson/lesson.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <string>

namespace {

using namespace rotlab;

const lesson::Lesson& contentLesson() {
  static const lesson::Lesson lesson =
      lesson::loadLesson(std::filesystem::path(ROTLAB_LESSON_SOURCE_DIR) / "lessons" / "lecture.md");
  return lesson;
}

/// The first step whose title contains `word`; fails the test when there is none.
const lesson::Step& contentStep(const std::string& word) {
  for (const lesson::Step& s : contentLesson().steps)
    if (s.title.find(word) != std::string::npos) return s;
  ADD_FAILURE() << "no step titled ..." << word << "...";
  return contentLesson().steps.front();
}

bool contentHas(const lesson::Step& step, const std::string& text) {
  return step.text_markdown.find(text) != std::string::npos || step.try_text.find(text) != std::string::npos;
}

#define EXPECT_SLIDE_HAS(step_word, piece) \
  EXPECT_TRUE(contentHas(contentStep(step_word), piece)) << "step \"" << contentStep(step_word).title << "\" lacks: " << (piece)

TEST(LessonContent, DistancePreservingMapsAreTheLinearOnes) {
  EXPECT_SLIDE_HAS("O(n) and SO(n)", "The **linear** maps that preserve distances are the orthogonal matrices");
}

// The exercise step points at the steps that teach its tools (which come later), not at
// equation numbers it has not taught yet.
TEST(LessonContent, ExerciseStepPointsAtStepsThatExist) {
  const lesson::Step& exercise = contentStep("Exercise: 80");
  EXPECT_EQ(exercise.text_markdown.find("eq."), std::string::npos) << exercise.text_markdown;
  EXPECT_EQ(exercise.try_text.find("eq."), std::string::npos) << exercise.try_text;
  for (const std::string& title : {std::string("Angle extraction"), std::string("Rotation about an arbitrary axis")}) {
    EXPECT_SLIDE_HAS("Exercise: 80", "*" + title);
    EXPECT_GT(contentStep(title).number, exercise.number) << title;
  }
}

// phi is the rotation angle everywhere; the half angle of a unit quaternion is theta.
TEST(LessonContent, PhiIsTheRotationAngleThetaTheHalfAngle) {
  EXPECT_SLIDE_HAS("Unit quaternions", "\\hat{q} = (\\cos\\theta, \\sin\\theta\\, \\mathbf{u})");
  EXPECT_SLIDE_HAS("Unit quaternions", "\\cos\\frac{\\varphi}{2},\\ \\sin\\frac{\\varphi}{2}\\, \\mathbf{r}");
  EXPECT_SLIDE_HAS("Slerp: spherical", "(\\cos\\theta, \\sin\\theta\\, \\mathbf{u})^t");
  EXPECT_SLIDE_HAS("Slerp: spherical", "$\\theta$ the **half** angle");
  for (const lesson::Step& s : contentLesson().steps)
    EXPECT_EQ(s.text_markdown.find("\\cos\\varphi, \\sin\\varphi"), std::string::npos) << s.title;
}

// Gimbal lock at p = +90 and p = -90 deg: E11 and E13 of the test's own E(h, p, r) depend on
// h + r and h - r only, as the slide says, and R11 alone cannot tell the sign of h + r.
TEST(LessonContent, GimbalLockAtBothSignsOfP) {
  EXPECT_SLIDE_HAS("Gimbal lock", "$p = +90^\\circ$: $R_{11} = \\cos(h + r)$, $R_{13} = \\sin(h + r)$");
  EXPECT_SLIDE_HAS("Gimbal lock", "$p = -90^\\circ$: $R_{11} = \\cos(h - r)$, $R_{13} = \\sin(h - r)$");
  EXPECT_SLIDE_HAS("Gimbal lock", "only up to sign");
  const double h = own::rad(30), r = own::rad(10);
  const auto e = [](double hh, double p, double rr) { return own::mul(own::mul(own::rz(rr), own::rx(p)), own::ry(hh)); };
  const own::M3 up = e(h, own::rad(90), r), down = e(h, own::rad(-90), r);
  EXPECT_NEAR(up[0][0], std::cos(h + r), 1e-12);
  EXPECT_NEAR(up[0][2], std::sin(h + r), 1e-12);
  EXPECT_NEAR(down[0][0], std::cos(h - r), 1e-12);
  EXPECT_NEAR(down[0][2], std::sin(h - r), 1e-12);
  // cos(h + r) = cos(-(h + r)): R11 alone fixes h + r only up to sign; R13 tells them apart.
  const own::M3 mirrored = e(-h, own::rad(90), -r);
  EXPECT_NEAR(mirrored[0][0], up[0][0], 1e-12);
  EXPECT_NEAR(mirrored[0][2], -up[0][2], 1e-12);
  EXPECT_GT(std::abs(up[0][2]), 0.5);
}

TEST(LessonContent, VectorOntoVectorCoversSEqualsT) {
  EXPECT_SLIDE_HAS("one vector onto another", "$\\mathbf{t} = \\mathbf{s}$: nothing to turn, $\\hat{q} = (1, \\mathbf{0})$");
  EXPECT_SLIDE_HAS("one vector onto another", "$\\mathbf{t} = -\\mathbf{s}$");
}

TEST(LessonContent, SquadNeedsLogAndExp) {
  EXPECT_SLIDE_HAS("smooth path", "**log** and **exp**");
  for (const lesson::Step& s : contentLesson().steps) EXPECT_EQ(s.text_markdown.find("slerps alone"), std::string::npos);
}

// The is-rotation exercise's matrix, R_z(90) and then z -> -z: det -1 but A^2 != I, a
// rotoreflection; the slide and the exercise's worked solution say so, not only "reflection".
TEST(LessonContent, ImproperMatricesIncludeRotoreflections) {
  const own::M3 a = own::mul(own::M3{{{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}}, own::rz(own::rad(90)));
  EXPECT_NEAR(own::det(a), -1.0, 1e-12);
  const own::M3 a2 = own::mul(a, a);
  EXPECT_GT(std::abs(a2[0][0] - 1.0), 1.0);  // A^2 = R_z(180), not I
  const auto file = exercise::loadExerciseFile(std::filesystem::path(ROTLAB_LESSON_EXAMPLES) / "lecture.json");
  const auto it = std::find_if(file.exercises.begin(), file.exercises.end(), [](const auto& e) { return e.id == "is-rotation"; });
  ASSERT_NE(it, file.exercises.end());
  const auto& m = it->as<exercise::IsRotation>().matrix;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(at(m, r, c), a[r][c], 1e-15) << r << c;
  EXPECT_SLIDE_HAS("O(n) and SO(n)", "*rotoreflection*");
  EXPECT_SLIDE_HAS("O(n) and SO(n)", "improper (det −1: a mirror or a rotoreflection)");
  const exercise::Verdict wrong = exercise::check(*it, "rotation");
  ASSERT_FALSE(wrong.correct);
  EXPECT_NE(wrong.error_text.find("rotoreflection"), std::string::npos) << wrong.error_text;
  ASSERT_TRUE(wrong.diagnosis.has_value());
  EXPECT_NE(wrong.diagnosis->explanation.find("rotoreflection"), std::string::npos) << wrong.diagnosis->explanation;
}

// Eq. (13)'s tie for (1, 1, 1)/sqrt(3): the slide's rule (< read as <=, the first case: x)
// gives s = (0, -1, 1)/sqrt(2) and t = r x s = (2, -1, -1)/sqrt(6); the exercise's key is that.
TEST(LessonContent, TieOfEq13FollowsTheSlidesRule) {
  EXPECT_SLIDE_HAS("basis", "rotlab reads $<$ as $\\le$ and takes the first case that holds ($x$, then $y$, then $z$)");
  const auto file = exercise::loadExerciseFile(std::filesystem::path(ROTLAB_LESSON_EXAMPLES) / "lecture.json");
  const auto it = std::find_if(file.exercises.begin(), file.exercises.end(), [](const auto& e) { return e.id == "basis-111"; });
  ASSERT_NE(it, file.exercises.end());
  const own::V3 r = own::unit({1, 1, 1});
  const own::V3 s = own::unit({0, -r[2], r[1]});
  const own::V3 t = own::cross(r, s);
  EXPECT_NEAR(t[0], 2 / std::sqrt(6.0), 1e-12);
  const exercise::Key key = exercise::solve(*it);
  ASSERT_EQ(key.values.size(), 6u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(key.values[i], s[i], 1e-12) << i;
    EXPECT_NEAR(key.values[i + 3], t[i], 1e-12) << i;
  }
}

// The lecture's topics the slides teach, each where the lecture has it.
TEST(LessonContent, TheLecturesTopicsAreOnTheSlides) {
  EXPECT_SLIDE_HAS("SO(n) is a group", "closed: $A, B \\in \\mathrm{SO}(n) \\Rightarrow AB \\in \\mathrm{SO}(n)$");
  EXPECT_SLIDE_HAS("SO(n) is a group", "the inverse is the transpose");
  EXPECT_SLIDE_HAS("line of nodes", "**line of nodes**");
  EXPECT_SLIDE_HAS("camera matrix", "E_{32} = s_p$");
  EXPECT_SLIDE_HAS("yaw, pitch and roll", "$\\varphi$ (yaw) about $z$");
  EXPECT_SLIDE_HAS("yaw, pitch and roll", "$\\theta$ (pitch) about $y$");
  EXPECT_SLIDE_HAS("yaw, pitch and roll", "$\\psi$ (roll) about $x$");
  EXPECT_SLIDE_HAS("vector space", "(eq. (21)-(22))");
  EXPECT_SLIDE_HAS("vector space", "**real**");
  EXPECT_SLIDE_HAS("vector space", "**pure imaginary**");
  EXPECT_SLIDE_HAS("term by term", "(eq. (23)-(26))");
  EXPECT_SLIDE_HAS("term by term", "(eq. (28))");
  EXPECT_SLIDE_HAS("dot and cross", "(eq. (30))");
  EXPECT_SLIDE_HAS("Rules of quaternion arithmetic", "the order **reverses**");
  EXPECT_SLIDE_HAS("Unit quaternions", "(eq. (32))");
  EXPECT_SLIDE_HAS("Unit quaternions", "(eq. (33))");
  EXPECT_SLIDE_HAS("q x q*", "The inverse rotation is the **conjugate**");
}

// Eq. (7) entry by entry on the slide is the test's own product R_z(r) R_x(p) R_y(h): each
// printed entry evaluated at (h, p, r) = (40, 25, -15) deg.
TEST(LessonContent, FullMatrixOfEq7IsTheProduct) {
  const double h = own::rad(40), p = own::rad(25), r = own::rad(-15);
  const own::M3 e = own::mul(own::mul(own::rz(r), own::rx(p)), own::ry(h));
  const double ch = std::cos(h), sh = std::sin(h), cp = std::cos(p), sp = std::sin(p), cr = std::cos(r), sr = std::sin(r);
  const double printed[3][3] = {{cr * ch - sr * sp * sh, -sr * cp, cr * sh + sr * sp * ch},
                                {sr * ch + cr * sp * sh, cr * cp, sr * sh - cr * sp * ch},
                                {-cp * sh, sp, cp * ch}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(printed[i][j], e[i][j], 1e-12) << i << j;
  EXPECT_SLIDE_HAS("camera matrix", "$E_{11} = c_r c_h - s_r s_p s_h$");
  EXPECT_SLIDE_HAS("camera matrix", "$\\ E_{13} = c_r s_h + s_r s_p c_h$");
  EXPECT_SLIDE_HAS("camera matrix", "$E_{21} = s_r c_h + c_r s_p s_h$");
  EXPECT_SLIDE_HAS("camera matrix", "$\\ E_{23} = s_r s_h - c_r s_p c_h$");
  EXPECT_SLIDE_HAS("camera matrix", "$E_{31} = -c_p s_h$");
  EXPECT_SLIDE_HAS("camera matrix", "$\\ E_{33} = c_p c_h$");
}

// The camera steps show a camera (`camera: yes`) and no aircraft pane.
TEST(LessonContent, CameraStepsShowTheCamera) {
  for (const std::string& title : {std::string("head, pitch and roll: about the fixed axes"),
                                   std::string("camera's own axes"), std::string("camera matrix")}) {
    const lesson::Step& s = contentStep(title);
    EXPECT_TRUE(s.camera) << s.title;
    EXPECT_EQ(std::count(s.panes.begin(), s.panes.end(), Pane::Aircraft), 0) << s.title;
    EXPECT_FALSE(s.panes.empty()) << s.title;  // empty would mean all four, the aircraft too
  }
  EXPECT_SLIDE_HAS("about the fixed axes", "Watch the camera");
  EXPECT_FALSE(contentStep("yaw, pitch and roll").camera);  // the aircraft's own step keeps the aircraft
}

// euler-80-xyz (intrinsic XYZ) and the camera's extrinsic yxz give different angles, and the
// checker still names the mistakes: yxz angles labelled as such are "the right rotation in the
// wrong sequence"; the extrinsic xyz angles are intrinsic/extrinsic swapped.
TEST(LessonContent, Euler80ExercisesAreToldApart) {
  const auto file = exercise::loadExerciseFile(std::filesystem::path(ROTLAB_LESSON_EXAMPLES) / "lecture.json");
  const auto find = [&](const std::string& id) {
    const auto it = std::find_if(file.exercises.begin(), file.exercises.end(), [&](const auto& e) { return e.id == id; });
    if (it == file.exercises.end()) throw std::runtime_error("no exercise " + id);
    return *it;
  };
  const exercise::Exercise xyz = find("euler-80-xyz");
  const auto& p = xyz.as<exercise::AxisAngleToEuler>();
  const own::M3 m = own::rodrigues({p.axis.x, p.axis.y, p.axis.z}, p.angle_rad);
  // Extrinsic y-x-z, m = R_z(c) R_x(b) R_y(a): eq. (8)-(10).
  const double yxz[3] = {own::deg(std::atan2(-m[2][0], m[2][2])), own::deg(std::asin(m[2][1])),
                         own::deg(std::atan2(-m[0][1], m[1][1]))};
  // Extrinsic x-y-z, m = R_z(c) R_y(b) R_x(a).
  const double xyz_extrinsic[3] = {own::deg(std::atan2(m[2][1], m[2][2])), own::deg(-std::asin(m[2][0])),
                                   own::deg(std::atan2(m[1][0], m[0][0]))};
  EXPECT_TRUE(own::maxDiff(own::euler("yxz", own::rad(yxz[0]), own::rad(yxz[1]), own::rad(yxz[2])), m) < 1e-9);
  const exercise::Key key = exercise::solve(xyz);
  ASSERT_EQ(key.values.size(), 3u);
  double differ = 0;
  for (int i = 0; i < 3; ++i) differ = std::max(differ, std::abs(key.values[static_cast<std::size_t>(i)] - yxz[i]));
  EXPECT_GT(differ, 5.0) << "the XYZ and yxz answers must differ clearly";
  const std::string yxz_text = own::list(std::array<double, 3>{yxz[0], yxz[1], yxz[2]}, 4);
  EXPECT_FALSE(exercise::check(xyz, yxz_text).correct);
  const exercise::Verdict labelled = exercise::check(xyz, "euler yxz " + yxz_text);
  EXPECT_FALSE(labelled.correct);
  ASSERT_TRUE(labelled.diagnosis.has_value());
  EXPECT_EQ(labelled.diagnosis->mistake, exercise::Mistake::WrongSequence);
  const exercise::Verdict swapped =
      exercise::check(xyz, own::list(std::array<double, 3>{xyz_extrinsic[0], xyz_extrinsic[1], xyz_extrinsic[2]}, 4));
  EXPECT_FALSE(swapped.correct);
  ASSERT_TRUE(swapped.diagnosis.has_value());
  EXPECT_EQ(swapped.diagnosis->mistake, exercise::Mistake::IntrinsicExtrinsicSwapped);
  // And the camera exercise is still about (1, 1, 1): its key is the yxz reading of that rotation.
  const exercise::Exercise camera = find("euler-80-camera");
  const auto& pc = camera.as<exercise::AxisAngleToEuler>();
  EXPECT_EQ(pc.sequence.name(), "yxz");
  EXPECT_TRUE(exercise::check(camera, exercise::solve(camera).text).correct);
}

}  // namespace
