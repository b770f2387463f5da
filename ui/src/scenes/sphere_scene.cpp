// The sphere pane: where the traced body axis (the nose by default) points during the
// keyframe animation, for each compared interpolation method, on the unit sphere; with marks
// at equal time steps (their spacing shows the speed) and, in an inset, the quaternion path
// itself inside S^3 drawn as the ball of vector parts.
//
// Method by method (lecture eq. (39)-(42) and the spline remark):
//  - slerp: the great arc of figure 7 at constant speed;
//  - nlerp: the same arc, faster in the middle of each segment;
//  - Euler-angle lerp: each key's angles in the ViewState's sequence (primary branch), lerped
//    component-wise, rebuilt into a rotation;
//  - matrix lerp: (1 - t) R0 + t R1 is not a rotation (eq. (39)); the trace on the sphere is its
//    nearest rotation (nearestRotation) applied to the axis, and the faint chord inside the
//    sphere is the raw lerped matrix applied to the axis;
//  - SQUAD: the C1 spline (QuaternionSpline), drawn when there are more than two keys.
// The paths are evaluated by KeyframePath, the same code that drives the animation. Each
// sampled quaternion path is sign-aligned (q_{j+1} . q_j >= 0) so it is continuous in S^3;
// the inset shows the hemisphere w >= 0 solid and w < 0 dashed.

#include <rotlab/animation.hpp>
#include <rotlab/ui/scene.hpp>
#include "scenes/scene_factories.hpp"
#include "scenes/sphere_geometry.hpp"
#include "scenes/pane_renderer.hpp"
#include "scenes/vtk_util.hpp"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkGlyph3D.h>
#include <vtkMatrix4x4.h>
#include <vtkPolyDataMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace rotlab::ui::detail {
namespace {

constexpr int kSamplesPerSegment = 48;
constexpr int kMarksPerSegment = 8;  // marks at t = 0, 1/8, ..., 1 of every segment
constexpr std::array<double, 4> kInsetViewport = {0.64, 0.0, 1.0, 0.5};  // xmin ymin xmax ymax
constexpr Rgb kGreyAxisRgb = {0.72, 0.74, 0.78};
constexpr std::size_t kMethodCount = std::size(kAllInterpolationMethods);

vtkSmartPointer<vtkSphereSource> sphereSource(double radius, int resolution) {
  auto s = vtkSmartPointer<vtkSphereSource>::New();
  s->SetRadius(radius);
  s->SetThetaResolution(resolution);
  s->SetPhiResolution(resolution);
  return s;
}

// Spheres at points, merged into one mesh by vtkGlyph3D (one draw call; Mesa's software
// renderer is much slower with the per-glyph draws of vtkGlyph3DMapper).
struct Dots {
  vtkSmartPointer<vtkPolyData> points = vtkSmartPointer<vtkPolyData>::New();
  vtkSmartPointer<vtkActor> actor = vtkSmartPointer<vtkActor>::New();
  Dots(double radius, const Rgb& color) {
    points->SetPoints(vtkSmartPointer<vtkPoints>::New());
    auto glyphs = vtkSmartPointer<vtkGlyph3D>::New();
    glyphs->SetInputData(points);
    // The marks are a few pixels wide: 6 facets look round there and cost a third of 10.
    glyphs->SetSourceConnection(sphereSource(radius, radius < 0.03 ? 6 : 10)->GetOutputPort());
    glyphs->ScalingOff();
    glyphs->OrientOff();
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputConnection(glyphs->GetOutputPort());
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(color[0], color[1], color[2]);
    actor->GetProperty()->SetSpecular(0.3);
  }
  void set(const std::vector<Vec3>& where) {
    auto p = vtkSmartPointer<vtkPoints>::New();
    for (const Vec3& v : where) p->InsertNextPoint(v.x, v.y, v.z);
    points->SetPoints(p);
    points->Modified();
  }
  // One dot that moves every frame: its mesh is built once at the origin and moved by the
  // actor's matrix.
  void place(const Vec3& where) {
    if (actor->GetUserMatrix() == nullptr) {
      set({Vec3(0.0)});
      actor->SetUserMatrix(vtkSmartPointer<vtkMatrix4x4>::New());
    }
    setMatrix(actor->GetUserMatrix(), Mat3(1.0), Vec3(1.0), where);
  }
};

// The raw lerped matrix (1 - t) R_i + t R_{i+1} of eq. (39) at playhead u, before it is
// projected back onto SO(3): applied to the axis it runs along a chord inside the sphere.
Mat3 rawLerpedMatrix(const std::vector<Rotation>& keys, double u) {
  const double last = static_cast<double>(keys.size() - 1);
  u = std::clamp(u, 0.0, last);
  const auto i = static_cast<std::size_t>(std::min(std::floor(u), last - 1.0));
  return lerpMatrices(keys[i].matrix(), keys[i + 1].matrix(), u - static_cast<double>(i)).matrix;
}

std::size_t methodIndex(InterpolationMethod m) { return static_cast<std::size_t>(m); }

class SphereScene final : public Scene {
 public:
  SphereScene() {
    styleRenderer(renderer_);
    useBlendedTranslucency(renderer_);
    // 32 facets round: at pane size the outline stays within a pixel of a circle, and Mesa's
    // software renderer pays per triangle.
    auto sphere = makeActor(nullptr, {0.55, 0.62, 0.75}, 0.16, 0.1);
    sphere->GetMapper()->SetInputConnection(sphereSource(kSphereRadius, 32)->GetOutputPort());
    renderer_->AddActor(sphere);
    // Lat/long grid every 30 deg (the equator brighter).
    std::vector<std::vector<Vec3>> grid, equator;
    for (int lon = 0; lon < 12; ++lon) {
      std::vector<Vec3> line;
      const double a = degToRad(30.0 * lon);
      for (int j = 0; j <= 60; ++j) {
        const double lat = degToRad(-90.0 + 3.0 * j);
        line.emplace_back(std::cos(lat) * std::cos(a), std::cos(lat) * std::sin(a), std::sin(lat));
      }
      grid.push_back(line);
    }
    for (int lat_deg = -60; lat_deg <= 60; lat_deg += 30) {
      std::vector<Vec3> line;
      const double lat = degToRad(lat_deg);
      for (int j = 0; j <= 120; ++j) {
        const double a = 2.0 * kPi * j / 120;
        line.emplace_back(std::cos(lat) * std::cos(a), std::cos(lat) * std::sin(a), std::sin(lat));
      }
      (lat_deg == 0 ? equator : grid).push_back(line);
    }
    for (const auto& [lines, opacity] : {std::pair{grid, 0.30}, std::pair{equator, 0.6}}) {
      auto data = makePolylineData();
      setPolylines(data, lines);
      auto actor = makeActor(data, {0.80, 0.84, 0.90}, opacity, 0.0);
      actor->GetProperty()->SetLighting(false);
      renderer_->AddActor(actor);
    }
    // World axes in grey: the saturated colours belong to the methods here.
    auto world_arrow = makeArrowData(0.006, 0.02, 0.07);
    for (int i = 0; i < 3; ++i) {
      const Axis a = static_cast<Axis>(i);
      auto arrow = makeActor(world_arrow, kGreyAxisRgb, 1.0, 0.0);
      setArrow(arrow, Vec3(0.0), 1.3 * axisVector(a));
      renderer_->AddActor(arrow);
      auto label = makeLabel(std::string(1, axisLetter(a)), kTextRgb, 14, true);
      setLabelPosition(label, 1.4 * axisVector(a));
      renderer_->AddActor(label);
    }

    for (std::size_t m = 0; m < kMethodCount; ++m) {
      const Rgb c = methodColor(kAllInterpolationMethods[m]);
      // Coinciding paths (slerp and nlerp share their arcs) stay visible: each method gets a
      // slightly larger radius and a thinner tube than the one before it.
      traces_.emplace_back(traceRadius(m), c);
      marks_.emplace_back(0.022, c);
      beads_.emplace_back(0.042, c);
      chords_.emplace_back(0.005, c, 0.45);
      s3_solid_.emplace_back(0.022, c);
      s3_dashed_.emplace_back(0.016, c);
      legend_.push_back(makeCaption(Corner::TopRight, c, 12, true));
      // Tubes 2-4 px thick at pane size: 6 sides are indistinguishable from 10 and Mesa's
      // software rasterizer pays per triangle.
      for (TubeLine* t : {&traces_.back(), &chords_.back(), &s3_solid_.back(), &s3_dashed_.back()})
        t->tube->SetNumberOfSides(6);
    }
    for (std::size_t m = 0; m < kMethodCount; ++m) {
      for (auto* a : {traces_[m].actor.Get(), marks_[m].actor.Get(), beads_[m].actor.Get(), chords_[m].actor.Get()})
        renderer_->AddActor(a);
      renderer_->AddViewProp(legend_[m]);
    }
    renderer_->AddActor(keys_.actor);
    renderer_->AddActor(current_.actor);
    current_label_ = makeLabel("", kTextRgb, 14, true);
    renderer_->AddActor(current_label_);
    renderer_->AddViewProp(caption_);

    // The S^3 inset (bottom right), sharing the main camera.
    inset_->SetViewport(kInsetViewport[0], kInsetViewport[1], kInsetViewport[2], kInsetViewport[3]);
    inset_->SetBackground(0.07, 0.08, 0.11);
    // The inset looks from the main camera's direction (copied whenever the main camera
    // moves) but keeps the ball centred in its own viewport.
    auto sync = vtkSmartPointer<vtkCallbackCommand>::New();
    sync->SetClientData(this);
    sync->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      static_cast<SphereScene*>(self)->syncInsetCamera();
    });
    sync_tag_ = renderer_->GetActiveCamera()->AddObserver(vtkCommand::ModifiedEvent, sync);
    // No FXAA in the inset: VTK 9.1's FXAA filter run on this inset viewport washes out its
    // translucent ball (seen with Mesa).
    inset_->SetUseFXAA(false);
    useBlendedTranslucency(inset_);
    dropCuller(inset_);
    inset_->InteractiveOff();  // mouse drags over the inset turn the main view (and so both)
    auto ball = makeActor(nullptr, {0.6, 0.65, 0.8}, 0.12, 0.0);
    ball->GetMapper()->SetInputConnection(sphereSource(1.0, 28)->GetOutputPort());
    inset_->AddActor(ball);
    auto ball_rim = makePolylineData();
    std::vector<std::vector<Vec3>> rims(3);
    for (int j = 0; j <= 120; ++j) {
      const double a = 2.0 * kPi * j / 120;
      rims[0].emplace_back(std::cos(a), std::sin(a), 0.0);
      rims[1].emplace_back(std::cos(a), 0.0, std::sin(a));
      rims[2].emplace_back(0.0, std::cos(a), std::sin(a));
    }
    setPolylines(ball_rim, rims);
    auto rim_actor = makeActor(ball_rim, {0.7, 0.74, 0.82}, 0.45, 0.0);
    rim_actor->GetProperty()->SetLighting(false);
    inset_->AddActor(rim_actor);
    for (int i = 0; i < 3; ++i) {
      const Axis a = static_cast<Axis>(i);
      auto label = makeLabel(std::string(1, axisLetter(a)), kTextRgb, 12);
      setLabelPosition(label, 1.12 * axisVector(a));
      inset_->AddActor(label);
    }
    for (std::size_t m = 0; m < kMethodCount; ++m) {
      inset_->AddActor(s3_solid_[m].actor);
      inset_->AddActor(s3_dashed_[m].actor);
    }
    q_dot_.actor->GetProperty()->SetColor(1.0, 1.0, 1.0);
    minus_q_dot_.actor->GetProperty()->SetRepresentationToWireframe();
    inset_->AddActor(q_dot_.actor);
    inset_->AddActor(minus_q_dot_.actor);
    q_label_ = makeLabel("q", kTextRgb, 13, true);
    minus_q_label_ = makeLabel("-q", kTextRgb, 13, true);
    inset_->AddActor(q_label_);
    inset_->AddActor(minus_q_label_);
    inset_caption_->SetInput(
        "S\xC2\xB3: vector part of q\n"
        "solid w \xE2\x89\xA5 0, dashed w < 0");
    inset_->AddViewProp(inset_caption_);
    fonts_.addAll();
    inset_fonts_.addAll();
    auto widths = vtkSmartPointer<vtkCallbackCommand>::New();
    widths->SetClientData(this);
    widths->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      static_cast<SphereScene*>(self)->keepTracesReadable();
    });
    widths_tag_ = renderer_->AddObserver(vtkCommand::StartEvent, widths);
    resetCamera();
    update(ViewState{});
  }

  ~SphereScene() override {
    renderer_->GetActiveCamera()->RemoveObserver(sync_tag_);
    renderer_->RemoveObserver(widths_tag_);
  }

  vtkRenderer* renderer() const override { return renderer_; }
  std::vector<vtkRenderer*> insetRenderers() const override { return {inset_.Get()}; }
  std::string title() const override { return "Sphere"; }

  void resetCamera() override {
    auto* camera = renderer_->GetActiveCamera();
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    // +x (the nose at the identity) towards the viewer, a little right of the centre. The
    // picture is shifted left (window centre) so that the S^3 inset on the right leaves
    // the sphere free.
    const Vec3 position = glm::normalize(Vec3(4.0, -1.6, 2.2)) * 6.4;
    camera->SetPosition(position.x, position.y, position.z);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetViewAngle(30.0);
    camera->SetWindowCenter(0.38, 0.08);  // also a little down, clear of the caption
    renderer_->ResetCameraClippingRange(-1.5, 1.5, -1.5, 1.5, -1.5, 1.5);
    syncInsetCamera();
  }

  void update(const ViewState& state) override {
    fonts_.follow(state);
    inset_fonts_.follow(state);
    const bool animated = state.keyframes.size() >= 2;
    std::vector<Rotation> keys = sphereKeyRotations(state);
    std::vector<InterpolationMethod> methods = state.compared_methods;
    if (methods.empty()) methods.push_back(state.method);
    const Vec3 body_axis = axisVector(state.traced_body_axis);

    if (!cached_ || !sameInputs(keys, methods, state)) {
      rebuildPaths(keys, methods, state.sequence, body_axis);
      cached_keys_ = keys;
      cached_methods_ = methods;
      cached_sequence_ = state.sequence;
      cached_axis_ = state.traced_body_axis;
      cached_ = true;
    }

    // Beads: where each method is at the playhead (only meaningful while animating).
    const double u = animated ? std::clamp(state.animation_u, 0.0, static_cast<double>(keys.size() - 1)) : 1.0;
    // The model animates with KeyframePath too, so the beads sit exactly on the animated pose.
    const KeyframePath path(keys, state.sequence);
    const bool spline = keys.size() > 2;
    for (std::size_t m = 0; m < kMethodCount; ++m) beads_[m].actor->SetVisibility(false);
    if (animated) {
      for (InterpolationMethod method : methods) {
        if (method == InterpolationMethod::Squad && !spline) continue;
        const std::size_t m = methodIndex(method);
        const Quaternion q = path.evaluate(method, u).quaternion();
        beads_[m].place(radiusOf(method) * q.rotate(body_axis));
        beads_[m].actor->SetVisibility(true);
      }
    }
    const Vec3 now = tracedPoint(state);
    current_.place(now);
    setLabelPosition(current_label_, 1.16 * now);
    const char* axis_names[] = {"nose", "body y", "body z"};
    current_label_->SetInput(axis_names[static_cast<int>(state.traced_body_axis)]);

    const Quaternion q = state.rotation.quaternion();
    q_dot_.place(q.vector());
    minus_q_dot_.place(-q.vector());
    setLabelPosition(q_label_, q.vector() + Vec3(0.0, 0.0, 0.13));
    // Below its dot: at w = +-1 (the identity) q and -q both sit at the centre.
    setLabelPosition(minus_q_label_, -q.vector() - Vec3(0.0, 0.0, 0.13));

    const char* traced_names[] = {"nose (body x)", "body y axis", "body z axis"};
    std::string text = concat({"Sphere: the ", traced_names[static_cast<int>(state.traced_body_axis)]});
    if (animated) text += concat({"\nalong ", std::to_string(keys.size()), " keyframes"});
    else if (state.keyframes.empty()) text += "\nfrom the start to now (no keyframes)";
    else text += "\nfrom the keyframe to now (add one more to animate)";
    text += "\nmarks at equal time steps";
    caption_->SetInput(text.c_str());
  }

 private:
  bool sameInputs(const std::vector<Rotation>& keys, const std::vector<InterpolationMethod>& methods,
                  const ViewState& state) const {
    if (keys.size() != cached_keys_.size() || methods != cached_methods_ ||
        !(state.sequence == cached_sequence_) || state.traced_body_axis != cached_axis_)
      return false;
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (!(keys[i].quaternion() == cached_keys_[i].quaternion())) return false;
    return true;
  }

  // Each method's trace sits slightly outside the previous one's (see the tube radii).
  static double radiusOf(InterpolationMethod method) {
    return 1.0 + 0.014 * static_cast<double>(methodIndex(method));
  }

  void rebuildPaths(const std::vector<Rotation>& keys, const std::vector<InterpolationMethod>& methods,
                    const EulerSequence& seq, const Vec3& body_axis) {
    const KeyframePath path(keys, seq);
    const bool spline = keys.size() > 2;  // with two keys SQUAD is just slerp
    const int segments = static_cast<int>(keys.size()) - 1;

    std::vector<Vec3> key_points;
    for (const Rotation& r : keys) key_points.push_back(r.apply(body_axis));
    keys_.set(key_points);

    for (std::size_t m = 0; m < kMethodCount; ++m) {
      for (vtkProp* a : std::initializer_list<vtkProp*>{traces_[m].actor, marks_[m].actor, chords_[m].actor,
                                                          s3_solid_[m].actor, s3_dashed_[m].actor, legend_[m]})
        a->SetVisibility(false);
    }
    int legend_row = 0;
    for (InterpolationMethod method : methods) {
      const std::size_t m = methodIndex(method);
      std::string entry = "-- " + methodName(method);
      if (method == InterpolationMethod::Squad && !spline) {
        entry += " (3+ keys)";
      } else {
        const double radius = radiusOf(method);
        std::vector<Vec3> trace, chord, marks;
        std::vector<Quaternion> qs;
        for (int j = 0; j <= segments * kSamplesPerSegment; ++j) {
          const double u = static_cast<double>(j) / kSamplesPerSegment;
          Quaternion q = path.evaluate(method, u).quaternion();
          if (!qs.empty() && dot(qs.back(), q) < 0.0) q = -q;  // continuous in S^3
          qs.push_back(q);
          trace.push_back(radius * q.rotate(body_axis));
          if (method == InterpolationMethod::MatrixLerp) chord.push_back(rawLerpedMatrix(keys, u) * body_axis);
          if (j % (kSamplesPerSegment / kMarksPerSegment) == 0) marks.push_back(trace.back());
        }
        traces_[m].set({trace});
        marks_[m].set(marks);
        traces_[m].actor->SetVisibility(true);
        marks_[m].actor->SetVisibility(true);
        if (method == InterpolationMethod::MatrixLerp) {
          chords_[m].set({chord});
          chords_[m].actor->SetVisibility(true);
          entry += "\n(projected; chord: raw)";
        }
        if (method == InterpolationMethod::EulerLerp) entry += " (" + seq.name() + ")";
        setS3Path(m, qs);
      }
      legend_[m]->SetInput(entry.c_str());
      legend_[m]->GetPositionCoordinate()->SetValue(0.985, 0.975 - 0.045 * legend_row);
      legend_[m]->SetVisibility(true);
      legend_row += method == InterpolationMethod::MatrixLerp ? 2 : 1;
    }
  }

  // Solid where w >= 0, dashes where w < 0 (the other hemisphere of S^3).
  void setS3Path(std::size_t m, const std::vector<Quaternion>& qs) {
    std::vector<std::vector<Vec3>> solid, dashed;
    std::vector<Vec3> run;
    bool run_positive = true;
    for (std::size_t j = 0; j < qs.size(); ++j) {
      const bool positive = qs[j].w >= 0.0;
      if (!run.empty() && positive != run_positive) {
        run.push_back(qs[j].vector());  // close the gap at the crossing
        (run_positive ? solid : dashed).push_back(run);
        run.clear();
      }
      run_positive = positive;
      run.push_back(qs[j].vector());
    }
    if (!run.empty()) (run_positive ? solid : dashed).push_back(run);
    std::vector<std::vector<Vec3>> dashes;
    for (const auto& line : dashed)
      for (std::size_t j = 0; j + 1 < line.size(); j += 4)
        dashes.push_back({line.begin() + static_cast<std::ptrdiff_t>(j),
                          line.begin() + static_cast<std::ptrdiff_t>(std::min(j + 3, line.size()))});
    s3_solid_[m].set(solid);
    s3_dashed_[m].set(dashes);
    s3_solid_[m].actor->SetVisibility(!solid.empty());
    s3_dashed_[m].actor->SetVisibility(!dashes.empty());
  }

  // The traces' tube radii in world units, thinner per method so coinciding paths stay visible.
  static double traceRadius(std::size_t m) { return 0.017 - 0.0022 * static_cast<double>(m); }
  // Their least width in points (1/72 inch at the window's DPI): about 2 px at a desk, where
  // the world radius is wider anyway in a pane of usual size; a lecture's raised DPI
  // (ViewState::pane_text_dpi, 156) makes every trace at least 4 px wide on the projector.
  static double minTraceWidthPt(std::size_t m) { return 2.6 - 0.15 * static_cast<double>(m); }

  // At the start of each render: each trace as wide as its world radius or its least width,
  // whichever is wider on screen (pixels per world unit at the focal point).
  void keepTracesReadable() {
    vtkRenderWindow* window = renderer_->GetRenderWindow();
    const int height_px = renderer_->GetSize()[1];
    vtkCamera* camera = renderer_->GetActiveCamera();
    if (window == nullptr || height_px < 2) return;
    const double px_per_unit =
        height_px / (2.0 * camera->GetDistance() * std::tan(degToRad(camera->GetViewAngle()) / 2.0));
    const double px_per_pt = (window->GetDPI() > 0 ? window->GetDPI() : 72) / 72.0;
    for (std::size_t m = 0; m < kMethodCount; ++m) {
      const double radius = std::max(traceRadius(m), 0.5 * minTraceWidthPt(m) * px_per_pt / px_per_unit);
      vtkTubeFilter* tube = traces_[m].tube;
      if (std::abs(tube->GetRadius() - radius) > 0.02 * radius) tube->SetRadius(radius);
    }
  }

  void syncInsetCamera() {
    vtkCamera* main = renderer_->GetActiveCamera();
    vtkCamera* inset = inset_->GetActiveCamera();
    double position[3], focal[3], up[3];
    main->GetPosition(position);
    main->GetFocalPoint(focal);
    main->GetViewUp(up);
    const Vec3 direction = glm::normalize(Vec3(position[0] - focal[0], position[1] - focal[1], position[2] - focal[2]));
    inset->SetFocalPoint(0.0, 0.0, 0.0);
    inset->SetPosition(4.9 * direction.x, 4.9 * direction.y, 4.9 * direction.z);  // the ball fills the inset
    inset->SetViewUp(up);
    inset->SetViewAngle(30.0);
    inset_->ResetCameraClippingRange(-1.3, 1.3, -1.3, 1.3, -1.3, 1.3);
  }

  vtkSmartPointer<vtkRenderer> renderer_ = makePaneRenderer();
  vtkSmartPointer<vtkRenderer> inset_ = makePaneRenderer();
  std::vector<TubeLine> traces_, chords_, s3_solid_, s3_dashed_;
  std::vector<Dots> marks_, beads_;
  Dots keys_{kKeyMarkRadius, {1.0, 1.0, 1.0}};
  Dots current_{kTracedPointRadius, {1.0, 1.0, 1.0}};
  Dots q_dot_{0.05, {1.0, 1.0, 1.0}};
  Dots minus_q_dot_{0.05, {0.8, 0.8, 0.8}};
  std::vector<vtkSmartPointer<vtkTextActor>> legend_;
  vtkSmartPointer<vtkTextActor> current_label_, q_label_, minus_q_label_;
  vtkSmartPointer<vtkTextActor> caption_ = makeCaption(Corner::TopLeft, kTextRgb, 13);
  vtkSmartPointer<vtkTextActor> inset_caption_ = makeCaption(Corner::BottomLeft, kTextRgb, 11);

  FontScaler fonts_{renderer_};
  FontScaler inset_fonts_{inset_, renderer_};
  LabelLayout layout_{renderer_};
  LabelLayout inset_layout_{inset_};
  unsigned long sync_tag_ = 0;
  unsigned long widths_tag_ = 0;
  bool cached_ = false;
  std::vector<Rotation> cached_keys_;
  std::vector<InterpolationMethod> cached_methods_;
  EulerSequence cached_sequence_ = EulerSequence::parse("ZXZ");
  Axis cached_axis_ = Axis::X;
};

}  // namespace

std::unique_ptr<Scene> makeSphereScene() { return std::make_unique<SphereScene>(); }

}  // namespace rotlab::ui::detail
