#include "vector/vector_writers.hpp"

#include <rotlab/error.hpp>

#include <QBuffer>
#include <QFileInfo>
#include <QMap>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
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

QString num(double v) {
  QString s = QString::number(v, 'f', 2);
  if (s.contains(QLatin1Char('.'))) {
    while (s.endsWith(QLatin1Char('0'))) s.chop(1);
    if (s.endsWith(QLatin1Char('.'))) s.chop(1);
  }
  if (s == QStringLiteral("-0")) s = QStringLiteral("0");
  return s;
}

// The TikZ text: colours defined once each (\definecolor inside the picture), coordinates in
// picture pixels with the unit set by x and y, y negated so that up is up.
class TikzWriter {
 public:
  TikzWriter(const VectorPicture& picture, double width_cm) : picture_(picture) {
    unit_cm_ = figureWidthCm(picture, width_cm) / picture.width;
  }

  QByteArray write() {
    QString body;
    body += QStringLiteral("\\clip (0,0) rectangle (%1,%2);\n").arg(num(picture_.width), num(-picture_.height));
    for (const VectorBackground& bg : picture_.backgrounds) {
      const QString rect = QStringLiteral("(%1,%2) rectangle (%3,%4);\n")
                               .arg(num(bg.rect.left()), num(-bg.rect.top()), num(bg.rect.right()), num(-bg.rect.bottom()));
      if (bg.top == bg.bottom) body += QStringLiteral("\\fill[%1] ").arg(color(bg.top)) + rect;
      else body += QStringLiteral("\\shade[top color=%1, bottom color=%2] ").arg(color(bg.top), color(bg.bottom)) + rect;
    }
    for (const VectorPrimitive& p : picture_.primitives) {
      switch (p.kind) {
        case VectorPrimitive::Kind::Polygon: {
          const QString c = color(p.color);
          QString opts = p.color.alpha() == 255 ? QStringLiteral("\\filldraw[fill=%1, draw=%1, line width=%2cm]").arg(c, num4(0.5 * unit_cm_))
                                                : QStringLiteral("\\fill[%1, fill opacity=%2]").arg(c, num(p.color.alphaF()));
          body += opts + path(p) + QStringLiteral(" -- cycle;\n");
          break;
        }
        case VectorPrimitive::Kind::Polyline: {
          QString opts = QStringLiteral("\\draw[%1, line width=%2cm").arg(color(p.color), num4(p.line_width_px * unit_cm_));
          if (p.color.alpha() != 255) opts += QStringLiteral(", draw opacity=%1").arg(num(p.color.alphaF()));
          body += opts + QStringLiteral("]") + path(p) + QStringLiteral(";\n");
          break;
        }
        case VectorPrimitive::Kind::Text: {
          if (p.points.empty()) break;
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
    QString out;
    out += QStringLiteral("%% rotlab vector figure, %1 x %2 px (%3 cm wide). Needs only \\usepackage{tikz}.\n")
               .arg(picture_.width)
               .arg(picture_.height)
               .arg(num(unit_cm_ * picture_.width));
    out += QStringLiteral("\\begin{tikzpicture}[x=%1cm, y=%1cm, line cap=round, line join=round]\n").arg(num6(unit_cm_));
    out += definitions_;
    out += body;
    out += QStringLiteral("\\end{tikzpicture}\n");
    return out.toUtf8();
  }

 private:
  static QString num4(double v) { return QString::number(v, 'f', 4); }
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

  static QString path(const VectorPrimitive& p) {
    QString s;
    for (std::size_t i = 0; i < p.points.size(); ++i) {
      if (i > 0) s += QStringLiteral(" --");
      s += QStringLiteral(" (%1,%2)").arg(num(p.points[i].x()), num(-p.points[i].y()));
    }
    return s;
  }

  const VectorPicture& picture_;
  double unit_cm_ = 0.0;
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
  return bytes;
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
