// rotlab: the command line. Everything happens in run(); this file only maps errors to
// messages and exit codes (see cli.hpp): every rotlab::Error to its exitCode().
#include "cli.hpp"
#include "output.hpp"

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  using namespace rotlab::cli;
  try {
    const int status = run(argc, argv);
    flushStdout();  // a full disk behind `> file` is an error, not a silent loss
    return status;
  } catch (const rotlab::Error& e) {
    std::fprintf(stderr, "rotlab: error: %s\n", e.what());
    return e.exitCode();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rotlab: internal error: %s\n", e.what());
    return kExitInternal;
  } catch (...) {
    std::fprintf(stderr, "rotlab: internal error\n");
    return kExitInternal;
  }
}
