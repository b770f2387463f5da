#pragma once
// PaneWidget: one VTK pane of the explorer - a VtkOpenGLWidget showing one Scene, observing
// the model. It owns its scene; on every model change it hands the scene a fresh ViewState
// and schedules a repaint if the picture changed (Qt coalesces repaints). While a mouse
// button is held in another pane, it follows at a shared pace instead.
//
// Mouse: an event filter on the view routes a left press (without Alt) to the pane's
// Manipulator (ui/src/manipulation/manipulator.hpp) when there is one; a press it grabs,
// and every move and the release after it, go to the manipulator, whose edits are applied
// through the model's setters. Everything else reaches VTK's camera style unchanged.
// beginDrag() and endDrag() bracket one gesture.

#include <rotlab/ui/scene.hpp>

#include <QWidget>

#include <memory>

namespace rotlab::ui {

class Manipulator;
class PaneHint;
class RotationModel;
class VtkOpenGLWidget;

class PaneWidget : public QWidget {
  Q_OBJECT

 public:
  PaneWidget(Pane kind, std::unique_ptr<Scene> scene, RotationModel* model, QWidget* parent = nullptr);
  ~PaneWidget() override;

  Pane kind() const { return kind_; }
  Scene& scene() const { return *scene_; }
  VtkOpenGLWidget* view() const { return view_; }
  QString title() const;

  /// The pane as shown (the widget's framebuffer), e.g. for tests and window exports.
  QImage grabImage();
  /// Back to the scene's default camera.
  void resetCamera();
  /// The pane's hint line (what a drag does here), shown by default; exports never carry it.
  void setHintVisible(bool visible);
  bool hintVisible() const;

 protected:
  void showEvent(QShowEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void refresh();
  void showState(const ViewState& state);

  Pane kind_;
  std::unique_ptr<Scene> scene_;
  RotationModel* model_;
  VtkOpenGLWidget* view_;
  bool stale_ = false;  // the model changed while the pane was hidden

  // The one event filter on view_: watchButtons() notes a held button for the pacing, then
  // routeMouse() gives the manipulator what it grabs.
  void watchButtons(const QEvent* event);
  bool routeMouse(QEvent* event);
  void beginDrag();
  void endDrag();
  std::unique_ptr<Manipulator> manipulator_;  // nullptr: the pane only orbits
  std::unique_ptr<PaneHint> hint_;
  bool dragging_ = false;
  // Repaint policy (refresh()): a pane repaints only when its picture changed; while a mouse
  // button is held in another pane it follows at a shared pace (about 22 frames a second).
  void onPaceTick();
  void repaintIfChanged();
  bool paced_pending_ = false;      // a change waits for the next pacing tick
  unsigned long long shown_mtime_ = 0;  // pictureMTime() when the last repaint was scheduled or drawn
};

}  // namespace rotlab::ui
