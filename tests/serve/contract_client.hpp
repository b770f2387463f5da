#pragma once
// Helpers of the contract tests: a server on lecture.json in a fresh folder, JSON requests.

#include "serve_process.hpp"

#include <rotlab/exercise/io.hpp>

#include <httplib.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <string>

namespace rotlab::serve_test {

inline const char* lectureFile() { return ROTLAB_SOURCE_DIR "/examples/exercises/lecture.json"; }

/// A fresh folder under the system's temporary folder, removed at the end.
struct TempFolder {
  TempFolder();
  ~TempFolder();
  std::filesystem::path path;
};

struct Reply {
  int status = 0;  // 0: no reply (connection failed)
  std::string body;
  nlohmann::json json;  // parsed body (null when not JSON)
  httplib::Headers headers;
  std::string header(const std::string& name) const;
};

/// One keep-alive connection to a server.
class Api {
 public:
  Api(const std::string& host, int port);
  Reply get(const std::string& path, const std::string& token = "", const httplib::Headers& extra = {});
  Reply post(const std::string& path, const std::string& body, const std::string& token = "");
  /// POST /api/join {"name": name}
  Reply join(const std::string& name);
  /// POST /api/answers {"exercise": id, "answer": answer}
  Reply answer(const std::string& token, const std::string& id, const std::string& answer);

 private:
  std::unique_ptr<httplib::Client> client_;
};

}  // namespace rotlab::serve_test
