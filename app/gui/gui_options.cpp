#include "gui_options.hpp"

#include "command_line.hpp"

#include <rotlab/error.hpp>
#include <rotlab/support/text.hpp>
#include <rotlab/views.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <optional>
#include <set>

namespace rotlab::gui {

namespace {

double parseDouble(const std::string& text, const std::string& option) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value))
    throw InputError(option + " needs a number, got '" + text + "'");
  return value;
}

// A whole number as rotlab's command lines read one (readWholeNumber: "+5" is 5; one beyond
// long long saturates); the caller checks its option's range and names the text as written.
long long parseWhole(const std::string& text, const std::string& option) {
  const std::optional<long long> value = cli::readWholeNumber(text);
  if (!value) throw InputError(option + " needs a whole number, got '" + text + "'");
  return *value;
}

void parseSize(const std::string& text, GuiOptions& o) {
  const auto x = text.find_first_of("xX");
  if (x == std::string::npos) throw InputError("--size needs WIDTHxHEIGHT such as 800x600, got '" + text + "'");
  const long long width = parseWhole(text.substr(0, x), "--size (width)");
  const long long height = parseWhole(text.substr(x + 1), "--size (height)");
  if (width < 16 || width > 8192 || height < 16 || height > 8192)
    throw InputError("--size " + text + " is out of range: each side 16 to 8192 pixels");
  o.width_px = static_cast<int>(width);
  o.height_px = static_cast<int>(height);
  o.size_given = true;
}

// The options that take a value. The value is the next argument whatever it looks like (a
// negative --u, a rotation text starting with '-'), so each is joined to its option with '='
// before CLI11 sees it; CLI11 would take "-0.5" for a short option.
const std::set<std::string> kValueOptions = {"--pane", "--rotation", "--sequence", "--keyframes", "--method",
                                             "--u",    "--size",     "--scale",    "--lesson",    "--step",
                                             "--export-lesson", "--out", "--reference", "--threshold",
                                             "--expect-color", "--projector-screen", "--width", "--font-size",
                                             "--theme", "--pdf", "--per-page", "--title", "--page-size"};
const std::set<std::string> kRenderOnly = {"--pane", "--size", "--scale", "--out", "--method", "--u",
                                           "--transparent", "--reference", "--threshold", "--expect-color",
                                           "--width", "--font-size", "--theme"};

OutFormat outFormatFor(const std::string& path) {
  const std::string extension = support::toLower(std::filesystem::path(path).extension().string());
  if (extension == ".png") return OutFormat::Png;
  if (extension == ".svg") return OutFormat::Svg;
  if (extension == ".pdf") return OutFormat::Pdf;
  if (extension == ".tex") return OutFormat::Tikz;
  throw InputError("--out '" + path + "': the format comes from the extension, one of .png, .svg, .pdf, .tex (TikZ)" +
                   (extension.empty() ? std::string() : ", not " + extension));
}

// --width: a number and a unit, cm, mm, in (the figure's physical width) or px (the picture's).
void parseWidth(const std::string& text, GuiOptions& o) {
  const std::string t = support::toLower(text);
  std::size_t unit_at = t.size();
  while (unit_at > 0 && std::isalpha(static_cast<unsigned char>(t[unit_at - 1])) != 0) --unit_at;
  const std::string unit = t.substr(unit_at);
  const std::string number = t.substr(0, unit_at);
  static const char* kForm = "--width needs a number and a unit (cm, mm, in or px) such as 8cm, 80mm, 3in, 600px";
  if (number.empty() || unit.empty()) throw InputError(std::string(kForm) + ", got '" + text + "'");
  if (unit == "px") {
    const long long width = parseWhole(number, "--width");
    if (width < 16 || width > 8192) throw InputError("--width " + text + " is out of range: 16 to 8192 pixels");
    const int px = static_cast<int>(width);
    o.height_px = std::clamp(static_cast<int>(std::lround(static_cast<double>(o.height_px) * px / o.width_px)), 16, 8192);
    o.width_px = px;
    return;
  }
  const double value = parseDouble(number, "--width");
  double cm = 0.0;
  if (unit == "cm") cm = value;
  else if (unit == "mm") cm = value / 10.0;
  else if (unit == "in") cm = value * 2.54;
  else throw InputError(std::string(kForm) + ", got '" + text + "'");
  if (!(cm >= 0.5 && cm <= 500.0)) throw InputError("--width " + text + " is out of range: 5 mm to 5 m");
  o.figure_width_cm = cm;
}
const std::set<std::string> kWindowOnly = {"--fresh", "--presenter", "--projector-screen"};
// The handout's (--export-lesson ... --pdf FILE); the first needs --export-lesson, the others --pdf too.
const std::vector<std::string> kHandoutOptions = {"--pdf", "--per-page", "--notes", "--key", "--title", "--page-size"};

std::vector<std::string> joinValues(const std::vector<std::string>& args) {
  std::vector<std::string> joined;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (kValueOptions.count(args[i]) == 0) {
      joined.push_back(args[i]);
      continue;
    }
    if (i + 1 >= args.size()) throw InputError(args[i] + " needs a value");
    joined.push_back(args[i] + "=" + args[i + 1]);
    ++i;
  }
  return joined;
}

/// The options in the order given, by their long name ("--pane").
std::vector<std::string> givenInOrder(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::Option* option : app.parse_order()) {
    if (option->get_lnames().empty()) continue;  // the positional file
    const std::string name = "--" + option->get_lnames().front();
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
  return names;
}

}  // namespace

std::string guiUsage() {
  return "usage: rotlab-gui [--rotation TEXT] [--sequence SEQ] [--keyframes FILE] [--fresh] [FILE]\n"
         "       rotlab-gui --render --out FILE.png|FILE.svg|FILE.pdf|FILE.tex\n"
         "                  [--pane aircraft|gimbal|axis|sphere|all]\n"
         "                  [--rotation TEXT] [--keyframes FILE] [--sequence SEQ] [--size WxH]\n"
         "                  [--scale 1|2|4] [--method slerp|nlerp|euler-lerp|matrix-lerp|squad|all]\n"
         "                  [--u U] [--transparent] [--reference REF.png [--threshold FRACTION]]\n"
         "                  [--expect-color R,G,B:MIN_PIXELS[:TOL]]...\n"
         "                  [--width 8cm|80mm|3in|600px] [--font-size PX] [--theme screen|print]\n"
         "       rotlab-gui --lesson FILE [--step N]\n"
         "       rotlab-gui --export-lesson FILE [--out DIR [--size WxH]]\n"
         "                  [--pdf FILE.pdf [--per-page 1|2] [--notes] [--key] [--title TEXT]\n"
         "                  [--page-size A4|letter]]\n"
         "\n"
         "Without --render: opens the explorer window. It restores the last session (rotation,\n"
         "keyframes, sequence, method, layout; autosaved every few seconds) unless --fresh is given\n"
         "or ROTLAB_NO_RESTORE=1; the arguments override what is restored. A FILE ending in .md\n"
         "is a lesson (as --lesson FILE), one ending in .json a keyframe set (as --keyframes FILE).\n"
         "--render draws one pane (or all four in a grid) into a PNG without showing a window, or\n"
         "into a vector figure: --out's extension (any case) picks the format, .png, .svg, .pdf or\n"
         ".tex (a TikZ picture to \\input into LaTeX; needs only \\usepackage{tikz}); any other\n"
         "extension is refused. Vector figures hold real shapes and text, no raster image.\n"
         "It still needs an X display: on a headless machine run it under `xvfb-run -a`.\n"
         "  --rotation TEXT   the rotation in the library's text form, e.g. \"axis-angle 1,1,1 80\",\n"
         "                    \"euler ZXZ 70,60,-20\", \"quat 0.766,0.371,0.371,0.371\" (degrees)\n"
         "  --sequence SEQ    Euler sequence of the gimbal pane, e.g. ZYX (intrinsic) or zyx\n"
         "  --keyframes FILE  keyframe set (JSON) for the animation traces on the sphere\n"
         "  --method M        interpolation shown (default: the file's, and all on the sphere)\n"
         "  --u U             playhead position in [0, keys-1]; the rotation is then the animated one\n"
         "  --size WxH        picture size in pixels (default 800x600); --scale multiplies it\n"
         "  --transparent     transparent background (PNG and vector figures)\n"
         "  --width W         vector figures: the physical width, e.g. 8cm, 80mm, 3in (default: the\n"
         "                    picture's pixels at 96 per inch); W in px (600px) sets the picture's\n"
         "                    width in pixels instead, the height keeping the --size aspect\n"
         "  --font-size PX    vector figures: every text at PX picture pixels (default: the panes')\n"
         "  --theme T         vector figures: screen (the panes' colours, default) or print (white\n"
         "                    background, dark lines and text, for paper)\n"
         "  --reference REF   (PNG only) compare with REF; --threshold is the allowed fraction of\n"
         "                    different pixels (0.01). A missing REF fails the run and is not\n"
         "                    written: the render is at --out, to look at and copy to REF if right\n"
         "  --expect-color R,G,B:MIN_PIXELS[:TOL]\n"
         "                    (PNG only) the render must show at least MIN_PIXELS pixels of that\n"
         "                    colour's hue (within TOL degrees, default 12; vivid, not grey): a thin\n"
         "                    feature such as the magenta rotation axis 220,0,220 must be there.\n"
         "                    Repeatable\n"
         "Classroom mode:\n"
         "  --lesson FILE     open the window full screen presenting the lesson FILE (Markdown\n"
         "                    steps, e.g. lessons/lecture.md); keys: PgDn/Right/Down/Space next,\n"
         "                    PgUp/Left/Up/Backspace previous, Home/End, N notes, Esc leaves\n"
         "  --step N          start at step N (1-based)\n"
         "  --projector-screen N\n"
         "                    with two screens the slide goes full screen on the projector and a\n"
         "                    presenter view (current and next step, speaker notes, clock, timer)\n"
         "                    opens on the screen the window started on; the projector is the\n"
         "                    other screen, or screen N (1-based, in the presenter view's numbering)\n"
         "  --presenter       the presenter view also with one screen (to rehearse); without it\n"
         "                    one screen shows no notes until N opens them in a window of their own\n"
         "  --export-lesson FILE --out DIR\n"
         "                    render every step (text and panes, no speaker notes) to\n"
         "                    DIR/step-01.png, step-02.png, ... without a window (needs an X\n"
         "                    display like --render); --size WxH, default 1920x1080\n"
         "  --export-lesson FILE --pdf FILE.pdf\n"
         "                    a handout to print: one PDF (A4 portrait) with a title page, then\n"
         "                    every step - title, text and formulas (as text), the panes drawn from\n"
         "                    the step's state, the try line - and page numbers; written whole or\n"
         "                    not at all, into an existing folder. With --out too, both are made\n"
         "  --per-page 1|2    steps per page of the handout (default 1); with 2, a step too long\n"
         "                    for half a page gets a page of its own\n"
         "  --notes           the speaker notes under each step (left out by default)\n"
         "  --key             the exercises' keys and worked solutions on Answers pages at the end\n"
         "                    (never beside the question; left out by default)\n"
         "  --title TEXT      the handout's title (default: the lesson's first heading)\n"
         "  --page-size A4|letter\n"
         "                    the handout's paper (default A4)\n";
}

GuiOptions parseGuiOptions(const std::vector<std::string>& args) {
  GuiOptions o;
  CLI::App app{"rotlab-gui"};
  app.set_help_flag();  // --help prints guiUsage(), not CLI11's text
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // the last one counts
  std::string pane, u, size, scale, step, threshold, rotation, sequence, keyframes, method, lesson, export_lesson,
      reference, width, font_size, theme;
  std::vector<std::string> files, expected_colors;
  app.add_flag("-h,--help", o.help);
  app.add_flag("--version", o.version);
  app.add_flag("--fresh", o.fresh);
  app.add_flag("--render", o.render);
  app.add_flag("--transparent", o.transparent);
  app.add_option("--pane", pane);
  app.add_option("--rotation", rotation);
  app.add_option("--sequence", sequence);
  app.add_option("--keyframes", keyframes);
  app.add_option("--method", method);
  app.add_option("--u", u);
  app.add_option("--size", size);
  app.add_option("--scale", scale);
  app.add_option("--lesson", lesson);
  app.add_option("--step", step);
  std::string projector_screen, per_page, page_size;
  app.add_flag("--presenter", o.presenter);
  app.add_option("--pdf", o.pdf_path);
  app.add_option("--per-page", per_page);
  app.add_flag("--notes", o.handout_notes);
  app.add_flag("--key", o.handout_key);
  app.add_option("--title", o.handout_title);
  app.add_option("--page-size", page_size);
  app.add_option("--projector-screen", projector_screen);
  app.add_option("--export-lesson", export_lesson);
  app.add_option("--out", o.out_path);
  app.add_option("--reference", reference);
  app.add_option("--threshold", threshold);
  app.add_option("--width", width);
  app.add_option("--font-size", font_size);
  app.add_option("--theme", theme);
  app.add_option("--expect-color", expected_colors)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  // A file given as such (the desktop entry's %f, "Open with"): a lesson or a keyframe set,
  // told apart by the extension.
  app.add_option("file", files);
  std::vector<std::string> reversed = joinValues(args);
  std::reverse(reversed.begin(), reversed.end());  // CLI11 parses a reversed vector
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    throw InputError(std::string(e.what()) + " (see rotlab-gui --help)");
  }
  if (o.help || o.version) return o;

  const std::vector<std::string> given = givenInOrder(app);
  const auto was_given = [&](const char* name) { return std::find(given.begin(), given.end(), name) != given.end(); };
  const auto take = [&](const char* name, const std::string& value, std::optional<std::string>& field) {
    if (was_given(name)) field = value;
  };
  take("--rotation", rotation, o.rotation_text);
  take("--sequence", sequence, o.sequence);
  take("--keyframes", keyframes, o.keyframes_path);
  take("--method", method, o.method);
  take("--lesson", lesson, o.lesson_path);
  take("--export-lesson", export_lesson, o.export_lesson_path);
  take("--reference", reference, o.reference_path);
  if (was_given("--pane")) {
    o.pane = pane;
    if (pane != "all") {
      try {
        parsePane(pane);
      } catch (const InputError&) {
        throw InputError("--pane '" + pane + "' is not one of " + paneKeywordList() + ", all");
      }
    }
  }
  if (was_given("--u")) o.playhead_u = parseDouble(u, "--u");
  if (was_given("--size")) parseSize(size, o);
  if (was_given("--width")) parseWidth(width, o);  // after --size: a pixel width keeps its aspect
  if (was_given("--font-size")) {
    o.font_size_px = parseDouble(font_size, "--font-size");
    if (!(o.font_size_px >= 4.0 && o.font_size_px <= 200.0))
      throw InputError("--font-size " + font_size + " is out of range: 4 to 200 pixels");
  }
  if (was_given("--theme")) {
    if (theme != "screen" && theme != "print")
      throw InputError("--theme '" + theme + "' is not screen or print");
    o.print_theme = theme == "print";
  }
  if (was_given("--scale")) {
    const long long factor = parseWhole(scale, "--scale");
    if (factor != 1 && factor != 2 && factor != 4) throw InputError("--scale must be 1, 2 or 4, got " + scale);
    o.scale = static_cast<int>(factor);
  }
  for (const std::string& text : expected_colors) {
    try {
      o.expected_colors.push_back(ui::parseColorExpectation(text));
    } catch (const InputError& e) {
      throw InputError(std::string("--expect-color: ") + e.what());
    }
  }
  if (was_given("--step")) o.lesson_step = parseWhole(step, "--step");
  if (was_given("--projector-screen")) {
    o.projector_screen = parseWhole(projector_screen, "--projector-screen");
    if (*o.projector_screen < 1)
      throw InputError("--projector-screen " + projector_screen + " is out of range: screens are numbered from 1");
  }
  if (was_given("--threshold")) {
    o.threshold = parseDouble(threshold, "--threshold");
    if (o.threshold < 0.0 || o.threshold > 1.0) throw InputError("--threshold must be a fraction in [0, 1]");
  }
  std::vector<std::string> render_only_seen, window_only_seen;
  for (const std::string& name : given) {
    if (kRenderOnly.count(name) != 0) render_only_seen.push_back(name);
    if (kWindowOnly.count(name) != 0) window_only_seen.push_back(name);
  }

  if (files.size() > 1) throw InputError("one file at a time: got '" + files[0] + "' and '" + files[1] + "'");
  if (!files.empty()) {
    const std::string& file = files.front();
    const std::string extension = support::toLower(std::filesystem::path(file).extension().string());
    std::optional<std::string>& slot = extension == ".md" ? o.lesson_path : o.keyframes_path;
    if (extension != ".md" && extension != ".json")
      throw InputError("'" + file + "': rotlab-gui opens a lesson (.md) or a keyframe set (.json)");
    if (slot) throw InputError("'" + file + "' and " + (extension == ".md" ? "--lesson" : "--keyframes") +
                               " both name a file to open");
    slot = file;
  }
  if (!o.export_lesson_path)
    for (const std::string& name : kHandoutOptions)
      if (was_given(name.c_str())) throw InputError(name + " is only for --export-lesson FILE --pdf FILE.pdf (see rotlab-gui --help)");
  if (o.export_lesson_path) {
    if (o.render || o.lesson_path) throw InputError("--export-lesson cannot be combined with --render or --lesson");
    for (const std::string& flag : render_only_seen)
      if (flag != "--out" && flag != "--size")
        throw InputError(flag + " is not for --export-lesson (only --out, --size and the handout's options)");
    if (o.rotation_text || o.sequence || o.keyframes_path || o.lesson_step)
      throw InputError("--export-lesson takes only --out DIR, --size WxH and the handout's options (the lesson sets every step's state)");
    if (was_given("--out") && o.out_path.empty()) throw InputError("--out needs a folder, got ''");
    if (was_given("--pdf") && o.pdf_path.empty()) throw InputError("--pdf needs a file name, got ''");
    if (o.out_path.empty() && o.pdf_path.empty())
      throw InputError("--export-lesson needs --out DIR (the folder for step-01.png, ...), --pdf FILE.pdf (a handout) or both");
    if (o.pdf_path.empty())
      for (const std::string& name : kHandoutOptions)
        if (name != "--pdf" && was_given(name.c_str())) throw InputError(name + " is for the handout: give --pdf FILE.pdf");
    if (o.out_path.empty() && o.size_given)
      throw InputError("--size is for the PNGs of --out DIR (the handout's paper is --page-size)");
    if (was_given("--per-page")) {
      if (per_page != "1" && per_page != "2") throw InputError("--per-page must be 1 or 2, got '" + per_page + "'");
      o.per_page = per_page == "1" ? 1 : 2;
    }
    if (was_given("--page-size")) {
      const std::string lower = support::toLower(page_size);
      if (lower != "a4" && lower != "letter") throw InputError("--page-size must be A4 or letter, got '" + page_size + "'");
      o.letter_paper = lower == "letter";
    }
    if (!o.size_given) {
      o.width_px = kLessonExportWidthPx;
      o.height_px = kLessonExportHeightPx;
    }
    return o;
  }
  if (o.lesson_step && !o.lesson_path) throw InputError("--step needs --lesson FILE");
  if (o.lesson_path) {
    if (o.render) throw InputError("--lesson opens the window; it cannot be combined with --render");
    if (o.rotation_text || o.sequence || o.keyframes_path)
      throw InputError("--lesson sets the rotation, sequence and keyframes itself; drop --rotation, --sequence, --keyframes");
    if (o.lesson_step && *o.lesson_step < 1)
      throw InputError("--step " + step + " is out of range: steps are numbered from 1");
  }
  if (!o.render && !render_only_seen.empty())
    throw InputError(render_only_seen.front() + " is only for --render (see rotlab-gui --help)");
  if (o.render && !window_only_seen.empty())
    throw InputError(window_only_seen.front() + " is only for the window, not for --render (see rotlab-gui --help)");
  if (o.render) {
    if (o.out_path.empty()) throw InputError("--render needs --out FILE.png (or .svg, .pdf, .tex)");
    o.out_format = outFormatFor(o.out_path);
    if (o.out_format != OutFormat::Png) {
      if (o.reference_path || !o.expected_colors.empty())
        throw InputError(std::string(o.reference_path ? "--reference" : "--expect-color") +
                         " checks a PNG render; it cannot be combined with a vector --out (" + o.out_path + ")");
    } else {
      if (o.figure_width_cm > 0.0)
        throw InputError("--width with cm, mm or in is for vector figures (.svg, .pdf, .tex); a PNG takes pixels, e.g. --width 600px");
      if (was_given("--font-size") || was_given("--theme"))
        throw InputError(std::string(was_given("--font-size") ? "--font-size" : "--theme") +
                         " is for vector figures (--out .svg, .pdf or .tex)");
    }
    if (!o.rotation_text && !o.keyframes_path) throw InputError("--render needs --rotation TEXT or --keyframes FILE");
    if (o.threshold >= 0.0 && !o.reference_path) throw InputError("--threshold needs --reference");
  }
  return o;
}

}  // namespace rotlab::gui
