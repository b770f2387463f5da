// Bearer tokens: see tokens.hpp.
#include "tokens.hpp"

#include <rotlab/error.hpp>
#include <rotlab/support/text.hpp>

#include <array>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace rotlab::serve {

std::string newSecret() {
  std::array<unsigned char, kSecretHexDigits / 2> bytes{};
  const int fd = ::open("/dev/urandom", O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw IoError(std::string("cannot open '/dev/urandom': ") + std::strerror(errno));
  std::size_t got = 0;
  while (got < bytes.size()) {
    const ssize_t n = ::read(fd, bytes.data() + got, bytes.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : EIO;
      ::close(fd);
      throw IoError(std::string("cannot read '/dev/urandom': ") + std::strerror(error));
    }
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  return support::lowerHex(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

bool equalInConstantTime(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  unsigned char difference = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    difference |= static_cast<unsigned char>(a[i] ^ b[i]);
  return difference == 0;
}

std::string teacherToken(std::string_view secret) { return "t-" + std::string(secret); }

std::string studentToken(std::int64_t student_id, std::string_view secret) {
  return "s" + std::to_string(student_id) + "-" + std::string(secret);
}

std::optional<ParsedToken> parseToken(std::string_view token) {
  const auto dash = token.find('-');
  if (dash == std::string_view::npos || dash == 0) return std::nullopt;
  ParsedToken parsed;
  parsed.secret = token.substr(dash + 1);
  if (parsed.secret.size() != kSecretHexDigits) return std::nullopt;
  const std::string_view id = token.substr(0, dash);
  if (id == "t") {
    parsed.teacher = true;
    return parsed;
  }
  if (id[0] != 's' || id.size() < 2 || id.size() > 19 || id[1] == '0') return std::nullopt;
  const auto [ptr, ec] = std::from_chars(id.data() + 1, id.data() + id.size(), parsed.student_id);
  if (ec != std::errc() || ptr != id.data() + id.size() || parsed.student_id <= 0) return std::nullopt;
  return parsed;
}

}  // namespace rotlab::serve
