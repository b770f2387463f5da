#include "scenes/pane_renderer.hpp"

#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderer.h>
#include <vtkOpenGLState.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindow.h>

#include <array>

namespace rotlab::ui::detail {
namespace {

// The OpenGL enumerants used here (values fixed by the OpenGL specification): vtkOpenGLState
// takes plain integers, and no GL header is included (the target's precompiled Qt headers
// bring Qt's own, which VTK's GLEW header refuses to follow).
constexpr unsigned kGlColorBufferBit = 0x00004000;  // GL_COLOR_BUFFER_BIT
constexpr unsigned kGlDepthBufferBit = 0x00000100;  // GL_DEPTH_BUFFER_BIT
constexpr unsigned kGlDepthTest = 0x0B71;           // GL_DEPTH_TEST
constexpr unsigned char kGlTrue = 1;                // GL_TRUE

// Clears as vtkOpenGLRenderer::Clear does and draws the same gradient (Background at the
// bottom, Background2 at the top, 8-bit colours truncated as VTK does) from a quad that is
// only touched when the viewport's size or a colour changes.
class PaneRenderer : public vtkOpenGLRenderer {
 public:
  static PaneRenderer* New();
  vtkTypeMacro(PaneRenderer, vtkOpenGLRenderer)

  void Clear() override {
    if (Transparent() || !GradientBackground || TexturedBackground) {
      Superclass::Clear();
      return;
    }
    vtkOpenGLState* state = GetState();
    unsigned mask = kGlColorBufferBit;
    state->vtkglClearColor(static_cast<float>(Background[0]), static_cast<float>(Background[1]),
                           static_cast<float>(Background[2]), static_cast<float>(BackgroundAlpha));
    if (!GetPreserveDepthBuffer()) {
      state->vtkglClearDepth(1.0);
      mask |= kGlDepthBufferBit;
      state->vtkglDepthMask(kGlTrue);
    }
    state->vtkglColorMask(kGlTrue, kGlTrue, kGlTrue, kGlTrue);
    state->vtkglClear(mask);
    updateQuad();
    state->vtkglDisable(kGlDepthTest);
    quad_->RenderOverlay(this);
    state->vtkglEnable(kGlDepthTest);
  }

  void ReleaseGraphicsResources(vtkWindow* window) override {
    quad_->ReleaseGraphicsResources(window);
    Superclass::ReleaseGraphicsResources(window);
  }

 protected:
  PaneRenderer() {
    vtkNew<vtkCellArray> triangles;
    for (const std::array<vtkIdType, 3>& t : {std::array<vtkIdType, 3>{0, 1, 2}, std::array<vtkIdType, 3>{0, 2, 3}})
      triangles->InsertNextCell(3, t.data());
    points_->SetNumberOfPoints(4);
    colors_->SetNumberOfComponents(4);
    colors_->SetNumberOfTuples(4);
    polydata_->SetPoints(points_);
    polydata_->SetPolys(triangles);
    polydata_->GetPointData()->SetScalars(colors_);
    vtkNew<vtkPolyDataMapper2D> mapper;
    mapper->SetInputData(polydata_);
    quad_->SetMapper(mapper);
  }

 private:
  void updateQuad() {
    const int* size = GetSize();
    const std::array<float, 6> colors{
        static_cast<float>(Background[0] * 255),  static_cast<float>(Background[1] * 255),
        static_cast<float>(Background[2] * 255),  static_cast<float>(Background2[0] * 255),
        static_cast<float>(Background2[1] * 255), static_cast<float>(Background2[2] * 255)};
    if (size[0] == size_[0] && size[1] == size_[1] && colors == colors_of_) return;
    size_ = {size[0], size[1]};
    colors_of_ = colors;
    points_->SetPoint(0, 0, 0, 0);
    points_->SetPoint(1, size[0], 0, 0);
    points_->SetPoint(2, size[0], size[1], 0);
    points_->SetPoint(3, 0, size[1], 0);
    const float bottom[4] = {colors[0], colors[1], colors[2], 255.0f};
    const float top[4] = {colors[3], colors[4], colors[5], 255.0f};
    colors_->SetTuple(0, bottom);
    colors_->SetTuple(1, bottom);
    colors_->SetTuple(2, top);
    colors_->SetTuple(3, top);
    points_->Modified();
    colors_->Modified();
    polydata_->Modified();
  }

  vtkNew<vtkActor2D> quad_;
  vtkNew<vtkPolyData> polydata_;
  vtkNew<vtkPoints> points_;
  vtkNew<vtkUnsignedCharArray> colors_;
  std::array<int, 2> size_{-1, -1};
  std::array<float, 6> colors_of_{};
};

vtkStandardNewMacro(PaneRenderer);

}  // namespace

vtkSmartPointer<vtkRenderer> makePaneRenderer() { return vtkSmartPointer<PaneRenderer>::New(); }

}  // namespace rotlab::ui::detail
