// A real `rotlab serve` for tests: see serve_process.hpp.
#include "serve_process.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <regex>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace rotlab::serve_test {

const char* rotlabExecutable() { return ROTLAB_EXE; }

ServeProcess::ServeProcess(const std::vector<std::string>& args, bool add_port_zero, const std::string& executable) {
  std::vector<std::string> argv_text = {executable, "serve"};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  if (add_port_zero) {
    argv_text.push_back("--port");
    argv_text.push_back("0");
  }
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  int out[2], err[2];
  if (pipe2(out, O_CLOEXEC) != 0 || pipe2(err, O_CLOEXEC) != 0) return;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], 1);
  posix_spawn_file_actions_adddup2(&actions, err[1], 2);
  const int rc = posix_spawn(&pid, executable.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(out[1]);
  ::close(err[1]);
  stdout_fd_ = out[0];
  stderr_fd_ = err[0];
  if (rc != 0) {
    pid = -1;
    output = std::string("posix_spawn failed: ") + std::strerror(rc);
    return;
  }
  std::string text;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::count(text.begin(), text.end(), '\n') < 2 && std::chrono::steady_clock::now() < deadline) {
    pollfd fds[2] = {{stdout_fd_, POLLIN, 0}, {stderr_fd_, POLLIN, 0}};
    if (::poll(fds, 2, 100) <= 0) continue;
    char buffer[4096];
    if (fds[1].revents & (POLLIN | POLLHUP)) {
      const ssize_t n = ::read(stderr_fd_, buffer, sizeof buffer);
      if (n > 0) output.append(buffer, static_cast<std::size_t>(n));
    }
    if (fds[0].revents & (POLLIN | POLLHUP)) {
      const ssize_t n = ::read(stdout_fd_, buffer, sizeof buffer);
      if (n > 0) text.append(buffer, static_cast<std::size_t>(n));
      if (n == 0) break;  // the process closed stdout: it ended
    }
  }
  const auto first = text.find('\n');
  const auto second = first == std::string::npos ? std::string::npos : text.find('\n', first + 1);
  if (second == std::string::npos) {
    output = text + output;
    int status = 0;
    for (int i = 0; i < 100 && ::waitpid(pid, &status, WNOHANG) == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (::waitpid(pid, &status, WNOHANG) == 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
    }
    drain();
    if (WIFEXITED(status)) exit_status = WEXITSTATUS(status);
    pid = -1;
    return;
  }
  student_line = text.substr(0, first);
  teacher_line = text.substr(first + 1, second - first - 1);
  output = text.substr(second + 1) + output;
  static const std::regex student(R"(student: https?://(\[[^\]]+\]|[^:/]+):([0-9]+)/)");
  static const std::regex teacher(R"(teacher: https?://(\[[^\]]+\]|[^:/]+):([0-9]+)/teacher\?token=(\S+))");
  std::smatch s, t;
  if (std::regex_match(student_line, s, student) && std::regex_match(teacher_line, t, teacher)) {
    host = s[1];
    port = std::stoi(s[2]);
    teacher_token = t[3];
    started = true;
  }
}

void ServeProcess::drain() {
  for (int fd : {stdout_fd_, stderr_fd_}) {
    if (fd < 0) continue;
    ::fcntl(fd, F_SETFL, O_NONBLOCK);
    char buffer[4096];
    ssize_t n;
    while ((n = ::read(fd, buffer, sizeof buffer)) > 0) output.append(buffer, static_cast<std::size_t>(n));
  }
}

int ServeProcess::stop(int signal_number) {
  if (pid <= 0) return exit_status.value_or(-1);
  ::kill(pid, signal_number);
  int status = 0;
  pid_t done = 0;
  for (int i = 0; i < 600 && (done = ::waitpid(pid, &status, WNOHANG)) == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (done == 0) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    status = -1;
  }
  drain();
  pid = -1;
  if (status != -1 && WIFEXITED(status)) exit_status = WEXITSTATUS(status);
  return exit_status.value_or(-1);
}

ServeProcess::~ServeProcess() {
  stop();
  if (stdout_fd_ >= 0) ::close(stdout_fd_);
  if (stderr_fd_ >= 0) ::close(stderr_fd_);
}

}  // namespace rotlab::serve_test
