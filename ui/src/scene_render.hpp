#pragma once
// Rendering scenes without a window on screen: the `rotlab-gui --render` mode, File > Export
// and the image tests all go through here. An off-screen VTK render window (it still needs an
// X display: run under xvfb-run on a headless machine) renders one scene over the whole image,
// or several in the grid of paneGrid() (pane_grid.hpp: four as 2 x 2, in the order given).
//
// Every file is written to a temporary file beside the target and renamed over it, so a failed
// export never leaves a half-written file. Failures throw IoError naming the file.
// VTK appears only in the .cpp.

#include <rotlab/ui/scene.hpp>

#include <QImage>
#include <QString>

#include <functional>
#include <vector>

namespace rotlab::ui {

struct RenderOptions {
  int width_px = 800;    // size of the picture at scale 1
  int height_px = 600;
  int scale = 1;         // 1, 2 or 4: pixels per pixel (fonts scale with it through the DPI)
  bool transparent = false;  // background alpha 0 (PNG; vector figures take VectorStyle::transparent)
};

/// Checks sizes (16 ... 8192 px at scale 1, at most 16384 px after scaling) and the scale;
/// throws InputError naming the bad value.
void validateRenderOptions(const RenderOptions& options);

/// Renders the scenes (already update()d) into an image of width*scale x height*scale.
QImage renderScenes(const std::vector<Scene*>& scenes, const RenderOptions& options);

/// Runs `visit` while the scenes are in the off-screen window of renderScenes() (laid out the
/// same way), after one Render(): pipelines, cameras, lights and text layouts are up to date.
void withRenderedScenes(const std::vector<Scene*>& scenes, const RenderOptions& options,
                        const std::function<void(vtkRenderWindow*)>& visit);

/// Writes a QImage as PNG atomically.
void writePngAtomically(const QImage& image, const QString& path);

/// Writes bytes to a temporary file beside `path`, then renames it over `path` (IoError
/// naming the file when any step fails; nothing is left behind).
void writeBytesAtomically(const QByteArray& bytes, const QString& path);

enum class AnimationFormat { PngSequence, OggTheora };
/// Renders `frame_count` frames; before each, `prepare_frame(i)` updates the scenes.
/// PngSequence: `path` is the first file's name pattern base: "<dir>/<stem>.png" becomes
/// "<dir>/<stem>_0000.png", "<stem>_0001.png", ...  OggTheora: one .ogv file at `fps`
/// (sizes are rounded down to even numbers, as Theora needs).
/// Returns the files written.
QStringList exportAnimation(const std::vector<Scene*>& scenes, const RenderOptions& options, int frame_count,
                            double fps, const std::function<void(int)>& prepare_frame, AnimationFormat format,
                            const QString& path);

/// Copies the camera of one scene (its main renderer's active camera) to another, so an
/// export shows what the pane shows.
void copyCamera(const Scene& from, Scene& to);

}  // namespace rotlab::ui
