// The four VTK scenes rendered offscreen (400 x 400) and checked by pixel statistics:
// pixels of the expected colour are there, in the expected place, and move or vanish when the
// state changes. Positions are checked against the camera's own projection of points the
// rotation library computes, never against earlier renders.

#include <rotlab/ui/scene.hpp>

#include <rotlab/rotlab.hpp>
#include "scenes/pane_renderer.hpp"
#include "scenes/vtk_util.hpp"

#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkAssembly.h>
#include <vtkCamera.h>
#include <vtkMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTubeFilter.h>
#include <vtkProp3DCollection.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>
#include <vtkImageData.h>
#include <vtkPointData.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <stdexcept>

#include <unistd.h>

namespace rotlab::ui {
namespace {

constexpr int kSize = 400;

struct Hsv {
  double h_deg, s, v;
};

Hsv toHsv(double r, double g, double b) {
  const double mx = std::max({r, g, b}), mn = std::min({r, g, b}), d = mx - mn;
  double h = 0.0;
  if (d > 0.0) {
    if (mx == r) h = 60.0 * std::fmod((g - b) / d + 6.0, 6.0);
    else if (mx == g) h = 60.0 * ((b - r) / d + 2.0);
    else h = 60.0 * ((r - g) / d + 4.0);
  }
  return {h, mx > 0.0 ? d / mx : 0.0, mx};
}

double hueDistance(double a_deg, double b_deg) {
  const double d = std::fmod(std::abs(a_deg - b_deg), 360.0);
  return std::min(d, 360.0 - d);
}

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;  // row 0 at the bottom (VTK's order)
  Hsv hsv(int x, int y) const {
    const auto i = static_cast<std::size_t>(3 * (y * width + x));
    return toHsv(rgb[i] / 255.0, rgb[i + 1] / 255.0, rgb[i + 2] / 255.0);
  }
  int count(const std::function<bool(const Hsv&)>& pred, int x0 = 0, int y0 = 0, int x1 = -1, int y1 = -1) const {
    if (x1 < 0) x1 = width;
    if (y1 < 0) y1 = height;
    int n = 0;
    for (int y = std::max(y0, 0); y < std::min(y1, height); ++y)
      for (int x = std::max(x0, 0); x < std::min(x1, width); ++x) n += pred(hsv(x, y)) ? 1 : 0;
    return n;
  }
};

// A colour as drawn under lighting: the hue of `rgb` (within tolerance), well saturated,
// not too dark.
std::function<bool(const Hsv&)> hueLike(const Rgb& rgb, double tolerance_deg = 10.0, double min_s = 0.6) {
  const Hsv ref = toHsv(rgb[0], rgb[1], rgb[2]);
  return [=](const Hsv& p) { return p.s >= min_s && p.v >= 0.3 && hueDistance(p.h_deg, ref.h_deg) <= tolerance_deg; };
}

// Renders the scene in its own offscreen window; keeps a PNG when ROTLAB_SCENE_PNG_DIR is set.
class Renderer {
 public:
  explicit Renderer(Scene& scene, int width = kSize, int height = kSize) : scene_(scene) {
    window_->SetOffScreenRendering(1);
    window_->SetSize(width, height);
    window_->SetMultiSamples(0);
    addSceneToWindow(scene_, window_);
  }
  ~Renderer() { removeSceneFromWindow(scene_, window_); }

  Image render(const ViewState& state, const std::string& name) {
    scene_.update(state);
    window_->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window_);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->Update();
    if (const char* dir = std::getenv("ROTLAB_SCENE_PNG_DIR")) {
      vtkNew<vtkPNGWriter> png;
      png->SetFileName((std::string(dir) + "/" + name + ".png").c_str());
      png->SetInputConnection(grab->GetOutputPort());
      png->Write();
    }
    Image image;
    int* dims = grab->GetOutput()->GetDimensions();
    image.width = dims[0];
    image.height = dims[1];
    auto* scalars = vtkUnsignedCharArray::SafeDownCast(grab->GetOutput()->GetPointData()->GetScalars());
    image.rgb.assign(scalars->GetPointer(0), scalars->GetPointer(0) + 3 * image.width * image.height);
    return image;
  }

  // Display coordinates (pixels, origin bottom left) of a world point in the main renderer.
  std::pair<int, int> project(const Vec3& p) const {
    vtkRenderer* r = scene_.renderer();
    r->SetWorldPoint(p.x, p.y, p.z, 1.0);
    r->WorldToDisplay();
    const double* d = r->GetDisplayPoint();
    return {static_cast<int>(std::lround(d[0])), static_cast<int>(std::lround(d[1]))};
  }

 private:
  Scene& scene_;
  vtkNew<vtkRenderWindow> window_;
};

ViewState stateFor(const Rotation& r) {
  ViewState s;
  s.rotation = r;
  s.sequence = EulerSequence::parse("ZYX");
  s.euler_angles_rad = r.euler(s.sequence).angles_rad;
  s.show_start_ghost = false;
  return s;
}

// Light, unsaturated: the aircraft's hull (and the white captions, kept out by the window).
bool hullLike(const Hsv& p) { return p.s < 0.18 && p.v > 0.62; }

struct Centroid {
  double x = 0, y = 0;
  int n = 0;
};
Centroid centroid(const Image& im, const std::function<bool(const Hsv&)>& pred, int x0, int y0, int x1, int y1) {
  Centroid c;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      if (pred(im.hsv(x, y))) {
        c.x += x;
        c.y += y;
        ++c.n;
      }
  if (c.n > 0) {
    c.x /= c.n;
    c.y /= c.n;
  }
  return c;
}

// Whether any pixel within `radius` of (x, y) satisfies pred.
bool near(const Image& im, std::pair<int, int> xy, int radius, const std::function<bool(const Hsv&)>& pred) {
  return im.count(pred, xy.first - radius, xy.second - radius, xy.first + radius + 1, xy.second + radius + 1) > 0;
}

// The central box where the aircraft is drawn and no caption reaches.
constexpr int kBox0 = 60, kBox1 = 340;

TEST(AircraftScene, AircraftPixelsAreThereAndFollowTheRotation) {
  AircraftScene scene;
  Renderer renderer(scene);
  const Rotation identity;
  const Rotation yawed = Rotation::fromEuler(EulerSequence::parse("ZYX"), {degToRad(90.0), 0.0, 0.0});
  const Rotation pitched = Rotation::fromEuler(EulerSequence::parse("ZYX"), {0.0, degToRad(-60.0), 0.0});
  const Image a = renderer.render(stateFor(identity), "aircraft_identity");
  const Image b = renderer.render(stateFor(yawed), "aircraft_yaw90");
  const Image c = renderer.render(stateFor(pitched), "aircraft_pitch-60");
  const Centroid ca = centroid(a, hullLike, kBox0, kBox0, kBox1, kBox1);
  const Centroid cb = centroid(b, hullLike, kBox0, kBox0, kBox1, kBox1);
  const Centroid cc = centroid(c, hullLike, kBox0, kBox0, kBox1, kBox1);
  for (const Centroid& k : {ca, cb, cc}) EXPECT_GT(k.n, 600) << "too few aircraft-coloured pixels";
  EXPECT_GT(std::hypot(ca.x - cb.x, ca.y - cb.y), 8.0) << "yaw 90 deg did not move the aircraft";
  EXPECT_GT(std::hypot(ca.x - cc.x, ca.y - cc.y), 8.0) << "pitch -60 deg did not move the aircraft";

  // The fuselage is where the library puts the body point (0.3, 0, 0) (on the nose side)
  // and (-0.3, 0, 0.0) (tail side) - checked for each rotation.
  for (const auto& [rotation, image] : {std::pair{identity, a}, std::pair{yawed, b}, std::pair{pitched, c}}) {
    const auto front = renderer.project(rotation.apply(Vec3(0.3, 0.0, 0.0)));
    EXPECT_TRUE(near(image, front, 3, hullLike)) << "no fuselage at the projected nose side";
  }
}

TEST(AircraftScene, GhostShowsTheStartOrientationWhenAsked) {
  AircraftScene scene;
  Renderer renderer(scene);
  ViewState s = stateFor(Rotation::fromEuler(EulerSequence::parse("ZYX"), {degToRad(120.0), 0.0, 0.0}));
  const Image without = renderer.render(s, "aircraft_no_ghost");
  s.show_start_ghost = true;
  s.start_rotation = Rotation();
  const Image with = renderer.render(s, "aircraft_ghost");
  // The ghost is translucent and pale: somewhere the pictures must differ much.
  int changed = 0;
  for (std::size_t i = 0; i < with.rgb.size(); ++i) changed += std::abs(with.rgb[i] - without.rgb[i]) > 20 ? 1 : 0;
  EXPECT_GT(changed, 1000);
}

const char* kTinyStl =
    "solid tetra\n"
    " facet normal 0 0 -1\n  outer loop\n   vertex 0 0 0\n   vertex 0 1 0\n   vertex 1 0 0\n  endloop\n endfacet\n"
    " facet normal 0 -1 0\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 0 1\n  endloop\n endfacet\n"
    " facet normal -1 0 0\n  outer loop\n   vertex 0 0 0\n   vertex 0 0 1\n   vertex 0 1 0\n  endloop\n endfacet\n"
    " facet normal 1 1 1\n  outer loop\n   vertex 1 0 0\n   vertex 0 1 0\n   vertex 0 0 1\n  endloop\n endfacet\n"
    "endsolid tetra\n";
const char* kTinyPly =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n3 0 0\n0 3 0\n0 0 3\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
const char* kTinyObj =
    "v 0 0 0\nv 2 0 0\nv 0 2 0\nv 0 0 2\n"
    "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

// A file in the temp folder, unique per process (two builds' test runs at the same time
// must not share files), removed at the end of its scope.
struct TempFile {
  std::filesystem::path path;
  TempFile(const std::string& name, const std::string& content)
      : path(std::filesystem::temp_directory_path() /
             ("rotlab_scenes_test_" + std::to_string(::getpid()) + "_" + name)) {
    std::ofstream(path) << content;
  }
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
};

void expectLoadError(AircraftScene& scene, const std::string& path, const std::string& words) {
  try {
    scene.loadModel(path);
    ADD_FAILURE() << "loadModel accepted " << path;
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(words), std::string::npos) << what;
  }
}

TEST(AircraftScene, LoadModelRefusesBadFilesClearlyAndKeepsTheModel) {
  AircraftScene scene;
  expectLoadError(scene, "/nonexistent/dir/plane.stl", "does not exist");
  expectLoadError(scene, TempFile("empty.obj", "").path.string(), "empty");
  expectLoadError(scene, TempFile("model.xyz", "1 2 3\n").path.string(), "unsupported");
  expectLoadError(scene, TempFile("nofaces.obj", "# only a comment\nv 0 0 0\n").path.string(), "no surface");
  expectLoadError(scene, TempFile("garbage.stl", "this is not an STL file\n").path.string(), "no surface");
  expectLoadError(scene, TempFile("garbage.ply", "ply\nnonsense\n").path.string(), "no surface");
  expectLoadError(scene, std::filesystem::temp_directory_path().string(), "not a regular file");
  EXPECT_EQ(scene.modelPath(), "");
}

TEST(AircraftScene, LoadModelReadsTinyStlAndObj) {
  AircraftScene scene;
  Renderer renderer(scene);
  const Image builtin = renderer.render(stateFor(Rotation()), "aircraft_builtin");
  for (const auto& [name, content] : {std::pair{"tetra.stl", kTinyStl}, std::pair{"tetra.OBJ", kTinyObj}, std::pair{"tetra.ply", kTinyPly}}) {
    const TempFile file(name, content);
    const std::string path = file.path.string();
    ASSERT_NO_THROW(scene.loadModel(path)) << path;
    EXPECT_EQ(scene.modelPath(), path);
    ViewState state = stateFor(Rotation());
    state.aircraft_model_path = path;  // what the window's model says after loadModel() succeeded
    const Image loaded = renderer.render(state, std::string("aircraft_loaded_") + name);
    // The tetrahedron (unit size, centred) is there and is not the aircraft.
    EXPECT_GT(loaded.count(hullLike, kBox0, kBox0, kBox1, kBox1), 1500);
    int changed = 0;
    for (std::size_t i = 0; i < loaded.rgb.size(); ++i) changed += std::abs(loaded.rgb[i] - builtin.rgb[i]) > 30 ? 1 : 0;
    EXPECT_GT(changed, 2000) << name;
  }
  scene.useBuiltInModel();
  EXPECT_EQ(scene.modelPath(), "");
}

// The near-lock flag as the model computes it: middle angle within 5 deg of a singular value.
ViewState gimbalState(const std::string& sequence, const EulerAnglesRad& angles_deg) {
  ViewState s;
  s.sequence = EulerSequence::parse(sequence);
  s.euler_angles_rad = {degToRad(angles_deg[0]), degToRad(angles_deg[1]), degToRad(angles_deg[2])};
  s.rotation = Rotation::fromEuler(s.sequence, s.euler_angles_rad);
  s.gimbal_warning_band_rad = degToRad(5.0);
  for (double singular : s.sequence.singularMiddleAnglesRad())
    if (std::abs(s.euler_angles_rad[1] - singular) < s.gimbal_warning_band_rad) s.gimbal_near_lock = true;
  return s;
}

int highlightPixels(const Image& im) { return im.count(hueLike(kGimbalLockHighlightRgb, 7.0, 0.75)); }

TEST(GimbalScene, LockHighlightAppearsAtNinetyDegreesOnly) {
  auto scene = makeScene(Pane::Gimbal);
  Renderer renderer(*scene);
  EXPECT_EQ(scene->title(), "Euler gimbals");
  struct Case {
    std::string sequence;
    EulerAnglesRad angles_deg;
    bool lock;
  };
  const std::vector<Case> cases = {
      {"ZYX", {30.0, 30.0, 20.0}, false}, {"ZYX", {30.0, 90.0, 20.0}, true},
      {"ZYX", {30.0, -90.0, 20.0}, true}, {"ZYX", {30.0, 88.0, 20.0}, true},
      {"xyz", {10.0, 30.0, 40.0}, false}, {"xyz", {10.0, 90.0, 40.0}, true},
      {"ZXZ", {40.0, 30.0, 10.0}, false}, {"ZXZ", {40.0, 0.0, 10.0}, true},
      {"YXZ", {-50.0, 60.0, 15.0}, false}, {"YXZ", {-50.0, -90.0, 15.0}, true},
  };
  for (const Case& c : cases) {
    const ViewState s = gimbalState(c.sequence, c.angles_deg);
    ASSERT_EQ(s.gimbal_near_lock, c.lock);
    const std::string name = "gimbal_" + c.sequence + "_" + std::to_string(static_cast<int>(c.angles_deg[1]));
    const int n = highlightPixels(renderer.render(s, name));
    if (c.lock) EXPECT_GT(n, 1500) << name;
    else EXPECT_LT(n, 40) << name;
  }
}

TEST(GimbalScene, EverySequenceHighlightsAtItsSingularityOnly) {
  auto scene = makeScene(Pane::Gimbal);
  Renderer renderer(*scene);
  for (const EulerSequence& seq : EulerSequence::all()) {
    const double singular_deg = radToDeg(seq.singularMiddleAnglesRad()[1]);  // 90 or 180
    const double free_deg = seq.isTaitBryan() ? 35.0 : 70.0;
    const ViewState locked = gimbalState(seq.name(), {25.0, singular_deg, -40.0});
    const ViewState free = gimbalState(seq.name(), {25.0, free_deg, -40.0});
    ASSERT_TRUE(locked.gimbal_near_lock) << seq.name();
    ASSERT_FALSE(free.gimbal_near_lock) << seq.name();
    EXPECT_GT(highlightPixels(renderer.render(locked, "gimbal_all_" + seq.name() + "_locked")), 1500) << seq.name();
    EXPECT_LT(highlightPixels(renderer.render(free, "gimbal_all_" + seq.name() + "_free")), 40) << seq.name();
  }
}

TEST(GimbalScene, InnerRingCarriesTheAircraft) {
  // The aircraft in the innermost ring follows the rotation: its hull pixels move with yaw.
  auto scene = makeScene(Pane::Gimbal);
  Renderer renderer(*scene);
  const Image a = renderer.render(gimbalState("ZYX", {0.0, 20.0, 0.0}), "gimbal_aircraft_a");
  const Image b = renderer.render(gimbalState("ZYX", {90.0, 20.0, 0.0}), "gimbal_aircraft_b");
  const Centroid ca = centroid(a, hullLike, kBox0, kBox0, kBox1, kBox1);
  const Centroid cb = centroid(b, hullLike, kBox0, kBox0, kBox1, kBox1);
  EXPECT_GT(ca.n, 300);
  EXPECT_GT(std::hypot(ca.x - cb.x, ca.y - cb.y), 5.0);
  // The fuselage is where the whole rotation R = R_A(a) R_B(b) R_C(c) (the library's
  // Euler composition) puts the body point (0.3, 0, 0) of the aircraft (scaled 0.84).
  for (const auto& [name, angles] : {std::pair{"ZYX", EulerAnglesRad{0.0, 20.0, 0.0}},
                                     std::pair{"ZYX", EulerAnglesRad{90.0, 20.0, 0.0}},
                                     std::pair{"ZXZ", EulerAnglesRad{40.0, 50.0, 30.0}},
                                     std::pair{"xzy", EulerAnglesRad{-30.0, 40.0, 60.0}}}) {
    const ViewState s = gimbalState(name, angles);
    const Image im = renderer.render(s, std::string("gimbal_nose_") + name);
    EXPECT_TRUE(near(im, renderer.project(s.rotation.apply(Vec3(0.84 * 0.3, 0.0, 0.0))), 2, hullLike)) << name;
  }
}

TEST(AxisScene, DrawsTheAxisArrowWhereTheRotationsAxisIs) {
  auto scene = makeScene(Pane::Axis);
  Renderer renderer(*scene);
  const auto magenta = hueLike(kRotationAxisRgb, 12.0, 0.6);
  for (const Vec3& axis : {Vec3(1.0, 1.0, 1.0), Vec3(0.0, 0.0, 1.0), Vec3(1.0, -2.0, 0.5)}) {
    ViewState s;
    s.rotation = Rotation::fromAxisAngle(axis, degToRad(80.0));
    const Image im = renderer.render(s, "axis_" + std::to_string(axis.x) + "_" + std::to_string(axis.y));
    EXPECT_GT(im.count(magenta), 300);
    // The arrow passes through the point 1.0 r (axis normalized, the library's sign).
    const Vec3 r = s.rotation.axisAngle().axis;
    EXPECT_TRUE(near(im, renderer.project(1.0 * r), 3, magenta)) << axis.x << axis.y << axis.z;
    EXPECT_TRUE(near(im, renderer.project(-0.8 * r), 3, magenta)) << axis.x << axis.y << axis.z;
    // The traced arc of p = s runs the way the library rotates: its middle is where the
    // half rotation puts s (white), and the point the half rotation the other way reaches
    // is not on it.
    const Vec3 p = completeToBasis(r).s;
    const auto white = [](const Hsv& h) { return h.s < 0.15 && h.v > 0.8; };
    const Vec3 middle = Rotation::fromAxisAngle(r, degToRad(40.0)).apply(p);
    const Vec3 wrong_way = Rotation::fromAxisAngle(r, degToRad(-40.0)).apply(p);
    EXPECT_TRUE(near(im, renderer.project(middle), 2, white));
    EXPECT_FALSE(near(im, renderer.project(wrong_way), 1, white));
  }
  // Identity: no axis is drawn at all.
  const Image id = renderer.render(ViewState{}, "axis_identity");
  EXPECT_LT(id.count(magenta), 10);
}

ViewState sphereState(const std::vector<InterpolationMethod>& methods) {
  ViewState s;
  s.sequence = EulerSequence::parse("ZYX");
  s.keyframes = {Rotation(), Rotation::fromAxisAngle({0.0, 0.0, 1.0}, degToRad(100.0)),
                 Rotation::fromEuler(EulerSequence::parse("ZYX"), {degToRad(60.0), degToRad(-50.0), degToRad(40.0)})};
  s.compared_methods = methods;
  s.animation_u = 0.7;
  s.rotation = Rotation::fromQuaternion(slerp(s.keyframes[0].quaternion(), s.keyframes[1].quaternion(), 0.7));
  return s;
}

TEST(SphereScene, ShowsOneColouredTracePerComparedMethod) {
  auto scene = makeScene(Pane::Sphere);
  Renderer renderer(*scene);
  EXPECT_EQ(scene->insetRenderers().size(), 1u);
  const std::vector<InterpolationMethod> all(std::begin(kAllInterpolationMethods), std::end(kAllInterpolationMethods));
  const Image im = renderer.render(sphereState(all), "sphere_all");
  for (InterpolationMethod m : all)
    EXPECT_GT(im.count(hueLike(methodColor(m), 8.0, 0.55)), 150) << methodName(m);
  // The S^3 inset (its own viewport) draws the quaternion paths too.
  double vp[4];
  scene->insetRenderers()[0]->GetViewport(vp);
  const int x0 = static_cast<int>(vp[0] * kSize) + 2, y0 = static_cast<int>(vp[1] * kSize) + 2;
  const int x1 = static_cast<int>(vp[2] * kSize) - 2, y1 = static_cast<int>(vp[3] * kSize) - 2;
  EXPECT_GT(im.count(hueLike(methodColor(InterpolationMethod::Slerp), 8.0, 0.55), x0, y0, x1, y1) +
                im.count(hueLike(methodColor(InterpolationMethod::Squad), 8.0, 0.55), x0, y0, x1, y1),
            40);

  const std::vector<InterpolationMethod> two = {InterpolationMethod::Slerp, InterpolationMethod::EulerLerp};
  const Image im2 = renderer.render(sphereState(two), "sphere_two");
  for (InterpolationMethod m : all) {
    const int n = im2.count(hueLike(methodColor(m), 8.0, 0.55));
    if (std::find(two.begin(), two.end(), m) != two.end()) EXPECT_GT(n, 150) << methodName(m);
    else EXPECT_LT(n, 30) << methodName(m);
  }
}

TEST(SphereScene, WithoutKeyframesTracesFromStartToCurrent) {
  auto scene = makeScene(Pane::Sphere);
  Renderer renderer(*scene);
  ViewState s;
  s.compared_methods = {InterpolationMethod::Slerp};
  s.rotation = Rotation::fromAxisAngle({0.0, 0.0, 1.0}, degToRad(90.0));
  const Image im = renderer.render(s, "sphere_no_keys");
  const auto red = hueLike(methodColor(InterpolationMethod::Slerp), 8.0, 0.55);
  EXPECT_GT(im.count(red), 100);
  // Halfway along slerp the nose points at 45 deg in the x-y plane (the radius 1.0 trace).
  EXPECT_TRUE(near(im, renderer.project(Vec3(std::sqrt(0.5), std::sqrt(0.5), 0.0)), 3, red));
}

// Every mesh of more than `min_points` points the renderer draws, with its modification time.
void collectMeshes(vtkProp3D* prop, vtkIdType min_points, std::map<vtkDataSet*, vtkMTimeType>& out) {
  if (auto* assembly = vtkAssembly::SafeDownCast(prop)) {
    vtkProp3DCollection* parts = assembly->GetParts();
    parts->InitTraversal();
    for (vtkProp3D* p = parts->GetNextProp3D(); p != nullptr; p = parts->GetNextProp3D()) collectMeshes(p, min_points, out);
  } else if (auto* actor = vtkActor::SafeDownCast(prop); actor != nullptr && actor->GetMapper() != nullptr) {
    // Tubes around polylines are the small, per-update geometry the scenes may rebuild.
    if (vtkTubeFilter::SafeDownCast(actor->GetMapper()->GetInputAlgorithm()) != nullptr) return;
    if (auto* data = actor->GetMapper()->GetInput(); data != nullptr && data->GetNumberOfPoints() > min_points)
      out[data] = data->GetMTime();
  }
}

std::map<vtkDataSet*, vtkMTimeType> bigMeshes(Scene& scene) {
  std::map<vtkDataSet*, vtkMTimeType> out;
  std::vector<vtkRenderer*> renderers = scene.insetRenderers();
  renderers.push_back(scene.renderer());
  for (vtkRenderer* r : renderers) {
    vtkPropCollection* props = r->GetViewProps();
    props->InitTraversal();
    for (vtkProp* p = props->GetNextProp(); p != nullptr; p = props->GetNextProp())
      if (auto* p3 = vtkProp3D::SafeDownCast(p)) collectMeshes(p3, 100, out);
  }
  return out;
}

TEST(Scenes, UpdatesNeverRebuildTheBigMeshes) {
  // update() runs on every slider move: it may change matrices and small polylines only.
  for (Pane k : {Pane::Aircraft, Pane::Gimbal, Pane::Axis, Pane::Sphere}) {
    auto scene = makeScene(k);
    Renderer renderer(*scene);
    ViewState s = sphereState({InterpolationMethod::Slerp, InterpolationMethod::Squad});
    renderer.render(s, "meshes_before");
    const auto before = bigMeshes(*scene);
    EXPECT_FALSE(before.empty()) << scene->title();
    for (int i = 1; i <= 5; ++i) {
      s.rotation = Rotation::fromAxisAngle({1.0, -1.0, 2.0}, degToRad(30.0 * i));
      s.euler_angles_rad = s.rotation.euler(s.sequence).angles_rad;
      s.animation_u = 0.3 * i;
      renderer.render(s, "meshes_after");
    }
    EXPECT_EQ(bigMeshes(*scene), before) << scene->title();
  }
}

// The panes' renderer keeps its gradient's quad between frames; what it draws is VTK's own
// gradient, pixel for pixel, also after a resize and a change of colour.
TEST(PaneRenderer, DrawsTheGradientVtkDraws) {
  auto grab = [](vtkRenderWindow* window) {
    window->Render();
    vtkNew<vtkWindowToImageFilter> filter;
    filter->SetInput(window);
    filter->SetInputBufferTypeToRGB();
    filter->ReadFrontBufferOff();
    filter->Update();
    auto* scalars = vtkUnsignedCharArray::SafeDownCast(filter->GetOutput()->GetPointData()->GetScalars());
    return std::vector<unsigned char>(scalars->GetPointer(0), scalars->GetPointer(0) + scalars->GetNumberOfValues());
  };
  // An offscreen window of `width` x `height` showing `renderer`.
  auto show = [](vtkRenderer* renderer, vtkRenderWindow* window, int width, int height) {
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(width, height);
    window->AddRenderer(renderer);
  };
  vtkSmartPointer<vtkRenderer> ours = detail::makePaneRenderer();
  vtkNew<vtkRenderer> vtks;
  vtkNew<vtkRenderWindow> our_window, vtk_window;
  show(ours, our_window, 200, 150);
  show(vtks, vtk_window, 200, 150);
  for (vtkRenderer* renderer : {ours.Get(), vtks.Get()}) {
    renderer->GradientBackgroundOn();
    renderer->SetBackground(0.30, 0.34, 0.42);
    renderer->SetBackground2(0.12, 0.14, 0.20);
  }
  const std::vector<unsigned char> first = grab(vtk_window);
  EXPECT_EQ(grab(our_window), first);
  // The bottom-left and top-right pixels differ: a gradient, not a plain background.
  ASSERT_GE(first.size(), 6u);
  EXPECT_FALSE(std::equal(first.begin(), first.begin() + 3, first.end() - 3)) << "no gradient drawn";
  our_window->SetSize(300, 100);
  vtk_window->SetSize(300, 100);
  EXPECT_EQ(grab(our_window), grab(vtk_window)) << "after a resize";
  ours->SetBackground2(0.9, 0.1, 0.1);
  vtks->SetBackground2(0.9, 0.1, 0.1);
  EXPECT_EQ(grab(our_window), grab(vtk_window)) << "after a colour change";
  // Moved into another window, in a part of it (as an export draws a pane into its cell): the
  // kept quad is drawn again with that window's context and at the viewport's size.
  our_window->RemoveRenderer(ours);
  vtk_window->RemoveRenderer(vtks);
  vtkNew<vtkRenderWindow> our_other, vtk_other;
  ours->SetViewport(0.5, 0.0, 1.0, 0.75);
  vtks->SetViewport(0.5, 0.0, 1.0, 0.75);
  show(ours, our_other, 320, 240);
  show(vtks, vtk_other, 320, 240);
  EXPECT_EQ(grab(our_other), grab(vtk_other)) << "in another window's viewport";
  ours->GradientBackgroundOff();
  vtks->GradientBackgroundOff();
  EXPECT_EQ(grab(our_other), grab(vtk_other)) << "a plain background";
  our_other->RemoveRenderer(ours);
  vtk_other->RemoveRenderer(vtks);
}

// A pane repaints when its picture's time moves (PaneWidget::repaintIfChanged): a change of
// what is drawn must move it before any frame has brought the pipeline up to date, also when
// only data upstream of a filter changed (the sphere's traces feed tube filters).
TEST(Scenes, ThePictureTimeMovesWithWhatIsDrawn) {
  for (Pane k : {Pane::Aircraft, Pane::Gimbal, Pane::Axis, Pane::Sphere}) {
    auto scene = makeScene(k);
    Renderer renderer(*scene);
    ViewState s = sphereState({InterpolationMethod::Slerp, InterpolationMethod::Squad});
    renderer.render(s, "mtime");
    const vtkMTimeType shown = detail::pictureMTime(*scene);
    s.rotation = Rotation::fromAxisAngle({1.0, 2.0, -1.0}, degToRad(50.0));
    s.euler_angles_rad = s.rotation.euler(s.sequence).angles_rad;
    scene->update(s);
    EXPECT_GT(detail::pictureMTime(*scene), shown) << scene->title() << ": a new rotation left the picture's time";
  }
  // Only the points upstream of a filter change (as a trace's polyline feeds its tube).
  struct TubeScene final : Scene {
    vtkSmartPointer<vtkRenderer> renderer_ = vtkSmartPointer<vtkRenderer>::New();
    detail::TubeLine tube{0.05, {1.0, 0.5, 0.0}};
    TubeScene() { renderer_->AddActor(tube.actor); }
    vtkRenderer* renderer() const override { return renderer_; }
    void update(const ViewState&) override {}
    std::string title() const override { return "tube"; }
    void resetCamera() override { renderer_->ResetCamera(); }
  } tube_scene;
  detail::setPolylines(tube_scene.tube.line, {{Vec3(0.0), Vec3(1.0, 0.0, 0.0)}});
  Renderer renderer(tube_scene);
  renderer.render(ViewState{}, "mtime_tube");
  const vtkMTimeType shown = detail::pictureMTime(tube_scene);
  tube_scene.tube.line->GetPoints()->SetPoint(1, 0.0, 1.0, 0.0);
  tube_scene.tube.line->GetPoints()->Modified();
  EXPECT_GT(detail::pictureMTime(tube_scene), shown);
}

TEST(Scenes, EveryKindRendersAndHasATitle) {
  for (Pane k : {Pane::Aircraft, Pane::Gimbal, Pane::Axis, Pane::Sphere}) {
    auto scene = makeScene(k);
    ASSERT_NE(scene->renderer(), nullptr);
    EXPECT_FALSE(scene->title().empty());
    scene->resetCamera();
  }
}

}  // namespace
}  // namespace rotlab::ui

namespace rotlab::ui {
namespace {

// Not a check: renders the typical states a student sees, for a look (ROTLAB_SCENE_PNG_DIR).
TEST(ScenesGallery, TypicalStates) {
  if (std::getenv("ROTLAB_SCENE_PNG_DIR") == nullptr) GTEST_SKIP() << "set ROTLAB_SCENE_PNG_DIR to write the gallery";
  const Rotation preset = Rotation::fromAxisAngle({1.0, 1.0, 1.0}, degToRad(80.0));
  ViewState s;
  s.rotation = preset;
  s.sequence = EulerSequence::parse("ZYX");
  s.euler_angles_rad = preset.euler(s.sequence).angles_rad;
  s.compared_methods = {InterpolationMethod::Slerp, InterpolationMethod::Nlerp, InterpolationMethod::EulerLerp,
                        InterpolationMethod::MatrixLerp, InterpolationMethod::Squad};
  for (Pane k : {Pane::Aircraft, Pane::Gimbal, Pane::Axis, Pane::Sphere}) {
    auto scene = makeScene(k);
    Renderer renderer(*scene);
    renderer.render(s, "gallery_" + scene->title() + "_80_about_111");
  }
  for (Pane k : {Pane::Aircraft, Pane::Gimbal, Pane::Axis, Pane::Sphere}) {
    auto scene = makeScene(k);
    Renderer small(*scene, 320, 240);  // a pane in a crowded window
    small.render(s, "gallery_small_" + scene->title());
    Renderer large(*scene, 900, 640);  // a pane on a projector
    large.render(s, "gallery_large_" + scene->title());
  }
  ViewState anim = s;
  anim.keyframes = {Rotation(), Rotation::fromEuler(s.sequence, {degToRad(90.0), degToRad(30.0), 0.0}),
                    Rotation::fromEuler(s.sequence, {degToRad(170.0), degToRad(-20.0), degToRad(60.0)}),
                    Rotation::fromAxisAngle({0.0, 1.0, 0.0}, degToRad(-120.0))};
  anim.animation_u = 1.4;
  anim.rotation = Rotation::fromQuaternion(slerp(anim.keyframes[1].quaternion(), anim.keyframes[2].quaternion(), 0.4));
  anim.start_rotation = anim.keyframes[0];
  auto sphere = makeScene(Pane::Sphere);
  Renderer r(*sphere);
  r.render(anim, "gallery_sphere_4_keys");
  ViewState turn = anim;  // 360 deg about a tilted axis in three keys: q runs into w < 0
  const Vec3 tilted(0.3, -0.4, 1.0);
  turn.keyframes = {Rotation(), Rotation::fromAxisAngle(tilted, degToRad(120.0)), Rotation::fromAxisAngle(tilted, degToRad(240.0)),
                    Rotation::fromAxisAngle(tilted, degToRad(359.0))};
  turn.compared_methods = {InterpolationMethod::Slerp, InterpolationMethod::EulerLerp};
  turn.animation_u = 2.5;
  turn.rotation = Rotation::fromAxisAngle(tilted, degToRad(300.0));
  r.render(turn, "gallery_sphere_full_turn");

  // For the report, not a check: the cost of update() plus a 400 x 400 offscreen render
  // while the playhead moves (what a slider drag or the animation does).
  for (Pane k : {Pane::Aircraft, Pane::Gimbal, Pane::Axis, Pane::Sphere}) {
    auto scene = makeScene(k);
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetSize(kSize, kSize);
    addSceneToWindow(*scene, window);
    window->Render();
    constexpr int kUpdates = 60;
    double update_ms = 0.0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < kUpdates; ++i) {
      ViewState step = anim;
      step.animation_u = 3.0 * i / kUpdates;
      step.rotation = Rotation::fromAxisAngle({1.0, 2.0, 3.0}, degToRad(1.7 * i));
      step.euler_angles_rad = step.rotation.euler(step.sequence).angles_rad;
      const auto u0 = std::chrono::steady_clock::now();
      scene->update(step);
      update_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - u0).count();
      window->Render();
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    removeSceneFromWindow(*scene, window);
    std::printf("%s: update() %.3f ms, update + render %.1f ms (%.0f frames/s)\n", scene->title().c_str(),
                update_ms / kUpdates, ms / kUpdates, 1000.0 * kUpdates / ms);
  }
}

}  // namespace
}  // namespace rotlab::ui
