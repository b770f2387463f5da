// The Euler gimbal pane: three nested rings, one per angle of the chosen sequence, read
// intrinsically (R = R_A(a) R_B(b) R_C(c)): the outer ring turns by a about the fixed axis A,
// the middle ring sits in it and turns by b about its axis B, the inner ring turns by c about
// C and carries the aircraft. Each ring lies in the plane of its own axis and its child's
// pivot axis, as in a physical gimbal. At the singular middle angle the outer axis A and the
// inner axis C coincide (gimbal lock): those two rings are highlighted.

#include "scenes/aircraft_model.hpp"
#include "scenes/gimbal_geometry.hpp"
#include <rotlab/ui/scene.hpp>
#include "scenes/scene_factories.hpp"
#include "scenes/pane_renderer.hpp"
#include "scenes/vtk_util.hpp"

#include <vtkActor.h>
#include <vtkAssembly.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <array>
#include <cmath>

namespace rotlab::ui::detail {
namespace {

constexpr const std::array<double, 3>& kRingRadius = kGimbalRingRadius;
constexpr double kAircraftScale = 0.84;

// A ring of elliptical cross-section (radial half-thickness a, half-width b along the
// normal) around the local z axis, with analytic normals. Built once per ring. 72 steps round
// and 10 across keep the outline within a pixel of the true ring at pane size (and within one
// at an export's 4x), and Mesa's software renderer pays per triangle.
vtkSmartPointer<vtkPolyData> ringMesh(double radius, double a, double b) {
  const int nu = 72, nv = 10;
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto normals = vtkSmartPointer<vtkFloatArray>::New();
  normals->SetNumberOfComponents(3);
  normals->SetName("Normals");
  for (int i = 0; i < nu; ++i) {
    const double u = 2.0 * kPi * i / nu;
    for (int j = 0; j < nv; ++j) {
      const double v = 2.0 * kPi * j / nv;
      points->InsertNextPoint((radius + a * std::cos(v)) * std::cos(u),
                              (radius + a * std::cos(v)) * std::sin(u), b * std::sin(v));
      Vec3 n(std::cos(v) / a * std::cos(u), std::cos(v) / a * std::sin(u), std::sin(v) / b);
      n = glm::normalize(n);
      normals->InsertNextTuple3(n.x, n.y, n.z);
    }
  }
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const vtkIdType p00 = i * nv + j, p01 = i * nv + (j + 1) % nv;
      const vtkIdType p10 = ((i + 1) % nu) * nv + j, p11 = ((i + 1) % nu) * nv + (j + 1) % nv;
      const vtkIdType t1[3] = {p00, p10, p11};
      const vtkIdType t2[3] = {p00, p11, p01};
      polys->InsertNextCell(3, t1);
      polys->InsertNextCell(3, t2);
    }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(polys);
  data->GetPointData()->SetNormals(normals);
  return data;
}

// Muted versions of the axis colours: the rings must not compete with the highlight.
Rgb ringRgb(Axis a) {
  switch (a) {
    case Axis::X: return {0.80, 0.32, 0.32};
    case Axis::Y: return {0.34, 0.72, 0.38};
    case Axis::Z: return {0.36, 0.50, 0.88};
  }
  return {0.7, 0.7, 0.7};
}

class GimbalScene final : public Scene {
 public:
  GimbalScene() {
    styleRenderer(renderer_);
    useBlendedTranslucency(renderer_);
    renderer_->AddActor(aircraft_.prop());
    auto pivot = makeSphereData(0.035, 16, 12);
    for (std::size_t k = 0; k < 3; ++k) {
      rings_[k] = makeActor(ringMesh(kRingRadius[k], 0.022, 0.045), {0.7, 0.7, 0.7}, 1.0, 0.4);
      rings_[k]->SetUserMatrix(vtkSmartPointer<vtkMatrix4x4>::New());
      renderer_->AddActor(rings_[k]);
      axles_[k] = makePolylineData();
      axle_actors_[k] = makeActor(axles_[k], {0.7, 0.7, 0.7}, 1.0, 0.0);
      axle_actors_[k]->GetProperty()->SetLineWidth(3.0);
      axle_actors_[k]->GetProperty()->SetLighting(false);
      renderer_->AddActor(axle_actors_[k]);
      for (std::size_t e = 0; e < 2; ++e) {
        pivots_[k][e] = makeActor(pivot, {0.75, 0.75, 0.78}, 1.0, 0.5);
        pivots_[k][e]->SetUserMatrix(vtkSmartPointer<vtkMatrix4x4>::New());
        renderer_->AddActor(pivots_[k][e]);
      }
      labels_[k] = makeLabel("", kTextRgb, 13, true);
      renderer_->AddActor(labels_[k]);
    }
    renderer_->AddViewProp(caption_);
    notice_->GetTextProperty()->SetJustificationToCentered();
    notice_->GetPositionCoordinate()->SetValue(0.5, 0.03);
    renderer_->AddViewProp(notice_);
    fonts_.addAll();
    resetCamera();
    update(ViewState{});
  }

  vtkRenderer* renderer() const override { return renderer_; }
  std::string title() const override { return "Euler gimbals"; }

  void resetCamera() override {
    auto* camera = renderer_->GetActiveCamera();
    camera->SetFocalPoint(0.0, 0.0, 0.2);  // leaves room for the caption
    camera->SetPosition(3.45, -3.65, 2.45);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetViewAngle(30.0);
    renderer_->ResetCameraClippingRange(-1.5, 1.5, -1.5, 1.5, -1.5, 1.5);
  }

  void update(const ViewState& state) override {
    fonts_.follow(state);
    // The angles as edited (or extracted), the rings' axes and frames (gimbal_geometry.hpp):
    // an extrinsic sequence is drawn as its intrinsic equivalent, a chain of moving axes.
    const GimbalPose pose = gimbalPose(state);
    const EulerAnglesRad& edited_rad = pose.edited_rad;
    const EulerSequence& seq = pose.drawn_sequence;
    const EulerAnglesRad& intrinsic_rad = pose.intrinsic_rad;
    const std::array<Axis, 3>& axis = pose.axis;
    const std::array<Mat3, 4>& frame = pose.frame;

    const bool lock = state.gimbal_near_lock;
    const bool hide = state.hidden.euler_angles;
    const std::array<Axis, 3>& partner = pose.partner;
    const std::array<const char*, 3> order = {"1st", "2nd", "3rd"};
    for (std::size_t k = 0; k < 3; ++k) {
      const bool highlighted = lock && k != 1;  // outer and inner axes coincide
      const Rgb color = highlighted ? kGimbalLockHighlightRgb : ringRgb(axis[k]);
      rings_[k]->GetProperty()->SetColor(color[0], color[1], color[2]);
      setMatrix(rings_[k]->GetUserMatrix(), pose.ringFrame(k));

      // The axle: ring k turns about axis[k] of its parent's frame, pivoting on the parent
      // ring (or, for the outer ring, on the fixed stand just outside it).
      const Vec3 dir = frame[k] * axisVector(axis[k]);
      const double reach = k == 0 ? 1.16 : kRingRadius[k - 1];
      setPolylines(axles_[k], {{-reach * dir, reach * dir}});
      const Rgb axle_color = highlighted ? kGimbalLockHighlightRgb : worldAxisRgb(axis[k]);
      axle_actors_[k]->GetProperty()->SetColor(axle_color[0], axle_color[1], axle_color[2]);
      for (std::size_t e = 0; e < 2; ++e) {
        const double sign = e == 0 ? 1.0 : -1.0;
        setMatrix(pivots_[k][e]->GetUserMatrix(), Mat3(1.0), Vec3(1.0), sign * kRingRadius[k] * dir);
      }
      // Label on the ring, a quarter of the way between its axis and its partner.
      const Vec3 local = std::cos(kPi / 5.0) * axisVector(axis[k]) + std::sin(kPi / 5.0) * axisVector(partner[k]);
      setLabelPosition(labels_[k], (kRingRadius[k] + 0.09) * (frame[k + 1] * local));
      // Numbered by the angle's place in the sequence as chosen (the editor's numbering): an
      // extrinsic sequence's 1st angle turns the inner ring.
      std::string text = order[state.sequence.isIntrinsic() ? k : 2 - k];
      text += ' ';
      text += axisLetter(axis[k]);
      text += ": ";
      text += formatDeg(intrinsic_rad[k], hide);
      labels_[k]->SetInput(text.c_str());
      labels_[k]->GetTextProperty()->SetColor(highlighted ? kGimbalLockHighlightRgb[0] : kTextRgb[0],
                                              highlighted ? kGimbalLockHighlightRgb[1] : kTextRgb[1],
                                              highlighted ? kGimbalLockHighlightRgb[2] : kTextRgb[2]);
    }
    aircraft_.setPose(frame[3], kAircraftScale);

    const std::string intrinsic_angles =
        concat({formatDeg(intrinsic_rad[0], hide), ", ", formatDeg(intrinsic_rad[1], hide), ", ",
                formatDeg(intrinsic_rad[2], hide)});
    std::string text;
    if (state.sequence.isIntrinsic()) {
      text = concat({"Euler gimbals: ", seq.description(), "\nangles ", intrinsic_angles});
    } else {
      text = concat({"Euler gimbals: ", state.sequence.description(), "\n", formatDeg(edited_rad[0], hide), ", ",
                     formatDeg(edited_rad[1], hide), ", ", formatDeg(edited_rad[2], hide), ", drawn as its equivalent\n",
                     seq.description(), " ", intrinsic_angles, " (angles reversed)"});
    }
    text += state.sequence.isIntrinsic() ? "\nouter ring: 1st rotation; inner: the aircraft"
                                         : "\nouter ring: 3rd (last) rotation; inner: 1st, the aircraft";
    text += hiddenNoteLine(hide);
    caption_->SetInput(text.c_str());

    notice_->SetVisibility(lock);
    if (lock) {
      const auto singular = seq.singularMiddleAnglesRad();
      // The nearest singular value, comparing angles modulo 360 deg (an edited 270 is -90).
      const double middle_rad = intrinsic_rad[1];
      const double nearest = std::abs(wrapToPi(middle_rad - singular[0])) < std::abs(wrapToPi(middle_rad - singular[1]))
                                 ? singular[0]
                                 : singular[1];
      const std::string within = state.gimbal_warning_band_rad > 0.0
                                     ? concat({"within ", formatDeg(state.gimbal_warning_band_rad), " of "})
                                     : std::string("near ");
      const std::string n =
          concat({"GIMBAL LOCK: middle angle ", formatDeg(middle_rad, hide), " (", within, formatDeg(nearest, 0), ")\nouter ",
                  std::string(1, axisLetter(axis[0])), " and inner ", std::string(1, axisLetter(axis[2])),
                  " rings turn about one axis:\na degree of freedom is lost"});
      notice_->SetInput(n.c_str());
    }
  }

 private:
  vtkSmartPointer<vtkRenderer> renderer_ = makePaneRenderer();
  AircraftProp aircraft_;
  std::array<vtkSmartPointer<vtkActor>, 3> rings_;
  std::array<vtkSmartPointer<vtkPolyData>, 3> axles_;
  std::array<vtkSmartPointer<vtkActor>, 3> axle_actors_;
  std::array<std::array<vtkSmartPointer<vtkActor>, 2>, 3> pivots_;
  std::array<vtkSmartPointer<vtkTextActor>, 3> labels_;
  vtkSmartPointer<vtkTextActor> caption_ = makeCaption(Corner::TopLeft, kTextRgb, 13);
  vtkSmartPointer<vtkTextActor> notice_ = makeCaption(Corner::BottomLeft, kGimbalLockHighlightRgb, 14, true);
  FontScaler fonts_{renderer_};
  LabelLayout layout_{renderer_};
};

}  // namespace

std::unique_ptr<Scene> makeGimbalScene() { return std::make_unique<GimbalScene>(); }

}  // namespace rotlab::ui::detail
