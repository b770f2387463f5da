// The pane's hint line (pane_hint.hpp).

#include "manipulation/pane_hint.hpp"

#include "scenes/vtk_util.hpp"

#include <vtkRenderer.h>
#include <vtkTextActor.h>

namespace rotlab::ui {

struct PaneHint::Impl {
  vtkRenderer* renderer = nullptr;
  vtkSmartPointer<vtkTextActor> actor;
  std::string text;
};

PaneHint::PaneHint(Scene& scene, const std::string& text) : impl_(std::make_unique<Impl>()) {
  impl_->renderer = scene.renderer();
  impl_->text = text;
  // Dimmer than the captions: a hint, not a reading.
  const auto corner = scene.insetRenderers().empty() ? detail::Corner::BottomRight : detail::Corner::BottomLeft;
  impl_->actor = detail::makeCaption(corner, {0.78, 0.80, 0.86}, 11);
  impl_->actor->SetInput(text.c_str());
  impl_->renderer->AddViewProp(impl_->actor);
}

PaneHint::~PaneHint() { impl_->renderer->RemoveViewProp(impl_->actor); }

std::string PaneHint::text() const { return impl_->text; }

void PaneHint::setVisible(bool visible) { impl_->actor->SetVisibility(visible ? 1 : 0); }

bool PaneHint::isVisible() const { return impl_->actor->GetVisibility() != 0; }

}  // namespace rotlab::ui
