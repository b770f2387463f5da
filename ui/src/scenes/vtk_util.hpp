#pragma once
// Private helpers shared by the scenes: the one conversion from rotlab matrices to VTK, and
// small builders for arrows, labels, captions and polylines. VTK only; no Qt.

#include <rotlab/ui/scene.hpp>
#include "scenes/label_layout.hpp"

#include <rotlab/rotlab.hpp>

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTubeFilter.h>

#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

class vtkMatrix4x4;
class vtkRenderer;

namespace rotlab::ui::detail {

/// Writes the affine map p -> r * diag(scale) * p + translation into `out`.
/// rotlab::Mat3 is indexed at(m, row, col) (GLM stores columns); VTK's Element[row][col]
/// speaks rows first, so entry (row, col) goes to Element[row][col]. Both use column vectors.
/// Only an entry that changes marks `out` modified (and with it the props it moves): the same
/// pose again leaves the picture's time alone.
void setMatrix(vtkMatrix4x4* out, const Mat3& r, const Vec3& scale = Vec3(1.0),
               const Vec3& translation = Vec3(0.0));
vtkSmartPointer<vtkMatrix4x4> toVtkMatrix(const Mat3& r, const Vec3& scale = Vec3(1.0),
                                          const Vec3& translation = Vec3(0.0));

/// A rotation whose first column is the unit vector `direction` (columns r, s, t of
/// eq. (13)-(15) via completeToBasis, with t = r x s so that det = +1).
Mat3 frameWithFirstAxis(const Vec3& direction);

/// An actor for `data` with a flat colour and Phong-ish material.
vtkSmartPointer<vtkActor> makeActor(vtkPolyData* data, const Rgb& color, double opacity = 1.0,
                                    double specular = 0.2);

/// An arrow along +x from 0 to 1 with absolute shaft and tip radii (for length 1). Scale
/// only the x axis (setArrow) so thickness stays when the length changes.
vtkSmartPointer<vtkPolyData> makeArrowData(double shaft_radius, double tip_radius,
                                           double tip_length);
/// Points an arrow actor made from makeArrowData along `direction` (any length > 0) from
/// `origin`, its length |direction|.
void setArrow(vtkActor* arrow, const Vec3& origin, const Vec3& direction);

/// A label at a 3D point, drawn in 2D over the scene at a constant pixel size; moving it
/// keeps its rasterized text, and a scene's LabelLayout keeps it clear of other texts
/// (label_layout.hpp).
vtkSmartPointer<vtkTextActor> makeLabel(const std::string& text, const Rgb& color,
                                                   int font_size, bool bold = false);
void setLabelPosition(vtkTextActor* label, const Vec3& position);
/// The world axes x, y, z as arrows of `length` from the origin (made from `arrow`, see
/// makeArrowData), each with its letter just past the tip, added to `renderer`.
void addWorldAxes(vtkRenderer* renderer, vtkPolyData* arrow, double length);

/// A 2D caption anchored at a corner of the viewport in normalized coordinates; justification
/// follows the anchor (left/right, top/bottom).
enum class Corner { TopLeft, TopRight, BottomLeft, BottomRight };
vtkSmartPointer<vtkTextActor> makeCaption(Corner corner, const Rgb& color, int font_size,
                                          bool bold = false);

/// Replaces the points of `data` by one open polyline through `points` (or several, one per
/// inner vector). The same lines again leave `data` unmodified.
void setPolylines(vtkPolyData* data, const std::vector<std::vector<Vec3>>& lines);
vtkSmartPointer<vtkPolyData> makePolylineData();

/// A sphere mesh (glyph source, dots), built once.
vtkSmartPointer<vtkPolyData> makeSphereData(double radius, int theta_resolution = 20, int phi_resolution = 14);

/// A polyline drawn as a tube whose points are replaced on update (small data only).
struct TubeLine {
  vtkSmartPointer<vtkPolyData> line;
  vtkSmartPointer<vtkTubeFilter> tube;
  vtkSmartPointer<vtkActor> actor;
  TubeLine(double radius, const Rgb& color, double opacity = 1.0);
  void set(const std::vector<std::vector<Vec3>>& lines) { setPolylines(line, lines); }
};

/// Scales every text of a renderer with its viewport: the font sizes given at construction
/// are for a viewport 420 logical pixels tall (pixels * 72 / window DPI, so a 2x export with
/// doubled DPI keeps the layout); smaller panes get smaller text, down to 60 % but never below
/// kSmallestFontPx pixels at the pane's own text DPI (follow(); a text given smaller keeps its
/// size), larger up to 130 %. A caption (a text at a corner, not at a point of the scene) is
/// made smaller still where its longest line would run past the viewport's edges. Applied when
/// a render starts (vtkCommand::StartEvent), for a text whose factor, viewport width or words
/// changed.
class FontScaler {
 public:
  /// The least size a text is scaled down to, in pixels of the pane as shown (not of an
  /// export at 2x or 4x, which scales it with everything): readable on a laptop at 1280x720.
  static constexpr int kSmallestFontPx = 11;
  /// Texts of `renderer`, sized by the viewport of `measured` (default: the same renderer).
  explicit FontScaler(vtkRenderer* renderer, vtkRenderer* measured = nullptr);
  ~FontScaler();
  FontScaler(const FontScaler&) = delete;
  FontScaler& operator=(const FontScaler&) = delete;
  /// Registers every vtkTextActor now in the renderer, with its current size as base.
  void addAll();
  /// The pane's text DPI (ViewState::pane_text_dpi), which sets the least sizes in points
  /// (11 pt at a desk's 72 DPI, 6 pt at a lecture's 156), the same in a 2x or 4x export.
  void follow(const ViewState& state);

 private:
  struct Scaled {
    vtkSmartPointer<vtkTextActor> text;
    int base_pt;
    bool caption;
    std::string sized_for_words;  // the words its size was fitted to (captions)
  };
  void apply();
  vtkRenderer* renderer_;
  vtkRenderer* measured_;
  unsigned long tag_ = 0;
  std::vector<Scaled> texts_;
  // Points for `pane_px` pixels of the pane as shown (at its text DPI), rounded up.
  int pointsFor(double pane_px) const;
  double factor_ = 1.0;
  int viewport_width_px_ = 0;
  int pane_text_dpi_ = kDeskPaneTextDpi;
};

/// The latest modification time of anything that shows in the scene's picture: its
/// renderers and cameras, every actor (with its property, matrix, mapper and everything
/// upstream of the mapper, the pipeline left as it is), every other prop's own time (an
/// assembly's parts count with their own times only), texts and label anchors. A picture older
/// than this is stale.
vtkMTimeType pictureMTime(const Scene& scene);

/// Gradient background, FXAA and no culler (dropCuller), shared by every pane.
void styleRenderer(vtkRenderer* renderer);
/// Removes VTK's frustum culler (the panes' props are always in view).
void dropCuller(vtkRenderer* renderer);
/// Plain alpha blending for translucent actors instead of VTK's order-independent pass (the
/// renderer's FXAA setting still applies).
void useBlendedTranslucency(vtkRenderer* renderer);

/// Scene colours used by more than one pane.
inline constexpr Rgb kTextRgb = {0.95, 0.95, 0.97};
inline constexpr Rgb kWorldXRgb = {1.0, 0.25, 0.25};
inline constexpr Rgb kWorldYRgb = {0.25, 0.9, 0.3};
inline constexpr Rgb kWorldZRgb = {0.3, 0.5, 1.0};
inline constexpr Rgb kBodyXRgb = {0.75, 0.08, 0.08};
inline constexpr Rgb kBodyYRgb = {0.05, 0.55, 0.12};
inline constexpr Rgb kBodyZRgb = {0.08, 0.2, 0.75};
Rgb worldAxisRgb(Axis a);
Rgb bodyAxisRgb(Axis a);

/// Joins text pieces (GCC 12 reports false -Wrestrict errors on "literal" + std::string chains).
std::string concat(std::initializer_list<std::string_view> parts);

/// Degrees with one decimal, never "-0.0".
std::string formatDeg(double angle_rad, int decimals = 1);
/// formatDeg, or kHiddenNumber and the degree sign when `hidden` (a posed exercise's answer).
std::string formatDeg(double angle_rad, bool hidden, int decimals = 1);
/// formatNumberFixed, or kHiddenNumber when `hidden`.
std::string formatNumber(double value, bool hidden, int decimals);
/// "\n(the numbers are hidden until you check your answer ...)" when `hidden`, else "".
std::string hiddenNoteLine(bool hidden);

}  // namespace rotlab::ui::detail
