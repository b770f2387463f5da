#pragma once
// DockRegistry: the window's docks by what they hold (a pane, an editor, the presets), so code
// asks for "the Euler editor's dock" instead of counting positions. Filled once by the window.

#include <rotlab/views.hpp>

#include <map>
#include <vector>

class QDockWidget;

namespace rotlab::ui {

class DockRegistry {
 public:
  void addPane(Pane pane, QDockWidget* dock) {
    panes_[pane] = dock;
    pane_docks_.push_back(dock);
  }
  void addEditor(Editor editor, QDockWidget* dock) {
    editors_[editor] = dock;
    editor_docks_.push_back(dock);
  }
  /// The presets panel: an editor dock that no lesson names.
  void addPresets(QDockWidget* dock) {
    presets_ = dock;
    editor_docks_.push_back(dock);
  }

  QDockWidget* pane(Pane pane) const { return panes_.at(pane); }
  QDockWidget* editor(Editor editor) const { return editors_.at(editor); }
  QDockWidget* presets() const { return presets_; }
  /// Every pane dock, and every editor dock (the presets included), in the order added.
  const std::vector<QDockWidget*>& paneDocks() const { return pane_docks_; }
  const std::vector<QDockWidget*>& editorDocks() const { return editor_docks_; }

 private:
  std::map<Pane, QDockWidget*> panes_;
  std::map<Editor, QDockWidget*> editors_;
  QDockWidget* presets_ = nullptr;
  std::vector<QDockWidget*> pane_docks_;
  std::vector<QDockWidget*> editor_docks_;
};

}  // namespace rotlab::ui
