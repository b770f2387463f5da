#pragma once
// TextInput: one line taking the library's text form ("axis-angle 1,1,1 80", "quat w,x,y,z",
// "euler ZXZ a,b,c", "matrix r11,...,r33", "rotvec x,y,z", "identity"; degrees unless "rad").
// Invalid text stays in the line, marked red, with the library's message as tooltip and on
// the status bar; the model is not touched.

#include <QWidget>

class QComboBox;
class QLineEdit;
class QLabel;

namespace rotlab::ui {

class RotationModel;

class TextInput : public QWidget {
  Q_OBJECT

 public:
  explicit TextInput(RotationModel* model, QWidget* parent = nullptr);
  QLineEdit* lineEdit() const { return line_; }
  QLabel* messageLabel() const { return message_; }
  /// Parses the line and applies it; false (and marked) when refused.
  bool apply();

 signals:
  void statusMessage(const QString& message);

 private:
  void showCurrent();  // writes the current rotation into the line in the chosen form
  void refreshEcho();

  RotationModel* model_;
  QLineEdit* line_;
  QComboBox* form_;
  QLabel* echo_;
  QLabel* message_;
};

}  // namespace rotlab::ui
