#include "vector/vector_writers.hpp"

#include <rotlab/error.hpp>

#include <QBuffer>
#include <QFileInfo>
#include <QMap>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>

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


// The SVG text, written directly: the picture's pixels are the user units (the viewBox), the
// physical size in cm; the backgrounds as rectangles (a linear gradient each when they have
// one), then each run of faces of one colour as one <path> (opaque ones also outlined half a
// pixel wide in their colour, so no background shows through the shared edges of antialiased
// neighbours), each line as a <path> stroke (runs of opaque lines of one colour and width as
// one), each text as a <text> anchored at its baseline's start, middle or end.
class SvgWriter {
 public:
  SvgWriter(const VectorPicture& picture, double width_cm) : picture_(picture), width_cm_(figureWidthCm(picture, width_cm)) {}

  QByteArray write() {
    QString defs, body;
    for (std::size_t i = 0; i < picture_.backgrounds.size(); ++i) {
      const VectorBackground& bg = picture_.backgrounds[i];
      QString fill = colorAttributes(bg.top, "fill");
      if (bg.top != bg.bottom) {
        const QString id = QStringLiteral("background%1").arg(i);
        defs += QStringLiteral(
                    "<linearGradient id=\"%1\" gradientUnits=\"userSpaceOnUse\" x1=\"0\" y1=\"%2\" x2=\"0\" y2=\"%3\">"
                    "<stop offset=\"0\" %4/><stop offset=\"1\" %5/></linearGradient>\n")
                    .arg(id, num(bg.rect.top()), num(bg.rect.bottom()), colorAttributes(bg.top, "stop-color"),
                         colorAttributes(bg.bottom, "stop-color"));
        fill = QStringLiteral("fill=\"url(#%1)\"").arg(id);
      }
      body += QStringLiteral("<rect x=\"%1\" y=\"%2\" width=\"%3\" height=\"%4\" %5/>\n")
                  .arg(num(bg.rect.left()), num(bg.rect.top()), num(bg.rect.width()), num(bg.rect.height()), fill);
    }
    const std::vector<VectorPrimitive>& primitives = picture_.primitives;
    for (std::size_t i = 0; i < primitives.size(); ++i) {
      const VectorPrimitive& p = primitives[i];
      switch (p.kind) {
        case VectorPrimitive::Kind::Polygon: {
          QString d;
          std::size_t j = i;
          for (; j < primitives.size() && primitives[j].kind == VectorPrimitive::Kind::Polygon && primitives[j].color == p.color; ++j)
            d += pathData(primitives[j].points) + QLatin1Char('Z');
          i = j - 1;
          const QString fill = colorAttributes(p.color, "fill");
          body += p.color.alpha() == 255
                      ? QStringLiteral("<path d=\"%1\" %2 %3 stroke-width=\"0.5\"/>\n").arg(d, fill, colorAttributes(p.color, "stroke"))
                      : QStringLiteral("<path d=\"%1\" %2/>\n").arg(d, fill);
          break;
        }
        case VectorPrimitive::Kind::Polyline: {
          QString d = pathData(p.points);
          std::size_t j = i + 1;
          for (; p.color.alpha() == 255 && j < primitives.size() && primitives[j].kind == VectorPrimitive::Kind::Polyline &&
                 primitives[j].color == p.color && primitives[j].line_width_px == p.line_width_px;
               ++j)
            d += pathData(primitives[j].points);
          i = j - 1;
          body += QStringLiteral("<path d=\"%1\" fill=\"none\" %2 stroke-width=\"%3\"/>\n")
                      .arg(d, colorAttributes(p.color, "stroke"), num(p.line_width_px));
          break;
        }
        case VectorPrimitive::Kind::Text: {
          if (p.points.empty()) break;
          QString attributes = QStringLiteral("x=\"%1\" y=\"%2\" font-size=\"%3\" %4")
                                   .arg(num(p.points.front().x()), num(p.points.front().y()), num(p.font_size_px),
                                        colorAttributes(p.color, "fill"));
          if (p.bold) attributes += QStringLiteral(" font-weight=\"bold\"");
          if (p.italic) attributes += QStringLiteral(" font-style=\"italic\"");
          if (p.align == VectorPrimitive::Align::Center) attributes += QStringLiteral(" text-anchor=\"middle\"");
          if (p.align == VectorPrimitive::Align::Right) attributes += QStringLiteral(" text-anchor=\"end\"");
          body += QStringLiteral("<text %1>%2</text>\n").arg(attributes, p.text.toHtmlEscaped());
          break;
        }
      }
    }
    const double height_cm = width_cm_ * picture_.height / picture_.width;
    QString out;
    out += QStringLiteral("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    out += QStringLiteral(
               "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"%1cm\" height=\"%2cm\" "
               "viewBox=\"0 0 %3 %4\">\n<title>rotlab figure</title>\n")
               .arg(QString::number(width_cm_, 'g', 8), QString::number(height_cm, 'g', 8))
               .arg(picture_.width)
               .arg(picture_.height);
    out += QStringLiteral("<defs>\n<clipPath id=\"picture\"><rect width=\"%1\" height=\"%2\"/></clipPath>\n")
               .arg(picture_.width)
               .arg(picture_.height);
    out += defs + QStringLiteral("</defs>\n");
    out += QStringLiteral(
        "<g clip-path=\"url(#picture)\" stroke-linecap=\"round\" stroke-linejoin=\"round\" "
        "font-family=\"Arial, Helvetica, sans-serif\">\n");
    out += body + QStringLiteral("</g>\n</svg>\n");
    return out.toUtf8();
  }

 private:
  static QString pathData(const std::vector<QPointF>& points) {
    QString d;
    for (std::size_t i = 0; i < points.size(); ++i)
      d += (i == 0 ? QLatin1Char('M') : QLatin1Char('L')) + num(points[i].x()) + QLatin1Char(',') + num(points[i].y());
    return d;
  }

  // `fill="#rrggbb"`, with `fill-opacity` when translucent (likewise stroke, stop-color).
  static QString colorAttributes(const QColor& c, const char* what) {
    const QString name = QLatin1String(what);
    QString s = QStringLiteral("%1=\"%2\"").arg(name, c.name(QColor::HexRgb));
    if (c.alpha() != 255) {
      const QString opacity = name == QStringLiteral("stop-color") ? QStringLiteral("stop-opacity") : name + QStringLiteral("-opacity");
      s += QStringLiteral(" %1=\"%2\"").arg(opacity, num(c.alphaF()));
    }
    return s;
  }

  const VectorPicture& picture_;
  double width_cm_;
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

QByteArray svgDocument(const VectorPicture& picture, double width_cm) { return SvgWriter(picture, width_cm).write(); }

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
