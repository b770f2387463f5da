// The connection loop of `rotlab serve`: see connection.hpp.
#include "connection.hpp"

#include <arpa/inet.h>
#include <cerrno>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>

namespace rotlab::serve {
namespace {

using Clock = std::chrono::steady_clock;

/// Waits up to `timeout` for `events` on `fd`: true when they came.
bool waitFor(int fd, short events, std::chrono::milliseconds timeout) {
  pollfd p{fd, events, 0};
  for (;;) {
    const int n = ::poll(&p, 1, static_cast<int>(std::max<std::chrono::milliseconds::rep>(0, timeout.count())));
    if (n < 0 && errno == EINTR) continue;
    return n > 0 && (p.revents & (events | POLLHUP | POLLERR)) != 0;
  }
}

void addressOf(const sockaddr_storage& address, std::string& ip, int& port) {
  char text[INET6_ADDRSTRLEN] = {};
  if (address.ss_family == AF_INET) {
    const auto& in = reinterpret_cast<const sockaddr_in&>(address);
    inet_ntop(AF_INET, &in.sin_addr, text, sizeof text);
    port = ntohs(in.sin_port);
  } else if (address.ss_family == AF_INET6) {
    const auto& in6 = reinterpret_cast<const sockaddr_in6&>(address);
    inet_ntop(AF_INET6, &in6.sin6_addr, text, sizeof text);
    port = ntohs(in6.sin6_port);
  }
  ip = text;
}

/// A socket as httplib's Stream: reads buffered (httplib reads request lines byte by byte),
/// each read bounded by the read timeout and by the deadline and the size of the current request.
class DeadlineStream : public httplib::Stream {
 public:
  DeadlineStream(int fd, std::chrono::milliseconds read_timeout, std::chrono::milliseconds write_timeout)
      : fd_(fd), read_timeout_(read_timeout), write_timeout_(write_timeout) {}
  void startRequest() {
    deadline_ = Clock::now() + kRequestDeadline;
    request_bytes_ = end_ - begin_;  // already buffered: the start of this request
  }
  bool hasBuffered() const { return begin_ < end_; }

  bool is_readable() const override { return hasBuffered() || waitFor(fd_, POLLIN, readWait()); }
  bool is_writable() const override { return waitFor(fd_, POLLOUT, write_timeout_); }
  ssize_t read(char* ptr, size_t size) override {
    if (!hasBuffered()) {
      if (request_bytes_ >= kRequestMaxBytes) return -1;
      if (!waitFor(fd_, POLLIN, readWait())) return -1;
      ssize_t n;
      do n = ::recv(fd_, buffer_.data(), buffer_.size(), 0);
      while (n < 0 && errno == EINTR);
      if (n <= 0) return n;
      request_bytes_ += static_cast<std::size_t>(n);
      begin_ = 0;
      end_ = static_cast<std::size_t>(n);
    }
    const std::size_t count = std::min(size, end_ - begin_);
    std::copy_n(buffer_.data() + begin_, count, ptr);
    begin_ += count;
    return static_cast<ssize_t>(count);
  }
  ssize_t write(const char* ptr, size_t size) override {
    if (!waitFor(fd_, POLLOUT, write_timeout_)) return -1;
    ssize_t n;
    do n = ::send(fd_, ptr, size, MSG_NOSIGNAL);
    while (n < 0 && errno == EINTR);
    return n;
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage address{};
    socklen_t length = sizeof address;
    if (::getpeername(fd_, reinterpret_cast<sockaddr*>(&address), &length) == 0) addressOf(address, ip, port);
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage address{};
    socklen_t length = sizeof address;
    if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&address), &length) == 0) addressOf(address, ip, port);
  }
  socket_t socket() const override { return fd_; }

 private:
  /// The read timeout, shortened to what is left of the request's deadline.
  std::chrono::milliseconds readWait() const {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline_ - Clock::now());
    return std::min(read_timeout_, left);
  }
  int fd_;
  std::chrono::milliseconds read_timeout_, write_timeout_;
  Clock::time_point deadline_ = Clock::now() + kRequestDeadline;
  std::array<char, 4096> buffer_{};
  std::size_t begin_ = 0, end_ = 0;
  std::size_t request_bytes_ = 0;  // received since the current request started
};

}  // namespace

void DeadlineServer::raiseBacklog() { ::listen(svr_sock_, SOMAXCONN); }

bool DeadlineServer::process_and_close_socket(socket_t sock) {
  using std::chrono::milliseconds;
  using std::chrono::seconds;
  const auto read_timeout = std::chrono::duration_cast<milliseconds>(seconds(read_timeout_sec_)) +
                            std::chrono::duration_cast<milliseconds>(std::chrono::microseconds(read_timeout_usec_));
  const auto write_timeout = std::chrono::duration_cast<milliseconds>(seconds(write_timeout_sec_)) +
                             std::chrono::duration_cast<milliseconds>(std::chrono::microseconds(write_timeout_usec_));
  DeadlineStream stream(sock, read_timeout, write_timeout);
  bool ok = false;
  for (std::size_t count = keep_alive_max_count_; count > 0 && svr_sock_ != INVALID_SOCKET; --count) {
    // Idle: wait for the next request in slices, so a stop ends the connection at once.
    const auto idle_until = Clock::now() + seconds(keep_alive_timeout_sec_);
    bool ready = stream.hasBuffered();
    while (!ready && svr_sock_ != INVALID_SOCKET && Clock::now() < idle_until) ready = waitFor(sock, POLLIN, milliseconds(100));
    if (!ready || svr_sock_ == INVALID_SOCKET) break;
    stream.startRequest();
    bool connection_closed = false;
    ok = process_request(stream, count == 1, connection_closed, nullptr);
    if (!ok || connection_closed) break;
  }
  ::shutdown(sock, SHUT_RDWR);
  ::close(sock);
  return ok;
}

}  // namespace rotlab::serve
