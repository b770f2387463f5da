#pragma once
// What the load benchmark, the robustness tests and the kill -9 test add to serve_process.hpp
// (the server as a child process): a minimal HTTP/1.1 client over a raw POSIX socket, so that a
// test can send exactly the bytes it wants (malformed request lines, unnormalised paths, one
// byte a second) and a benchmark client adds nothing but a write and a read per request; the
// answers made from an exercise file's key; the server's resources from /proc.
#include "serve_process.hpp"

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

/// What /proc tells about a running process: alive (not a zombie), its peak resident set
/// (VmHWM, KiB; 0 when gone) and its user + system CPU seconds so far.
bool processAlive(pid_t pid);
long peakRssKb(pid_t pid);
double cpuSeconds(pid_t pid);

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
