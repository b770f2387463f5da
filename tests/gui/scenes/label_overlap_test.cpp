// The texts of the 3D panes never overlap: the gimbal and axis panes are rendered offscreen
// at several rotations (gimbal lock, an extrinsic sequence, generic ones) and every text
// actor's box, as VTK reports where it draws it (its position in display coordinates plus
// vtkTextActor::GetBoundingBox), is checked against every other one. Also: the gimbal rings
// number an extrinsic sequence's angles as the sequence does (the editor's numbering).

#include <rotlab/ui/scene.hpp>

#include <rotlab/rotlab.hpp>

#include <gtest/gtest.h>

#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkPropCollection.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>

#include <cstring>
#include <string>
#include <vector>

namespace rotlab::ui {
namespace {

constexpr int kSizePx = 400;

struct TextBox {
  std::string text;
  double x0, x1, y0, y1;  // display pixels
};

// Every visible, non-empty text of the scene's renderers that lies (partly) inside its viewport,
// after one render.
std::vector<TextBox> renderedTextBoxes(Scene& scene, int width_px = kSizePx, int height_px = kSizePx) {
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(width_px, height_px);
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
      const TextBox box{text->GetInput(), at[0] + b[0], at[0] + b[1], at[1] + b[2], at[1] + b[3]};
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
      {"YXY", {120.0, 10.0, 60.0}}};
  for (const GimbalCase& c : cases) {
    auto scene = makeScene(Pane::Gimbal);
    scene->update(gimbalState(c.sequence, c.angles_deg));
    const auto boxes = renderedTextBoxes(*scene);
    const std::string what = std::string("gimbal ") + c.sequence + " " + std::to_string(c.angles_deg[0]) + ", " +
                             std::to_string(c.angles_deg[1]) + ", " + std::to_string(c.angles_deg[2]);
    // All three ring labels stay on screen: moved, not dropped.
    for (const char* ordinal : {"1st ", "2nd ", "3rd "}) EXPECT_TRUE(hasText(boxes, ordinal)) << what << ": " << ordinal;
    expectNoOverlap(boxes, what);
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
