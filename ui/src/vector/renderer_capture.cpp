#include "vector/renderer_capture.hpp"

#include "vector/depth_order.hpp"
#include "vector/text_capture.hpp"

#include <rotlab/types.hpp>


#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkAssemblyNode.h>
#include <vtkAssemblyPath.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextActor3D.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>

namespace rotlab::ui {

QColor colorFromRgb(const Vec3& rgb, double alpha) {
  auto c = [](double v) { return std::clamp(v, 0.0, 1.0); };
  return QColor::fromRgbF(static_cast<float>(c(rgb[0])), static_cast<float>(c(rgb[1])), static_cast<float>(c(rgb[2])),
                          static_cast<float>(c(alpha)));
}

QColor forPaper(const QColor& c) {
  float h = 0, s = 0, v = 0, a = 0;
  c.getHsvF(&h, &s, &v, &a);
  if (s < 0.35f) v = 0.12f + 0.45f * (1.0f - v);
  else v = std::min(v, 0.8f);
  return QColor::fromHsvF(h, s, v, a);
}

namespace {

using V3 = Vec3;
using V4 = glm::dvec4;

/// The unit vector along `a`, or zero for a zero vector (glm::normalize would give NaN).
V3 normalized(const V3& a) {
  const double n = glm::length(a);
  return n > 0.0 ? a * (1.0 / n) : V3(0.0);
}

V4 transform4(const vtkMatrix4x4* m, const V3& p) {
  V4 out{};
  for (int r = 0; r < 4; ++r)
    out[static_cast<std::size_t>(r)] =
        m->GetElement(r, 0) * p[0] + m->GetElement(r, 1) * p[1] + m->GetElement(r, 2) * p[2] + m->GetElement(r, 3);
  return out;
}
V3 transformPoint(const vtkMatrix4x4* m, const V3& p) { return V3(transform4(m, p)); }
V3 transformVector(const double n[3][3], const V3& v) {
  return {n[0][0] * v[0] + n[0][1] * v[1] + n[0][2] * v[2], n[1][0] * v[0] + n[1][1] * v[1] + n[1][2] * v[2],
          n[2][0] * v[0] + n[2][1] * v[1] + n[2][2] * v[2]};
}

// Shaded colours to steps of 3 in 0-255: neighbouring faces of one surface often share a
// colour then (and are written as one path), while no step shows in the picture.
QColor quantized(const QColor& c) {
  auto q = [](int v) { return std::min(255, (v + 1) / 3 * 3); };
  return QColor(q(c.red()), q(c.green()), q(c.blue()), c.alpha());
}

// One light as the face shading sees it: the direction towards the light (world), colours
// already multiplied by the intensity.
struct Light {
  V3 towards;
  V3 diffuse;
  V3 specular;
};

// One renderer's picture: its 3D primitives, ordered back to front, then its texts.
class RendererCapture {
 public:
  RendererCapture(vtkRenderer* renderer, int window_height, const VectorStyle& style)
      : renderer_(renderer), window_height_(window_height), style_(style) {
    int* origin = renderer->GetOrigin();
    int* size = renderer->GetSize();
    vx_ = origin[0];
    vy_ = origin[1];
    vw_ = size[0];
    vh_ = size[1];
    vtkCamera* camera = renderer->GetActiveCamera();
    const double aspect = vh_ > 0 ? static_cast<double>(vw_) / vh_ : 1.0;
    view_->DeepCopy(camera->GetViewTransformMatrix());
    projection_->DeepCopy(camera->GetProjectionTransformMatrix(aspect, -1.0, 1.0));
    vtkMatrix4x4::Multiply4x4(projection_, view_, composite_);
    camera->GetPosition(glm::value_ptr(camera_position_));
    V3 focal{};
    camera->GetFocalPoint(glm::value_ptr(focal));
    view_direction_ = normalized(focal - camera_position_);
    parallel_ = camera->GetParallelProjection() != 0;
    two_sided_ = renderer->GetTwoSidedLighting() != 0;
    vtkLightCollection* lights = renderer->GetLights();
    lights->InitTraversal();
    for (vtkLight* l = lights->GetNextItem(); l != nullptr; l = lights->GetNextItem()) {
      if (l->GetSwitch() == 0) continue;
      V3 pos{}, foc{}, dc{}, sc{};
      l->GetTransformedPosition(glm::value_ptr(pos));
      l->GetTransformedFocalPoint(glm::value_ptr(foc));
      l->GetDiffuseColor(glm::value_ptr(dc));
      l->GetSpecularColor(glm::value_ptr(sc));
      const double k = l->GetIntensity();
      lights_.push_back({normalized(pos - foc), (dc * k), (sc * k)});
    }
  }

  QRectF viewportRect() const { return viewportInPicture(renderer_, window_height_); }

  void captureProps() {
    vtkPropCollection* props = renderer_->GetViewProps();
    props->InitTraversal();
    for (vtkProp* p = props->GetNextProp(); p != nullptr; p = props->GetNextProp()) {
      if (p->GetVisibility() == 0) continue;
      if (auto* text = vtkTextActor::SafeDownCast(p)) {
        appendTextActorLines(text, renderer_, {vx_, vy_, vw_, vh_}, window_height_, style_, texts_);
      } else if (auto* billboard = vtkBillboardTextActor3D::SafeDownCast(p)) {
        captureText3D(billboard->GetInput(), billboard->GetTextProperty(), billboard->GetPosition());
      } else if (auto* text3d = vtkTextActor3D::SafeDownCast(p)) {
        captureText3D(text3d->GetInput(), text3d->GetTextProperty(), text3d->GetPosition());
      } else if (vtkActor2D::SafeDownCast(p) != nullptr) {
        // No other 2D actor appears in the panes.
      } else {
        p->InitPathTraversal();
        for (vtkAssemblyPath* path = p->GetNextPath(); path != nullptr; path = p->GetNextPath()) {
          bool visible = true;
          path->InitTraversal();
          for (vtkAssemblyNode* node = path->GetNextNode(); node != nullptr; node = path->GetNextNode())
            visible = visible && node->GetViewProp()->GetVisibility() != 0;
          vtkAssemblyNode* last = path->GetLastNode();
          auto* actor = vtkActor::SafeDownCast(last->GetViewProp());
          if (!visible || actor == nullptr) continue;
          vtkMatrix4x4* matrix = last->GetMatrix() != nullptr ? last->GetMatrix() : actor->GetMatrix();
          captureActor(actor, matrix);
        }
      }
    }
  }

  // The renderer's 3D primitives, back to front (depth_order.hpp), then its texts.
  void appendTo(std::vector<VectorPrimitive>& out) {
    const depth::Projection projection = parallel_ ? depth::Projection::Parallel : depth::Projection::Perspective;
    const depth::ToPicture to_picture = [this](const V3& eye) {
      const QPointF at = toPixels(toClip(eye));
      return glm::dvec2(at.x(), at.y());
    };
    vtkNew<vtkMatrix4x4> unproject;
    vtkMatrix4x4::Invert(projection_, unproject);
    const depth::FromPicture from_picture = [&](const glm::dvec2& at) {
      const double x = (at.x - vx_) / vw_ * 2.0 - 1.0, y = ((window_height_ - at.y) - vy_) / vh_ * 2.0 - 1.0;
      const auto eyeAt = [&](double z) {
        double ndc[4] = {x, y, z, 1.0}, eye[4];
        unproject->MultiplyPoint(ndc, eye);
        return V3(eye[0], eye[1], eye[2]) / eye[3];
      };
      const V3 near = eyeAt(-1.0), far = eyeAt(1.0);
      return depth::Ray{near, far - near};
    };
    for (const depth::Primitive& p : depth::backToFront(std::move(shapes_), projection, to_picture, from_picture))
      drawPiece(p, out);
    shapes_.clear();
    for (VectorPrimitive& t : texts_) out.push_back(std::move(t));
    texts_.clear();
  }

 private:
  struct Material {
    V3 ambient, diffuse, specular;  // colours times the coefficients
    double specular_power = 1.0;
    double opacity = 1.0;
    bool lighting = true;
  };

  // How a 3D primitive and its pieces are drawn: a face's shaded colour, a line's colour and
  // width, a marker's colour and size.
  struct Look {
    QColor color;
    double size_px = 1.0;
  };

  std::size_t look(const QColor& color, double size_px = 1.0) {
    looks_.push_back({color, size_px});
    return looks_.size() - 1;
  }

  V3 toEye(const V3& world) const { return transformPoint(view_, world); }
  V4 toClip(const V3& eye) const { return transform4(projection_, eye); }

  QPointF toPixels(const V4& clip) const {
    const double x = clip[0] / clip[3], y = clip[1] / clip[3];
    return {vx_ + (x + 1.0) * 0.5 * vw_, window_height_ - (vy_ + (y + 1.0) * 0.5 * vh_)};
  }

  // Clips a polygon (clip coordinates) to the near plane z >= -w.
  static std::vector<V4> clipNear(const std::vector<V4>& in) {
    std::vector<V4> out;
    const std::size_t n = in.size();
    for (std::size_t i = 0; i < n; ++i) {
      const V4& a = in[i];
      const V4& b = in[(i + 1) % n];
      const double da = a[2] + a[3], db = b[2] + b[3];
      if (da >= 0.0) out.push_back(a);
      if ((da >= 0.0) != (db >= 0.0)) {
        const double t = da / (da - db);
        out.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]), a[3] + t * (b[3] - a[3])});
      }
    }
    return out;
  }

  // Sutherland-Hodgman against the viewport rectangle (pixels).
  std::vector<QPointF> clipToViewport(std::vector<QPointF> poly) const {
    const QRectF r = viewportRect();
    const std::array<std::pair<int, double>, 4> edges = {
        {{0, r.left()}, {1, r.right()}, {2, r.top()}, {3, r.bottom()}}};
    for (const auto& edge : edges) {
      const int kind = edge.first;  // named variables: lambdas capture them (clang 14 cannot capture bindings)
      const double limit = edge.second;
      if (poly.empty()) break;
      auto inside = [&](const QPointF& p) {
        switch (kind) {
          case 0: return p.x() >= limit;
          case 1: return p.x() <= limit;
          case 2: return p.y() >= limit;
          default: return p.y() <= limit;
        }
      };
      auto cut = [&](const QPointF& a, const QPointF& b) {
        const bool vertical = kind < 2;
        const double t = vertical ? (limit - a.x()) / (b.x() - a.x()) : (limit - a.y()) / (b.y() - a.y());
        return a + t * (b - a);
      };
      std::vector<QPointF> out;
      for (std::size_t i = 0; i < poly.size(); ++i) {
        const QPointF& a = poly[i];
        const QPointF& b = poly[(i + 1) % poly.size()];
        if (inside(a)) out.push_back(a);
        if (inside(a) != inside(b)) out.push_back(cut(a, b));
      }
      poly = std::move(out);
    }
    return poly;
  }

  QColor shade(const Material& m, const V3& normal_in, const V3& centre) const {
    if (!m.lighting) return colorFromRgb((m.ambient + m.diffuse), m.opacity);
    const V3 to_eye = parallel_ ? -view_direction_ : normalized(camera_position_ - centre);
    V3 n = normalized(normal_in);
    if (two_sided_ && glm::dot(n, to_eye) < 0.0) n = -n;
    V3 c = m.ambient;
    for (const Light& l : lights_) {
      const double d = std::max(0.0, glm::dot(n, l.towards));
      const V3 h = normalized(l.towards + to_eye);
      const double s = d > 0.0 ? std::pow(std::max(0.0, glm::dot(n, h)), m.specular_power) : 0.0;
      for (std::size_t k = 0; k < 3; ++k) c[k] += d * m.diffuse[k] * l.diffuse[k] + s * m.specular[k] * l.specular[k];
    }
    return colorFromRgb(c, m.opacity);
  }

  // A face (world points, one normal for shading), kept in eye coordinates for the ordering.
  void addFace(const std::vector<V3>& world, const V3& normal, const Material& m) {
    V3 centre{0.0, 0.0, 0.0};
    for (const V3& p : world) centre += p;
    centre *= 1.0 / static_cast<double>(world.size());
    QColor color = quantized(shade(m, normal, centre));
    if (style_.theme == FigureTheme::Print && !m.lighting) color = forPaper(color);
    depth::Primitive face{depth::Primitive::Kind::Face, {}, look(color), 0.0};
    face.points.reserve(world.size());
    for (const V3& p : world) face.points.push_back(toEye(p));
    shapes_.push_back(std::move(face));
  }

  void addSegment(const V3& a, const V3& b, const QColor& color, double width) {
    shapes_.push_back({depth::Primitive::Kind::Segment, {toEye(a), toEye(b)}, look(paperIfPrint(color), width), 0.5 * width + 1.0});
  }

  void addPoint(const V3& p, const QColor& color, double size) {
    shapes_.push_back({depth::Primitive::Kind::Marker, {toEye(p)}, look(paperIfPrint(color), size), 0.5 * size + 1.0});
  }

  QColor paperIfPrint(const QColor& c) const { return style_.theme == FigureTheme::Print ? forPaper(c) : c; }

  // A face piece projected, clipped to the near plane and the viewport.
  void emitFace(const std::vector<V3>& eye, const Look& look, std::vector<VectorPrimitive>& out) const {
    std::vector<V4> clip;
    clip.reserve(eye.size());
    for (const V3& p : eye) clip.push_back(toClip(p));
    const std::vector<V4> near = clipNear(clip);
    if (near.size() < 3) return;
    std::vector<QPointF> pixels;
    pixels.reserve(near.size());
    for (const V4& c : near) pixels.push_back(toPixels(c));
    pixels = clipToViewport(std::move(pixels));
    if (pixels.size() < 3) return;
    VectorPrimitive prim;
    prim.kind = VectorPrimitive::Kind::Polygon;
    prim.points = std::move(pixels);
    prim.color = look.color;
    // Counter-clockwise on the picture, so that faces painted as one path (consecutive faces
    // of one colour, see paintVectorPicture) fill their union under the nonzero rule.
    double area = 0.0;
    for (std::size_t i = 0; i < prim.points.size(); ++i) {
      const QPointF& a = prim.points[i];
      const QPointF& b = prim.points[(i + 1) % prim.points.size()];
      area += a.x() * b.y() - b.x() * a.y();
    }
    if (area > 0.0) std::reverse(prim.points.begin(), prim.points.end());  // y down: positive is clockwise
    out.push_back(std::move(prim));
  }

  // A line piece clipped to the near plane and the viewport.
  void emitSegment(const V3& a, const V3& b, const Look& look, std::vector<VectorPrimitive>& out) const {
    V4 ca = toClip(a), cb = toClip(b);
    const double da = ca[2] + ca[3], db = cb[2] + cb[3];
    if (da < 0.0 && db < 0.0) return;
    if (da < 0.0 || db < 0.0) {  // one end behind the near plane
      const double t = da / (da - db);
      const V4 cut = ca + (cb - ca) * t;
      (da < 0.0 ? ca : cb) = cut;
    }
    QPointF pa = toPixels(ca), pb = toPixels(cb);
    if (!clipSegment(pa, pb)) return;
    VectorPrimitive prim;
    prim.kind = VectorPrimitive::Kind::Polyline;
    prim.points = {pa, pb};
    prim.color = look.color;
    prim.line_width_px = look.size_px;
    out.push_back(std::move(prim));
  }

  void drawPiece(const depth::Primitive& p, std::vector<VectorPrimitive>& out) const {
    const Look& look = looks_[p.look];
    switch (p.kind) {
      case depth::Primitive::Kind::Face: emitFace(p.points, look, out); break;
      case depth::Primitive::Kind::Segment: emitSegment(p.points[0], p.points[1], look, out); break;
      case depth::Primitive::Kind::Marker: emitMarker(p.points[0], look, out); break;
    }
  }

  // A point as a square of its size, when it is in front of the camera and in the viewport.
  void emitMarker(const V3& eye, const Look& look, std::vector<VectorPrimitive>& out) const {
    const V4 c = toClip(eye);
    if (c[2] + c[3] < 0.0 || c[3] <= 0.0) return;
    const QPointF at = toPixels(c);
    if (!viewportRect().contains(at)) return;
    const double h = std::max(0.5, look.size_px * 0.5);
    VectorPrimitive prim;
    prim.kind = VectorPrimitive::Kind::Polygon;
    prim.points = {at + QPointF(-h, -h), at + QPointF(h, -h), at + QPointF(h, h), at + QPointF(-h, h)};
    prim.color = look.color;
    out.push_back(std::move(prim));
  }

  // Liang-Barsky against the viewport rectangle.
  bool clipSegment(QPointF& a, QPointF& b) const {
    const QRectF r = viewportRect();
    double t0 = 0.0, t1 = 1.0;
    const double dx = b.x() - a.x(), dy = b.y() - a.y();
    const std::array<std::pair<double, double>, 4> tests = {
        {{-dx, a.x() - r.left()}, {dx, r.right() - a.x()}, {-dy, a.y() - r.top()}, {dy, r.bottom() - a.y()}}};
    for (const auto& [p, q] : tests) {
      if (p == 0.0) {
        if (q < 0.0) return false;
        continue;
      }
      const double t = q / p;
      if (p < 0.0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
      if (t0 > t1) return false;
    }
    const QPointF a0 = a;
    a = a0 + t0 * QPointF(dx, dy);
    b = a0 + t1 * QPointF(dx, dy);
    return true;
  }


  void captureActor(vtkActor* actor, vtkMatrix4x4* matrix) {
    auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
    if (mapper == nullptr) return;  // the panes draw every actor through a vtkPolyDataMapper
    mapper->Update();
    vtkPolyData* data = mapper->GetInput();
    if (data == nullptr || data->GetNumberOfPoints() == 0) return;
    vtkProperty* prop = actor->GetProperty();
    Material m;
    V3 ac{}, dc{}, sc{};
    prop->GetAmbientColor(glm::value_ptr(ac));
    prop->GetDiffuseColor(glm::value_ptr(dc));
    prop->GetSpecularColor(glm::value_ptr(sc));
    m.ambient = ac * prop->GetAmbient();
    m.diffuse = dc * prop->GetDiffuse();
    m.specular = sc * prop->GetSpecular();
    m.specular_power = prop->GetSpecularPower();
    m.opacity = prop->GetOpacity();
    m.lighting = prop->GetLighting();
    const bool cull_back = prop->GetBackfaceCulling() != 0, cull_front = prop->GetFrontfaceCulling() != 0;
    const int representation = prop->GetRepresentation();
    const double line_width = prop->GetLineWidth();
    const double point_size = prop->GetPointSize();

    // Colours by scalars, when the mapper shows them (per point or per cell).
    vtkUnsignedCharArray* colors = nullptr;
    int cell_flag = 0;
    if (mapper->GetScalarVisibility() != 0) colors = mapper->MapScalars(data, m.opacity, cell_flag);
    auto colorOf = [&](vtkIdType id) {
      const double* c = colors->GetTuple4(id);
      return V4{c[0] / 255.0, c[1] / 255.0, c[2] / 255.0, c[3] / 255.0};
    };

    // Points and normals in world coordinates (normals by the inverse transpose).
    vtkPoints* points = data->GetPoints();
    const vtkIdType n_points = points->GetNumberOfPoints();
    std::vector<V3> world(static_cast<std::size_t>(n_points));
    for (vtkIdType i = 0; i < n_points; ++i) {
      V3 p{};
      points->GetPoint(i, glm::value_ptr(p));
      world[static_cast<std::size_t>(i)] = transformPoint(matrix, p);
    }
    vtkNew<vtkMatrix4x4> inverse;
    vtkMatrix4x4::Invert(matrix, inverse);
    double normal_matrix[3][3];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) normal_matrix[r][c] = inverse->GetElement(c, r);
    vtkDataArray* point_normals = data->GetPointData()->GetNormals();
    vtkDataArray* cell_normals = data->GetCellData()->GetNormals();

    struct Face {
      std::vector<V3> points;
      V3 normal;
      Material material;
    };
    std::vector<Face> faces;
    vtkIdType cell_id = 0;
    auto materialFor = [&](const vtkIdType* ids, vtkIdType n, vtkIdType cell) {
      Material cm = m;
      if (colors == nullptr || cell_flag == 2) return cm;
      V4 c{0.0, 0.0, 0.0, 0.0};
      if (cell_flag == 1) {
        c = colorOf(cell);
      } else {
        for (vtkIdType i = 0; i < n; ++i) {
          const V4 pc = colorOf(ids[i]);
          for (std::size_t k = 0; k < 4; ++k) c[k] += pc[k] / static_cast<double>(n);
        }
      }
      const V3 rgb{c[0], c[1], c[2]};
      cm.ambient = rgb * prop->GetAmbient();
      cm.diffuse = rgb * prop->GetDiffuse();
      cm.opacity = c[3];
      return cm;
    };
    auto unlitColor = [](const Material& cm) { return colorFromRgb((cm.ambient + cm.diffuse), cm.opacity); };
    auto lineColor = [&](const Material& cm) {
      return cm.lighting ? colorFromRgb((cm.ambient + cm.diffuse), cm.opacity) : unlitColor(cm);
    };

    auto face = [&](const vtkIdType* ids, vtkIdType n, vtkIdType cell) {
      if (n < 3) return;
      const Material cm = materialFor(ids, n, cell);
      std::vector<V3> pts;
      pts.reserve(static_cast<std::size_t>(n));
      for (vtkIdType i = 0; i < n; ++i) pts.push_back(world[static_cast<std::size_t>(ids[i])]);
      // Newell's normal: the face's own orientation (for culling) and the shading fallback.
      V3 geometric{0.0, 0.0, 0.0};
      for (std::size_t i = 0; i < pts.size(); ++i) geometric += glm::cross(pts[i], pts[(i + 1) % pts.size()]);
      V3 normal = geometric;
      if (cell_normals != nullptr) {
        V3 cn{};
        cell_normals->GetTuple(cell, glm::value_ptr(cn));
        normal = transformVector(normal_matrix, cn);
      } else if (point_normals != nullptr) {
        V3 sum{0.0, 0.0, 0.0};
        for (vtkIdType i = 0; i < n; ++i) {
          V3 pn{};
          point_normals->GetTuple(ids[i], glm::value_ptr(pn));
          sum += normalized(transformVector(normal_matrix, pn));
        }
        if (glm::dot(sum, sum) > 1e-12) normal = sum;
      }
      if (cull_back || cull_front) {
        const V3 to_eye = parallel_ ? -view_direction_ : (camera_position_ - pts.front());
        const bool front = glm::dot(geometric, to_eye) > 0.0;
        if ((front && cull_front) || (!front && cull_back)) return;
      }
      if (representation == VTK_WIREFRAME) {
        const QColor c = lineColor(cm);
        for (vtkIdType i = 0; i < n; ++i) addSegment(pts[static_cast<std::size_t>(i)], pts[static_cast<std::size_t>((i + 1) % n)], c, line_width);
        return;
      }
      if (representation == VTK_POINTS) {
        for (vtkIdType i = 0; i < n; ++i) addPoint(pts[static_cast<std::size_t>(i)], lineColor(cm), point_size);
        return;
      }
      faces.push_back({std::move(pts), normal, cm});
    };

    const auto each = [](vtkCellArray* cells, const auto& visit) {
      if (cells == nullptr) return;
      auto it = vtk::TakeSmartPointer(cells->NewIterator());
      for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell()) {
        vtkIdType n = 0;
        const vtkIdType* ids = nullptr;
        it->GetCurrentCell(n, ids);
        visit(ids, n);
      }
    };
    each(data->GetVerts(), [&](const vtkIdType* ids, vtkIdType n) {
      const Material cm = materialFor(ids, n, cell_id);
      for (vtkIdType i = 0; i < n; ++i) addPoint(world[static_cast<std::size_t>(ids[i])], lineColor(cm), point_size);
      ++cell_id;
    });
    each(data->GetLines(), [&](const vtkIdType* ids, vtkIdType n) {
      const Material cm = materialFor(ids, n, cell_id);
      const QColor c = lineColor(cm);
      if (representation == VTK_POINTS) {
        for (vtkIdType i = 0; i < n; ++i) addPoint(world[static_cast<std::size_t>(ids[i])], c, point_size);
      } else {
        for (vtkIdType i = 0; i + 1 < n; ++i)
          addSegment(world[static_cast<std::size_t>(ids[i])], world[static_cast<std::size_t>(ids[i + 1])], c, line_width);
      }
      ++cell_id;
    });
    each(data->GetPolys(), [&](const vtkIdType* ids, vtkIdType n) {
      face(ids, n, cell_id);
      ++cell_id;
    });
    each(data->GetStrips(), [&](const vtkIdType* ids, vtkIdType n) {
      for (vtkIdType i = 0; i + 2 < n; ++i) {  // every other triangle turned back to the strip's winding
        const vtkIdType tri[3] = {ids[i], (i % 2 == 0) ? ids[i + 1] : ids[i + 2], (i % 2 == 0) ? ids[i + 2] : ids[i + 1]};
        face(tri, 3, cell_id);
      }
      ++cell_id;
    });
    addFaces(faces);
  }

  // The faces of one actor. An opaque closed surface hides its own far side, so its faces
  // turned away from the eye are left out (about half of them). Closed: every edge (by its
  // end points' positions) is shared by exactly two faces, once in each direction (a
  // consistent winding); the sign of the enclosed volume then says which side is out. Any
  // other mesh, or a translucent one, keeps every face.
  template <typename Face>
  void addFaces(const std::vector<Face>& faces) {
    bool opaque = !faces.empty();
    V3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (const Face& f : faces) {
      opaque = opaque && f.material.opacity >= 1.0;
      for (const V3& p : f.points)
        for (std::size_t k = 0; k < 3; ++k) {
          lo[k] = std::min(lo[k], p[k]);
          hi[k] = std::max(hi[k], p[k]);
        }
    }
    double side = 0.0;  // +1: the winding's normals point out, -1: in, 0: not closed or translucent
    if (opaque) {
      const double cell = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-12}) * 1e-6;
      using Key = std::array<long long, 3>;
      const auto key = [&](const V3& p) {
        return Key{std::llround((p[0] - lo[0]) / cell), std::llround((p[1] - lo[1]) / cell), std::llround((p[2] - lo[2]) / cell)};
      };
      std::map<std::pair<Key, Key>, std::pair<int, int>> edges;  // (a < b): uses a -> b, b -> a
      double volume6 = 0.0;
      for (const Face& f : faces) {
        const std::size_t n = f.points.size();
        V3 newell{0.0, 0.0, 0.0};
        for (std::size_t i = 0; i < n; ++i) {
          const V3 a = (f.points[i] - lo), b = (f.points[(i + 1) % n] - lo);
          newell += glm::cross(a, b);
          const Key ka = key(f.points[i]), kb = key(f.points[(i + 1) % n]);
          if (ka == kb) continue;
          auto& e = ka < kb ? edges[{ka, kb}] : edges[{kb, ka}];
          (ka < kb ? e.first : e.second) += 1;
        }
        volume6 += glm::dot(newell, (f.points[0] - lo));
      }
      const bool closed = std::all_of(edges.begin(), edges.end(), [](const auto& e) {
        return e.second.first == 1 && e.second.second == 1;
      });
      if (closed && std::abs(volume6) > 1e-12) side = volume6 > 0.0 ? 1.0 : -1.0;
    }
    for (const Face& f : faces) {
      if (side != 0.0) {
        const std::size_t n = f.points.size();
        V3 newell{0.0, 0.0, 0.0};
        for (std::size_t i = 0; i < n; ++i) newell += glm::cross(f.points[i], f.points[(i + 1) % n]);
        const V3 to_eye = parallel_ ? -view_direction_ : normalized(camera_position_ - f.points[0]);
        if (side * glm::dot(normalized(newell), to_eye) < -0.02) continue;
      }
      addFace(f.points, f.normal, f.material);
    }
  }

  void captureText3D(const char* input, vtkTextProperty* tp, const double* position) {
    if (input == nullptr || tp == nullptr) return;
    const V4 c = transform4(composite_, {position[0], position[1], position[2]});
    if (c[3] <= 0.0 || c[2] + c[3] < 0.0) return;
    const QPointF at = toPixels(c);
    const double y_up = window_height_ - at.y();
    appendTextLines(input, tp, {at.x(), at.x(), y_up, y_up}, dpiOf(renderer_), window_height_, style_, texts_);
  }

  vtkRenderer* renderer_;
  int window_height_;
  VectorStyle style_;
  int vx_ = 0, vy_ = 0, vw_ = 1, vh_ = 1;
  vtkNew<vtkMatrix4x4> view_, projection_, composite_;
  V3 camera_position_{};
  V3 view_direction_{};
  bool parallel_ = false;
  bool two_sided_ = true;
  std::vector<Light> lights_;
  std::vector<depth::Primitive> shapes_;
  std::vector<Look> looks_;
  std::vector<VectorPrimitive> texts_;
};

}  // namespace

QRectF viewportInPicture(vtkRenderer* renderer, int window_height) {
  const int* origin = renderer->GetOrigin();
  const int* size = renderer->GetSize();
  return {static_cast<double>(origin[0]), static_cast<double>(window_height - origin[1] - size[1]),
          static_cast<double>(size[0]), static_cast<double>(size[1])};
}

void captureRenderer(vtkRenderer* renderer, int window_height, const VectorStyle& style,
                     std::vector<VectorPrimitive>& out) {
  RendererCapture capture(renderer, window_height, style);
  capture.captureProps();
  capture.appendTo(out);
}

}  // namespace rotlab::ui
