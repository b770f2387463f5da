#pragma once
// The command line of rotlab-gui (also reached as `rotlab gui ...` and `rotlab render ...`).
//
//   rotlab-gui [--rotation TEXT] [--sequence SEQ] [--keyframes FILE]      the window
//   rotlab-gui --render --out FILE.png [--pane aircraft|gimbal|axis|sphere|all]
//              [--rotation TEXT] [--keyframes FILE] [--sequence SEQ] [--size WxH] [--scale 1|2|4]
//              [--method slerp|nlerp|euler-lerp|matrix-lerp|squad|all] [--u U] [--transparent]
//              [--reference REF.png [--threshold FRACTION]]
//
// Bad arguments throw UsageError naming the argument; main() prints it and exits with 2.

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotlab::gui {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct GuiOptions {
  bool help = false;
  bool version = false;
  bool render = false;
  std::string pane = "all";                   // aircraft | gimbal | axis | sphere | all
  std::optional<std::string> rotation_text;   // the library's text form
  std::optional<std::string> sequence;        // Euler sequence name
  std::optional<std::string> keyframes_path;
  std::optional<std::string> method;          // a method keyword or "all"
  std::optional<double> playhead_u;
  int width_px = 800;
  int height_px = 600;
  int scale = 1;
  bool transparent = false;
  std::string out_path;
  std::optional<std::string> reference_path;
  double threshold = -1.0;  // < 0: the default of image_compare.hpp
};

GuiOptions parseGuiOptions(const std::vector<std::string>& args);
std::string guiUsage();

}  // namespace rotlab::gui
