#pragma once
// Long walks under the sanitizers. The AddressSanitizer build runs the same tests several
// times slower, and CI runs them there after the release build has run every case, so a test
// that walks a long list (every step of the shipped lecture, thirty kill rounds, 10^5 batch
// lines) walks an even sample of it in that build. The release build always walks it all.

#include <cstddef>
#include <vector>

namespace rotlab::test {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitizedBuild = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif
#else
inline constexpr bool kSanitizedBuild = false;
#endif

/// `release` in the release build, `sanitized` under the sanitizers.
constexpr std::size_t sanitizedOr(std::size_t release, std::size_t sanitized) {
  return kSanitizedBuild ? sanitized : release;
}

/// The 1-based numbers 1..count; under the sanitizers only 1, every `stride`-th after it and
/// count (so the first and the last are always walked).
inline std::vector<int> numbersToWalk(int count, int stride = 4) {
  std::vector<int> numbers;
  for (int n = 1; n <= count; ++n)
    if (!kSanitizedBuild || n == count || (n - 1) % stride == 0) numbers.push_back(n);
  return numbers;
}

}  // namespace rotlab::test
