#include "lesson/camera_scene.hpp"

#include "scenes/pane_renderer.hpp"
#include "scenes/vtk_util.hpp"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCubeSource.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>

#include <string>
#include <vector>

namespace rotlab::ui {

using namespace detail;

namespace {
constexpr double kWorldAxisLength = 1.0;
constexpr double kBodyAxisLength = 0.62;
constexpr double kFloorY = -0.55;
// The frustum in the camera's own frame: the eye at the origin, the far rectangle at
// z = -kFarDistance, 3:2 like a picture.
constexpr double kFarDistance = 0.85;
constexpr double kHalfWidth = 0.33;
constexpr double kHalfHeight = 0.22;
constexpr double kUpMarkerHeight = 0.11;

std::array<Vec3, 6> frustumPointsBody() {
  const double z = -kFarDistance;
  return {Vec3(0.0), Vec3(kHalfWidth, kHalfHeight, z), Vec3(-kHalfWidth, kHalfHeight, z),
          Vec3(-kHalfWidth, -kHalfHeight, z), Vec3(kHalfWidth, -kHalfHeight, z),
          Vec3(0.0, kHalfHeight + kUpMarkerHeight, z)};
}

// The frustum: four translucent sides, its outline and the filled up marker (a triangle on
// the far rectangle's top edge, as camera gizmos draw it), all in one colour.
vtkSmartPointer<vtkPolyData> makeFrustumSides() {
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  for (const Vec3& p : frustumPointsBody()) points->InsertNextPoint(p.x, p.y, p.z);
  vtkNew<vtkCellArray> faces;
  for (vtkIdType i = 1; i <= 4; ++i) {
    const vtkIdType face[3] = {0, i, i % 4 + 1};
    faces->InsertNextCell(3, face);
  }
  data->SetPoints(points);
  data->SetPolys(faces);
  return data;
}

vtkSmartPointer<vtkPolyData> makeFrustumOutline() {
  const auto p = frustumPointsBody();
  auto data = makePolylineData();
  setPolylines(data, {{p[1], p[2], p[3], p[4], p[1]}, {p[0], p[1]}, {p[0], p[2]}, {p[0], p[3]}, {p[0], p[4]}});
  return data;
}

vtkSmartPointer<vtkPolyData> makeUpMarker() {
  const auto p = frustumPointsBody();
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  const double inset = 0.45 * kHalfWidth;
  for (const Vec3& q : {Vec3(inset, kHalfHeight, p[1].z), Vec3(-inset, kHalfHeight, p[1].z), p[5]})
    points->InsertNextPoint(q.x, q.y, q.z);
  vtkNew<vtkCellArray> triangle;
  const vtkIdType ids[3] = {0, 1, 2};
  triangle->InsertNextCell(3, ids);
  data->SetPoints(points);
  data->SetPolys(triangle);
  return data;
}

vtkSmartPointer<vtkPolyData> makeBox(const Vec3& size, const Vec3& centre) {
  vtkNew<vtkCubeSource> cube;
  cube->SetXLength(size.x);
  cube->SetYLength(size.y);
  cube->SetZLength(size.z);
  cube->SetCenter(centre.x, centre.y, centre.z);
  cube->Update();
  return cube->GetOutput();
}
}  // namespace

struct CameraScene::Impl {
  vtkSmartPointer<vtkRenderer> renderer = makePaneRenderer();
  // Everything that turns with the camera shares one user matrix.
  std::vector<vtkSmartPointer<vtkActor>> body;
  vtkSmartPointer<vtkActor> frustum_outline;
  std::array<vtkSmartPointer<vtkActor>, 3> body_axes;
  std::array<vtkSmartPointer<vtkTextActor>, 3> body_labels;
  vtkSmartPointer<vtkTextActor> view_label = makeLabel("view -z'", kCameraFrustumRgb, 16, true);
  vtkSmartPointer<vtkTextActor> caption = makeCaption(Corner::TopLeft, kTextRgb, 13);
  vtkSmartPointer<vtkTextActor> angles = makeCaption(Corner::BottomLeft, kTextRgb, 13);
  Mat3 rotation{1.0};
  FontScaler fonts{renderer};

  Impl() {
    styleRenderer(renderer);
    useBlendedTranslucency(renderer);
    const Rgb housing = {0.30, 0.32, 0.36};
    body.push_back(makeActor(makeBox({0.30, 0.22, 0.26}, {0.0, 0.0, 0.15}), housing, 1.0, 0.4));
    body.push_back(makeActor(makeBox({0.14, 0.14, 0.06}, {0.0, 0.0, -0.01}), {0.12, 0.12, 0.14}, 1.0, 0.6));
    body.push_back(makeActor(makeFrustumSides(), kCameraFrustumRgb, 0.22, 0.0));
    frustum_outline = makeActor(makeFrustumOutline(), kCameraFrustumRgb, 1.0, 0.0);
    frustum_outline->GetProperty()->SetLineWidth(2.5f);
    frustum_outline->GetProperty()->SetLighting(false);
    body.push_back(frustum_outline);
    body.push_back(makeActor(makeUpMarker(), kCameraFrustumRgb, 1.0, 0.0));
    body.back()->GetProperty()->SetLighting(false);
    for (auto& actor : body) renderer->AddActor(actor);

    addWorldAxes(renderer, makeArrowData(0.010, 0.035, 0.10), kWorldAxisLength);
    auto body_arrow = makeArrowData(0.008, 0.026, 0.12);
    for (int i = 0; i < 3; ++i) {
      const Axis a = static_cast<Axis>(i);
      body_axes[static_cast<std::size_t>(i)] = makeActor(body_arrow, bodyAxisRgb(a), 1.0, 0.3);
      renderer->AddActor(body_axes[static_cast<std::size_t>(i)]);
      const std::string name = std::string(1, axisLetter(a)) + (a == Axis::Y ? "' up" : a == Axis::X ? "' right" : "'");
      body_labels[static_cast<std::size_t>(i)] = makeLabel(name, bodyAxisRgb(a), 17, true);
      renderer->AddActor(body_labels[static_cast<std::size_t>(i)]);
    }
    renderer->AddActor(view_label);

    // The floor (y = kFloorY, the world's up is y), 2.4 x 2.4 in steps of 0.2.
    std::vector<std::vector<Vec3>> grid;
    for (int i = -6; i <= 6; ++i) {
      const double c = 0.2 * i;
      grid.push_back({{c, kFloorY, -1.2}, {c, kFloorY, 1.2}});
      grid.push_back({{-1.2, kFloorY, c}, {1.2, kFloorY, c}});
    }
    auto grid_data = makePolylineData();
    setPolylines(grid_data, grid);
    auto grid_actor = makeActor(grid_data, {0.62, 0.68, 0.76}, 0.55, 0.0);
    grid_actor->GetProperty()->SetLighting(false);
    renderer->AddActor(grid_actor);

    caption->SetInput("Camera: it looks along its own -z', up is y', right is x'\n"
                      "world axes x y z (bright), the camera's axes (dark)");
    renderer->AddViewProp(caption);
    renderer->AddViewProp(angles);
    fonts.addAll();
    resetCamera();
  }

  void resetCamera() {
    auto* camera = renderer->GetActiveCamera();
    // From the right, a little above and in front: the frustum at rest runs to the right, y up.
    camera->SetFocalPoint(0.0, 0.15, -0.3);
    camera->SetPosition(4.0, 1.4, 0.9);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->SetViewAngle(30.0);
    renderer->ResetCameraClippingRange(-2.0, 2.0, -2.0, 2.0, -2.0, 2.0);
  }

  void update(const ViewState& state) {
    fonts.follow(state);
    rotation = state.rotation.matrix();
    const auto matrix = toVtkMatrix(rotation);
    for (auto& actor : body) actor->SetUserMatrix(matrix);
    for (int i = 0; i < 3; ++i) {
      const Vec3 axis = state.rotation.apply(axisVector(static_cast<Axis>(i)));
      setArrow(body_axes[static_cast<std::size_t>(i)], Vec3(0.0), kBodyAxisLength * axis);
      setLabelPosition(body_labels[static_cast<std::size_t>(i)], (kBodyAxisLength + 0.07) * axis);
    }
    setLabelPosition(view_label, state.rotation.apply(Vec3(0.0, -kHalfHeight - 0.1, -kFarDistance)));
    // Eq. (8)-(10): the rotation read as E(h, p, r) = R_z(r) R_x(p) R_y(h).
    const EulerSolution hpr = cameraAngles(rotation);
    const bool hide = state.hidden.euler_angles;
    std::string text = concat({"h ", formatDeg(hpr.angles_rad[0], hide), "  p ", formatDeg(hpr.angles_rad[1], hide),
                               "  r ", formatDeg(hpr.angles_rad[2], hide), "  E = R_z(r) R_x(p) R_y(h), eq. (7)"});
    if (hpr.gimbal_lock && !hide) text += concat({"\np at \xC2\xB1" "90\xC2\xB0: only ", hpr.freeCombinationText(1)});
    text += "\nthe camera drawn is turned by E; E read as a view matrix turns the world, its camera by E^T";
    text += hiddenNoteLine(hide);
    angles->SetInput(text.c_str());
  }

  std::array<Vec3, 6> frustumPointsWorld() const {
    // Read back from what is drawn: the outline's user matrix applied to the body points.
    vtkMatrix4x4* m = frustum_outline->GetUserMatrix();
    std::array<Vec3, 6> out{};
    const auto body_points = frustumPointsBody();
    for (std::size_t k = 0; k < body_points.size(); ++k) {
      const double in[4] = {body_points[k].x, body_points[k].y, body_points[k].z, 1.0};
      double p[4];
      m->MultiplyPoint(in, p);
      out[k] = Vec3(p[0], p[1], p[2]);
    }
    return out;
  }
};

CameraScene::CameraScene() : impl_(std::make_unique<Impl>()) { impl_->update(ViewState{}); }
CameraScene::~CameraScene() = default;
vtkRenderer* CameraScene::renderer() const { return impl_->renderer; }
void CameraScene::update(const ViewState& state) { impl_->update(state); }
void CameraScene::resetCamera() { impl_->resetCamera(); }
std::array<Vec3, 6> CameraScene::frustumPointsWorld() const { return impl_->frustumPointsWorld(); }

}  // namespace rotlab::ui
