#include "render_mode.hpp"

#include "image_compare.hpp"
#include "keyframe_file.hpp"
#include "rotation_model.hpp"
#include "scene_render.hpp"
#include "scenes/scene.hpp"

#include <QFileInfo>
#include <QDir>

#include <cstdio>
#include <cstdlib>
#include <memory>

namespace rotlab::gui {

namespace {

using namespace rotlab::ui;

int fail(int code, const std::string& message) {
  std::fprintf(stderr, "rotlab-gui: error: %s\n", message.c_str());
  return code;
}

std::vector<PaneKind> panesFor(const std::string& word) {
  if (word == "aircraft") return {PaneKind::Aircraft};
  if (word == "gimbal") return {PaneKind::Gimbal};
  if (word == "axis") return {PaneKind::Axis};
  if (word == "sphere") return {PaneKind::Sphere};
  return {PaneKind::Aircraft, PaneKind::Gimbal, PaneKind::Axis, PaneKind::Sphere};
}

// Sets up the model as the options say; returns an error message for bad input.
std::optional<std::string> configure(RotationModel& model, const GuiOptions& o) {
  try {
    if (o.keyframes_path) {
      const KeyframeSet set = loadKeyframeFile(QString::fromStdString(*o.keyframes_path));
      if (set.sequence) model.setSequence(*set.sequence);
      if (set.method) model.setMethod(*set.method);
      model.setKeyframes(set.keys);
      model.setCompareAll(true);
    }
    if (o.method) {
      model.setMethodKeyword(*o.method);
    }
    if (o.rotation_text) {
      if (auto error = model.setFromText(*o.rotation_text)) return "--rotation: " + *error;
    }
    if (o.sequence) model.setSequence(EulerSequence::parse(*o.sequence));
    if (o.playhead_u) {
      if (model.keyframes().empty()) return std::string("--u needs --keyframes");
      if (*o.playhead_u < 0.0 || *o.playhead_u > model.lastU())
        return "--u " + std::to_string(*o.playhead_u) + " is outside [0, " + std::to_string(model.lastU()) + "]";
      model.setPlayheadU(*o.playhead_u);
    }
  } catch (const InputError& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

}  // namespace

int runRender(const GuiOptions& o) {
  RotationModel model;
  if (auto error = configure(model, o)) return fail(2, *error);
  const QString out = QString::fromStdString(o.out_path);
  if (!QFileInfo(out).absoluteDir().exists()) return fail(2, "--out: the folder of '" + o.out_path + "' does not exist");

  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0')
    return fail(1, "--render needs an X display; on a headless machine run: xvfb-run -a rotlab-gui --render ...");

  QImage image;
  try {
    const ViewState state = model.viewState();
    std::vector<std::unique_ptr<Scene>> scenes;
    std::vector<Scene*> raw;
    for (PaneKind kind : panesFor(o.pane)) {
      scenes.push_back(makeScene(kind));
      scenes.back()->update(state);
      raw.push_back(scenes.back().get());
    }
    RenderOptions render;
    render.width_px = o.width_px;
    render.height_px = o.height_px;
    render.scale = o.scale;
    render.transparent = o.transparent;
    image = renderScenes(raw, render);
    writePngAtomically(image, out);
  } catch (const std::invalid_argument& e) {
    return fail(2, e.what());
  } catch (const std::exception& e) {
    return fail(1, e.what());
  }

  if (!o.reference_path) return 0;
  const QString ref_path = QString::fromStdString(*o.reference_path);
  if (!QFileInfo::exists(ref_path)) {
    // As F3D does: a missing reference is written from this render (review and commit it).
    try {
      QDir().mkpath(QFileInfo(ref_path).absolutePath());
      writePngAtomically(image, ref_path);
    } catch (const std::exception& e) {
      return fail(1, e.what());
    }
    return fail(1, "reference '" + *o.reference_path + "' was missing; it has been written from this render: "
                       "look at it, and commit it if it is right");
  }
  const QImage reference(ref_path);
  if (reference.isNull()) return fail(1, "reference '" + *o.reference_path + "' is not a readable image");
  const ImageDifference diff = compareImages(image, reference);
  const double allowed = o.threshold >= 0.0 ? o.threshold : kDefaultMaxDifferentFraction;
  if (!diff.same_size)
    return fail(1, "render " + std::to_string(image.width()) + "x" + std::to_string(image.height()) +
                       " and reference " + std::to_string(reference.width()) + "x" +
                       std::to_string(reference.height()) + " differ in size");
  std::printf("compared with %s: %.4f %% of the pixels differ (allowed %.4f %%), largest channel difference %d\n",
              o.reference_path->c_str(), 100.0 * diff.different_fraction, 100.0 * allowed,
              diff.max_channel_difference);
  if (diff.different_fraction > allowed) {
    const QString diff_path = out + QStringLiteral(".diff.png");
    try {
      writePngAtomically(differenceImage(image, reference), diff_path);
    } catch (const std::exception&) {
    }
    return fail(1, "render differs from the reference (difference image: " + diff_path.toStdString() + ")");
  }
  return 0;
}

}  // namespace rotlab::gui
