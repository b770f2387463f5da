// Exercise panel (GUI): generating, checking (right, wrong with a diagnosis, unreadable),
// the animated solution and practice mode, driven through the panel's widgets on a real
// RotationModel. Expected rotations are computed independently from the exercise's own
// parameters (axis and angle), not taken from the panel.
#include "exercise_panel.hpp"
#include "rotation_model.hpp"

#include <rotlab/exercise/io.hpp>
#include <rotlab/rotlab.hpp>

#include <QAbstractButton>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QTextEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <cstdio>
#include <set>
#include <string>

using namespace rotlab;
using namespace rotlab::exercise;
using rotlab::ui::ExercisePanel;
using rotlab::ui::RotationModel;

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

/// The panel's widget of that type and object name (the names are listed in exercise_panel.hpp).
template <class W>
W* child(const QWidget* panel, const char* name) {
  W* w = panel->findChild<W*>(QString::fromLatin1(name));
  if (!w) ADD_FAILURE() << "no " << name << " in the exercise panel";
  return w;
}

/// The key as a student would type it: plain numbers separated by ", " (or the class word).
std::string typedAnswer(const Key& key) {
  if (key.shape == AnswerShape::Classification) return matrixClassName(key.matrix_class);
  std::string out;
  for (double v : key.values) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    if (!out.empty()) out += ", ";
    out += buf;
  }
  return out;
}

void typeAndPressEnter(ExercisePanel& panel, const std::string& answer) {
  child<QLineEdit>(&panel, "exerciseAnswer")->clear();
  QTest::keyClicks(child<QLineEdit>(&panel, "exerciseAnswer"), QString::fromStdString(answer));
  QTest::keyClick(child<QLineEdit>(&panel, "exerciseAnswer"), Qt::Key_Return);
}

bool mentionsNan(const QString& s) {
  return s.contains(QStringLiteral("nan"), Qt::CaseInsensitive) && !s.contains(QStringLiteral("nanc"), Qt::CaseInsensitive);
}

bool anyLabelMentionsNan(const ExercisePanel& panel) {
  for (const QLabel* l : {child<QLabel>(&panel, "exerciseStatement"), child<QLabel>(&panel, "exerciseVerdict"),
                          child<QLabel>(&panel, "exerciseDetails"), child<QLabel>(&panel, "exerciseScore"), child<QLabel>(&panel, "exerciseStage")})
    if (mentionsNan(l->text())) return true;
  return false;
}

double distanceRad(const Rotation& a, const Rotation& b) { return angularDistance(a.quaternion(), b.quaternion()); }

int kindIndex(const ExercisePanel& panel, Kind kind) {
  return child<QComboBox>(&panel, "exerciseKind")->findData(static_cast<int>(kind));
}

}  // namespace

TEST(ExercisePanel, GeneratesAnExerciseWithTheSeedShown) {
  RotationModel model;
  ExercisePanel panel(model);
  EXPECT_EQ(child<QComboBox>(&panel, "exerciseKind")->count(), kKindCount + 1);  // "Random kind" and the twelve
  child<QComboBox>(&panel, "exerciseKind")->setCurrentIndex(kindIndex(panel, Kind::AxisAngleToEuler));
  child<QSpinBox>(&panel, "exerciseSeed")->setValue(42);
  EXPECT_FALSE(child<QPushButton>(&panel, "exerciseCheck")->isEnabled());
  panel.newExercise();
  ASSERT_TRUE(panel.hasExercise());
  EXPECT_EQ(panel.currentExercise().kind(), Kind::AxisAngleToEuler);
  EXPECT_TRUE(child<QLabel>(&panel, "exerciseOrigin")->text().contains(QStringLiteral("seed 42")));
  EXPECT_EQ(child<QSpinBox>(&panel, "exerciseSeed")->value(), 43);
  EXPECT_TRUE(child<QPushButton>(&panel, "exerciseCheck")->isEnabled());
  const Statement st = statement(generate(Kind::AxisAngleToEuler, 42));
  EXPECT_EQ(child<QLineEdit>(&panel, "exerciseAnswer")->placeholderText().toStdString(), st.answer_format);
  EXPECT_FALSE(child<QLabel>(&panel, "exerciseStatement")->text().isEmpty());
  // Reproducible: the same seed poses the same exercise.
  EXPECT_EQ(solve(panel.currentExercise()).text, solve(generate(Kind::AxisAngleToEuler, 42)).text);
}

TEST(ExercisePanel, EveryControlHasATooltip) {
  RotationModel model;
  ExercisePanel panel(model);
  int controls = 0;
  for (QWidget* w : panel.findChildren<QWidget*>()) {
    if (!qobject_cast<QAbstractButton*>(w) && !qobject_cast<QComboBox*>(w) && !qobject_cast<QLineEdit*>(w) &&
        !qobject_cast<QAbstractSpinBox*>(w) && !qobject_cast<QTextEdit*>(w))
      continue;
    // Qt's own parts: the line inside a spin box, the clear button inside a line edit.
    if (qobject_cast<QAbstractSpinBox*>(w->parentWidget()) || qobject_cast<QLineEdit*>(w->parentWidget())) continue;
    ++controls;
    EXPECT_FALSE(w->toolTip().isEmpty()) << w->metaObject()->className() << " " << w->objectName().toStdString();
  }
  EXPECT_GE(controls, 11);
}

TEST(ExercisePanel, MatrixIsShownAsAGrid) {
  RotationModel model;
  ExercisePanel panel(model);
  panel.setExercise(generate(Kind::IsRotation, 3), QStringLiteral("test"));
  const Statement st = statement(panel.currentExercise());
  ASSERT_FALSE(st.matrix.empty());
  const QString text = child<QLabel>(&panel, "exerciseStatement")->text();
  EXPECT_EQ(text.count(QStringLiteral("<tr>")), static_cast<int>(st.matrix.size()));
  EXPECT_TRUE(text.contains(QString::fromStdString(st.matrix[0][0]).toHtmlEscaped()));
}

TEST(ExercisePanel, TheKeyTypedAsPlainNumbersIsCorrectForEveryKind) {
  RotationModel model;
  ExercisePanel panel(model);
  for (Kind kind : allKinds()) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const Exercise e = generate(kind, seed);
      panel.setExercise(e, QStringLiteral("test"));
      const Rotation before = model.rotation();
      const std::string answer = typedAnswer(solve(e));
      typeAndPressEnter(panel, answer);
      ASSERT_TRUE(panel.lastVerdict().has_value()) << kindName(kind) << " seed " << seed << ": " << answer << " -> "
                                                   << child<QLabel>(&panel, "exerciseAnswerError")->text().toStdString();
      EXPECT_TRUE(panel.lastVerdict()->correct) << kindName(kind) << " seed " << seed << ": " << answer;
      EXPECT_TRUE(child<QLabel>(&panel, "exerciseVerdict")->text().startsWith(QStringLiteral("\u2714"))) << kindName(kind);
      EXPECT_TRUE(child<QLabel>(&panel, "exerciseVerdict")->styleSheet().contains(QStringLiteral("#1b7a1b")));
      EXPECT_FALSE(child<QLabel>(&panel, "exerciseAnswerError")->isVisible());
      EXPECT_EQ(distanceRad(model.rotation(), before), 0.0);  // checking never moves the model
      EXPECT_FALSE(anyLabelMentionsNan(panel));
    }
  }
}

TEST(ExercisePanel, LectureExerciseAnsweredExtrinsicallyIsDiagnosed) {
  RotationModel model;
  ExercisePanel panel(model);
  child<QComboBox>(&panel, "exerciseSequence")->setCurrentText(QStringLiteral("ZXZ"));
  panel.lectureExercise();
  ASSERT_TRUE(panel.hasExercise());
  // The rounded intrinsic answer, checked independently: R_z(70.85) R_x(63.31) R_z(-19.15)
  // (moving axes) is 80 deg about (1,1,1)/sqrt(3) to within the rounding.
  const Rotation expected = Rotation::fromAxisAngle(Vec3{1.0, 1.0, 1.0}, 80.0 * kDegToRad);
  const Rotation intrinsic =
      Rotation::fromBasic(Axis::Z, 70.85 * kDegToRad) * Rotation::fromBasic(Axis::X, 63.31 * kDegToRad) *
      Rotation::fromBasic(Axis::Z, -19.15 * kDegToRad);
  ASSERT_LT(distanceRad(intrinsic, expected), 0.05 * kDegToRad);

  typeAndPressEnter(panel, "-19.15, 63.31, 70.85");  // the angles of extrinsic zxz
  ASSERT_TRUE(panel.lastVerdict().has_value());
  EXPECT_FALSE(panel.lastVerdict()->correct);
  ASSERT_TRUE(panel.lastVerdict()->diagnosis.has_value());
  EXPECT_EQ(panel.lastVerdict()->diagnosis->mistake, Mistake::IntrinsicExtrinsicSwapped);
  EXPECT_TRUE(child<QLabel>(&panel, "exerciseVerdict")->text().startsWith(QStringLiteral("\u2718")));
  EXPECT_TRUE(child<QLabel>(&panel, "exerciseVerdict")->styleSheet().contains(QStringLiteral("#b00020")));
  // Title (in the verdict line or the details), explanation and the lecture's equation.
  const QString details = child<QLabel>(&panel, "exerciseDetails")->text();
  const QString title = QString::fromUtf8(info(Mistake::IntrinsicExtrinsicSwapped).title);
  EXPECT_TRUE(child<QLabel>(&panel, "exerciseVerdict")->text().contains(title) || details.contains(title.toHtmlEscaped()))
      << details.toStdString();
  EXPECT_TRUE(details.contains(QString::fromStdString(panel.lastVerdict()->diagnosis->explanation).mid(1).toHtmlEscaped()));
  EXPECT_TRUE(details.contains(QStringLiteral("eq. ("))) << details.toStdString();
  EXPECT_FALSE(anyLabelMentionsNan(panel));

  typeAndPressEnter(panel, "70.85, 63.31, -19.15");
  ASSERT_TRUE(panel.lastVerdict().has_value());
  EXPECT_TRUE(panel.lastVerdict()->correct);
  // Wrong first, right second: done, but not correct at the first try.
  EXPECT_EQ(panel.session().doneCount(), 1);
  EXPECT_EQ(panel.session().correctCount(), 0);
}

TEST(ExercisePanel, ExtrinsicLectureExerciseTakesTheReversedAngles) {
  // Intrinsic ABC = extrinsic cba with the angles reversed (docs/conventions.md): the answer that
  // is wrong for ZXZ is right for zxz, and the animation ends at the same rotation.
  RotationModel model;
  ExercisePanel panel(model);
  child<QComboBox>(&panel, "exerciseSequence")->setCurrentText(QStringLiteral("zxz"));
  ASSERT_EQ(child<QComboBox>(&panel, "exerciseSequence")->currentText(), QStringLiteral("zxz"));
  panel.lectureExercise();
  typeAndPressEnter(panel, "-19.15, 63.31, 70.85");
  ASSERT_TRUE(panel.lastVerdict().has_value());
  EXPECT_TRUE(panel.lastVerdict()->correct);
  panel.showSolution();
  EXPECT_EQ(model.sequence().name(), "zxz");
  // First stage of extrinsic zxz: about the fixed z by the first angle (-19.15 deg).
  model.advanceClock(1.0);
  EXPECT_LT(distanceRad(model.rotation(), Rotation::fromBasic(Axis::Z, panel.currentKey().values[0] * kDegToRad)), 1e-9);
  EXPECT_NEAR(panel.currentKey().values[0], -19.15, 0.01);
  model.advanceClock(10.0);
  EXPECT_LT(distanceRad(model.rotation(), Rotation::fromAxisAngle(Vec3{1.0, 1.0, 1.0}, 80.0 * kDegToRad)), 1e-9);
}

TEST(ExercisePanel, RadianExercisesAnimateTheRightAngles) {
  RotationModel model;
  ExercisePanel panel(model);
  for (Kind kind : {Kind::AxisAngleToEuler, Kind::MatrixToHeadPitchRoll}) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      Exercise e = generate(kind, seed);
      e.radians = true;
      panel.setExercise(e, QStringLiteral("test"));
      typeAndPressEnter(panel, typedAnswer(solve(e)));  // the key in radians
      ASSERT_TRUE(panel.lastVerdict().has_value()) << child<QLabel>(&panel, "exerciseAnswerError")->text().toStdString();
      EXPECT_TRUE(panel.lastVerdict()->correct);
      panel.showSolution();
      EXPECT_TRUE(panel.animatesRingByRing()) << kindName(kind) << " seed " << seed;
      model.advanceClock(10.0);
      const Rotation expected = kind == Kind::AxisAngleToEuler ? Rotation::fromAxisAngle(e.as<AxisAngleToEuler>().axis, e.as<AxisAngleToEuler>().angle_rad)
                                                               : Rotation::fromMatrix(e.as<MatrixToHeadPitchRoll>().matrix);
      EXPECT_LT(distanceRad(model.rotation(), expected), 1e-9) << kindName(kind) << " seed " << seed;
    }
  }
}

TEST(ExercisePanel, UnreadableAnswerIsRefusedWithoutAnAttempt) {
  RotationModel model;
  ExercisePanel panel(model);
  panel.show();
  panel.lectureExercise();
  model.setRotation(Rotation::fromAxisAngle(Vec3{0.0, 1.0, 0.0}, 0.3));
  const Rotation before = model.rotation();
  for (const char* bad : {"seventy, 63, 12", "70.85, 63.31", "nan, 1, 2", "1e999, 0, 0", ",,,"}) {
    typeAndPressEnter(panel, bad);
    EXPECT_FALSE(panel.lastVerdict().has_value()) << bad;
    EXPECT_TRUE(child<QLabel>(&panel, "exerciseAnswerError")->isVisible()) << bad;
    EXPECT_FALSE(child<QLabel>(&panel, "exerciseAnswerError")->text().isEmpty()) << bad;
    EXPECT_TRUE(child<QLabel>(&panel, "exerciseAnswerError")->styleSheet().contains(QStringLiteral("#b00020")));
    EXPECT_FALSE(anyLabelMentionsNan(panel)) << bad << ": " << child<QLabel>(&panel, "exerciseAnswerError")->text().toStdString();
    // The message may quote the offending token and name it ("'nan' is NaN"), never print a
    // computed NaN.
    QString message = child<QLabel>(&panel, "exerciseAnswerError")->text();
    message.replace(QStringLiteral("'nan' is NaN"), QString());
    EXPECT_FALSE(mentionsNan(message)) << bad << ": " << message.toStdString();
    EXPECT_EQ(distanceRad(model.rotation(), before), 0.0) << bad;
    EXPECT_TRUE(std::isfinite(model.rotation().quaternion().w));
  }
  EXPECT_EQ(panel.session().doneCount(), 0);
  // An unreadable answer is not an attempt: the right one after it still counts as first try.
  typeAndPressEnter(panel, "70.85, 63.31, -19.15");
  ASSERT_TRUE(panel.lastVerdict().has_value());
  EXPECT_TRUE(panel.lastVerdict()->correct);
  EXPECT_EQ(panel.session().correctCount(), 1);
  // Typing again hides the message.
  typeAndPressEnter(panel, "x");
  EXPECT_TRUE(child<QLabel>(&panel, "exerciseAnswerError")->isVisible());
  QTest::keyClicks(child<QLineEdit>(&panel, "exerciseAnswer"), QStringLiteral("1"));
  EXPECT_FALSE(child<QLabel>(&panel, "exerciseAnswerError")->isVisible());
}

TEST(ExercisePanel, ShowSolutionTurnsTheGimbalOneRingAtATime) {
  RotationModel model;
  ExercisePanel panel(model);
  child<QComboBox>(&panel, "exerciseSequence")->setCurrentText(QStringLiteral("ZXZ"));
  panel.lectureExercise();
  model.setSequence(EulerSequence::parse("xyz"));
  model.setRotation(Rotation::identity());
  panel.showSolution();
  EXPECT_TRUE(panel.isAnimating());
  EXPECT_EQ(model.sequence().name(), "ZXZ");  // the gimbal shows the exercise's sequence
  EXPECT_FALSE(child<QTextEdit>(&panel, "exerciseSolution")->toPlainText().isEmpty());
  EXPECT_LT(distanceRad(model.rotation(), Rotation::identity()), 1e-12);  // starts at the identity

  const double alpha_rad = panel.currentKey().values[0] * kDegToRad;
  const double beta_rad = panel.currentKey().values[1] * kDegToRad;
  const double gamma_rad = panel.currentKey().values[2] * kDegToRad;
  // Halfway through the first stage: half the first rotation, about z.
  model.advanceClock(0.5);
  EXPECT_LT(distanceRad(model.rotation(), Rotation::fromBasic(Axis::Z, 0.5 * alpha_rad)), 1e-9);
  model.advanceClock(0.5);
  EXPECT_LT(distanceRad(model.rotation(), Rotation::fromBasic(Axis::Z, alpha_rad)), 1e-9);
  // Second stage: about the moving x axis (intrinsic: multiplied on the right).
  model.advanceClock(0.5);
  EXPECT_LT(distanceRad(model.rotation(),
                        Rotation::fromBasic(Axis::Z, alpha_rad) * Rotation::fromBasic(Axis::X, 0.5 * beta_rad)),
            1e-9);
  EXPECT_TRUE(child<QLabel>(&panel, "exerciseStage")->text().contains(QStringLiteral("2 of 3")));
  model.advanceClock(1.25);
  EXPECT_LT(distanceRad(model.rotation(), Rotation::fromBasic(Axis::Z, alpha_rad) *
                                              Rotation::fromBasic(Axis::X, beta_rad) *
                                              Rotation::fromBasic(Axis::Z, 0.75 * gamma_rad)),
            1e-9);
  EXPECT_TRUE(panel.isAnimating());
  model.advanceClock(5.0);
  EXPECT_FALSE(panel.isAnimating());
  const Rotation expected = Rotation::fromAxisAngle(Vec3{1.0, 1.0, 1.0}, 80.0 * kDegToRad);
  EXPECT_LT(distanceRad(model.rotation(), expected), 1e-9);
}

TEST(ExercisePanel, EveryAnimationPassesThroughTheStagesAndEndsAtTheKey) {
  RotationModel model;
  ExercisePanel panel(model);
  for (Kind kind : allKinds()) {
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      const Exercise e = generate(kind, seed);
      const Solution s = solveStepByStep(e);
      panel.setExercise(e, QStringLiteral("test"));
      model.setRotation(Rotation::identity());
      panel.showSolution();
      if (s.stages.empty()) {
        EXPECT_FALSE(panel.isAnimating()) << kindName(kind);
        continue;
      }
      EXPECT_TRUE(panel.isAnimating()) << kindName(kind);
      const bool euler_kind = kind == Kind::AxisAngleToEuler || kind == Kind::EulerToMatrix ||
                              kind == Kind::MatrixToHeadPitchRoll;
      EXPECT_EQ(panel.animatesRingByRing(), euler_kind) << kindName(kind) << " seed " << seed;
      for (std::size_t k = 0; k < s.stages.size(); ++k) {
        model.advanceClock(ExercisePanel::kStageSeconds);
        EXPECT_LT(distanceRad(model.rotation(), s.stages[k]), 1e-9) << kindName(kind) << " seed " << seed << " stage " << k;
        EXPECT_TRUE(std::isfinite(model.eulerAnglesRad()[0]) && std::isfinite(model.eulerAnglesRad()[1]) &&
                    std::isfinite(model.eulerAnglesRad()[2]));
      }
      EXPECT_FALSE(panel.isAnimating());
      const Key key = solve(e);
      if (key.rotation) {
        EXPECT_LT(distanceRad(model.rotation(), *key.rotation), 1e-9) << kindName(kind) << " seed " << seed;
      }
      if (kind == Kind::EulerToMatrix) {
        // Independent: the rotation of the given angles in the given sequence.
        EXPECT_LT(distanceRad(model.rotation(), Rotation::fromEuler(e.as<EulerToMatrix>().sequence, e.as<EulerToMatrix>().angles_rad)), 1e-9);
        EXPECT_EQ(model.sequence().name(), e.as<EulerToMatrix>().sequence.name());  // the gimbal shows the three rotations
      }
      if (key.sequence) {
        EXPECT_EQ(model.sequence().name(), key.sequence->name()) << kindName(kind);
      }
    }
  }
}

TEST(ExercisePanel, ShowSolutionAnimatesInRealTimeAndEndsAtTheExercisesRotation) {
  RotationModel model;
  ExercisePanel panel(model);
  for (Kind kind : {Kind::AxisAngleToEuler, Kind::AxisAngleToQuaternion}) {
    const Exercise e = generate(kind, 11);
    panel.setExercise(e, QStringLiteral("test"));
    model.setRotation(Rotation::identity());
    int changes = 0;
    double max_step_rad = 0.0;
    Rotation last = model.rotation();
    auto conn = QObject::connect(&model, &RotationModel::changed, [&] {
      ++changes;
      max_step_rad = std::max(max_step_rad, distanceRad(model.rotation(), last));
      last = model.rotation();
    });
    const Rotation expected = kind == Kind::AxisAngleToEuler
                                  ? Rotation::fromAxisAngle(e.as<AxisAngleToEuler>().axis, e.as<AxisAngleToEuler>().angle_rad)
                                  : Rotation::fromAxisAngle(e.as<AxisAngleToQuaternion>().axis, e.as<AxisAngleToQuaternion>().angle_rad);
    // Time driven by the test through the model's clock in 30 ms steps (no event loop runs, so the model's
    // own timer cannot add a step): the rotation moves in small steps and stops at the answer.
    panel.showSolution();
    for (int tick = 0; tick < 100000 && panel.isAnimating(); ++tick) model.advanceClock(0.030);
    QObject::disconnect(conn);
    EXPECT_FALSE(panel.isAnimating()) << kindName(kind);
    EXPECT_GE(changes, 10) << kindName(kind);   // moved over time, not in one jump
    EXPECT_LT(max_step_rad, 0.5) << kindName(kind);
    EXPECT_LT(distanceRad(model.rotation(), expected), 1e-9) << kindName(kind);

    // The model's timer drives the same animation in real time to the same end, however
    // slowly the machine runs (the deadline only bounds a hang).
    model.setRotation(Rotation::identity());
    panel.showSolution();
    EXPECT_TRUE(panel.isAnimating()) << kindName(kind);
    QElapsedTimer deadline;
    deadline.start();
    while (panel.isAnimating() && deadline.elapsed() < 120000) QTest::qWait(20);
    EXPECT_FALSE(panel.isAnimating()) << kindName(kind);
    EXPECT_LT(distanceRad(model.rotation(), expected), 1e-9) << kindName(kind);
  }
}

TEST(ExercisePanel, PracticeModeServesTheNextExerciseAfterACorrectAnswer) {
  RotationModel model;
  ExercisePanel panel(model);
  panel.show();
  child<QCheckBox>(&panel, "exercisePractice")->setChecked(true);
  EXPECT_TRUE(child<QPushButton>(&panel, "exerciseSkip")->isVisible());
  child<QComboBox>(&panel, "exerciseKind")->setCurrentIndex(kindIndex(panel, Kind::AxisAngleToQuaternion));
  child<QSpinBox>(&panel, "exerciseSeed")->setValue(100);
  panel.newExercise();
  ASSERT_EQ(panel.session().posedCount(), 1);
  const Exercise first = panel.currentExercise();

  // A wrong answer keeps the exercise.
  typeAndPressEnter(panel, "1, 0, 0, 0");
  ASSERT_TRUE(panel.lastVerdict().has_value());
  ASSERT_FALSE(panel.lastVerdict()->correct);
  EXPECT_EQ(panel.session().posedCount(), 1);

  typeAndPressEnter(panel, typedAnswer(solve(first)));
  EXPECT_EQ(panel.session().posedCount(), 2);  // served the next one
  EXPECT_EQ(panel.currentExercise().kind(), Kind::AxisAngleToQuaternion);
  EXPECT_EQ(solve(panel.currentExercise()).text, solve(generate(Kind::AxisAngleToQuaternion, 101)).text);
  EXPECT_TRUE(child<QLineEdit>(&panel, "exerciseAnswer")->text().isEmpty());
  EXPECT_TRUE(child<QLabel>(&panel, "exerciseVerdict")->text().contains(QStringLiteral("next")));
  EXPECT_EQ(child<QLabel>(&panel, "exerciseScore")->text(), QStringLiteral("Score: 0 of 1 correct at the first try"));

  typeAndPressEnter(panel, typedAnswer(solve(panel.currentExercise())));
  EXPECT_EQ(panel.session().posedCount(), 3);
  EXPECT_EQ(child<QLabel>(&panel, "exerciseScore")->text(), QStringLiteral("Score: 1 of 2 correct at the first try"));

  panel.skip();
  EXPECT_EQ(panel.session().posedCount(), 4);
  EXPECT_EQ(child<QLabel>(&panel, "exerciseScore")->text(), QStringLiteral("Score: 1 of 3 correct at the first try"));

  // Random kind: the kinds come from the seeds and every exercise can be answered.
  child<QComboBox>(&panel, "exerciseKind")->setCurrentIndex(0);
  std::set<Kind> kinds_seen;
  for (int i = 0; i < 12; ++i) {
    const int posed = panel.session().posedCount();
    typeAndPressEnter(panel, typedAnswer(solve(panel.currentExercise())));
    EXPECT_EQ(panel.session().posedCount(), posed + 1);
    kinds_seen.insert(panel.currentExercise().kind());
  }
  EXPECT_GE(kinds_seen.size(), 4u);  // not stuck on one kind

  // Outside practice mode a correct answer keeps the exercise on screen.
  child<QCheckBox>(&panel, "exercisePractice")->setChecked(false);
  const int posed = panel.session().posedCount();
  typeAndPressEnter(panel, typedAnswer(solve(panel.currentExercise())));
  EXPECT_TRUE(panel.lastVerdict()->correct);
  EXPECT_EQ(panel.session().posedCount(), posed);
}

TEST(ExercisePanel, OpensAnExerciseFileAndReportsBadOnes) {
  RotationModel model;
  ExercisePanel panel(model);
  const QString lecture = QStringLiteral(ROTLAB_EXAMPLES_DIR "/lecture.json");
  ASSERT_NO_THROW(panel.openExerciseFile(lecture));
  const auto file = loadExerciseFile(lecture.toStdString());
  EXPECT_EQ(child<QComboBox>(&panel, "exerciseFileExercises")->count(), static_cast<int>(file.exercises.size()));
  ASSERT_TRUE(panel.hasExercise());
  EXPECT_EQ(panel.currentExercise().id, file.exercises.front().id);
  EXPECT_TRUE(child<QLabel>(&panel, "exerciseOrigin")->text().contains(QStringLiteral("lecture.json")));

  QTemporaryDir dir;
  const QString bad = dir.filePath(QStringLiteral("broken.json"));
  QFile out(bad);
  ASSERT_TRUE(out.open(QIODevice::WriteOnly));
  out.write("{\n  \"exercises\": [\n    {\"id\": \"a\", \"kind\": \"axis-angle-to-euler\",, }\n  ]\n}\n");
  out.close();
  std::string error;
  try {
    panel.openExerciseFile(bad);
  } catch (const InputError& e) {
    error = e.what();
  }
  EXPECT_NE(error.find("broken.json"), std::string::npos) << error;
  EXPECT_NE(error.find("line 3"), std::string::npos) << error;
  // Nothing changed: still the lecture file's exercise and list.
  EXPECT_EQ(panel.currentExercise().id, file.exercises.front().id);
  EXPECT_EQ(child<QComboBox>(&panel, "exerciseFileExercises")->count(), static_cast<int>(file.exercises.size()));
  EXPECT_THROW(panel.openExerciseFile(dir.filePath(QStringLiteral("missing.json"))), IoError);
}

// Posed in the explorer, an exercise puts the panes on the rotation its question gives (the
// answer's numbers hidden): the lecture's exercise on 80 deg about (1,1,1). Where the rotation
// is itself the answer (composing two rotations) the panes stay where they were; a lesson's
// setExercise never moves them (its step sets the rotation).
TEST(ExercisePanel, PosingShowsTheQuestionsRotationUnlessItIsTheAnswer) {
  RotationModel model;
  ExercisePanel panel(model);
  const Rotation elsewhere = Rotation::fromAxisAngle(Vec3{0.0, 1.0, 0.0}, 25.0 * kDegToRad);
  model.setRotation(elsewhere);
  panel.lectureExercise();
  ASSERT_TRUE(panel.hasExercise());
  EXPECT_LT(distanceRad(model.rotation(), Rotation::fromAxisAngle(Vec3{1.0, 1.0, 1.0}, 80.0 * kDegToRad)), 1e-12);
  EXPECT_TRUE(model.hidesNumbers(RotationForm::Euler));

  model.setRotation(elsewhere);
  child<QComboBox>(&panel, "exerciseKind")->setCurrentIndex(kindIndex(panel, Kind::Compose));
  panel.newExercise();
  ASSERT_EQ(panel.currentExercise().kind(), Kind::Compose);
  EXPECT_LT(distanceRad(model.rotation(), elsewhere), 1e-15);

  model.setRotation(elsewhere);
  panel.setExercise(lectureEulerExercise(EulerSequence::parse("ZXZ")), QStringLiteral("a lesson step"));
  EXPECT_LT(distanceRad(model.rotation(), elsewhere), 1e-15);
}

// A lesson (the picker hidden) keeps its own exercises and score: the explorer's exercise is
// put aside and the score starts at nothing done; when the picker shows again the lesson's
// exercise is gone and the explorer's exercise, score and practice mode are back.
TEST(ExercisePanel, ALessonKeepsItsOwnScore) {
  RotationModel model;
  ExercisePanel panel(model);
  auto* practice = child<QCheckBox>(&panel, "exercisePractice");
  ASSERT_NE(practice, nullptr);
  practice->setChecked(true);
  panel.lectureExercise();
  typeAndPressEnter(panel, typedAnswer(solve(panel.currentExercise())));
  ASSERT_EQ(panel.session().doneCount(), 1);
  ASSERT_EQ(panel.session().correctCount(), 1);
  child<QComboBox>(&panel, "exerciseKind")->setCurrentIndex(kindIndex(panel, Kind::Compose));
  panel.newExercise();
  ASSERT_EQ(panel.currentExercise().kind(), Kind::Compose);
  const std::string explorer_key = solve(panel.currentExercise()).text;

  panel.setPickerVisible(false);
  EXPECT_FALSE(panel.hasExercise());
  EXPECT_FALSE(model.answerHidden());
  EXPECT_EQ(panel.session().doneCount(), 0);
  EXPECT_FALSE(practice->isChecked());
  EXPECT_FALSE(child<QLabel>(&panel, "exerciseScore")->isVisibleTo(&panel));
  panel.setExercise(lectureEulerExercise(EulerSequence::parse("ZXZ")), QStringLiteral("a lesson step"));
  typeAndPressEnter(panel, "1, 2, 3");  // wrong
  EXPECT_EQ(panel.session().doneCount(), 0);  // not done until right or shown
  typeAndPressEnter(panel, typedAnswer(solve(panel.currentExercise())));
  EXPECT_EQ(panel.session().doneCount(), 1);
  EXPECT_EQ(panel.session().correctCount(), 0);
  EXPECT_TRUE(child<QLabel>(&panel, "exerciseScore")->text().contains(QStringLiteral("0 of 1")));

  panel.setPickerVisible(true);
  ASSERT_TRUE(panel.hasExercise());
  EXPECT_EQ(panel.currentExercise().kind(), Kind::Compose);
  EXPECT_EQ(solve(panel.currentExercise()).text, explorer_key);
  EXPECT_TRUE(model.answerHidden());  // the explorer's exercise hides its answer again
  EXPECT_EQ(panel.session().doneCount(), 1);
  EXPECT_EQ(panel.session().correctCount(), 1);
  EXPECT_TRUE(practice->isChecked());
  // Its answer still counts in the explorer's score.
  typeAndPressEnter(panel, typedAnswer(solve(panel.currentExercise())));
  EXPECT_EQ(panel.session().doneCount(), 2);
  EXPECT_EQ(panel.session().correctCount(), 2);
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  QStandardPaths::setTestModeEnabled(true);
  QApplication app(argc, argv);
  return RUN_ALL_TESTS();
}
