#include "scene_render.hpp"

#include "pane_grid.hpp"
#include "session/atomic_file.hpp"

#include <QBuffer>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOggTheoraWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkWindowToImageFilter.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace rotlab::ui {

namespace {

constexpr int kMinSidePx = 16;
constexpr int kMaxSidePx = 8192;
constexpr int kMaxScaledSidePx = 16384;
constexpr int kBaseDpi = 72;  // VTK's default: font sizes are in points at 72 dpi

using Viewport = std::array<double, 4>;  // xmin, ymin, xmax, ymax in [0, 1], y up

// The pane's cell of paneGrid() as a VTK viewport (x0, y0, x1, y1; y from the bottom).
Viewport cellOf(std::size_t index, std::size_t count) {
  const PaneGrid grid = paneGrid(static_cast<int>(count));
  const PaneGridCell& cell = grid.cells.at(index);
  const double cols = grid.columns, rows = grid.rows;
  return {cell.column / cols, 1.0 - (cell.row + 1) / rows, (cell.column + cell.column_span) / cols,
          1.0 - cell.row / rows};
}

// A viewport given relative to the whole window, mapped into a cell.
Viewport mapInto(const Viewport& cell, const double* vp) {
  const double w = cell[2] - cell[0];
  const double h = cell[3] - cell[1];
  return {cell[0] + vp[0] * w, cell[1] + vp[1] * h, cell[0] + vp[2] * w, cell[1] + vp[3] * h};
}

// Puts the scenes into an off-screen window for the duration of one export and takes them
// out again (a renderer belongs to one window at a time).
class OffscreenWindow {
 public:
  OffscreenWindow(const std::vector<Scene*>& scenes, const RenderOptions& options) : scenes_(scenes) {
    validateRenderOptions(options);
    if (scenes.empty()) throw InputError("nothing to render: no pane given");
    if (scenes.size() > 6) throw InputError("at most six panes fit in one picture");
    width_ = options.width_px * options.scale;
    height_ = options.height_px * options.scale;
    window_->SetOffScreenRendering(1);
    window_->SetMultiSamples(0);
    window_->SetAlphaBitPlanes(options.transparent ? 1 : 0);
    window_->SetSize(width_, height_);
    window_->SetDPI(kBaseDpi * options.scale);
    for (std::size_t i = 0; i < scenes.size(); ++i) {
      const Viewport cell = cellOf(i, scenes.size());
      std::vector<vtkRenderer*> renderers{scenes[i]->renderer()};
      for (vtkRenderer* inset : scenes[i]->insetRenderers()) renderers.push_back(inset);
      for (vtkRenderer* r : renderers) {
        Saved saved{r, {}, r->GetBackgroundAlpha(), r->GetGradientBackground()};
        r->GetViewport(saved.viewport.data());
        saved_.push_back(saved);
        const Viewport vp = mapInto(cell, saved.viewport.data());
        r->SetViewport(vp[0], vp[1], vp[2], vp[3]);
        if (options.transparent) {
          r->SetBackgroundAlpha(0.0);
          r->GradientBackgroundOff();
        }
        window_->AddRenderer(r);
      }
    }
  }

  ~OffscreenWindow() {
    for (const Saved& s : saved_) {
      window_->RemoveRenderer(s.renderer);
      s.renderer->SetViewport(s.viewport[0], s.viewport[1], s.viewport[2], s.viewport[3]);
      s.renderer->SetBackgroundAlpha(s.background_alpha);
      s.renderer->SetGradientBackground(s.gradient);
    }
    window_->Finalize();
  }

  OffscreenWindow(const OffscreenWindow&) = delete;
  OffscreenWindow& operator=(const OffscreenWindow&) = delete;

  vtkRenderWindow* window() { return window_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct Saved {
    vtkRenderer* renderer;
    std::array<double, 4> viewport;
    double background_alpha;
    bool gradient;
  };
  std::vector<Scene*> scenes_;
  std::vector<Saved> saved_;
  vtkNew<vtkRenderWindow> window_;
  int width_ = 0;
  int height_ = 0;
};

QImage toQImage(vtkImageData* data) {
  int dims[3];
  data->GetDimensions(dims);
  const int components = data->GetNumberOfScalarComponents();
  const auto* pixels = static_cast<const unsigned char*>(data->GetScalarPointer());
  QImage image(dims[0], dims[1], components == 4 ? QImage::Format_RGBA8888 : QImage::Format_RGB888);
  const int row_bytes = dims[0] * components;
  for (int y = 0; y < dims[1]; ++y)  // VTK's rows start at the bottom
    std::memcpy(image.scanLine(dims[1] - 1 - y), pixels + static_cast<std::ptrdiff_t>(y) * row_bytes,
                static_cast<std::size_t>(row_bytes));
  return image;
}

QImage grab(OffscreenWindow& off, bool transparent) {
  off.window()->Render();
  vtkNew<vtkWindowToImageFilter> filter;
  filter->SetInput(off.window());
  filter->SetInputBufferType(transparent ? VTK_RGBA : VTK_RGB);
  filter->ReadFrontBufferOff();
  filter->ShouldRerenderOff();
  filter->Update();
  return toQImage(filter->GetOutput());
}

std::string str(const QString& s) { return s.toStdString(); }

// Fails early, naming the path, when the target's folder is missing (before any rendering).
void requireWritableFolder(const QString& path) {
  const QFileInfo dir(QFileInfo(path).absolutePath());
  if (!dir.isDir()) throw IoError("cannot write '" + str(path) + "': the folder '" + str(dir.filePath()) + "' does not exist");
}

// rename(2) replaces the target atomically (QFile::rename would refuse an existing one).
void renameOver(const QString& from, const QString& to) {
  if (std::rename(QFile::encodeName(from).constData(), QFile::encodeName(to).constData()) != 0)
    throw IoError("cannot write '" + str(to) + "': " + std::strerror(errno));
}

}  // namespace

void validateRenderOptions(const RenderOptions& options) {
  auto check_side = [](int px, const char* what) {
    if (px < kMinSidePx || px > kMaxSidePx)
      throw InputError(std::string(what) + " " + std::to_string(px) + " px is out of range (" +
                                  std::to_string(kMinSidePx) + " to " + std::to_string(kMaxSidePx) + ")");
  };
  check_side(options.width_px, "width");
  check_side(options.height_px, "height");
  if (options.scale != 1 && options.scale != 2 && options.scale != 4)
    throw InputError("scale " + std::to_string(options.scale) + " is not 1, 2 or 4");
  if (options.width_px * options.scale > kMaxScaledSidePx || options.height_px * options.scale > kMaxScaledSidePx)
    throw InputError("the scaled picture would exceed " + std::to_string(kMaxScaledSidePx) + " px");
}

QImage renderScenes(const std::vector<Scene*>& scenes, const RenderOptions& options) {
  OffscreenWindow off(scenes, options);
  return grab(off, options.transparent);
}

// Every byte checked, temp + fsync + rename (QSaveFile takes a short write for a success).
void writeBytesAtomically(const QByteArray& bytes, const QString& path) { writeFileAtomically(path, bytes); }

void withRenderedScenes(const std::vector<Scene*>& scenes, const RenderOptions& options,
                        const std::function<void(vtkRenderWindow*)>& visit) {
  OffscreenWindow off(scenes, options);
  off.window()->Render();
  visit(off.window());
}

void writePngAtomically(const QImage& image, const QString& path) {
  // Encoded in memory first, so a write error is reported as one (not as an encoder failure).
  QByteArray png;
  {
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    if (!image.save(&buffer, "PNG")) throw IoError("cannot encode a PNG for '" + str(path) + "'");
  }
  writeBytesAtomically(png, path);
}

QStringList exportAnimation(const std::vector<Scene*>& scenes, const RenderOptions& options, int frame_count,
                            double fps, const std::function<void(int)>& prepare_frame, AnimationFormat format,
                            const QString& path) {
  if (frame_count < 1 || frame_count > 100000)
    throw InputError("frame count " + std::to_string(frame_count) + " is out of range (1 to 100000)");
  if (!(fps > 0.0 && fps <= 240.0)) throw InputError("frame rate must be in (0, 240] frames per second");
  QStringList written;
  requireWritableFolder(path);
  if (format == AnimationFormat::PngSequence) {
    // All frames or none: they are written into a temporary folder beside the target (same
    // file system) and only then renamed into place.
    OffscreenWindow off(scenes, options);
    const QFileInfo info(path);
    QTemporaryDir staging(info.absolutePath() + QStringLiteral("/.rotlab-frames-XXXXXX"));
    if (!staging.isValid()) throw IoError("cannot write into the folder of '" + str(path) + "'");
    const QString base = info.absolutePath() + QLatin1Char('/') + info.completeBaseName();
    QStringList staged;
    for (int i = 0; i < frame_count; ++i) {
      prepare_frame(i);
      const QString suffix = QStringLiteral("_%1.png").arg(i, 4, 10, QLatin1Char('0'));
      staged << staging.filePath(info.completeBaseName() + suffix);
      writePngAtomically(grab(off, options.transparent), staged.back());
      written << base + suffix;
    }
    for (qsizetype i = 0; i < staged.size(); ++i) renameOver(staged[i], written[i]);
    return written;
  }
  RenderOptions even = options;
  even.transparent = false;
  even.width_px -= even.width_px % 2;
  even.height_px -= even.height_px % 2;
  // The Theora writer reports no write errors: it writes into a private temporary folder,
  // then the whole video is written atomically to `path`.
  QTemporaryDir tmp_dir(QDir::tempPath() + QStringLiteral("/rotlab-video-XXXXXX"));
  if (!tmp_dir.isValid()) throw IoError("cannot create a temporary folder for '" + str(path) + "'");
  const QString tmp = tmp_dir.filePath(QStringLiteral("video.ogv"));
  {
    OffscreenWindow off(scenes, even);
    vtkNew<vtkWindowToImageFilter> filter;
    filter->SetInput(off.window());
    filter->SetInputBufferTypeToRGB();
    filter->ReadFrontBufferOff();
    filter->ShouldRerenderOff();
    vtkNew<vtkOggTheoraWriter> writer;
    writer->SetInputConnection(filter->GetOutputPort());
    writer->SetFileName(tmp.toLocal8Bit().constData());
    writer->SetRate(static_cast<int>(fps + 0.5));
    writer->SetQuality(2);  // highest
    writer->SetSubsampling(0);
    bool started = false;
    for (int i = 0; i < frame_count; ++i) {
      prepare_frame(i);
      off.window()->Render();
      filter->Modified();
      if (!started) {
        filter->Update();
        writer->Start();
        started = true;
      }
      writer->Write();
      if (writer->GetError() != 0) {
        writer->End();
        QFile::remove(tmp);
        throw IoError("the Ogg Theora writer failed for '" + str(path) + "'");
      }
    }
    writer->End();
  }
  QFile video(tmp);
  if (!video.open(QIODevice::ReadOnly) || video.size() == 0)
    throw IoError("the Ogg Theora writer wrote nothing for '" + str(path) + "'");
  writeBytesAtomically(video.readAll(), path);
  written << path;
  return written;
}

void copyCamera(const Scene& from, Scene& to) {
  to.renderer()->GetActiveCamera()->DeepCopy(from.renderer()->GetActiveCamera());
}

}  // namespace rotlab::ui
