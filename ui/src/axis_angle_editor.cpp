#include "axis_angle_editor.hpp"
#include "refresh_throttle.hpp"

#include "editor_support.hpp"
#include "history/gesture_bracket.hpp"
#include <rotlab/ui/rotation_model.hpp>

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>

namespace rotlab::ui {

AxisAngleEditor::AxisAngleEditor(RotationModel* model, QWidget* parent) : QWidget(parent), model_(model) {
  auto* form = new QFormLayout(this);
  auto* axis_row = new QHBoxLayout();
  static const char* const kNames[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    auto*& box = axis_[static_cast<std::size_t>(i)];
    box = makeComponentSpinBox(-1000.0, 1000.0, 4, this);
    box->setPrefix(QStringLiteral("%1 ").arg(QString::fromLatin1(kNames[i])));
    box->setToolTip(tr("Rotation axis (normalized for you; must not be zero)"));
    axis_row->addWidget(box);
    connect(box, &QDoubleSpinBox::valueChanged, this, &AxisAngleEditor::commit);
    GestureBracket::install(box, model_, tr("Set axis-angle"));  // a held arrow is one undo step
  }
  form->addRow(tr("Axis"), axis_row);
  angle_ = makeDegreeSpinBox(-360.0, 360.0, this);
  angle_->setToolTip(tr("Angle about the axis, right-hand rule (degrees)"));
  connect(angle_, &QDoubleSpinBox::valueChanged, this, &AxisAngleEditor::commit);
  GestureBracket::install(angle_, model_, tr("Set axis-angle"));
  form->addRow(tr("Angle"), angle_);
  message_ = new QLabel(this);
  message_->setWordWrap(true);
  form->addRow(message_);
  connect(model_, &RotationModel::changed, throttledRefresh(model_, this, [this] { refresh(); }), &RefreshThrottle::request);
  refresh();
}

void AxisAngleEditor::refresh() {
  if (committing_) return;
  const AxisAngle aa = model_->rotation().axisAngle();
  const bool hide = model_->hidesNumbers(RotationForm::AxisAngle);
  setValueHidden(angle_, hide);
  for (int i = 0; i < 3; ++i) {
    auto* box = axis_[static_cast<std::size_t>(i)];
    setValueHidden(box, hide);
    setSilently(box, aa.axis[i]);
    markInvalid(box, {}, tr("Rotation axis (normalized for you; must not be zero)"));
  }
  setSilently(angle_, radToDeg(aa.angle_rad));
  message_->setText(hide ? hiddenNoteText() : QString());
}

void AxisAngleEditor::commit() {
  const Vec3 axis(axis_[0]->value(), axis_[1]->value(), axis_[2]->value());
  committing_ = true;
  try {
    model_->setAxisAngle(axis, degToRad(angle_->value()));
    for (auto* box : axis_) markInvalid(box, {}, tr("Rotation axis (normalized for you; must not be zero)"));
    message_->clear();
  } catch (const InputError& e) {
    const QString message = tr("Axis refused: %1").arg(QString::fromStdString(e.what()));
    for (auto* box : axis_) markInvalid(box, message);
    message_->setText(QStringLiteral("<span style='color:#c00000'>%1</span>").arg(message.toHtmlEscaped()));
    emit statusMessage(message);
  }
  committing_ = false;
}

}  // namespace rotlab::ui
