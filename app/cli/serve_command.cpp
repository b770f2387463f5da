// rotlab serve: the options of the classroom server; the server itself is app/serve.
#include "commands.hpp"

#include "server.hpp"

#include <CLI/CLI.hpp>

#include <memory>

namespace rotlab::cli {

Runner addServe(CLI::App& serve) {
  auto options = std::make_shared<serve::ServeOptions>();
  serve.add_option("--exercises", options->exercises, "The exercise file (or key file) of the session")->required()->type_name("FILE");
  serve.add_option("--db", options->db,
                   "The session's database (SQLite); the same FILE again continues the session "
                   "(default: $XDG_DATA_HOME/rotlab/serve/NAME-HASH.sqlite, by the exercise file)")
      ->type_name("FILE");
  serve.add_option("--bind", options->bind, "The address to listen on (default 127.0.0.1; 0.0.0.0 for the classroom network)")
      ->type_name("ADDR");
  serve.add_option("--port", options->port, "The port (default 8080; 0 picks a free one)")->check(CLI::Range(0, 65535))->type_name("N");
  serve.add_option("--title", options->title, "The session's title (default: the exercise file's)")->type_name("TEXT");
  serve.add_option("--cert", options->cert, "TLS: the certificate (PEM); with --key the server speaks https")->type_name("FILE");
  serve.add_option("--key", options->key, "TLS: the private key (PEM)")->type_name("FILE");
  serve.add_option("--threads", options->threads, "Worker threads, one per concurrent connection (default 384)")
      ->check(CLI::Range(1, 4096))
      ->type_name("N");
  serve.footer(
      "Prints two lines, then serves until Ctrl+C (SIGINT) or SIGTERM:\n"
      "  student: http://HOST:PORT/                    (the join link for the class)\n"
      "  teacher: http://HOST:PORT/teacher?token=TOKEN (the live class view; keep it private)\n"
      "Every answer is stored before it is acknowledged; a restart with the same --db continues.\n"
      "Example:\n  rotlab serve --exercises lecture.json --bind 0.0.0.0 --port 8080");
  return [options] { return serve::runServe(*options); };
}

}  // namespace rotlab::cli
