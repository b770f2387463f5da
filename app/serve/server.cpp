// `rotlab serve`: start, print the URLs, serve, stop on a signal. See server.hpp.
#include "server.hpp"

#include "classroom.hpp"
#include "connection.hpp"
#include "routes.hpp"
#include "store.hpp"

#include <rotlab/error.hpp>
#include <rotlab/support/files.hpp>

#include <httplib.h>

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <pthread.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>
#include <thread>

namespace rotlab::serve {
namespace {

/// httplib's TLS server with the listen backlog raised (see DeadlineServer::raiseBacklog).
class TlsServer : public httplib::SSLServer {
 public:
  using httplib::SSLServer::SSLServer;
  void raiseBacklog() { ::listen(svr_sock_, SOMAXCONN); }
};

/// A thread waiting for SIGINT/SIGTERM (blocked in every other thread) that stops the server.
class SignalWatcher {
 public:
  explicit SignalWatcher(httplib::Server& server) : server_(server), thread_([this] { run(); }) {}
  ~SignalWatcher() {
    listening_done_ = true;
    if (!signalled_) pthread_kill(thread_.native_handle(), SIGTERM);  // wakes sigwait
    thread_.join();
  }
  SignalWatcher(const SignalWatcher&) = delete;
  SignalWatcher& operator=(const SignalWatcher&) = delete;

 private:
  void run() {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    int signal_number = 0;
    sigwait(&set, &signal_number);
    if (listening_done_) return;
    signalled_ = true;
    // stop() does nothing before listen has started: repeat until the listen loop returned.
    while (!listening_done_) {
      server_.stop();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  httplib::Server& server_;
  std::atomic<bool> listening_done_{false};
  std::atomic<bool> signalled_{false};
  std::thread thread_;
};

void blockStopSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::signal(SIGPIPE, SIG_IGN);  // a client gone mid-response is an error return, not a kill
}

}  // namespace

namespace {

/// The local address the kernel picks for the default route (an unconnected UDP socket
/// "connected" to a documentation address: no packet is sent), or "" without such a route.
std::string defaultRouteAddress(int family) {
  const int fd = ::socket(family, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return {};
  sockaddr_storage to{};
  socklen_t to_len = 0;
  if (family == AF_INET) {
    auto* in = reinterpret_cast<sockaddr_in*>(&to);
    in->sin_family = AF_INET;
    in->sin_port = htons(9);
    inet_pton(AF_INET, "192.0.2.1", &in->sin_addr);  // TEST-NET-1
    to_len = sizeof(sockaddr_in);
  } else {
    auto* in6 = reinterpret_cast<sockaddr_in6*>(&to);
    in6->sin6_family = AF_INET6;
    in6->sin6_port = htons(9);
    inet_pton(AF_INET6, "2001:db8::1", &in6->sin6_addr);  // the documentation prefix
    to_len = sizeof(sockaddr_in6);
  }
  std::string found;
  sockaddr_storage local{};
  socklen_t local_len = sizeof local;
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&to), to_len) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&local), &local_len) == 0) {
    char text[INET6_ADDRSTRLEN] = {};
    const void* address = family == AF_INET ? static_cast<const void*>(&reinterpret_cast<const sockaddr_in*>(&local)->sin_addr)
                                            : static_cast<const void*>(&reinterpret_cast<const sockaddr_in6*>(&local)->sin6_addr);
    if (inet_ntop(family, address, text, sizeof text) != nullptr) found = text;
  }
  ::close(fd);
  return found;
}

}  // namespace

std::string printedHost(const std::string& bind) {
  const bool any4 = bind == "0.0.0.0";
  const bool any6 = bind == "::" || bind == "[::]";
  if (!any4 && !any6) return bind.find(':') != std::string::npos && bind.front() != '[' ? "[" + bind + "]" : bind;
  // The address of the default route is the one students' devices reach (not a docker0 or VPN
  // interface that happens to come first); without a default route, the first interface up.
  if (any6) {
    if (const std::string routed = defaultRouteAddress(AF_INET6); !routed.empty()) return "[" + routed + "]";
  }
  if (const std::string routed = defaultRouteAddress(AF_INET); !routed.empty()) return routed;
  std::string found4, found6;
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) == 0) {
    for (const ifaddrs* a = list; a; a = a->ifa_next) {
      if (!a->ifa_addr || !(a->ifa_flags & IFF_UP) || (a->ifa_flags & IFF_LOOPBACK)) continue;
      char text[INET6_ADDRSTRLEN] = {};
      if (a->ifa_addr->sa_family == AF_INET && found4.empty()) {
        inet_ntop(AF_INET, &reinterpret_cast<const sockaddr_in*>(a->ifa_addr)->sin_addr, text, sizeof text);
        found4 = text;
      } else if (a->ifa_addr->sa_family == AF_INET6 && found6.empty()) {
        const auto* in6 = reinterpret_cast<const sockaddr_in6*>(a->ifa_addr);
        if (IN6_IS_ADDR_LINKLOCAL(&in6->sin6_addr)) continue;  // needs a zone id in a URL
        inet_ntop(AF_INET6, &in6->sin6_addr, text, sizeof text);
        found6 = text;
      }
    }
    freeifaddrs(list);
  }
  if (any6 && !found6.empty()) return "[" + found6 + "]";
  if (!found4.empty()) return found4;
  return any6 ? "[::1]" : "127.0.0.1";
}

std::string bindAddressProblem(const std::string& bind) {
  std::string address = bind;
  if (address.size() > 2 && address.front() == '[' && address.back() == ']') address = address.substr(1, address.size() - 2);
  // An IPv6 link-local address names its interface after a % (fe80::1%eth0): the socket
  // resolves the zone; the address is the part before it.
  if (const std::size_t zone = address.find('%'); zone != std::string::npos && address.find(':') != std::string::npos)
    address.resize(zone);
  in6_addr parsed{};
  if (inet_pton(AF_INET, address.c_str(), &parsed) == 1 || inet_pton(AF_INET6, address.c_str(), &parsed) == 1) return {};
  // Digits and dots, or a colon, are meant as an IP address; other text is a host name, which
  // the listening socket resolves.
  const bool numeric = !address.empty() && address.find_first_not_of("0123456789.") == std::string::npos;
  if (!numeric && address.find(':') == std::string::npos) return {};
  return "--bind '" + bind + "' is not a valid IP address to listen on; expected e.g. 127.0.0.1 (this machine only), "
         "0.0.0.0 (every network of this machine) or ::";
}

int runServe(const ServeOptions& options) {
  blockStopSignals();  // before any thread starts, so every thread inherits the mask
  if (options.cert.empty() != options.key.empty()) throw InputError("--cert and --key go together (both PEM files)");
  // rotlab serve's --port validator refuses these first; this guards runServe's other callers.
  if (options.port < 0 || options.port > 65535)
    throw InputError("--port: must be a whole number from 0 to 65535, got '" + std::to_string(options.port) + "'");
  if (const std::string problem = bindAddressProblem(options.bind); !problem.empty()) throw InputError(problem);
  const std::string text = support::readTextFile(options.exercises);
  exercise::ExerciseFile file = exercise::parseExerciseFile(text, options.exercises);
  if (file.exercises.empty()) throw InputError("'" + options.exercises + "' has no exercises");
  if (!file.exercises.front().student.empty())
    throw InputError("'" + options.exercises + "' is a personal key (each exercise names its student): the server poses "
                     "one set to the whole class; grade personal sheets with rotlab grade");
  const std::string hash = sha256Hex(text);
  const std::filesystem::path db = options.db.empty() ? defaultDatabasePath(options.exercises, hash) : std::filesystem::path(options.db);
  {
    // rotlab's own folder for the default is made; a --db in a folder that does not exist is
    // refused, as every file rotlab writes (a typo must not create folders).
    std::error_code ec;
    const std::filesystem::path folder = db.has_parent_path() ? db.parent_path() : std::filesystem::path(".");
    if (options.db.empty()) std::filesystem::create_directories(folder, ec);
    else if (!std::filesystem::is_directory(folder, ec))
      throw IoError("--db: cannot write '" + options.db + "': the folder '" + folder.string() + "' does not exist");
  }
  std::unique_ptr<httplib::Server> server;
  const bool tls = !options.cert.empty();
  if (tls) {
    auto ssl = std::make_unique<TlsServer>(options.cert.c_str(), options.key.c_str());
    if (!ssl->is_valid()) throw InputError("--cert '" + options.cert + "' / --key '" + options.key + "': not a usable PEM certificate and key");
    server = std::move(ssl);
  } else {
    server = std::make_unique<DeadlineServer>();
  }
  const int threads = options.threads > 0 ? options.threads : kDefaultWorkerThreads;
  server->new_task_queue = [threads] { return new httplib::ThreadPool(static_cast<std::size_t>(threads)); };
  server->set_read_timeout(5, 0);
  server->set_write_timeout(5, 0);
  server->set_keep_alive_timeout(2);  // an idle connection holds a worker thread (and delays a stop) this long
  server->set_keep_alive_max_count(100000);
  server->set_tcp_nodelay(true);

  int port = options.port;
  if (port == 0) {
    port = server->bind_to_any_port(options.bind);
    if (port < 0) throw InputError("cannot listen on " + options.bind + " (not an address of this machine)");
  } else if (!server->bind_to_port(options.bind, port)) {
    throw InputError("cannot listen on " + options.bind + ":" + std::to_string(port) + " (in use, or not an address of this machine)");
  }
  if (tls) static_cast<TlsServer*>(server.get())->raiseBacklog();
  else static_cast<DeadlineServer*>(server.get())->raiseBacklog();

  SessionRow wanted;
  wanted.title = !options.title.empty() ? options.title : !file.title.empty() ? file.title : "Rotations: exercises";
  wanted.exercises_path = std::filesystem::absolute(options.exercises).lexically_normal().string();
  wanted.exercises_hash = hash;
  Store store(db, wanted);

  const std::string base = std::string(tls ? "https" : "http") + "://" + printedHost(options.bind) + ":" + std::to_string(port);
  Classroom classroom(std::move(file), store, base + "/");
  installRoutes(*server, classroom);

  std::printf("student: %s/\nteacher: %s/teacher?token=%s\n", base.c_str(), base.c_str(), classroom.teacherToken().c_str());
  std::fflush(stdout);
  std::fprintf(stderr, "rotlab serve: database %s; stop with Ctrl+C\n", db.c_str());
  bool listened = false;
  {
    SignalWatcher watcher(*server);
    listened = server->listen_after_bind();
  }
  if (!listened) throw IoError("the server stopped listening unexpectedly");
  return 0;
}

}  // namespace rotlab::serve
