#pragma once
// What the load benchmark, the robustness tests and the kill -9 test share: a `rotlab serve`
// child process (started on --port 0, its two printed URLs read back) and a minimal HTTP/1.1
// client over a raw POSIX socket. Raw, so that a test can send exactly the bytes it wants
// (malformed request lines, unnormalized paths, one byte a second) and a benchmark client adds
// nothing but a write and a read per request.
#include <nlohmann/json.hpp>

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rotlab::serve_test {

/// The rotlab executable: $ROTLAB_CLI, else `rotlab` next to the running program, else
/// `fallback` (the build tree's, compiled in).
std::string rotlabExecutable(const std::string& fallback);

/// A fresh temporary directory, removed with its contents by the destructor.
class TempDir {
 public:
  explicit TempDir(const std::filesystem::path& parent = std::filesystem::temp_directory_path());
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// `rotlab serve --exercises FILE --db DB --port 0` as a child process. The constructor waits
/// (at most 15 s) for the `student:` and `teacher:` lines and throws std::runtime_error with
/// what the server printed when they do not come. The destructor kills a server still running.
class ServerProcess {
 public:
  ServerProcess(const std::string& exe, const std::filesystem::path& exercises, const std::filesystem::path& db,
                const std::vector<std::string>& extra_args = {});
  ~ServerProcess();
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  pid_t pid() const { return pid_; }
  int port() const { return port_; }
  const std::string& studentUrl() const { return student_url_; }
  const std::string& teacherUrl() const { return teacher_url_; }
  const std::string& teacherToken() const { return teacher_token_; }
  /// True while the process has not exited (reaps it when it has).
  bool running();
  /// SIGKILL and wait: a crash as far as the server can tell.
  void kill9();
  /// SIGTERM, then waits up to `timeout`; the exit status, or -1 (killed by a signal, or still
  /// running after the timeout: then it is killed).
  int terminate(std::chrono::milliseconds timeout = std::chrono::milliseconds(10000));
  /// The peak resident set (VmHWM of /proc/PID/status) in KiB; 0 once the process is gone.
  long peakRssKb() const;
  /// User + system CPU seconds so far (/proc/PID/stat).
  double cpuSeconds() const;
  /// What the server wrote to stderr so far (for failure messages).
  std::string stderrText() const;

 private:
  pid_t pid_ = -1;
  int exit_status_ = -1;
  int port_ = 0;
  std::string student_url_, teacher_url_, teacher_token_;
  std::filesystem::path stderr_path_;
};

struct HttpResponse {
  int status = 0;
  std::map<std::string, std::string> headers;  // names lower-cased
  std::string body;
  std::string header(const std::string& lower_name) const;
  /// The body as JSON; nullopt when it is not JSON.
  std::optional<nlohmann::json> json() const;
  /// A JSON object with a string member "error" (every error of the server).
  bool isJsonError() const;
};

/// One client connection to 127.0.0.1:port. Every operation has a deadline (`timeout`).
class HttpConnection {
 public:
  explicit HttpConnection(int port, std::chrono::milliseconds timeout = std::chrono::milliseconds(10000));
  ~HttpConnection();
  HttpConnection(const HttpConnection&) = delete;
  HttpConnection& operator=(const HttpConnection&) = delete;

  bool isOpen() const { return fd_ >= 0; }
  void close();
  /// Writes all of `bytes`; false when the peer closed or reset the connection.
  bool sendRaw(std::string_view bytes);
  /// Half-closes the sending side (the server sees end of input).
  void shutdownWrite();
  /// Reads one response (Content-Length or chunked body; to end of stream without either).
  /// nullopt on timeout, reset, or a close before a whole response.
  std::optional<HttpResponse> readResponse();
  /// A request on this connection (kept alive); reconnects first when the connection was
  /// closed. `token` non-empty adds `Authorization: Bearer token`; a body is sent as JSON.
  std::optional<HttpResponse> request(const std::string& method, const std::string& target, const std::string& body = "",
                                      const std::string& token = "",
                                      const std::vector<std::pair<std::string, std::string>>& extra_headers = {});
  /// True when the peer closes (end of stream or reset) within `wait`; data read meanwhile is dropped.
  bool closedByPeerWithin(std::chrono::milliseconds wait);
  /// How many times request() had to connect again (the server had closed the connection).
  int reconnects() const { return reconnects_; }

 private:
  bool connectNow();
  int port_;
  std::chrono::milliseconds timeout_;
  int fd_ = -1;
  int reconnects_ = -1;  // the first connect is not a reconnect
  bool close_after_response_ = false;
  std::string buffer_;   // bytes read past the previous response
};

/// The request bytes request() sends (for tests that send them slowly or in pieces).
std::string formatRequest(const std::string& method, const std::string& target, int port, const std::string& body,
                          const std::string& token, const std::vector<std::pair<std::string, std::string>>& extra_headers = {});

/// RFC 4180 CSV (quoted fields, doubled quotes, CRLF or LF) into rows of fields.
std::vector<std::vector<std::string>> parseCsv(std::string_view text);

/// The answer texts a test or benchmark sends for one exercise: the key's own text (right) and
/// a readable answer off by far more than the tolerance (wrong), both from the engine's key.
struct PlannedAnswers {
  std::string id;
  double points = 0;
  std::string right;
  std::string wrong;
  std::string wrong_mistake;  // the diagnosis id of the wrong answer, empty when none
};
/// For every exercise of the file, checked with the engine's own checker on this side (the
/// right one correct, the wrong one readable and wrong); throws std::runtime_error otherwise.
std::vector<PlannedAnswers> planAnswers(const std::filesystem::path& exercise_file);

}  // namespace rotlab::serve_test
