#pragma once
// Small helpers shared by the editors: marking a field invalid (red, with the message as its
// tooltip) and building the spin boxes the editors use.

#include <QDoubleSpinBox>
#include <QString>
#include <QWidget>

namespace rotlab::ui {

/// Marks `field` as holding invalid input: red background and `message` as tooltip. An empty
/// message clears the mark and restores `normal_tooltip`.
void markInvalid(QWidget* field, const QString& message, const QString& normal_tooltip = {});

/// A spin box for degrees with the given range, 0.1 deg steps, 3 decimals and a degree suffix.
/// Ctrl+Z in these boxes is the window's undo (passUndoKeysToWindow).
QDoubleSpinBox* makeDegreeSpinBox(double min_deg, double max_deg, QWidget* parent);
/// A spin box for a plain number (vector or quaternion component).
QDoubleSpinBox* makeComponentSpinBox(double min, double max, int decimals, QWidget* parent);

/// Sets a spin box's value without emitting valueChanged (used when showing the model).
void setSilently(QDoubleSpinBox* box, double value);

/// The editors' spin box: it can show kHiddenNumber instead of its value (a posed exercise's
/// answer, RotationModel::hidesNumbers), read-only then, keeping its prefix and suffix.
class HideableSpinBox : public QDoubleSpinBox {
 public:
  using QDoubleSpinBox::QDoubleSpinBox;
  void setValueHidden(bool hidden);
  bool isValueHidden() const { return hidden_; }

 protected:
  QString textFromValue(double value) const override;

 private:
  bool hidden_ = false;
};

/// Shows or hides the value of a spin box the make...SpinBox functions made (any other: no-op).
void setValueHidden(QDoubleSpinBox* box, bool hidden);
/// The note beside hidden numbers (kHiddenNote), e.g. "?: hidden until you check your answer".
QString hiddenNoteText();

}  // namespace rotlab::ui
