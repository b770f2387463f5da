// `rotlab gui ...` and `rotlab render ...`: hand over to the GUI executable rotlab-gui, which
// is built into (and installed in) the same folder as rotlab.
#include "cli.hpp"
#include "commands.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace rotlab::cli {

int handOverToGui(const std::vector<std::string>& args) {
  const std::string& verb = args.at(0);  // "gui" or "render"
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) {
    std::fprintf(stderr, "rotlab: error: cannot find rotlab's own folder to look for rotlab-gui: %s\n",
                 error.message().c_str());
    return kExitBadInput;
  }
  const std::filesystem::path gui = self.parent_path() / "rotlab-gui";
  if (::access(gui.c_str(), X_OK) != 0) {
    std::fprintf(stderr,
                 "rotlab: error: `rotlab %s` needs the GUI program rotlab-gui, which is not in %s "
                 "(build rotlab with -DROTLAB_BUILD_GUI=ON; rotlab-gui is placed beside rotlab)\n",
                 verb.c_str(), self.parent_path().c_str());
    return kExitBadInput;
  }
  std::vector<std::string> gui_args{gui.string()};
  if (verb == "render") gui_args.emplace_back("--render");
  gui_args.insert(gui_args.end(), args.begin() + 1, args.end());
  std::vector<char*> argv;
  for (auto& arg : gui_args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  std::fflush(stdout);
  ::execv(gui.c_str(), argv.data());
  std::fprintf(stderr, "rotlab: error: could not start %s: %s\n", gui.c_str(), std::strerror(errno));
  return kExitBadInput;
}

}  // namespace rotlab::cli
