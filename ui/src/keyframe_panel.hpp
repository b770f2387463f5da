#pragma once
// KeyframePanel: the animation of the lecture's motivation (keyframing). Keys: add the current
// rotation, edit (double-click: text form; "Replace" takes the current rotation), delete,
// reorder; the interpolation method or "compare all" (traces on the sphere); play/pause, loop,
// a scrubbable timeline and the speed; save and load keyframe JSON files.
//
// No lost work: the panel shows which file the keys came from and whether they
// differ from it; before they are replaced (Load, Demo, Clear) or the window closes it asks
// "Save changes to the keyframes?" (Save / Discard / Cancel). The question is not asked when
// the keys equal their file or there are none.

#include <QWidget>

#include <functional>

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
  /// Both return whether a file was written / read (false: cancelled or failed).
  bool saveWithDialog();
  bool loadWithDialog();
  /// Without dialogs; report problems on the status bar and return false.
  bool saveTo(const QString& path);
  bool loadFrom(const QString& path);
  /// A small demonstration animation (identity -> 90 deg about z -> 120 deg about (1,1,0)...).
  /// Asks first about unsaved keyframes.
  void loadDemo();
  /// Removes every keyframe (asks first about unsaved ones).
  void clearWithPrompt();

  enum class UnsavedChoice { Save, Discard, Cancel };
  /// Answers the unsaved-keyframes question instead of the message box (tests); an empty
  /// function brings the message box back. The argument is the question's detail text.
  using UnsavedPrompt = std::function<UnsavedChoice(const QString& detail)>;
  void setUnsavedPrompt(UnsavedPrompt prompt) { prompt_ = std::move(prompt); }
  /// Before the keyframes are replaced or the window closes. When they differ from their
  /// file, asks "Save changes to the keyframes?": Save writes them (to their file, or asks
  /// where), Discard puts the file's keys back (so the session saved next holds those).
  /// Returns whether the caller may go on: false for Cancel or a save that did not happen.
  bool confirmUnsavedKeyframes();

 signals:
  void statusMessage(const QString& message);

 private:
  void refresh();
  void editKey(int row);
  int selectedRow() const;

  RotationModel* model_;
  UnsavedPrompt prompt_;
  QLabel* file_label_;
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
