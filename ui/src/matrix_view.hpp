#pragma once
// MatrixView: the current rotation matrix R (v' = R v, column vectors), live, with its
// determinant and orthogonality error ||R^T R - I||_F (eq. (1)-(2)): 1 and ~1e-16 for a rotation.

#include <QWidget>

#include <array>

class QLabel;

namespace rotlab::ui {

class RotationModel;

class MatrixView : public QWidget {
  Q_OBJECT

 public:
  explicit MatrixView(RotationModel* model, QWidget* parent = nullptr);
  /// Entry R_{row,col}, 0-based, as shown.
  QLabel* entryLabel(int row, int col) const { return entries_[static_cast<std::size_t>(3 * row + col)]; }
  QLabel* determinantLabel() const { return det_; }

 private:
  void refresh();

  RotationModel* model_;
  std::array<QLabel*, 9> entries_{};
  QLabel* det_;
  QLabel* orthogonality_;
  QLabel* note_;  // kHiddenNote while the matrix is a posed exercise's answer
};

}  // namespace rotlab::ui
