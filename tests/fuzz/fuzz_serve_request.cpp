// Fuzz target: what `rotlab serve` reads from a request (app/serve/request_text.hpp, tokens.hpp).
// The first byte picks the reader, the rest is the bytes off the network: 0 the body of
// POST /api/join, 1 the body of POST /api/answers, 2 an Authorization header, 3 a name, 4 the
// `after` of the teacher feed, 5 a bearer token's shape.
// Properties: a refusal is a RequestError with status 400 and a message; an accepted name is
// valid UTF-8 of 1-64 code points without control characters; a join body is accepted exactly
// when its name is; a bearer token is a non-empty part of the header without spaces at its
// ends; a token's secret is 32 characters and its student id positive; `after` is >= 0 and
// reads back from its decimal text.

#include "fuzz_support.hpp"

#include "request_text.hpp"
#include "tokens.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace {

using namespace rotlab::serve;

/// Code points of valid UTF-8 (nlohmann's strict dump throws on anything else), or -1.
long codePoints(const std::string& text) {
  try {
    (void)nlohmann::json(text).dump();
  } catch (const nlohmann::json::exception&) {
    return -1;
  }
  long count = 0;
  for (unsigned char c : text) count += (c & 0xC0) != 0x80;
  return count;
}

template <typename Read>
bool refusedWith400(Read&& read, std::string_view input) {
  try {
    read();
    return false;
  } catch (const RequestError& e) {
    ROTLAB_FUZZ_CHECK(e.status() == 400, input);
    ROTLAB_FUZZ_CHECK(std::string_view(e.what()).size() > 0, input);
    return true;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view input = rotlab::fuzz::asText(data + 1, size - 1);
  switch (data[0] % 6) {
    case 0: {
      JoinRequest join;
      if (refusedWith400([&] { join = parseJoinRequest(input); }, input)) break;
      ROTLAB_FUZZ_CHECK(nameProblem(join.name).empty(), input);
      ROTLAB_FUZZ_CHECK(codePoints(join.name) >= 1 && codePoints(join.name) <= 64, input);
      // The same name in a body of our own is accepted again.
      ROTLAB_FUZZ_CHECK(parseJoinRequest(nlohmann::json({{"name", join.name}}).dump()).name == join.name, input);
      break;
    }
    case 1: {
      AnswerRequest answer;
      if (refusedWith400([&] { answer = parseAnswerRequest(input); }, input)) break;
      const std::string again = nlohmann::json({{"exercise", answer.exercise}, {"answer", answer.answer}}).dump();
      const AnswerRequest read_back = parseAnswerRequest(again);
      ROTLAB_FUZZ_CHECK(read_back.exercise == answer.exercise && read_back.answer == answer.answer, input);
      break;
    }
    case 2: {
      const auto token = bearerToken(input);
      if (!token) break;
      ROTLAB_FUZZ_CHECK(!token->empty() && token->front() != ' ' && token->back() != ' ', input);
      ROTLAB_FUZZ_CHECK(input.find(*token) != std::string_view::npos, input);
      break;
    }
    case 3: {
      const std::string name(input);
      const std::string problem = nameProblem(name);
      if (!problem.empty()) break;
      const long count = codePoints(name);
      ROTLAB_FUZZ_CHECK(count >= 1 && count <= 64, input);
      for (unsigned char c : name) ROTLAB_FUZZ_CHECK(c >= 0x20 && c != 0x7F, input);
      break;
    }
    case 4: {
      std::int64_t after = 0;
      if (refusedWith400([&] { after = parseAfterSeq(input); }, input)) break;
      ROTLAB_FUZZ_CHECK(after >= 0, input);
      ROTLAB_FUZZ_CHECK(parseAfterSeq(std::to_string(after)) == after, input);
      break;
    }
    default: {
      const auto token = parseToken(input);
      if (!token) break;
      ROTLAB_FUZZ_CHECK(token->secret.size() == kSecretHexDigits, input);
      ROTLAB_FUZZ_CHECK(token->teacher || token->student_id > 0, input);
      const std::string rebuilt = token->teacher ? teacherToken(token->secret) : studentToken(token->student_id, token->secret);
      ROTLAB_FUZZ_CHECK(rebuilt == input, input);
      ROTLAB_FUZZ_CHECK(equalInConstantTime(rebuilt, input), input);
      break;
    }
  }
  return 0;
}
