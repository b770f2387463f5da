#include "scenes/label_layout.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkTextProperty.h>
#include <vtkWindow.h>
#include <vtkCoordinate.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace rotlab::ui::detail {
namespace {

// The free space kept between two texts: a fifth of the moving label's height, at least 2 px
// (bold labels with shadows read as one line when closer).
constexpr double kGapPx = 2.0;
constexpr double kGapOfHeight = 0.2;
constexpr double kHiddenOffsetPx = -1e5;  // far outside any viewport

struct Box {
  double x0, x1, y0, y1;  // display pixels
  bool intersects(const Box& o, double gap_px) const {
    return x0 < o.x1 + gap_px && o.x0 < x1 + gap_px && y0 < o.y1 + gap_px && o.y0 < y1 + gap_px;
  }
  Box moved(double dx, double dy) const { return {x0 + dx, x1 + dx, y0 + dy, y1 + dy}; }
};

bool hasText(vtkTextActor* text) {
  return text->GetVisibility() != 0 && text->GetInput() != nullptr && std::strlen(text->GetInput()) > 0;
}

// The text's box in display pixels where it is drawn now; `relative` is its box around its
// position (vtkTextActor::GetBoundingBox: x0, x1, y0, y1).
Box boxAt(const double* position, const double* relative) {
  return {position[0] + relative[0], position[0] + relative[1], position[1] + relative[2], position[1] + relative[3]};
}

struct Placed {
  vtkTextActor* label;
  double anchor_display[3];
  double relative[4];
};

}  // namespace

vtkCoordinate* labelOffset(vtkTextActor* label) {
  vtkCoordinate* offset = label->GetPositionCoordinate()->GetReferenceCoordinate();
  return offset != nullptr && offset->GetReferenceCoordinate() != nullptr ? offset : nullptr;
}

vtkCoordinate* labelAnchor(vtkTextActor* label) {
  vtkCoordinate* offset = labelOffset(label);
  return offset != nullptr ? offset->GetReferenceCoordinate() : nullptr;
}

LabelLayout::LabelLayout(vtkRenderer* renderer) : renderer_(renderer) {
  auto callback = vtkSmartPointer<vtkCallbackCommand>::New();
  callback->SetClientData(this);
  callback->SetCallback([](vtkObject*, unsigned long, void* self, void*) { static_cast<LabelLayout*>(self)->apply(); });
  // After FontScaler (priority 0): the boxes are measured at the final font sizes.
  tag_ = renderer_->AddObserver(vtkCommand::StartEvent, callback, -1.0f);
}

LabelLayout::~LabelLayout() { renderer_->RemoveObserver(tag_); }

LabelLayout::Inputs LabelLayout::inputs() const {
  // What the placement reads: the viewport, the camera, and each text's own state, text
  // property and anchor. The offsets it writes are not inputs.
  Inputs now;
  const int* size = renderer_->GetSize();
  const int* origin = renderer_->GetOrigin();
  now.viewport = {origin[0], origin[1], size[0], size[1]};
  now.mtime = renderer_->GetActiveCamera()->GetMTime();
  if (vtkWindow* window = renderer_->GetVTKWindow()) now.mtime = std::max(now.mtime, window->GetMTime());
  vtkPropCollection* props = renderer_->GetViewProps();
  props->InitTraversal();
  for (vtkProp* p = props->GetNextProp(); p != nullptr; p = props->GetNextProp()) {
    auto* text = vtkTextActor::SafeDownCast(p);
    if (text == nullptr) continue;
    ++now.texts;
    now.mtime = std::max({now.mtime, text->GetMTime(), text->GetTextProperty()->GetMTime(),
                          text->GetPositionCoordinate()->GetMTime()});
    if (vtkCoordinate* anchor = labelAnchor(text)) now.mtime = std::max(now.mtime, anchor->GetMTime());
  }
  return now;
}

void LabelLayout::apply() {
  if (renderer_->GetRenderWindow() == nullptr) return;
  // A frame in which no label, text or the camera changed (another prop moved, a still frame
  // after motion) keeps the last placement.
  if (inputs() == placed_for_) return;
  place();
  placed_for_ = inputs();  // measuring the boxes may itself touch the texts' times
}

void LabelLayout::place() {
  const int* size = renderer_->GetSize();
  const int* origin = renderer_->GetOrigin();
  if (size[0] < 2 || size[1] < 2) return;
  const Box viewport{static_cast<double>(origin[0]), static_cast<double>(origin[0] + size[0]),
                     static_cast<double>(origin[1]), static_cast<double>(origin[1] + size[1])};

  std::vector<Box> taken;
  std::vector<Placed> labels;
  // The captions at their corners, the one nearest its edge (top or bottom) first; one that
  // runs into a caption placed before it moves away from its edge, down from the top or up
  // from the bottom, just clear of it (the gimbal-lock notice above the pane's hint, a legend's
  // rows under each other when the text is large), and comes back home once free or when no
  // place inside the pane is free. A scene that sets a caption's position itself sets its home.
  struct CaptionPlace {
    vtkTextActor* text;
    std::size_t home;  // index into caption_homes_
    Box box;       // at home, then where it goes
    Box home_box;
    bool from_top;
    double edge_distance_px;
  };
  std::vector<CaptionPlace> places;
  vtkPropCollection* props = renderer_->GetViewProps();
  props->InitTraversal();
  for (vtkProp* p = props->GetNextProp(); p != nullptr; p = props->GetNextProp()) {
    auto* text = vtkTextActor::SafeDownCast(p);
    if (text == nullptr || !hasText(text)) continue;
    Placed placed{text, {}, {}};
    text->GetBoundingBox(renderer_, placed.relative);
    if (vtkCoordinate* anchor = labelAnchor(text)) {
      const double* world = anchor->GetValue();
      renderer_->SetWorldPoint(world[0], world[1], world[2], 1.0);
      renderer_->WorldToDisplay();
      std::copy_n(renderer_->GetDisplayPoint(), 3, placed.anchor_display);
      labels.push_back(placed);
    } else {
      const double* value = text->GetPositionCoordinate()->GetValue();
      auto home = std::find_if(caption_homes_.begin(), caption_homes_.end(), [text](const CaptionHome& h) { return h.text == text; });
      if (home == caption_homes_.end()) home = caption_homes_.insert(caption_homes_.end(), {text, {value[0], value[1]}, value[1]});
      const auto home_index = static_cast<std::size_t>(home - caption_homes_.begin());
      if (value[0] != home->position[0] || value[1] != home->placed_y) home->position = {value[0], value[1]};
      // Its box at home: where it is drawn now, moved back by what an earlier placement added
      // (only ever in y). It is moved once, to where it ends, so that it is re-rasterized only
      // when its place changes.
      const Box box = boxAt(text->GetActualPositionCoordinate()->GetComputedDoubleDisplayValue(renderer_), placed.relative)
                          .moved(0.0, (home->position[1] - value[1]) * size[1]);
      const bool from_top = text->GetTextProperty()->GetVerticalJustification() == VTK_TEXT_TOP;
      places.push_back({text, home_index, box, box, from_top, from_top ? viewport.y1 - box.y1 : box.y0 - viewport.y0});
    }
  }
  std::stable_sort(places.begin(), places.end(),
                   [](const CaptionPlace& a, const CaptionPlace& b) { return a.edge_distance_px < b.edge_distance_px; });
  for (std::size_t i = 0; i < places.size(); ++i) {
    CaptionPlace& c = places[i];
    // Moving past one caption may run into another: a few rounds over those placed.
    for (std::size_t round = 0; round <= i; ++round) {
      bool moved = false;
      for (std::size_t j = 0; j < i; ++j) {
        const Box& placed = places[j].box;
        if (!c.box.intersects(placed, kGapPx)) continue;
        c.box = c.box.moved(0.0, c.from_top ? placed.y0 - kGapPx - 0.5 - c.box.y1 : placed.y1 + kGapPx + 0.5 - c.box.y0);
        moved = true;
      }
      if (!moved) break;
    }
    // A caption with no free place inside the pane stays at home: overlapped, but shown.
    if (c.box.y0 < viewport.y0 || c.box.y1 > viewport.y1) c.box = c.home_box;
    CaptionHome& home = caption_homes_[c.home];
    home.placed_y = home.position[1] + (c.box.y0 - c.home_box.y0) / size[1];  // normalized viewport
    c.text->GetPositionCoordinate()->SetValue(home.position[0], home.placed_y);  // unchanged values leave it unmodified
    taken.push_back(c.box);
  }
  // Nearest first: the label behind is the one that moves.
  std::stable_sort(labels.begin(), labels.end(),
                   [](const Placed& a, const Placed& b) { return a.anchor_display[2] < b.anchor_display[2]; });

  for (Placed& label : labels) {
    const Box home = boxAt(label.anchor_display, label.relative);
    const double height = home.y1 - home.y0, width = home.x1 - home.x0;
    const double gap_px = std::max(kGapPx, kGapOfHeight * height);
    const double reach_y = 2.2 * height + 2.0 * gap_px, reach_x = width + gap_px;
    // Candidate shifts: none, or one that puts an edge of the box just past an edge of a
    // box in the way, in x, in y or both.
    std::vector<double> dxs{0.0}, dys{0.0};
    for (const Box& t : taken) {
      for (double dx : {t.x1 + gap_px + 0.5 - home.x0, t.x0 - gap_px - 0.5 - home.x1})
        if (std::abs(dx) <= reach_x) dxs.push_back(dx);
      for (double dy : {t.y1 + gap_px + 0.5 - home.y0, t.y0 - gap_px - 0.5 - home.y1})
        if (std::abs(dy) <= reach_y) dys.push_back(dy);
    }
    bool found = false;
    double best_dx = kHiddenOffsetPx, best_dy = kHiddenOffsetPx, best_cost = 0.0;
    for (double dx : dxs) {
      for (double dy : dys) {
        // Sideways shifts cost more: a label above or below its point still reads as its own.
        const double cost = 2.0 * std::abs(dx) + std::abs(dy);
        if (found && cost >= best_cost) continue;
        const Box box = home.moved(dx, dy);
        const bool shifted = dx != 0.0 || dy != 0.0;
        if (shifted && (box.x0 < viewport.x0 || box.x1 > viewport.x1 || box.y0 < viewport.y0 || box.y1 > viewport.y1))
          continue;
        if (std::any_of(taken.begin(), taken.end(), [&](const Box& t) { return box.intersects(t, gap_px); })) continue;
        found = true;
        best_cost = cost;
        best_dx = dx;
        best_dy = dy;
      }
    }
    vtkCoordinate* offset = labelOffset(label.label);
    offset->SetValue(std::round(best_dx), std::round(best_dy));  // unchanged values leave it unmodified
    if (found) taken.push_back(home.moved(std::round(best_dx), std::round(best_dy)));
  }
}

}  // namespace rotlab::ui::detail
