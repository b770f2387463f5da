// `rotlab gui ...`, `rotlab render ...` and `rotlab serve ...`: hand over to the programs built
// into (and installed in) the same folder as rotlab: rotlab-gui (Qt6/VTK) and rotlab-serve
// (cpp-httplib, SQLite, OpenSSL). rotlab itself links neither, so it starts in a few ms.
#include "cli.hpp"
#include "commands.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace rotlab::cli {
namespace {

// Replaces this process by `program` (beside rotlab) with `program_args`; returns only when
// that fails, with the message printed.
int handOver(const std::string& command, const char* what, const char* program, const char* how_to_build,
             std::vector<std::string> program_args) {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) {
    std::fprintf(stderr, "rotlab: error: cannot find rotlab's own folder to look for %s: %s\n", program,
                 error.message().c_str());
    return kExitBadInput;
  }
  const std::filesystem::path executable = self.parent_path() / program;
  if (::access(executable.c_str(), X_OK) != 0) {
    std::fprintf(stderr, "rotlab: error: `rotlab %s` needs the %s %s, which is not in %s (%s; %s is placed beside rotlab)\n",
                 command.c_str(), what, program, self.parent_path().c_str(), how_to_build, program);
    return kExitBadInput;
  }
  program_args.insert(program_args.begin(), executable.string());
  std::vector<char*> argv;
  for (auto& arg : program_args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  std::fflush(stdout);
  ::execv(executable.c_str(), argv.data());
  std::fprintf(stderr, "rotlab: error: could not start %s: %s\n", executable.c_str(), std::strerror(errno));
  return kExitBadInput;
}

}  // namespace

int handOverToGui(const std::vector<std::string>& args) {
  const std::string& verb = args.at(0);  // "gui" or "render"
  std::vector<std::string> gui_args;
  if (verb == "render") gui_args.emplace_back("--render");
  gui_args.insert(gui_args.end(), args.begin() + 1, args.end());
  return handOver(verb, "GUI program", "rotlab-gui", "build rotlab with -DROTLAB_BUILD_GUI=ON", std::move(gui_args));
}

int handOverToServe(const std::vector<std::string>& args) {
  return handOver(args.at(0), "classroom server", "rotlab-serve",
                  "it is built when libcpp-httplib-dev, libsqlite3-dev and libssl-dev are installed",
                  std::vector<std::string>(args.begin() + 1, args.end()));
}

}  // namespace rotlab::cli
