#pragma once
// What `rotlab serve` reads from a request, as plain C++ (no HTTP): the JSON bodies of
// POST /api/join and POST /api/answers, student names, the bearer token of the Authorization
// header and the `after` sequence number of the teacher's feed. Every function takes bytes as
// they came off the network (any length, any bytes) and either returns the value or throws
// RequestError with the HTTP status and a message for the client.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace rotlab::serve {

/// A request the server refuses: `status` (400, 401, 404, ...) and a message for {"error"}.
class RequestError : public std::runtime_error {
 public:
  RequestError(int status, const std::string& message) : std::runtime_error(message), status_(status) {}
  int status() const noexcept { return status_; }

 private:
  int status_;
};

inline constexpr std::size_t kNameMaxCodePoints = 64;

/// Why `name` is not a student name, or "" when it is one: valid UTF-8 of 1-64 code points,
/// no control characters (U+0000-U+001F, U+007F-U+009F), not only white space.
std::string nameProblem(std::string_view name);

struct JoinRequest {
  std::string name;
};
/// {"name": "..."}: a JSON object with exactly that member, a valid name. Throws RequestError
/// 400 (not JSON, another shape, a bad name).
JoinRequest parseJoinRequest(std::string_view body);

struct AnswerRequest {
  std::string exercise;  // the exercise id (a JSON number is taken as its decimal text)
  std::string answer;
};
/// {"exercise": ID, "answer": TEXT}: exactly these members. Throws RequestError 400.
AnswerRequest parseAnswerRequest(std::string_view body);

/// The token of "Bearer TOKEN" (scheme case-insensitive, one or more spaces), or nullopt
/// when the header is absent, another scheme or empty.
std::optional<std::string_view> bearerToken(std::string_view authorization);

/// `after` of the teacher feed: decimal digits of a number 0 ... 2^63 - 1; "" means 0.
/// Throws RequestError 400 otherwise.
std::int64_t parseAfterSeq(std::string_view text);

}  // namespace rotlab::serve
