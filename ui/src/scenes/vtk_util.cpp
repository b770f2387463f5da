#include "scenes/vtk_util.hpp"

#include "scenes/label_layout.hpp"

#include <vtkActor.h>
#include <vtkAlgorithm.h>
#include <vtkArrowSource.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCoordinate.h>
#include <vtkCullerCollection.h>
#include <vtkPropCollection.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLFXAAFilter.h>
#include <vtkOpenGLRenderer.h>
#include <vtkRenderState.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkCellArray.h>
#include <vtkLight.h>
#include <vtkMatrix4x4.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkSphereSource.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>

#include <algorithm>
#include <cmath>

namespace rotlab::ui::detail {

void setMatrix(vtkMatrix4x4* out, const Mat3& r, const Vec3& scale, const Vec3& translation) {
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) out->SetElement(row, col, at(r, row, col) * scale[col]);
    out->SetElement(row, 3, translation[row]);
    out->SetElement(3, row, 0.0);
  }
  out->SetElement(3, 3, 1.0);
}

vtkSmartPointer<vtkMatrix4x4> toVtkMatrix(const Mat3& r, const Vec3& scale, const Vec3& translation) {
  auto m = vtkSmartPointer<vtkMatrix4x4>::New();
  setMatrix(m, r, scale, translation);
  return m;
}

Mat3 frameWithFirstAxis(const Vec3& direction) {
  const OrthonormalBasis b = completeToBasis(direction);
  const Vec3 t = glm::cross(b.r, b.s);  // right-handed whatever completeToBasis's t sign is
  Mat3 m(1.0);
  for (int row = 0; row < 3; ++row) {
    set(m, row, 0, b.r[row]);
    set(m, row, 1, b.s[row]);
    set(m, row, 2, t[row]);
  }
  return m;
}

vtkSmartPointer<vtkActor> makeActor(vtkPolyData* data, const Rgb& color, double opacity,
                                    double specular) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(color[0], color[1], color[2]);
  actor->GetProperty()->SetOpacity(opacity);
  actor->GetProperty()->SetSpecular(specular);
  actor->GetProperty()->SetSpecularPower(30.0);
  actor->GetProperty()->SetAmbient(0.15);
  actor->GetProperty()->SetDiffuse(0.85);
  return actor;
}

vtkSmartPointer<vtkPolyData> makeArrowData(double shaft_radius, double tip_radius, double tip_length) {
  auto arrow = vtkSmartPointer<vtkArrowSource>::New();
  arrow->SetShaftRadius(shaft_radius);
  arrow->SetTipRadius(tip_radius);
  arrow->SetTipLength(tip_length);
  arrow->SetShaftResolution(16);
  arrow->SetTipResolution(24);
  arrow->Update();
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->DeepCopy(arrow->GetOutput());
  return data;
}

void setArrow(vtkActor* arrow, const Vec3& origin, const Vec3& direction) {
  const double length = glm::length(direction);
  if (!(length > 1e-12)) {
    arrow->SetVisibility(false);
    return;
  }
  arrow->SetVisibility(true);
  auto m = arrow->GetUserMatrix();
  if (m == nullptr) {
    arrow->SetUserMatrix(vtkSmartPointer<vtkMatrix4x4>::New());
    m = arrow->GetUserMatrix();
  }
  setMatrix(m, frameWithFirstAxis(direction / length), Vec3(length, 1.0, 1.0), origin);
}

vtkSmartPointer<vtkTextActor> makeLabel(const std::string& text, const Rgb& color, int font_size, bool bold) {
  // A 2D text placed at a projected world point: drawn over the geometry, so rings or
  // arrows in front never cut a label.
  auto label = vtkSmartPointer<vtkTextActor>::New();
  label->SetInput(text.c_str());
  auto* p = label->GetTextProperty();
  p->SetColor(color[0], color[1], color[2]);
  p->SetFontSize(font_size);
  p->SetBold(bold);
  p->SetJustificationToCentered();
  p->SetVerticalJustificationToCentered();
  p->SetShadow(true);
  p->SetShadowOffset(1, -1);
  // Position -> offset -> anchor (label_layout.hpp): moving the anchor or the offset leaves
  // the actor unmodified, so its text is not rasterized again.
  auto anchor = vtkSmartPointer<vtkCoordinate>::New();
  anchor->SetCoordinateSystemToWorld();
  auto offset = vtkSmartPointer<vtkCoordinate>::New();
  offset->SetCoordinateSystemToDisplay();
  offset->SetReferenceCoordinate(anchor);
  label->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
  label->GetPositionCoordinate()->SetValue(0.0, 0.0);
  label->GetPositionCoordinate()->SetReferenceCoordinate(offset);
  return label;
}

void setLabelPosition(vtkTextActor* label, const Vec3& position) {
  if (vtkCoordinate* anchor = labelAnchor(label)) anchor->SetValue(position.x, position.y, position.z);
}

void addWorldAxes(vtkRenderer* renderer, vtkPolyData* arrow, double length) {
  for (int i = 0; i < 3; ++i) {
    const Axis a = static_cast<Axis>(i);
    auto shaft = makeActor(arrow, worldAxisRgb(a), 1.0, 0.1);
    setArrow(shaft, Vec3(0.0), length * axisVector(a));
    renderer->AddActor(shaft);
    auto letter = makeLabel(std::string(1, axisLetter(a)), worldAxisRgb(a), 20, true);
    setLabelPosition(letter, (length + 0.09) * axisVector(a));
    renderer->AddActor(letter);
  }
}

vtkSmartPointer<vtkTextActor> makeCaption(Corner corner, const Rgb& color, int font_size, bool bold) {
  auto caption = vtkSmartPointer<vtkTextActor>::New();
  auto* p = caption->GetTextProperty();
  p->SetColor(color[0], color[1], color[2]);
  p->SetFontSize(font_size);
  p->SetBold(bold);
  p->SetShadow(true);
  p->SetShadowOffset(1, -1);
  caption->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  const bool left = corner == Corner::TopLeft || corner == Corner::BottomLeft;
  const bool top = corner == Corner::TopLeft || corner == Corner::TopRight;
  caption->GetPositionCoordinate()->SetValue(left ? 0.015 : 0.985, top ? 0.975 : 0.02);
  if (left) p->SetJustificationToLeft(); else p->SetJustificationToRight();
  if (top) p->SetVerticalJustificationToTop(); else p->SetVerticalJustificationToBottom();
  return caption;
}

vtkSmartPointer<vtkPolyData> makePolylineData() {
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(vtkSmartPointer<vtkPoints>::New());
  data->SetLines(vtkSmartPointer<vtkCellArray>::New());
  return data;
}

namespace {

// Whether two point sets and line cells are the same, point for point and cell for cell.
bool sameLines(vtkPoints* a_points, vtkCellArray* a_cells, vtkPoints* b_points, vtkCellArray* b_cells) {
  if (a_points == nullptr || a_cells == nullptr) return false;
  if (a_points->GetDataType() != b_points->GetDataType() ||
      a_points->GetNumberOfPoints() != b_points->GetNumberOfPoints() ||
      a_cells->GetNumberOfCells() != b_cells->GetNumberOfCells() ||
      a_cells->GetNumberOfConnectivityIds() != b_cells->GetNumberOfConnectivityIds())
    return false;
  for (vtkIdType i = 0; i < a_points->GetNumberOfPoints(); ++i) {
    double a[3], b[3];
    a_points->GetPoint(i, a);
    b_points->GetPoint(i, b);
    if (a[0] != b[0] || a[1] != b[1] || a[2] != b[2]) return false;
  }
  for (vtkIdType c = 0; c < a_cells->GetNumberOfCells(); ++c) {
    vtkIdType a_size = 0, b_size = 0;
    const vtkIdType *a_ids = nullptr, *b_ids = nullptr;
    a_cells->GetCellAtId(c, a_size, a_ids);
    b_cells->GetCellAtId(c, b_size, b_ids);
    if (a_size != b_size || !std::equal(a_ids, a_ids + a_size, b_ids)) return false;
  }
  return true;
}

}  // namespace

void setPolylines(vtkPolyData* data, const std::vector<std::vector<Vec3>>& lines) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  for (const auto& line : lines) {
    if (line.size() < 2) continue;
    cells->InsertNextCell(static_cast<vtkIdType>(line.size()));
    for (const Vec3& p : line) cells->InsertCellPoint(points->InsertNextPoint(p.x, p.y, p.z));
  }
  // The same lines again leave the data, and the picture's time, alone.
  if (sameLines(data->GetPoints(), data->GetLines(), points, cells)) return;
  data->SetPoints(points);
  data->SetLines(cells);
  data->Modified();
}

vtkSmartPointer<vtkPolyData> makeSphereData(double radius, int theta_resolution, int phi_resolution) {
  auto s = vtkSmartPointer<vtkSphereSource>::New();
  s->SetRadius(radius);
  s->SetThetaResolution(theta_resolution);
  s->SetPhiResolution(phi_resolution);
  s->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(s->GetOutput());
  return out;
}

TubeLine::TubeLine(double radius, const Rgb& color, double opacity)
    : line(makePolylineData()), tube(vtkSmartPointer<vtkTubeFilter>::New()) {
  tube->SetInputData(line);
  tube->SetRadius(radius);
  tube->SetNumberOfSides(10);
  tube->CappingOn();
  actor = makeActor(line, color, opacity, 0.3);
  actor->GetMapper()->SetInputConnection(tube->GetOutputPort());
}

FontScaler::FontScaler(vtkRenderer* renderer, vtkRenderer* measured)
    : renderer_(renderer), measured_(measured != nullptr ? measured : renderer) {
  auto callback = vtkSmartPointer<vtkCallbackCommand>::New();
  callback->SetClientData(this);
  callback->SetCallback([](vtkObject*, unsigned long, void* self, void*) { static_cast<FontScaler*>(self)->apply(); });
  tag_ = renderer_->AddObserver(vtkCommand::StartEvent, callback);
}

FontScaler::~FontScaler() { renderer_->RemoveObserver(tag_); }

void FontScaler::addAll() {
  vtkPropCollection* props = renderer_->GetViewProps();
  props->InitTraversal();
  for (vtkProp* p = props->GetNextProp(); p != nullptr; p = props->GetNextProp())
    if (auto* text = vtkTextActor::SafeDownCast(p))
      texts_.push_back({text, text->GetTextProperty()->GetFontSize(), labelAnchor(text) == nullptr, {}});
  factor_ = 0.0;  // sized at the next render
}

void FontScaler::follow(const ViewState& state) {
  const int dpi = std::max(36, state.pane_text_dpi);
  if (dpi == pane_text_dpi_) return;
  pane_text_dpi_ = dpi;
  factor_ = 0.0;  // sized again at the next render
}

int FontScaler::pointsFor(double pane_px) const {
  return std::max(1, static_cast<int>(std::ceil(pane_px * 72.0 / pane_text_dpi_)));
}

void FontScaler::apply() {
  const int* size = measured_->GetSize();
  vtkRenderWindow* window = renderer_->GetRenderWindow();
  const double dpi = window != nullptr && window->GetDPI() > 0 ? window->GetDPI() : 72.0;
  const double logical_height = size[1] * 72.0 / dpi;
  const double factor = std::clamp(logical_height / 420.0, 0.6, 1.3);
  const int width_px = renderer_->GetSize()[0];
  const bool rescale = std::abs(factor - factor_) >= 0.02 || width_px != viewport_width_px_;
  if (rescale) {
    factor_ = factor;
    viewport_width_px_ = width_px;
  }
  for (Scaled& s : texts_) {
    const char* words = s.text->GetInput() != nullptr ? s.text->GetInput() : "";
    if (!rescale && (!s.caption || s.sized_for_words == words)) continue;
    vtkTextProperty* property = s.text->GetTextProperty();
    int font_pt = std::max(static_cast<int>(std::lround(s.base_pt * factor_)), std::min(s.base_pt, pointsFor(kSmallestFontPx)));
    property->SetFontSize(font_pt);
    s.sized_for_words = words;
    if (!s.caption || *words == '\0' || width_px < 2) continue;
    // The caption's margins (makeCaption: 1.5 % of the width on its side) kept on both sides,
    // and not below 7 pixels of the pane, the least a caption can still be read at. Widths
    // grow about in proportion to the size (hinting aside): a proportional guess, then a point
    // less while it still does not fit.
    const double room_px = 0.97 * width_px;
    const int smallest_pt = pointsFor(7.0);
    double box[4];
    s.text->GetBoundingBox(renderer_, box);
    for (int tries = 0; box[1] - box[0] > room_px && font_pt > smallest_pt && tries < 4; ++tries) {
      font_pt = tries == 0 ? std::max(smallest_pt, static_cast<int>(std::floor(font_pt * room_px / (box[1] - box[0])))) : font_pt - 1;
      property->SetFontSize(font_pt);
      s.text->GetBoundingBox(renderer_, box);
    }
  }
}

namespace {

// The latest modification of `algorithm` or of anything upstream of it; data given with
// SetInputData counts through its vtkTrivialProducer, whose time is its data's. Nothing runs.
vtkMTimeType upstreamMTime(vtkAlgorithm* algorithm) {
  vtkMTimeType latest = algorithm->GetMTime();
  for (int port = 0; port < algorithm->GetNumberOfInputPorts(); ++port)
    for (int i = 0; i < algorithm->GetNumberOfInputConnections(port); ++i)
      if (vtkAlgorithm* input = algorithm->GetInputAlgorithm(port, i)) latest = std::max(latest, upstreamMTime(input));
  return latest;
}

// What vtkActor::GetRedrawMTime tells (the actor with its property, texture and matrix, its
// mapper, the mapper's inputs), without bringing the pipeline up to date first: that costs a
// pass of pipeline requests per actor, and the frame that follows makes the same pass. Data
// edited in place at a filter's output would go unseen (the scenes hand their data over with
// SetInputData).
vtkMTimeType redrawMTime(vtkProp* prop) {
  auto* actor = vtkActor::SafeDownCast(prop);
  if (actor == nullptr || actor->GetMapper() == nullptr) return prop->GetRedrawMTime();
  return std::max(actor->GetMTime(), upstreamMTime(actor->GetMapper()));
}

}  // namespace

vtkMTimeType pictureMTime(const Scene& scene) {
  std::vector<vtkRenderer*> renderers{scene.renderer()};
  for (vtkRenderer* inset : scene.insetRenderers()) renderers.push_back(inset);
  vtkMTimeType latest = 0;
  for (vtkRenderer* r : renderers) {
    latest = std::max({latest, r->GetMTime(), r->GetActiveCamera()->GetMTime()});
    if (vtkWindow* window = r->GetVTKWindow()) latest = std::max(latest, window->GetMTime());
    vtkPropCollection* props = r->GetViewProps();
    props->InitTraversal();
    for (vtkProp* p = props->GetNextProp(); p != nullptr; p = props->GetNextProp()) {
      latest = std::max(latest, redrawMTime(p));
      if (auto* text = vtkTextActor::SafeDownCast(p)) {
        latest = std::max(latest, text->GetTextProperty()->GetMTime());
        if (vtkCoordinate* anchor = labelAnchor(text))
          latest = std::max({latest, anchor->GetMTime(), labelOffset(text)->GetMTime()});
      }
    }
  }
  return latest;
}

void styleRenderer(vtkRenderer* renderer) {
  renderer->GradientBackgroundOn();
  renderer->SetBackground(0.30, 0.34, 0.42);   // bottom
  renderer->SetBackground2(0.12, 0.14, 0.20);  // top
  renderer->SetUseFXAA(true);
  dropCuller(renderer);
}

void dropCuller(vtkRenderer* renderer) {
  // Every prop of a pane is in view: VTK's frustum culler would only ask each one for its
  // bounds (bringing its pipeline up to date) on every frame.
  renderer->GetCullers()->RemoveAllItems();
}

namespace {

// VTK applies a renderer's FXAA only on its default path (after the translucent geometry,
// before the overlays); a renderer with its own pass skips it. This step runs it there.
class FxaaStep : public vtkRenderPass {
 public:
  static FxaaStep* New();
  vtkTypeMacro(FxaaStep, vtkRenderPass)
  void Render(const vtkRenderState* state) override {
    auto* renderer = vtkOpenGLRenderer::SafeDownCast(state->GetRenderer());
    if (renderer == nullptr || !renderer->GetUseFXAA()) return;
    if (renderer->GetFXAAOptions() != nullptr) filter_->UpdateConfiguration(renderer->GetFXAAOptions());
    filter_->Execute(renderer);
  }
  void ReleaseGraphicsResources(vtkWindow*) override { filter_->ReleaseGraphicsResources(); }

 private:
  vtkNew<vtkOpenGLFXAAFilter> filter_;
};
vtkStandardNewMacro(FxaaStep)

}  // namespace

void useBlendedTranslucency(vtkRenderer* renderer) {
  // VTK 9.1 draws translucent actors with its order-independent pass unless told otherwise:
  // extra float render targets and a full-pane composite, about a third of a frame in Mesa's
  // software renderer. The default steps pass blends them in plain alpha order instead; the
  // translucent surfaces here are few and faint, so the order does not show. There are no
  // volumes: the volume step's place runs the renderer's FXAA instead.
  auto steps = vtkSmartPointer<vtkRenderStepsPass>::New();
  steps->SetVolumetricPass(vtkSmartPointer<FxaaStep>::New());
  renderer->SetPass(steps);
}

Rgb worldAxisRgb(Axis a) {
  switch (a) {
    case Axis::X: return kWorldXRgb;
    case Axis::Y: return kWorldYRgb;
    case Axis::Z: return kWorldZRgb;
  }
  return kWorldXRgb;
}

Rgb bodyAxisRgb(Axis a) {
  switch (a) {
    case Axis::X: return kBodyXRgb;
    case Axis::Y: return kBodyYRgb;
    case Axis::Z: return kBodyZRgb;
  }
  return kBodyXRgb;
}

std::string concat(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (std::string_view p : parts) out += p;
  return out;
}

std::string formatDeg(double angle_rad, int decimals) {
  return formatNumberFixed(radToDeg(angle_rad), decimals) + "\xC2\xB0";  // UTF-8 degree sign
}

std::string formatDeg(double angle_rad, bool hidden, int decimals) {
  return hidden ? std::string(kHiddenNumber) + "\xC2\xB0" : formatDeg(angle_rad, decimals);
}

std::string formatNumber(double value, bool hidden, int decimals) {
  return hidden ? std::string(kHiddenNumber) : formatNumberFixed(value, decimals);
}

std::string hiddenNoteLine(bool hidden) {
  // The panes' short form of kHiddenNote: a caption line must stay clear of the pane's hint.
  return hidden ? concat({"\n", kHiddenNumber, ": hidden until you check your answer"}) : std::string();
}

}  // namespace rotlab::ui::detail
