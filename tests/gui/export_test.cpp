// File > Export without the dialog: PNGs of the requested size (and scale), a transparent
// background, the whole window, SVG/PDF/TikZ vector figures, a PNG frame sequence and an Ogg Theora
// video; every file complete and nothing left behind in the folder.
#include "gui_test_support.hpp"

#include "export_dialog.hpp"
#include "exporter.hpp"
#include "keyframe_panel.hpp"
#include <rotlab/ui/main_window.hpp>
#include <rotlab/ui/pane_widget.hpp>
#include <rotlab/ui/rotation_model.hpp>

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QLineEdit>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <memory>

namespace rotlab::ui {
namespace {

class ExportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    window_ = test::showWindow(&model_, QSize(1200, 800));
    ASSERT_TRUE(test::waitUntil([this] { return window_->panes().front()->view()->framesRendered() > 0; }));
    model_.applyPreset(Preset::Eighty_deg_about_111);
  }
  Exporter exporter() { return Exporter(&model_, window_->panes(), window_.get()); }
  QByteArray head(const QString& path, int n) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.read(n) : QByteArray();
  }
  QStringList filesInDir() { return QDir(dir_.path()).entryList(QDir::Files | QDir::Hidden, QDir::Name); }

  QTemporaryDir dir_;
  RotationModel model_;
  std::unique_ptr<MainWindow> window_;
};

TEST_F(ExportTest, PanePngHasTheRequestedSizeAtEachScale) {
  for (int scale : {1, 2}) {
    ExportRequest r;
    r.pane = Pane::Aircraft;
    r.render.width_px = 320;
    r.render.height_px = 200;
    r.render.scale = scale;
    r.path = dir_.filePath(QStringLiteral("aircraft_%1x.png").arg(scale));
    EXPECT_EQ(exporter().run(r), QStringList{r.path});
    const QImage image(r.path);
    ASSERT_FALSE(image.isNull()) << "not a readable PNG";
    EXPECT_EQ(image.size(), QSize(320 * scale, 200 * scale));
    EXPECT_EQ(head(r.path, 8), QByteArray("\x89PNG\r\n\x1a\n", 8));
    EXPECT_GT(test::distinctColours(image), 100u);
  }
  EXPECT_EQ(filesInDir(), (QStringList{"aircraft_1x.png", "aircraft_2x.png"}));
}

TEST_F(ExportTest, TransparentBackground) {
  ExportRequest r;
  r.pane = Pane::Axis;
  r.render = {300, 240, 1, true};
  r.path = dir_.filePath("axis.png");
  exporter().run(r);
  const QImage image = QImage(r.path).convertToFormat(QImage::Format_ARGB32);
  ASSERT_EQ(image.size(), QSize(300, 240));
  EXPECT_EQ(qAlpha(image.pixel(2, 2)), 0);  // a corner is background
  long long opaque = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) opaque += qAlpha(image.pixel(x, y)) == 255 ? 1 : 0;
  EXPECT_GT(opaque, 1000);  // the geometry is there
}

TEST_F(ExportTest, AllPanesGridAndWholeWindow) {
  ExportRequest grid;
  grid.render = {640, 480, 1, false};
  grid.path = dir_.filePath("all.png");
  exporter().run(grid);
  EXPECT_EQ(QImage(grid.path).size(), QSize(640, 480));

  ExportRequest win;
  win.whole_window = true;
  win.render.scale = 2;
  win.path = dir_.filePath("window.png");
  exporter().run(win);
  const QImage window_png(win.path);
  EXPECT_EQ(window_png.size(), window_->size() * 2);
  if (const QString keep = qEnvironmentVariable("ROTLAB_GUI_PNG_DIR"); !keep.isEmpty())
    window_png.save(QDir(keep).filePath("export_window_2x.png"));
  // The panes are re-rendered at 2x: the aircraft pane's region matches a 2x render of it.
  PaneWidget* aircraft = window_->pane(Pane::Aircraft);
  const QPoint at = aircraft->view()->mapTo(window_.get(), QPoint(0, 0)) * 2;
  const QImage region = window_png.copy(QRect(at, aircraft->view()->size() * 2));
  ExportRequest pane;
  pane.pane = Pane::Aircraft;
  pane.render = {aircraft->view()->width(), aircraft->view()->height(), 2, false};
  pane.path = dir_.filePath("aircraft2x.png");
  exporter().run(pane);
  EXPECT_LT(test::changedFraction(region, QImage(pane.path)), 0.01);

  // At 1x too the panes are in the picture (QWidget::render alone leaves them out).
  win.render.scale = 1;
  win.path = dir_.filePath("window1x.png");
  exporter().run(win);
  const QImage window_1x(win.path);
  ASSERT_EQ(window_1x.size(), window_->size());
  const QImage region_1x = window_1x.copy(QRect(aircraft->view()->mapTo(window_.get(), QPoint(0, 0)), aircraft->view()->size()));
  pane.render.scale = 1;
  pane.path = dir_.filePath("aircraft1x.png");
  exporter().run(pane);
  EXPECT_LT(test::changedFraction(region_1x, QImage(pane.path)), 0.01);
}

TEST_F(ExportTest, VectorFormats) {
  ExportRequest r;
  r.pane = Pane::Axis;
  r.render = {400, 300, 1, false};
  r.format = ExportFormat::Svg;
  r.path = dir_.filePath("axis.svg");
  exporter().run(r);
  const QByteArray svg = head(r.path, 4000);
  EXPECT_TRUE(svg.contains("<svg")) << svg.left(200).toStdString();
  const QByteArray whole = head(r.path, 10000000);
  EXPECT_TRUE(whole.contains("<text"));    // labels as text
  EXPECT_TRUE(whole.contains("<path"));    // the 3D geometry as shapes
  EXPECT_FALSE(whole.contains("<image"));  // not as a raster image
  r.format = ExportFormat::Pdf;
  r.path = dir_.filePath("axis.pdf");
  exporter().run(r);
  EXPECT_EQ(head(r.path, 5), QByteArray("%PDF-"));
  r.format = ExportFormat::Tikz;
  r.path = dir_.filePath("axis.tex");
  exporter().run(r);
  EXPECT_TRUE(head(r.path, 10000000).contains("\\begin{tikzpicture}"));
  EXPECT_EQ(filesInDir(), (QStringList{"axis.pdf", "axis.svg", "axis.tex"}));  // no temporary left over
  if (const QString keep = qEnvironmentVariable("ROTLAB_GUI_PNG_DIR"); !keep.isEmpty()) {
    QFile::copy(dir_.filePath("axis.svg"), QDir(keep).filePath("export_axis.svg"));
    QFile::copy(dir_.filePath("axis.pdf"), QDir(keep).filePath("export_axis.pdf"));
  }
}

TEST_F(ExportTest, AnimationAsFramesAndVideo) {
  ExportRequest r;
  r.pane = Pane::Sphere;
  r.render = {160, 120, 1, false};
  r.format = ExportFormat::PngSequence;
  r.frame_count = 4;
  r.path = dir_.filePath("frames.png");
  EXPECT_THROW(exporter().run(r), rotlab::InputError);  // no keyframes yet
  window_->keyframePanel()->loadDemo();
  const QStringList frames = exporter().run(r);
  ASSERT_EQ(frames.size(), 4);
  EXPECT_TRUE(frames.front().endsWith("frames_0000.png"));
  EXPECT_EQ(QImage(frames.back()).size(), QSize(160, 120));
  // The frames differ: the animation moves.
  EXPECT_GT(test::changedFraction(QImage(frames.front()), QImage(frames.back())), 0.002);

  r.format = ExportFormat::OggTheora;
  r.frame_count = 6;
  r.path = dir_.filePath("movie.ogv");
  exporter().run(r);
  EXPECT_EQ(head(r.path, 4), QByteArray("OggS"));
  EXPECT_GT(QFile(r.path).size(), 1000);
}

TEST_F(ExportTest, BadRequestsAreRefused) {
  ExportRequest r;
  r.pane = Pane::Aircraft;
  r.render = {8, 8, 1, false};
  r.path = dir_.filePath("tiny.png");
  EXPECT_THROW(exporter().run(r), rotlab::InputError);
  r.render = {100, 100, 3, false};
  EXPECT_THROW(exporter().run(r), rotlab::InputError);
  r.render = {100, 100, 1, false};
  r.path = dir_.filePath("no/such/dir/x.png");
  EXPECT_THROW(exporter().run(r), std::runtime_error);
  EXPECT_TRUE(filesInDir().isEmpty());
}

TEST_F(ExportTest, DialogDefaultsToThePaneSizeAndKeepsTheExtensionInStep) {
  std::vector<std::pair<Pane, QSize>> sizes{{Pane::Aircraft, QSize(500, 400)}, {Pane::Sphere, QSize(300, 200)}};
  ExportDialog dialog(QSize(1200, 800), sizes, /*has_animation=*/true, window_.get());
  ExportRequest r = dialog.request();
  ASSERT_TRUE(r.pane.has_value());
  EXPECT_EQ(*r.pane, Pane::Aircraft);
  EXPECT_EQ(r.render.width_px, 500);
  EXPECT_EQ(r.render.height_px, 400);
  EXPECT_EQ(r.format, ExportFormat::Png);
  EXPECT_TRUE(r.path.endsWith(".png"));
  auto* format = dialog.findChildren<QComboBox*>().at(1);
  format->setCurrentIndex(format->findData(static_cast<int>(ExportFormat::OggTheora)));
  r = dialog.request();
  EXPECT_EQ(r.format, ExportFormat::OggTheora);
  EXPECT_TRUE(r.path.endsWith(".ogv"));
  // A vector figure: TikZ writes .tex; the paper colours and transparency apply to it.
  format->setCurrentIndex(format->findData(static_cast<int>(ExportFormat::Tikz)));
  for (QCheckBox* box : dialog.findChildren<QCheckBox*>()) {
    EXPECT_TRUE(box->isEnabled()) << box->text().toStdString();
    box->setChecked(true);
  }
  r = dialog.request();
  EXPECT_EQ(r.format, ExportFormat::Tikz);
  EXPECT_TRUE(r.path.endsWith(".tex"));
  EXPECT_EQ(r.vector_style.theme, FigureTheme::Print);
  EXPECT_TRUE(r.vector_style.transparent);
  auto* target = dialog.findChildren<QComboBox*>().at(0);
  target->setCurrentIndex(1);  // the sphere pane
  EXPECT_EQ(dialog.request().render.width_px, 300);
  target->setCurrentIndex(target->count() - 1);  // the whole window: PNG only
  r = dialog.request();
  EXPECT_TRUE(r.whole_window);
  EXPECT_EQ(r.format, ExportFormat::Png);
  if (const QString keep = qEnvironmentVariable("ROTLAB_GUI_PNG_DIR"); !keep.isEmpty()) {
    target->setCurrentIndex(0);
    dialog.show();
    QCoreApplication::processEvents();
    dialog.grab().save(QDir(keep).filePath("export_dialog.png"));
  }
}

}  // namespace
}  // namespace rotlab::ui
