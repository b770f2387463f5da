// The SQLite store with group commit: see store.hpp.
#include "store.hpp"

#include "tokens.hpp"

#include <rotlab/error.hpp>
#include <rotlab/support/text.hpp>

#include <openssl/evp.h>
#include <sqlite3.h>

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>

namespace rotlab::serve {
namespace fs = std::filesystem;

struct Store::Pending {
  std::vector<Write> writes;
  std::function<void()> after_commit;
  bool done = false;
  std::string error;  // "" when committed
  std::condition_variable finished;
};

/// A prepared statement, finalized on scope exit.
class Store::Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK)
      throw IoError(std::string("database: cannot prepare '") + sql + "': " + sqlite3_errmsg(db));
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement& bind(int i, const std::string& text) {
    sqlite3_bind_text(stmt_, i, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bind(int i, std::int64_t v) {
    sqlite3_bind_int64(stmt_, i, v);
    return *this;
  }
  Statement& bind(int i, double v) {
    sqlite3_bind_double(stmt_, i, v);
    return *this;
  }
  /// true: a row is there; false: done. Throws IoError on an error.
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw IoError(std::string("database: ") + sqlite3_errmsg(db_));
  }
  /// Runs a statement without result rows and resets it for the next bindings.
  void run() {
    const int rc = sqlite3_step(stmt_);
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
    if (rc != SQLITE_DONE) throw IoError(std::string("database: ") + sqlite3_errmsg(db_));
  }
  std::string text(int column) const {
    const auto* p = sqlite3_column_text(stmt_, column);
    return p ? std::string(reinterpret_cast<const char*>(p), static_cast<std::size_t>(sqlite3_column_bytes(stmt_, column))) : "";
  }
  std::int64_t integer(int column) const { return sqlite3_column_int64(stmt_, column); }
  double real(int column) const { return sqlite3_column_double(stmt_, column); }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

namespace {

constexpr const char* kSchema = R"(
CREATE TABLE IF NOT EXISTS session (
  id INTEGER PRIMARY KEY CHECK (id = 1),
  title TEXT NOT NULL,
  exercises_path TEXT NOT NULL,
  exercises_hash TEXT NOT NULL,
  created TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS students (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE,
  joined TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS tokens (
  role TEXT NOT NULL CHECK (role IN ('teacher', 'student')),
  student INTEGER UNIQUE REFERENCES students(id),
  secret TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS answers (
  seq INTEGER PRIMARY KEY,
  student INTEGER NOT NULL REFERENCES students(id),
  exercise TEXT NOT NULL,
  attempt INTEGER NOT NULL,
  answer TEXT NOT NULL,
  time TEXT NOT NULL,
  verdict TEXT NOT NULL,
  correct INTEGER NOT NULL,
  points REAL NOT NULL,
  mistake TEXT,
  verdict_json TEXT NOT NULL,
  UNIQUE (student, exercise, attempt));
)";

}  // namespace

Store::Store(const fs::path& path, SessionRow wanted) {
  std::error_code ec;
  // The file holds the tokens: a new one is readable by its owner only (SQLite gives the -wal
  // file the database's permissions).
  if (!fs::exists(path, ec)) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd >= 0) ::close(fd);
  }
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX, nullptr) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw IoError("cannot open the database '" + path.string() + "': " + why);
  }
  try {
    sqlite3_busy_timeout(db_, 5000);
    // One server per database: the lock taken below is held until close; a second server on
    // the same file stops here and says so.
    exec("PRAGMA locking_mode=EXCLUSIVE");
    try {
      {
        Statement wal(db_, "PRAGMA journal_mode=WAL");
        if (!wal.step() || wal.text(0) != "wal")
          throw IoError("cannot switch it to WAL mode (its file system may not support it)");
      }
      exec("PRAGMA synchronous=FULL");
      exec("PRAGMA foreign_keys=ON");
      exec("BEGIN IMMEDIATE");
    } catch (const IoError&) {
      if (sqlite3_errcode(db_) == SQLITE_BUSY) throw IoError("it is in use by another rotlab serve (one --db per server)");
      throw;
    }
    exec(kSchema);
    Statement read(db_, "SELECT title, exercises_path, exercises_hash, created FROM session WHERE id = 1");
    if (read.step()) {
      session_ = {read.text(0), read.text(1), read.text(2), "", read.text(3)};
      Statement teacher(db_, "SELECT secret FROM tokens WHERE role = 'teacher'");
      if (!teacher.step()) throw IoError("the database '" + path.string() + "' has no teacher token: not a rotlab serve database");
      session_.teacher_secret = teacher.text(0);
      if (session_.exercises_hash != wanted.exercises_hash) {
        exec("ROLLBACK");
        throw InputError("the database '" + path.string() + "' belongs to the exercise file '" + session_.exercises_path +
                         "', not to '" + wanted.exercises_path +
                         "' (their contents differ); give another --db or the same exercise file");
      }
      session_.title = wanted.title;
      Statement update(db_, "UPDATE session SET title = ?1 WHERE id = 1");
      update.bind(1, wanted.title).step();
    } else {
      session_ = std::move(wanted);
      session_.teacher_secret = newSecret();
      session_.created = nowIso8601();
      Statement insert_session(db_, "INSERT INTO session (id, title, exercises_path, exercises_hash, created) VALUES (1, ?1, ?2, ?3, ?4)");
      insert_session.bind(1, session_.title).bind(2, session_.exercises_path).bind(3, session_.exercises_hash).bind(4, session_.created).step();
      Statement insert_token(db_, "INSERT INTO tokens (role, student, secret) VALUES ('teacher', NULL, ?1)");
      insert_token.bind(1, session_.teacher_secret).step();
    }
    exec("COMMIT");
  } catch (const InputError&) {
    sqlite3_close(db_);
    throw;
  } catch (const IoError& e) {
    sqlite3_close(db_);
    throw IoError("database '" + path.string() + "': " + e.what());
  }
  writer_ = std::thread([this] { writerLoop(); });
}

Store::~Store() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_writer_.notify_one();
  writer_.join();
  statements_.clear();
  sqlite3_close(db_);
}

void Store::exec(const char* sql) {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string why = message ? message : sqlite3_errmsg(db_);
    sqlite3_free(message);
    throw IoError(why);
  }
}

std::vector<StudentRow> Store::loadStudents() {
  std::vector<StudentRow> rows;
  Statement s(db_, "SELECT students.id, name, secret, joined FROM students JOIN tokens ON tokens.student = students.id ORDER BY students.id");
  while (s.step()) rows.push_back({s.integer(0), s.text(1), s.text(2), s.text(3)});
  return rows;
}

std::vector<AnswerRow> Store::loadAnswers() {
  std::vector<AnswerRow> rows;
  Statement s(db_, "SELECT seq, student, exercise, attempt, answer, time, verdict, correct, points, mistake, verdict_json FROM answers ORDER BY seq");
  while (s.step())
    rows.push_back({s.integer(0), s.integer(1), s.text(2), static_cast<int>(s.integer(3)), s.text(4), s.text(5), s.text(6),
                    s.integer(7) != 0, s.real(8), s.text(9), s.text(10)});
  return rows;
}

void Store::insert(const Write& write) {
  // Prepared once, by the writer thread (the only one that writes after the constructor).
  if (statements_.empty()) {
    statements_.push_back(std::make_unique<Statement>(db_, "INSERT INTO students (id, name, joined) VALUES (?1, ?2, ?3)"));
    statements_.push_back(std::make_unique<Statement>(db_, "INSERT INTO tokens (role, student, secret) VALUES ('student', ?1, ?2)"));
    statements_.push_back(std::make_unique<Statement>(
        db_, "INSERT INTO answers (seq, student, exercise, attempt, answer, time, verdict, correct, points, mistake, verdict_json) "
             "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, NULLIF(?10, ''), ?11)"));
  }
  if (const auto* student = std::get_if<StudentRow>(&write)) {
    statements_[0]->bind(1, student->id).bind(2, student->name).bind(3, student->joined).run();
    statements_[1]->bind(1, student->id).bind(2, student->secret).run();
    return;
  }
  const auto& a = std::get<AnswerRow>(write);
  Statement& s = *statements_[2];
  s.bind(1, a.seq).bind(2, a.student).bind(3, a.exercise).bind(4, std::int64_t{a.attempt}).bind(5, a.answer).bind(6, a.time);
  s.bind(7, a.verdict).bind(8, std::int64_t{a.correct ? 1 : 0}).bind(9, a.points).bind(10, a.mistake).bind(11, a.verdict_json).run();
}

Store::Ticket Store::enqueue(std::vector<Write> writes, std::function<void()> after_commit) {
  auto pending = std::make_shared<Pending>();
  pending->writes = std::move(writes);
  pending->after_commit = std::move(after_commit);
  {
    std::lock_guard lock(mutex_);
    pending_.push_back(pending);
  }
  wake_writer_.notify_one();
  return pending;
}

void Store::wait(const Ticket& ticket) {
  std::unique_lock lock(mutex_);
  ticket->finished.wait(lock, [&] { return ticket->done; });
  if (!ticket->error.empty()) throw IoError("database: " + ticket->error);
}

std::uint64_t Store::transactions() const {
  std::lock_guard lock(mutex_);
  return transactions_;
}

void Store::writerLoop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_writer_.wait(lock, [&] { return stopping_ || !pending_.empty(); });
    if (pending_.empty()) return;  // stopping, and everything written
    std::deque<Ticket> batch;
    batch.swap(pending_);
    lock.unlock();
    std::string error;
    try {
      exec("BEGIN IMMEDIATE");
      try {
        for (const Ticket& p : batch)
          for (const Write& w : p->writes) insert(w);
        exec("COMMIT");
      } catch (...) {
        sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
        throw;
      }
    } catch (const std::exception& e) {
      error = e.what();
    }
    if (error.empty())
      for (const Ticket& p : batch) {
        if (!p->after_commit) continue;
        try {
          p->after_commit();
        } catch (const std::exception& e) {  // committed: the answer stays acknowledged
          std::fprintf(stderr, "rotlab serve: after a commit: %s\n", e.what());
        }
      }
    lock.lock();
    if (error.empty()) ++transactions_;
    for (const Ticket& p : batch) {
      p->error = error;
      p->done = true;
    }
    lock.unlock();  // so the woken requests do not wait for the lock again
    for (const Ticket& p : batch) p->finished.notify_one();
    lock.lock();
  }
}

fs::path defaultDatabasePath(const fs::path& exercises, const std::string& content_hash) {
  fs::path base;
  if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg && *xdg == '/') base = xdg;
  else if (const char* home = std::getenv("HOME"); home && *home) base = fs::path(home) / ".local" / "share";
  else throw InputError("no --db given and neither XDG_DATA_HOME nor HOME is set: give --db FILE");
  return base / "rotlab" / "serve" / (exercises.stem().string() + "-" + content_hash.substr(0, 12) + ".sqlite");
}

std::string sha256Hex(std::string_view bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr) != 1)
    throw IoError("SHA-256 of the exercise file failed (OpenSSL)");
  return support::lowerHex(std::string_view(reinterpret_cast<const char*>(digest), length));
}

std::string nowIso8601() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[96];
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", utc.tm_year + 1900, utc.tm_mon + 1, utc.tm_mday,
                utc.tm_hour, utc.tm_min, utc.tm_sec, static_cast<int>(ms));
  return text;
}

}  // namespace rotlab::serve
