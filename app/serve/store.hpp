#pragma once
// The database of `rotlab serve`: SQLite in WAL mode with synchronous=FULL, so a committed
// transaction survives a kill -9 and a power cut. Tables: session (one row: title, the
// exercise file's path and content hash, created), tokens (the teacher's and each student's
// secret), students (id, name, joined), answers (seq, student, exercise, attempt, answer,
// time, verdict, correct, points, mistake and the verdict's JSON as sent to the student).
//
// Writes are group-committed: enqueue() hands a write to the one writer thread and wait() blocks
// until the transaction holding it is durable. The writer takes every write pending at that moment
// and commits them in ONE transaction, so under load many answers share one fsync.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <variant>
#include <vector>

struct sqlite3;

namespace rotlab::serve {

struct SessionRow {
  std::string title;
  std::string exercises_path;  // as given on the command line when the db was made
  std::string exercises_hash;  // SHA-256 of the file's bytes, hex
  std::string teacher_secret;
  std::string created;         // ISO 8601 UTC
};

struct StudentRow {
  std::int64_t id = 0;
  std::string name;
  std::string secret;
  std::string joined;
};

struct AnswerRow {
  std::int64_t seq = 0;
  std::int64_t student = 0;
  std::string exercise;
  int attempt = 0;
  std::string answer;
  std::string time;
  std::string verdict;  // "correct" or "wrong"
  bool correct = false;
  double points = 0.0;
  std::string mistake;  // the mistake's id, "" when none
  std::string verdict_json;  // the answerJson() object of the verdict
};

class Store {
 public:
  /// Opens or creates `path` (its folder is created). A new db gets `wanted` (with a new
  /// teacher secret); an existing one keeps its session, title updated to wanted.title. Throws
  /// InputError when the db was made for another exercise file (naming both), IoError when it
  /// cannot be opened or is not a rotlab database.
  Store(const std::filesystem::path& path, SessionRow wanted);
  ~Store();  // finishes pending writes, stops the writer, closes the db
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  const SessionRow& session() const { return session_; }
  std::vector<StudentRow> loadStudents();
  std::vector<AnswerRow> loadAnswers();  // by seq

  using Write = std::variant<StudentRow, AnswerRow>;
  struct Pending;
  using Ticket = std::shared_ptr<Pending>;
  /// Queues writes for the writer thread; tickets are committed in the order of the calls
  /// (callers serialise them). `after_commit` runs on the writer thread once the transaction
  /// holding them is durable (use it to publish the writes in commit order).
  Ticket enqueue(std::vector<Write> writes, std::function<void()> after_commit);
  /// Blocks until the ticket's transaction ended; throws IoError when it failed.
  void wait(const Ticket& ticket);

  /// Number of transactions committed so far (for the log and the tests of group commit).
  std::uint64_t transactions() const;

 private:
  class Statement;
  void writerLoop();
  void exec(const char* sql);
  void insert(const Write& write);

  sqlite3* db_ = nullptr;
  SessionRow session_;
  mutable std::mutex mutex_;
  std::condition_variable wake_writer_;
  std::deque<Ticket> pending_;
  bool stopping_ = false;
  std::uint64_t transactions_ = 0;
  std::vector<std::unique_ptr<Statement>> statements_;  // the writer's inserts: student, token, answer
  std::thread writer_;
};

/// The default database of an exercise file: $XDG_DATA_HOME/rotlab/serve/<stem>-<hash>.sqlite
/// (or ~/.local/share/...), <hash> = the first 12 hex digits of the content hash.
std::filesystem::path defaultDatabasePath(const std::filesystem::path& exercises, const std::string& content_hash);

/// SHA-256 of `bytes` as 64 lowercase hex digits.
std::string sha256Hex(std::string_view bytes);

/// Now as ISO 8601 UTC with milliseconds: "2026-12-17T05:13:30.123Z".
std::string nowIso8601();

}  // namespace rotlab::serve
