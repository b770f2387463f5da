#include "quaternion_editor.hpp"
#include "refresh_throttle.hpp"

#include "editor_support.hpp"
#include "history/gesture_bracket.hpp"
#include <rotlab/ui/rotation_model.hpp>

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>

#include <cmath>

namespace rotlab::ui {

namespace {
const char* const kTips[] = {"scalar part q_s = cos(angle/2)", "vector part q_x = sin(angle/2) axis_x",
                             "vector part q_y = sin(angle/2) axis_y", "vector part q_z = sin(angle/2) axis_z"};
}  // namespace

QuaternionEditor::QuaternionEditor(RotationModel* model, QWidget* parent) : QWidget(parent), model_(model) {
  auto* grid = new QGridLayout(this);
  static const char* const kNames[] = {"w", "x", "y", "z"};
  for (int i = 0; i < 4; ++i) {
    auto*& box = boxes_[static_cast<std::size_t>(i)];
    box = makeComponentSpinBox(-1000.0, 1000.0, 5, this);
    box->setPrefix(QStringLiteral("%1 ").arg(QString::fromLatin1(kNames[i])));
    box->setToolTip(tr(kTips[i]));
    grid->addWidget(box, i / 2, i % 2);
    connect(box, &QDoubleSpinBox::valueChanged, this, &QuaternionEditor::commit);
    GestureBracket::install(box, model_, tr("Set quaternion"));  // a held arrow is one undo step
  }
  norm_ = new QLabel(this);
  grid->addWidget(norm_, 2, 0);
  normalize_ = new QPushButton(tr("Normalize"), this);
  normalize_->setToolTip(tr("Show the unit quaternion (canonical sign, w \u2265 0) of this rotation"));
  grid->addWidget(normalize_, 2, 1);
  message_ = new QLabel(this);
  message_->setWordWrap(true);
  grid->addWidget(message_, 3, 0, 1, 2);
  connect(normalize_, &QPushButton::clicked, this, [this] {
    committing_ = false;
    refresh();
  });
  connect(model_, &RotationModel::changed, throttledRefresh(model_, this, [this] { refresh(); }), &RefreshThrottle::request);
  refresh();
}

void QuaternionEditor::showNorm() {
  double sum = 0.0;
  for (auto* box : boxes_) sum += box->value() * box->value();
  norm_->setText(model_->hidesNumbers(RotationForm::Quaternion) ? tr("|q| = %1").arg(QLatin1String(kHiddenNumber))
                                                                 : tr("|q| = %1").arg(std::sqrt(sum), 0, 'f', 5));
}

void QuaternionEditor::refresh() {
  if (committing_) return;
  const Quaternion& q = model_->rotation().quaternion();
  const double values[] = {q.w, q.x, q.y, q.z};
  const bool hide = model_->hidesNumbers(RotationForm::Quaternion);
  for (std::size_t i = 0; i < 4; ++i) {
    setValueHidden(boxes_[i], hide);
    setSilently(boxes_[i], values[i]);
    markInvalid(boxes_[i], {}, tr(kTips[i]));
  }
  normalize_->setEnabled(!hide);
  message_->setText(hide ? hiddenNoteText() : QString());
  showNorm();
}

void QuaternionEditor::commit() {
  const Quaternion q = Quaternion::fromWxyz(boxes_[0]->value(), boxes_[1]->value(), boxes_[2]->value(), boxes_[3]->value());
  committing_ = true;
  try {
    model_->setQuaternion(q);
    for (std::size_t i = 0; i < 4; ++i) markInvalid(boxes_[i], {}, tr(kTips[i]));
    message_->clear();
  } catch (const InputError& e) {
    const QString message = tr("Refused: %1").arg(QString::fromStdString(e.what()));
    for (auto* box : boxes_) markInvalid(box, message);
    message_->setText(QStringLiteral("<span style='color:#c00000'>%1</span>").arg(message.toHtmlEscaped()));
    emit statusMessage(message);
  }
  committing_ = false;
  showNorm();
}

}  // namespace rotlab::ui
