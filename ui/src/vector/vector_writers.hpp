#pragma once
// Writing a VectorPicture (vector_picture.hpp) as SVG (written directly), PDF (QPdfWriter, one
// page the figure's size) or TikZ (a tikzpicture of \fill, \draw, \shade and \node, needing no
// package but tikz, to \input into a LaTeX document). Every file is built in memory and then
// written atomically (writeBytesAtomically); failures throw IoError naming the file.

#include "vector/vector_picture.hpp"

#include <QByteArray>
#include <QString>

#include <optional>
#include <vector>

namespace rotlab::ui {

enum class VectorFormat { Svg, Pdf, Tikz };

/// The vector format a file name asks for by its extension (.svg, .pdf, .tex; any case), or
/// nothing for any other name.
std::optional<VectorFormat> vectorFormatForPath(const QString& path);

/// The figure's physical width: `width_cm` > 0, or the picture's pixels at 96 per inch.
double figureWidthCm(const VectorPicture& picture, double width_cm);

/// About the most TikZ a picture can hold for pdflatex's default memory (5,000,000 words: TeX
/// keeps the page's PDF drawing operators until it ships the page out). A larger picture says
/// so in its first lines; lualatex, whose memory grows, compiles it.
constexpr qsizetype kTikzBytesForPdflatex = 3'000'000;

QByteArray svgDocument(const VectorPicture& picture, double width_cm = 0.0);
QByteArray pdfDocument(const VectorPicture& picture, double width_cm = 0.0);
QByteArray tikzPicture(const VectorPicture& picture, double width_cm = 0.0);

/// Writes the picture in `format` to `path` atomically.
void writeVectorPicture(const VectorPicture& picture, VectorFormat format, const QString& path,
                        double width_cm = 0.0);

/// captureVectorPicture() of the scenes, then writeVectorPicture().
void exportVector(const std::vector<Scene*>& scenes, const RenderOptions& options, VectorFormat format,
                  const QString& path, const VectorStyle& style = {}, double width_cm = 0.0);

}  // namespace rotlab::ui
