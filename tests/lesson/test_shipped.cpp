// The shipped lesson (lessons/lecture.md): it loads, follows the lecture in its order, every
// step's text is typeset without TeX, every exercise it names resolves and solves, and the
// numbers it shows for eq. (39) are what rotlab computes.
#include "html_check.hpp"

#include <rotlab/lesson/lesson.hpp>

#include <rotlab/angle.hpp>
#include <rotlab/exercise/check.hpp>
#include <rotlab/exercise/io.hpp>
#include <rotlab/interpolation.hpp>
#include <rotlab/matrix.hpp>
#include <rotlab/text_form.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <unistd.h>

namespace {

using namespace rotlab;
using namespace rotlab::lesson;
namespace fs = std::filesystem;

const fs::path kSourceDir = ROTLAB_LESSON_SOURCE_DIR;

const Lesson& shipped() {
  static const Lesson lesson = loadLesson(kSourceDir / "lessons" / "lecture.md");
  return lesson;
}

std::string lower(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

/// The first step at or after `from` whose title contains `word` (case-insensitive), or -1.
int findStep(const std::string& word, int from) {
  const auto& steps = shipped().steps;
  for (int i = from; i < static_cast<int>(steps.size()); ++i)
    if (lower(steps[static_cast<std::size_t>(i)].title).find(lower(word)) != std::string::npos) return i;
  return -1;
}

const Step& stepTitled(const std::string& word) {
  const int i = findStep(word, 0);
  if (i < 0) throw std::runtime_error("no step titled " + word);
  return shipped().steps[static_cast<std::size_t>(i)];
}

TEST(ShippedLesson, FoundBesideTheExecutableOrInTheSourceTree) {
  // No installed copy beside a made-up folder: the source tree's.
  const fs::path found = shippedLessonPath("/nonexistent/bin");
  EXPECT_EQ(fs::weakly_canonical(found), fs::weakly_canonical(kSourceDir / "lessons" / "lecture.md"));
}

TEST(ShippedLesson, WorksInTheInstalledLayout) {
  // <prefix>/share/rotlab/lessons/lecture.md and <prefix>/share/rotlab/examples/exercises/: the
  // lesson's ../examples/exercises/... paths must resolve there too.
  const fs::path prefix = fs::temp_directory_path() / ("rotlab-lesson-prefix-" + std::to_string(::getpid()));
  fs::create_directories(prefix / "bin");
  fs::create_directories(prefix / "share" / "rotlab" / "lessons");
  fs::create_directories(prefix / "share" / "rotlab" / "examples" / "exercises");
  fs::copy_file(kSourceDir / "lessons" / "lecture.md", prefix / "share" / "rotlab" / "lessons" / "lecture.md");
  fs::copy_file(kSourceDir / "examples" / "exercises" / "lecture.json",
                prefix / "share" / "rotlab" / "examples" / "exercises" / "lecture.json");
  const fs::path found = shippedLessonPath(prefix / "bin");
  EXPECT_EQ(found, (prefix / "share" / "rotlab" / "lessons" / "lecture.md").lexically_normal());
  const Lesson installed = loadLesson(found);
  EXPECT_EQ(installed.steps.size(), shipped().steps.size());
  fs::remove_all(prefix);
}

TEST(ShippedLesson, HasTheLecturesTopicsInItsOrder) {
  ASSERT_GE(shipped().steps.size(), 13u);
  EXPECT_EQ(shipped().title, "Rotations in Computer Graphics");
  // The topics of the classroom mode, in the lecture's order.
  const std::vector<std::string> topics = {
      "keyframing",       "SO(n)",           "is a group",       "basic rotations", "Tait-Bryan",
      "line of nodes",    "80°",             "head, pitch",      "own axes",        "camera matrix",
      "yaw, pitch",       "extraction",      "atan2",            "gimbal lock",     "arbitrary axis",
      "basis",            "rotation theorem", "quaternions",     "vector space",    "term by term",
      "dot and cross",    "rules",           "unit quaternions", "q and −q",        "one vector onto another",
      "lerping matrices", "slerp",           "usually written",  "geodesics",       "smooth path"};
  int at = 0;
  for (const auto& topic : topics) {
    const int found = findStep(topic, at);
    ASSERT_GE(found, 0) << "no step about \"" << topic << "\" after step " << at;
    at = found + 1;
  }
}

TEST(ShippedLesson, EveryStepTypesetWithoutTex) {
  for (const Step& step : shipped().steps) {
    SCOPED_TRACE("step " + std::to_string(step.number) + " " + step.title);
    EXPECT_FALSE(step.text_html.empty());
    EXPECT_FALSE(lesson_test::hasRawTex(step.text_html)) << step.text_html;
    EXPECT_FALSE(lesson_test::hasRawTex(step.try_html)) << step.try_html;
    EXPECT_EQ(lesson_test::htmlProblem(step.text_html), "");
    EXPECT_EQ(lesson_test::htmlProblem(step.try_html), "");
    // Something to try or watch in every step.
    EXPECT_TRUE(!step.try_text.empty() || step.play || step.exercise.has_value());
    // Short enough for a lecture hall.
    EXPECT_LT(step.text_markdown.size(), 1200u);
  }
}

TEST(ShippedLesson, EveryExerciseResolvesAndSolves) {
  const auto file = exercise::loadExerciseFile(kSourceDir / "examples" / "exercises" / "lecture.json");
  int exercises = 0;
  for (const Step& step : shipped().steps) {
    if (!step.exercise) continue;
    ++exercises;
    SCOPED_TRACE(step.title);
    const auto it = std::find_if(file.exercises.begin(), file.exercises.end(),
                                 [&](const auto& e) { return e.id == step.exercise->id; });
    ASSERT_NE(it, file.exercises.end()) << step.exercise->id;
    EXPECT_EQ(it->kind(), step.exercise->kind());
    const exercise::Key key = exercise::solve(*step.exercise);
    EXPECT_FALSE(key.text.empty());
  }
  EXPECT_GE(exercises, 8);
  // The lecture's exercise: 80 deg about (1,1,1).
  const Step& ex = stepTitled("80°");
  ASSERT_TRUE(ex.exercise.has_value());
  EXPECT_EQ(ex.exercise->kind(), exercise::Kind::AxisAngleToEuler);
  EXPECT_NEAR(radToDeg(ex.exercise->as<exercise::AxisAngleToEuler>().angle_rad), 80.0, 1e-12);
  EXPECT_EQ(ex.exercise->as<exercise::AxisAngleToEuler>().axis, Vec3(1, 1, 1));
  ASSERT_TRUE(ex.rotation.has_value());
  EXPECT_TRUE(ex.rotation->isApprox(Rotation::fromAxisAngle({1, 1, 1}, degToRad(80)), 1e-12));
}

// The O(n)/SO(n) step shows a rotation and asks whether an improper matrix is one: no matrix
// under study there, whose verdict ("improper") would answer the question on the slide.
TEST(ShippedLesson, TheSOnStepAsksAboutAnImproperMatrixWithoutShowingAVerdict) {
  const Step& step = stepTitled("SO(n)");
  ASSERT_TRUE(step.rotation.has_value());
  EXPECT_TRUE(isRotation(step.rotation->matrix()));
  ASSERT_TRUE(step.exercise.has_value());
  ASSERT_EQ(step.exercise->kind(), exercise::Kind::IsRotation);
  const Mat3& m = step.exercise->as<exercise::IsRotation>().matrix;
  EXPECT_TRUE(isOrthogonal(m));
  EXPECT_NEAR(glm::determinant(m), -1.0, 1e-15);
  EXPECT_FALSE(step.matrix.has_value());
}

TEST(ShippedLesson, GimbalLockStepIsAtLock) {
  const Step& step = stepTitled("gimbal lock");
  ASSERT_TRUE(step.rotation && step.sequence);
  EXPECT_TRUE(step.rotation->euler(*step.sequence).gimbal_lock);
  EXPECT_EQ(step.sequence->name(), "yxz");  // the camera's head/pitch/roll (eq. (7))
  ASSERT_TRUE(step.playhead_u.has_value());
  const Rotation at_playhead = step.keyframes.at(static_cast<std::size_t>(*step.playhead_u));
  EXPECT_TRUE(at_playhead.isApprox(*step.rotation, 1e-12));
}

TEST(ShippedLesson, KeyframingStepComparesAllMethods) {
  const Step& first = shipped().steps.front();
  EXPECT_EQ((first.method ? keyword(*first.method) : std::string()), "all");
  EXPECT_GE(first.keyframes.size(), 2u);
  EXPECT_TRUE(first.play);
  const Step& geodesics = stepTitled("geodesics");
  EXPECT_EQ((geodesics.method ? keyword(*geodesics.method) : std::string()), "slerp");
  EXPECT_NE(std::find(geodesics.panes.begin(), geodesics.panes.end(), Pane::Sphere), geodesics.panes.end());
}

TEST(ShippedLesson, EulerLerpOfTheFirstStepReallyTakesADetour) {
  // The claim of step 1: lerping the Euler angles leaves the great arc that slerp follows.
  const Step& first = shipped().steps.front();
  ASSERT_TRUE(first.sequence.has_value());
  const Quaternion q0 = first.keyframes[0].quaternion(), q1 = first.keyframes[1].quaternion();
  const EulerAnglesRad a0 = first.keyframes[0].euler(*first.sequence).angles_rad;
  const EulerAnglesRad a1 = first.keyframes[1].euler(*first.sequence).angles_rad;
  const Quaternion mid = Rotation::fromEuler(*first.sequence, lerpEulerAngles(a0, a1, 0.5)).quaternion();
  double nearest_rad = 10.0;  // distance of the Euler-lerp midpoint from the slerp arc
  for (int k = 0; k <= 2000; ++k) nearest_rad = std::min(nearest_rad, angularDistance(mid, slerp(q0, q1, k / 2000.0)));
  EXPECT_GT(radToDeg(nearest_rad), 5.0);
}

TEST(ShippedLesson, LerpedMatrixOfEq39IsWhatRotlabComputes) {
  const Step& step = stepTitled("lerping matrices");
  EXPECT_EQ((step.method ? keyword(*step.method) : std::string()), "matrix-lerp");
  ASSERT_EQ(step.keyframes.size(), 2u);
  ASSERT_TRUE(step.playhead_u.has_value() && step.matrix.has_value());
  // The step's matrix is the library's lerp of its own two keyframes at its playhead.
  const LerpedMatrix lerped =
      lerpMatrices(step.keyframes[0].matrix(), step.keyframes[1].matrix(), *step.playhead_u);
  EXPECT_LT(maxAbsDifference(step.matrix->matrix, lerped.matrix), 1e-15);
  EXPECT_NEAR(step.matrix->determinant, lerped.determinant, 1e-15);
  // Not a rotation: det away from 1, orthogonality error well above rounding.
  EXPECT_GT(std::abs(step.matrix->determinant - 1.0), 0.01);
  EXPECT_GT(step.matrix->orthogonality_error, 0.01);
  EXPECT_EQ(step.matrix->matrix_class, MatrixClass::NotOrthogonal);
  // The numbers the text states are these, to the digits it prints.
  const std::string det_text = "\\det M = " + formatNumberFixed(step.matrix->determinant, 2);
  const std::string err_text = "\\max |M^T M - I| = " + formatNumberFixed(step.matrix->orthogonality_error, 2);
  EXPECT_NE(step.text_markdown.find(det_text), std::string::npos) << det_text;
  EXPECT_NE(step.text_markdown.find(err_text), std::string::npos) << err_text;
  // And the matrix typeset in the text shows the entries to three decimals.
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      std::string entry = formatNumberFixed(at(step.matrix->matrix, r, c), 3);
      while (entry.find('.') != std::string::npos && (entry.back() == '0' || entry.back() == '.')) {
        const bool dot = entry.back() == '.';
        entry.pop_back();
        if (dot) break;
      }
      EXPECT_NE(step.text_markdown.find(entry), std::string::npos) << entry;
    }
}

TEST(ShippedLesson, RotationOntoVectorIsTheMinimalOne) {
  // s = (1,0,0) onto t = (0,1,1)/sqrt(2): the step's rotation takes s to t.
  const Step& step = stepTitled("one vector onto another");
  ASSERT_TRUE(step.rotation.has_value());
  const Vec3 image = step.rotation->apply({1, 0, 0});
  const double r = 1.0 / std::sqrt(2.0);
  EXPECT_NEAR(image.x, 0.0, 1e-12);
  EXPECT_NEAR(image.y, r, 1e-12);
  EXPECT_NEAR(image.z, r, 1e-12);
  EXPECT_NEAR(radToDeg(step.rotation->angleRad()), 90.0, 1e-9);  // arccos(s . t) = 90 deg
}

// The lecture's loose spots are taught on the slides (the step's text), not only in the notes.
TEST(ShippedLesson, SlidesTeachTheLecturesLooseSpots) {
  const auto onSlide = [](const std::string& title, const std::string& text) {
    const Step& step = stepTitled(title);
    EXPECT_NE(step.text_markdown.find(text), std::string::npos) << "step \"" << step.title << "\" lacks " << text;
  };
  // eq. (12): the columns M = (r s t) map rst to xyz, so R = M R_x M^T; the printed form needs rows.
  onSlide("arbitrary axis", "R(\\mathbf{r}, \\alpha) = M\\, R_x(\\alpha)\\, M^T");
  onSlide("arbitrary axis", "M^T R_x(\\alpha)\\, M");
  onSlide("arbitrary axis", "**rows**");
  // eq. (13): strict inequalities, the tie of (1,1,1)/sqrt(3) and rotlab's rule.
  onSlide("basis", "|r_x| < |r_y|");
  onSlide("basis", "**A tie:**");
  onSlide("basis", "$<$ as $\\le$");
  // eq. (9): the clamp and the atan2 form.
  onSlide("atan2", "clamp");
  onSlide("atan2", "p = \\operatorname{atan2}\\left(R_{32}, \\operatorname{hypot}(R_{31}, R_{33})\\right)");
  // eq. (40): the lecture's s runs from q2 to q1; the usual slerp from its first argument.
  onSlide("usually written", "\\hat{s}(\\hat{q}_1, \\hat{q}_2, t) = \\operatorname{slerp}(\\hat{q}_2, \\hat{q}_1, t)");
  // The camera: both readings of E(h, p, r).
  onSlide("head, pitch", "**fixed** axes (extrinsic y-x-z)");
  onSlide("own axes", "(intrinsic Z-X′-Y″");
  onSlide("own axes", "view matrix");
  // The gimbal lock at both signs of p.
  onSlide("gimbal lock", "only $h - r$ is fixed");
}

// Both readings of the camera step and the full eq. (7) describe one matrix (the test's own product).
TEST(ShippedLesson, CameraReadingsAreTheSameMatrix) {
  const Step& fixed_axes = stepTitled("head, pitch");
  const Step& own_axes = stepTitled("own axes");
  ASSERT_TRUE(fixed_axes.rotation && own_axes.rotation);
  EXPECT_TRUE(fixed_axes.rotation->isApprox(*own_axes.rotation, 1e-12));
  EXPECT_EQ(own_axes.sequence->name(), "ZXY");
  const double h = degToRad(40), p = degToRad(25), r = degToRad(-15);
  const Mat3 e = basicRotation(Axis::Z, r) * basicRotation(Axis::X, p) * basicRotation(Axis::Y, h);
  EXPECT_LT(maxAbsDifference(fixed_axes.rotation->matrix(), e), 1e-12);
}

// euler-80-xyz is not about the symmetric axis (1,1,1): its XYZ angles differ from the yxz
// ones, so mixing up intrinsic XYZ and extrinsic yxz is marked wrong.
TEST(ShippedLesson, XyzAndCameraExercisesHaveDifferentAnswers) {
  const auto file = exercise::loadExerciseFile(kSourceDir / "examples" / "exercises" / "lecture.json");
  const auto find = [&](const std::string& id) {
    const auto it = std::find_if(file.exercises.begin(), file.exercises.end(), [&](const auto& e) { return e.id == id; });
    if (it == file.exercises.end()) throw std::runtime_error("no exercise " + id);
    return *it;
  };
  const exercise::Exercise xyz = find("euler-80-xyz");
  const exercise::Key key = exercise::solve(xyz);
  // SciPy: Rotation.from_rotvec(radians(80) * [1, 2, 2] / 3).as_euler("XYZ", degrees=True)
  const double scipy_xyz[3] = {-4.1237, 57.1583, 60.6923};
  ASSERT_EQ(key.values.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(key.values[static_cast<std::size_t>(i)], scipy_xyz[i], 1e-4);
  // ... and as_euler("yxz"): the extrinsic y-x-z angles of the same rotation, a wrong answer here.
  EXPECT_FALSE(exercise::check(xyz, key, "41.1621, 44.0700, 41.1621").correct);
  EXPECT_NE(exercise::solve(find("euler-80-camera")).text, key.text);
}

}  // namespace
