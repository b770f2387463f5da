#pragma once
// One `rotlab serve` for all robustness tests of a program: started on first use on a fresh
// --db with examples/exercises/lecture.json, stopped when the program exits.
#include "contract_client.hpp"
#include "robust_support.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <stdexcept>
#include <string>

namespace rotlab::serve_test {

inline const std::filesystem::path kLectureFile = ROTLAB_SOURCE_DIR "/examples/exercises/lecture.json";

class RobustServer {
 public:
  static RobustServer& get() {
    static RobustServer instance;
    return instance;
  }
  ServeProcess& server() { return *server_; }
  int port() const { return server_->port; }
  const std::vector<PlannedAnswers>& plan() const { return plan_; }

  /// Joins a new student (a unique name from `prefix`) and returns its token ("" on failure).
  std::string join(const std::string& prefix) {
    HttpConnection conn(port());
    const std::string name = prefix + "-" + std::to_string(++joined_);
    const auto r = conn.request("POST", "/api/join", nlohmann::json{{"name", name}}.dump());
    if (!r || r->status != 201 || !r->json()) return "";
    return r->json()->value("token", "");
  }

  /// The server process is alive and answers a normal request on a new connection in time.
  ::testing::AssertionResult healthy() {
    if (!processAlive(server_->pid)) return ::testing::AssertionFailure() << "the server exited";
    HttpConnection conn(port(), std::chrono::milliseconds(5000));
    const auto r = conn.request("GET", "/api/exercises", "", health_token_);
    if (!r) return ::testing::AssertionFailure() << "no reply to GET /api/exercises";
    if (r->status != 200) return ::testing::AssertionFailure() << "GET /api/exercises: " << r->status << " " << r->body;
    return ::testing::AssertionSuccess();
  }

 private:
  RobustServer() : plan_(planAnswers(kLectureFile)) {
    server_ = std::make_unique<ServeProcess>(std::vector<std::string>{"--exercises", kLectureFile.string(), "--db", (dir_.path / "robust.db").string()});
    if (!server_->started) throw std::runtime_error("rotlab serve did not start: " + server_->output);
    health_token_ = join("health");
  }
  TempFolder dir_;
  std::vector<PlannedAnswers> plan_;
  std::unique_ptr<ServeProcess> server_;
  std::string health_token_;
  int joined_ = 0;
};

}  // namespace rotlab::serve_test
