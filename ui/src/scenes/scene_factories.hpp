#pragma once
// Private: the constructors of the scenes without a public class (makeScene uses them).

#include <rotlab/ui/scene.hpp>

#include <memory>

namespace rotlab::ui::detail {
std::unique_ptr<Scene> makeGimbalScene();
std::unique_ptr<Scene> makeAxisScene();
std::unique_ptr<Scene> makeSphereScene();
}  // namespace rotlab::ui::detail
