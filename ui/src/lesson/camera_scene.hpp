#pragma once
// CameraScene (lesson key `camera: yes`, the camera's E(h, p, r) of eq. (7)): a camera turned
// by the current rotation, drawn in a world whose up is y: its body, its viewing frustum along
// its own -z, its up vector y and its axes x' y' z', the world axes and a floor under it. The
// caption reads the rotation as head, pitch and roll (eq. (8)-(10), hidden while an exercise
// hides Euler angles). An aircraft (nose +x) would mislead here: turning the head about y
// dips its nose like a pitch. VTK only in the .cpp.

#include <rotlab/ui/scene.hpp>

#include <rotlab/rotlab.hpp>

#include <array>
#include <memory>

namespace rotlab::ui {

/// The frustum's colour (gold, 8-bit (242, 191, 13), hue 46 deg); no other object of the
/// scene uses it.
inline constexpr Rgb kCameraFrustumRgb = {242.0 / 255.0, 191.0 / 255.0, 13.0 / 255.0};

class CameraScene final : public Scene {
 public:
  CameraScene();
  ~CameraScene() override;
  vtkRenderer* renderer() const override;
  void update(const ViewState& state) override;
  std::string title() const override { return "Camera"; }
  void resetCamera() override;
  bool acceptsManipulation() const override { return false; }  // a camera, not the aircraft's mesh: orbit only

  /// The frustum as drawn, in world coordinates: the eye (its apex), then the four corners
  /// of its far rectangle (right-up, left-up, left-down, right-down as the camera sees them),
  /// then the tip of the up marker over that rectangle's top edge.
  std::array<Vec3, 6> frustumPointsWorld() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rotlab::ui
