#pragma once
// The aircraft drawn by the aircraft and gimbal panes: a procedural mesh built once (fuselage
// lofted from elliptical sections, wings / tailplane / fin lofted from NACA 00xx sections,
// an ellipsoidal canopy, red and green navigation lights), or a user's OBJ/STL/PLY file.
// Body frame as in figure 3: nose +x, left (port) wing +y, fin up +z; length 1 (x in
// [-0.5, 0.5]).

#include <rotlab/ui/scene.hpp>

#include <rotlab/rotlab.hpp>

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkActor;
class vtkAssembly;
class vtkPolyData;

namespace rotlab::ui::detail {

struct AircraftPart {
  std::string name;  // "fuselage", "wing", "tailplane", "fin", "canopy", "port light", ...
  vtkSmartPointer<vtkPolyData> mesh;
  Rgb color;
  double specular;
};

/// The built-in aircraft's parts (built on each call; call once per scene).
std::vector<AircraftPart> buildAircraftParts();

/// Reads an OBJ, STL or PLY file (by extension), centres it on its bounding box and scales
/// it so its largest extent is 1, with normals. Throws IoError naming the file for a missing
/// or unreadable file, InputError for an empty, unsupported or degenerate one.
vtkSmartPointer<vtkPolyData> readModelFile(const std::string& path);

/// One aircraft in a scene: a vtkAssembly of part actors sharing one user matrix.
class AircraftProp {
 public:
  AircraftProp();
  vtkAssembly* prop() const { return assembly_; }
  /// Shows `rotation` at `scale` (the mesh has length 1) about `centre`.
  void setPose(const Mat3& rotation, double scale, const Vec3& centre = Vec3(0.0));
  /// Translucent, single-colour look (the ghost of the start orientation).
  void setGhost(const Rgb& color, double opacity);
  void useBuiltIn();
  void useMesh(vtkPolyData* mesh);

 private:
  void rebuild(const std::vector<AircraftPart>& parts);
  vtkSmartPointer<vtkAssembly> assembly_;
  std::vector<AircraftPart> builtin_;
  bool ghost_ = false;
  Rgb ghost_color_{};
  double ghost_opacity_ = 1.0;
};

}  // namespace rotlab::ui::detail
