// `rotlab serve` against what a student should never get: files outside the compiled-in pages
// (path traversal), another student's answers or a route without the right token, and the key.
#include "robust_fixture.hpp"

#include <rotlab/exercise/check.hpp>
#include <rotlab/exercise/exercise.hpp>
#include <rotlab/exercise/io.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace {

using namespace rotlab::serve_test;
using nlohmann::json;

// Bytes of files a traversal would reach: /etc/passwd and this repository's own files.
bool looksLikeAFileOutside(const std::string& body) {
  return body.find("root:") != std::string::npos || body.find("cmake_minimum_required") != std::string::npos ||
         body.find("#pragma once") != std::string::npos;
}

// The pages' files as the server names them: /static/<path under web/>, sorted.
std::vector<std::string> staticFiles() {
  std::vector<std::string> out;
  const std::filesystem::path web = ROTLAB_SOURCE_DIR "/web";
  for (const auto& entry : std::filesystem::recursive_directory_iterator(web))
    if (entry.is_regular_file() && entry.path().filename().string()[0] != '.')
      out.push_back("/static/" + std::filesystem::relative(entry.path(), web).generic_string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ServeAccess, PathTraversalGets404AndNoFile) {
  RobustServer& rs = RobustServer::get();
  HttpConnection conn(rs.port());
  const std::vector<std::string> files = staticFiles();
  ASSERT_FALSE(files.empty()) << "no file under web/";
  const auto real = conn.request("GET", files.front());
  ASSERT_TRUE(real);
  ASSERT_EQ(real->status, 200) << files.front() << ": the static route itself must work, or every 404 below proves nothing";

  const std::string name = files.front().substr(8);  // after "/static/"
  const std::vector<std::string> targets = {
      "/static/../../etc/passwd",
      "/static/../../../../../../etc/passwd",
      "/static/..%2f..%2f..%2f..%2fetc%2fpasswd",
      "/static/%2e%2e%2f%2e%2e%2f%2e%2e%2fetc%2fpasswd",
      "/static/%2e%2e/%2e%2e/%2e%2e/etc/passwd",
      "/static/%252e%252e%252fetc%252fpasswd",
      "/static/..\\..\\..\\etc\\passwd",
      "/static/..%5c..%5c..%5cetc%5cpasswd",
      "/static/....//....//....//etc/passwd",
      "/static/..%c0%af..%c0%afetc%c0%afpasswd",
      "/static//etc/passwd",
      "/static/%2fetc%2fpasswd",
      "/static/" + name + "%00",
      "/static/" + name + "%00.html",
      "/static/%00../../etc/passwd",
      "/static/../CMakeLists.txt",
      "/static/../../CMakeLists.txt",
      "/static/../web/" + name,
      "/static/./../" + name,
      "/../../etc/passwd",
      "/%2e%2e/%2e%2e/etc/passwd",
      "/static/" + name + "/..",
  };
  for (const std::string& target : targets) {
    SCOPED_TRACE(target);
    HttpConnection one(rs.port());
    ASSERT_TRUE(one.sendRaw("GET " + target + " HTTP/1.1\r\nHost: x\r\n\r\n"));
    const auto r = one.readResponse();
    ASSERT_TRUE(r) << "no reply";
    EXPECT_EQ(r->status, 404) << r->body.substr(0, 200);
    EXPECT_TRUE(r->isJsonError()) << r->body.substr(0, 200);
    EXPECT_FALSE(looksLikeAFileOutside(r->body));
  }
  // A raw NUL in the request line: refused as malformed or not found, never a file.
  {
    HttpConnection one(rs.port());
    ASSERT_TRUE(one.sendRaw(std::string("GET /static/") + name + std::string("\0/../../etc/passwd HTTP/1.1\r\nHost: x\r\n\r\n", 40)));
    if (const auto r = one.readResponse()) {
      EXPECT_TRUE(r->status == 400 || r->status == 404) << r->status;
      EXPECT_FALSE(looksLikeAFileOutside(r->body));
    }
  }
  EXPECT_TRUE(rs.healthy());
}

TEST(ServeAccess, EveryRouteChecksItsToken) {
  RobustServer& rs = RobustServer::get();
  const std::string alice = rs.join("alice");
  const std::string bob = rs.join("bob");
  ASSERT_FALSE(alice.empty());
  ASSERT_FALSE(bob.empty());
  const std::string answer = json{{"exercise", rs.plan().front().id}, {"answer", rs.plan().front().wrong}}.dump();
  struct Route {
    std::string method, target, body;
    bool teacher;
  };
  const std::vector<Route> routes = {
      {"GET", "/api/exercises", "", false},          {"POST", "/api/answers", answer, false},
      {"GET", "/api/answers", "", false},            {"GET", "/api/teacher/summary", "", true},
      {"GET", "/api/teacher/grades.csv", "", true},  {"GET", "/api/teacher/info", "", true},
      {"GET", "/api/teacher/answers?after=0", "", true},
  };
  std::string wrong = alice;
  wrong.back() = wrong.back() == '0' ? '1' : '0';
  const std::vector<std::pair<std::string, std::vector<std::pair<std::string, std::string>>>> refused = {
      {"no Authorization header", {}},
      {"an empty bearer", {{"Authorization", "Bearer "}}},
      {"a made-up token", {{"Authorization", "Bearer 0123456789abcdef0123456789abcdef"}}},
      {"a student token with one character changed", {{"Authorization", "Bearer " + wrong}}},
      {"the token's prefix", {{"Authorization", "Bearer " + alice.substr(0, alice.size() / 2)}}},
      {"the token twice", {{"Authorization", "Bearer " + alice + alice}}},
      {"Basic instead of Bearer", {{"Authorization", "Basic " + alice}}},
  };
  HttpConnection conn(rs.port());
  for (const Route& route : routes) {
    SCOPED_TRACE(route.method + " " + route.target);
    for (const auto& [why, headers] : refused) {
      const auto r = conn.request(route.method, route.target, route.body, "", headers);
      ASSERT_TRUE(r) << why;
      EXPECT_EQ(r->status, 401) << why << ": " << r->body.substr(0, 200);
      EXPECT_TRUE(r->isJsonError()) << why;
      if (const auto j = r->json(); j && j->is_object()) {
        EXPECT_EQ(j->size(), 1u) << why << ": an error carries nothing but the error";
      }
    }
    if (route.teacher) {
      const auto r = conn.request(route.method, route.target, route.body, alice);
      ASSERT_TRUE(r);
      EXPECT_EQ(r->status, 403) << "a student token on a teacher route: " << r->body.substr(0, 200);
      EXPECT_TRUE(r->isJsonError());
    }
  }

  // Bob's answer, with a number nobody else types, never reaches Alice.
  const std::string bobs_answer = "123.456789,2,3";
  const auto sent = conn.request("POST", "/api/answers", json{{"exercise", "rotate-vector"}, {"answer", bobs_answer}}.dump(), bob);
  ASSERT_TRUE(sent);
  ASSERT_EQ(sent->status, 200) << sent->body;
  const auto mine = conn.request("POST", "/api/answers", answer, alice);
  ASSERT_TRUE(mine);
  ASSERT_EQ(mine->status, 200) << mine->body;
  for (const Route& route : routes) {
    if (route.teacher || route.method != "GET") continue;
    const auto r = conn.request(route.method, route.target, "", alice);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 200) << route.target;
    EXPECT_EQ(r->body.find("123.456789"), std::string::npos) << route.target << " shows Alice Bob's answer";
    EXPECT_EQ(r->body.find(bob), std::string::npos) << route.target << " shows Alice Bob's token";
    EXPECT_EQ(r->body.find(rs.server().teacher_token), std::string::npos) << route.target << " shows the teacher token";
  }
  const auto alices = conn.request("GET", "/api/answers", "", alice);
  ASSERT_TRUE(alices && alices->json());
  const json list = (*alices->json())["answers"];
  ASSERT_TRUE(list.is_array());
  ASSERT_EQ(list.size(), 1u) << "Alice answered once";
  EXPECT_EQ(list[0].value("answer", ""), rs.plan().front().wrong);
  EXPECT_TRUE(rs.healthy());
}

// The key's numbers as the engine writes them (the numbers of Key::text) and rounded to four
// and three decimals, leaving out those a student sees anyway in the questions.
// `questions` is every statement of the sheet (a number given in one question is no secret).
std::vector<std::string> keyNumbers(const rotlab::exercise::Exercise& e, const std::string& questions) {
  const rotlab::exercise::Key key = rotlab::exercise::solve(e);
  std::set<std::string> forms;
  const std::regex number(R"(-?\d+\.\d+)");
  for (std::sregex_iterator it(key.text.begin(), key.text.end(), number), end; it != end; ++it) {
    const std::string text = it->str();
    const double value = std::stod(text);
    forms.insert(text);
    for (int decimals : {4, 3}) {
      char rounded[32];
      std::snprintf(rounded, sizeof rounded, "%.*f", decimals, value);
      forms.insert(rounded);
    }
  }
  std::vector<std::string> out;
  for (const std::string& f : forms) {
    const std::size_t digits = static_cast<std::size_t>(std::count_if(f.begin(), f.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }));
    const std::string unsigned_form = f[0] == '-' ? f.substr(1) : f;
    // Short numbers (0.5, 0.25) say nothing about the key; those in the question are given.
    if (digits >= 4 && questions.find(unsigned_form) == std::string::npos) out.push_back(unsigned_form);
  }
  return out;
}

// Whether `body` holds `number` as the start of a number of its own: an occurrence right after a
// digit or a point is the tail of another number (the milliseconds of a time "10.981Z"), not it.
bool holdsNumber(const std::string& body, const std::string& number) {
  for (std::size_t at = body.find(number); at != std::string::npos; at = body.find(number, at + 1)) {
    const char before = at == 0 ? ' ' : body[at - 1];
    if (!std::isdigit(static_cast<unsigned char>(before)) && before != '.') return true;
  }
  return false;
}

// A readable wrong answer sharing no number with the key (so that an echo of it or a diagnosis
// quoting it cannot pass for the key): the first of a few plain ones the engine calls wrong.
std::string unrelatedWrongAnswer(const rotlab::exercise::Exercise& e) {
  for (const char* candidate : {"1,2,3", "1,0,0,0,1,0,0,0,1", "0,0,1,0,1,0,-1,0,0", "1,0,0,0", "0,1,0,0", "7", "1,2,3,4,5,6",
                                "0,0,1,1,0,0", "rotation", "not-orthogonal", "axis-angle 0,0,1 7"}) {
    try {
      if (!rotlab::exercise::check(e, candidate).correct) return candidate;
    } catch (const rotlab::exercise::AnswerError&) {
    }
  }
  return "";
}

TEST(ServeAccess, TheKeyNeverReachesAStudent) {
  RobustServer& rs = RobustServer::get();
  const rotlab::exercise::ExerciseFile file = rotlab::exercise::loadExerciseFile(kLectureFile);
  const std::string token = rs.join("curious");
  ASSERT_FALSE(token.empty());
  HttpConnection conn(rs.port());
  std::vector<std::pair<std::string, std::string>> seen;  // what the student got, per request
  const auto get = [&](const std::string& method, const std::string& target, const std::string& body) {
    const auto r = conn.request(method, target, body, token);
    EXPECT_TRUE(r) << method << " " << target;
    if (r) seen.emplace_back(method + " " + target + " " + body, r->body);
  };
  get("GET", "/", "");
  for (const std::string& f : staticFiles())
    if (f.find("/vendor/") == std::string::npos) get("GET", f, "");  // the pages' own files, not the libraries
  get("GET", "/api/exercises", "");
  for (const rotlab::exercise::Exercise& e : file.exercises) {
    const std::string wrong = unrelatedWrongAnswer(e);
    ASSERT_FALSE(wrong.empty()) << e.id;
    get("POST", "/api/answers", json{{"exercise", e.id}, {"answer", wrong}}.dump());
    get("POST", "/api/answers", json{{"exercise", e.id}, {"answer", "no idea"}}.dump());
  }
  get("POST", "/api/answers", json{{"exercise", "no-such-exercise"}, {"answer", "1,2,3"}}.dump());
  get("GET", "/api/answers", "");
  std::string questions;
  for (const rotlab::exercise::Exercise& e : file.exercises) {
    const rotlab::exercise::Statement st = rotlab::exercise::statement(e);
    questions += st.text + " " + st.answer_format;
    for (const auto& row : st.matrix)
      for (const std::string& entry : row) questions += " " + entry;
  }
  int searched = 0;
  for (const rotlab::exercise::Exercise& e : file.exercises)
    for (const std::string& n : keyNumbers(e, questions)) {
      ++searched;
      for (const auto& [request, body] : seen)
        EXPECT_FALSE(holdsNumber(body, n)) << "the key of " << e.id << " (" << n << ") in the reply to " << request;
    }
  EXPECT_GT(searched, 20) << "too few key numbers to search for";
  EXPECT_TRUE(rs.healthy());
}

}  // namespace
