#pragma once
// PresetsPanel: one button per preset of the lecture (identity, 80 deg about (1,1,1), gimbal
// lock, camera head/pitch/roll of eq. (7), aircraft yaw/pitch/roll of figure 3).

#include <QWidget>

namespace rotlab::ui {

class RotationModel;

class PresetsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PresetsPanel(RotationModel* model, QWidget* parent = nullptr);
};

}  // namespace rotlab::ui
