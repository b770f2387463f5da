#include "editor_support.hpp"

#include "history/edit_menu.hpp"

#include <rotlab/ui/hidden_answer.hpp>

#include <QSignalBlocker>

namespace rotlab::ui {

void markInvalid(QWidget* field, const QString& message, const QString& normal_tooltip) {
  if (message.isEmpty()) {
    field->setStyleSheet(QString());
    field->setToolTip(normal_tooltip);
    field->setProperty("invalid", false);
  } else {
    field->setStyleSheet(QStringLiteral("background-color: #ffc8c8;"));
    field->setToolTip(message);
    field->setProperty("invalid", true);
  }
}

QDoubleSpinBox* makeDegreeSpinBox(double min_deg, double max_deg, QWidget* parent) {
  auto* box = new HideableSpinBox(parent);
  box->setRange(min_deg, max_deg);
  box->setDecimals(3);
  box->setSingleStep(1.0);
  box->setSuffix(QStringLiteral("\u00b0"));
  box->setKeyboardTracking(false);  // commit on Enter / focus out / arrows, not on each digit
  box->setAccelerated(true);
  passUndoKeysToWindow(box);  // Ctrl+Z undoes the last edit, not the box's text
  return box;
}

QDoubleSpinBox* makeComponentSpinBox(double min, double max, int decimals, QWidget* parent) {
  auto* box = new HideableSpinBox(parent);
  box->setRange(min, max);
  box->setDecimals(decimals);
  box->setSingleStep(0.05);
  box->setKeyboardTracking(false);
  passUndoKeysToWindow(box);
  return box;
}

void setSilently(QDoubleSpinBox* box, double value) {
  const QSignalBlocker blocker(box);
  box->setValue(value);
}

void HideableSpinBox::setValueHidden(bool hidden) {
  if (hidden == hidden_) return;
  hidden_ = hidden;
  setReadOnly(hidden);
  setButtonSymbols(hidden ? QAbstractSpinBox::NoButtons : QAbstractSpinBox::UpDownArrows);
  setValue(value());  // shows the text again (QAbstractSpinBox updates it on every setValue)
}

QString HideableSpinBox::textFromValue(double value) const {
  return hidden_ ? QString::fromLatin1(kHiddenNumber) : QDoubleSpinBox::textFromValue(value);
}

void setValueHidden(QDoubleSpinBox* box, bool hidden) {
  if (auto* hideable = dynamic_cast<HideableSpinBox*>(box)) {
    const QSignalBlocker blocker(box);
    hideable->setValueHidden(hidden);
  }
}

QString hiddenNoteText() { return QStringLiteral("%1: %2").arg(QLatin1String(kHiddenNumber), QLatin1String(kHiddenNote)); }

}  // namespace rotlab::ui
