// Files the CLI writes when the disk says no (no lost work): an exercise sheet with
// its key and a grade report, written (1) under a file size limit (RLIMIT_FSIZE: writes fail
// with EFBIG; always possible), (2) onto a full 64 KiB tmpfs, (3) onto a read-only mount, (4)
// into a folder that does not exist. Every time: exit status 1 (an IoError: the system refused,
// not the user's input), a message naming the path,
// the previous file at that path byte for byte as it was, and no temporary file left behind.
// The tmpfs cases run in a private mount namespace (as root, or as a user through a user
// namespace); where that is not allowed they are skipped, saying why.
#include "run_rotlab.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sched.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using rotlab_cli_test::Outcome;
using rotlab_cli_test::TempDir;

const std::string kExamples = ROTLAB_SOURCE_DIR "/examples/exercises";

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeFile(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << content;
}

std::vector<std::string> entries(const std::string& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string drain(int fd) {
  std::string s;
  char buf[4096];
  ssize_t n;
  while ((n = ::read(fd, buf, sizeof buf)) > 0) s.append(buf, static_cast<std::size_t>(n));
  return s;
}

/// In a forked child: replaces it by rotlab with `args` (exit 127 when that fails).
[[noreturn]] void execRotlab(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  std::string exe = ROTLAB_EXE;
  argv.push_back(exe.data());
  std::vector<std::string> copy = args;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::execv(exe.c_str(), argv.data());
  ::_exit(127);
}

/// Runs rotlab with a file size limit (bytes; < 0: none). SIGXFSZ is ignored in the child, as
/// a shell's `ulimit -f` user would see it: the write fails with EFBIG instead of a kill.
Outcome runLimited(const std::vector<std::string>& args, long long fsize_limit_bytes) {
  int out_pipe[2], err_pipe[2];
  if (::pipe(out_pipe) != 0 || ::pipe(err_pipe) != 0) return {};
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(out_pipe[1], 1);
    ::dup2(err_pipe[1], 2);
    ::close(out_pipe[0]);
    ::close(err_pipe[0]);
    ::signal(SIGXFSZ, SIG_IGN);
    if (fsize_limit_bytes >= 0) {
      const rlimit limit{static_cast<rlim_t>(fsize_limit_bytes), static_cast<rlim_t>(fsize_limit_bytes)};
      ::setrlimit(RLIMIT_FSIZE, &limit);
    }
    execRotlab(args);
  }
  ::close(out_pipe[1]);
  ::close(err_pipe[1]);
  Outcome o;
  // Outputs are small: reading stdout to the end, then stderr, cannot block the child.
  o.out = drain(out_pipe[0]);
  o.err = drain(err_pipe[0]);
  ::close(out_pipe[0]);
  ::close(err_pipe[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return o;
}

// The writing commands, each given its output paths inside `dir`.
struct WritingCommand {
  std::string name;
  std::vector<std::string> outputs;  // file names
  std::vector<std::string> (*args)(const std::string& dir);
};

std::vector<std::string> sheetArgs(const std::string& dir) {
  return {"exercise", "sheet", "--count", "8", "--seed", "3", "--out", dir + "/sheet.md", "--key", dir + "/key.json"};
}
std::vector<std::string> htmlSheetArgs(const std::string& dir) {
  return {"exercise", "sheet", "--count", "4", "--seed", "9", "--solutions", "--out", dir + "/sheet.html"};
}
std::vector<std::string> gradeArgs(const std::string& dir) {
  return {"grade", "--exercises", kExamples + "/lecture.json", "--answers", kExamples + "/class-answers.csv",
          "--out", dir + "/report.html", "--out", dir + "/report.csv", "--out", dir + "/report.json"};
}

const WritingCommand kCommands[] = {
    {"exercise sheet + key", {"sheet.md", "key.json"}, sheetArgs},
    {"exercise sheet (HTML)", {"sheet.html"}, htmlSheetArgs},
    {"grade reports", {"report.html", "report.csv", "report.json"}, gradeArgs},
};

/// Puts "previous <name>" into each output, runs, and checks the failure left all as it was.
void expectCleanFailure(const WritingCommand& c, const std::string& dir, const std::function<Outcome()>& run,
                        const std::string& reason_word) {
  SCOPED_TRACE(c.name + " in " + dir);
  for (const auto& name : c.outputs) writeFile(dir + "/" + name, "previous " + name + "\n");
  const std::vector<std::string> before = entries(dir);
  const Outcome o = run();
  EXPECT_EQ(o.exit_code, 1) << "a write failure is an IoError (exit 1): " << o.out << o.err;
  // The message names one of the outputs (the one that failed) and the system's reason.
  bool named = false;
  for (const auto& name : c.outputs) named = named || o.err.find(dir + "/" + name) != std::string::npos;
  EXPECT_TRUE(named) << o.err;
  if (!reason_word.empty()) {
    EXPECT_NE(o.err.find(reason_word), std::string::npos) << o.err;
  }
  EXPECT_EQ(o.err.find("internal error"), std::string::npos) << o.err;
  for (const auto& name : c.outputs) EXPECT_EQ(readFile(dir + "/" + name), "previous " + name + "\n") << name;
  EXPECT_EQ(entries(dir), before) << "a temporary file was left behind";
}

TEST(WriteFailure, UnderAFileSizeLimitTheOldFilesStayWhole) {
  for (const WritingCommand& c : kCommands) {
    TempDir dir;
    // First without a limit: the command works and writes more than the limit below.
    const Outcome ok = runLimited(c.args(dir.path()), -1);
    ASSERT_EQ(ok.exit_code, 0) << c.name << ": " << ok.err;
    for (const auto& name : c.outputs) ASSERT_GT(fs::file_size(dir.path() + "/" + name), 200u) << name;
    expectCleanFailure(c, dir.path(), [&] { return runLimited(c.args(dir.path()), 200); }, "File too large");
  }
}

TEST(WriteFailure, IntoAMissingFolderTheMessageNamesIt) {
  TempDir dir;
  const std::string missing = dir.path() + "/no such folder";
  for (const WritingCommand& c : kCommands) {
    const Outcome o = runLimited(c.args(missing), -1);
    EXPECT_EQ(o.exit_code, 1) << c.name << ": " << o.err;
    EXPECT_NE(o.err.find(missing), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("does not exist"), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(missing));
  }
}

// A private mount namespace for this test process (each test runs in its own process under
// CTest): as root directly, otherwise inside a new user namespace. Returns "" or why not.
std::string enterPrivateMountNamespace() {
  static std::string result = [] () -> std::string {
    if (::geteuid() == 0) {
      if (::unshare(CLONE_NEWNS) != 0) return std::string("unshare(CLONE_NEWNS): ") + std::strerror(errno);
    } else {
      const uid_t uid = ::geteuid();
      const gid_t gid = ::getegid();
      if (::unshare(CLONE_NEWUSER | CLONE_NEWNS) != 0)
        return std::string("unshare(CLONE_NEWUSER | CLONE_NEWNS): ") + std::strerror(errno);
      auto put = [](const char* file, const std::string& text) {
        const int fd = ::open(file, O_WRONLY);
        if (fd < 0) return false;
        const bool ok = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
        ::close(fd);
        return ok;
      };
      put("/proc/self/setgroups", "deny");
      if (!put("/proc/self/uid_map", std::to_string(uid) + " " + std::to_string(uid) + " 1\n") ||
          !put("/proc/self/gid_map", std::to_string(gid) + " " + std::to_string(gid) + " 1\n"))
        return "cannot write the user namespace's id maps";
    }
    if (::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0)
      return std::string("making / private: ") + std::strerror(errno);
    return "";
  }();
  return result;
}

std::string mountTinyTmpfs(const std::string& dir) {
  if (std::string why = enterPrivateMountNamespace(); !why.empty()) return why;
  if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=64k") != 0)
    return std::string("mount -t tmpfs -o size=64k: ") + std::strerror(errno);
  return "";
}

TEST(WriteFailure, OnAFullTmpfsTheOldFilesStayWhole) {
  for (const WritingCommand& c : kCommands) {
    TempDir dir;
    if (std::string why = mountTinyTmpfs(dir.path()); !why.empty()) GTEST_SKIP() << "no tmpfs: " << why;
    for (const auto& name : c.outputs) writeFile(dir.path() + "/" + name, "previous " + name + "\n");
    // Fill the disk: a filler file grows until the tmpfs has no page left.
    {
      const int fd = ::open((dir.path() + "/filler").c_str(), O_WRONLY | O_CREAT, 0644);
      ASSERT_GE(fd, 0);
      const std::string block(1024, 'x');
      while (::write(fd, block.data(), block.size()) > 0) {
      }
      ::close(fd);
    }
    expectCleanFailure(c, dir.path(), [&] { return runLimited(c.args(dir.path()), -1); }, "No space left on device");
    ::umount2(dir.path().c_str(), MNT_DETACH);
  }
}

TEST(WriteFailure, OnAReadOnlyMountTheOldFilesStayWhole) {
  for (const WritingCommand& c : kCommands) {
    TempDir dir;
    if (std::string why = mountTinyTmpfs(dir.path()); !why.empty()) GTEST_SKIP() << "no tmpfs: " << why;
    for (const auto& name : c.outputs) writeFile(dir.path() + "/" + name, "previous " + name + "\n");
    ASSERT_EQ(::mount(nullptr, dir.path().c_str(), nullptr, MS_REMOUNT | MS_RDONLY, nullptr), 0) << std::strerror(errno);
    expectCleanFailure(c, dir.path(), [&] { return runLimited(c.args(dir.path()), -1); }, "Read-only file system");
    ::umount2(dir.path().c_str(), MNT_DETACH);
  }
}

TEST(WriteFailure, InAFolderWithoutWritePermission) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores folder permissions (the read-only mount test covers it)";
  TempDir dir;
  for (const WritingCommand& c : kCommands) {
    for (const auto& name : c.outputs) writeFile(dir.path() + "/" + name, "previous " + name + "\n");
    fs::permissions(dir.path(), fs::perms::owner_read | fs::perms::owner_exec);
    expectCleanFailure(c, dir.path(), [&] { return runLimited(c.args(dir.path()), -1); }, "Permission denied");
    fs::permissions(dir.path(), fs::perms::owner_all);
  }
}

// Standard output onto a full device (/dev/full: every write fails with ENOSPC): the output
// cannot be lost silently, so the command ends with exit status 1 naming the reason.
TEST(WriteFailure, StandardOutputOnAFullDevice) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  for (const std::vector<std::string>& args : {std::vector<std::string>{"convert", "--text", "identity"},
                                               std::vector<std::string>{"random", "--seed", "1", "--count", "3"}}) {
    SCOPED_TRACE(args[0]);
    TempDir dir;
    const std::string err_path = dir.path() + "/stderr.txt";
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const int full = ::open("/dev/full", O_WRONLY);
      const int err = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (full < 0 || err < 0) ::_exit(126);
      ::dup2(full, 1);
      ::dup2(err, 2);
      execRotlab(args);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
    EXPECT_EQ(WEXITSTATUS(status), 1);
    const std::string err = readFile(err_path);
    EXPECT_NE(err.find("cannot write to standard output: No space left on device"), std::string::npos) << err;
  }
}

// A batch file that cannot be read is the system's refusal too (not bad input, which is exit 2:
// convert_test.cpp): exit 1, one line naming the path and the reason, nothing on stdout.
TEST(WriteFailure, UnreadableBatchFileIsExitOne) {
  TempDir dir;
  const std::string missing = dir.path() + "/no-such-file.txt";
  const Outcome o = runLimited({"convert", "--batch", missing}, -1);
  EXPECT_EQ(o.exit_code, 1) << o.err;
  EXPECT_NE(o.err.find(missing), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("No such file or directory"), std::string::npos) << o.err;
  EXPECT_EQ(o.err.rfind("rotlab: error: ", 0), 0u) << o.err;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  EXPECT_TRUE(o.out.empty()) << o.out;
}

}  // namespace
