#include "scenes/aircraft_model.hpp"

#include "scenes/vtk_util.hpp"

#include <vtkAbstractPolyDataReader.h>
#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkAssembly.h>
#include <vtkCellArray.h>
#include <vtkMatrix4x4.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkProp3DCollection.h>
#include <vtkSTLReader.h>
#include <vtkSphereSource.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkTriangleFilter.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace rotlab::ui::detail {
namespace {

using Ring = std::vector<Vec3>;

// A closed surface through closed rings of equal size, capped at both ends by fans.
vtkSmartPointer<vtkPolyData> loft(const std::vector<Ring>& rings) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  const auto n = static_cast<vtkIdType>(rings.front().size());
  for (const Ring& ring : rings)
    for (const Vec3& p : ring) points->InsertNextPoint(p.x, p.y, p.z);
  for (vtkIdType k = 0; k + 1 < static_cast<vtkIdType>(rings.size()); ++k) {
    for (vtkIdType i = 0; i < n; ++i) {
      const vtkIdType a = k * n + i, b = k * n + (i + 1) % n;
      const vtkIdType c = (k + 1) * n + (i + 1) % n, d = (k + 1) * n + i;
      const vtkIdType t1[3] = {a, b, c};
      const vtkIdType t2[3] = {a, c, d};
      polys->InsertNextCell(3, t1);
      polys->InsertNextCell(3, t2);
    }
  }
  for (const bool first : {true, false}) {
    const Ring& ring = first ? rings.front() : rings.back();
    Vec3 centre(0.0);
    for (const Vec3& p : ring) centre += p;
    centre /= static_cast<double>(ring.size());
    const vtkIdType c = points->InsertNextPoint(centre.x, centre.y, centre.z);
    const vtkIdType base = first ? 0 : (static_cast<vtkIdType>(rings.size()) - 1) * n;
    for (vtkIdType i = 0; i < n; ++i) {
      const vtkIdType t[3] = {c, base + (i + 1) % n, base + i};
      polys->InsertNextCell(3, t);
    }
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(polys);
  // Outward normals, split at sharp edges (wing tips, trailing edges) for crisp shading.
  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
  normals->SetInputData(data);
  normals->SetFeatureAngle(50.0);
  normals->SplittingOn();
  normals->ConsistencyOn();
  normals->AutoOrientNormalsOn();
  normals->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(normals->GetOutput());
  return out;
}

// Symmetric NACA 00xx half thickness (closed trailing edge) at chord fraction xi.
double nacaHalfThickness(double xi, double thickness) {
  return 5.0 * thickness *
         (0.2969 * std::sqrt(xi) - 0.1260 * xi - 0.3516 * xi * xi + 0.2843 * xi * xi * xi -
          0.1036 * xi * xi * xi * xi);
}

// Airfoil outline as (chord fraction, half thickness in chords): upper surface from the
// trailing edge to the leading edge, then the lower surface back (trailing edge once).
std::vector<std::pair<double, double>> airfoil(double thickness, int stations = 14) {
  std::vector<double> xi;
  for (int i = 0; i < stations; ++i)
    xi.push_back(0.5 * (1.0 - std::cos(kPi * i / (stations - 1))));  // dense at both edges
  std::vector<std::pair<double, double>> out;
  for (int i = stations - 1; i >= 0; --i) out.emplace_back(xi[i], nacaHalfThickness(xi[i], thickness));
  for (int i = 1; i < stations - 1; ++i) out.emplace_back(xi[i], -nacaHalfThickness(xi[i], thickness));
  return out;
}

struct Station {
  double span;           // y for a wing, z for a fin
  double leading_edge_x;
  double chord;
  double offset;         // z for a wing (dihedral), y for a fin
};

// A lifting surface through its stations: horizontal (wing, tailplane: thickness along z)
// or vertical (fin: thickness along y).
vtkSmartPointer<vtkPolyData> liftingSurface(const std::vector<Station>& stations,
                                            double thickness, bool vertical) {
  const auto outline = airfoil(thickness);
  std::vector<Ring> rings;
  for (const Station& s : stations) {
    Ring ring;
    for (const auto& [xi, h] : outline) {
      const double x = s.leading_edge_x - xi * s.chord;
      ring.push_back(vertical ? Vec3(x, s.offset + h * s.chord, s.span)
                              : Vec3(x, s.span, s.offset + h * s.chord));
    }
    rings.push_back(ring);
  }
  return loft(rings);
}

vtkSmartPointer<vtkPolyData> fuselage() {
  // Radius profile along x: rounded nose (x > 0.28), cylinder, tail cone tapering and rising
  // to the fin (x < -0.12). Cross-sections are ellipses slightly taller than wide.
  const double radius = 0.062;
  std::vector<Ring> rings;
  const int sections = 44, around = 28;
  for (int k = 0; k < sections; ++k) {
    const double x = -0.5 + 1.0 * k / (sections - 1);
    double r = radius, zc = 0.0;
    if (x > 0.28) {
      const double u = std::min((x - 0.28) / 0.22, 1.0);
      r = radius * std::sqrt(std::max(1.0 - u * u, 0.0));
    } else if (x < -0.12) {
      const double u = (-0.12 - x) / 0.38;  // 0 at the cone's start, 1 at the tail
      r = radius * (1.0 - 0.78 * u);
      zc = 0.035 * u * u;
    }
    r = std::max(r, 0.004);
    Ring ring;
    for (int i = 0; i < around; ++i) {
      const double a = 2.0 * kPi * i / around;
      ring.emplace_back(x, r * std::cos(a), zc + 1.08 * r * std::sin(a));
    }
    rings.push_back(ring);
  }
  return loft(rings);
}

vtkSmartPointer<vtkPolyData> ellipsoid(const Vec3& centre, const Vec3& radii, int resolution) {
  auto sphere = vtkSmartPointer<vtkSphereSource>::New();
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->SetRadius(1.0);
  auto t = vtkSmartPointer<vtkTransform>::New();
  t->Translate(centre.x, centre.y, centre.z);
  t->Scale(radii.x, radii.y, radii.z);
  auto f = vtkSmartPointer<vtkTransformPolyDataFilter>::New();
  f->SetInputConnection(sphere->GetOutputPort());
  f->SetTransform(t);
  f->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(f->GetOutput());
  return out;
}

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

std::vector<AircraftPart> buildAircraftParts() {
  const Rgb hull = {0.90, 0.91, 0.93};
  const Rgb surfaces = {0.62, 0.67, 0.74};
  // A coloured tail tells up from down; deep red, far in hue from the gimbal-lock orange.
  const Rgb fin = {0.72, 0.10, 0.16};
  std::vector<AircraftPart> parts;
  parts.push_back({"fuselage", fuselage(), hull, 0.35});
  // Low wing with sweep, taper and 5 deg dihedral; span 0.96.
  const double half_span = 0.48, dihedral = std::tan(degToRad(5.0));
  parts.push_back({"wing",
                   liftingSurface({{-half_span, 0.02, 0.11, -0.025 + half_span * dihedral},
                                   {0.0, 0.14, 0.28, -0.025},
                                   {half_span, 0.02, 0.11, -0.025 + half_span * dihedral}},
                                  0.12, false),
                   surfaces, 0.3});
  parts.push_back({"tailplane",
                   liftingSurface({{-0.19, -0.39, 0.065, 0.03},
                                   {0.0, -0.33, 0.13, 0.03},
                                   {0.19, -0.39, 0.065, 0.03}},
                                  0.10, false),
                   surfaces, 0.3});
  parts.push_back({"fin",
                   liftingSurface({{0.02, -0.30, 0.17, 0.0}, {0.24, -0.42, 0.075, 0.0}}, 0.10, true),
                   fin, 0.3});
  parts.push_back({"canopy", ellipsoid({0.24, 0.0, 0.045}, {0.12, 0.042, 0.055}, 28),
                   {0.10, 0.22, 0.45}, 0.9});
  // Navigation lights: red on the left (port, +y) wing tip, green on the right.
  parts.push_back({"port light", ellipsoid({0.0, half_span + 0.004, -0.025 + half_span * dihedral},
                                           Vec3(0.018), 12),
                   {0.95, 0.05, 0.05}, 0.5});
  parts.push_back({"starboard light",
                   ellipsoid({0.0, -half_span - 0.004, -0.025 + half_span * dihedral}, Vec3(0.018), 12),
                   {0.05, 0.85, 0.15}, 0.5});
  return parts;
}

vtkSmartPointer<vtkPolyData> readModelFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw IoError("model file '" + path + "' does not exist");
  if (!fs::is_regular_file(path, ec)) throw IoError("model file '" + path + "' is not a regular file");
  if (fs::file_size(path, ec) == 0 || ec) throw InputError("model file '" + path + "' is empty");
  if (!std::ifstream(path).good()) throw IoError("model file '" + path + "' cannot be read");

  const std::string ext = lowerExtension(path);
  vtkSmartPointer<vtkAbstractPolyDataReader> reader;
  if (ext == ".obj") reader = vtkSmartPointer<vtkOBJReader>::New();
  else if (ext == ".stl") reader = vtkSmartPointer<vtkSTLReader>::New();
  else if (ext == ".ply") reader = vtkSmartPointer<vtkPLYReader>::New();
  else
    throw InputError("model file '" + path + "' has an unsupported type '" + ext +
                             "' (expected .obj, .stl or .ply)");
  reader->SetFileName(path.c_str());
  // The reader's own complaint goes into our message instead of VTK's log on stderr.
  std::string reader_message;
  auto catcher = vtkSmartPointer<vtkCallbackCommand>::New();
  catcher->SetClientData(&reader_message);
  catcher->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    auto* text = static_cast<std::string*>(client);
    if (text->empty() && call != nullptr) *text = static_cast<const char*>(call);
  });
  for (vtkObject* o : std::initializer_list<vtkObject*>{reader, reader->GetExecutive()}) {
    o->AddObserver(vtkCommand::ErrorEvent, catcher);
    o->AddObserver(vtkCommand::WarningEvent, catcher);
  }
  reader->Update();
  vtkSmartPointer<vtkPolyData> raw = reader->GetOutput();
  if (raw == nullptr || raw->GetNumberOfPoints() == 0 || raw->GetNumberOfPolys() == 0) {
    // VTK's text is "ERROR: In <file>, line <n>\nvtkSTLReader (0x...): <what>\n": keep <what>.
    std::string detail;
    if (const auto colon = reader_message.find("): "); colon != std::string::npos) {
      detail = reader_message.substr(colon + 3);
      detail = detail.substr(0, detail.find('\n'));
    }
    throw InputError("model file '" + path + "' contains no surface (no points or faces could be read" +
                             (detail.empty() ? std::string(")") : "; the reader said: " + detail + ")"));
  }

  double b[6];
  raw->GetBounds(b);
  for (double v : b)
    if (!std::isfinite(v)) throw InputError("model file '" + path + "' has non-finite coordinates");
  const double extent = std::max({b[1] - b[0], b[3] - b[2], b[5] - b[4]});
  if (!(extent > 0.0)) throw InputError("model file '" + path + "' is degenerate (all points coincide)");

  // Centre on the bounding box and scale the largest extent to 1, like the built-in aircraft.
  auto t = vtkSmartPointer<vtkTransform>::New();
  t->Scale(1.0 / extent, 1.0 / extent, 1.0 / extent);
  t->Translate(-0.5 * (b[0] + b[1]), -0.5 * (b[2] + b[3]), -0.5 * (b[4] + b[5]));
  auto tf = vtkSmartPointer<vtkTransformPolyDataFilter>::New();
  tf->SetInputData(raw);
  tf->SetTransform(t);
  auto tri = vtkSmartPointer<vtkTriangleFilter>::New();
  tri->SetInputConnection(tf->GetOutputPort());
  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
  normals->SetInputConnection(tri->GetOutputPort());
  normals->SetFeatureAngle(45.0);
  normals->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(normals->GetOutput());
  return out;
}

AircraftProp::AircraftProp()
    : assembly_(vtkSmartPointer<vtkAssembly>::New()), builtin_(buildAircraftParts()) {
  assembly_->SetUserMatrix(vtkSmartPointer<vtkMatrix4x4>::New());
  rebuild(builtin_);
}

void AircraftProp::rebuild(const std::vector<AircraftPart>& parts) {
  // Keep a copy of the parts' actors out of the assembly, then add the new ones.
  auto* old = assembly_->GetParts();
  old->InitTraversal();
  std::vector<vtkProp3D*> to_remove;
  for (vtkProp3D* p = old->GetNextProp3D(); p != nullptr; p = old->GetNextProp3D()) to_remove.push_back(p);
  for (vtkProp3D* p : to_remove) assembly_->RemovePart(p);
  for (const AircraftPart& part : parts) {
    auto actor = ghost_ ? makeActor(part.mesh, ghost_color_, ghost_opacity_, 0.0)
                        : makeActor(part.mesh, part.color, 1.0, part.specular);
    assembly_->AddPart(actor);
  }
  assembly_->Modified();
}

void AircraftProp::setPose(const Mat3& rotation, double scale, const Vec3& centre) {
  setMatrix(assembly_->GetUserMatrix(), rotation, Vec3(scale), centre);
}

void AircraftProp::setGhost(const Rgb& color, double opacity) {
  ghost_ = true;
  ghost_color_ = color;
  ghost_opacity_ = opacity;
  rebuild(builtin_);
}

void AircraftProp::useBuiltIn() { rebuild(builtin_); }

void AircraftProp::useMesh(vtkPolyData* mesh) {
  rebuild({{"model", mesh, {0.85, 0.86, 0.9}, 0.3}});
}

}  // namespace rotlab::ui::detail
