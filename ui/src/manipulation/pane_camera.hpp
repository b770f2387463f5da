#pragma once
// A pane's camera as plain numbers (no VTK in this header), read from a scene's renderer, and
// the pick rays the manipulators cast through it.

#include <rotlab/arcball.hpp>
#include <rotlab/ui/scene.hpp>

#include <optional>

namespace rotlab::ui {

struct PaneCamera {
  Vec3 position{0.0};      // world coordinates
  Vec3 focal_point{0.0};
  Vec3 view_up{0.0, 0.0, 1.0};  // as VTK keeps it: orthogonal to the view direction
  double view_angle_deg = 30.0;  // vertical, perspective
  bool parallel = false;         // parallel projection (then parallel_scale: half the height)
  double parallel_scale = 1.0;
  // The renderer's viewport in display coordinates (device pixels, origin bottom left).
  double viewport_x_px = 0.0, viewport_y_px = 0.0, viewport_width_px = 1.0, viewport_height_px = 1.0;
  /// C, world to camera coordinates: rows the camera's right, up and backward (+z toward
  /// the viewer) directions.
  Mat3 worldToCamera() const;
};

/// The active camera of scene.renderer() and the renderer's viewport in its window.
PaneCamera paneCamera(const Scene& scene);

/// The world point at display position (x_px, y_px) on the near plane, and the direction away
/// from the camera through it (VTK's own display-to-world transform).
Ray pickRay(const Scene& scene, double x_px, double y_px);

/// The display position (device px, origin bottom left) of a world point (VTK's transform);
/// nothing for a point behind the camera.
std::optional<glm::dvec2> projectToDisplay(const Scene& scene, const Vec3& world);

}  // namespace rotlab::ui
