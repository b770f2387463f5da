#include "matrix_view.hpp"
#include "refresh_throttle.hpp"

#include "editor_support.hpp"
#include <rotlab/ui/rotation_model.hpp>

#include <QFontDatabase>
#include <QGridLayout>
#include <QLabel>

namespace rotlab::ui {

MatrixView::MatrixView(RotationModel* model, QWidget* parent) : QWidget(parent), model_(model) {
  auto* grid = new QGridLayout(this);
  const QFont mono = QFontDatabase::systemFont(QFontDatabase::FixedFont);
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      auto* label = new QLabel(this);
      label->setFont(mono);
      label->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
      label->setTextInteractionFlags(Qt::TextSelectableByMouse);
      label->setToolTip(tr("R%1%2: row %1, column %2. Column %2 is the image of the %3 axis.")
                            .arg(row + 1)
                            .arg(col + 1)
                            .arg(QChar("xyz"[col])));
      entries_[static_cast<std::size_t>(3 * row + col)] = label;
      grid->addWidget(label, row, col);
    }
  }
  det_ = new QLabel(this);
  det_->setToolTip(tr("det R: +1 for a rotation, -1 for a reflection (eq. (2))"));
  orthogonality_ = new QLabel(this);
  orthogonality_->setToolTip(tr("||R\u1d40R - I|| (Frobenius): 0 exactly for an orthogonal matrix (eq. (1))"));
  grid->addWidget(det_, 3, 0, 1, 3);
  grid->addWidget(orthogonality_, 4, 0, 1, 3);
  note_ = new QLabel(this);
  note_->setWordWrap(true);
  grid->addWidget(note_, 5, 0, 1, 3);
  connect(model_, &RotationModel::changed, throttledRefresh(model_, this, [this] { refresh(); }), &RefreshThrottle::request);
  refresh();
}

void MatrixView::refresh() {
  const Mat3 r = model_->rotation().matrix();
  const bool hide = model_->hidesNumbers(RotationForm::Matrix);
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col)
      entries_[static_cast<std::size_t>(3 * row + col)]->setText(
          hide ? QString::fromLatin1(kHiddenNumber) : QString::fromStdString(formatNumberFixed(at(r, row, col), 5)));
  note_->setText(hiddenNoteText());
  note_->setVisible(hide);
  const MatrixClassification c = classifyMatrix(r);
  det_->setText(tr("det R = %1").arg(QString::fromStdString(formatNumberFixed(c.determinant, 12))));
  orthogonality_->setText(tr("orthogonality error ||R\u1d40R \u2212 I|| = %1").arg(c.orthogonality_error, 0, 'e', 2));
}

}  // namespace rotlab::ui
