// The teacher's routes of `rotlab serve` and a restart: a real server per test on its own db;
// the expected summary is computed here from the exercise file with rotlab::exercise.
#include "contract_client.hpp"

#include <rotlab/exercise/check.hpp>
#include <rotlab/exercise/exercise.hpp>
#include <rotlab/exercise/grade.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <netinet/in.h>

namespace rotlab::serve_test {
namespace {

using nlohmann::json;
namespace ex = rotlab::exercise;

const ex::Exercise& exerciseOf(const ex::ExerciseFile& file, const std::string& id) {
  for (const auto& e : file.exercises)
    if (e.id == id) return e;
  throw std::runtime_error("no exercise " + id);
}

struct Session {
  TempFolder folder;
  std::string db = (folder.path / "class.sqlite").string();
  ex::ExerciseFile file = ex::loadExerciseFile(lectureFile());
  std::vector<std::string> args() const { return {"--exercises", lectureFile(), "--db", db}; }
};

TEST(ServeTeacher, SummaryAndGradesAreTheReportOfEachBestAttempt) {
  Session s;
  ServeProcess server(s.args());
  ASSERT_TRUE(server.started) << server.output;
  Api a(server.host, server.port);
  const ex::Exercise& e = exerciseOf(s.file, "euler-80");
  const std::string right = ex::solve(e).text;
  const std::string reversed = "-19.15, 63.31, 70.85";
  const std::string first_wrong = "10, 20, 30";
  const std::string alice = a.join("alice").json["token"];
  const std::string bob = a.join("bob").json["token"];
  ASSERT_EQ(a.join("chris").status, 201);  // joined, never answers
  ASSERT_EQ(a.answer(alice, e.id, reversed).status, 200);
  ASSERT_EQ(a.answer(alice, e.id, right).status, 200);
  ASSERT_EQ(a.answer(alice, e.id, reversed).status, 200);  // a later worse attempt does not count
  ASSERT_EQ(a.answer(bob, e.id, first_wrong).status, 200);
  ASSERT_EQ(a.answer(bob, e.id, reversed).status, 200);  // 0 points as the first: the earliest counts

  const Reply summary = a.get("/api/teacher/summary", server.teacher_token);
  ASSERT_EQ(summary.status, 200) << summary.body;
  const json& students = summary.json["students"];
  ASSERT_EQ(students.size(), 3u);
  EXPECT_EQ(students[2]["student"], "chris");
  EXPECT_EQ(students[2]["answers"].size(), 0u);
  EXPECT_DOUBLE_EQ(students[2]["points"].get<double>(), 0.0);
  EXPECT_EQ(students[0]["student"], "alice");
  EXPECT_DOUBLE_EQ(students[0]["points"].get<double>(), e.points);
  ASSERT_EQ(students[0]["answers"].size(), 1u);
  EXPECT_EQ(students[0]["answers"][0]["answer"], right);
  EXPECT_EQ(students[1]["student"], "bob");
  EXPECT_DOUBLE_EQ(students[1]["points"].get<double>(), 0.0);
  EXPECT_EQ(students[1]["answers"][0]["answer"], first_wrong);
  // By hand: euler-80 answered by alice (right) and bob (wrong), every other exercise by nobody.
  for (const json& x : summary.json["exercises"]) {
    const bool euler80 = x["id"] == e.id;
    EXPECT_EQ(x["answered"], euler80 ? 2 : 0) << x["id"];
    EXPECT_EQ(x["correct"], euler80 ? 1 : 0) << x["id"];
  }
  // The same as `rotlab grade` makes of exactly these best attempts (the contract's definition).
  ex::AnswerSheet sheet;
  sheet.rows = {{1, "alice", e.id, right}, {2, "bob", e.id, first_wrong}};
  const ex::ClassReport expected = ex::grade(s.file.exercises, sheet);
  ASSERT_EQ(summary.json["exercises"].size(), expected.exercises.size());
  for (std::size_t i = 0; i < expected.exercises.size(); ++i) {
    EXPECT_EQ(summary.json["exercises"][i]["id"], expected.exercises[i].id);
    EXPECT_EQ(summary.json["exercises"][i]["answered"], expected.exercises[i].answered);
    EXPECT_EQ(summary.json["exercises"][i]["correct"], expected.exercises[i].correct);
  }
  EXPECT_EQ(summary.json["common_mistakes"].size(), expected.common_mistakes.size());
  EXPECT_DOUBLE_EQ(summary.json["max_points"].get<double>(), expected.max_points);

  const Reply csv = a.get("/api/teacher/grades.csv", server.teacher_token);
  ASSERT_EQ(csv.status, 200);
  EXPECT_EQ(csv.header("Content-Type").rfind("text/csv", 0), 0u);
  EXPECT_EQ(csv.body.rfind("line,student,exercise,answer,verdict,points,max_points,mistake,detail\n", 0), 0u);
  EXPECT_EQ(std::count(csv.body.begin(), csv.body.end(), '\n'), 3);
  EXPECT_NE(csv.body.find(",alice,euler-80,\"" + right + "\",correct,"), std::string::npos) << csv.body;
  EXPECT_NE(csv.body.find(",bob,euler-80,\"" + first_wrong + "\",wrong,"), std::string::npos) << csv.body;

  // ETag: unchanged -> 304; a new answer -> a new summary.
  const std::string etag = summary.header("ETag");
  ASSERT_FALSE(etag.empty());
  EXPECT_EQ(a.get("/api/teacher/summary", server.teacher_token, {{"If-None-Match", etag}}).status, 304);
  ASSERT_EQ(a.answer(bob, e.id, right).status, 200);
  const Reply changed = a.get("/api/teacher/summary", server.teacher_token, {{"If-None-Match", etag}});
  EXPECT_EQ(changed.status, 200);
  EXPECT_NE(changed.header("ETag"), etag);
  EXPECT_DOUBLE_EQ(changed.json["students"][1]["points"].get<double>(), e.points);
  EXPECT_EQ(server.stop(), 0) << server.output;
}

TEST(ServeTeacher, FeedAndInfoCountEveryAttemptInOrder) {
  Session s;
  ServeProcess server(s.args());
  ASSERT_TRUE(server.started) << server.output;
  Api a(server.host, server.port);
  const ex::Exercise& e = exerciseOf(s.file, "euler-80");
  const std::string token = a.join("carol").json["token"];
  a.join("dave");
  const std::vector<std::string> answers = {"1, 2, 3", "-19.15, 63.31, 70.85", ex::solve(e).text};
  for (const auto& answer : answers) ASSERT_EQ(a.answer(token, e.id, answer).status, 200);
  const Reply feed = a.get("/api/teacher/answers?after=0", server.teacher_token);
  ASSERT_EQ(feed.status, 200) << feed.body;
  ASSERT_EQ(feed.json["answers"].size(), answers.size());
  std::int64_t previous = 0;
  for (std::size_t i = 0; i < answers.size(); ++i) {
    const json& item = feed.json["answers"][i];
    EXPECT_GT(item["seq"].get<std::int64_t>(), previous);
    previous = item["seq"];
    EXPECT_EQ(item["student"], "carol");
    EXPECT_EQ(item["attempt"], static_cast<int>(i + 1));
    EXPECT_EQ(item["answer"], answers[i]);
    const ex::Verdict v = ex::check(e, answers[i]);
    EXPECT_EQ(item["correct"], v.correct);
    if (v.diagnosis) {
      EXPECT_EQ(item["mistake"], ex::info(v.diagnosis->mistake).id);
      EXPECT_EQ(item["mistake_title"], ex::info(v.diagnosis->mistake).title);
    } else {
      EXPECT_TRUE(item["mistake"].is_null());
    }
  }
  EXPECT_EQ(feed.json["last"], previous);
  const Reply later = a.get("/api/teacher/answers?after=" + std::to_string(previous), server.teacher_token);
  EXPECT_EQ(later.json["answers"].size(), 0u);
  EXPECT_EQ(later.json["last"], previous);
  const Reply tail = a.get("/api/teacher/answers?after=" + feed.json["answers"][0]["seq"].dump(), server.teacher_token);
  EXPECT_EQ(tail.json["answers"].size(), answers.size() - 1);
  EXPECT_EQ(a.get("/api/teacher/answers?after=-1", server.teacher_token).status, 400);
  EXPECT_EQ(a.get("/api/teacher/answers?after=x", server.teacher_token).status, 400);
  const Reply info = a.get("/api/teacher/info", server.teacher_token);
  EXPECT_EQ(info.json["students"], 2);
  EXPECT_EQ(info.json["answers"], 3);
  EXPECT_EQ(server.stop(), 0) << server.output;
}

TEST(ServeRestart, TheSameDbContinuesTheSession) {
  Session s;
  const ex::Exercise& e = exerciseOf(s.file, "euler-80");
  std::string token, teacher;
  {
    ServeProcess server(s.args());
    ASSERT_TRUE(server.started) << server.output;
    Api a(server.host, server.port);
    token = a.join("erin").json["token"];
    ASSERT_EQ(a.answer(token, e.id, "1, 2, 3").status, 200);
    teacher = server.teacher_token;
    ASSERT_EQ(server.stop(2), 0) << server.output;  // SIGINT
  }
  ServeProcess again(s.args());
  ASSERT_TRUE(again.started) << again.output;
  EXPECT_EQ(again.teacher_token, teacher);
  Api a(again.host, again.port);
  const Reply mine = a.get("/api/answers", token);
  ASSERT_EQ(mine.status, 200) << mine.body;
  ASSERT_EQ(mine.json["answers"].size(), 1u);
  EXPECT_EQ(mine.json["answers"][0]["answer"], "1, 2, 3");
  EXPECT_EQ(a.join("erin").status, 409);
  const Reply next = a.answer(token, e.id, ex::solve(e).text);
  EXPECT_EQ(next.json["attempt"], 2);
  const Reply summary = a.get("/api/teacher/summary", teacher);
  ASSERT_EQ(summary.json["students"].size(), 1u);
  EXPECT_DOUBLE_EQ(summary.json["students"][0]["points"].get<double>(), e.points);
  EXPECT_EQ(again.stop(), 0) << again.output;
}

TEST(ServeRestart, ADbOfAnotherExerciseFileIsRefused) {
  Session s;
  {
    ServeProcess server(s.args());
    ASSERT_TRUE(server.started) << server.output;
    EXPECT_EQ(server.stop(), 0);
  }
  const std::string other = (s.folder.path / "other.json").string();
  std::ofstream(other) << R"({"exercises": [{"id": "rx", "kind": "basic-rotation", "axis": "x", "angle_deg": 30}]})";
  ServeProcess refused({"--exercises", other, "--db", s.db});
  EXPECT_FALSE(refused.started);
  EXPECT_EQ(refused.exit_status, 2);
  EXPECT_NE(refused.output.find("lecture.json"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("other.json"), std::string::npos) << refused.output;
}

// A --db in a folder that does not exist is refused (exit 1, the folder named), and no folder
// is made: a typo must not create folders. Without --db, rotlab's own folder is made.
TEST(ServeStart, ADbInAMissingFolderIsRefused) {
  Session s;
  const std::filesystem::path missing = s.folder.path / "no such folder";
  ServeProcess refused({"--exercises", lectureFile(), "--db", (missing / "class.sqlite").string()});
  EXPECT_FALSE(refused.started);
  EXPECT_EQ(refused.exit_status, 1);
  EXPECT_NE(refused.output.find("does not exist"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find(missing.string()), std::string::npos) << refused.output;
  EXPECT_FALSE(std::filesystem::exists(missing));
}

// --bind takes an IP address: text meant as one (digits and dots, or a colon) that is not one
// is refused by name before anything is opened, with --port 0 as with a fixed port; the port
// is a whole number in 0 ... 65535.
TEST(ServeStart, ABindThatIsNotAnIpAddressIsRefused) {
  for (const std::string bind : {"999.1.1.1", "1.2.3", "256.0.0.1", "::zz", "1.2.3.4.5", "fe80::zz%lo"}) {
    for (const bool port_zero : {true, false}) {
      SCOPED_TRACE(bind + (port_zero ? " --port 0" : " --port 8081"));
      Session s;
      std::vector<std::string> args = {"--exercises", lectureFile(), "--db", s.db, "--bind", bind};
      if (!port_zero) args.insert(args.end(), {"--port", "8081"});
      ServeProcess refused(args, port_zero);
      EXPECT_FALSE(refused.started);
      EXPECT_EQ(refused.exit_status, 2);
      EXPECT_NE(refused.output.find("--bind '" + bind + "' is not a valid IP address"), std::string::npos) << refused.output;
      EXPECT_EQ(refused.output.find("no free port"), std::string::npos) << refused.output;
      EXPECT_FALSE(std::filesystem::exists(s.db));
    }
  }
  // An IPv6 address with its interface (zone) after % is an address: not refused as text,
  // whatever the system then says of binding it.
  {
    Session zone;
    ServeProcess link_local({"--exercises", lectureFile(), "--db", zone.db, "--bind", "fe80::1%lo"});
    EXPECT_EQ(link_local.output.find("not a valid IP address"), std::string::npos) << link_local.output;
  }
  ServeProcess port({"--exercises", lectureFile(), "--port", "http"}, false);
  EXPECT_FALSE(port.started);
  EXPECT_EQ(port.exit_status, 2);
  EXPECT_NE(port.output.find("--port: must be a whole number from 0 to 65535, got 'http'"), std::string::npos) << port.output;
  Session s;
  ServeProcess valid({"--exercises", lectureFile(), "--db", s.db, "--bind", "127.0.0.1"});
  EXPECT_TRUE(valid.started) << valid.output;
}

// A personal key (every exercise names its student) holds one variant set per student; the
// server poses one set to the class, so it refuses the file and names it.
TEST(ServeStart, APersonalKeyIsRefused) {
  Session s;
  const std::string personal = (s.folder.path / "personal-key.json").string();
  std::ofstream(personal) << R"({"exercises": [)"
                             R"({"id": "1", "student": "ada", "kind": "basic-rotation", "axis": "x", "angle_deg": 30},)"
                             R"({"id": "1", "student": "emmy", "kind": "basic-rotation", "axis": "y", "angle_deg": 40}]})";
  ServeProcess refused({"--exercises", personal, "--db", s.db});
  EXPECT_FALSE(refused.started);
  EXPECT_EQ(refused.exit_status, 2);
  EXPECT_NE(refused.output.find("personal-key.json"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("personal key"), std::string::npos) << refused.output;
}

/// The interface of the IPv4 default route (/proc/net/route: destination 0, mask 0), or "".
std::string defaultRouteInterface() {
  std::ifstream routes("/proc/net/route");
  std::string line;
  std::getline(routes, line);  // the header
  while (std::getline(routes, line)) {
    std::istringstream fields(line);
    std::string iface, destination, gateway, flags, refcnt, use, metric, mask;
    if (fields >> iface >> destination >> gateway >> flags >> refcnt >> use >> metric >> mask &&
        destination == "00000000" && mask == "00000000")
      return iface;
  }
  return {};
}

std::vector<std::string> ipv4AddressesOf(const std::string& iface) {
  std::vector<std::string> found;
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return found;
  for (const ifaddrs* a = list; a; a = a->ifa_next) {
    if (!a->ifa_addr || a->ifa_addr->sa_family != AF_INET || iface != a->ifa_name) continue;
    char text[INET_ADDRSTRLEN] = {};
    inet_ntop(AF_INET, &reinterpret_cast<const sockaddr_in*>(a->ifa_addr)->sin_addr, text, sizeof text);
    found.emplace_back(text);
  }
  freeifaddrs(list);
  return found;
}

TEST(ServeBind, AnyAddressPrintsAReachableAddressOfThisMachine) {
  Session s;
  ServeProcess server({"--exercises", lectureFile(), "--db", s.db, "--bind", "0.0.0.0"});
  ASSERT_TRUE(server.started) << server.output;
  EXPECT_NE(server.host, "0.0.0.0");
  Api a(server.host, server.port);
  EXPECT_EQ(a.get("/").status, 200) << server.host;
  EXPECT_EQ(server.stop(), 0);
  // With a default route, the printed address is one of that route's interface (the kernel's
  // table read here, the interface's addresses from getifaddrs), not any interface up.
  const std::string iface = defaultRouteInterface();
  if (iface.empty()) GTEST_SKIP() << "no IPv4 default route on this machine";
  const std::vector<std::string> addresses = ipv4AddressesOf(iface);
  EXPECT_NE(std::find(addresses.begin(), addresses.end(), server.host), addresses.end())
      << server.host << " is not an address of " << iface << ", the default route's interface";
}

}  // namespace
}  // namespace rotlab::serve_test
