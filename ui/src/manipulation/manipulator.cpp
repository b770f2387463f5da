// The pane manipulators' factory (manipulator.hpp).

#include "manipulation/manipulator.hpp"

#include "manipulation/aircraft_manipulator.hpp"
#include "manipulation/axis_manipulator.hpp"
#include "manipulation/gimbal_manipulator.hpp"
#include "manipulation/sphere_manipulator.hpp"

namespace rotlab::ui {

Manipulator::~Manipulator() = default;

std::unique_ptr<Manipulator> makeManipulator(Pane pane, Scene& scene) {
  if (!scene.acceptsManipulation()) return nullptr;
  switch (pane) {
    case Pane::Aircraft: return makeAircraftManipulator(scene);
    case Pane::Gimbal: return makeGimbalManipulator(scene);
    case Pane::Axis: return makeAxisManipulator(scene);
    case Pane::Sphere: return makeSphereManipulator(scene);
  }
  return nullptr;
}

}  // namespace rotlab::ui
