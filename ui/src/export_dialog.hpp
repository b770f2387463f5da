#pragma once
// ExportDialog: File > Export (Ctrl+E). Chooses what (a pane, all four panes, the whole
// window), the format (PNG, SVG, PDF, PNG frame sequence, Ogg Theora video), the size and
// scale (1x, 2x, 4x for slides), a transparent background, frames and frame rate, the file.

#include "exporter.hpp"

#include <QDialog>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QSpinBox;

namespace rotlab::ui {

class ExportDialog : public QDialog {
  Q_OBJECT

 public:
  /// `pane_sizes` gives each pane's on-screen size, used as the default picture size.
  ExportDialog(QSize window_size, std::vector<std::pair<Pane, QSize>> pane_sizes, bool has_animation,
               QWidget* parent = nullptr);
  ExportRequest request() const;

 private:
  void updateEnabled();
  void browse();
  void fitSizeToTarget();

  QSize window_size_;
  std::vector<std::pair<Pane, QSize>> pane_sizes_;
  bool has_animation_;
  QComboBox* target_;
  QComboBox* format_;
  QSpinBox* width_;
  QSpinBox* height_;
  QComboBox* scale_;
  QCheckBox* transparent_;
  QCheckBox* print_theme_;
  QSpinBox* frames_;
  QDoubleSpinBox* fps_;
  QLineEdit* path_;
};

}  // namespace rotlab::ui
