// rotlab: the command line. Everything happens in run(); this file only maps errors to
// messages and exit codes (see cli.hpp).
#include "cli.hpp"

#include <rotlab/types.hpp>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  using namespace rotlab::cli;
  try {
    return run(argc, argv);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "rotlab: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const rotlab::InputError& e) {
    std::fprintf(stderr, "rotlab: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rotlab: internal error: %s\n", e.what());
    return kExitInternal;
  } catch (...) {
    std::fprintf(stderr, "rotlab: internal error\n");
    return kExitInternal;
  }
}
