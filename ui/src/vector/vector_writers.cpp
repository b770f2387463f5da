#include "vector/vector_writers.hpp"

#include <rotlab/error.hpp>

#include <QBuffer>
#include <QFileInfo>
#include <QMap>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QRegularExpression>
#include <QSvgGenerator>

#include <cmath>

namespace rotlab::ui {

namespace {

constexpr double kDefaultPixelsPerInch = 96.0;
constexpr double kCmPerInch = 2.54;

std::string str(const QString& s) { return s.toStdString(); }

// TeX's special characters escaped, and the few non-ASCII characters the panes write as math.
QString texEscaped(const QString& text) {
  QString out;
  for (const QChar c : text) {
    switch (c.unicode()) {
      case '\\': out += QStringLiteral("\\textbackslash{}"); break;
      case '{': out += QStringLiteral("\\{"); break;
      case '}': out += QStringLiteral("\\}"); break;
      case '$': out += QStringLiteral("\\$"); break;
      case '&': out += QStringLiteral("\\&"); break;
      case '#': out += QStringLiteral("\\#"); break;
      case '%': out += QStringLiteral("\\%"); break;
      case '_': out += QStringLiteral("\\_"); break;
      case '^': out += QStringLiteral("\\^{}"); break;
      case '~': out += QStringLiteral("\\~{}"); break;
      case '<': out += QStringLiteral("\\ensuremath{<}"); break;
      case '>': out += QStringLiteral("\\ensuremath{>}"); break;
      case '|': out += QStringLiteral("\\ensuremath{|}"); break;
      case 0x00B0: out += QStringLiteral("\\ensuremath{^\\circ}"); break;  // degree sign
      case 0x00B1: out += QStringLiteral("\\ensuremath{\\pm}"); break;
      case 0x00B2: out += QStringLiteral("\\ensuremath{^2}"); break;
      case 0x00B3: out += QStringLiteral("\\ensuremath{^3}"); break;
      case 0x00B7: out += QStringLiteral("\\ensuremath{\\cdot}"); break;
      case 0x00D7: out += QStringLiteral("\\ensuremath{\\times}"); break;
      case 0x2032: out += QStringLiteral("\\ensuremath{'}"); break;
      case 0x2212: out += QStringLiteral("\\ensuremath{-}"); break;
      case 0x2264: out += QStringLiteral("\\ensuremath{\\leq}"); break;
      case 0x2265: out += QStringLiteral("\\ensuremath{\\geq}"); break;
      case 0x2248: out += QStringLiteral("\\ensuremath{\\approx}"); break;
      case 0x03B8: out += QStringLiteral("\\ensuremath{\\theta}"); break;
      case 0x03C6: out += QStringLiteral("\\ensuremath{\\varphi}"); break;
      case 0x03C8: out += QStringLiteral("\\ensuremath{\\psi}"); break;
      case 0x2014: out += QStringLiteral("---"); break;
      case 0x2013: out += QStringLiteral("--"); break;
      default:
        if (c.unicode() < 0x80) out += c;
        else out += QLatin1Char('?');  // outside what pdflatex's default fonts carry
    }
  }
  return out;
}

// One decimal (a tenth of a point for the basic layer's coordinates).
QString num1(double v) {
  QString s = QString::number(v, 'f', 1);
  if (s.endsWith(QStringLiteral(".0"))) s.chop(2);
  if (s == QStringLiteral("-0")) s = QStringLiteral("0");
  return s;
}

// TeX keeps a whole picture in its main memory until the page is shipped out: the faces'
// colours in steps of 6 (of 255) give fewer colours and longer runs of one colour (one path).
QColor texColor(const QColor& c) {
  auto q = [](int v) { return std::min(255, (v + 3) / 6 * 6); };
  return QColor(q(c.red()), q(c.green()), q(c.blue()), c.alpha());
}

QString num(double v) {
  QString s = QString::number(v, 'f', 2);
  if (s.contains(QLatin1Char('.'))) {
    while (s.endsWith(QLatin1Char('0'))) s.chop(1);
    if (s.endsWith(QLatin1Char('.'))) s.chop(1);
  }
  if (s == QStringLiteral("-0")) s = QStringLiteral("0");
  return s;
}

// The TikZ text: colours defined once each (\definecolor inside the picture); the clip, the
// background and the texts as TikZ commands in picture pixels (the unit set by x and y, y
// negated so that up is up); the many faces and lines through PGF's basic layer (points in pt,
// the graphic state set only when it changes), which TeX runs many times faster than \fill,
// by short macros defined inside the picture (\rlM, \rlL, \rlZ: move, line, close; \rlF,
// \rlT, \rlS: fill + stroke, fill, stroke).
class TikzWriter {
 public:
  TikzWriter(const VectorPicture& picture, double width_cm) : picture_(picture) {
    unit_cm_ = figureWidthCm(picture, width_cm) / picture.width;
    pt_per_px_ = unit_cm_ / kCmPerInch * 72.27;
  }

  QByteArray write() {
    QString& body = body_;
    body += QStringLiteral("\\clip (0,0) rectangle (%1,%2);\n").arg(num(picture_.width), num(-picture_.height));
    for (const VectorBackground& bg : picture_.backgrounds) {
      const QString rect = QStringLiteral("(%1,%2) rectangle (%3,%4);\n")
                               .arg(num(bg.rect.left()), num(-bg.rect.top()), num(bg.rect.right()), num(-bg.rect.bottom()));
      if (bg.top == bg.bottom) body += QStringLiteral("\\fill[%1] ").arg(color(bg.top)) + rect;
      else body += QStringLiteral("\\shade[top color=%1, bottom color=%2] ").arg(color(bg.top), color(bg.bottom)) + rect;
    }
    const std::vector<VectorPrimitive>& primitives = picture_.primitives;
    for (std::size_t i = 0; i < primitives.size(); ++i) {
      const VectorPrimitive& p = primitives[i];
      switch (p.kind) {
        case VectorPrimitive::Kind::Polygon: {
          beginPaths();
          // An opaque face is also outlined in its colour (half a pixel wide): no background
          // shows through the shared edge of antialiased neighbours.
          const bool opaque = p.color.alpha() == 255;
          const QColor tc = texColor(p.color);
          if (opaque) setBoth(tc, 0.5);
          else setFill(tc);
          // Consecutive faces of the same colour as one path (counter-clockwise: their union).
          for (; i < primitives.size() && primitives[i].kind == VectorPrimitive::Kind::Polygon &&
                 texColor(primitives[i].color) == tc;
               ++i)
            body += path(primitives[i]) + QStringLiteral("\\rlZ");
          --i;
          body += opaque ? QStringLiteral("\\rlF\n") : QStringLiteral("\\rlT\n");
          break;
        }
        case VectorPrimitive::Kind::Polyline:
          beginPaths();
          setStroke(p.color, p.line_width_px);
          body += path(p) + QStringLiteral("\\rlS\n");
          break;
        case VectorPrimitive::Kind::Text: {
          if (p.points.empty()) break;
          endPaths();
          const char* anchor = p.align == VectorPrimitive::Align::Left     ? "base west"
                               : p.align == VectorPrimitive::Align::Center ? "base"
                                                                           : "base east";
          const double pt = p.font_size_px * unit_cm_ / kCmPerInch * 72.27;
          QString font = QStringLiteral("\\sffamily\\fontsize{%1}{%2}\\selectfont").arg(num(pt), num(1.2 * pt));
          if (p.bold) font += QStringLiteral("\\bfseries");
          if (p.italic) font += QStringLiteral("\\itshape");
          QString opts = QStringLiteral("anchor=%1, inner sep=0pt, text=%2, font=%3").arg(QLatin1String(anchor), color(p.color), font);
          if (p.color.alpha() != 255) opts += QStringLiteral(", text opacity=%1").arg(num(p.color.alphaF()));
          body += QStringLiteral("\\node[%1] at (%2,%3) {%4};\n")
                      .arg(opts, num(p.points.front().x()), num(-p.points.front().y()), texEscaped(p.text));
          break;
        }
      }
    }
    endPaths();
    QString out;
    out += QStringLiteral("% rotlab vector figure, %1 x %2 px (%3 cm wide); needs the tikz package only.\n")
               .arg(picture_.width)
               .arg(picture_.height)
               .arg(num(unit_cm_ * picture_.width));
    if (body.size() > kTikzBytesForPdflatex)
      out += QStringLiteral("% Large (%1 MB): pdflatex's default memory holds about %2 MB of TikZ; compile with lualatex,\n"
                            "% or use the PDF export with \\includegraphics.\n")
                 .arg(num(body.size() / 1e6), num(kTikzBytesForPdflatex / 1e6));
    out += QStringLiteral("\\begin{tikzpicture}[x=%1cm, y=%1cm, line cap=round, line join=round]\n").arg(num6(unit_cm_));
    out += QStringLiteral(
        "\\def\\rlM#1#2{\\pgfpathqmoveto{#1pt}{#2pt}}\\def\\rlL#1#2{\\pgfpathqlineto{#1pt}{#2pt}}\n"
        "\\def\\rlZ{\\pgfpathclose}\\def\\rlF{\\pgfusepathqfillstroke}\\def\\rlT{\\pgfusepathqfill}\\def\\rlS{\\pgfusepathqstroke}\n");
    out += definitions_;
    out += body;
    out += QStringLiteral("\\end{tikzpicture}\n");
    return out.toUtf8();
  }

 private:
  static QString num6(double v) { return QString::number(v, 'f', 6); }

  QString color(const QColor& c) {
    const QRgb key = c.rgb();
    auto it = names_.find(key);
    if (it != names_.end()) return *it;
    const QString name = QStringLiteral("rl%1").arg(names_.size());
    definitions_ += QStringLiteral("\\definecolor{%1}{RGB}{%2,%3,%4}\n").arg(name).arg(c.red()).arg(c.green()).arg(c.blue());
    names_.insert(key, name);
    return name;
  }

  // The basic layer's quick path commands (points in pt), much faster for TeX than \\fill.
  QString path(const VectorPrimitive& p) const {
    QString s;
    for (std::size_t i = 0; i < p.points.size(); ++i)
      s += QStringLiteral("\\rl%1{%2}{%3}")
               .arg(i == 0 ? QLatin1Char('M') : QLatin1Char('L'))
               .arg(num1(p.points[i].x() * pt_per_px_), num1(-p.points[i].y() * pt_per_px_));
    return s;
  }

  // Faces and lines go in scopes where PGF writes their coordinates as they are, in pt
  // (\pgf@sys@pt in place of \pgf@sys@bp, which writes each number converted to bp with five
  // decimals), the scope scaled from pt to bp instead: the same drawing in about half the
  // characters, and TeX holds a page's drawing in its memory, about three words per character.
  void beginPaths() {
    if (in_paths_) return;
    body_ += QStringLiteral(
        "\\begin{pgfscope}\\pgflowlevel{\\pgftransformscale{0.99627}}"
        "\\expandafter\\let\\csname pgf@sys@bp\\expandafter\\endcsname\\csname pgf@sys@pt\\endcsname\n");
    in_paths_ = true;
  }
  // The scope ends before a text (a node at TikZ's own scale) and at the end; the graphic
  // state it set ends with it.
  void endPaths() {
    if (!in_paths_) return;
    body_ += QStringLiteral("\\end{pgfscope}\n");
    in_paths_ = false;
    fill_.clear();
    stroke_.clear();
    fill_alpha_ = stroke_alpha_ = 255;
    width_px_ = -1.0;
  }

  // The graphic state, set only when it changes.
  void setFill(const QColor& c) {
    const QString name = color(c);
    if (name != fill_) body_ += QStringLiteral("\\pgfsetfillcolor{%1}").arg(fill_ = name);
    if (c.alpha() != fill_alpha_) body_ += QStringLiteral("\\pgfsetfillopacity{%1}").arg(num(c.alphaF())), fill_alpha_ = c.alpha();
  }
  // Fill and stroke in one colour (\pgfsetcolor: one colour change for TeX instead of two).
  void setBoth(const QColor& c, double width_px) {
    const QString name = color(c);
    if (name != fill_ || name != stroke_) body_ += QStringLiteral("\\pgfsetcolor{%1}").arg(fill_ = stroke_ = name);
    setFill(c);
    setStroke(c, width_px);
  }
  void setStroke(const QColor& c, double width_px) {
    const QString name = color(c);
    if (name != stroke_) body_ += QStringLiteral("\\pgfsetstrokecolor{%1}").arg(stroke_ = name);
    if (c.alpha() != stroke_alpha_)
      body_ += QStringLiteral("\\pgfsetstrokeopacity{%1}").arg(num(c.alphaF())), stroke_alpha_ = c.alpha();
    if (width_px != width_px_) body_ += QStringLiteral("\\pgfsetlinewidth{%1pt}").arg(num(width_px * pt_per_px_)), width_px_ = width_px;
  }

  const VectorPicture& picture_;
  double unit_cm_ = 0.0;
  double pt_per_px_ = 0.0;
  QString fill_, stroke_;
  int fill_alpha_ = 255, stroke_alpha_ = 255;
  double width_px_ = -1.0;
  bool in_paths_ = false;
  QString body_;
  QMap<QRgb, QString> names_;
  QString definitions_;
};

}  // namespace

std::optional<VectorFormat> vectorFormatForPath(const QString& path) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  if (suffix == QStringLiteral("svg")) return VectorFormat::Svg;
  if (suffix == QStringLiteral("pdf")) return VectorFormat::Pdf;
  if (suffix == QStringLiteral("tex")) return VectorFormat::Tikz;
  return std::nullopt;
}

double figureWidthCm(const VectorPicture& picture, double width_cm) {
  return width_cm > 0.0 ? width_cm : picture.width / kDefaultPixelsPerInch * kCmPerInch;
}

QByteArray svgDocument(const VectorPicture& picture, double width_cm) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  QSvgGenerator svg;
  svg.setOutputDevice(&buffer);
  svg.setSize(QSize(picture.width, picture.height));
  svg.setViewBox(QRectF(0, 0, picture.width, picture.height));
  // The resolution sets the document's physical width (width and height in mm).
  svg.setResolution(static_cast<int>(std::lround(picture.width / (figureWidthCm(picture, width_cm) / kCmPerInch))));
  svg.setTitle(QStringLiteral("rotlab figure"));
  {
    QPainter painter;
    if (!painter.begin(&svg)) throw IoError("cannot start an SVG document");
    paintVectorPicture(painter, picture, QRectF(0, 0, picture.width, picture.height));
    painter.end();
  }
  // QSvgGenerator repeats an identity transform and the font on every group; each <text>
  // carries its own font, so the groups' copies go (a quarter of a figure's bytes).
  static const QRegularExpression redundant(QStringLiteral(
      R"re( transform="matrix\(1,0,0,1,0,0\)"\s*font-family="[^"]*" font-size="[^"]*" font-weight="[^"]*" font-style="[^"]*"\s*>)re"));
  // vector-effect="none" is SVG's default.
  return QString::fromUtf8(bytes)
      .replace(redundant, QStringLiteral(">"))
      .replace(QStringLiteral(" vector-effect=\"none\""), QString())
      .toUtf8();
}

QByteArray pdfDocument(const VectorPicture& picture, double width_cm) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  {
    QPdfWriter pdf(&buffer);
    const double w_mm = figureWidthCm(picture, width_cm) * 10.0;
    const double h_mm = w_mm * picture.height / picture.width;
    pdf.setPageSize(QPageSize(QSizeF(w_mm, h_mm), QPageSize::Millimeter, QString(), QPageSize::ExactMatch));
    pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
    pdf.setResolution(1200);
    pdf.setTitle(QStringLiteral("rotlab figure"));
    pdf.setCreator(QStringLiteral("rotlab"));
    QPainter painter;
    if (!painter.begin(&pdf)) throw IoError("cannot start a PDF document");
    paintVectorPicture(painter, picture, QRectF(0, 0, pdf.width(), pdf.height()));
    painter.end();
  }
  return bytes;
}

QByteArray tikzPicture(const VectorPicture& picture, double width_cm) { return TikzWriter(picture, width_cm).write(); }

void writeVectorPicture(const VectorPicture& picture, VectorFormat format, const QString& path, double width_cm) {
  if (!(width_cm >= 0.0 && width_cm <= 500.0))
    throw InputError("figure width must be positive and at most 500 cm");
  switch (format) {
    case VectorFormat::Svg: writeBytesAtomically(svgDocument(picture, width_cm), path); return;
    case VectorFormat::Pdf: writeBytesAtomically(pdfDocument(picture, width_cm), path); return;
    case VectorFormat::Tikz: writeBytesAtomically(tikzPicture(picture, width_cm), path); return;
  }
}

void exportVector(const std::vector<Scene*>& scenes, const RenderOptions& options, VectorFormat format,
                  const QString& path, const VectorStyle& style, double width_cm) {
  const QFileInfo dir(QFileInfo(path).absolutePath());
  if (!dir.isDir())
    throw IoError("cannot write '" + str(path) + "': the folder '" + str(dir.filePath()) + "' does not exist");
  writeVectorPicture(captureVectorPicture(scenes, options, style), format, path, width_cm);
}

}  // namespace rotlab::ui
