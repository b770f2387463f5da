#pragma once
// StudiedMatrixScene (the O(n)/SO(n) step): the aircraft turned by the current rotation R
// beside the same aircraft mapped by the matrix under study M (lesson key `matrix:`,
// ViewState::studied_matrix). With det M = -1 the right one is the mirror image - left and right wing (red
// and green lights) swapped, its axes a left-handed frame - which no rotation can produce;
// a non-orthogonal M (the lerped matrix of eq. (39)) shows a squashed, sheared aircraft.
// VTK only in the .cpp.

#include <rotlab/ui/scene.hpp>

#include <rotlab/rotlab.hpp>

#include <memory>

namespace rotlab::ui {

class StudiedMatrixScene final : public Scene {
 public:
  StudiedMatrixScene();
  ~StudiedMatrixScene() override;
  vtkRenderer* renderer() const override;
  void update(const ViewState& state) override;
  std::string title() const override { return "Matrix under study"; }
  void resetCamera() override;
  bool acceptsManipulation() const override { return false; }  // R and M side by side: orbit only

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rotlab::ui
