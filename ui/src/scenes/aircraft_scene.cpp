// The aircraft pane: the aircraft turned by the current rotation, its body axes, the world
// axes, a ground grid and the ghost of the start orientation.

#include "scenes/aircraft_model.hpp"
#include <rotlab/ui/scene.hpp>
#include "scenes/pane_renderer.hpp"
#include "scenes/vtk_util.hpp"

#include <vtkActor.h>
#include <vtkAssembly.h>
#include <vtkCamera.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>

#include <array>

namespace rotlab::ui {

using namespace detail;

namespace {
constexpr double kWorldAxisLength = 1.15;
constexpr double kBodyAxisLength = 0.78;
constexpr double kGroundZ = -0.55;
}  // namespace

struct AircraftScene::Impl {
  vtkSmartPointer<vtkRenderer> renderer = makePaneRenderer();
  AircraftProp aircraft;
  AircraftProp ghost;
  std::array<vtkSmartPointer<vtkActor>, 3> body_axes;
  std::array<vtkSmartPointer<vtkTextActor>, 3> body_labels;
  vtkSmartPointer<vtkTextActor> caption = makeCaption(Corner::TopLeft, kTextRgb, 13);
  vtkSmartPointer<vtkTextActor> angles = makeCaption(Corner::BottomLeft, kTextRgb, 13);
  std::string model_path;
  FontScaler fonts{renderer};
  LabelLayout layout{renderer};

  Impl() {
    styleRenderer(renderer);
    useBlendedTranslucency(renderer);
    ghost.setGhost({0.8, 0.9, 1.0}, 0.22);
    renderer->AddActor(aircraft.prop());
    renderer->AddActor(ghost.prop());

    addWorldAxes(renderer, makeArrowData(0.010, 0.035, 0.10), kWorldAxisLength);
    auto body_arrow = makeArrowData(0.007, 0.024, 0.12);
    for (int i = 0; i < 3; ++i) {
      const Axis a = static_cast<Axis>(i);
      body_axes[i] = makeActor(body_arrow, bodyAxisRgb(a), 1.0, 0.3);
      renderer->AddActor(body_axes[i]);
      body_labels[i] = makeLabel(std::string(1, axisLetter(a)) + "'", bodyAxisRgb(a), 17, true);
      renderer->AddActor(body_labels[i]);
    }

    // Ground grid under the aircraft (z = kGroundZ), 2.4 x 2.4 in steps of 0.2.
    std::vector<std::vector<Vec3>> grid;
    for (int i = -6; i <= 6; ++i) {
      const double c = 0.2 * i;
      grid.push_back({{c, -1.2, kGroundZ}, {c, 1.2, kGroundZ}});
      grid.push_back({{-1.2, c, kGroundZ}, {1.2, c, kGroundZ}});
    }
    auto grid_data = makePolylineData();
    setPolylines(grid_data, grid);
    auto grid_actor = makeActor(grid_data, {0.62, 0.68, 0.76}, 0.55, 0.0);
    grid_actor->GetProperty()->SetLighting(false);
    renderer->AddActor(grid_actor);

    caption->SetInput("Aircraft\nworld axes x y z (bright), body axes x' y' z' (dark)");
    renderer->AddViewProp(caption);
    renderer->AddViewProp(angles);
    fonts.addAll();
    resetCamera();
  }

  void resetCamera() {
    auto* camera = renderer->GetActiveCamera();
    // From front-left-above (the nose to the right, the left wing away from the viewer),
    // framing the world axes' labels and the ground grid.
    camera->SetFocalPoint(0.1, 0.0, 0.2);
    camera->SetPosition(2.55, -3.1, 1.75);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetViewAngle(30.0);
    renderer->ResetCameraClippingRange(-2.0, 2.0, -2.0, 2.0, -2.0, 2.0);
  }

  void update(const ViewState& state) {
    fonts.follow(state);
    const Mat3 r = state.rotation.matrix();
    aircraft.setPose(r, 1.0);
    ghost.setPose(state.start_rotation.matrix(), 1.0);
    // The ghost only helps when it is somewhere else than the aircraft.
    ghost.prop()->SetVisibility(state.show_start_ghost &&
                                !state.start_rotation.isApprox(state.rotation, 1e-9));
    for (int i = 0; i < 3; ++i) {
      const Vec3 axis = state.rotation.apply(axisVector(static_cast<Axis>(i)));
      setArrow(body_axes[static_cast<std::size_t>(i)], Vec3(0.0), kBodyAxisLength * axis);
      setLabelPosition(body_labels[static_cast<std::size_t>(i)], (kBodyAxisLength + 0.07) * axis);
    }
    // Figure 3's reading: yaw about z, pitch about the new y, roll about the newest x.
    const EulerSolution ypr = aircraftAngles(r);
    std::string text;
    if (ghost.prop()->GetVisibility()) text += "translucent: the start orientation\n";
    const bool hide = state.hidden.euler_angles;
    text += concat({"yaw ", formatDeg(ypr.angles_rad[0], hide), "  pitch ", formatDeg(ypr.angles_rad[1], hide),
                    "  roll ", formatDeg(ypr.angles_rad[2], hide), "  (Z-Y'-X'', figure 3)"});
    if (ypr.gimbal_lock && !hide) text += concat({"\npitch at 90\xC2\xB0: only ", ypr.freeCombinationText(1)});
    text += hiddenNoteLine(hide);
    angles->SetInput(text.c_str());
  }
};

AircraftScene::AircraftScene() : impl_(std::make_unique<Impl>()) { impl_->update(ViewState{}); }
AircraftScene::~AircraftScene() = default;
vtkRenderer* AircraftScene::renderer() const { return impl_->renderer; }
void AircraftScene::update(const ViewState& state) {
  // The model file as the state says: a path the window checked with loadModel() is loaded
  // already; another one (an export's fresh scene) is loaded here, or the built-in aircraft
  // stays when it cannot be read.
  if (state.aircraft_model_path != impl_->model_path) {
    if (state.aircraft_model_path.empty()) {
      useBuiltInModel();
    } else {
      try {
        loadModel(state.aircraft_model_path);
      } catch (const Error&) {
        useBuiltInModel();
      }
    }
  }
  impl_->update(state);
}
void AircraftScene::resetCamera() { impl_->resetCamera(); }

void AircraftScene::loadModel(const std::string& path) {
  auto mesh = readModelFile(path);  // throws before anything changes
  impl_->aircraft.useMesh(mesh);
  impl_->ghost.useMesh(mesh);
  impl_->model_path = path;
}

void AircraftScene::useBuiltInModel() {
  impl_->aircraft.useBuiltIn();
  impl_->ghost.useBuiltIn();
  impl_->model_path.clear();
}

std::string AircraftScene::modelPath() const { return impl_->model_path; }

}  // namespace rotlab::ui
