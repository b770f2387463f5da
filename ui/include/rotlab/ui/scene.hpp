#pragma once
// The four VTK scenes of the explorer ("The panes"), behind one small interface.
//
// A Scene owns a vtkRenderer (and possibly inset renderers) with everything it draws. The
// model fills a ViewState (view_state.hpp) and calls update() on every change - on every
// slider move - so update() only changes actor matrices and small polylines; big meshes are
// built once in the constructor. Scenes know nothing of Qt. VTK types are only forward
// declared here; the implementations live in the scenes' .cpp files.
//
// Hosting a scene: add renderer() to a vtkRenderWindow, then every insetRenderers() entry
// (each has its own viewport, drawn over the main one in the order given), e.g. with
// addSceneToWindow(). Insets follow the main camera's direction (an observer copies it) and
// are not interactive, so mouse interaction anywhere in the pane turns the main view. Texts
// scale with the pane's logical height (pixels * 72 / window DPI).

#include <rotlab/ui/view_state.hpp>

#include <rotlab/views.hpp>

#include <array>
#include <memory>
#include <string>
#include <vector>

class vtkRenderer;
class vtkRenderWindow;

namespace rotlab::ui {

/// An RGB colour with components in [0, 1].
using Rgb = std::array<double, 3>;

// Colours that tests (and the documentation) rely on. Each is drawn with VTK lighting, so
// rendered pixels are this hue at varying brightness; tests look for the hue and saturation.

/// Gimbal scene: the two rings whose rotation axes have become aligned (the outer and the
/// inner ring) and the "gimbal lock" notice, while ViewState::gimbal_near_lock is set.
/// Vivid orange, 8-bit (255, 128, 0), hue 30 deg; no other gimbal-scene object uses it.
inline constexpr Rgb kGimbalLockHighlightRgb = {1.0, 128.0 / 255.0, 0.0};
/// Axis scene: the arrow of the rotation axis r (eq. (11)-(15)). Magenta, 8-bit (220, 0, 220).
inline constexpr Rgb kRotationAxisRgb = {220.0 / 255.0, 0.0, 220.0 / 255.0};
/// Sphere scene: one colour per interpolation method (traces, time marks, legend, S^3 path).
Rgb methodColor(InterpolationMethod method);
/// "slerp", "nlerp", "Euler-angle lerp", "matrix lerp", "SQUAD".
std::string methodName(InterpolationMethod method);

class Scene {
 public:
  virtual ~Scene();
  /// The main renderer (full viewport). The scene keeps ownership.
  virtual vtkRenderer* renderer() const = 0;
  /// Extra renderers with their own small viewports (the sphere scene's S^3 inset, bottom
  /// right, viewport (0.64, 0) - (1, 0.5)); empty for most scenes. Add them to the same
  /// window after renderer(); a caller tiling several scenes maps these viewports into the
  /// scene's cell.
  virtual std::vector<vtkRenderer*> insetRenderers() const { return {}; }
  /// Shows the state: called on every change, cheap (matrices and small polylines only).
  virtual void update(const ViewState& state) = 0;
  /// The pane's title, e.g. "Aircraft", "Euler gimbals", "Rotation axis", "Sphere".
  virtual std::string title() const = 0;
  /// Puts the camera back to the scene's default view (the one a fresh scene has).
  virtual void resetCamera() = 0;
  /// Whether the pane kind's direct manipulation (makeManipulator()) fits this picture; a
  /// scene drawing something else under that kind (the studied matrix) only orbits.
  virtual bool acceptsManipulation() const { return true; }
};

/// One of the four scenes. For the aircraft pane prefer AircraftScene directly when the
/// user may load a model file (loadModel()).
std::unique_ptr<Scene> makeScene(Pane kind);

/// Adds renderer() and then insetRenderers() to the window (which does not take ownership:
/// the scene must outlive its use in the window, or be removed first).
void addSceneToWindow(Scene& scene, vtkRenderWindow* window);
void removeSceneFromWindow(Scene& scene, vtkRenderWindow* window);

/// The text of every visible text actor in the scene's renderers (captions, labels, and what a
/// manipulator added), in the renderers' order: what the pane writes, read back for checks.
std::vector<std::string> sceneTexts(const Scene& scene);

/// The aircraft pane: the procedural aircraft (or a loaded model), body axes x' y' z' (dark,
/// thin) and world axes x y z (bright), labelled, a ground grid, the optional translucent
/// ghost of ViewState::start_rotation.
class AircraftScene final : public Scene {
 public:
  AircraftScene();
  ~AircraftScene() override;
  vtkRenderer* renderer() const override;
  void update(const ViewState& state) override;
  std::string title() const override { return "Aircraft"; }
  void resetCamera() override;

  /// Replaces the built-in aircraft by a model file (.obj, .stl or .ply, by extension,
  /// case-insensitive), centred on its bounding box and scaled so its largest extent is 1,
  /// the size of the built-in aircraft. The model's own axes are taken as body axes (nose
  /// +x, left wing +y, up +z). Throws IoError naming the file for a missing or unreadable
  /// file, InputError for an empty or unsupported one; the current model then stays.
  /// update() follows ViewState::aircraft_model_path (loading it when it differs).
  void loadModel(const std::string& path);
  /// Back to the built-in procedural aircraft.
  void useBuiltInModel();
  /// The loaded file's path, or empty for the built-in aircraft.
  std::string modelPath() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rotlab::ui
