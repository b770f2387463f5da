#include "lesson/lesson_handout.hpp"
#include "monospace.hpp"

#include "lesson/lesson_controller.hpp"
#include "lesson/lesson_export.hpp"
#include "lesson/lesson_theme.hpp"
#include "lesson/lesson_view.hpp"
#include "pane_grid.hpp"
#include "scene_render.hpp"
#include "session/atomic_file.hpp"
#include "vector/vector_picture.hpp"
#include <rotlab/ui/rotation_model.hpp>

#include <rotlab/error.hpp>
#include <rotlab/exercise/io.hpp>
#include <rotlab/exercise/solution.hpp>

#include <QAbstractTextDocumentLayout>
#include <QBuffer>
#include <QFontMetricsF>
#include <QGuiApplication>
#include <QPageLayout>
#include <QPainter>
#include <QPdfWriter>
#include <QTextDocument>

#include <algorithm>
#include <cmath>
#include <memory>

namespace rotlab::ui {

namespace {

// The pages are drawn in points (the writer's resolution is 72 dpi): A4 is 595 x 842.
constexpr int kPointsPerInch = 72;
constexpr double kMarginPt = 50.0;       // each side (about 18 mm)
constexpr double kFooterPt = 24.0;       // from the steps' bottom to the footer's text
constexpr double kSlotGapPt = 26.0;      // between two steps on a page (a rule in the middle)
constexpr double kGapPt = 8.0;           // between a step's text, figure and try line
constexpr double kBodyPt = 10.5;         // the step's text
constexpr double kSmallestFit = 0.8;     // a long step's text shrinks to 80 % before its figure does
constexpr double kMinFigurePt = 150.0;   // the least height a step's figure gets while text shrinks,
constexpr double kMinFigureShare = 0.3;  // ... or this share of its slot (half a page: about 100 pt)
constexpr double kCellGapPt = 6.0;       // between the panes of a figure
constexpr double kTallestPaneAspect = 1.2;  // a pane's width / height at least (the lesson's are about 1.1)
constexpr double kWidestPaneAspect = 2.0;   // ... and at most (a short figure is narrowed)
constexpr double kFigureDpi = 100.0;     // the panes' own pixels per inch (their text sizes scale with it)
constexpr QSizeF kMinPanePx{320.0, 240.0};  // the least pixels a pane is captured at (its labels fit)

// Paper colours: dark ink, one accent for titles, one for the try line.
const QColor kInk{0x1a, 0x1a, 0x1a};
const QColor kAccent{0x1f, 0x4e, 0x8c};
const QColor kDimInk{0x5f, 0x63, 0x68};
const QColor kTryInk{0x0b, 0x6e, 0x99};
const QColor kRule{0xb8, 0xbd, 0xc4};
const QColor kNotesPaper{0xff, 0xf6, 0xd5};
const QColor kBoxPaper{0xf3, 0xf5, 0xf8};

QString css(const QColor& color) { return lesson_theme::css(color); }
QString esc(const std::string& text) { return QString::fromStdString(text).toHtmlEscaped(); }
QString pt(double value) { return QString::number(value, 'f', 1); }

LessonView::BoxColors paperColors() { return {kAccent, kDimInk, QColor(0x1b, 0x7a, 0x2e), QColor(0xb0, 0x35, 0x12)}; }

QString styleSheet(double fit) {
  return QStringLiteral(
             "h1 { font-size: %1pt; color: %4; } h2 { font-size: %2pt; color: %4; } h3 { font-size: %3pt; color: %4; }"
             "code, pre { %6; } table { border-color: %5; } td, th { padding: 2px 6px; }")
      .arg(pt(20 * fit), pt(15 * fit), pt(12 * fit), css(kAccent), css(kRule), QLatin1String(kMonospaceCss));
}

/// A document laid out in the writer's points at `width`: fonts in points come out at their size on paper.
std::unique_ptr<QTextDocument> makeDocument(const QString& html, double width, double fit, QPaintDevice* device) {
  auto doc = std::make_unique<QTextDocument>();
  doc->documentLayout()->setPaintDevice(device);
  QFont font = QGuiApplication::font();
  font.setPointSizeF(kBodyPt * fit);
  doc->setDefaultFont(font);
  doc->setDocumentMargin(0);
  doc->setDefaultStyleSheet(styleSheet(fit));
  doc->setHtml(QStringLiteral("<div style='color:%1'>%2</div>").arg(css(kInk), html));
  doc->setTextWidth(width);
  return doc;
}

/// One cell of a table with a frame: a box on paper.
QString boxHtml(const QString& inner, const QColor& frame, const QColor& paper, double frame_pt = 1.0) {
  return QStringLiteral("<table width='100%' cellspacing='0' cellpadding='6' border='%1' "
                        "style='border-style:solid; border-color:%2; margin-top:6px' bgcolor='%3'><tr><td>%4</td></tr></table>")
      .arg(pt(frame_pt), css(frame), css(paper), inner);
}

struct FigureLayout {
  PaneGrid grid;
  QSizeF cell;  // one column's cell (a cell spanning columns is wider by the gaps between)
  QSizeF size;  // the whole figure
};

/// The arrangement of `count` panes that gives each the most room in `room`, its cells between
/// kTallestPaneAspect and kWidestPaneAspect: paneGrid()'s, or the panes in one row, or (two or
/// three) stacked in one column.
FigureLayout figureLayout(int count, const QSizeF& room) {
  std::vector<PaneGrid> candidates{paneGrid(count)};
  if (count == 2 || count == 3) {
    PaneGrid row{1, count, {}}, column{count, 1, {}};
    for (int i = 0; i < count; ++i) {
      row.cells.push_back({0, i, 1});
      column.cells.push_back({i, 0, 1});
    }
    candidates.push_back(row);
    candidates.push_back(column);
  }
  FigureLayout best;
  double best_area = -1.0;
  for (const PaneGrid& grid : candidates) {
    if (grid.columns == 0) continue;
    double cell_w = (room.width() - (grid.columns - 1) * kCellGapPt) / grid.columns;
    double cell_h = std::min(cell_w / kTallestPaneAspect, (room.height() - (grid.rows - 1) * kCellGapPt) / grid.rows);
    if (cell_w <= 0.0 || cell_h <= 0.0) continue;
    cell_w = std::min(cell_w, cell_h * kWidestPaneAspect);
    if (cell_w * cell_h > best_area + 1e-6) {
      best_area = cell_w * cell_h;
      best = {grid, QSizeF(cell_w, cell_h),
              QSizeF(grid.columns * cell_w + (grid.columns - 1) * kCellGapPt, grid.rows * cell_h + (grid.rows - 1) * kCellGapPt)};
    }
  }
  return best;
}

// A step's text above its figure (title, body, matrix, question) and below it (try, notes).
QString stepTopHtml(const lesson::Lesson& lesson, const lesson::Step& step) {
  QString html = QStringLiteral("<p style='margin:0px'><span style='color:%1; font-size:8.5pt'>%2</span></p>"
                                "<h2 style='margin-top:2px; margin-bottom:6px'>%3</h2>")
                     .arg(css(kDimInk), LessonView::tr("Step %1 of %2").arg(step.number).arg(lesson.steps.size()),
                          esc(step.title));
  html += QString::fromStdString(step.text_html);
  if (step.matrix) html += boxHtml(LessonView::matrixHtml(*step.matrix, paperColors()), kRule, kBoxPaper);
  if (step.exercise) html += boxHtml(LessonView::exerciseHtml(*step.exercise, paperColors()), kRule, kBoxPaper);
  return html;
}

QString stepBottomHtml(const lesson::Step& step, bool notes) {
  QString html;
  if (!step.try_text.empty())
    html += boxHtml(QStringLiteral("<b style='color:%1'>%2</b>&nbsp;&nbsp;%3")
                        .arg(css(kTryInk), LessonView::tr("Try:"),
                             step.try_html.empty() ? esc(step.try_text) : QString::fromStdString(step.try_html)),
                    kTryInk, Qt::white, 1.5);
  if (notes && !step.notes.empty())
    html += boxHtml(QStringLiteral("<b>%1</b>&nbsp;&nbsp;<i>%2</i>").arg(LessonView::tr("Speaker notes:"), esc(step.notes)),
                    QColor(0xd9, 0xb9, 0x4a), kNotesPaper);
  return html;
}

struct Pages {
  QPdfWriter& writer;
  QPainter& painter;
  QRectF content;  // inside the margins, above the footer
  int count = 0;   // all pages
  QString title;

  void footer(int page) {
    const QRectF band(content.left(), content.bottom() + kFooterPt - 6.0, content.width(), 14.0);
    painter.save();
    QFont font = QGuiApplication::font();
    font.setPointSizeF(8.5);
    painter.setFont(font);
    painter.setPen(QPen(kRule, 0.5));
    painter.drawLine(QPointF(band.left(), band.top() - 6.0), QPointF(band.right(), band.top() - 6.0));
    painter.setPen(kDimInk);
    painter.drawText(band, Qt::AlignCenter, QStringLiteral("%1 / %2").arg(page).arg(count));
    const QString left = QFontMetricsF(font).elidedText(title, Qt::ElideRight, band.width() * 0.4);
    painter.drawText(band, Qt::AlignLeft | Qt::AlignVCenter, left);
    painter.restore();
  }
  void next() {
    if (!writer.newPage()) throw IoError("the PDF writer could not start a new page");
  }
};

/// A step's text laid out for a slot, and the figure's height between them.
struct StepLayout {
  std::unique_ptr<QTextDocument> top, bottom;
  double figure_h = 0.0;
  bool fits = true;  // the text fits and leaves the figure its least height (kMinFigurePt, kMinFigureShare)
};

/// The step in a slot of `slot` size: the text shrinks (to kSmallestFit) before the figure gets
/// less than kMinFigurePt; the figure keeps to its width's preferred height at most.
StepLayout layoutStep(const lesson::Lesson& lesson, const lesson::Step& step, int pane_count, const QSizeF& slot,
                      bool notes, QPaintDevice* device) {
  const double w = slot.width();
  const QString top_html = stepTopHtml(lesson, step), bottom_html = stepBottomHtml(step, notes);
  const double least_h = std::min({kMinFigurePt, kMinFigureShare * slot.height(),
                                   figureLayout(pane_count, QSizeF(w, slot.height())).size.height()});
  StepLayout layout;
  for (double fit = 1.0;; fit -= 0.05) {
    fit = std::max(fit, kSmallestFit);
    layout.top = makeDocument(top_html, w, fit, device);
    layout.bottom = bottom_html.isEmpty() ? nullptr : makeDocument(bottom_html, w, fit, device);
    const double text_h = layout.top->size().height() + (layout.bottom ? layout.bottom->size().height() + kGapPt : 0.0);
    const double room_h = slot.height() - text_h - kGapPt;
    layout.figure_h = room_h > 0.0 ? figureLayout(pane_count, QSizeF(w, room_h)).size.height() : 0.0;
    layout.fits = layout.figure_h >= least_h && room_h >= 0.0;
    if (layout.fits || fit <= kSmallestFit) break;
  }
  return layout;
}

void drawStep(QPainter& p, const StepLayout& layout, const std::vector<Scene*>& scenes, const QRectF& slot) {
  double y = slot.top();
  p.save();
  p.translate(slot.left(), y);
  layout.top->drawContents(&p);
  p.restore();
  y += layout.top->size().height() + kGapPt;
  if (layout.figure_h > 1.0 && !scenes.empty()) {
    drawStepFigure(p, scenes, QRectF(slot.left(), y, slot.width(), layout.figure_h));
    y += layout.figure_h + kGapPt;
  }
  if (layout.bottom) {
    p.save();
    p.translate(slot.left(), y);
    layout.bottom->drawContents(&p);
    p.restore();
  }
}

/// Where a step goes: its page (0-based among the steps' pages) and its slot there.
struct StepPlace {
  int page = 0;
  int slot = 0;        // 0: the top (or the whole page), 1: the bottom half
  bool whole = true;   // the whole page
};

QString titlePageHtml(const lesson::Lesson& lesson, const HandoutOptions& options, const QString& title,
                      const std::vector<int>& step_pages, int exercises) {
  const int steps = static_cast<int>(lesson.steps.size());
  QString html = QStringLiteral("<h1 align='center' style='font-size:24pt; margin-bottom:8px'>%1</h1>").arg(title.toHtmlEscaped());
  QStringList facts{steps == 1 ? LessonView::tr("1 step") : LessonView::tr("%1 steps").arg(steps)};
  if (options.keys) {
    facts << (exercises == 0   ? LessonView::tr("no exercises")
              : exercises == 1 ? LessonView::tr("the answer to its exercise at the end")
                               : LessonView::tr("the answers to its %1 exercises at the end").arg(exercises));
  }
  if (options.notes) facts << LessonView::tr("with the speaker notes");
  html += QStringLiteral("<p align='center' style='color:%1; font-size:12pt'>%2</p>").arg(css(kDimInk), facts.join(QStringLiteral(" \u00b7 ")));
  html += QStringLiteral("<p style='margin-top:28px'></p><table width='100%' cellspacing='0' cellpadding='3'>");
  for (int i = 0; i < steps; ++i) {
    html += QStringLiteral("<tr><td align='right' style='color:%1'>%2</td><td width='100%'>%3</td>"
                           "<td align='right' style='color:%1'>%4</td></tr>")
                .arg(css(kDimInk))
                .arg(i + 1)
                .arg(esc(lesson.steps[static_cast<std::size_t>(i)].title))
                .arg(step_pages[static_cast<std::size_t>(i)]);
  }
  return html + QStringLiteral("</table>");
}

// The answers flow over pages in pieces that are never split: a heading with its question and
// key (kept with the first line of its worked solution), then the solution line by line.
struct AnswerPiece {
  std::unique_ptr<QTextDocument> doc;
  double gap_before = 0.0;
  bool keep_with_next = false;
};

std::vector<AnswerPiece> answerPieces(const lesson::Lesson& lesson, const std::vector<int>& step_pages, double width,
                                      QPaintDevice* device) {
  std::vector<AnswerPiece> pieces;
  const auto add = [&](const QString& html, double gap_before, bool keep_with_next) {
    pieces.push_back({makeDocument(html, width, 1.0, device), gap_before, keep_with_next});
  };
  bool any = false;
  QString html = QStringLiteral("<h1 style='margin-top:0px'>%1</h1>").arg(LessonView::tr("Answers"));
  for (const lesson::Step& step : lesson.steps) {
    if (!step.exercise) continue;
    any = true;
    const exercise::Key key = exercise::solve(*step.exercise);
    html += QStringLiteral("<h3 style='margin-top:0px'>%1</h3><p style='color:%2; margin-top:0px'>%3</p>")
                .arg(LessonView::tr("Step %1: %2").arg(step.number).arg(esc(step.title)), css(kDimInk),
                     LessonView::tr("page %1").arg(step_pages[static_cast<std::size_t>(step.number - 1)]));
    html += boxHtml(LessonView::exerciseHtml(*step.exercise, paperColors()), kRule, kBoxPaper);
    html += QStringLiteral("<p style='margin-bottom:0px'><b>%1</b> <code>%2</code></p>")
                .arg(LessonView::tr("Key:"), esc(exercise::keyLine(key)));
    add(html, pieces.empty() ? 0.0 : 16.0, true);
    html.clear();
    const QStringList lines =
        QString::fromStdString(exercise::formatSolution(exercise::solveStepByStep(*step.exercise))).split(QLatin1Char('\n'));
    for (qsizetype i = 0; i < lines.size(); ++i) {
      if (i + 1 == lines.size() && lines[i].isEmpty()) break;  // the text's final newline
      add(QStringLiteral("<p style='margin:0px; %1; font-size:8.5pt; white-space:pre-wrap'>%2</p>")
              .arg(QLatin1String(kMonospaceCss), lines[i].isEmpty() ? QStringLiteral("&nbsp;") : lines[i].toHtmlEscaped()),
          i == 0 ? 4.0 : 0.0, false);
    }
  }
  if (!any) add(html + QStringLiteral("<p>%1</p>").arg(LessonView::tr("This lesson poses no exercise.")), 0.0, false);
  return pieces;
}

/// Each piece's page (0-based among the answer pages) and its top on that page.
std::vector<std::pair<int, double>> flowPieces(const std::vector<AnswerPiece>& pieces, double page_h) {
  std::vector<std::pair<int, double>> placed;
  int page = 0;
  double y = 0.0;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const double h = pieces[i].doc->size().height();
    double needed = pieces[i].gap_before + h;
    if (pieces[i].keep_with_next && i + 1 < pieces.size())
      needed += pieces[i + 1].gap_before + pieces[i + 1].doc->size().height();
    if (y > 0.0 && y + needed > page_h) {
      ++page;
      y = 0.0;
    } else if (y > 0.0) {
      y += pieces[i].gap_before;
    }
    placed.emplace_back(page, y);
    y += h;
  }
  return placed;
}

}  // namespace

void drawStepFigure(QPainter& painter, const std::vector<Scene*>& scenes, const QRectF& target) {
  const FigureLayout layout = figureLayout(static_cast<int>(scenes.size()), target.size());
  if (layout.grid.columns == 0) return;
  const QPointF origin(target.left() + (target.width() - layout.size.width()) / 2,
                       target.top() + (target.height() - layout.size.height()) / 2);
  const double step_x = layout.cell.width() + kCellGapPt, step_y = layout.cell.height() + kCellGapPt;
  VectorStyle style;
  style.theme = FigureTheme::Print;
  for (std::size_t i = 0; i < layout.grid.cells.size(); ++i) {
    const PaneGridCell& c = layout.grid.cells[i];
    const QRectF cell(origin.x() + c.column * step_x, origin.y() + c.row * step_y,
                      c.column_span * step_x - kCellGapPt, layout.cell.height());
    // Each pane captured at its cell's aspect (its camera fits it) and at kFigureDpi, but never
    // smaller than kMinPanePx: a small cell gets smaller text rather than cut labels.
    const double px_per_pt = std::max({kFigureDpi / kPointsPerInch, kMinPanePx.width() / cell.width(),
                                       kMinPanePx.height() / cell.height()});
    const RenderOptions options{static_cast<int>(std::lround(cell.width() * px_per_pt)),
                                static_cast<int>(std::lround(cell.height() * px_per_pt)), 1, false};
    const VectorPicture picture = captureVectorPicture({scenes[i]}, options, style);
    painter.save();
    painter.setClipRect(cell);
    paintVectorPicture(painter, picture, cell);
    painter.restore();
    painter.save();
    painter.setPen(QPen(kRule, 0.6));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(cell);
    painter.restore();
  }
}

QString handoutTitle(const lesson::Lesson& lesson, const HandoutOptions& options) {
  if (!options.title.empty()) return QString::fromStdString(options.title);
  if (!lesson.title.empty()) return QString::fromStdString(lesson.title);
  if (!lesson.source.empty()) return QString::fromStdString(lesson.source.stem().string());
  return LessonView::tr("Lesson");
}

QByteArray lessonHandoutPdf(const lesson::Lesson& lesson, const HandoutOptions& options,
                            const std::function<void(int)>& step_done, HandoutSummary* summary) {
  if (options.steps_per_page != 1 && options.steps_per_page != 2)
    throw InputError("--per-page must be 1 or 2, got " + std::to_string(options.steps_per_page));
  const int steps = static_cast<int>(lesson.steps.size());
  const QString title = handoutTitle(lesson, options);

  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  QPdfWriter writer(&buffer);
  writer.setResolution(kPointsPerInch);
  writer.setPageLayout(QPageLayout(QPageSize(options.page_size), QPageLayout::Portrait, QMarginsF(0, 0, 0, 0)));
  writer.setTitle(title);
  writer.setCreator(QStringLiteral("rotlab"));
  QPainter painter;
  if (!painter.begin(&writer)) throw IoError("the PDF writer could not start");
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setRenderHint(QPainter::SmoothPixmapTransform);

  const QRectF page(0, 0, writer.width(), writer.height());
  Pages pages{writer, painter, page.adjusted(kMarginPt, kMarginPt, -kMarginPt, -kMarginPt - kFooterPt), 0, title};

  // Where everything goes: the title page, the steps' pages, then the answers. Two steps a
  // page share it when each fits half of it; a step that does not gets a page of its own.
  const QSizeF half(pages.content.width(), (pages.content.height() - kSlotGapPt) / 2);
  std::vector<StepPlace> places;
  for (const lesson::Step& step : lesson.steps) {
    const bool halves = options.steps_per_page == 2 &&
                        layoutStep(lesson, step, lessonStepPaneCount(step), half, options.notes, &writer).fits;
    if (!halves) {
      places.push_back({places.empty() ? 0 : places.back().page + 1, 0, true});
    } else if (!places.empty() && !places.back().whole && places.back().slot == 0) {
      places.push_back({places.back().page, 1, false});
    } else {
      places.push_back({places.empty() ? 0 : places.back().page + 1, 0, false});
    }
  }
  const int step_pages = places.empty() ? 0 : places.back().page + 1;
  std::vector<int> page_of_step;
  for (const StepPlace& place : places) page_of_step.push_back(2 + place.page);
  int exercises = 0;
  for (const lesson::Step& step : lesson.steps) exercises += step.exercise ? 1 : 0;
  std::vector<AnswerPiece> answers;
  std::vector<std::pair<int, double>> answer_places;
  int answer_pages = 0;
  if (options.keys) {
    answers = answerPieces(lesson, page_of_step, pages.content.width(), &writer);
    answer_places = flowPieces(answers, pages.content.height());
    answer_pages = answer_places.empty() ? 0 : answer_places.back().first + 1;
  }
  pages.count = 1 + step_pages + answer_pages;

  // The title page: the contents shrink to fit (a long lesson).
  {
    const QString html = titlePageHtml(lesson, options, title, page_of_step, exercises);
    std::unique_ptr<QTextDocument> doc;
    for (double fit = 1.0;; fit -= 0.05) {
      doc = makeDocument(html, pages.content.width(), fit, &writer);
      if (doc->size().height() <= pages.content.height() * 0.85 || fit <= 0.55) break;
    }
    painter.save();
    painter.translate(pages.content.left(), pages.content.top() + pages.content.height() * 0.12);
    doc->drawContents(&painter, QRectF(0, 0, pages.content.width(), pages.content.height() * 0.88));
    painter.restore();
  }

  RotationModel model;
  for (int n = 1; n <= steps; ++n) {
    const StepPlace& place = places[static_cast<std::size_t>(n - 1)];
    if (place.slot == 0) {
      pages.next();
      pages.footer(2 + place.page);
    } else {
      const double rule_y = pages.content.top() + half.height() + kSlotGapPt / 2;
      painter.save();
      painter.setPen(QPen(kRule, 0.8, Qt::DashLine));
      painter.drawLine(QPointF(pages.content.left(), rule_y), QPointF(pages.content.right(), rule_y));
      painter.restore();
    }
    const lesson::Step& step = lesson.steps[static_cast<std::size_t>(n - 1)];
    LessonController::applyStepState(model, lesson, n);
    const ViewState state = model.viewState();
    const std::vector<std::unique_ptr<Scene>> owned = lessonStepScenes(step);
    std::vector<Scene*> scenes;
    for (const auto& scene : owned) {
      scene->update(state);
      scenes.push_back(scene.get());
    }
    const QRectF slot = place.whole ? pages.content
                                    : QRectF(pages.content.left(), pages.content.top() + place.slot * (half.height() + kSlotGapPt),
                                             half.width(), half.height());
    const StepLayout layout = layoutStep(lesson, step, static_cast<int>(scenes.size()), slot.size(), options.notes, &writer);
    drawStep(painter, layout, scenes, slot);
    if (step_done) step_done(n);
  }

  for (std::size_t i = 0; i < answers.size(); ++i) {
    const auto [page, top] = answer_places[i];
    if (i == 0 || page != answer_places[i - 1].first) {
      pages.next();
      pages.footer(2 + step_pages + page);
    }
    painter.save();
    painter.translate(pages.content.left(), pages.content.top() + top);
    answers[i].doc->drawContents(&painter);
    painter.restore();
  }
  if (!painter.end()) throw IoError("the PDF writer could not finish");
  buffer.close();
  if (summary != nullptr) *summary = {pages.count, step_pages, answer_pages, exercises};
  return bytes;
}

HandoutSummary writeLessonHandout(const lesson::Lesson& lesson, const QString& path, const HandoutOptions& options,
                                  const std::function<void(int)>& step_done) {
  HandoutSummary summary;
  const QByteArray pdf = lessonHandoutPdf(lesson, options, step_done, &summary);
  writeFileAtomically(path, pdf);
  return summary;
}

}  // namespace rotlab::ui
