#include "presets_panel.hpp"

#include <rotlab/ui/rotation_model.hpp>

#include <QPushButton>
#include <QVBoxLayout>

namespace rotlab::ui {

PresetsPanel::PresetsPanel(RotationModel* model, QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  for (Preset preset : kAllPresets) {
    auto* button = new QPushButton(QString::fromStdString(presetName(preset)), this);
    button->setObjectName(QStringLiteral("preset%1").arg(static_cast<int>(preset)));
    connect(button, &QPushButton::clicked, model, [model, preset] { model->applyPreset(preset); });
    layout->addWidget(button);
  }
  layout->addStretch(1);
}

}  // namespace rotlab::ui
