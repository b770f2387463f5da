#pragma once
// The command line of rotlab-gui (also reached as `rotlab gui ...` and `rotlab render ...`).
//
//   rotlab-gui [--rotation TEXT] [--sequence SEQ] [--keyframes FILE] [--fresh]   the window
//   rotlab-gui --render --out FILE.png|.svg|.pdf|.tex [--pane aircraft|gimbal|axis|sphere|all]
//              [--rotation TEXT] [--keyframes FILE] [--sequence SEQ] [--size WxH] [--scale 1|2|4]
//              [--method slerp|nlerp|euler-lerp|matrix-lerp|squad|all] [--u U] [--transparent]
//              [--reference REF.png [--threshold FRACTION]] [--expect-color R,G,B:MIN_PIXELS[:TOL]]...
//              [--width 8cm|80mm|3in|600px] [--font-size PX] [--theme screen|print]  (vector figures)
//   rotlab-gui --lesson FILE [--step N] [--projector-screen N] [--presenter]   the window, presenting
//   rotlab-gui --export-lesson FILE [--out DIR [--size WxH]]             every step as a PNG
//              [--pdf FILE.pdf [--per-page 1|2] [--notes] [--key] [--title TEXT] [--page-size A4|letter]]
//                                                                         and/or a PDF handout
//
// CLI11 reads the command line; the values are checked here. Bad arguments throw
// rotlab::InputError naming the argument; main() prints it and exits with its exitCode() (2).

#include "image_compare.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rotlab::gui {

/// What --out writes, by its extension (any case): .png, or a vector figure .svg, .pdf, .tex (TikZ).
enum class OutFormat { Png, Svg, Pdf, Tikz };

struct GuiOptions {
  bool help = false;
  bool version = false;
  bool render = false;
  bool fresh = false;                         // the window: do not restore the last session
  std::string pane = "all";                   // aircraft | gimbal | axis | sphere | all
  std::optional<std::string> rotation_text;   // the library's text form
  std::optional<std::string> sequence;        // Euler sequence name
  std::optional<std::string> keyframes_path;
  std::optional<std::string> method;          // a method keyword or "all"
  std::optional<double> playhead_u;
  int width_px = 800;
  int height_px = 600;
  bool size_given = false;                    // --size was on the command line
  int scale = 1;
  bool transparent = false;
  std::string out_path;
  std::optional<std::string> reference_path;
  double threshold = -1.0;  // < 0: the default of image_compare.hpp
  std::vector<ui::ColorExpectation> expected_colors;  // --expect-color, each a feature the render must show
  // vector figures (--out .svg, .pdf or .tex)
  OutFormat out_format = OutFormat::Png;      // from --out's extension
  double figure_width_cm = 0.0;               // --width with a physical unit; 0: 96 px per inch
  double font_size_px = 0.0;                  // --font-size; 0: the panes' own sizes
  bool print_theme = false;                   // --theme print

  // classroom mode
  std::optional<std::string> lesson_path;         // --lesson FILE: start presenting it
  std::optional<long long> lesson_step;           // --step N (1-based; checked against the lesson later)
  std::optional<std::string> export_lesson_path;  // --export-lesson FILE: every step to --out DIR and/or --pdf FILE
  // the handout of --export-lesson (--pdf FILE.pdf)
  std::string pdf_path;                           // "" : no handout
  int per_page = 1;                               // --per-page 1|2
  bool handout_notes = false;                     // --notes
  bool handout_key = false;                       // --key
  std::string handout_title;                      // --title TEXT ("": the lesson's)
  bool letter_paper = false;                      // --page-size letter (default A4)
  std::optional<long long> projector_screen;      // --projector-screen N (1-based; as the presenter view numbers them)
  bool presenter = false;                         // --presenter: the presenter view also with one screen
};

/// The picture size of --export-lesson when --size is not given.
inline constexpr int kLessonExportWidthPx = 1920;
inline constexpr int kLessonExportHeightPx = 1080;

GuiOptions parseGuiOptions(const std::vector<std::string>& args);
std::string guiUsage();

}  // namespace rotlab::gui
