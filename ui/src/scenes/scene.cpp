#include <rotlab/ui/scene.hpp>

#include "scenes/scene_factories.hpp"

#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>

namespace rotlab::ui {

Scene::~Scene() = default;

std::unique_ptr<Scene> makeScene(Pane kind) {
  switch (kind) {
    case Pane::Aircraft: return std::make_unique<AircraftScene>();
    case Pane::Gimbal: return detail::makeGimbalScene();
    case Pane::Axis: return detail::makeAxisScene();
    case Pane::Sphere: return detail::makeSphereScene();
  }
  return std::make_unique<AircraftScene>();
}

std::vector<std::string> sceneTexts(const Scene& scene) {
  std::vector<vtkRenderer*> renderers{scene.renderer()};
  for (vtkRenderer* inset : scene.insetRenderers()) renderers.push_back(inset);
  std::vector<std::string> texts;
  for (vtkRenderer* renderer : renderers) {
    vtkPropCollection* props = renderer->GetViewProps();
    props->InitTraversal();
    while (vtkProp* prop = props->GetNextProp()) {
      auto* text = vtkTextActor::SafeDownCast(prop);
      if (text != nullptr && text->GetVisibility() != 0 && text->GetInput() != nullptr) texts.emplace_back(text->GetInput());
    }
  }
  return texts;
}

void addSceneToWindow(Scene& scene, vtkRenderWindow* window) {
  window->AddRenderer(scene.renderer());
  for (vtkRenderer* inset : scene.insetRenderers()) window->AddRenderer(inset);
}

void removeSceneFromWindow(Scene& scene, vtkRenderWindow* window) {
  for (vtkRenderer* inset : scene.insetRenderers()) window->RemoveRenderer(inset);
  window->RemoveRenderer(scene.renderer());
}

Rgb methodColor(InterpolationMethod method) {
  // Five hues far apart (and none the gimbal highlight's orange nor the axis' magenta).
  switch (method) {
    case InterpolationMethod::Slerp: return {0.95, 0.15, 0.15};       // red
    case InterpolationMethod::Nlerp: return {0.15, 0.85, 0.95};       // cyan
    case InterpolationMethod::EulerLerp: return {0.25, 0.85, 0.20};   // green
    case InterpolationMethod::MatrixLerp: return {0.98, 0.85, 0.10};  // yellow
    case InterpolationMethod::Squad: return {0.60, 0.35, 1.00};       // violet
  }
  return {1.0, 1.0, 1.0};
}

std::string methodName(InterpolationMethod method) {
  switch (method) {
    case InterpolationMethod::Slerp: return "slerp";
    case InterpolationMethod::Nlerp: return "nlerp";
    case InterpolationMethod::EulerLerp: return "Euler-angle lerp";
    case InterpolationMethod::MatrixLerp: return "matrix lerp";
    case InterpolationMethod::Squad: return "SQUAD";
  }
  return "?";
}

}  // namespace rotlab::ui
