#include "render_mode.hpp"

#include "apply_options.hpp"
#include "image_compare.hpp"
#include <rotlab/ui/rotation_model.hpp>
#include "scene_render.hpp"
#include "vector/vector_writers.hpp"
#include <rotlab/ui/scene.hpp>

#include <QDir>
#include <QGuiApplication>
#include <QFileInfo>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rotlab::gui {

namespace {

using namespace rotlab::ui;

std::vector<Pane> panesFor(const std::string& word) {
  if (word == "all") return {std::begin(kAllPanes), std::end(kAllPanes)};
  return {parsePane(word)};
}

/// The --expect-color features the render lacks, one message each; prints every count.
std::vector<std::string> checkExpectedColors(const QImage& image, const std::vector<ColorExpectation>& expected) {
  std::vector<std::string> failures;
  for (const ColorExpectation& e : expected) {
    const long long found = countPixels(image, e);
    std::printf("expect-color %s: %lld pixels of that hue (at least %lld needed)\n", describe(e).c_str(), found,
                e.min_pixels);
    if (found < e.min_pixels)
      failures.push_back("the feature of colour " + describe(e) + " is missing: " + std::to_string(found) +
                         " pixels of its hue, at least " + std::to_string(e.min_pixels) + " needed");
  }
  return failures;
}

/// Compares with --reference; the failure's message, or nothing when the render matches.
std::optional<std::string> compareWithReference(const QImage& image, const QString& out, const GuiOptions& o) {
  const std::string& ref_path = *o.reference_path;
  const QString ref = QString::fromStdString(ref_path);
  if (!QFileInfo::exists(ref)) {
    // Never written from a test run: a reference is reviewed by a person before it counts.
    return "reference '" + ref_path + "' is missing (nothing was written there). This render is " + out.toStdString() +
           ": look at it, and if it is right make it the reference and commit it: cp '" + out.toStdString() + "' '" +
           ref_path + "' && git add '" + ref_path + "'";
  }
  const QImage reference(ref);
  if (reference.isNull()) throw IoError("reference '" + ref_path + "' is not a readable image");
  const ImageDifference diff = compareImages(image, reference);
  const double allowed = o.threshold >= 0.0 ? o.threshold : kDefaultMaxDifferentFraction;
  if (!diff.same_size)
    return "render " + std::to_string(image.width()) + "x" + std::to_string(image.height()) + " and reference " +
           std::to_string(reference.width()) + "x" + std::to_string(reference.height()) + " differ in size";
  std::printf("compared with %s: %.4f %% of the pixels differ (allowed %.4f %%), largest channel difference %d\n",
              ref_path.c_str(), 100.0 * diff.different_fraction, 100.0 * allowed, diff.max_channel_difference);
  if (diff.different_fraction <= allowed) return std::nullopt;
  const QString diff_path = out + QStringLiteral(".diff.png");
  try {
    writePngAtomically(differenceImage(image, reference), diff_path);
  } catch (const IoError&) {
    // The verdict matters more than the difference picture.
  }
  return "render differs from the reference (difference image: " + diff_path.toStdString() + ")";
}

}  // namespace

void runRender(const GuiOptions& o, int argc, char** argv) {
  RotationModel model;
  applyOptionsToModel(model, o);
  const QString out = QString::fromStdString(o.out_path);
  if (!QFileInfo(out).absoluteDir().exists())  // found before any rendering; the system's refusal, as for every file written
    throw IoError("--out: cannot write '" + o.out_path + "': the folder '" + QFileInfo(out).absolutePath().toStdString() + "' does not exist");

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
  if (o.out_format != OutFormat::Png) {
    QGuiApplication app(argc, argv);  // the texts' fonts
    VectorStyle style;
    style.theme = o.print_theme ? FigureTheme::Print : FigureTheme::Screen;
    style.transparent = o.transparent;
    style.font_size_px = o.font_size_px;
    const VectorFormat format = o.out_format == OutFormat::Svg   ? VectorFormat::Svg
                                : o.out_format == OutFormat::Pdf ? VectorFormat::Pdf
                                                                 : VectorFormat::Tikz;
    exportVector(raw, render, format, out, style, o.figure_width_cm);
    if (format == VectorFormat::Tikz && QFileInfo(out).size() > kTikzBytesForPdflatex)
      std::fprintf(stderr, "note: %s is %.1f MB of TikZ, more than pdflatex's default memory holds (about %.0f MB): "
                   "compile it with lualatex, or write a .pdf and \\includegraphics it\n",
                   out.toLocal8Bit().constData(), static_cast<double>(QFileInfo(out).size()) / 1e6,
                   static_cast<double>(kTikzBytesForPdflatex) / 1e6);
    return;
  }
  const QImage image = renderScenes(raw, render);
  writePngAtomically(image, out);

  std::vector<std::string> failures = checkExpectedColors(image, o.expected_colors);
  if (o.reference_path) {
    if (std::optional<std::string> failure = compareWithReference(image, out, o)) failures.push_back(*failure);
  }
  if (failures.empty()) return;
  std::string message = failures.front();
  if (failures.size() > 1) {
    message = "the render fails " + std::to_string(failures.size()) + " checks:";
    for (const std::string& failure : failures) message += "\n  - " + failure;
  }
  throw ReferenceMismatch(message);
}

}  // namespace rotlab::gui
