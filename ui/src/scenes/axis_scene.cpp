// The rotation-axis pane (Euler's rotation theorem, lecture eq. (11)-(15)): every rotation turns
// about one axis r by one angle alpha. Shown: r as an arrow through the origin, the basis
// (r, s, t) of eq. (13)-(15) from completeToBasis, the plane spanned by s and t, the circle a
// point (the tip of s) travels about r, its start and end, and alpha as an arc.

#include <rotlab/ui/scene.hpp>
#include "scenes/scene_factories.hpp"
#include "scenes/pane_renderer.hpp"
#include "scenes/vtk_util.hpp"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkDiskSource.h>
#include <vtkMatrix4x4.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>

#include <array>
#include <cmath>

namespace rotlab::ui::detail {
namespace {

constexpr Rgb kSRgb = {0.15, 0.80, 0.75};   // teal
constexpr Rgb kTRgb = {0.95, 0.78, 0.15};   // gold
constexpr Rgb kPathRgb = {1.0, 1.0, 1.0};
constexpr double kAxisHalfLength = 1.35;
constexpr double kArcRadius = 0.38;
// Below this angle the axis is numerically arbitrary: the pane says so instead of drawing it.
constexpr double kIdentityAngleRad = 1e-9;
// The disk lies in its local x-y plane: this takes its normal z to x (then onto r), x to y, y to z.
const Mat3 kDiskToR = matrixFromRows({0, 0, 1, 1, 0, 0, 0, 1, 0});

std::vector<Vec3> arc(const Vec3& centre, const Vec3& u, const Vec3& v, double radius,
                      double angle_rad, int segments) {
  std::vector<Vec3> out;
  for (int i = 0; i <= segments; ++i) {
    const double a = angle_rad * i / segments;
    out.push_back(centre + radius * (std::cos(a) * u + std::sin(a) * v));
  }
  return out;
}

class AxisScene final : public Scene {
 public:
  AxisScene() {
    styleRenderer(renderer_);
    useBlendedTranslucency(renderer_);
    // Faint world axes for orientation.
    auto world_arrow = makeArrowData(0.006, 0.02, 0.08);
    for (int i = 0; i < 3; ++i) {
      const Axis a = static_cast<Axis>(i);
      auto arrow = makeActor(world_arrow, worldAxisRgb(a), 0.55, 0.0);
      setArrow(arrow, Vec3(0.0), 1.2 * axisVector(a));
      renderer_->AddActor(arrow);
      auto label = makeLabel(std::string(1, axisLetter(a)), worldAxisRgb(a), 15, false);
      setLabelPosition(label, 1.3 * axisVector(a));
      renderer_->AddActor(label);
    }
    axis_ = makeActor(makeArrowData(0.012, 0.035, 0.06), kRotationAxisRgb, 1.0, 0.4);
    s_ = makeActor(makeArrowData(0.010, 0.03, 0.09), kSRgb, 1.0, 0.3);
    t_ = makeActor(makeArrowData(0.010, 0.03, 0.09), kTRgb, 1.0, 0.3);
    for (auto* a : {axis_.Get(), s_.Get(), t_.Get()}) renderer_->AddActor(a);
    r_label_ = makeLabel("r (axis)", kRotationAxisRgb, 15, true);
    s_label_ = makeLabel("s = p", kSRgb, 15, true);
    t_label_ = makeLabel("t", kTRgb, 15, true);
    alpha_label_ = makeLabel("", kPathRgb, 16, true);
    for (auto* l : {r_label_.Get(), s_label_.Get(), t_label_.Get(), alpha_label_.Get()}) renderer_->AddActor(l);

    // The plane perpendicular to r, as a translucent disk (built once, oriented per update).
    auto disk = vtkSmartPointer<vtkDiskSource>::New();
    disk->SetInnerRadius(0.0);
    disk->SetOuterRadius(1.1);
    disk->SetCircumferentialResolution(72);
    disk->Update();
    auto disk_data = vtkSmartPointer<vtkPolyData>::New();
    disk_data->DeepCopy(disk->GetOutput());
    plane_ = makeActor(disk_data, kRotationAxisRgb, 0.10, 0.0);
    plane_->SetUserMatrix(vtkSmartPointer<vtkMatrix4x4>::New());
    renderer_->AddActor(plane_);

    for (auto* t : {&circle_, &traced_, &angle_arc_, &start_spoke_, &end_spoke_}) renderer_->AddActor(t->actor);
    auto dot = makeSphereData(0.045);
    start_ = makeActor(dot, {0.85, 0.85, 0.85}, 1.0, 0.5);
    end_ = makeActor(dot, kRotationAxisRgb, 1.0, 0.5);
    for (auto* a : {start_.Get(), end_.Get()}) {
      a->SetUserMatrix(vtkSmartPointer<vtkMatrix4x4>::New());
      renderer_->AddActor(a);
    }
    end_label_ = makeLabel("R p", kRotationAxisRgb, 15, true);
    renderer_->AddActor(end_label_);
    renderer_->AddViewProp(caption_);
    renderer_->AddViewProp(notice_);
    notice_->GetTextProperty()->SetJustificationToCentered();
    notice_->GetTextProperty()->SetVerticalJustificationToCentered();
    notice_->GetPositionCoordinate()->SetValue(0.5, 0.5);
    fonts_.addAll();
    resetCamera();
    update(ViewState{});
  }

  vtkRenderer* renderer() const override { return renderer_; }
  std::string title() const override { return "Rotation axis"; }

  void resetCamera() override {
    auto* camera = renderer_->GetActiveCamera();
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetPosition(3.6, -1.8, 3.95);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetViewAngle(30.0);
    renderer_->ResetCameraClippingRange(-1.6, 1.6, -1.6, 1.6, -1.6, 1.6);
  }

  void update(const ViewState& state) override {
    fonts_.follow(state);
    const AxisAngle aa = state.rotation.axisAngle();
    const bool identity = !(aa.angle_rad > kIdentityAngleRad);
    for (vtkProp* p : std::initializer_list<vtkProp*>{
             axis_, s_, t_, r_label_, s_label_, t_label_, alpha_label_, plane_, circle_.actor, traced_.actor,
             angle_arc_.actor, start_spoke_.actor, end_spoke_.actor, start_, end_, end_label_})
      p->SetVisibility(!identity);
    notice_->SetVisibility(identity);
    if (identity) {
      notice_->SetInput("identity: no unique axis\n(every axis works with angle 0)");
      caption_->SetInput("Euler's rotation theorem:\nevery rotation turns about one axis r by one angle");
      return;
    }

    // Eq. (13)-(15): r the axis, s perpendicular to it, t = r x s.
    const OrthonormalBasis basis = completeToBasis(aa.axis);
    const Vec3 r = basis.r, s = basis.s, t = glm::cross(basis.r, basis.s);
    setArrow(axis_, -kAxisHalfLength * r, 2.0 * kAxisHalfLength * r);
    setArrow(s_, Vec3(0.0), s);
    setArrow(t_, Vec3(0.0), t);
    setLabelPosition(r_label_, (kAxisHalfLength + 0.12) * r);
    setLabelPosition(s_label_, 1.17 * s);
    setLabelPosition(t_label_, 1.12 * t - 0.2 * r);
    setMatrix(plane_->GetUserMatrix(), frameWithFirstAxis(r) * kDiskToR);

    // The point p = s turns about r by alpha: p' = cos(a) s + sin(a) t (right-hand rule).
    // Its end is drawn where the library's rotation puts it, so a sign error would show.
    const Vec3 p = s;
    const Vec3 p_end = state.rotation.apply(p);
    circle_.set({arc(Vec3(0.0), s, t, 1.0, 2.0 * kPi, 120)});
    traced_.set({arc(Vec3(0.0), s, t, 1.0, aa.angle_rad, 90)});
    angle_arc_.set({arc(Vec3(0.0), s, t, kArcRadius, aa.angle_rad, 60)});
    start_spoke_.set({{Vec3(0.0), p}});
    end_spoke_.set({{Vec3(0.0), p_end}});
    setMatrix(start_->GetUserMatrix(), Mat3(1.0), Vec3(1.0), p);
    setMatrix(end_->GetUserMatrix(), Mat3(1.0), Vec3(1.0), p_end);
    setLabelPosition(end_label_, 1.22 * p_end + 0.2 * r);
    const double mid = 0.5 * aa.angle_rad;
    setLabelPosition(alpha_label_, (kArcRadius + 0.16) * (std::cos(mid) * s + std::sin(mid) * t));
    const bool hide = state.hidden.axis_angle;
    alpha_label_->SetInput(concat({"alpha ", formatDeg(aa.angle_rad, hide)}).c_str());

    const char zeroed = "xyz"[basis.zeroed_component];
    std::string text = concat({"Euler's theorem: a turn by alpha = ", formatDeg(aa.angle_rad, hide), " about r\nr = (",
                               formatNumber(r.x, hide, 3), ", ", formatNumber(r.y, hide, 3), ", ",
                               formatNumber(r.z, hide, 3), ")\nbasis (r, s, t), eq. (13)-(15): s zeroes ",
                               std::string(1, zeroed), ", t = r x s\nthin ring: the circle of p = s about r"});
    if (std::abs(aa.angle_rad - kPi) < 1e-9 && !hide) text += "\nalpha = 180\xC2\xB0: r and -r are the same rotation";
    text += hiddenNoteLine(hide);
    caption_->SetInput(text.c_str());
  }

 private:
  vtkSmartPointer<vtkRenderer> renderer_ = makePaneRenderer();
  vtkSmartPointer<vtkActor> axis_, s_, t_, plane_, start_, end_;
  vtkSmartPointer<vtkTextActor> r_label_, s_label_, t_label_, alpha_label_, end_label_;
  TubeLine circle_{0.006, {0.75, 0.75, 0.78}, 0.6};
  TubeLine traced_{0.016, kPathRgb};
  TubeLine angle_arc_{0.012, kPathRgb};
  TubeLine start_spoke_{0.005, {0.85, 0.85, 0.85}};
  TubeLine end_spoke_{0.005, kRotationAxisRgb};
  vtkSmartPointer<vtkTextActor> caption_ = makeCaption(Corner::TopLeft, kTextRgb, 13);
  vtkSmartPointer<vtkTextActor> notice_ = makeCaption(Corner::TopLeft, kTextRgb, 18, true);
  FontScaler fonts_{renderer_};
  LabelLayout layout_{renderer_};
};

}  // namespace

std::unique_ptr<Scene> makeAxisScene() { return std::make_unique<AxisScene>(); }

}  // namespace rotlab::ui::detail
