// Editors: editing one updates the model and every other editor; invalid input is marked and
// refused. Expected values are worked out by hand for simple rotations.
#include "axis_angle_editor.hpp"
#include "euler_editor.hpp"
#include "keyframe_panel.hpp"
#include "matrix_view.hpp"
#include "quaternion_editor.hpp"
#include <rotlab/ui/hidden_answer.hpp>
#include <rotlab/ui/rotation_model.hpp>
#include "text_input.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSlider>
#include <QTest>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

namespace rotlab::ui {
namespace {

struct Editors {
  RotationModel model;
  EulerEditor euler{&model};
  AxisAngleEditor axis_angle{&model};
  QuaternionEditor quaternion{&model};
  MatrixView matrix{&model};
  TextInput text{&model};
  KeyframePanel keys{&model};
};

double entry(const MatrixView& m, int row, int col) { return m.entryLabel(row, col)->text().toDouble(); }

// While the demo plays the editors refresh at ~10 Hz; a change of what is hidden does not wait
// for the interval (a lesson step sets the rotation, then hides it: the numbers must not show
// meanwhile), nor does showing them again.
TEST(Editors, HidingTheAnswerWhilePlayingTakesEffectAtOnce) {
  Editors e;
  e.model.setKeyframes({Rotation(), Rotation::fromAxisAngle({0.0, 0.0, 1.0}, degToRad(90.0))});
  e.model.play();
  ASSERT_TRUE(e.model.isPlaying());
  e.model.advanceSeconds(0.01);  // refreshed at once: the first in the interval
  e.model.advanceSeconds(0.01);  // waits for the end of the interval
  const QString hidden = QString::fromLatin1(kHiddenNumber);
  ASSERT_NE(e.matrix.entryLabel(0, 0)->text(), hidden);
  e.model.hideAnswer(HiddenAnswer{{RotationForm::Matrix}});
  EXPECT_EQ(e.matrix.entryLabel(0, 0)->text(), hidden);
  e.model.advanceSeconds(0.01);
  e.model.clearHiddenAnswer();
  EXPECT_NE(e.matrix.entryLabel(0, 0)->text(), hidden);
  EXPECT_TRUE(e.model.isPlaying());
}

TEST(Editors, QuaternionEditUpdatesEveryOtherEditor) {
  Editors e;
  e.model.setSequence(EulerSequence::parse("ZYX"));
  // 90 deg about z: q = (cos 45, 0, 0, sin 45).
  const double c = std::cos(kPi / 4);
  e.quaternion.componentBox(0)->setValue(c);
  e.quaternion.componentBox(3)->setValue(c);
  EXPECT_NEAR(e.model.rotation().angleRad(), kPi / 2, 1e-4);
  // Euler ZYX: yaw 90, pitch 0, roll 0.
  EXPECT_NEAR(e.euler.spinBox(0)->value(), 90.0, 1e-2);
  EXPECT_NEAR(e.euler.spinBox(1)->value(), 0.0, 1e-2);
  EXPECT_NEAR(e.euler.spinBox(2)->value(), 0.0, 1e-2);
  EXPECT_EQ(e.euler.slider(0)->value(), 900);
  // Axis-angle: (0, 0, 1), 90 deg.
  EXPECT_NEAR(e.axis_angle.axisBox(2)->value(), 1.0, 1e-4);
  EXPECT_NEAR(e.axis_angle.angleBox()->value(), 90.0, 1e-2);
  // Matrix Rz(90): rows (0 -1 0), (1 0 0), (0 0 1).
  EXPECT_NEAR(entry(e.matrix, 0, 1), -1.0, 1e-4);
  EXPECT_NEAR(entry(e.matrix, 1, 0), 1.0, 1e-4);
  EXPECT_NEAR(entry(e.matrix, 2, 2), 1.0, 1e-4);
  EXPECT_TRUE(e.matrix.determinantLabel()->text().contains("1.0000000000"));
}

TEST(Editors, EulerSliderUpdatesQuaternionAndAxisAngle) {
  Editors e;
  e.model.setSequence(EulerSequence::parse("ZXZ"));
  e.euler.slider(1)->setValue(300);  // the middle angle (about x') to 30.0 deg
  EXPECT_NEAR(e.model.eulerAnglesRad()[1], degToRad(30.0), 1e-12);
  // (0, 30, 0) in ZXZ is 30 deg about x: q = (cos 15, sin 15, 0, 0).
  EXPECT_NEAR(e.quaternion.componentBox(0)->value(), std::cos(degToRad(15.0)), 1e-5);
  EXPECT_NEAR(e.quaternion.componentBox(1)->value(), std::sin(degToRad(15.0)), 1e-5);
  EXPECT_NEAR(e.axis_angle.axisBox(0)->value(), 1.0, 1e-4);
  EXPECT_NEAR(e.axis_angle.angleBox()->value(), 30.0, 1e-3);
  EXPECT_NEAR(e.euler.spinBox(1)->value(), 30.0, 1e-9);
}

TEST(Editors, SequenceSelectorOffersAll24AndSwitches) {
  Editors e;
  EXPECT_EQ(e.euler.sequenceBox()->count(), 24);
  e.model.setAxisAngle(Vec3(0, 0, 1), degToRad(40.0));
  const int index = e.euler.sequenceBox()->findData(QStringLiteral("xyz"));
  ASSERT_GE(index, 0);
  e.euler.sequenceBox()->setCurrentIndex(index);
  EXPECT_EQ(e.model.sequence().name(), "xyz");
  // About z only: extrinsic xyz angles (0, 0, 40).
  EXPECT_NEAR(e.euler.spinBox(2)->value(), 40.0, 1e-6);
}

TEST(Editors, AxisAngleEditUpdatesTheOthers) {
  Editors e;
  e.axis_angle.axisBox(0)->setValue(0.0);
  e.axis_angle.axisBox(1)->setValue(2.0);  // not unit: normalized by the model
  e.axis_angle.axisBox(2)->setValue(0.0);
  e.axis_angle.angleBox()->setValue(180.0);
  EXPECT_NEAR(e.model.rotation().angleRad(), kPi, 1e-9);
  // 180 deg about y: q = (0, 0, 1, 0), R = diag(-1, 1, -1).
  EXPECT_NEAR(std::abs(e.quaternion.componentBox(2)->value()), 1.0, 1e-5);
  EXPECT_NEAR(entry(e.matrix, 0, 0), -1.0, 1e-4);
  EXPECT_NEAR(entry(e.matrix, 2, 2), -1.0, 1e-4);
  // The editor keeps what was typed (2.0), not the normalized 1.0, while it is being edited.
  EXPECT_DOUBLE_EQ(e.axis_angle.axisBox(1)->value(), 2.0);
}

TEST(Editors, ZeroAxisAndZeroQuaternionAreMarkedAndRefused) {
  Editors e;
  e.model.setAxisAngle(Vec3(1, 0, 0), 0.5);
  const Quaternion before = e.model.rotation().quaternion();
  e.axis_angle.axisBox(0)->setValue(0.0);  // axis (0, 0, 0) now
  EXPECT_EQ(e.model.rotation().quaternion(), before);
  EXPECT_TRUE(e.axis_angle.axisBox(0)->property("invalid").toBool());
  EXPECT_FALSE(e.axis_angle.messageLabel()->text().isEmpty());

  e.model.setAxisAngle(Vec3(1, 0, 0), 0.5);  // editors show the model again
  EXPECT_FALSE(e.axis_angle.axisBox(0)->property("invalid").toBool());
  // The editor shows (cos 0.25, sin 0.25, 0, 0). w = 0 is still a rotation (180 deg about x);
  // x = 0 then makes the quaternion zero, which is refused.
  e.quaternion.componentBox(0)->setValue(0.0);
  const Quaternion half_turn = e.model.rotation().quaternion();
  EXPECT_NEAR(e.model.rotation().angleRad(), kPi, 1e-12);
  e.quaternion.componentBox(1)->setValue(0.0);
  EXPECT_EQ(e.model.rotation().quaternion(), half_turn);
  EXPECT_TRUE(e.quaternion.componentBox(0)->property("invalid").toBool());
  EXPECT_TRUE(e.quaternion.componentBox(0)->toolTip().contains("Refused"));
}

TEST(Editors, SpinBoxesCannotPutNaNIntoTheModel) {
  Editors e;
  e.euler.spinBox(0)->setValue(std::numeric_limits<double>::quiet_NaN());
  e.quaternion.componentBox(1)->setValue(std::numeric_limits<double>::quiet_NaN());
  e.axis_angle.angleBox()->setValue(std::numeric_limits<double>::infinity());
  const Quaternion& q = e.model.rotation().quaternion();
  EXPECT_TRUE(std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z));
  for (double a : e.model.eulerAnglesRad()) EXPECT_TRUE(std::isfinite(a));
}

TEST(Editors, TextInputAppliesValidAndMarksInvalidText) {
  Editors e;
  e.text.lineEdit()->setText(QStringLiteral("axis-angle 1,1,1 120"));
  ASSERT_TRUE(e.text.apply());
  // 120 deg about (1,1,1) permutes the axes: x -> y -> z -> x.
  const Vec3 v = e.model.rotation().apply(Vec3(1, 0, 0));
  EXPECT_NEAR(v.y, 1.0, 1e-12);
  EXPECT_NEAR(e.axis_angle.angleBox()->value(), 120.0, 1e-3);

  const Quaternion before = e.model.rotation().quaternion();
  e.text.lineEdit()->setText(QStringLiteral("axis-angle 1,1,banana 30"));
  EXPECT_FALSE(e.text.apply());
  EXPECT_EQ(e.model.rotation().quaternion(), before);
  EXPECT_TRUE(e.text.lineEdit()->property("invalid").toBool());
  EXPECT_TRUE(e.text.lineEdit()->toolTip().contains("banana"));  // the library names the token
  EXPECT_EQ(e.text.lineEdit()->text(), QStringLiteral("axis-angle 1,1,banana 30"));  // left for fixing
  e.text.lineEdit()->setText(QStringLiteral("identity"));
  EXPECT_TRUE(e.text.apply());
  EXPECT_FALSE(e.text.lineEdit()->property("invalid").toBool());
}

// A slider's handle reads its angle to a degree or two: while the Euler angles are hidden it
// rests at 0 and cannot be dragged, in every sequence; revealed, it shows the angle again.
TEST(Editors, EulerSlidersShowNoHiddenAngle) {
  Editors e;
  e.model.setSequence(EulerSequence::parse("XZY"));
  e.model.setEulerAnglesRad({degToRad(130.0), degToRad(40.0), degToRad(-125.0)});
  ASSERT_EQ(e.euler.slider(0)->value(), 1300);
  e.model.hideAnswer(HiddenAnswer{{RotationForm::Euler}});
  for (const char* sequence : {"XZY", "ZXZ", "zyx"}) {
    e.model.setSequence(EulerSequence::parse(sequence));
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(e.euler.slider(i)->value(), 0) << sequence << " angle " << i + 1;
      EXPECT_FALSE(e.euler.slider(i)->isEnabled()) << sequence << " angle " << i + 1;
    }
  }
  // Keys and the mouse on a disabled slider change nothing, and hiding moved nothing: the
  // rotation is the one set, with no undo step.
  e.model.setSequence(EulerSequence::parse("XZY"));
  const Quaternion before = e.model.rotation().quaternion();
  const int undo_steps = e.model.undoStack()->count();
  QSlider* first = e.euler.slider(0);
  QTest::keyClick(first, Qt::Key_Right);
  QTest::keyClick(first, Qt::Key_PageUp);
  QTest::mousePress(first, Qt::LeftButton, Qt::NoModifier, QPoint(first->width() / 4, first->height() / 2));
  QTest::mouseMove(first, QPoint(first->width() - 2, first->height() / 2));
  QTest::mouseRelease(first, Qt::LeftButton, Qt::NoModifier, QPoint(first->width() - 2, first->height() / 2));
  EXPECT_EQ(e.model.rotation().quaternion(), before);
  EXPECT_EQ(e.model.undoStack()->count(), undo_steps);
  EXPECT_NEAR(e.model.eulerAnglesRad()[0], degToRad(130.0), 1e-12);
  e.model.revealAnswer();
  EXPECT_TRUE(e.euler.slider(0)->isEnabled());
  EXPECT_EQ(e.euler.slider(0)->value(), 1300);
  EXPECT_EQ(e.euler.slider(2)->value(), -1250);
}

// "Edit current" while the form asked for is the hidden answer leaves the line empty with the
// hidden note; once the answer is checked (the hiding lifted) the note goes too.
TEST(Editors, TextInputsHiddenNoteGoesWithTheHiding) {
  Editors e;
  e.model.setAxisAngle(Vec3(0, 0, 1), degToRad(30.0));
  e.model.hideAnswer(HiddenAnswer{{RotationForm::AxisAngle}});
  QPushButton* edit_current = nullptr;
  for (QPushButton* b : e.text.findChildren<QPushButton*>())
    if (b->text() == QStringLiteral("Edit current")) edit_current = b;
  ASSERT_NE(edit_current, nullptr);
  edit_current->click();  // the form shown first is axis-angle
  EXPECT_TRUE(e.text.lineEdit()->text().isEmpty());
  EXPECT_TRUE(e.text.messageLabel()->text().contains(QStringLiteral("hidden")));
  e.model.clearHiddenAnswer();
  EXPECT_TRUE(e.text.messageLabel()->text().isEmpty()) << e.text.messageLabel()->text().toStdString();
  edit_current->click();
  EXPECT_TRUE(e.text.lineEdit()->text().startsWith(QStringLiteral("axis-angle 0,0,1 30")))
      << e.text.lineEdit()->text().toStdString();
}

TEST(Editors, GimbalLockNoticeFollowsTheMiddleAngle) {
  Editors e;
  e.model.setSequence(EulerSequence::parse("ZYX"));
  e.euler.spinBox(1)->setValue(30.0);
  EXPECT_FALSE(e.euler.lockLabel()->text().contains("Near gimbal lock"));
  e.euler.spinBox(1)->setValue(89.0);
  EXPECT_TRUE(e.euler.lockLabel()->text().contains("Near gimbal lock"));
}

TEST(Editors, KeyframePanelAddsReordersAndScrubs) {
  Editors e;
  e.model.setAxisAngle(Vec3(0, 0, 1), 0.0);
  e.model.addKeyframe();
  e.model.setAxisAngle(Vec3(0, 0, 1), kPi / 2);
  e.model.addKeyframe();
  EXPECT_EQ(e.keys.list()->count(), 2);
  EXPECT_TRUE(e.keys.playButton()->isEnabled());
  e.keys.timeline()->setValue(500);  // half way: 45 deg about z with slerp
  EXPECT_NEAR(e.model.playheadU(), 0.5, 1e-12);
  EXPECT_NEAR(e.model.rotation().angleRad(), kPi / 4, 1e-12);
  EXPECT_NEAR(e.euler.spinBox(0)->value(), 45.0, 1e-3);  // ZXZ: all about z lands on the first angle
  e.keys.methodBox()->setCurrentIndex(e.keys.methodBox()->findData(static_cast<int>(InterpolationMethod::Nlerp)));
  EXPECT_EQ(e.model.method(), InterpolationMethod::Nlerp);
}

}  // namespace
}  // namespace rotlab::ui
