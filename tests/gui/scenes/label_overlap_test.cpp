// The texts of the 3D panes never overlap: the gimbal and axis panes are rendered offscreen
// at several rotations (gimbal lock, an extrinsic sequence, generic ones) and every text
// actor's box, as VTK reports where it draws it (its position in display coordinates plus
// vtkTextActor::GetBoundingBox), is checked against every other one. Also: the gimbal rings
// number an extrinsic sequence's angles as the sequence does (the editor's numbering).

#include <rotlab/ui/scene.hpp>

#include "manipulation/pane_hint.hpp"
#include "scenes/vtk_util.hpp"

#include <rotlab/rotlab.hpp>

#include <gtest/gtest.h>

#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkPropCollection.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <array>
#include <utility>
#include <cstring>
#include <string>
#include <vector>

namespace rotlab::ui {
namespace {

constexpr int kSizePx = 400;

struct TextBox {
  std::string text;
  double x0, x1, y0, y1;  // display pixels
  int font_size = 0;      // points
  bool caption = false;   // at a corner, not at a point of the scene
  double vx0 = 0, vx1 = 0, vy0 = 0, vy1 = 0;  // its renderer's viewport, display pixels
};

// Every visible, non-empty text of the scene's renderers that lies (partly) inside its viewport,
// after one render. One window for all (each new one takes X connections, of which the server
// has a limited number).
std::vector<TextBox> renderedTextBoxes(Scene& scene, int width_px = kSizePx, int height_px = kSizePx, int dpi = 72) {
  static vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(width_px, height_px);
  window->SetDPI(dpi);
  window->SetMultiSamples(0);
  addSceneToWindow(scene, window);
  window->Render();
  std::vector<vtkRenderer*> renderers{scene.renderer()};
  for (vtkRenderer* inset : scene.insetRenderers()) renderers.push_back(inset);
  std::vector<TextBox> boxes;
  for (vtkRenderer* r : renderers) {
    const int* origin = r->GetOrigin();
    const int* size = r->GetSize();
    vtkPropCollection* props = r->GetViewProps();
    props->InitTraversal();
    for (vtkProp* p = props->GetNextProp(); p != nullptr; p = props->GetNextProp()) {
      auto* text = vtkTextActor::SafeDownCast(p);
      if (text == nullptr || text->GetVisibility() == 0 || text->GetInput() == nullptr || std::strlen(text->GetInput()) == 0)
        continue;
      const double* at = text->GetActualPositionCoordinate()->GetComputedDoubleDisplayValue(r);
      double b[4];
      text->GetBoundingBox(r, b);
      const TextBox box{text->GetInput(),
                        at[0] + b[0],
                        at[0] + b[1],
                        at[1] + b[2],
                        at[1] + b[3],
                        text->GetTextProperty()->GetFontSize(),
                        detail::labelAnchor(text) == nullptr,
                        static_cast<double>(origin[0]),
                        static_cast<double>(origin[0] + size[0]),
                        static_cast<double>(origin[1]),
                        static_cast<double>(origin[1] + size[1])};
      const bool on_screen = box.x1 > origin[0] && box.x0 < origin[0] + size[0] && box.y1 > origin[1] &&
                             box.y0 < origin[1] + size[1];
      if (on_screen) boxes.push_back(box);
    }
  }
  removeSceneFromWindow(scene, window);
  return boxes;
}

// Half a pixel of rounding is not an overlap.
bool overlap(const TextBox& a, const TextBox& b) {
  return a.x0 < b.x1 - 0.5 && b.x0 < a.x1 - 0.5 && a.y0 < b.y1 - 0.5 && b.y0 < a.y1 - 0.5;
}

void expectNoOverlap(const std::vector<TextBox>& boxes, const std::string& what) {
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j)
      EXPECT_FALSE(overlap(boxes[i], boxes[j]))
          << what << ": \"" << boxes[i].text << "\" [" << boxes[i].x0 << ", " << boxes[i].x1 << "] x [" << boxes[i].y0
          << ", " << boxes[i].y1 << "] overlaps \"" << boxes[j].text << "\" [" << boxes[j].x0 << ", " << boxes[j].x1
          << "] x [" << boxes[j].y0 << ", " << boxes[j].y1 << "]";
}

// Two labels of the scene (texts at points) keep a gap of a fifth of the smaller one's height
// (LabelLayout: a fifth of the moving label's), less a pixel of rounding.
void expectLabelsApart(const std::vector<TextBox>& boxes, const std::string& what) {
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      const TextBox &a = boxes[i], &b = boxes[j];
      if (a.caption || b.caption) continue;
      const double gap = std::max(0.2 * std::min(a.y1 - a.y0, b.y1 - b.y0), 2.0) - 1.0;
      const bool apart = a.x1 + gap <= b.x0 || b.x1 + gap <= a.x0 || a.y1 + gap <= b.y0 || b.y1 + gap <= a.y0;
      EXPECT_TRUE(apart) << what << ": \"" << a.text << "\" and \"" << b.text << "\" closer than " << gap << " px";
    }
}

bool hasText(const std::vector<TextBox>& boxes, const std::string& words) {
  for (const TextBox& b : boxes)
    if (b.text.find(words) != std::string::npos) return true;
  return false;
}

ViewState gimbalState(const std::string& sequence, const EulerAnglesRad& angles_deg) {
  ViewState s;
  s.sequence = EulerSequence::parse(sequence);
  s.euler_angles_rad = {degToRad(angles_deg[0]), degToRad(angles_deg[1]), degToRad(angles_deg[2])};
  s.rotation = Rotation::fromEuler(s.sequence, s.euler_angles_rad);
  s.gimbal_warning_band_rad = degToRad(5.0);
  for (double singular : s.sequence.singularMiddleAnglesRad())
    if (std::abs(s.euler_angles_rad[1] - singular) < s.gimbal_warning_band_rad) s.gimbal_near_lock = true;
  return s;
}

struct GimbalCase {
  const char* sequence;
  EulerAnglesRad angles_deg;
};

TEST(LabelOverlap, GimbalPaneTextsNeverOverlap) {
  const std::vector<GimbalCase> cases = {
      {"ZXZ", {0.0, 0.0, 0.0}},      // lock: outer and inner ring in one plane
      {"ZYX", {30.0, 90.0, 20.0}},   // lock
      {"ZXZ", {40.0, 50.0, 30.0}},   // generic
      {"xyz", {20.0, 30.0, 40.0}},   // extrinsic
      {"zxz", {0.0, 0.0, 0.0}},      // extrinsic at lock
      {"XYZ", {90.0, 45.0, -30.0}},
      {"ZYX", {0.0, 0.0, 0.0}},
      {"YXY", {120.0, 10.0, 60.0}},
      {"ZXZ", {10.0, 0.0, 20.0}},    // lock: the 1st and 3rd ring labels side by side
      {"ZYX", {30.0, 0.0, 0.0}}};
  for (const GimbalCase& c : cases) {
    auto scene = makeScene(Pane::Gimbal);
    scene->update(gimbalState(c.sequence, c.angles_deg));
    const auto boxes = renderedTextBoxes(*scene);
    const std::string what = std::string("gimbal ") + c.sequence + " " + std::to_string(c.angles_deg[0]) + ", " +
                             std::to_string(c.angles_deg[1]) + ", " + std::to_string(c.angles_deg[2]);
    // All three ring labels stay on screen: moved, not dropped.
    for (const char* ordinal : {"1st ", "2nd ", "3rd "}) EXPECT_TRUE(hasText(boxes, ordinal)) << what << ": " << ordinal;
    expectNoOverlap(boxes, what);
    expectLabelsApart(boxes, what);
  }
}

// At gimbal lock the notice (bottom) and the pane's hint (bottom right, added by the pane
// after the scene) both show, the notice moved up clear of the hint; at a desk's 1280x720
// (a pane 420 x 278) and in a lecture's raised text DPI.
TEST(LabelOverlap, GimbalLockNoticeClearsThePaneHint) {
  for (const auto& [w, h, dpi] : std::vector<std::array<int, 3>>{{420, 278, 72}, {400, 400, 72}, {380, 330, 156}}) {
    auto scene = makeScene(Pane::Gimbal);
    PaneHint hint(*scene, "drag a ring: turn its angle\nbackground, Alt: orbit");
    ViewState s = gimbalState("ZXZ", {10.0, 0.0, 20.0});
    s.pane_text_dpi = dpi;
    scene->update(s);
    const auto boxes = renderedTextBoxes(*scene, w, h, dpi);
    const std::string what = std::to_string(w) + "x" + std::to_string(h) + " at " + std::to_string(dpi) + " dpi";
    EXPECT_TRUE(hasText(boxes, "GIMBAL LOCK")) << what;
    EXPECT_TRUE(hasText(boxes, "drag a ring")) << what;
    expectNoOverlap(boxes, what);
  }
}

// A desk's small pane (1280x720: 420 x 278) keeps every text at least FontScaler's least size;
// a narrow pane in a lecture shrinks a caption that would run past its edges until it fits in
// its own viewport (the sphere's inset too), and a short one keeps every caption inside it
// (overlapped rather than pushed out).
TEST(LabelOverlap, TextsStayReadableAndCaptionsInsideThePane) {
  for (Pane kind : {Pane::Aircraft, Pane::Gimbal, Pane::Axis, Pane::Sphere}) {
    auto scene = makeScene(kind);
    ViewState s = gimbalState("ZXZ", {45.0, 30.0, 20.0});
    scene->update(s);
    for (const TextBox& b : renderedTextBoxes(*scene, 420, 278))
      EXPECT_GE(b.font_size, detail::FontScaler::kSmallestFontPx) << scene->title() << ": \"" << b.text << "\"";
    s.pane_text_dpi = 156;
    scene->update(s);
    for (const auto& [width, height] : std::vector<std::pair<int, int>>{{300, 330}, {360, 330}, {420, 170}}) {
      for (const TextBox& b : renderedTextBoxes(*scene, width, height, 156)) {
        if (!b.caption) continue;
        const std::string what = scene->title() + " " + std::to_string(width) + "x" + std::to_string(height) + ": \"" + b.text + "\"";
        EXPECT_GE(b.x0, b.vx0 - 0.5) << what;
        EXPECT_LE(b.x1, b.vx1 + 0.5) << what;
        EXPECT_GE(b.y0, b.vy0 - 0.5) << what;
        EXPECT_LE(b.y1, b.vy1 + 0.5) << what;
      }
    }
  }
}

TEST(LabelOverlap, AxisPaneTextsNeverOverlap) {
  const std::vector<std::pair<Vec3, double>> cases = {{{1.0, 1.0, 1.0}, 80.0}, {{0.0, 0.0, 1.0}, 30.0},
                                                      {{1.0, 0.0, 0.0}, 170.0}, {{0.0, 1.0, 0.0}, 90.0},
                                                      {{1.0, 2.0, 3.0}, 60.0}, {{0.0, 0.0, 1.0}, 5.0},
                                                      {{-1.0, 0.5, 0.2}, 250.0}};
  for (const auto& [axis, angle_deg] : cases) {
    auto scene = makeScene(Pane::Axis);
    ViewState s;
    s.rotation = Rotation::fromAxisAngle(axis, degToRad(angle_deg));
    scene->update(s);
    expectNoOverlap(renderedTextBoxes(*scene), "axis-angle " + std::to_string(angle_deg));
  }
}

TEST(LabelOverlap, AircraftAndSpherePaneTextsNeverOverlap) {
  for (Pane kind : {Pane::Aircraft, Pane::Sphere}) {
    auto scene = makeScene(kind);
    ViewState s;
    s.rotation = Rotation::fromEuler(EulerSequence::parse("ZYX"), {degToRad(30.0), degToRad(20.0), degToRad(10.0)});
    s.compared_methods = {InterpolationMethod::Slerp, InterpolationMethod::Nlerp};
    scene->update(s);
    expectNoOverlap(renderedTextBoxes(*scene), scene->title());
  }
}

// An extrinsic abc is drawn as the intrinsic CBA with the angles reversed; the rings still
// name each angle by its place in the sequence as typed, like the Euler editor ("1st about x").
TEST(LabelOverlap, ExtrinsicRingsNumberTheAnglesAsTheSequence) {
  auto scene = makeScene(Pane::Gimbal);
  scene->update(gimbalState("xyz", {20.0, 30.0, 40.0}));
  const auto boxes = renderedTextBoxes(*scene);
  EXPECT_TRUE(hasText(boxes, "1st x: 20.0")) << "the ring about x carries the 1st angle";
  EXPECT_TRUE(hasText(boxes, "2nd y: 30.0"));
  EXPECT_TRUE(hasText(boxes, "3rd z: 40.0")) << "the outer ring (about z) carries the 3rd angle";
}

}  // namespace
}  // namespace rotlab::ui
