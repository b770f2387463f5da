#pragma once
// The pane's hint line: a small text in the bottom right corner of a scene's main renderer
// (bottom left when the scene has inset renderers, which sit bottom right) saying what a drag
// does there; it costs no layout space. No VTK in this header.

#include <rotlab/ui/scene.hpp>

#include <memory>
#include <string>

namespace rotlab::ui {

class PaneHint {
 public:
  /// Adds the hint to scene.renderer() (the scene must outlive the hint).
  PaneHint(Scene& scene, const std::string& text);
  ~PaneHint();
  PaneHint(const PaneHint&) = delete;
  PaneHint& operator=(const PaneHint&) = delete;
  std::string text() const;
  void setVisible(bool visible);
  bool isVisible() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rotlab::ui
