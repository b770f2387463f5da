#pragma once
// AxisAngleEditor: Euler's rotation theorem as numbers: an axis (any non-zero vector, it is
// normalized) and an angle in degrees (eq. (11)-(15), 34). A zero axis is refused and marked.

#include <QWidget>

#include <array>

class QDoubleSpinBox;
class QLabel;

namespace rotlab::ui {

class RotationModel;

class AxisAngleEditor : public QWidget {
  Q_OBJECT

 public:
  explicit AxisAngleEditor(RotationModel* model, QWidget* parent = nullptr);

  QDoubleSpinBox* axisBox(int index) const { return axis_[static_cast<std::size_t>(index)]; }
  QDoubleSpinBox* angleBox() const { return angle_; }
  QLabel* messageLabel() const { return message_; }

 signals:
  void statusMessage(const QString& message);

 private:
  void refresh();
  void commit();

  RotationModel* model_;
  std::array<QDoubleSpinBox*, 3> axis_{};
  QDoubleSpinBox* angle_;
  QLabel* message_;
  bool committing_ = false;  // our own edit: keep the fields as typed
};

}  // namespace rotlab::ui
