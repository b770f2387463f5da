// The drags' curved arrow (turn_arrow.hpp).

#include "manipulation/turn_arrow.hpp"

#include "manipulation/manipulator.hpp"
#include "scenes/vtk_util.hpp"

#include <rotlab/rotation.hpp>

#include <vtkConeSource.h>
#include <vtkMatrix4x4.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <vector>

namespace rotlab::ui {

namespace {
constexpr int kArcSamples = 32;
constexpr double kTubeRadius = 0.014;
constexpr double kHeadLength = 0.1;
constexpr double kHeadRadius = 0.038;
}  // namespace

struct TurnArrow::Impl {
  vtkRenderer* renderer;
  detail::TubeLine arc{kTubeRadius, kDragFeedbackRgb};
  vtkSmartPointer<vtkActor> head;
  bool shown = false;

  explicit Impl(vtkRenderer* r) : renderer(r) {
    auto cone = vtkSmartPointer<vtkConeSource>::New();
    cone->SetHeight(kHeadLength);
    cone->SetRadius(kHeadRadius);
    cone->SetResolution(20);
    cone->SetDirection(1.0, 0.0, 0.0);
    cone->SetCenter(0.5 * kHeadLength, 0.0, 0.0);  // base at the origin, tip at +x
    head = detail::makeActor(nullptr, kDragFeedbackRgb);
    head->GetMapper()->SetInputConnection(cone->GetOutputPort());
    head->SetUserMatrix(vtkSmartPointer<vtkMatrix4x4>::New());
    for (vtkActor* a : {arc.actor.Get(), head.Get()}) a->GetProperty()->SetLighting(false);
  }
  ~Impl() { setShown(false); }

  void setShown(bool on) {
    if (on == shown) return;
    shown = on;
    for (vtkActor* a : {arc.actor.Get(), head.Get()}) {
      if (on) renderer->AddActor(a);
      else renderer->RemoveActor(a);
    }
  }
};

TurnArrow::TurnArrow(Scene& scene) : impl_(std::make_unique<Impl>(scene.renderer())) {}
TurnArrow::~TurnArrow() = default;
TurnArrow::TurnArrow(TurnArrow&&) noexcept = default;
TurnArrow& TurnArrow::operator=(TurnArrow&&) noexcept = default;

void TurnArrow::show(const Vec3& axis, const Vec3& start, double angle_rad) {
  const Vec3 u = glm::normalize(axis);
  // The arc stops where the head's base begins, so the cone ends the arrow.
  const double radius = glm::length(start - glm::dot(start, u) * u);
  const double head_rad = radius > 0.0 ? kHeadLength / radius : 0.0;
  const double sense = angle_rad < 0.0 ? -1.0 : 1.0;
  const double arc_rad = sense * std::max(0.0, std::abs(angle_rad) - head_rad);
  std::vector<Vec3> points;
  for (int i = 0; i <= kArcSamples; ++i)
    points.push_back(Rotation::fromAxisAngle(u, arc_rad * i / kArcSamples).apply(start));
  impl_->arc.set({points});
  const Vec3 end = points.back();
  const Vec3 tangent = sense * glm::cross(u, end);
  if (glm::length(tangent) > 0.0)
    detail::setMatrix(impl_->head->GetUserMatrix(), detail::frameWithFirstAxis(glm::normalize(tangent)), Vec3(1.0), end);
  impl_->head->GetUserMatrix()->Modified();
  impl_->setShown(true);
}

void TurnArrow::hide() {
  if (impl_) impl_->setShown(false);
}

bool TurnArrow::visible() const { return impl_ && impl_->shown; }

}  // namespace rotlab::ui
