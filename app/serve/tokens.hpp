#pragma once
// Bearer tokens of `rotlab serve`. A token is "<id part>-<secret>": the id part names whose
// token it is and is not secret ("t" for the teacher, "s<ID>" for student ID), the secret is
// 128 random bits from /dev/urandom as 32 lowercase hex digits. The server looks a token up by
// its id part and compares the secret in constant time (no early exit on the first difference).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace rotlab::serve {

inline constexpr std::size_t kSecretHexDigits = 32;  // 128 bits

/// 128 bits from /dev/urandom as 32 hex digits; throws IoError when it cannot be read.
std::string newSecret();

/// True when both are equal; the time depends on the lengths only, not on where they differ.
bool equalInConstantTime(std::string_view a, std::string_view b);

std::string teacherToken(std::string_view secret);
std::string studentToken(std::int64_t student_id, std::string_view secret);

struct ParsedToken {
  bool teacher = false;
  std::int64_t student_id = 0;  // when not teacher
  std::string_view secret;
};
/// Splits a token; nullopt when it does not have the shape of one (any bytes accepted).
std::optional<ParsedToken> parseToken(std::string_view token);

}  // namespace rotlab::serve
