// A `kill -9` of `rotlab serve` in the middle of a class answering: every answer that got a 200
// before the kill is in the database after a restart on the same --db (the live feed, the
// summary and grades.csv count it), and the old student tokens and the teacher token still
// work. Then SIGTERM: exit status 0 and a database that opens cleanly.
#include "contract_client.hpp"
#include "robust_support.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <csignal>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

namespace {

using namespace rotlab::serve_test;
using namespace std::chrono_literals;
using nlohmann::json;

const std::filesystem::path kLectureFile = ROTLAB_SOURCE_DIR "/examples/exercises/lecture.json";

struct Student {
  std::string name;
  std::string id;  // as the server wrote it (a number or a string), dumped
  std::string token;
};

struct Acknowledged {
  std::size_t student = 0;
  std::string exercise;
  int attempt = 0;
  std::string answer;
  bool correct = false;
  double points = 0;
};

// The student a row or a feed entry names: the name or the id the join returned.
bool names(const json& who, const Student& s) {
  return (who.is_string() && (who.get<std::string>() == s.name || who.get<std::string>() == s.id)) || (!who.is_string() && who.dump() == s.id);
}

TEST(ServeKill, Kill9LosesNoAcknowledgedAnswer) {
  const std::vector<PlannedAnswers> plan = planAnswers(kLectureFile);
  TempFolder dir;
  const std::filesystem::path db = dir.path / "class.db";
  const std::vector<std::string> args = {"--exercises", kLectureFile.string(), "--db", db.string()};
  constexpr std::size_t kStudents = 40;
  constexpr int kAnswersEach = 15;  // 600 in all; the kill comes after about 250

  auto first = std::make_unique<ServeProcess>(args);
  ASSERT_TRUE(first->started) << first->output;
  const std::string teacher_token = first->teacher_token;
  std::vector<Student> students(kStudents);
  {
    HttpConnection conn(first->port);
    for (std::size_t s = 0; s < kStudents; ++s) {
      students[s].name = "crash-" + std::to_string(s);
      const auto r = conn.request("POST", "/api/join", json{{"name", students[s].name}}.dump());
      ASSERT_TRUE(r && r->status == 201 && r->json()) << (r ? r->body : "no reply");
      students[s].id = (*r->json())["student"].is_string() ? (*r->json())["student"].get<std::string>() : (*r->json())["student"].dump();
      students[s].token = r->json()->value("token", "");
    }
  }

  std::mutex mutex;
  std::vector<Acknowledged> acked;
  std::atomic<int> ack_count{0};
  std::vector<std::thread> threads;
  for (std::size_t s = 0; s < kStudents; ++s)
    threads.emplace_back([&, s] {
      HttpConnection conn(first->port, 3000ms);
      for (int k = 0; k < kAnswersEach; ++k) {
        const PlannedAnswers& p = plan[(s + static_cast<std::size_t>(k)) % plan.size()];
        const bool right = (s + static_cast<std::size_t>(k)) % 2 == 0;
        const std::string answer = right ? p.right : p.wrong;
        const auto r = conn.request("POST", "/api/answers", json{{"exercise", p.id}, {"answer", answer}}.dump(), students[s].token);
        if (!r) return;  // the server is gone
        if (r->status != 200 || !r->json()) continue;
        const json j = *r->json();
        {
          std::lock_guard lock(mutex);
          acked.push_back({s, p.id, j.value("attempt", 0), answer, j.value("correct", false), j.value("points", 0.0)});
        }
        ++ack_count;
        std::this_thread::sleep_for(60ms);  // under 20 answers/s per student
      }
    });
  const auto start = std::chrono::steady_clock::now();
  while (ack_count < 250 && std::chrono::steady_clock::now() - start < 20s) std::this_thread::sleep_for(1ms);
  first->stop(SIGKILL);
  for (std::thread& t : threads) t.join();
  ASSERT_GE(acked.size(), 200u) << "too few answers before the kill to prove anything";
  ASSERT_LT(acked.size(), kStudents * kAnswersEach) << "the kill came after the load";
  std::printf("kill -9 after %zu acknowledged answers of %zu\n", acked.size(), kStudents * kAnswersEach);
  first.reset();

  // The same database again: the acknowledged answers are there, the tokens still work.
  auto second = std::make_unique<ServeProcess>(args);
  ASSERT_TRUE(second->started) << second->output;
  EXPECT_EQ(second->teacher_token, teacher_token) << "the teacher token changed with the restart";
  HttpConnection conn(second->port);

  const auto feed = conn.request("GET", "/api/teacher/answers?after=0", "", teacher_token);
  ASSERT_TRUE(feed && feed->status == 200 && feed->json()) << (feed ? feed->body.substr(0, 300) : "no reply");
  const json entries = (*feed->json())["answers"];
  ASSERT_TRUE(entries.is_array());
  for (const Acknowledged& a : acked) {
    bool found = false;
    for (const json& e : entries)
      if (names(e.value("student", json()), students[a.student]) && e.value("exercise", "") == a.exercise && e.value("attempt", 0) == a.attempt) {
        found = true;
        EXPECT_EQ(e.value("answer", ""), a.answer);
        EXPECT_EQ(e.value("correct", !a.correct), a.correct);
      }
    EXPECT_TRUE(found) << students[a.student].name << " " << a.exercise << " attempt " << a.attempt << " was acknowledged and is lost";
  }

  // The best acknowledged attempt of each student and exercise.
  std::map<std::pair<std::size_t, std::string>, double> best;
  for (const Acknowledged& a : acked) {
    double& b = best.try_emplace({a.student, a.exercise}, 0.0).first->second;
    b = std::max(b, a.points);
  }
  std::vector<double> best_points(kStudents, 0.0);
  for (const auto& [key, points] : best) best_points[key.first] += points;

  const auto summary = conn.request("GET", "/api/teacher/summary", "", teacher_token);
  ASSERT_TRUE(summary && summary->status == 200 && summary->json()) << (summary ? summary->body.substr(0, 300) : "no reply");
  const json rows = (*summary->json())["students"];
  ASSERT_TRUE(rows.is_array());
  for (std::size_t s = 0; s < kStudents; ++s) {
    const json* row = nullptr;
    for (const json& r : rows)
      if (names(r.value("student", json()), students[s])) row = &r;
    if (best_points[s] == 0 && row == nullptr) continue;  // nothing correct acknowledged
    ASSERT_NE(row, nullptr) << students[s].name << " is missing from the summary";
    EXPECT_GE(row->value("points", -1.0), best_points[s] - 1e-9) << students[s].name;
    for (const auto& [key, points] : best)
      if (key.first == s) {
        bool listed = false;
        for (const json& answer : row->value("answers", json::array()))
          listed = listed || answer.value("exercise", "") == key.second;
        EXPECT_TRUE(listed) << students[s].name << " answered " << key.second << " (acknowledged), not in the summary";
      }
  }

  const auto csv = conn.request("GET", "/api/teacher/grades.csv", "", teacher_token);
  ASSERT_TRUE(csv && csv->status == 200) << (csv ? csv->body.substr(0, 300) : "no reply");
  const auto table = parseCsv(csv->body);
  ASSERT_FALSE(table.empty());
  std::map<std::string, std::size_t> column;
  for (std::size_t c = 0; c < table[0].size(); ++c) column[table[0][c]] = c;
  ASSERT_TRUE(column.count("student") && column.count("exercise") && column.count("points")) << csv->body.substr(0, 200);
  for (const auto& [key, points] : best) {
    double listed = -1;
    for (std::size_t r = 1; r < table.size(); ++r)
      if (table[r].size() == table[0].size() && (table[r][column["student"]] == students[key.first].name || table[r][column["student"]] == students[key.first].id) &&
          table[r][column["exercise"]] == key.second)
        listed = std::max(listed, std::atof(table[r][column["points"]].c_str()));
    EXPECT_GE(listed, points - 1e-9) << students[key.first].name << " " << key.second << " in grades.csv";
  }

  // Every old student token still works, and a new answer continues the attempts.
  for (std::size_t s = 0; s < kStudents; ++s) {
    const auto mine = conn.request("GET", "/api/answers", "", students[s].token);
    ASSERT_TRUE(mine && mine->status == 200 && mine->json()) << students[s].name;
    std::set<std::pair<std::string, int>> listed;
    const json answers = (*mine->json())["answers"];
    for (const json& e : answers) listed.insert({e.value("exercise", ""), e.value("attempt", 0)});
    for (const Acknowledged& a : acked)
      if (a.student == s) {
        EXPECT_TRUE(listed.count({a.exercise, a.attempt})) << students[s].name << " " << a.exercise << " " << a.attempt;
      }
  }
  int last_attempt = 0;
  for (const Acknowledged& a : acked)
    if (a.student == 0 && a.exercise == plan[0].id) last_attempt = std::max(last_attempt, a.attempt);
  const auto again = conn.request("POST", "/api/answers", json{{"exercise", plan[0].id}, {"answer", plan[0].right}}.dump(), students[0].token);
  ASSERT_TRUE(again && again->status == 200 && again->json()) << (again ? again->body : "no reply");
  EXPECT_GT(again->json()->value("attempt", 0), last_attempt);

  // SIGTERM: exit 0, and the database is whole (its write-ahead log checkpointed and removed).
  const std::string summary_before = conn.request("GET", "/api/teacher/summary", "", teacher_token)->body;
  conn.close();  // (an idle kept-alive connection would hold the stop for its keep-alive timeout)
  EXPECT_EQ(second->stop(), 0) << second->output;
  second.reset();
  std::error_code ec;
  const auto wal = std::filesystem::file_size(db.string() + "-wal", ec);
  EXPECT_TRUE(ec || wal == 0) << "the -wal file is left with " << wal << " bytes after SIGTERM";
  if (std::system("command -v sqlite3 > /dev/null 2>&1") == 0) {
    const std::string command = "sqlite3 '" + db.string() + "' 'PRAGMA integrity_check;' > '" + (dir.path / "check.txt").string() + "' 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0);
    std::FILE* f = std::fopen((dir.path / "check.txt").c_str(), "r");
    char line[256] = {};
    if (f) {
      if (!std::fgets(line, sizeof line, f)) line[0] = '\0';
      std::fclose(f);
    }
    EXPECT_EQ(std::string(line), "ok\n");
  }
  ServeProcess third(args);
  ASSERT_TRUE(third.started) << third.output;
  HttpConnection again_conn(third.port);
  const auto after = again_conn.request("GET", "/api/teacher/summary", "", teacher_token);
  ASSERT_TRUE(after && after->status == 200);
  EXPECT_EQ(after->body, summary_before) << "the summary changed across a clean stop";
  again_conn.close();
  EXPECT_EQ(third.stop(), 0);
}

}  // namespace
