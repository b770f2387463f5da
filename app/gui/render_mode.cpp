#include "render_mode.hpp"

#include "apply_options.hpp"
#include "image_compare.hpp"
#include <rotlab/ui/rotation_model.hpp>
#include "scene_render.hpp"
#include <rotlab/ui/scene.hpp>

#include <QDir>
#include <QFileInfo>

#include <cstdio>
#include <cstdlib>
#include <memory>

namespace rotlab::gui {

namespace {

using namespace rotlab::ui;

std::vector<Pane> panesFor(const std::string& word) {
  if (word == "all") return {std::begin(kAllPanes), std::end(kAllPanes)};
  return {parsePane(word)};
}

}  // namespace

void runRender(const GuiOptions& o) {
  RotationModel model;
  applyOptionsToModel(model, o);
  const QString out = QString::fromStdString(o.out_path);
  if (!QFileInfo(out).absoluteDir().exists())
    throw InputError("--out: the folder of '" + o.out_path + "' does not exist");

  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0')
    throw IoError("--render needs an X display; on a headless machine run: xvfb-run -a rotlab-gui --render ...");

  const ViewState state = model.viewState();
  std::vector<std::unique_ptr<Scene>> scenes;
  std::vector<Scene*> raw;
  for (Pane kind : panesFor(o.pane)) {
    scenes.push_back(makeScene(kind));
    scenes.back()->update(state);
    raw.push_back(scenes.back().get());
  }
  RenderOptions render;
  render.width_px = o.width_px;
  render.height_px = o.height_px;
  render.scale = o.scale;
  render.transparent = o.transparent;
  const QImage image = renderScenes(raw, render);
  writePngAtomically(image, out);

  if (!o.reference_path) return;
  const QString ref_path = QString::fromStdString(*o.reference_path);
  if (!QFileInfo::exists(ref_path)) {
    // As F3D does: a missing reference is written from this render (review and commit it).
    QDir().mkpath(QFileInfo(ref_path).absolutePath());
    writePngAtomically(image, ref_path);
    throw ReferenceMismatch("reference '" + *o.reference_path +
                            "' was missing; it has been written from this render: look at it, and commit it if it "
                            "is right");
  }
  const QImage reference(ref_path);
  if (reference.isNull()) throw IoError("reference '" + *o.reference_path + "' is not a readable image");
  const ImageDifference diff = compareImages(image, reference);
  const double allowed = o.threshold >= 0.0 ? o.threshold : kDefaultMaxDifferentFraction;
  if (!diff.same_size)
    throw ReferenceMismatch("render " + std::to_string(image.width()) + "x" + std::to_string(image.height()) +
                            " and reference " + std::to_string(reference.width()) + "x" +
                            std::to_string(reference.height()) + " differ in size");
  std::printf("compared with %s: %.4f %% of the pixels differ (allowed %.4f %%), largest channel difference %d\n",
              o.reference_path->c_str(), 100.0 * diff.different_fraction, 100.0 * allowed,
              diff.max_channel_difference);
  if (diff.different_fraction > allowed) {
    const QString diff_path = out + QStringLiteral(".diff.png");
    try {
      writePngAtomically(differenceImage(image, reference), diff_path);
    } catch (const IoError&) {
      // The verdict below matters more than the difference picture.
    }
    throw ReferenceMismatch("render differs from the reference (difference image: " + diff_path.toStdString() + ")");
  }
}

}  // namespace rotlab::gui
