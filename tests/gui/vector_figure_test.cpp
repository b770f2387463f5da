// Vector figures of the panes (ui/src/vector): SVG, PDF and TikZ hold shapes and text, no
// raster image; rasterized by independent tools (rsvg-convert, pdftoppm, pdflatex + pdftoppm)
// they look like the PNG render of the same scene, checked feature by feature (the colours of
// scene.hpp: where each feature's pixels are and how many), and over the whole picture (block
// averages); their labels are text; `rotlab-gui --render` picks the format by --out's
// extension and refuses any other. Tests needing a tool skip without it.
#include "gui_test_support.hpp"
#include "process_run.hpp"

#include "image_compare.hpp"
#include "scene_render.hpp"
#include "vector/vector_picture.hpp"
#include "vector/vector_writers.hpp"
#include <rotlab/ui/rotation_model.hpp>
#include <rotlab/ui/scene.hpp>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace rotlab::ui {
namespace {

constexpr int kFigureWidth = 480;
constexpr int kFigureHeight = 360;
// A feature's centroid in the figure may lie this far (pixels of the 480 x 360 picture) from
// its centroid in the PNG: flat shading, painter's order and another antialiasing move edges
// by a pixel or two (a thin line's many edge pixels add up), never a feature across the pane.
constexpr double kMaxCentroidDistancePx = 12.0;
// ... and its pixel count within this ratio of the PNG's (either way).
constexpr double kMaxCountRatio = 1.6;
// Mean over 24 x 24 px blocks of the absolute channel difference of the block averages (0-255):
// the figures measure 0.9 to 1.8 against their PNG, 5.8 to 14 against another pane's (checked
// below, so the limit tells pictures apart).
constexpr double kMaxMeanBlockDifference = 3.0;

struct ToolRun {
  int exit_code;
  QString out;
};

ToolRun runTool(const QString& program, const QStringList& args, const QString& cwd = {}) {
  QProcess p;
  if (!cwd.isEmpty()) p.setWorkingDirectory(cwd);
  p.start(program, args);
  if (!p.waitForFinished(120000)) return {-1, QStringLiteral("timed out")};
  return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
          QString::fromLocal8Bit(p.readAllStandardOutput() + p.readAllStandardError())};
}

bool haveFigureTool(const char* name) { return !QStandardPaths::findExecutable(QString::fromLatin1(name)).isEmpty(); }

QByteArray readWhole(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

struct FeatureSpot {
  long long count = 0;
  double x = 0.0, y = 0.0;  // centroid
};

FeatureSpot featureSpot(const QImage& image, const Rgb& rgb, double hue_tolerance_deg = 10.0) {
  const QColor target = QColor::fromRgbF(static_cast<float>(rgb[0]), static_cast<float>(rgb[1]), static_cast<float>(rgb[2]));
  const QImage img = image.convertToFormat(QImage::Format_RGB32);
  FeatureSpot f;
  // countPixelsNearHue's rule (the hue, saturation and value limits), with the positions.
  const float th = target.hsvHueF() * 360.0f;
  for (int y = 0; y < img.height(); ++y) {
    const auto* line = reinterpret_cast<const QRgb*>(img.constScanLine(y));
    for (int x = 0; x < img.width(); ++x) {
      const QColor c(line[x]);
      if (c.hsvSaturationF() < kMinFeatureSaturation || c.valueF() < kMinFeatureValue) continue;
      float d = std::fabs(c.hsvHueF() * 360.0f - th);
      d = std::min(d, 360.0f - d);
      if (d > hue_tolerance_deg) continue;
      ++f.count;
      f.x += x;
      f.y += y;
    }
  }
  if (f.count > 0) {
    f.x /= static_cast<double>(f.count);
    f.y /= static_cast<double>(f.count);
  }
  return f;
}

double meanFigureBlockDifference(const QImage& a_in, const QImage& b_in, int block = 24) {
  const QImage a = a_in.convertToFormat(QImage::Format_RGB32), b = b_in.convertToFormat(QImage::Format_RGB32);
  double total = 0.0;
  int blocks = 0;
  for (int by = 0; by + block <= a.height(); by += block)
    for (int bx = 0; bx + block <= a.width(); bx += block) {
      double sa[3] = {0, 0, 0}, sb[3] = {0, 0, 0};
      for (int y = by; y < by + block; ++y) {
        const auto* la = reinterpret_cast<const QRgb*>(a.constScanLine(y));
        const auto* lb = reinterpret_cast<const QRgb*>(b.constScanLine(y));
        for (int x = bx; x < bx + block; ++x) {
          sa[0] += qRed(la[x]), sa[1] += qGreen(la[x]), sa[2] += qBlue(la[x]);
          sb[0] += qRed(lb[x]), sb[1] += qGreen(lb[x]), sb[2] += qBlue(lb[x]);
        }
      }
      for (int k = 0; k < 3; ++k) total += std::fabs(sa[k] - sb[k]) / (block * block) / 3.0;
      ++blocks;
    }
  return blocks > 0 ? total / blocks : 255.0;
}

// A scene set up as rotlab-gui --render does.
struct FigureCase {
  const char* name;
  Pane pane;
  const char* rotation;
  std::vector<Rgb> features;
  bool keys_across_w0 = false;
};

std::unique_ptr<Scene> figureSceneFor(const FigureCase& c, RotationModel& model) {
  model.setFromText(c.rotation);
  if (c.keys_across_w0) {
    // 0, 160 and 320 deg about z: the slerp path passes the half turn, where w changes sign.
    std::vector<Rotation> keys;
    for (const char* text : {"identity", "axis-angle 0,0,1 160", "axis-angle 0,0,1 320"}) {
      model.setFromText(text);
      keys.push_back(model.rotation());
    }
    model.setKeyframes(keys);
    // One method: the five coincide on this path, and coincident tubes show whichever wins
    // the depth test in the PNG.
    model.setCompareAll(false);
    model.setMethod(InterpolationMethod::Slerp);
  }
  auto scene = makeScene(c.pane);
  scene->update(model.viewState());
  return scene;
}

const FigureCase kFigureCases[] = {
    {"gimbal_lock", Pane::Gimbal, "euler ZXZ 70,0,-20", {kGimbalLockHighlightRgb}},
    {"gimbal", Pane::Gimbal, "euler ZXZ 70,60,-20", {{0.80, 0.32, 0.32}, {0.36, 0.50, 0.88}}},
    {"axis", Pane::Axis, "axis-angle 1,1,1 80", {kRotationAxisRgb}},
    {"aircraft", Pane::Aircraft, "euler ZYX 30,20,10", {{1.0, 0.25, 0.25}, {0.25, 0.9, 0.3}}},
    {"sphere_w0", Pane::Sphere, "identity", {methodColor(InterpolationMethod::Slerp)}, true},
};

class VectorFigure : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(dir_.isValid()); }
  QString path(const QString& name) const { return dir_.filePath(name); }
  void keep(const QString& file) const {
    if (const QString keep = qEnvironmentVariable("ROTLAB_GUI_PNG_DIR"); !keep.isEmpty())
      QFile::copy(file, QDir(keep).filePath(QStringLiteral("vector_") + QFileInfo(file).fileName()));
  }

  // Compares a rasterized figure with the PNG, feature by feature and block by block.
  void expectLikeThePng(const QImage& figure, const QImage& png, const FigureCase& c, const char* what) {
    ASSERT_EQ(figure.size(), png.size()) << what;
    for (const Rgb& rgb : c.features) {
      const FeatureSpot a = featureSpot(png, rgb), b = featureSpot(figure, rgb);
      const std::string id = std::string(c.name) + " " + what + " colour " + std::to_string(rgb[0]) + "," +
                             std::to_string(rgb[1]) + "," + std::to_string(rgb[2]);
      ASSERT_GT(a.count, 50) << id << ": the PNG must show the feature";
      const double ratio = static_cast<double>(std::max(a.count, b.count)) / static_cast<double>(std::max(1LL, std::min(a.count, b.count)));
      const double distance = std::hypot(a.x - b.x, a.y - b.y);
      std::printf("%s: png %lld px at (%.1f, %.1f), figure %lld px at (%.1f, %.1f): ratio %.2f, %.1f px apart\n",
                  id.c_str(), a.count, a.x, a.y, b.count, b.x, b.y, ratio, distance);
      EXPECT_LE(ratio, kMaxCountRatio) << id;
      EXPECT_LE(distance, kMaxCentroidDistancePx) << id;
    }
    if (c.keys_across_w0) {
      // The S^3 inset (bottom right, viewport (0.64, 0) - (1, 0.5)): the path, solid where
      // w >= 0 and dashed where w < 0, is there in both.
      const QRect inset(static_cast<int>(0.64 * png.width()), png.height() / 2, png.width() - static_cast<int>(0.64 * png.width()),
                        png.height() / 2);
      const FeatureSpot a = featureSpot(png.copy(inset), c.features.front()), b = featureSpot(figure.copy(inset), c.features.front());
      std::printf("%s %s inset: png %lld px at (%.1f, %.1f), figure %lld px at (%.1f, %.1f)\n", c.name, what, a.count, a.x,
                  a.y, b.count, b.x, b.y);
      EXPECT_GT(a.count, 30) << "the PNG's inset shows the S^3 path";
      EXPECT_LE(static_cast<double>(std::max(a.count, b.count)) / static_cast<double>(std::max(1LL, std::min(a.count, b.count))),
                kMaxCountRatio);
      EXPECT_LE(std::hypot(a.x - b.x, a.y - b.y), kMaxCentroidDistancePx);
    }
    const double blocks = meanFigureBlockDifference(figure, png);
    std::printf("%s %s: mean block difference %.2f\n", c.name, what, blocks);
    EXPECT_LE(blocks, kMaxMeanBlockDifference) << c.name << " " << what;
  }

  QTemporaryDir dir_;
};

TEST_F(VectorFigure, SvgAndPdfHoldNoImageAndLookLikeThePng) {
  const bool rsvg = haveFigureTool("rsvg-convert"), poppler = haveFigureTool("pdftoppm") && haveFigureTool("pdfimages");
  if (!rsvg && !poppler) GTEST_SKIP() << "neither rsvg-convert nor pdftoppm/pdfimages is installed";
  QImage previous_png;  // the comparison must tell panes apart: a figure is unlike another pane's PNG
  for (const FigureCase& c : kFigureCases) {
    RotationModel model;
    const auto scene = figureSceneFor(c, model);
    const RenderOptions options{kFigureWidth, kFigureHeight, 1, false};
    const QImage png = renderScenes({scene.get()}, options);
    const VectorPicture picture = captureVectorPicture({scene.get()}, options, {});
    const QString svg = path(QString::fromLatin1(c.name) + ".svg"), pdf = path(QString::fromLatin1(c.name) + ".pdf");
    writeVectorPicture(picture, VectorFormat::Svg, svg);
    writeVectorPicture(picture, VectorFormat::Pdf, pdf);
    writePngAtomically(png, path(QString::fromLatin1(c.name) + ".png"));
    keep(svg);
    keep(pdf);
    keep(path(QString::fromLatin1(c.name) + ".png"));
    const QByteArray svg_bytes = readWhole(svg);
    EXPECT_TRUE(svg_bytes.startsWith("<?xml") || svg_bytes.startsWith("<svg")) << c.name;
    EXPECT_FALSE(svg_bytes.contains("<image")) << c.name << ": the SVG embeds a raster image";
    std::printf("%s: SVG %lld bytes, PDF %lld bytes\n", c.name, static_cast<long long>(QFileInfo(svg).size()),
                static_cast<long long>(QFileInfo(pdf).size()));
    if (rsvg) {
      const QString raster = path(QString::fromLatin1(c.name) + "_svg.png");
      const ToolRun r = runTool(QStringLiteral("rsvg-convert"),
                        {"-w", QString::number(kFigureWidth), "-h", QString::number(kFigureHeight), "-o", raster, svg});
      ASSERT_EQ(r.exit_code, 0) << r.out.toStdString();
      keep(raster);
      expectLikeThePng(QImage(raster), png, c, "svg");
      if (!previous_png.isNull() && c.pane != Pane::Gimbal) {
        const double other = meanFigureBlockDifference(QImage(raster), previous_png);
        std::printf("%s svg against the previous pane's PNG: mean block difference %.2f\n", c.name, other);
        EXPECT_GT(other, kMaxMeanBlockDifference) << c.name;
      }
    }
    previous_png = png;
    if (poppler) {
      // pdfimages lists a header of two lines, then one line per image.
      const ToolRun images = runTool(QStringLiteral("pdfimages"), {"-list", pdf});
      ASSERT_EQ(images.exit_code, 0) << images.out.toStdString();
      EXPECT_EQ(images.out.trimmed().split(QLatin1Char('\n')).size(), 2) << c.name << ": images in the PDF:\n"
                                                                          << images.out.toStdString();
      // The page is the picture's pixels at 96 per inch: -r 96 gives the PNG's size.
      const QString stem = path(QString::fromLatin1(c.name) + "_pdf");
      const ToolRun r = runTool(QStringLiteral("pdftoppm"), {"-r", "96", "-png", "-singlefile", pdf, stem});
      ASSERT_EQ(r.exit_code, 0) << r.out.toStdString();
      keep(stem + ".png");
      expectLikeThePng(QImage(stem + ".png"), png, c, "pdf");
    }
  }
}

TEST_F(VectorFigure, LabelsAreText) {
  const FigureCase& c = kFigureCases[0];
  RotationModel model;
  const auto scene = figureSceneFor(c, model);
  const QString svg = path("labels.svg"), pdf = path("labels.pdf");
  exportVector({scene.get()}, {kFigureWidth, kFigureHeight, 1, false}, VectorFormat::Svg, svg);
  exportVector({scene.get()}, {kFigureWidth, kFigureHeight, 1, false}, VectorFormat::Pdf, pdf);
  const QByteArray svg_bytes = readWhole(svg);
  EXPECT_TRUE(svg_bytes.contains("<text"));
  // Every line the pane writes: the caption, the ring labels, the gimbal-lock notice.
  const std::vector<std::string> texts = sceneTexts(*scene);
  ASSERT_GE(texts.size(), 4u);
  QStringList lines;
  for (const std::string& t : texts)
    for (const QString& line : QString::fromStdString(t).split(QLatin1Char('\n')))
      if (!line.trimmed().isEmpty()) lines << line.toHtmlEscaped();
  for (const QString& line : lines) EXPECT_TRUE(svg_bytes.contains(line.toUtf8())) << "SVG lacks: " << line.toStdString();
  EXPECT_TRUE(lines.join(' ').contains("GIMBAL LOCK"));
  if (!haveFigureTool("pdftotext")) GTEST_SKIP() << "pdftotext is not installed";
  const ToolRun r = runTool(QStringLiteral("pdftotext"), {pdf, "-"});
  ASSERT_EQ(r.exit_code, 0) << r.out.toStdString();
  const QString pdf_text = r.out.simplified();
  for (const char* word : {"Euler gimbals", "GIMBAL LOCK", "1st z: 70.0", "3rd z: -20.0", "degree of freedom is lost"})
    EXPECT_TRUE(pdf_text.contains(QString::fromLatin1(word))) << "PDF text lacks '" << word << "':\n" << pdf_text.toStdString();
}

TEST_F(VectorFigure, TikzCompilesAndLooksLikeThePng) {
  if (!haveFigureTool("pdflatex") || !haveFigureTool("pdftoppm")) GTEST_SKIP() << "pdflatex or pdftoppm is not installed";
  for (const FigureCase& c : {kFigureCases[0], kFigureCases[4]}) {
    RotationModel model;
    const auto scene = figureSceneFor(c, model);
    const RenderOptions options{kFigureWidth, kFigureHeight, 1, false};
    const QImage png = renderScenes({scene.get()}, options);
    exportVector({scene.get()}, options, VectorFormat::Tikz, path("figure.tex"));
    const QByteArray tex = readWhole(path("figure.tex"));
    EXPECT_TRUE(tex.contains("\\begin{tikzpicture}")) << c.name;
    EXPECT_FALSE(tex.contains("\\usepackage")) << "the picture is \\input, the document loads tikz";
    std::printf("%s: TikZ %lld bytes\n", c.name, static_cast<long long>(tex.size()));
    // The minimal document, its page the figure's size (5 in x 3.75 in at 96 px per inch).
    const QByteArray doc =
        "\\documentclass{article}\n\\usepackage{tikz}\n"
        "\\paperwidth=5in \\paperheight=3.75in \\hoffset=-1in \\voffset=-1in \\oddsidemargin=0pt\n"
        "\\topmargin=0pt \\headheight=0pt \\headsep=0pt \\topskip=0pt \\textheight=20in \\textwidth=5in\n"
        "\\parindent=0pt \\pagestyle{empty}\n"
        "\\begin{document}\\input{figure.tex}\\end{document}\n";
    QFile f(path("doc.tex"));
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(doc);
    f.close();
    const ToolRun latex = runTool(QStringLiteral("pdflatex"), {"-interaction=nonstopmode", "-halt-on-error", "doc.tex"}, dir_.path());
    ASSERT_EQ(latex.exit_code, 0) << c.name << ":\n" << latex.out.right(3000).toStdString();
    keep(path("doc.pdf"));
    const ToolRun r = runTool(QStringLiteral("pdftoppm"), {"-r", "96", "-png", "-singlefile", path("doc.pdf"), path("tikz")});
    ASSERT_EQ(r.exit_code, 0) << r.out.toStdString();
    keep(path("tikz.png"));
    expectLikeThePng(QImage(path("tikz.png")), png, c, "tikz");
  }
}

using rotlab::test::ProcessRun;
using rotlab::test::runGui;

TEST_F(VectorFigure, CommandLinePicksTheFormatByExtension) {
  const QStringList base{"--render", "--pane", "gimbal", "--rotation", "euler ZXZ 70,60,-20", "--size", "320x240"};
  for (const char* name : {"g.svg", "g.SVG", "g.pdf", "g.tex", "g.png"}) {
    const QString out = path(QString::fromLatin1(name));
    const ProcessRun r = runGui(base + QStringList{"--out", out});
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err.toStdString();
    const QByteArray head = readWhole(out).left(64);
    const QString suffix = QFileInfo(out).suffix().toLower();
    bool right = false;
    if (suffix == "svg") right = head.startsWith("<?xml") || head.startsWith("<svg");
    if (suffix == "pdf") right = head.startsWith("%PDF-");
    if (suffix == "tex") right = head.startsWith("%") && readWhole(out).contains("\\begin{tikzpicture}");
    if (suffix == "png") right = head.startsWith("\x89PNG");
    EXPECT_TRUE(right) << name << " starts with " << head.left(16).toStdString();
  }
  // The physical width: 8 cm wide, the height keeping the 4:3 aspect (pdfinfo: points).
  const ProcessRun w = runGui(base + QStringList{"--out", path("w.pdf"), "--width", "8cm", "--theme", "print"});
  ASSERT_EQ(w.exit_code, 0) << w.err.toStdString();
  if (haveFigureTool("pdfinfo")) {
    const ToolRun info = runTool(QStringLiteral("pdfinfo"), {path("w.pdf")});
    // 8 cm = 226.77 pt, 6 cm = 170.08 pt (QPdfWriter's media box is in whole points).
    const QRegularExpressionMatch m = QRegularExpression(QStringLiteral("Page size:\\s+([0-9.]+) x ([0-9.]+) pts")).match(info.out);
    ASSERT_TRUE(m.hasMatch()) << info.out.toStdString();
    EXPECT_NEAR(m.captured(1).toDouble(), 226.77, 1.0);
    EXPECT_NEAR(m.captured(2).toDouble(), 170.08, 1.0);
  }
  // --transparent: no background (the gradient is the only one); --font-size: every text at that size.
  const ProcessRun t = runGui(base + QStringList{"--out", path("t.svg"), "--transparent", "--font-size", "21"});
  ASSERT_EQ(t.exit_code, 0) << t.err.toStdString();
  const QByteArray t_svg = readWhole(path("t.svg"));
  EXPECT_FALSE(t_svg.contains("<linearGradient"));
  EXPECT_TRUE(readWhole(path("g.svg")).contains("<linearGradient"));
  EXPECT_TRUE(t_svg.contains("font-size=\"21\""));
  // --width in px: the picture's pixels, the height keeping the aspect of --size (320 x 240).
  const ProcessRun px = runGui(base + QStringList{"--out", path("px.svg"), "--width", "400px"});
  ASSERT_EQ(px.exit_code, 0) << px.err.toStdString();
  EXPECT_TRUE(readWhole(path("px.svg")).contains("viewBox=\"0 0 400 300\"")) << readWhole(path("px.svg")).left(600).toStdString();
  const QStringList before = QDir(dir_.path()).entryList(QDir::Files | QDir::Hidden);
  const struct {
    QStringList args;
    const char* must_mention;
  } refused[] = {
      {{"--out", path("g.xyz")}, ".xyz"},
      {{"--out", path("noext")}, ".svg"},
      {{"--out", path("x.svg"), "--expect-color", "255,128,0:10"}, "--expect-color"},
      {{"--out", path("x.pdf"), "--reference", path("ref.png")}, "--reference"},
      {{"--out", path("x.svg"), "--width", "8 furlongs"}, "--width"},
      {{"--out", path("x.png"), "--width", "8cm"}, "px"},
      {{"--out", path("x.svg"), "--theme", "dark"}, "dark"},
      {{"--out", path("x.svg"), "--font-size", "0"}, "--font-size"},
  };
  for (const auto& c : refused) {
    const ProcessRun r = runGui(base + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args.join(' ').toStdString() << "\n" << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QString::fromLatin1(c.must_mention))) << c.args.join(' ').toStdString() << "\n"
                                                                     << r.err.toStdString();
  }
  EXPECT_EQ(QDir(dir_.path()).entryList(QDir::Files | QDir::Hidden), before) << "a refused run wrote a file";
  // A failed write (the target is a folder) leaves nothing behind, not even a temporary.
  ASSERT_TRUE(QDir(dir_.path()).mkdir("taken.svg"));
  const ProcessRun failed = runGui(base + QStringList{"--out", path("taken.svg")});
  EXPECT_EQ(failed.exit_code, 1) << failed.err.toStdString();
  EXPECT_TRUE(failed.err.contains("taken.svg")) << failed.err.toStdString();
  EXPECT_EQ(QDir(dir_.path()).entryList(QDir::Files | QDir::Hidden), before);
}

}  // namespace
}  // namespace rotlab::ui

// A TikZ picture larger than pdflatex's default memory holds says so in its first lines.
TEST(VectorFigureTikzSize, ALargePictureSaysItNeedsLualatex) {
  rotlab::ui::VectorPicture picture;
  picture.width = 800;
  picture.height = 600;
  const auto withTriangles = [&](int count) {
    picture.primitives.clear();
    for (int i = 0; i < count; ++i) {
      rotlab::ui::VectorPrimitive p;
      p.points = {QPointF(i % 800, i % 600), QPointF(i % 800 + 3.3, i % 600 + 1.7), QPointF(i % 800 + 1.1, i % 600 + 4.9)};
      p.color = QColor(i % 256, 100, 200);
      picture.primitives.push_back(p);
    }
    return rotlab::ui::tikzPicture(picture);
  };
  const QByteArray small = withTriangles(1000), large = withTriangles(60000);
  ASSERT_LT(small.size(), rotlab::ui::kTikzBytesForPdflatex);
  ASSERT_GT(large.size(), rotlab::ui::kTikzBytesForPdflatex);
  EXPECT_FALSE(small.contains("lualatex"));
  EXPECT_TRUE(large.left(400).contains("compile with lualatex")) << large.left(400).toStdString();
}
