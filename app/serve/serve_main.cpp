// rotlab-serve: `rotlab serve`, the classroom server (rotlab hands the command over to this
// program beside it). Its options; the server itself is server.cpp.
#include "command_line.hpp"
#include "server.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace rotlab::serve {
namespace {

int run(int argc, char** argv) {
  CLI::App serve{"Serve the exercises to a class in the browser; the teacher sees the class live", "rotlab serve"};
  ServeOptions options;
  serve.add_option("--exercises", options.exercises, "The exercise file (or key file) of the session")->required()->type_name("FILE");
  serve.add_option("--db", options.db,
                   "The session's database (SQLite); the same FILE again continues the session "
                   "(default: $XDG_DATA_HOME/rotlab/serve/NAME-HASH.sqlite, by the exercise file)")
      ->type_name("FILE");
  serve.add_option("--bind", options.bind, "The address to listen on (default 127.0.0.1; 0.0.0.0 for the classroom network)")
      ->type_name("ADDR");
  serve.add_option("--port", options.port, "The port (default 8080; 0 picks a free one)")->check(cli::wholeNumber(0, 65535))->type_name("N");
  serve.add_option("--title", options.title, "The session's title (default: the exercise file's)")->type_name("TEXT");
  serve.add_option("--cert", options.cert, "TLS: the certificate (PEM); with --key the server speaks https")->type_name("FILE");
  serve.add_option("--key", options.key, "TLS: the private key (PEM)")->type_name("FILE");
  serve.add_option("--threads", options.threads, "Worker threads, one per concurrent connection (default 384)")
      ->check(cli::wholeNumber(1, 4096))
      ->type_name("N");
  serve.footer(
      "Prints two lines, then serves until Ctrl+C (SIGINT) or SIGTERM:\n"
      "  student: http://HOST:PORT/                    (the join link for the class)\n"
      "  teacher: http://HOST:PORT/teacher?token=TOKEN (the live class view; keep it private)\n"
      "Every answer is stored before it is acknowledged; a restart with the same --db continues.\n"
      "Example:\n  rotlab serve --exercises lecture.json --bind 0.0.0.0 --port 8080");
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (!cli::parseArguments(serve, args, [] { return std::string("rotlab serve"); })) return cli::kExitOk;
  return runServe(options);
}

}  // namespace
}  // namespace rotlab::serve

int main(int argc, char** argv) {
  return rotlab::cli::runReportingErrors([&] {
    const int status = rotlab::serve::run(argc, argv);
    rotlab::cli::flushStdout();  // --help or the two lines into a full disk: an error
    return status;
  });
}
