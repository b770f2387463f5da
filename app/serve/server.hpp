#pragma once
// `rotlab serve`: the classroom server. runServe() prints the two URLs, serves until SIGINT or
// SIGTERM, then finishes the requests in flight, closes the database and returns 0.

#include <string>

namespace rotlab::serve {

struct ServeOptions {
  std::string exercises;           // the exercise file (or key file)
  std::string db;                  // "" = defaultDatabasePath()
  std::string bind = "127.0.0.1";  // 0.0.0.0 for a classroom network
  int port = 8080;                 // 0 = a free port
  std::string title;               // "" = the file's title
  std::string cert, key;           // TLS (PEM files), both or neither
  int threads = 0;                 // worker threads; 0 = kDefaultWorkerThreads
};

/// httplib serves each connection on one worker thread for as long as it is kept alive, so
/// the pool holds one thread per concurrent client: 300 students with headroom.
inline constexpr int kDefaultWorkerThreads = 384;

/// Throws InputError (bad file, a db of another exercise file, a port in use, bad options),
/// IoError (the db or a file cannot be read or written).
int runServe(const ServeOptions& options);

/// What is wrong with `bind` as --bind, or "" when it is an IPv4 or IPv6 address ("[::]" too)
/// or a host name: text of digits and dots, or with a colon, that is not a valid address.
std::string bindAddressProblem(const std::string& bind);

/// The host to print for a bind address: 0.0.0.0 (or ::) becomes a non-loopback address of
/// this machine (127.0.0.1 if it has none), anything else stays as given; IPv6 in brackets.
std::string printedHost(const std::string& bind);

}  // namespace rotlab::serve
