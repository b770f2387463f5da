#include "robust_support.hpp"

#include <rotlab/exercise/check.hpp>
#include <rotlab/exercise/io.hpp>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rotlab::serve_test {
namespace {

using Clock = std::chrono::steady_clock;

std::string readWholeFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return std::string(s);
}

int remainingMs(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left <= 0 ? 0 : static_cast<int>(left);
}

}  // namespace

bool processAlive(pid_t pid) {
  if (pid <= 0) return false;
  const std::string stat = readWholeFile("/proc/" + std::to_string(pid) + "/stat");
  const std::size_t paren = stat.rfind(')');  // the command name may hold spaces
  return paren != std::string::npos && paren + 2 < stat.size() && stat[paren + 2] != 'Z' && stat[paren + 2] != 'X';
}

long peakRssKb(pid_t pid) {
  if (pid <= 0) return 0;
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::atol(line.c_str() + 6);
  return 0;
}

double cpuSeconds(pid_t pid) {
  if (pid <= 0) return 0;
  const std::string stat = readWholeFile("/proc/" + std::to_string(pid) + "/stat");
  const std::size_t paren = stat.rfind(')');
  if (paren == std::string::npos) return 0;
  std::istringstream fields(stat.substr(paren + 2));
  std::string field;
  long utime = 0, stime = 0;
  for (int i = 3; fields >> field; ++i) {  // field 3 is the state; utime is 14, stime 15
    if (i == 14) utime = std::atol(field.c_str());
    if (i == 15) {
      stime = std::atol(field.c_str());
      break;
    }
  }
  return static_cast<double>(utime + stime) / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

// ---------------------------------------------------------------------------------------------

std::string HttpResponse::header(const std::string& lower_name) const {
  const auto it = headers.find(lower_name);
  return it == headers.end() ? std::string() : it->second;
}

std::optional<nlohmann::json> HttpResponse::json() const {
  nlohmann::json j = nlohmann::json::parse(body, nullptr, false);
  if (j.is_discarded()) return std::nullopt;
  return j;
}

bool HttpResponse::isJsonError() const {
  const auto j = json();
  return j && j->is_object() && j->contains("error") && (*j)["error"].is_string() && !(*j)["error"].get<std::string>().empty();
}

std::string formatRequest(const std::string& method, const std::string& target, int port, const std::string& body,
                          const std::string& token, const std::vector<std::pair<std::string, std::string>>& extra_headers) {
  std::string r = method + " " + target + " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) + "\r\n";
  if (!token.empty()) r += "Authorization: Bearer " + token + "\r\n";
  for (const auto& [name, value] : extra_headers) r += name + ": " + value + "\r\n";
  if (!body.empty() || method == "POST") r += "Content-Type: application/json\r\nContent-Length: " + std::to_string(body.size()) + "\r\n";
  return r + "\r\n" + body;
}

HttpConnection::HttpConnection(int port, std::chrono::milliseconds timeout) : port_(port), timeout_(timeout) { connectNow(); }

HttpConnection::~HttpConnection() { close(); }

void HttpConnection::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  buffer_.clear();
  close_after_response_ = false;
}

bool HttpConnection::connectNow() {
  close();
  ++reconnects_;
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd_ < 0) return false;
  const int one = 1;
  ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port_));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0) return true;
  if (errno != EINPROGRESS) {
    close();
    return false;
  }
  pollfd p{fd_, POLLOUT, 0};
  int error = 0;
  socklen_t length = sizeof error;
  if (::poll(&p, 1, static_cast<int>(timeout_.count())) != 1 || ::getsockopt(fd_, SOL_SOCKET, SO_ERROR, &error, &length) != 0 ||
      error != 0) {
    close();
    return false;
  }
  return true;
}

bool HttpConnection::sendRaw(std::string_view bytes) {
  if (fd_ < 0) return false;
  const auto deadline = Clock::now() + timeout_;
  while (!bytes.empty()) {
    const ssize_t sent = ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL);
    if (sent > 0) {
      bytes.remove_prefix(static_cast<std::size_t>(sent));
      continue;
    }
    if (sent < 0 && errno == EINTR) continue;
    if (sent < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      pollfd p{fd_, POLLOUT, 0};
      if (::poll(&p, 1, remainingMs(deadline)) <= 0) return false;
      continue;
    }
    return false;
  }
  return true;
}

void HttpConnection::shutdownWrite() {
  if (fd_ >= 0) ::shutdown(fd_, SHUT_WR);
}

std::optional<HttpResponse> HttpConnection::readResponse() {
  if (fd_ < 0) return std::nullopt;
  const auto deadline = Clock::now() + timeout_;
  bool at_end = false;
  // More bytes into buffer_; false on timeout or error; sets at_end on end of stream.
  const auto fill = [&]() -> bool {
    char chunk[16384];
    for (;;) {
      const ssize_t got = ::recv(fd_, chunk, sizeof chunk, 0);
      if (got > 0) {
        buffer_.append(chunk, static_cast<std::size_t>(got));
        return true;
      }
      if (got == 0) {
        at_end = true;
        return false;
      }
      if (errno == EINTR) continue;
      if (errno != EAGAIN && errno != EWOULDBLOCK) return false;
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, remainingMs(deadline)) <= 0) return false;
    }
  };
  std::size_t head_end;
  while ((head_end = buffer_.find("\r\n\r\n")) == std::string::npos)
    if (!fill()) {
      close();
      return std::nullopt;
    }
  HttpResponse response;
  std::istringstream head(buffer_.substr(0, head_end));
  std::string line;
  std::getline(head, line);
  if (line.rfind("HTTP/1.", 0) != 0 || line.size() < 12) {
    close();
    return std::nullopt;
  }
  const bool http10 = line.rfind("HTTP/1.0", 0) == 0;
  response.status = std::atoi(line.c_str() + 9);
  while (std::getline(head, line)) {
    const std::size_t colon = line.find(':');
    if (colon != std::string::npos) response.headers[lower(trim(line.substr(0, colon)))] = trim(line.substr(colon + 1));
  }
  buffer_.erase(0, head_end + 4);
  const std::string connection = lower(response.header("connection"));
  close_after_response_ = connection == "close" || (http10 && connection != "keep-alive");
  const bool no_body = response.status == 204 || response.status == 304 || (response.status >= 100 && response.status < 200);
  if (lower(response.header("transfer-encoding")).find("chunked") != std::string::npos) {
    for (;;) {
      std::size_t line_end;
      while ((line_end = buffer_.find("\r\n")) == std::string::npos)
        if (!fill()) return close(), std::nullopt;
      const std::size_t size = std::strtoul(buffer_.c_str(), nullptr, 16);
      while (buffer_.size() < line_end + 2 + size + 2)
        if (!fill()) return close(), std::nullopt;
      response.body.append(buffer_, line_end + 2, size);
      buffer_.erase(0, line_end + 2 + size + 2);
      if (size == 0) break;  // (no trailers from this server)
    }
  } else if (const std::string length = response.header("content-length"); !length.empty() || no_body) {
    const std::size_t size = no_body ? 0 : std::strtoul(length.c_str(), nullptr, 10);
    while (buffer_.size() < size)
      if (!fill()) return close(), std::nullopt;
    response.body = buffer_.substr(0, size);
    buffer_.erase(0, size);
  } else {
    while (fill()) {
    }
    if (!at_end) return close(), std::nullopt;
    response.body = std::move(buffer_);
    buffer_.clear();
    close_after_response_ = true;
  }
  if (close_after_response_) close();
  return response;
}

std::optional<HttpResponse> HttpConnection::request(const std::string& method, const std::string& target, const std::string& body,
                                                    const std::string& token,
                                                    const std::vector<std::pair<std::string, std::string>>& extra_headers) {
  const std::string bytes = formatRequest(method, target, port_, body, token, extra_headers);
  for (int attempt = 0; attempt < 2; ++attempt) {
    bool fresh = false;
    if (fd_ < 0) {
      if (!connectNow()) return std::nullopt;
      fresh = true;
    }
    // A kept-alive connection the server closed while idle shows as readable at end of stream.
    if (!fresh) {
      pollfd p{fd_, POLLIN, 0};
      char probe;
      if (::poll(&p, 1, 0) == 1 && buffer_.empty() && ::recv(fd_, &probe, 1, MSG_PEEK) <= 0) {
        close();
        continue;
      }
    }
    if (sendRaw(bytes)) {
      if (auto response = readResponse()) return response;
    }
    close();
    if (fresh) return std::nullopt;  // only a reused connection is worth one more try
  }
  return std::nullopt;
}

bool HttpConnection::closedByPeerWithin(std::chrono::milliseconds wait) {
  if (fd_ < 0) return true;
  const auto deadline = Clock::now() + wait;
  char chunk[4096];
  for (;;) {
    const ssize_t got = ::recv(fd_, chunk, sizeof chunk, 0);
    if (got == 0 || (got < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
      close();
      return true;
    }
    if (got > 0) continue;
    pollfd p{fd_, POLLIN, 0};
    if (remainingMs(deadline) == 0 || ::poll(&p, 1, remainingMs(deadline)) == 0) return false;
  }
}

// ---------------------------------------------------------------------------------------------

std::vector<std::vector<std::string>> parseCsv(std::string_view text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false, any = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') field += '"', ++i;
      else if (c == '"') quoted = false;
      else field += c;
    } else if (c == '"') {
      quoted = any = true;
    } else if (c == ',') {
      row.push_back(std::move(field)), field.clear(), any = true;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      if (any || !field.empty()) row.push_back(std::move(field)), rows.push_back(std::move(row));
      row.clear(), field.clear(), any = false;
    } else {
      field += c, any = true;
    }
  }
  if (any || !field.empty()) row.push_back(std::move(field)), rows.push_back(std::move(row));
  return rows;
}

namespace {

std::string numbers(const std::vector<double>& values) {
  std::string s;
  for (double v : values) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, v).ptr;
    s += (s.empty() ? "" : ",") + std::string(text, end);
  }
  return s;
}

// Readable answers far from the key, in the shape the exercise asks for; the first one the
// engine's checker reads and calls wrong is used.
std::vector<std::string> wrongCandidates(const exercise::Key& key) {
  using exercise::AnswerShape;
  std::vector<double> v = key.values;
  std::vector<std::string> out;
  const auto shifted = [&](std::size_t i, double by) {
    std::vector<double> w = v;
    if (i < w.size()) w[i] += by;
    return w;
  };
  switch (key.shape) {
    case AnswerShape::Angles: out = {numbers(shifted(0, 40)), numbers(shifted(1, 40))}; break;
    case AnswerShape::Matrix: {
      std::vector<double> t = v;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) t[static_cast<std::size_t>(3 * r + c)] = v[static_cast<std::size_t>(3 * c + r)];
      out = {numbers(t), numbers(shifted(0, 0.5))};
      break;
    }
    case AnswerShape::Quaternion:
    case AnswerShape::Rotation: {
      const std::string prefix = key.shape == AnswerShape::Rotation ? "quat " : "";
      out = {prefix + numbers({v[0], -v[1], -v[2], -v[3]}), prefix + numbers(shifted(0, 0.5)), prefix + numbers(shifted(1, 0.5))};
      break;
    }
    case AnswerShape::Scalar:
    case AnswerShape::Vector: out = {numbers(shifted(0, 1.5)), numbers(shifted(1, 1.5))}; break;
    case AnswerShape::Basis: {
      std::vector<double> swapped(v.begin() + 3, v.end());
      swapped.insert(swapped.end(), v.begin(), v.begin() + 3);
      out = {numbers(swapped), numbers(shifted(0, 1.5))};
      break;
    }
    case AnswerShape::Classification:
      for (const char* word : {"rotation", "reflection", "not-orthogonal"})
        if (key.text != word) out.emplace_back(word);
      break;
  }
  return out;
}

}  // namespace

std::vector<PlannedAnswers> planAnswers(const std::filesystem::path& exercise_file) {
  const exercise::ExerciseFile file = exercise::loadExerciseFile(exercise_file);
  std::vector<PlannedAnswers> plan;
  for (const exercise::Exercise& e : file.exercises) {
    const exercise::Key key = exercise::solve(e);
    PlannedAnswers p{e.id, e.points, key.text, "", ""};
    if (!exercise::check(e, key, p.right).correct) throw std::runtime_error(e.id + ": the key's own text is not correct: " + key.text);
    for (const std::string& candidate : wrongCandidates(key)) {
      try {
        const exercise::Verdict verdict = exercise::check(e, key, candidate);
        if (verdict.correct) continue;
        p.wrong = candidate;
        if (verdict.diagnosis) p.wrong_mistake = exercise::info(verdict.diagnosis->mistake).id;
        break;
      } catch (const exercise::AnswerError&) {
      }
    }
    if (p.wrong.empty()) throw std::runtime_error(e.id + ": no readable wrong answer found");
    plan.push_back(std::move(p));
  }
  return plan;
}

}  // namespace rotlab::serve_test
