#include "conventions_panel.hpp"

#include "editor_support.hpp"
#include "refresh_throttle.hpp"
#include "rotation_model.hpp"

#include <rotlab/text_form.hpp>
#include <rotlab/tools/conventions.hpp>
#include <rotlab/tools/identify.hpp>

#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QFontDatabase>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace rotlab::ui {

namespace {
constexpr double kToleranceDeg = 0.01;  // as `rotlab identify`
constexpr int kClosestShown = 3;
}  // namespace

ConventionsPanel::ConventionsPanel(RotationModel* model, QWidget* parent) : QWidget(parent), model_(model) {
  auto* layout = new QVBoxLayout(this);
  auto* pick = new QHBoxLayout();
  tool_ = new QComboBox(this);
  tool_->setObjectName(QStringLiteral("conventionsTool"));
  for (tools::Tool t : tools::allTools())
    tool_->addItem(QString::fromStdString(tools::convention(t).name), static_cast<int>(t));
  tool_->setToolTip(tr("The tool to write the current rotation for"));
  frame_ = new QComboBox(this);
  frame_->setObjectName(QStringLiteral("conventionsFrame"));
  frame_->addItem(tr("same axes"), static_cast<int>(tools::Frame::Same));
  frame_->addItem(tr("tool's own world"), static_cast<int>(tools::Frame::Native));
  frame_->setToolTip(tr("Same axes: the tool's x, y, z are rotlab's. Tool's own world: the aircraft's turn "
                        "(nose +x, fin +z) in the tool's axes, e.g. Unity's y up, z forward."));
  copy_ = new QPushButton(tr("Copy"), this);
  copy_->setObjectName(QStringLiteral("conventionsCopy"));
  copy_->setToolTip(tr("Copy the code to the clipboard"));
  pick->addWidget(tool_, 1);
  pick->addWidget(frame_, 1);
  pick->addWidget(copy_);
  layout->addLayout(pick);

  summary_ = new QLabel(this);
  summary_->setObjectName(QStringLiteral("conventionsSummary"));
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(summary_);

  auto* detective = new QFormLayout();
  angles_ = new QLineEdit(this);
  angles_->setObjectName(QStringLiteral("conventionsAngles"));
  angles_->setPlaceholderText(tr("e.g. 30, 45, 60"));
  angles_->setToolTip(tr("Three angles from a book or another program: which convention gives the current "
                         "rotation from them? (Enter)"));
  detective->addRow(tr("Which convention?"), angles_);
  layout->addLayout(detective);
  readings_ = new QLabel(this);
  readings_->setObjectName(QStringLiteral("conventionsReadings"));
  readings_->setWordWrap(true);
  readings_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(readings_);

  // The code last: it takes the height that is left.
  code_ = new QPlainTextEdit(this);
  code_->setObjectName(QStringLiteral("conventionsCode"));
  code_->setReadOnly(true);
  code_->setLineWrapMode(QPlainTextEdit::NoWrap);
  code_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  code_->setMinimumHeight(5 * code_->fontMetrics().lineSpacing());
  layout->addWidget(code_, 1);

  connect(tool_, &QComboBox::currentIndexChanged, this, &ConventionsPanel::refreshSnippet);
  connect(frame_, &QComboBox::currentIndexChanged, this, &ConventionsPanel::refreshSnippet);
  connect(copy_, &QPushButton::clicked, this, &ConventionsPanel::copySnippet);
  connect(angles_, &QLineEdit::returnPressed, this, &ConventionsPanel::identify);
  // Hidden behind a tab, it waits for showEvent instead of formatting every animation frame;
  // shown, it rewrites its numbers at most ~10 times a second while the rotation moves.
  connect(model_, &RotationModel::changed, throttledRefresh(model_, this, [this] {
            if (!isVisible()) return;
            refreshSnippet();
            if (!angles_->text().trimmed().isEmpty()) identify();
          }),
          &RefreshThrottle::request);
  refreshSnippet();
}

void ConventionsPanel::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  refreshSnippet();
}

void ConventionsPanel::refreshSnippet() {
  const auto tool = static_cast<tools::Tool>(tool_->currentData().toInt());
  const auto frame = static_cast<tools::Frame>(frame_->currentData().toInt());
  const tools::Convention& c = tools::convention(tool);
  summary_->setText(tr("Quaternion: %1. Euler angles: %2. World: %3%4.")
                        .arg(QString::fromStdString(c.quaternion_order), QString::fromStdString(c.euler_call),
                             QString::fromStdString(c.world), c.left_handed ? tr(", left-handed") : QString()));
  // The snippet prints the rotation as numbers: not while they are a posed exercise's answer.
  const QString code = model_->hidesSomeNumbers()
                           ? QStringLiteral("# %1: %2").arg(QString::fromStdString(c.name), hiddenNoteText())
                           : QString::fromStdString(tools::snippet(model_->rotation(), tool, frame));
  if (code != code_->toPlainText()) code_->setPlainText(code);
}

void ConventionsPanel::copySnippet() {
  QApplication::clipboard()->setText(code_->toPlainText());
  emit statusMessage(tr("Copied the %1 code").arg(tool_->currentText()));
}

void ConventionsPanel::identify() {
  try {
    const std::vector<double> a =
        parseNumberList(angles_->text().toStdString(), 3, "three angles A, B, C");
    const auto readings = tools::identify({a[0], a[1], a[2]}, model_->rotation(), kToleranceDeg);
    const auto matches = tools::matchingReadings(readings, kToleranceDeg);
    QString text;
    if (!matches.empty()) {
      text = tr("These angles give the current rotation read as:");
      for (const auto& r : matches) text += QStringLiteral("<br>&bull; ") + QString::fromStdString(r.description()).toHtmlEscaped();
    } else {
      text = tr("No reading gives the current rotation (within %1°). The closest:").arg(kToleranceDeg);
      for (int i = 0; i < kClosestShown; ++i)
        text += QStringLiteral("<br>&bull; %1: %2° off")
                    .arg(QString::fromStdString(readings[static_cast<std::size_t>(i)].description()).toHtmlEscaped())
                    .arg(readings[static_cast<std::size_t>(i)].error_deg, 0, 'f', 2);
    }
    readings_->setText(text);
    markInvalid(angles_, {});
  } catch (const InputError& e) {
    const QString message = QString::fromStdString(e.what());
    markInvalid(angles_, message);
    readings_->setText(QStringLiteral("<span style='color:#c00000'>%1</span>").arg(message.toHtmlEscaped()));
    emit statusMessage(message);
  }
}

}  // namespace rotlab::ui
