#include "text_input.hpp"
#include "refresh_throttle.hpp"

#include "editor_support.hpp"
#include <rotlab/ui/rotation_model.hpp>

#include <QComboBox>
#include <QFontDatabase>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>

namespace rotlab::ui {

namespace {

// The examples are no exercise's answer (the lecture's answers would sit in a tooltip).
const QString kLineTip = QStringLiteral(
    "The text form of a rotation, degrees unless 'rad' ends the line:\n"
    "  axis-angle 1,1,1 80\n  quat 0.8,0.6,0,0   (w first)\n  euler ZXZ 30,45,60\n"
    "  matrix r11,r12,...,r33   (row-major)\n  rotvec x,y,z\n  identity\nPress Enter to apply.");

const RotationForm kForms[] = {RotationForm::AxisAngle, RotationForm::Quaternion, RotationForm::Euler,
                               RotationForm::Matrix, RotationForm::RotationVector};

}  // namespace

TextInput::TextInput(RotationModel* model, QWidget* parent) : QWidget(parent), model_(model) {
  auto* grid = new QGridLayout(this);
  line_ = new QLineEdit(this);
  line_->setPlaceholderText(tr("e.g. axis-angle 1,1,1 80"));
  line_->setToolTip(kLineTip);
  line_->setClearButtonEnabled(true);
  auto* apply_button = new QPushButton(tr("Apply"), this);
  apply_button->setToolTip(tr("Parse the line and make it the current rotation (Enter)"));
  grid->addWidget(line_, 0, 0, 1, 2);
  grid->addWidget(apply_button, 0, 2);

  form_ = new QComboBox(this);
  for (RotationForm form : kForms) form_->addItem(QString::fromStdString(formKeyword(form)));
  form_->setToolTip(tr("Form in which the current rotation is echoed below"));
  auto* copy_button = new QPushButton(tr("Edit current"), this);
  copy_button->setToolTip(tr("Put the current rotation into the line, in the chosen form"));
  grid->addWidget(form_, 1, 0);
  grid->addWidget(copy_button, 1, 1, 1, 2);

  echo_ = new QLabel(this);
  echo_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  echo_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  echo_->setWordWrap(true);
  grid->addWidget(echo_, 2, 0, 1, 3);
  message_ = new QLabel(this);
  message_->setWordWrap(true);
  grid->addWidget(message_, 3, 0, 1, 3);

  connect(line_, &QLineEdit::returnPressed, this, &TextInput::apply);
  connect(apply_button, &QPushButton::clicked, this, &TextInput::apply);
  connect(copy_button, &QPushButton::clicked, this, &TextInput::showCurrent);
  connect(line_, &QLineEdit::textEdited, this, [this] { markInvalid(line_, {}, kLineTip); });
  connect(form_, &QComboBox::currentIndexChanged, this, &TextInput::refreshEcho);
  connect(model_, &RotationModel::changed, throttledRefresh(model_, this, [this] { refreshEcho(); }), &RefreshThrottle::request);
  refreshEcho();
}

bool TextInput::apply() {
  try {
    model_->setFromText(line_->text().toStdString());
  } catch (const InputError& e) {
    const QString message = tr("Not a rotation: %1").arg(QString::fromStdString(e.what()));
    markInvalid(line_, message);
    message_->setText(QStringLiteral("<span style='color:#c00000'>%1</span>").arg(message.toHtmlEscaped()));
    emit statusMessage(message);
    return false;
  }
  markInvalid(line_, {}, kLineTip);
  message_->clear();
  emit statusMessage(tr("Applied: %1").arg(line_->text()));
  return true;
}

void TextInput::showCurrent() {
  const RotationForm form = kForms[std::max(0, form_->currentIndex())];
  FormatOptions options;
  options.precision = 8;
  if (model_->hidesNumbers(form)) {
    line_->clear();  // the form asked for is the answer: the line is for the student's own
    message_->setText(hiddenNoteText());
    return;
  }
  line_->setText(QString::fromStdString(formatRotation(model_->rotation(), form, model_->sequence(), options)));
  markInvalid(line_, {}, kLineTip);
  message_->clear();
}

void TextInput::refreshEcho() {
  const RotationForm form = kForms[std::max(0, form_->currentIndex())];
  FormatOptions options;
  options.precision = 6;
  if (model_->hidesNumbers(form)) {
    echo_->setText(QStringLiteral("%1 %2").arg(QString::fromStdString(formKeyword(form)), hiddenNoteText()));
    return;
  }
  // The note "Edit current" left while the numbers were hidden goes with the hiding.
  if (message_->text() == hiddenNoteText()) message_->clear();
  echo_->setText(QString::fromStdString(formatRotation(model_->rotation(), form, model_->sequence(), options)));
}

}  // namespace rotlab::ui
