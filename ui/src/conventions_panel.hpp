#pragma once
// ConventionsPanel: the current rotation as code for another tool (SciPy, MATLAB, Eigen, GLM,
// three.js, Unity, Godot, Blender, ROS) in the same or the tool's native frame, with a Copy
// button; and the convention detective: which reading of three angles gives the current
// rotation (lib/tools). Read-only on the model.

#include <QWidget>

class QComboBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;

namespace rotlab::ui {

class RotationModel;

class ConventionsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ConventionsPanel(RotationModel* model, QWidget* parent = nullptr);

 signals:
  void statusMessage(const QString& message);

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  void refreshSnippet();
  void identify();
  void copySnippet();

  RotationModel* model_;
  QComboBox* tool_;
  QComboBox* frame_;
  QLabel* summary_;
  QPlainTextEdit* code_;
  QPushButton* copy_;
  QLineEdit* angles_;
  QLabel* readings_;
};

}  // namespace rotlab::ui
