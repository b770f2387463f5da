#pragma once
// KeyframePanel: the animation of the lecture's motivation (keyframing). Keys: add the current
// rotation, edit (double-click: text form; "Replace" takes the current rotation), delete,
// reorder; the interpolation method or "compare all" (traces on the sphere); play/pause, loop,
// a scrubbable timeline and the speed; save and load keyframe JSON files.

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QPushButton;
class QSlider;

namespace rotlab::ui {

class RotationModel;

class KeyframePanel : public QWidget {
  Q_OBJECT

 public:
  explicit KeyframePanel(RotationModel* model, QWidget* parent = nullptr);

  QListWidget* list() const { return list_; }
  QSlider* timeline() const { return timeline_; }
  QComboBox* methodBox() const { return method_; }
  QPushButton* playButton() const { return play_; }

  /// File dialogs (also used by the main window's File menu).
  void saveWithDialog();
  void loadWithDialog();
  /// Without dialogs; report problems on the status bar and return false.
  bool saveTo(const QString& path);
  bool loadFrom(const QString& path);
  /// A small demonstration animation (identity -> 90 deg about z -> 120 deg about (1,1,0)...).
  void loadDemo();

 signals:
  void statusMessage(const QString& message);

 private:
  void refresh();
  void editKey(int row);
  int selectedRow() const;

  RotationModel* model_;
  QListWidget* list_;
  QPushButton* add_;
  QPushButton* replace_;
  QPushButton* remove_;
  QPushButton* up_;
  QPushButton* down_;
  QComboBox* method_;
  QCheckBox* compare_all_;
  QComboBox* traced_axis_;
  QPushButton* play_;
  QCheckBox* loop_;
  QSlider* timeline_;
  QLabel* time_label_;
  QDoubleSpinBox* speed_;
};

}  // namespace rotlab::ui
