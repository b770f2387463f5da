// rotlab: the command line. Everything happens in run(); main() only maps errors to messages
// and exit codes (runReportingErrors: every rotlab::Error to its exitCode()).
#include "cli.hpp"
#include "output.hpp"

int main(int argc, char** argv) {
  using namespace rotlab::cli;
  return runReportingErrors([&] {
    const int status = run(argc, argv);
    flushStdout();  // a full disk behind `> file` is an error, not a silent loss
    return status;
  });
}
