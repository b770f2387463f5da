// Helpers of the contract tests: see contract_client.hpp.
#include "contract_client.hpp"

#include <random>

namespace rotlab::serve_test {

TempFolder::TempFolder() {
  std::random_device random;
  path = std::filesystem::temp_directory_path() / ("rotlab-serve-test-" + std::to_string(random()) + std::to_string(random()));
  std::filesystem::create_directories(path);
}

TempFolder::~TempFolder() {
  std::error_code ec;
  std::filesystem::remove_all(path, ec);
}

std::string Reply::header(const std::string& name) const {
  const auto it = headers.find(name);
  return it == headers.end() ? "" : it->second;
}

namespace {
Reply toReply(const httplib::Result& result) {
  Reply reply;
  if (!result) return reply;
  reply.status = result->status;
  reply.body = result->body;
  reply.headers = result->headers;
  reply.json = nlohmann::json::parse(reply.body, nullptr, false);
  if (reply.json.is_discarded()) reply.json = nullptr;
  return reply;
}

httplib::Headers bearer(const std::string& token) {
  if (token.empty()) return {};
  return {{"Authorization", "Bearer " + token}};
}
}  // namespace

Api::Api(const std::string& host, int port) : client_(std::make_unique<httplib::Client>(host, port)) {
  client_->set_keep_alive(true);
  client_->set_read_timeout(20, 0);
}

Reply Api::get(const std::string& path, const std::string& token, const httplib::Headers& extra) {
  httplib::Headers headers = bearer(token);
  headers.insert(extra.begin(), extra.end());
  return toReply(client_->Get(path.c_str(), headers));
}

Reply Api::post(const std::string& path, const std::string& body, const std::string& token) {
  return toReply(client_->Post(path.c_str(), bearer(token), body, "application/json"));
}

Reply Api::join(const std::string& name) { return post("/api/join", nlohmann::json({{"name", name}}).dump()); }

Reply Api::answer(const std::string& token, const std::string& id, const std::string& answer) {
  return post("/api/answers", nlohmann::json({{"exercise", id}, {"answer", answer}}).dump(), token);
}

}  // namespace rotlab::serve_test
