// Undo/redo: every edit of the rotation, the sequence and the keyframes is one step; a gesture
// (many changes between beginGesture and endGesture, a slider press..release) is one step; the
// clock and the playhead record nothing; undo restores the exact previous state (bitwise), redo
// re-applies it. Expected values are the ones each test set itself before.
#include "gui_test_support.hpp"

#include "euler_editor.hpp"
#include "keyframe_panel.hpp"
#include "presets_panel.hpp"
#include <rotlab/ui/main_window.hpp>
#include <rotlab/ui/pane_widget.hpp>
#include <rotlab/ui/rotation_model.hpp>
#include "vtk_opengl_widget.hpp"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QFileInfo>
#include <QDoubleSpinBox>
#include <QListWidget>
#include <QPushButton>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <memory>
#include <vector>

namespace rotlab::ui {
namespace {

using test::waitUntil;

const EulerSequence kZXZ = EulerSequence::parse("ZXZ");

// Bitwise: undo must give back the very same numbers, not nearly the same.
void expectSameQuaternion(const Quaternion& actual, const Quaternion& expected) {
  EXPECT_EQ(actual.w, expected.w);
  EXPECT_EQ(actual.x, expected.x);
  EXPECT_EQ(actual.y, expected.y);
  EXPECT_EQ(actual.z, expected.z);
}

void expectSameKeys(const std::vector<Rotation>& actual, const std::vector<Rotation>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i) expectSameQuaternion(actual[i].quaternion(), expected[i].quaternion());
}

Rotation aboutZ(double angle_deg) { return Rotation::fromAxisAngle(Vec3(0.0, 0.0, 1.0), degToRad(angle_deg)); }

QPushButton* buttonWithText(QWidget* parent, const QString& text) {
  for (QPushButton* b : parent->findChildren<QPushButton*>())
    if (b->text() == text) return b;
  return nullptr;
}

TEST(Undo, SetRotationUndoRestoresTheExactPreviousRotationAndRedoReappliesIt) {
  RotationModel model;
  QUndoStack* stack = model.undoStack();
  ASSERT_NE(stack, nullptr);
  EXPECT_EQ(stack->count(), 0);
  const EulerAnglesRad first_angles{0.3, -0.4, 0.5};  // a negative middle angle: not what extraction gives
  model.setEulerAnglesRad(first_angles);
  const Rotation second = Rotation::fromAxisAngle(Vec3(1.0, 2.0, 3.0), 1.1);
  model.setRotation(second);
  EXPECT_EQ(stack->count(), 2);
  EXPECT_EQ(stack->undoText(), QStringLiteral("Set rotation"));

  stack->undo();
  expectSameQuaternion(model.rotation().quaternion(), Rotation::fromEuler(kZXZ, first_angles).quaternion());
  EXPECT_EQ(model.eulerAnglesRad(), first_angles);  // exactly as set, no re-extraction
  EXPECT_EQ(stack->count(), 2);  // undo records nothing new
  stack->redo();
  expectSameQuaternion(model.rotation().quaternion(), second.quaternion());
  stack->undo();
  stack->undo();
  expectSameQuaternion(model.rotation().quaternion(), Rotation::identity().quaternion());
  EXPECT_EQ(model.eulerAnglesRad(), (EulerAnglesRad{0.0, 0.0, 0.0}));
}

TEST(Undo, RefusedInputAndUnchangedValuesRecordNothing) {
  RotationModel model;
  EXPECT_THROW(model.setQuaternion(Quaternion::fromWxyz(0.0, 0.0, 0.0, 0.0)), InputError);
  EXPECT_THROW(model.setFromText("not a rotation"), InputError);
  model.setRotation(Rotation::identity());  // already there
  model.setSequence(kZXZ);
  EXPECT_EQ(model.undoStack()->count(), 0);
}

TEST(Undo, AGestureOfFiftyChangesIsOneStepAndNestingIsSafe) {
  RotationModel model;
  const Rotation before = Rotation::fromAxisAngle(Vec3(1.0, 1.0, 0.0), 0.7);
  model.setRotation(before);
  const int count = model.undoStack()->count();
  model.beginGesture(QStringLiteral("Turn aircraft"));
  model.beginGesture(QStringLiteral("inner"));  // nested: still one step, the outer name
  for (int k = 1; k <= 25; ++k) model.setRotation(aboutZ(k));
  model.endGesture();
  for (int k = 26; k <= 50; ++k) model.setRotation(aboutZ(k));
  EXPECT_EQ(model.undoStack()->count(), count);  // nothing until the gesture ends
  model.endGesture();
  model.endGesture();  // without a begin: nothing
  EXPECT_EQ(model.undoStack()->count(), count + 1);
  EXPECT_EQ(model.undoStack()->undoText(), QStringLiteral("Turn aircraft"));
  model.undoStack()->undo();
  expectSameQuaternion(model.rotation().quaternion(), before.quaternion());
  model.undoStack()->redo();
  expectSameQuaternion(model.rotation().quaternion(), aboutZ(50).quaternion());

  model.beginGesture(QStringLiteral("Nothing"));  // a press without a move
  model.endGesture();
  EXPECT_EQ(model.undoStack()->count(), count + 1);
}

TEST(Undo, ASliderPressMoveReleaseIsOneStep) {
  RotationModel model;
  model.setSequence(EulerSequence::parse("ZYX"));
  const EulerAnglesRad before{degToRad(10.0), degToRad(20.0), degToRad(30.0)};
  model.setEulerAnglesRad(before);
  EulerEditor editor(&model);
  editor.resize(500, 300);
  editor.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&editor));
  QSlider* slider = editor.slider(0);
  QStyleOptionSlider option;
  option.initFrom(slider);
  option.orientation = slider->orientation();
  option.minimum = slider->minimum();
  option.maximum = slider->maximum();
  option.sliderPosition = slider->sliderPosition();
  option.sliderValue = slider->value();
  const QPoint handle =
      slider->style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, slider).center();
  const int count = model.undoStack()->count();

  QTest::mousePress(slider, Qt::LeftButton, Qt::NoModifier, handle);
  for (int dx = 10; dx <= 80; dx += 10) QTest::mouseMove(slider, handle + QPoint(dx, 0));
  QTest::mouseRelease(slider, Qt::LeftButton, Qt::NoModifier, handle + QPoint(80, 0));
  ASSERT_GT(model.eulerAnglesRad()[0], before[0] + degToRad(1.0)) << "the drag did not move the slider";
  EXPECT_EQ(model.eulerAnglesRad()[1], before[1]);
  EXPECT_EQ(model.undoStack()->count(), count + 1);
  EXPECT_EQ(model.undoStack()->undoText(), QStringLiteral("Drag Euler angle 1"));

  model.undoStack()->undo();
  EXPECT_EQ(model.eulerAnglesRad(), before);
  expectSameQuaternion(model.rotation().quaternion(),
                       Rotation::fromEuler(EulerSequence::parse("ZYX"), before).quaternion());
  EXPECT_EQ(slider->value(), 100);  // the editor follows: 10 deg in tenths
}

TEST(Undo, KeyframeAddRemoveMoveAreStepsThroughThePanel) {
  RotationModel model;
  KeyframePanel panel(&model);
  const Rotation a = aboutZ(10.0), b = aboutZ(20.0), c = aboutZ(30.0);
  QPushButton* add = buttonWithText(&panel, QStringLiteral("Add current"));
  ASSERT_NE(add, nullptr);
  for (const Rotation& r : {a, b, c}) {
    model.setRotation(r);
    add->click();
  }
  expectSameKeys(model.keyframes(), {a, b, c});
  EXPECT_EQ(model.undoStack()->undoText(), QStringLiteral("Add keyframe"));

  model.moveKeyframe(0, 2);
  expectSameKeys(model.keyframes(), {b, c, a});
  model.undoStack()->undo();
  expectSameKeys(model.keyframes(), {a, b, c});

  panel.list()->setCurrentRow(1);
  QPushButton* remove = buttonWithText(&panel, QStringLiteral("Delete"));
  ASSERT_NE(remove, nullptr);
  remove->click();
  expectSameKeys(model.keyframes(), {a, c});
  EXPECT_EQ(model.undoStack()->undoText(), QStringLiteral("Remove keyframe 2"));
  model.undoStack()->undo();
  expectSameKeys(model.keyframes(), {a, b, c});

  model.undoStack()->undo();  // the third "Add keyframe"
  expectSameKeys(model.keyframes(), {a, b});
  expectSameQuaternion(model.rotation().quaternion(), c.quaternion());  // the rotation it was added at
  model.undoStack()->redo();
  expectSameKeys(model.keyframes(), {a, b, c});
}

TEST(Undo, APresetIsOneStepAndUndoRestoresSequenceAndAngles) {
  RotationModel model;
  const EulerAnglesRad before{0.1, 0.2, 0.3};
  model.setEulerAnglesRad(before);
  PresetsPanel presets(&model);
  auto* aircraft = presets.findChild<QPushButton*>(
      QStringLiteral("preset%1").arg(static_cast<int>(Preset::AircraftYawPitchRoll)));
  ASSERT_NE(aircraft, nullptr);
  const int count = model.undoStack()->count();
  aircraft->click();
  ASSERT_EQ(model.sequence(), aircraftYawPitchRollSequence());
  EXPECT_EQ(model.undoStack()->count(), count + 1);  // sequence and angles: one step
  EXPECT_TRUE(model.undoStack()->undoText().startsWith(QStringLiteral("Preset ")));
  model.undoStack()->undo();
  EXPECT_EQ(model.sequence(), kZXZ);
  EXPECT_EQ(model.eulerAnglesRad(), before);
  expectSameQuaternion(model.rotation().quaternion(), Rotation::fromEuler(kZXZ, before).quaternion());
}

TEST(Undo, ASequenceChangeUndoesToTheExactAngles) {
  RotationModel model;
  EulerEditor editor(&model);
  // Past 180 deg and a negative middle angle: the ZXZ extraction would give other numbers.
  const EulerAnglesRad before{degToRad(170.0), degToRad(-35.0), degToRad(-120.0)};
  model.setEulerAnglesRad(before);
  const int zyx = editor.sequenceBox()->findData(QStringLiteral("ZYX"));
  ASSERT_GE(zyx, 0);
  editor.sequenceBox()->setCurrentIndex(zyx);
  ASSERT_EQ(model.sequence(), EulerSequence::parse("ZYX"));
  EXPECT_EQ(model.undoStack()->undoText(), QStringLiteral("Change sequence to ZYX"));
  model.undoStack()->undo();
  EXPECT_EQ(model.sequence(), kZXZ);
  EXPECT_EQ(model.eulerAnglesRad(), before);
  EXPECT_EQ(editor.sequenceBox()->currentData().toString(), QStringLiteral("ZXZ"));
  model.undoStack()->redo();
  EXPECT_EQ(model.sequence(), EulerSequence::parse("ZYX"));
}

TEST(Undo, PlaybackStagesAndScrubbingRecordNothingAndUndoPausesFirst) {
  RotationModel model;
  model.setKeyframes({aboutZ(0.0), aboutZ(90.0), aboutZ(180.0)});
  const int count = model.undoStack()->count();
  model.play();
  ASSERT_TRUE(model.isPlaying());
  for (int i = 0; i < 10; ++i) model.advanceClock(0.1);
  model.setPlayheadU(1.5);
  model.advanceSeconds(0.2);
  EXPECT_EQ(model.undoStack()->count(), count);
  model.pause();
  model.playStages({{aboutZ(45.0), std::nullopt}, {aboutZ(60.0), std::nullopt}}, 0.5);
  for (int i = 0; i < 20; ++i) model.advanceClock(0.1);
  EXPECT_EQ(model.undoStack()->count(), count);

  model.play();
  ASSERT_TRUE(model.isPlaying());
  model.undoStack()->undo();  // the keyframes go: the animation must stop, not run on
  EXPECT_FALSE(model.isPlaying());
  EXPECT_TRUE(model.keyframes().empty());
}

TEST(Undo, RestoreClearsTheHistory) {
  RotationModel model;
  model.setRotation(aboutZ(40.0));
  model.addKeyframe();
  ASSERT_EQ(model.undoStack()->count(), 2);
  RotationModel::Snapshot s = model.snapshot();
  s.rotation = aboutZ(70.0);
  s.euler_angles_rad = s.rotation.euler(s.sequence).angles_rad;
  model.restore(s);
  EXPECT_EQ(model.undoStack()->count(), 0);
  EXPECT_FALSE(model.undoStack()->canUndo());
}

TEST(Undo, KeyframesModifiedFollowsUndoOfEditsAndLoads) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  RotationModel model;
  KeyframePanel panel(&model);
  panel.setUnsavedPrompt([](const QString&) { return KeyframePanel::UnsavedChoice::Discard; });
  const Rotation a = aboutZ(10.0), b = aboutZ(20.0), c = aboutZ(30.0), d = aboutZ(40.0);
  model.setKeyframes({a, b});
  const QString first = dir.filePath(QStringLiteral("first.json"));
  ASSERT_TRUE(panel.saveTo(first));
  EXPECT_FALSE(model.keyframesModified());
  model.insertKeyframe(2, c);
  EXPECT_TRUE(model.keyframesModified());
  model.undoStack()->undo();
  EXPECT_FALSE(model.keyframesModified());  // back to what the file holds

  // A second file, then its load undone: the first file's keys, unmodified.
  model.setKeyframes({c, d});
  const QString second = dir.filePath(QStringLiteral("second.json"));
  ASSERT_TRUE(panel.saveTo(second));
  model.undoStack()->undo();  // the {c, d} keys go, the file name stays the document's name
  expectSameKeys(model.keyframes(), {a, b});
  EXPECT_TRUE(model.keyframesModified());  // {a, b} is not what second.json holds
  ASSERT_TRUE(panel.saveTo(first));
  const int index = model.undoStack()->index();
  ASSERT_TRUE(panel.loadFrom(second));
  EXPECT_EQ(model.undoStack()->index(), index + 1);  // the load is one step
  EXPECT_EQ(model.undoStack()->undoText(), QStringLiteral("Load keyframes"));
  expectSameKeys(model.keyframes(), {c, d});
  model.undoStack()->undo();
  expectSameKeys(model.keyframes(), {a, b});
  EXPECT_EQ(QString::fromStdString(model.keyframeFilePath()), QFileInfo(first).absoluteFilePath());
  EXPECT_FALSE(model.keyframesModified());
}

class UndoWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    window_ = test::showWindow(&model_, QSize(1400, 900));
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    window_->activateWindow();
    ASSERT_TRUE(waitUntil([this] { return QApplication::activeWindow() == window_.get(); }));
  }

  RotationModel model_;
  std::unique_ptr<MainWindow> window_;
};

TEST_F(UndoWindow, CtrlZWithFocusOnAPaneUndoesAndCtrlShiftZRedoes) {
  const Rotation before = aboutZ(25.0);
  model_.setRotation(before);
  const Rotation after = Rotation::fromAxisAngle(Vec3(0.0, 1.0, 0.0), degToRad(60.0));
  model_.setRotation(after);
  auto* undo = window_->findChild<QAction*>(QStringLiteral("undoAction"));
  ASSERT_NE(undo, nullptr);
  EXPECT_TRUE(undo->text().contains(QStringLiteral("Set rotation"))) << undo->text().toStdString();

  QWidget* pane = window_->pane(Pane::Aircraft)->view();
  pane->setFocus();
  ASSERT_TRUE(waitUntil([&] { return QApplication::focusWidget() == pane; }));
  QTest::keyClick(pane, Qt::Key_Z, Qt::ControlModifier);
  expectSameQuaternion(model_.rotation().quaternion(), before.quaternion());
  QTest::keyClick(pane, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  expectSameQuaternion(model_.rotation().quaternion(), after.quaternion());
}

TEST_F(UndoWindow, CtrlZInAnEulerSpinBoxUndoesTheModel) {
  const EulerAnglesRad before = model_.eulerAnglesRad();
  QDoubleSpinBox* box = window_->eulerEditor()->spinBox(1);
  box->setFocus();
  ASSERT_TRUE(waitUntil([&] {
    QWidget* focus = QApplication::focusWidget();
    return focus == box || (focus != nullptr && box->isAncestorOf(focus));
  }));
  box->setValue(42.0);  // as the arrows or Enter commit it
  ASSERT_NE(model_.eulerAnglesRad(), before);
  QTest::keyClick(QApplication::focusWidget(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(model_.eulerAnglesRad(), before);
}

}  // namespace
}  // namespace rotlab::ui
