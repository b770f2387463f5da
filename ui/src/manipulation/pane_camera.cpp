// A pane's camera read from VTK, pick rays and projection (pane_camera.hpp).

#include "manipulation/pane_camera.hpp"

#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <glm/geometric.hpp>

namespace rotlab::ui {

Mat3 PaneCamera::worldToCamera() const {
  const Vec3 forward = glm::normalize(focal_point - position);
  const Vec3 right = glm::normalize(glm::cross(forward, view_up));
  const Vec3 up = glm::cross(right, forward);
  return matrixFromRows({right.x, right.y, right.z, up.x, up.y, up.z, -forward.x, -forward.y, -forward.z});
}

PaneCamera paneCamera(const Scene& scene) {
  vtkRenderer* renderer = scene.renderer();
  vtkCamera* camera = renderer->GetActiveCamera();
  PaneCamera out;
  double p[3];
  camera->GetPosition(p);
  out.position = {p[0], p[1], p[2]};
  camera->GetFocalPoint(p);
  out.focal_point = {p[0], p[1], p[2]};
  camera->GetViewUp(p);
  out.view_up = {p[0], p[1], p[2]};
  out.view_angle_deg = camera->GetViewAngle();
  out.parallel = camera->GetParallelProjection() != 0;
  out.parallel_scale = camera->GetParallelScale();
  const double* viewport = renderer->GetViewport();
  int width_px = 1, height_px = 1;
  if (vtkRenderWindow* window = renderer->GetRenderWindow()) {
    const int* size = window->GetSize();
    width_px = size[0];
    height_px = size[1];
  }
  out.viewport_x_px = viewport[0] * width_px;
  out.viewport_y_px = viewport[1] * height_px;
  out.viewport_width_px = (viewport[2] - viewport[0]) * width_px;
  out.viewport_height_px = (viewport[3] - viewport[1]) * height_px;
  return out;
}

namespace {
Vec3 displayToWorld(vtkRenderer* renderer, double x_px, double y_px, double depth) {
  renderer->SetDisplayPoint(x_px, y_px, depth);
  renderer->DisplayToWorld();
  const double* w = renderer->GetWorldPoint();
  const double h = w[3] != 0.0 ? w[3] : 1.0;
  return {w[0] / h, w[1] / h, w[2] / h};
}
}  // namespace

Ray pickRay(const Scene& scene, double x_px, double y_px) {
  vtkRenderer* renderer = scene.renderer();
  const Vec3 near_point = displayToWorld(renderer, x_px, y_px, 0.0);
  const Vec3 far_point = displayToWorld(renderer, x_px, y_px, 1.0);
  return {near_point, far_point - near_point};
}

std::optional<glm::dvec2> projectToDisplay(const Scene& scene, const Vec3& world) {
  vtkRenderer* renderer = scene.renderer();
  vtkCamera* camera = renderer->GetActiveCamera();
  double dop[3], pos[3];
  camera->GetDirectionOfProjection(dop);
  camera->GetPosition(pos);
  if (!camera->GetParallelProjection() &&
      glm::dot(world - Vec3(pos[0], pos[1], pos[2]), Vec3(dop[0], dop[1], dop[2])) <= 0.0)
    return std::nullopt;
  renderer->SetWorldPoint(world.x, world.y, world.z, 1.0);
  renderer->WorldToDisplay();
  const double* d = renderer->GetDisplayPoint();
  return glm::dvec2(d[0], d[1]);
}

}  // namespace rotlab::ui
