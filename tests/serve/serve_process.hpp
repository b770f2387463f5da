#pragma once
// A real `rotlab serve` for tests: started with posix_spawn on a free port (--port 0), its two
// printed lines read (student: / teacher: URLs), stopped with SIGTERM and its exit status
// returned. Shared by the contract tests and the robustness/load tests of tests/serve.

#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

namespace rotlab::serve_test {

struct ServeProcess {
  /// Runs `rotlab serve ARGS... --port 0` (ARGS without --port) and waits up to 20 s for both
  /// lines. On failure (the process exited, or no lines), `started` is false, `exit_status`
  /// holds its exit code when it exited, and `output` what it printed on stdout and stderr.
  /// `executable` is the rotlab to run (default: the one of this build).
  explicit ServeProcess(const std::vector<std::string>& args, bool add_port_zero = true,
                        const std::string& executable = ROTLAB_EXE);
  ~ServeProcess();  // SIGTERM and wait, when still running
  ServeProcess(const ServeProcess&) = delete;
  ServeProcess& operator=(const ServeProcess&) = delete;

  /// SIGTERM (or `signal_number`), then waits up to 30 s; the exit code, or -1 when it was
  /// killed by a signal or did not end (then it is killed).
  int stop(int signal_number = 15);

  bool started = false;
  std::optional<int> exit_status;
  std::string student_line, teacher_line;  // as printed, without the newline
  std::string host;                        // from the student URL
  int port = 0;
  std::string teacher_token;
  std::string output;  // stdout after the two lines and all of stderr, read so far

  pid_t pid = -1;

 private:
  int stdout_fd_ = -1;
  int stderr_fd_ = -1;
  void drain();
};

/// The path of the rotlab executable under test (ROTLAB_EXE).
const char* rotlabExecutable();

}  // namespace rotlab::serve_test
