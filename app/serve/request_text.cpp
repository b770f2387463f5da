// Request bodies, names, bearer tokens: see request_text.hpp.
#include "request_text.hpp"

#include <rotlab/support/text.hpp>

#include <nlohmann/json.hpp>

#include <charconv>
#include <limits>

namespace rotlab::serve {
namespace {

using nlohmann::json;

/// Decodes one UTF-8 sequence at `text[i]`; returns the code point and advances `i`, or
/// nullopt for an ill-formed sequence (overlong, surrogate, above U+10FFFF, truncated).
std::optional<char32_t> decodeUtf8(std::string_view text, std::size_t& i) {
  const support::Utf8Sequence sequence = support::utf8SequenceAt(text, i);
  if (!sequence.valid) return std::nullopt;
  i += sequence.length;
  return sequence.code_point;
}

/// Unicode's White_Space property.
bool isWhiteSpace(char32_t cp) {
  return (cp >= 0x09 && cp <= 0x0D) || cp == 0x20 || cp == 0x85 || cp == 0xA0 || cp == 0x1680 ||
         (cp >= 0x2000 && cp <= 0x200A) || cp == 0x2028 || cp == 0x2029 || cp == 0x202F || cp == 0x205F ||
         cp == 0x3000;
}

bool isControl(char32_t cp) { return cp <= 0x1F || (cp >= 0x7F && cp <= 0x9F); }

/// The body as a JSON object with exactly the members `names`; throws RequestError 400.
json parseObject(std::string_view body, std::initializer_list<const char*> names) {
  json j = json::parse(body.begin(), body.end(), nullptr, false);
  if (j.is_discarded()) throw RequestError(400, "the body is not JSON");
  std::string expected;
  for (const char* n : names) expected += std::string(expected.empty() ? "" : ", ") + "\"" + n + "\"";
  if (!j.is_object()) throw RequestError(400, "the body must be a JSON object with " + expected);
  for (const auto& [key, value] : j.items()) {
    bool known = false;
    for (const char* n : names) known = known || key == n;
    if (!known) throw RequestError(400, "unknown member \"" + key + "\" (expected " + expected + ")");
  }
  for (const char* n : names)
    if (!j.contains(n)) throw RequestError(400, std::string("missing member \"") + n + "\" (expected " + expected + ")");
  return j;
}

}  // namespace

std::string nameProblem(std::string_view name) {
  std::size_t count = 0;
  bool only_space = true;
  for (std::size_t i = 0; i < name.size();) {
    const auto cp = decodeUtf8(name, i);
    if (!cp) return "the name is not valid UTF-8";
    if (isControl(*cp)) return "the name contains a control character";
    only_space = only_space && isWhiteSpace(*cp);
    if (++count > kNameMaxCodePoints) return "the name is longer than 64 characters";
  }
  if (count == 0) return "the name is empty";
  if (only_space) return "the name is only white space";
  return {};
}

JoinRequest parseJoinRequest(std::string_view body) {
  const json j = parseObject(body, {"name"});
  if (!j["name"].is_string()) throw RequestError(400, "\"name\" must be a string");
  JoinRequest request{j["name"].get<std::string>()};
  if (const std::string problem = nameProblem(request.name); !problem.empty()) throw RequestError(400, problem);
  return request;
}

AnswerRequest parseAnswerRequest(std::string_view body) {
  const json j = parseObject(body, {"exercise", "answer"});
  AnswerRequest request;
  const json& id = j["exercise"];
  if (id.is_string()) request.exercise = id.get<std::string>();
  else if (id.is_number_unsigned()) request.exercise = std::to_string(id.get<std::uint64_t>());
  else throw RequestError(400, "\"exercise\" must be an exercise id (a string)");
  if (!j["answer"].is_string()) throw RequestError(400, "\"answer\" must be a string");
  request.answer = j["answer"].get<std::string>();
  return request;
}

std::optional<std::string_view> bearerToken(std::string_view authorization) {
  constexpr std::string_view kScheme = "bearer";
  if (authorization.size() <= kScheme.size()) return std::nullopt;
  for (std::size_t i = 0; i < kScheme.size(); ++i)
    if ((authorization[i] | 0x20) != kScheme[i]) return std::nullopt;
  std::size_t i = kScheme.size();
  if (authorization[i] != ' ') return std::nullopt;
  while (i < authorization.size() && authorization[i] == ' ') ++i;
  std::size_t end = authorization.size();
  while (end > i && authorization[end - 1] == ' ') --end;
  if (end == i) return std::nullopt;
  return authorization.substr(i, end - i);
}

std::int64_t parseAfterSeq(std::string_view text) {
  if (text.empty()) return 0;
  std::int64_t value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size() || value < 0 || text[0] == '+' || text[0] == '-')
    throw RequestError(400, "\"after\" must be a sequence number (0 or more)");
  return value;
}

}  // namespace rotlab::serve
