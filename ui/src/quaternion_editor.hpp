#pragma once
// QuaternionEditor: (w, x, y, z), scalar first (eq. (16)). Any non-zero quaternion is accepted
// and stands for the rotation of its normalization (eq. (34)); "Normalize" shows that unit
// quaternion. The zero quaternion is refused and marked.

#include <QWidget>

#include <array>

class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace rotlab::ui {

class RotationModel;

class QuaternionEditor : public QWidget {
  Q_OBJECT

 public:
  explicit QuaternionEditor(RotationModel* model, QWidget* parent = nullptr);

  /// 0 = w, 1 = x, 2 = y, 3 = z.
  QDoubleSpinBox* componentBox(int index) const { return boxes_[static_cast<std::size_t>(index)]; }
  QPushButton* normalizeButton() const { return normalize_; }
  QLabel* messageLabel() const { return message_; }

 signals:
  void statusMessage(const QString& message);

 private:
  void refresh();
  void commit();
  void showNorm();

  RotationModel* model_;
  std::array<QDoubleSpinBox*, 4> boxes_{};
  QPushButton* normalize_;
  QLabel* norm_;
  QLabel* message_;
  bool committing_ = false;
};

}  // namespace rotlab::ui
