#include "gui_options.hpp"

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
    throw UsageError(option + " needs a number, got '" + text + "'");
  return value;
}

int parseInt(const std::string& text, const std::string& option) {
  int value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end) throw UsageError(option + " needs a whole number, got '" + text + "'");
  return value;
}

void parseSize(const std::string& text, GuiOptions& o) {
  const auto x = text.find_first_of("xX");
  if (x == std::string::npos) throw UsageError("--size needs WIDTHxHEIGHT such as 800x600, got '" + text + "'");
  o.width_px = parseInt(text.substr(0, x), "--size (width)");
  o.height_px = parseInt(text.substr(x + 1), "--size (height)");
  o.size_given = true;
  if (o.width_px < 16 || o.width_px > 8192 || o.height_px < 16 || o.height_px > 8192)
    throw UsageError("--size " + text + " is out of range: each side 16 to 8192 pixels");
}

}  // namespace

std::string guiUsage() {
  return "usage: rotlab-gui [--rotation TEXT] [--sequence SEQ] [--keyframes FILE] [--fresh] [FILE]\n"
         "       rotlab-gui --render --out FILE.png [--pane aircraft|gimbal|axis|sphere|all]\n"
         "                  [--rotation TEXT] [--keyframes FILE] [--sequence SEQ] [--size WxH]\n"
         "                  [--scale 1|2|4] [--method slerp|nlerp|euler-lerp|matrix-lerp|squad|all]\n"
         "                  [--u U] [--transparent] [--reference REF.png [--threshold FRACTION]]\n"
         "       rotlab-gui --lesson FILE [--step N]\n"
         "       rotlab-gui --export-lesson FILE --out DIR [--size WxH]\n"
         "\n"
         "Without --render: opens the explorer window. It restores the last session (rotation,\n"
         "keyframes, sequence, method, layout; autosaved every few seconds) unless --fresh is given\n"
         "or ROTLAB_NO_RESTORE=1; the arguments override what is restored. A FILE ending in .md\n"
         "is a lesson (as --lesson FILE), one ending in .json a keyframe set (as --keyframes FILE).\n"
         "--render draws one pane (or all four in a grid) into a PNG without showing a window.\n"
         "It still needs an X display: on a headless machine run it under `xvfb-run -a`.\n"
         "  --rotation TEXT   the rotation in the library's text form, e.g. \"axis-angle 1,1,1 80\",\n"
         "                    \"euler ZXZ 70,60,-20\", \"quat 0.766,0.371,0.371,0.371\" (degrees)\n"
         "  --sequence SEQ    Euler sequence of the gimbal pane, e.g. ZYX (intrinsic) or zyx\n"
         "  --keyframes FILE  keyframe set (JSON) for the animation traces on the sphere\n"
         "  --method M        interpolation shown (default: the file's, and all on the sphere)\n"
         "  --u U             playhead position in [0, keys-1]; the rotation is then the animated one\n"
         "  --size WxH        picture size in pixels (default 800x600); --scale multiplies it\n"
         "  --transparent     transparent background\n"
         "  --reference REF   compare with REF (missing: REF is written and the run fails);\n"
         "                    --threshold is the allowed fraction of different pixels (0.01)\n"
         "Classroom mode:\n"
         "  --lesson FILE     open the window full screen presenting the lesson FILE (Markdown\n"
         "                    steps, e.g. lessons/lecture.md); keys: PgDn/Right/Down/Space next,\n"
         "                    PgUp/Left/Up/Backspace previous, Home/End, N notes, Esc leaves\n"
         "  --step N          start at step N (1-based)\n"
         "  --export-lesson FILE --out DIR\n"
         "                    render every step (text and panes, no speaker notes) to\n"
         "                    DIR/step-01.png, step-02.png, ... without a window (needs an X\n"
         "                    display like --render); --size WxH, default 1920x1080\n";
}

GuiOptions parseGuiOptions(const std::vector<std::string>& args) {
  GuiOptions o;
  static const std::set<std::string> kPanes = {"aircraft", "gimbal", "axis", "sphere", "all"};
  static const std::set<std::string> kRenderOnly = {"--pane", "--size", "--scale", "--out", "--method",
                                                    "--u", "--transparent", "--reference", "--threshold"};
  static const std::set<std::string> kWindowOnly = {"--fresh"};
  std::vector<std::string> render_only_seen;
  std::vector<std::string> window_only_seen;
  std::string positional_file;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
      return args[++i];
    };
    if (kRenderOnly.count(a) != 0) render_only_seen.push_back(a);
    if (kWindowOnly.count(a) != 0) window_only_seen.push_back(a);
    if (a == "--help" || a == "-h") {
      o.help = true;
    } else if (a == "--version") {
      o.version = true;
    } else if (a == "--fresh") {
      o.fresh = true;
    } else if (a == "--render") {
      o.render = true;
    } else if (a == "--pane") {
      o.pane = value();
      if (kPanes.count(o.pane) == 0)
        throw UsageError("--pane '" + o.pane + "' is not one of aircraft, gimbal, axis, sphere, all");
    } else if (a == "--rotation") {
      o.rotation_text = value();
    } else if (a == "--sequence") {
      o.sequence = value();
    } else if (a == "--keyframes") {
      o.keyframes_path = value();
    } else if (a == "--method") {
      o.method = value();
    } else if (a == "--u") {
      o.playhead_u = parseDouble(value(), "--u");
    } else if (a == "--size") {
      parseSize(value(), o);
    } else if (a == "--scale") {
      o.scale = parseInt(value(), "--scale");
      if (o.scale != 1 && o.scale != 2 && o.scale != 4) throw UsageError("--scale must be 1, 2 or 4, got " + args[i]);
    } else if (a == "--transparent") {
      o.transparent = true;
    } else if (a == "--lesson") {
      o.lesson_path = value();
    } else if (a == "--step") {
      o.lesson_step = parseInt(value(), "--step");
    } else if (a == "--export-lesson") {
      o.export_lesson_path = value();
    } else if (a == "--out") {
      o.out_path = value();
    } else if (a == "--reference") {
      o.reference_path = value();
    } else if (a == "--threshold") {
      o.threshold = parseDouble(value(), "--threshold");
      if (o.threshold < 0.0 || o.threshold > 1.0) throw UsageError("--threshold must be a fraction in [0, 1]");
    } else if (!a.empty() && a.front() != '-') {
      // A file given as such (the desktop entry's %f, "Open with"): a lesson or a keyframe set,
      // told apart by the extension.
      if (!positional_file.empty())
        throw UsageError("one file at a time: got '" + positional_file + "' and '" + a + "'");
      positional_file = a;
    } else {
      throw UsageError("unknown argument '" + a + "' (see rotlab-gui --help)");
    }
  }
  if (o.help || o.version) return o;
  if (!positional_file.empty()) {
    std::string extension = std::filesystem::path(positional_file).extension().string();
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    std::optional<std::string>& slot = extension == ".md" ? o.lesson_path : o.keyframes_path;
    if (extension != ".md" && extension != ".json")
      throw UsageError("'" + positional_file + "': rotlab-gui opens a lesson (.md) or a keyframe set (.json)");
    if (slot) throw UsageError("'" + positional_file + "' and " + (extension == ".md" ? "--lesson" : "--keyframes") +
                               " both name a file to open");
    slot = positional_file;
  }
  if (o.export_lesson_path) {
    if (o.render || o.lesson_path) throw UsageError("--export-lesson cannot be combined with --render or --lesson");
    for (const std::string& flag : render_only_seen)
      if (flag != "--out" && flag != "--size") throw UsageError(flag + " is not for --export-lesson (only --out and --size)");
    if (o.rotation_text || o.sequence || o.keyframes_path || o.lesson_step)
      throw UsageError("--export-lesson takes only --out DIR and --size WxH (the lesson sets every step's state)");
    if (o.out_path.empty()) throw UsageError("--export-lesson needs --out DIR (the folder for step-01.png, ...)");
    if (!o.size_given) {
      o.width_px = kLessonExportWidthPx;
      o.height_px = kLessonExportHeightPx;
    }
    return o;
  }
  if (o.lesson_step && !o.lesson_path) throw UsageError("--step needs --lesson FILE");
  if (o.lesson_path) {
    if (o.render) throw UsageError("--lesson opens the window; it cannot be combined with --render");
    if (o.rotation_text || o.sequence || o.keyframes_path)
      throw UsageError("--lesson sets the rotation, sequence and keyframes itself; drop --rotation, --sequence, --keyframes");
    if (o.lesson_step && *o.lesson_step < 1)
      throw UsageError("--step " + std::to_string(*o.lesson_step) + " is out of range: steps are numbered from 1");
  }
  if (!o.render && !render_only_seen.empty())
    throw UsageError(render_only_seen.front() + " is only for --render (see rotlab-gui --help)");
  if (o.render && !window_only_seen.empty())
    throw UsageError(window_only_seen.front() + " is only for the window, not for --render (see rotlab-gui --help)");
  if (o.render) {
    if (o.out_path.empty()) throw UsageError("--render needs --out FILE.png");
    if (!o.rotation_text && !o.keyframes_path) throw UsageError("--render needs --rotation TEXT or --keyframes FILE");
    if (o.threshold >= 0.0 && !o.reference_path) throw UsageError("--threshold needs --reference");
  }
  return o;
}

}  // namespace rotlab::gui
