#include "export_dialog.hpp"

#include <rotlab/ui/pane_widget.hpp>

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>

namespace rotlab::ui {

namespace {

constexpr int kTargetWindow = -1;
constexpr int kTargetAllPanes = -2;

QString extensionOf(ExportFormat format) {
  switch (format) {
    case ExportFormat::Png: return QStringLiteral("png");
    case ExportFormat::Svg: return QStringLiteral("svg");
    case ExportFormat::Pdf: return QStringLiteral("pdf");
    case ExportFormat::Tikz: return QStringLiteral("tex");
    case ExportFormat::PngSequence: return QStringLiteral("png");
    case ExportFormat::OggTheora: return QStringLiteral("ogv");
  }
  return {};
}

}  // namespace

ExportDialog::ExportDialog(QSize window_size, std::vector<std::pair<Pane, QSize>> pane_sizes, bool has_animation,
                           QWidget* parent)
    : QDialog(parent), window_size_(window_size), pane_sizes_(std::move(pane_sizes)), has_animation_(has_animation) {
  setWindowTitle(tr("Export"));
  auto* form = new QFormLayout(this);

  target_ = new QComboBox(this);
  for (const auto& [kind, size] : pane_sizes_) target_->addItem(tr("Pane: %1").arg(QString::fromStdString(keyword(kind))), static_cast<int>(kind));
  target_->addItem(tr("All four panes (grid)"), kTargetAllPanes);
  target_->addItem(tr("Whole window (PNG)"), kTargetWindow);
  form->addRow(tr("What"), target_);

  format_ = new QComboBox(this);
  format_->addItem(tr("PNG image"), static_cast<int>(ExportFormat::Png));
  format_->addItem(tr("SVG vector figure"), static_cast<int>(ExportFormat::Svg));
  format_->addItem(tr("PDF vector figure"), static_cast<int>(ExportFormat::Pdf));
  format_->addItem(tr("TikZ vector figure (.tex, for LaTeX)"), static_cast<int>(ExportFormat::Tikz));
  format_->addItem(tr("Animation: PNG frame sequence"), static_cast<int>(ExportFormat::PngSequence));
  format_->addItem(tr("Animation: Ogg Theora video"), static_cast<int>(ExportFormat::OggTheora));
  form->addRow(tr("Format"), format_);

  auto* size_row = new QHBoxLayout();
  width_ = new QSpinBox(this);
  width_->setRange(16, 8192);
  height_ = new QSpinBox(this);
  height_->setRange(16, 8192);
  width_->setSuffix(tr(" px"));
  height_->setSuffix(tr(" px"));
  size_row->addWidget(width_);
  size_row->addWidget(height_);
  form->addRow(tr("Size (at 1x)"), size_row);

  scale_ = new QComboBox(this);
  scale_->addItem(tr("1x"), 1);
  scale_->addItem(tr("2x (slides)"), 2);
  scale_->addItem(tr("4x (print)"), 4);
  form->addRow(tr("Scale"), scale_);

  transparent_ = new QCheckBox(tr("Transparent background (panes)"), this);
  form->addRow(transparent_);
  print_theme_ = new QCheckBox(tr("Colours for paper: white background, dark lines and text (vector figures)"), this);
  form->addRow(print_theme_);

  frames_ = new QSpinBox(this);
  frames_->setRange(2, 10000);
  frames_->setValue(90);
  fps_ = new QDoubleSpinBox(this);
  fps_->setRange(1.0, 120.0);
  fps_->setValue(30.0);
  fps_->setSuffix(tr(" fps"));
  auto* anim_row = new QHBoxLayout();
  anim_row->addWidget(frames_);
  anim_row->addWidget(fps_);
  form->addRow(tr("Frames, rate"), anim_row);

  auto* path_row = new QHBoxLayout();
  path_ = new QLineEdit(QDir::home().filePath(QStringLiteral("rotlab.png")), this);
  auto* browse = new QPushButton(tr("Browse\u2026"), this);
  path_row->addWidget(path_, 1);
  path_row->addWidget(browse);
  form->addRow(tr("File"), path_row);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));
  form->addRow(buttons);

  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(browse, &QPushButton::clicked, this, &ExportDialog::browse);
  connect(target_, &QComboBox::currentIndexChanged, this, [this] {
    fitSizeToTarget();
    updateEnabled();
  });
  connect(format_, &QComboBox::currentIndexChanged, this, &ExportDialog::updateEnabled);
  fitSizeToTarget();
  updateEnabled();
}

void ExportDialog::fitSizeToTarget() {
  const int target = target_->currentData().toInt();
  QSize size = window_size_;
  if (target == kTargetAllPanes) {
    size = QSize(0, 0);
    for (const auto& entry : pane_sizes_) size = size.expandedTo(entry.second);
    size *= 2;
  } else if (target >= 0) {
    for (const auto& [kind, pane_size] : pane_sizes_)
      if (static_cast<int>(kind) == target) size = pane_size;
  }
  width_->setValue(std::max(16, size.width()));
  height_->setValue(std::max(16, size.height()));
}

void ExportDialog::updateEnabled() {
  const bool window = target_->currentData().toInt() == kTargetWindow;
  const auto format = static_cast<ExportFormat>(format_->currentData().toInt());
  const bool animation = format == ExportFormat::PngSequence || format == ExportFormat::OggTheora;
  if (window && format != ExportFormat::Png) format_->setCurrentIndex(0);
  format_->setEnabled(!window);
  width_->setEnabled(!window);
  height_->setEnabled(!window);
  const bool vector = format == ExportFormat::Svg || format == ExportFormat::Pdf || format == ExportFormat::Tikz;
  transparent_->setEnabled(!window && (format == ExportFormat::Png || format == ExportFormat::PngSequence || vector));
  print_theme_->setEnabled(!window && vector);
  scale_->setEnabled(!window && !vector);  // vectors have no pixels to multiply
  frames_->setEnabled(animation);
  fps_->setEnabled(format == ExportFormat::OggTheora);
  // Keep the file's extension in step with the format.
  QFileInfo info(path_->text());
  const QString wanted = extensionOf(format);
  if (info.suffix().compare(wanted, Qt::CaseInsensitive) != 0)
    path_->setText(info.dir().filePath(info.completeBaseName() + QLatin1Char('.') + wanted));
  if (animation && !has_animation_) path_->setToolTip(tr("Add at least two keyframes to export an animation"));
}

void ExportDialog::browse() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Export to"), path_->text());
  if (!path.isEmpty()) path_->setText(path);
}

ExportRequest ExportDialog::request() const {
  ExportRequest r;
  const int target = target_->currentData().toInt();
  r.whole_window = target == kTargetWindow;
  if (target >= 0) r.pane = static_cast<Pane>(target);
  r.format = static_cast<ExportFormat>(format_->currentData().toInt());
  r.render.width_px = width_->value();
  r.render.height_px = height_->value();
  r.render.scale = scale_->currentData().toInt();
  r.render.transparent = transparent_->isChecked() && transparent_->isEnabled();
  r.vector_style.transparent = r.render.transparent;
  r.vector_style.theme = print_theme_->isChecked() && print_theme_->isEnabled() ? FigureTheme::Print : FigureTheme::Screen;
  r.frame_count = frames_->value();
  r.fps = fps_->value();
  r.path = path_->text();
  return r;
}

}  // namespace rotlab::ui
