#pragma once
// The 3D labels of a scene (makeLabel: a text anchored at a world point, drawn in 2D) and
// their placement. VTK only; no Qt.
//
// A label's position is a chain of three VTK coordinates: its own (display, always 0, 0)
// refers to an offset (display pixels, set by LabelLayout), which refers to the anchor
// (world, set by setLabelPosition). VTK re-rasterizes a vtkTextActor's text whenever the
// actor counts as modified, and moving its own position coordinate counts; the referenced
// coordinates do not, so a label that only moves keeps its texture.

#include <rotlab/rotlab.hpp>

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <array>
#include <utility>
#include <vector>

class vtkCoordinate;
class vtkRenderer;
class vtkTextActor;

namespace rotlab::ui::detail {

/// The anchor (world) and offset (display pixels) coordinates of a label made by makeLabel;
/// nullptr for any other text actor.
vtkCoordinate* labelAnchor(vtkTextActor* label);
vtkCoordinate* labelOffset(vtkTextActor* label);

/// Keeps the labels of one renderer from overlapping each other and the renderer's other
/// texts (captions), at the start of every render: the captions first (nearest its edge
/// first; one that overlaps a caption placed before it moves away from its edge, up or down,
/// just clear of it), then
/// the labels, nearest to the camera first, each at its anchor if its box is free, otherwise
/// moved by the smallest shift (at most about two lines up or down and one label width
/// sideways) that frees it and keeps it inside the viewport. A label with no free place
/// within that reach is the one behind: it is moved out of the viewport for that frame.
class LabelLayout {
 public:
  explicit LabelLayout(vtkRenderer* renderer);
  ~LabelLayout();
  LabelLayout(const LabelLayout&) = delete;
  LabelLayout& operator=(const LabelLayout&) = delete;

  /// Places the labels now (also run at the start of every render); does nothing when
  /// nothing it reads changed since the last placement.
  void apply();

 private:
  struct Inputs {
    std::array<int, 4> viewport{};  // origin x, y, width, height (display pixels)
    unsigned long texts = 0;
    vtkMTimeType mtime = 0;  // the newest of the camera, window, texts and anchors
    bool operator==(const Inputs&) const = default;
  };
  Inputs inputs() const;
  void place();

  vtkRenderer* renderer_;
  unsigned long tag_ = 0;
  Inputs placed_for_;
  // Each caption's own position (normalized viewport), where it returns once nothing is in
  // its way, and the y it was last given here.
  struct CaptionHome {
    vtkSmartPointer<vtkTextActor> text;
    std::array<double, 2> position;
    double placed_y;
  };
  std::vector<CaptionHome> caption_homes_;
};

}  // namespace rotlab::ui::detail
