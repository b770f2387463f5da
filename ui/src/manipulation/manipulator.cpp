// The pane manipulators' factory (manipulator.hpp).

#include "manipulation/manipulator.hpp"

namespace rotlab::ui {

Manipulator::~Manipulator() = default;

std::unique_ptr<Manipulator> makeManipulator(Pane pane, Scene& scene) {
  (void)scene;
  switch (pane) {
    case Pane::Aircraft: return nullptr;
    case Pane::Gimbal: return nullptr;
    case Pane::Axis: return nullptr;
    case Pane::Sphere: return nullptr;
  }
  return nullptr;
}

}  // namespace rotlab::ui
