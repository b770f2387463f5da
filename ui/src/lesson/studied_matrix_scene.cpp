#include "lesson/studied_matrix_scene.hpp"

#include "scenes/aircraft_model.hpp"
#include "scenes/pane_renderer.hpp"
#include "scenes/vtk_util.hpp"

#include <vtkActor.h>
#include <vtkAssembly.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkReverseSense.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkTextActor.h>

#include <glm/matrix.hpp>

#include <array>
#include <cmath>
#include <cstdio>

namespace rotlab::ui {

using namespace detail;

namespace {
constexpr double kSeparation = 0.8;  // half the distance between the two aircraft
constexpr double kAxisLength = 0.55;

// The aircraft's parts mapped by any matrix through the geometry itself: points by M, normals
// by M^-T, and for det M < 0 the triangles' order reversed, so the mirror image is lit like
// the original (an actor matrix with a negative determinant would show it lit from inside).
class MappedAircraft {
 public:
  explicit MappedAircraft(vtkRenderer* renderer) {
    for (const AircraftPart& part : buildAircraftParts()) {
      Piece piece;
      piece.transform_filter->SetInputData(part.mesh);
      piece.transform_filter->SetTransform(transform_);
      piece.reverse->SetInputConnection(piece.transform_filter->GetOutputPort());
      piece.reverse->ReverseCellsOn();
      piece.reverse->ReverseNormalsOff();  // M^-T already keeps them pointing outwards
      piece.mapper->SetInputConnection(piece.transform_filter->GetOutputPort());
      piece.actor->SetMapper(piece.mapper);
      piece.actor->GetProperty()->SetColor(part.color[0], part.color[1], part.color[2]);
      piece.actor->GetProperty()->SetSpecular(part.specular);
      piece.actor->GetProperty()->SetSpecularPower(30.0);
      renderer->AddActor(piece.actor);
      pieces_.push_back(piece);
    }
  }

  void show(const Mat3& m, double scale, const Vec3& centre) {
    vtkNew<vtkMatrix4x4> matrix;
    setMatrix(matrix, m, Vec3(scale), centre);
    transform_->SetMatrix(matrix);
    const bool mirrored = glm::determinant(m) < 0.0;
    for (Piece& piece : pieces_)
      piece.mapper->SetInputConnection(mirrored ? piece.reverse->GetOutputPort()
                                                : piece.transform_filter->GetOutputPort());
  }

 private:
  struct Piece {
    vtkSmartPointer<vtkTransformPolyDataFilter> transform_filter = vtkSmartPointer<vtkTransformPolyDataFilter>::New();
    vtkSmartPointer<vtkReverseSense> reverse = vtkSmartPointer<vtkReverseSense>::New();
    vtkSmartPointer<vtkPolyDataMapper> mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    vtkSmartPointer<vtkActor> actor = vtkSmartPointer<vtkActor>::New();
  };
  vtkSmartPointer<vtkTransform> transform_ = vtkSmartPointer<vtkTransform>::New();
  std::vector<Piece> pieces_;
};

struct Figure {
  MappedAircraft aircraft;
  std::array<vtkSmartPointer<vtkActor>, 3> axes;
  std::array<vtkSmartPointer<vtkTextActor>, 3> labels;
  vtkSmartPointer<vtkTextActor> name;
  Vec3 centre;

  Figure(vtkRenderer* renderer, const Vec3& at, const std::string& title) : aircraft(renderer), centre(at) {
    auto arrow = makeArrowData(0.008, 0.026, 0.11);
    for (int i = 0; i < 3; ++i) {
      const Axis a = static_cast<Axis>(i);
      axes[static_cast<std::size_t>(i)] = makeActor(arrow, worldAxisRgb(a), 1.0, 0.2);
      renderer->AddActor(axes[static_cast<std::size_t>(i)]);
      labels[static_cast<std::size_t>(i)] = makeLabel(std::string(1, axisLetter(a)) + "'", worldAxisRgb(a), 18, true);
      renderer->AddActor(labels[static_cast<std::size_t>(i)]);
    }
    name = makeLabel(title, kTextRgb, 22, true);
    setLabelPosition(name, centre + Vec3(0.0, 0.0, -0.62));
    renderer->AddActor(name);
  }

  // The aircraft and its body axes mapped by `m` (any matrix): the axes are m's columns.
  void show(const Mat3& m) {
    aircraft.show(m, 1.0, centre);
    for (int i = 0; i < 3; ++i) {
      const Vec3 column(at(m, 0, i), at(m, 1, i), at(m, 2, i));
      const double length = std::sqrt(column.x * column.x + column.y * column.y + column.z * column.z);
      const bool visible = length > 1e-6;
      axes[static_cast<std::size_t>(i)]->SetVisibility(visible);
      labels[static_cast<std::size_t>(i)]->SetVisibility(visible);
      if (!visible) continue;
      setArrow(axes[static_cast<std::size_t>(i)], centre, kAxisLength * column);
      setLabelPosition(labels[static_cast<std::size_t>(i)], centre + (kAxisLength + 0.08) * column);
    }
  }
};

}  // namespace

struct StudiedMatrixScene::Impl {
  vtkSmartPointer<vtkRenderer> renderer = makePaneRenderer();
  Figure rotated{renderer, Vec3(-kSeparation, 0.0, 0.0), "R (det +1)"};
  Figure mapped{renderer, Vec3(kSeparation, 0.0, 0.0), "M"};
  vtkSmartPointer<vtkTextActor> caption = makeCaption(Corner::TopLeft, kTextRgb, 15);
  Mat3 m{1.0};
  FontScaler fonts{renderer};

  Impl() {
    styleRenderer(renderer);
    useBlendedTranslucency(renderer);
    renderer->AddViewProp(caption);
    fonts.addAll();
    resetCamera();
  }

  void resetCamera() {
    auto* camera = renderer->GetActiveCamera();
    // From the front and a little above, both aircraft side by side (x to the right).
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetPosition(0.8, -3.7, 1.4);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetViewAngle(30.0);
    renderer->ResetCameraClippingRange(-3.0, 3.0, -3.0, 3.0, -3.0, 3.0);
  }

  void refresh(const Rotation& r) {
    rotated.show(r.matrix());
    mapped.show(m);
    const double det = glm::determinant(m);
    char det_text[64];
    std::snprintf(det_text, sizeof det_text, "M (det %+.3f)", std::abs(det) < 5e-4 ? 0.0 : det);
    mapped.name->SetInput(det_text);
    caption->SetInput(det < 0.0 ? "left: a rotation R; right: M, a mirror image (det < 0)\n"
                                  "no rotation turns the left aircraft into the right one"
                                : "left: a rotation R; right: the aircraft mapped by M");
  }
};

StudiedMatrixScene::StudiedMatrixScene() : impl_(std::make_unique<Impl>()) { impl_->refresh(Rotation::identity()); }
StudiedMatrixScene::~StudiedMatrixScene() = default;
vtkRenderer* StudiedMatrixScene::renderer() const { return impl_->renderer; }
void StudiedMatrixScene::resetCamera() { impl_->resetCamera(); }
void StudiedMatrixScene::update(const ViewState& state) {
  impl_->fonts.follow(state);
  impl_->m = state.studied_matrix;
  impl_->refresh(state.rotation);
}

}  // namespace rotlab::ui
