#include "lesson/lesson_view.hpp"
#include "monospace.hpp"

#include "lesson/lesson_theme.hpp"

#include <rotlab/exercise/exercise.hpp>
#include <rotlab/support/html.hpp>

#include <QEvent>
#include <QLabel>
#include <QPainter>
#include <QTextBrowser>
#include <QTextDocument>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace rotlab::ui {

namespace theme = lesson_theme;

namespace {

QString esc(const std::string& text) { return QString::fromStdString(text).toHtmlEscaped(); }

// Numbers as people read them on a slide: three decimals, no "-0.000"; from 1e4 on four
// significant digits with an exponent (a fixed 1e90 is 91 digits wide and runs off the column).
// Below 1e-3 the three decimals stay: 0.000 reads as "zero up to rounding" for det / M^T M - I.
QString number(double value, int decimals = 3) {
  if (std::isnan(value)) return QStringLiteral("undefined");
  if (std::isinf(value)) return value > 0 ? QStringLiteral("\u221e") : QStringLiteral("\u2212\u221e");
  if (std::abs(value) < 0.5 * std::pow(10.0, -decimals)) value = 0.0;
  const QString text = std::abs(value) >= 1e4 ? QString::number(value, 'g', 4) : QString::number(value, 'f', decimals);
  return QString(text).replace(QLatin1Char('-'), QChar(0x2212));
}

}  // namespace

// --- ProgressDots ---------------------------------------------------------------------------

ProgressDots::ProgressDots(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void ProgressDots::setProgress(int step_number, int step_count) {
  current_ = step_number;
  count_ = step_count;
  update();
}

void ProgressDots::setScale(double scale) {
  scale_ = scale;
  updateGeometry();
  update();
}

QSize ProgressDots::sizeHint() const { return {200, static_cast<int>(std::lround(26 * scale_))}; }

void ProgressDots::paintEvent(QPaintEvent*) {
  if (count_ <= 0) return;
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  const double h = height();
  const double w = width();
  constexpr int kMaxDots = 40;
  const double spacing = std::min(h * 1.2, w / count_);
  if (count_ > kMaxDots || spacing < 8.0) {
    // A bar: the done part in the accent colour.
    const double bar_h = std::max(4.0, h * 0.35);
    const QRectF all(0, (h - bar_h) / 2, w, bar_h);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(0x3a, 0x46, 0x56));
    p.drawRoundedRect(all, bar_h / 2, bar_h / 2);
    p.setBrush(theme::kTitle);
    p.drawRoundedRect(QRectF(all.left(), all.top(), w * current_ / count_, bar_h), bar_h / 2, bar_h / 2);
    return;
  }
  const double r = std::min(spacing * 0.32, h * 0.3);
  for (int i = 1; i <= count_; ++i) {
    const QPointF c(spacing * (i - 0.5), h / 2);
    if (i == current_) {
      p.setPen(Qt::NoPen);
      p.setBrush(theme::kTitle);
      p.drawEllipse(c, r * 1.45, r * 1.45);
    } else if (i < current_) {
      p.setPen(Qt::NoPen);
      p.setBrush(theme::kDim);
      p.drawEllipse(c, r, r);
    } else {
      p.setPen(QPen(theme::kDim, std::max(1.5, r * 0.35)));
      p.setBrush(Qt::NoBrush);
      p.drawEllipse(c, r * 0.85, r * 0.85);
    }
  }
}

// --- LessonView -----------------------------------------------------------------------------

LessonView::LessonView(Audience audience, QWidget* parent) : QWidget(parent), audience_(audience) {
  setObjectName(QStringLiteral("lessonView"));
  setAttribute(Qt::WA_StyledBackground, true);
  auto make_label = [this](const char* name) {
    auto* label = new QLabel(this);
    label->setObjectName(QString::fromLatin1(name));
    label->setWordWrap(true);
    label->setTextFormat(Qt::RichText);
    label->setTextInteractionFlags(Qt::NoTextInteraction);
    return label;
  };
  counter_ = make_label("lessonCounter");
  counter_->setTextFormat(Qt::PlainText);
  counter_->setWordWrap(false);
  lesson_title_ = make_label("lessonTitle");
  lesson_title_->setTextFormat(Qt::PlainText);
  lesson_title_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  dots_ = new ProgressDots(this);
  title_ = make_label("stepTitle");
  title_->setTextFormat(Qt::PlainText);
  body_ = new QTextBrowser(this);
  body_->setObjectName(QStringLiteral("stepBody"));
  body_->setFrameShape(QFrame::NoFrame);
  body_->setOpenExternalLinks(false);
  body_->setFocusPolicy(Qt::NoFocus);  // the keys belong to the lesson
  body_->setVerticalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  body_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  body_->viewport()->installEventFilter(this);  // fit the text once the layout gives it its size
  matrix_ = make_label("stepMatrix");
  exercise_ = make_label("stepExercise");
  try_ = make_label("stepTry");
  keys_hint_ = make_label("lessonKeys");
  keys_hint_->setTextFormat(Qt::PlainText);
  // No-break spaces inside each hint: a narrow column wraps between hints, never inside one.
  keys_hint_->setText(tr("PgDn\u00a0\u2192\u00a0Space:\u00a0next    PgUp\u00a0\u2190:\u00a0back    N:\u00a0notes    "
                         "B:\u00a0blank    Esc:\u00a0leave"));

  auto* header = new QHBoxLayout;
  header->addWidget(counter_);
  header->addStretch(1);
  header->addWidget(lesson_title_, 3);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(header);
  layout->addWidget(dots_);
  layout->addWidget(title_);
  layout->addWidget(body_, 1);
  layout->addWidget(matrix_);
  layout->addWidget(exercise_);
  layout->addWidget(try_);
  layout->addWidget(keys_hint_);
  matrix_->hide();
  exercise_->hide();
  try_->hide();
  keys_hint_->setVisible(audience_ == Audience::Slide);
  applyStyle();
}

LessonView::~LessonView() = default;

LessonView::BoxColors LessonView::slideColors() { return {theme::kTitle, theme::kDim, theme::kGood, theme::kBad}; }

QString LessonView::matrixHtml(const lesson::StudiedMatrix& m, const BoxColors& colors) {
  std::vector<std::vector<std::string>> rows(3);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rows[static_cast<std::size_t>(r)].push_back(number(at(m.matrix, r, c)).toStdString());
  QString verdict;
  switch (m.matrix_class) {
    case MatrixClass::Rotation:
      verdict = QStringLiteral("<span style='color:%1'>%2</span>")
                    .arg(theme::css(colors.good), tr("a rotation: orthogonal, det +1 (in SO(3))"));
      break;
    case MatrixClass::Reflection:
      verdict = QStringLiteral("<span style='color:%1'>%2</span>")
                    .arg(theme::css(colors.bad), tr("orthogonal but det \u22121: improper (a reflection or a rotoreflection), in O(3) but not SO(3)"));
      break;
    case MatrixClass::NotOrthogonal:
      verdict = QStringLiteral("<span style='color:%1'>%2</span>")
                    .arg(theme::css(colors.bad), tr("not orthogonal: not a rotation"));
      break;
  }
  // The matrix between tall brackets (a bordered table cell each side reads as [ ]), the
  // figures of eq. (1)-(2) under it, each on one line.
  support::MatrixTableStyle style;
  style.table_css = kMonospaceCss;
  style.cell_css = "padding:0px 10px; white-space:nowrap";
  style.cell_padding_px = 2;
  style.align_right = true;
  style.brackets = support::MatrixBrackets::Rules;
  style.label_html = "<b>M</b> =";
  return QString::fromStdString(support::matrixTableHtml(rows, style)) +
         QStringLiteral("<div style='white-space:nowrap'>det M = <b>%1</b><br>max |(M<sup>T</sup>M \u2212 I)<sub>ij</sub>| = "
                        "<b>%2</b></div><div>%3</div>")
             .arg(number(m.determinant), number(m.orthogonality_error), verdict);
}

QString LessonView::exerciseHtml(const exercise::Exercise& e, const BoxColors& colors) {
  const exercise::Statement st = exercise::statement(e);
  QString html = QStringLiteral("<b style='color:%1'>%2</b> %3").arg(theme::css(colors.accent), tr("Question:"),
                                                                    esc(st.text));
  if (!st.matrix.empty()) {
    support::MatrixTableStyle style;
    style.table_css = std::string(kMonospaceCss) + "; margin-left:20px";
    style.cell_css = "padding:0px 8px";
    style.cell_padding_px = 2;
    style.align_right = true;
    html += QString::fromStdString(support::matrixTableHtml(st.matrix, style));
  }
  html += QStringLiteral("<br><span style='color:%1'>%2: %3</span>")
              .arg(theme::css(colors.dim), tr("Answer"), esc(st.answer_format));
  return html;
}

void LessonView::showStep(const lesson::Lesson& lesson, int step_number) {
  const int count = static_cast<int>(lesson.steps.size());
  step_number = std::clamp(step_number, 1, count);
  const lesson::Step& step = lesson.steps[static_cast<std::size_t>(step_number - 1)];
  counter_->setText(tr("Step %1 / %2").arg(step_number).arg(count));
  lesson_title_->setText(QString::fromStdString(lesson.title));
  dots_->setProgress(step_number, count);
  title_->setText(QString::fromStdString(step.title));
  body_->setHtml(QString::fromStdString(step.text_html));

  matrix_->setVisible(step.matrix.has_value());
  if (step.matrix) matrix_->setText(matrixHtml(*step.matrix));

  // The presenter's window shows the exercise in the Exercise panel (with the answer field);
  // an export has no panel, so the question goes on the slide.
  exercise_->setVisible(step.exercise.has_value() && audience_ == Audience::Export);
  if (step.exercise) exercise_->setText(exerciseHtml(*step.exercise));

  try_->setVisible(!step.try_text.empty());
  try_->setText(QStringLiteral("<b style='color:%1'>%2</b>&nbsp;&nbsp;%3")
                    .arg(theme::css(theme::kTry), tr("Try:"),
                         step.try_html.empty() ? esc(step.try_text) : QString::fromStdString(step.try_html)));
  fitBody();
}

void LessonView::setScale(double scale) {
  scale_ = std::clamp(scale, 0.4, 4.0);
  dots_->setScale(scale_);
  applyStyle();
  fitBody();
}

void LessonView::setKeyHintsVisible(bool visible) {
  keys_hint_->setVisible(audience_ == Audience::Slide && visible);
  fitBody();
}

void LessonView::applyStyle(double fit) {
  auto px = [this](int size) { return QString::number(static_cast<int>(std::lround(size * scale_))); };
  // Title and boxes shrink with the text when a step is long (fitBody()).
  auto fpx = [this, fit](int size) { return QString::number(static_cast<int>(std::lround(size * scale_ * fit))); };
  const int margin = static_cast<int>(std::lround(28 * scale_));
  layout()->setContentsMargins(margin, margin * 2 / 3, margin, margin * 2 / 3);
  layout()->setSpacing(static_cast<int>(std::lround(14 * scale_)));
  setStyleSheet(QStringLiteral(
                    "#lessonView { background: %1; }"
                    "#lessonView QLabel { color: %2; background: transparent; }"
                    "#lessonCounter { font-size: %5px; font-weight: bold; color: %3; }"
                    "#lessonTitle { font-size: %5px; color: %3; }"
                    "#stepTitle { font-size: %6px; font-weight: bold; color: %4; }"
                    "#stepBody { background: %1; color: %2; border: none; padding: 0px; font-size: %11px; }"
                    "#stepMatrix, #stepExercise { font-size: %7px; background: #161d26; padding: %8px;"
                    "  border-radius: 6px; }"
                    "#stepTry { font-size: %7px; border: 3px solid %9; border-radius: 8px; padding: %8px; }"
                    "#lessonKeys { font-size: %10px; color: #8a949e; }")
                    .arg(theme::css(theme::kBackground), theme::css(theme::kText), theme::css(theme::kDim),
                         theme::css(theme::kTitle), px(theme::kCounterPx), fpx(theme::kTitlePx), fpx(theme::kBoxPx),
                         fpx(12))
                    .arg(theme::css(theme::kTry), px(18), fpx(theme::kBodyPx)));
  // The body's document: headings, code and tables in the theme (the lib's HTML carries
  // structure, the look is ours).
  body_->document()->setDefaultStyleSheet(
      QStringLiteral("h1, h2, h3 { color: %1; } code { color: #ffe8a3; } table { border-color: #5a6878; }"
                     "td, th { padding: 4px 10px; } a { color: %2; }")
          .arg(theme::css(theme::kTitle), theme::css(theme::kTry)));
}

void LessonView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  fitBody();
}

bool LessonView::eventFilter(QObject* watched, QEvent* event) {
  if (watched == body_->viewport() && event->type() == QEvent::Resize && !fitting_) fitBody();
  return QWidget::eventFilter(watched, event);
}

void LessonView::fitBody() {
  // The largest type (from 100 % down to kMinBodyPx / kBodyPx) at which everything fits the
  // view without scrolling or cutting: the body's text in its space, each box at its full
  // height. Long steps get smaller type instead of being cut off.
  if (fitting_) return;
  fitting_ = true;
  const double smallest = static_cast<double>(theme::kMinBodyPx) / theme::kBodyPx;
  double fit = 1.0;
  for (;; fit -= 0.05) {
    if (fit < smallest) fit = smallest;
    applyFit(fit);
    if (fit <= smallest || fits()) break;
  }
  fit_ = fit;
  fitting_ = false;
}

void LessonView::applyFit(double fit) {
  // The body's size is in the style sheet (a style sheet's font-size beats setFont(), and the
  // lesson window's own sheet sizes every QTextEdit); QTextEdit hands it to its document.
  applyStyle(fit);
  body_px_ = static_cast<int>(std::lround(theme::kBodyPx * scale_ * fit));
  layout()->activate();
  body_->document()->setTextWidth(body_->viewport()->width());
}

int LessonView::heightNeededAtSmallestType() {
  // The layout's own sum at the smallest type: margins, spacing, and each shown item at its
  // height for the view's width (the body: its document's height at the viewport's width).
  if (fitting_) return height();
  fitting_ = true;
  applyFit(static_cast<double>(theme::kMinBodyPx) / theme::kBodyPx);
  const QMargins m = layout()->contentsMargins();
  const int inner_w = width() - m.left() - m.right();
  int needed_px = m.top() + m.bottom();
  int shown = 0;
  for (int i = 0; i < layout()->count(); ++i) {
    QLayoutItem* item = layout()->itemAt(i);
    if (item->isEmpty()) continue;
    ++shown;
    if (item->widget() == body_) {
      needed_px += static_cast<int>(std::ceil(body_->document()->size().height())) + 2 * body_->frameWidth();
    } else if (item->hasHeightForWidth()) {
      needed_px += item->heightForWidth(inner_w);
    } else {
      needed_px += item->sizeHint().height();
    }
  }
  needed_px += std::max(0, shown - 1) * layout()->spacing();
  // Two lines of slack: wrapped rich-text boxes lay out a little taller than their hint says.
  needed_px += static_cast<int>(std::lround(2 * theme::kMinBodyPx * scale_));
  applyFit(fit_);
  fitting_ = false;
  return needed_px;
}

int LessonView::missingHeightPx() const {
  if (width() <= 0 || height() <= 0 || body_->viewport()->height() <= 0) return 0;
  int missing_px = std::max(0, static_cast<int>(std::ceil(body_->document()->size().height())) - body_->viewport()->height());
  for (const QLabel* label : {title_, matrix_, exercise_, try_})
    if (!label->isHidden()) missing_px += std::max(0, label->heightForWidth(label->width()) - label->height());
  return missing_px;
}

bool LessonView::fits() const {
  if (width() <= 0 || height() <= 0 || body_->viewport()->height() <= 0) return true;  // not laid out yet
  if (body_->document()->size().height() > body_->viewport()->height()) return false;
  for (const QLabel* label : {title_, matrix_, exercise_, try_})
    if (!label->isHidden() && label->height() < label->heightForWidth(label->width())) return false;
  return true;
}

}  // namespace rotlab::ui
