// `rotlab serve` against hostile HTTP: malformed request lines and garbage bytes, a 1 MB header
// and 10,000 headers, slow clients (one byte a second) and a Content-Length larger than the
// body, a body over 64 KiB, and more than 20 answers a second from one student. After each the
// server must still answer a normal request.
#include "robust_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace rotlab::serve_test;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using nlohmann::json;

// An error reply as the contract wants it: a 4xx status and a JSON {"error": ...} body.
::testing::AssertionResult isClientError(const HttpResponse& r) {
  if (r.status < 400 || r.status >= 500) return ::testing::AssertionFailure() << "status " << r.status << " " << r.body.substr(0, 200);
  if (!r.isJsonError()) return ::testing::AssertionFailure() << "status " << r.status << " without a JSON error: " << r.body.substr(0, 200);
  return ::testing::AssertionSuccess();
}

TEST(ServeRobust, MalformedRequestsGetAClientErrorOrAClose) {
  RobustServer& rs = RobustServer::get();
  std::mt19937_64 random(20261217);
  std::string garbage(8192, '\0');
  for (char& c : garbage) c = static_cast<char>(random() & 0xff);
  const std::vector<std::string> cases = {
      "GARBAGE\r\n\r\n",
      "GET\r\n\r\n",
      "GET / HTTP/9.9\r\nHost: x\r\n\r\n",
      "GET / FOO/1.1\r\nHost: x\r\n\r\n",
      "GET /" + std::string(20000, 'a') + " HTTP/1.1\r\nHost: x\r\n\r\n",
      "POST /api/join HTTP/1.1\r\nHost: x\r\nContent-Length: -5\r\n\r\n",
      "POST /api/join HTTP/1.1\r\nHost: x\r\nContent-Length: abc\r\n\r\n{}",
      "POST /api/join HTTP/1.1\r\nHost: x\r\nContent-Length: 99999999999999999999999999\r\n\r\n{}",
      "POST /api/join HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: chunked\r\n\r\nzz\r\nhello\r\n0\r\n\r\n",
      "POST /api/join HTTP/1.1\r\nHost: x\r\nContent-Length: 12\r\n\r\n{\"name\": [1]",
      std::string("\x16\x03\x01\x02\x00\x01\x00\x01\xfc\x03\x03", 11),  // a TLS ClientHello on the plain port
      garbage,
      "\r\n\r\n\r\n" + garbage,
  };
  // All at once. A case that does not end its head with an empty line closes its sending side,
  // so that it does not wait for the server's read timeout; the others wait for the reply.
  std::vector<std::unique_ptr<HttpConnection>> conns;
  for (const std::string& bytes : cases) {
    conns.push_back(std::make_unique<HttpConnection>(rs.port()));
    conns.back()->sendRaw(bytes);
    if (bytes.find("\r\n\r\n") == std::string::npos) conns.back()->shutdownWrite();
  }
  const auto sent = Clock::now();
  for (std::size_t i = 0; i < cases.size(); ++i) {
    SCOPED_TRACE("case " + std::to_string(i) + ": " + json(cases[i].substr(0, 60)).dump(-1, ' ', false, json::error_handler_t::replace));
    const auto r = conns[i]->readResponse();
    if (r) {
      EXPECT_TRUE(isClientError(*r));
    }
    std::printf("malformed case %zu: %s after %.2f s\n", i, r ? std::to_string(r->status).c_str() : "closed without a reply",
                std::chrono::duration<double>(Clock::now() - sent).count());
  }
  EXPECT_TRUE(rs.healthy());
}

TEST(ServeRobust, HugeHeadersAreRefusedOrSurvived) {
  RobustServer& rs = RobustServer::get();
  const std::string token = rs.join("huge");
  ASSERT_FALSE(token.empty());
  {
    HttpConnection conn(rs.port());
    conn.sendRaw(formatRequest("GET", "/api/exercises", rs.port(), "", token, {{"X-Big", std::string(1 << 20, 'a')}}));
    const auto r = conn.readResponse();
    if (r) {
      EXPECT_TRUE(isClientError(*r)) << "a 1 MB header must be refused";
    }
    std::printf("a 1 MB header: %s\n", r ? std::to_string(r->status).c_str() : "closed without a reply");
  }
  EXPECT_TRUE(rs.healthy());
  {
    std::vector<std::pair<std::string, std::string>> many;
    for (int i = 0; i < 10000; ++i) many.emplace_back("X-Header-" + std::to_string(i), "value");
    HttpConnection conn(rs.port());
    const auto start = Clock::now();
    conn.sendRaw(formatRequest("GET", "/api/exercises", rs.port(), "", token, many));
    const auto r = conn.readResponse();
    if (r) {
      EXPECT_TRUE(r->status == 200 || isClientError(*r)) << r->status;
    }
    std::printf("10,000 headers: %s\n", r ? std::to_string(r->status).c_str() : "closed without a reply");
    EXPECT_LT(Clock::now() - start, 5s) << "10,000 headers took the server too long";
  }
  EXPECT_TRUE(rs.healthy());
}

// Slow clients, one byte a second of an endless header, and a request whose Content-Length
// promises more than it sends, all at once: normal clients are answered meanwhile, and the
// server cuts every one of them within the deadline.
TEST(ServeRobust, SlowClientsDoNotBlockOthersAndAreCut) {
  RobustServer& rs = RobustServer::get();
  constexpr int kSlowClients = 40;  // more than a small worker pool
  constexpr auto kCutDeadline = 20s;
  struct Slow {
    std::unique_ptr<HttpConnection> conn;
    std::string bytes;
    std::size_t sent = 0;
    bool cut = false;
    Clock::duration cut_after{};
  };
  std::vector<Slow> slow(kSlowClients + 1);
  for (int i = 0; i < kSlowClients; ++i)
    slow[static_cast<std::size_t>(i)] = {std::make_unique<HttpConnection>(rs.port()),
                                         "GET /api/exercises HTTP/1.1\r\nHost: x\r\nX-Slow: " + std::string(200, 'a'), 0, false, {}};
  // The short body: Content-Length 100, 22 bytes sent, then silence.
  slow.back() = {std::make_unique<HttpConnection>(rs.port()), "", 0, false, {}};
  ASSERT_TRUE(slow.back().conn->sendRaw(
      "POST /api/join HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: 100\r\n\r\n{\"name\": \"short-body\"}"));
  const auto start = Clock::now();
  std::thread dripper([&] {
    while (Clock::now() - start < kCutDeadline) {
      bool all_cut = true;
      for (Slow& s : slow) {
        if (s.cut) continue;
        if (s.conn->closedByPeerWithin(0ms)) {
          s.cut = true;
          s.cut_after = Clock::now() - start;
          continue;
        }
        all_cut = false;
        if (s.sent < s.bytes.size() && s.conn->sendRaw(s.bytes.substr(s.sent, 1))) ++s.sent;
      }
      if (all_cut) return;
      std::this_thread::sleep_for(1s);
    }
  });
  std::this_thread::sleep_for(1500ms);
  Clock::duration slowest{};
  for (int i = 0; i < 10; ++i) {
    const auto t0 = Clock::now();
    EXPECT_TRUE(rs.healthy()) << "a normal client while " << kSlowClients << " slow ones are connected";
    slowest = std::max(slowest, Clock::now() - t0);
  }
  EXPECT_LT(slowest, 1s) << "a normal request waited behind the slow clients";
  dripper.join();
  Clock::duration last_cut{};
  int cut = 0;
  for (const Slow& s : slow) {
    cut += s.cut ? 1 : 0;
    last_cut = std::max(last_cut, s.cut_after);
  }
  EXPECT_EQ(cut, kSlowClients + 1) << "slow clients still connected after "
                                   << std::chrono::duration_cast<std::chrono::seconds>(kCutDeadline).count() << " s";
  std::printf("slow clients: %d of %d cut, the last after %.1f s; the slowest normal request took %.1f ms\n", cut, kSlowClients + 1,
              std::chrono::duration<double>(last_cut).count(), std::chrono::duration<double, std::milli>(slowest).count());
  // The short body never became a student: the name is still free.
  HttpConnection conn(rs.port());
  const auto joined = conn.request("POST", "/api/join", json{{"name", "short-body"}}.dump());
  ASSERT_TRUE(joined);
  EXPECT_EQ(joined->status, 201) << joined->body;
  EXPECT_TRUE(rs.healthy());
}

TEST(ServeRobust, BodyOver64KiBGets413Json) {
  RobustServer& rs = RobustServer::get();
  const std::string token = rs.join("big-body");
  ASSERT_FALSE(token.empty());
  const std::string over = json{{"exercise", "rx-30"}, {"answer", std::string(65 * 1024, '1')}}.dump();
  ASSERT_GT(over.size(), 64u * 1024u);
  for (const std::string& target : {std::string("/api/answers"), std::string("/api/join")}) {
    HttpConnection conn(rs.port());
    const auto r = conn.request("POST", target, target == "/api/join" ? json{{"name", std::string(65 * 1024, 'n')}}.dump() : over, token);
    ASSERT_TRUE(r) << target;
    EXPECT_EQ(r->status, 413) << target << " " << r->body.substr(0, 200);
    EXPECT_TRUE(r->isJsonError()) << target << " " << r->body.substr(0, 200);
  }
  // Just under the limit is read (and, not being an answer, refused as one: not 413).
  HttpConnection conn(rs.port());
  const auto under = conn.request("POST", "/api/answers", json{{"exercise", "rx-30"}, {"answer", std::string(60 * 1024, '1')}}.dump(), token);
  ASSERT_TRUE(under);
  EXPECT_NE(under->status, 413);
  EXPECT_TRUE(rs.healthy());
}

TEST(ServeRobust, MoreThan20AnswersASecondGet429Json) {
  RobustServer& rs = RobustServer::get();
  const std::string token = rs.join("fast");
  ASSERT_FALSE(token.empty());
  const PlannedAnswers& p = rs.plan().front();
  const std::string body = json{{"exercise", p.id}, {"answer", p.wrong}}.dump();
  HttpConnection conn(rs.port());
  int ok = 0, limited = 0;
  const auto start = Clock::now();
  for (int i = 0; i < 25; ++i) {
    const auto r = conn.request("POST", "/api/answers", body, token);
    ASSERT_TRUE(r) << "answer " << i;
    if (r->status == 200) ++ok;
    else if (r->status == 429) {
      ++limited;
      EXPECT_TRUE(r->isJsonError()) << r->body;
    } else ADD_FAILURE() << "answer " << i << ": " << r->status << " " << r->body;
  }
  const auto elapsed = Clock::now() - start;
  EXPECT_GE(limited, 1) << "25 answers in " << std::chrono::duration<double>(elapsed).count() << " s, none limited";
  if (elapsed < 1s) {
    EXPECT_LE(ok, 20);
  }
  EXPECT_GE(ok, 1);
  std::this_thread::sleep_for(1100ms);  // the limit is per second: the student may answer again
  const auto again = conn.request("POST", "/api/answers", body, token);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 200) << again->body;
  EXPECT_TRUE(rs.healthy());
}

}  // namespace
