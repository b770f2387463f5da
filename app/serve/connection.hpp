#pragma once
// How `rotlab serve` reads a plain-HTTP connection: httplib's Server with its per-connection
// loop replaced. httplib's own loop cuts a client only when one recv() waits longer than the
// read timeout, so a client dripping one byte a second holds a worker thread for ever; here
// every request (line, headers and body) must also arrive within kRequestDeadline, idle
// keep-alive connections wait in short slices (a stop is seen at once), and nothing spins.
// TLS connections keep httplib's SSLServer loop (its per-read timeouts).

#include <httplib.h>

#include <chrono>
#include <cstddef>

namespace rotlab::serve {

inline constexpr std::chrono::seconds kRequestDeadline{10};
/// And it must fit in this many bytes (line, headers and body; the body alone is limited to
/// 64 KiB): a longer one is cut, so a connection never holds more than about this much.
inline constexpr std::size_t kRequestMaxBytes = 256 * 1024;

class DeadlineServer : public httplib::Server {
 public:
  /// Re-listens with the system's largest backlog: the packaged library listens with 5, which
  /// drops the SYNs of a class connecting at once (a 1 s retransmit each).
  void raiseBacklog();

 private:
  bool process_and_close_socket(socket_t sock) override;
};

}  // namespace rotlab::serve
