// The contract of `rotlab serve` (see the README's serve section), tested from outside: a real
// server on a free port, plain HTTP requests, every expected verdict computed here by
// rotlab::exercise (check(), solve()) from the exercise file itself.
#include "contract_client.hpp"

#include <rotlab/exercise/check.hpp>
#include <rotlab/exercise/exercise.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <sstream>
#include <thread>

namespace rotlab::serve_test {
namespace {

using nlohmann::json;
namespace ex = rotlab::exercise;

class Contract : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder = new TempFolder();
    server = new ServeProcess({"--exercises", lectureFile(), "--db", (folder->path / "class.sqlite").string(), "--title", "Contract"});
    ASSERT_TRUE(server->started) << server->output;
    file = new ex::ExerciseFile(ex::loadExerciseFile(lectureFile()));
  }
  static void TearDownTestSuite() {
    EXPECT_EQ(server->stop(), 0) << server->output;  // SIGTERM: a clean stop
    delete server;
    delete folder;
    delete file;
  }
  static const ex::Exercise& exercise(const std::string& id) {
    for (const auto& e : file->exercises)
      if (e.id == id) return e;
    throw std::runtime_error("no exercise " + id);
  }
  Api api() const { return Api(server->host, server->port); }
  /// Joins `name` and returns the token.
  std::string joined(const std::string& name) {
    const Reply r = api().join(name);
    EXPECT_EQ(r.status, 201) << r.body;
    return r.json.value("token", "");
  }

  static TempFolder* folder;
  static ServeProcess* server;
  static ex::ExerciseFile* file;
};
TempFolder* Contract::folder = nullptr;
ServeProcess* Contract::server = nullptr;
ex::ExerciseFile* Contract::file = nullptr;

void expectSecurityHeaders(const Reply& r) {
  EXPECT_NE(r.header("Content-Security-Policy").find("script-src 'self'"), std::string::npos);
  EXPECT_NE(r.header("Content-Security-Policy").find("default-src 'self'"), std::string::npos);
  EXPECT_EQ(r.header("X-Content-Type-Options"), "nosniff");
}

void expectError(const Reply& r, int status) {
  EXPECT_EQ(r.status, status) << r.body;
  ASSERT_TRUE(r.json.is_object()) << r.body;
  EXPECT_TRUE(r.json.contains("error") && r.json["error"].is_string() && !r.json["error"].get<std::string>().empty()) << r.body;
  expectSecurityHeaders(r);
}

/// The members a POST /api/answers reply must share with the verdict check() gives.
void expectVerdict(const json& reply, const ex::Verdict& v) {
  EXPECT_EQ(reply.value("correct", !v.correct), v.correct) << reply.dump();
  EXPECT_EQ(reply.value("verdict", ""), v.correct ? "correct" : "wrong");
  EXPECT_DOUBLE_EQ(reply.value("points", -1.0), v.points);
  if (v.diagnosis) {
    EXPECT_EQ(reply.value("mistake", ""), ex::info(v.diagnosis->mistake).id);
    EXPECT_EQ(reply.value("mistake_title", ""), ex::info(v.diagnosis->mistake).title);
    EXPECT_EQ(reply.value("explanation", ""), v.diagnosis->explanation);
    EXPECT_EQ(reply.value("equation", ""), v.diagnosis->equation);
  } else {
    EXPECT_FALSE(reply.contains("mistake")) << reply.dump();
  }
  EXPECT_EQ(reply.value("error_text", ""), v.error_text);
}

TEST_F(Contract, PrintsReachableUrls) {
  EXPECT_EQ(server->host, "127.0.0.1");
  EXPECT_GT(server->port, 0);
  EXPECT_EQ(server->student_line, "student: http://127.0.0.1:" + std::to_string(server->port) + "/");
  EXPECT_EQ(server->teacher_token.size(), 34u);  // "t-" + 128 bits in hex
  const Reply info = api().get("/api/teacher/info", server->teacher_token);
  ASSERT_EQ(info.status, 200) << info.body;
  EXPECT_EQ(info.json["student_url"], server->student_line.substr(std::string("student: ").size()));
  EXPECT_EQ(info.json["title"], "Contract");
}

TEST_F(Contract, JoinGivesATokenAndRefusesATakenName) {
  const Reply first = api().join("Ada Lovelace");
  ASSERT_EQ(first.status, 201) << first.body;
  EXPECT_TRUE(first.json["student"].is_number_integer());
  const std::string token = first.json["token"];
  EXPECT_GE(token.size(), 32u);
  expectSecurityHeaders(first);
  expectError(api().join("Ada Lovelace"), 409);
  EXPECT_EQ(api().join("Ada Lovelace ").status, 201);  // another name
}

TEST_F(Contract, NamesAreOneToSixtyFourCharacters) {
  EXPECT_EQ(api().join(std::string(64, 'n')).status, 201);
  expectError(api().join(std::string(65, 'm')), 400);
  std::string umlauts;
  for (int i = 0; i < 64; ++i) umlauts += "\xc3\xbc";  // 64 characters, 128 bytes
  EXPECT_EQ(api().join(umlauts).status, 201);
  expectError(api().join(umlauts + "\xc3\xbc"), 400);
  expectError(api().join(""), 400);
  expectError(api().join("   "), 400);
  expectError(api().join("tab\there"), 400);
  expectError(api().join(std::string("nul\0x", 5)), 400);
  EXPECT_EQ(api().join("<img src=x onerror=alert(1)>").status, 201);  // text, escaped where shown
}

TEST_F(Contract, BadBodiesAre400And413) {
  Api a = api();
  expectError(a.post("/api/join", "not json"), 400);
  expectError(a.post("/api/join", "[\"name\"]"), 400);
  expectError(a.post("/api/join", R"({"name": 7})"), 400);
  expectError(a.post("/api/join", R"({"name": "x", "role": "teacher"})"), 400);
  expectError(a.post("/api/join", R"({"nom": "x"})"), 400);
  expectError(a.post("/api/join", "{\"name\": \"" + std::string(70 * 1024, 'a') + "\"}"), 413);
  const std::string token = joined("body-tester");
  expectError(a.post("/api/answers", "{", token), 400);
  expectError(a.post("/api/answers", R"({"exercise": "euler-80"})", token), 400);
  expectError(a.post("/api/answers", R"({"exercise": "euler-80", "answer": 1})", token), 400);
  expectError(a.post("/api/answers", "{\"exercise\": \"euler-80\", \"answer\": \"" + std::string(65 * 1024, '1') + "\"}", token), 413);
}

TEST_F(Contract, TokensAre401And403) {
  Api a = api();
  expectError(a.get("/api/exercises"), 401);
  expectError(a.get("/api/exercises", "s1-00000000000000000000000000000000"), 401);
  expectError(a.get("/api/exercises", "nonsense"), 401);
  const std::string token = joined("token-tester");
  std::string forged = token;
  forged.back() = forged.back() == '0' ? '1' : '0';
  expectError(a.get("/api/exercises", forged), 401);
  for (const char* route : {"/api/teacher/summary", "/api/teacher/grades.csv", "/api/teacher/info", "/api/teacher/answers"}) {
    expectError(a.get(route, token), 403);
    expectError(a.get(route), 401);
    std::string wrong_teacher = server->teacher_token;
    wrong_teacher.back() = wrong_teacher.back() == 'a' ? 'b' : 'a';
    expectError(a.get(route, wrong_teacher), 401);
  }
  expectError(a.answer("", "euler-80", "1,2,3"), 401);
}

TEST_F(Contract, ExercisesAreTheFilesWithoutTheKey) {
  const std::string token = joined("reader");
  const Reply r = api().get("/api/exercises", token);
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.json["title"], "Contract");
  ASSERT_EQ(r.json["exercises"].size(), file->exercises.size());
  for (std::size_t i = 0; i < file->exercises.size(); ++i) {
    const auto& e = file->exercises[i];
    const json& got = r.json["exercises"][i];
    EXPECT_EQ(got["id"], e.id);
    EXPECT_EQ(got["statement"], ex::statement(e).text);
    EXPECT_DOUBLE_EQ(got["points"].get<double>(), e.points);
    const ex::Key key = ex::solve(e);
    if (!key.values.empty()) {  // a classification key is one word that statements use too
      EXPECT_EQ(r.body.find(key.text), std::string::npos) << e.id << ": the key is in the reply";
    }
  }
}

TEST_F(Contract, AnswersGetTheVerdictOfCheck) {
  const std::string token = joined("checker");
  const ex::Exercise& e = exercise("euler-80");
  const std::string wrong = "-19.15, 63.31, 70.85";  // the angles reversed
  const std::string right = ex::solve(e).text;
  Api a = api();
  const Reply first = a.answer(token, e.id, wrong);
  ASSERT_EQ(first.status, 200) << first.body;
  expectVerdict(first.json, ex::check(e, wrong));
  EXPECT_FALSE(first.json["correct"].get<bool>());
  EXPECT_EQ(first.json["attempt"], 1);
  const Reply second = a.answer(token, e.id, right);
  ASSERT_EQ(second.status, 200) << second.body;
  expectVerdict(second.json, ex::check(e, right));
  EXPECT_TRUE(second.json["correct"].get<bool>());
  EXPECT_EQ(second.json["attempt"], 2);
  // Another exercise counts its own attempts.
  const ex::Exercise& q = exercise("quat-80");
  const Reply other = a.answer(token, q.id, ex::solve(q).text);
  ASSERT_EQ(other.status, 200) << other.body;
  EXPECT_EQ(other.json["attempt"], 1);
  expectError(a.answer(token, "no-such-exercise", "1, 2, 3"), 404);
  expectError(a.answer(token, e.id, "three angles"), 422);  // as rotlab check exits 2
  EXPECT_THROW(ex::check(e, "three angles"), InputError);

  const Reply mine = a.get("/api/answers", token);
  ASSERT_EQ(mine.status, 200) << mine.body;
  ASSERT_EQ(mine.json["answers"].size(), 3u);  // the 422 and 404 are not attempts
  EXPECT_EQ(mine.json["answers"][0]["answer"], wrong);
  EXPECT_EQ(mine.json["answers"][1]["answer"], right);
  EXPECT_EQ(mine.json["answers"][2]["exercise"], q.id);
  expectVerdict(mine.json["answers"][0], ex::check(e, wrong));
  // Another student sees none of them.
  const Reply theirs = a.get("/api/answers", joined("someone else"));
  EXPECT_EQ(theirs.json["answers"].size(), 0u);
}

TEST_F(Contract, MoreThanTwentyAnswersPerSecondAre429) {
  const std::string token = joined("hasty");
  const ex::Exercise& e = exercise("euler-80");
  std::atomic<int> ok{0}, limited{0}, other{0};
  std::vector<std::thread> threads;
  for (int i = 0; i < 21; ++i)  // 21 at once, each on its own connection
    threads.emplace_back([&] {
      const Reply r = api().answer(token, e.id, "1, 2, 3");
      (r.status == 200 ? ok : r.status == 429 ? limited : other)++;
      if (r.status == 429) expectError(r, 429);
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(ok, 20);
  EXPECT_EQ(limited, 1);
  EXPECT_EQ(other, 0);
}

TEST_F(Contract, UnknownRoutesAre404AndWrongMethods405) {
  Api a = api();
  expectError(a.get("/api/nothing"), 404);
  expectError(a.get("/static/../web/index.html"), 404);
  expectError(a.get("/static/no-such-file.js"), 404);
  expectError(a.get("/api/join"), 405);
  expectError(a.post("/api/exercises", "{}"), 405);
}

TEST_F(Contract, PagesComeFromWeb) {
  const auto read = [](const char* name) {
    std::ifstream in(std::string(ROTLAB_SOURCE_DIR) + "/web/" + name, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  const Reply index = api().get("/");
  ASSERT_EQ(index.status, 200);
  EXPECT_EQ(index.body, read("index.html"));
  EXPECT_EQ(index.header("Content-Type").rfind("text/html", 0), 0u);
  expectSecurityHeaders(index);
  const Reply teacher = api().get("/teacher?token=x");
  ASSERT_EQ(teacher.status, 200);
  EXPECT_EQ(teacher.body, read("teacher.html"));
}

}  // namespace
}  // namespace rotlab::serve_test
