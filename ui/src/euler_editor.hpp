#pragma once
// EulerEditor: the sequence selector (all 12 axis sequences, intrinsic or extrinsic) and three
// angle sliders with spin boxes, in degrees. Dragging a slider keeps the other two angles as
// edited (RotationModel::setEulerAnglesRad), so the sliders never jump to the other branch.

#include <QWidget>

#include <array>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSlider;

namespace rotlab::ui {

class RotationModel;

class EulerEditor : public QWidget {
  Q_OBJECT

 public:
  explicit EulerEditor(RotationModel* model, QWidget* parent = nullptr);

  // For tests: the widgets a user touches.
  QComboBox* sequenceBox() const { return sequence_box_; }
  QSlider* slider(int index) const { return sliders_[static_cast<std::size_t>(index)]; }
  QDoubleSpinBox* spinBox(int index) const { return spins_[static_cast<std::size_t>(index)]; }
  QLabel* lockLabel() const { return lock_label_; }

 private:
  void refresh();
  void onSequenceChosen(int index);
  void onSliderMoved(int index, int value_tenth_deg);
  void onSpinChanged(int index, double value_deg);

  RotationModel* model_;
  QComboBox* sequence_box_;
  std::array<QLabel*, 3> names_{};
  std::array<QSlider*, 3> sliders_{};
  std::array<QDoubleSpinBox*, 3> spins_{};
  QLabel* lock_label_;
};

}  // namespace rotlab::ui
