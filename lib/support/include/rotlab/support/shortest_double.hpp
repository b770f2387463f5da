#pragma once
// The shortest decimal text of a double: what std::to_chars(first, last, value) writes, in a
// third of libstdc++'s time for the numbers rotlab prints (|value| < 2^53).
//
// Digits: Giulietti's Schubfach ("The Schubfach way to render doubles", 2021): of the decimals
// inside the value's rounding interval (the reals that read back as it), the one with the
// fewest digits, of those the closest, ties to even. Notation: fixed unless scientific is
// shorter ("1e+05", "0.0001" -> "1e-04"), as std::to_chars chooses without a format.
// Standard C++ only.

#include <array>
#include <cstddef>
#include <cstdint>

namespace rotlab::support {

/// The longest text shortestChars writes (sign, 17 digits, point, "e-308").
inline constexpr std::size_t kShortestDoubleChars = 24;
/// The room shortestChars needs at `out`: it writes digits in fixed-size blocks, some of them
/// past the text's end.
inline constexpr std::size_t kShortestDoubleRoom = 40;

/// Writes the shortest round-trip text of a finite `value` at `out` (kShortestDoubleRoom bytes)
/// exactly as std::to_chars(out, out + 24, value) does, "-0" for -0; returns the end. Values of 2^53 and more, subnormals and non-finite values are handed to
/// std::to_chars itself.
char* shortestChars(char* out, double value);

/// shortestChars with a memory of the numbers written lately: a number written again (the same
/// angle in two Euler sequences, the negated angle of the other solution) is copied instead of
/// formatted. The same text as shortestChars; one cache per thread.
class ShortestCharsCache {
 public:
  char* write(char* out, double value);

 private:
  struct Entry {
    std::uint64_t magnitude_bits = ~std::uint64_t{0};  // of |value|; a NaN, never looked up
    std::uint8_t length = 0;
    char text[kShortestDoubleChars - 1];  // of |value|
  };
  // 1024 places: a --to all line has ~84 distinct magnitudes, and with 256 places collisions
  // pushed out a good part of the repeats (--to all measured 5-10 % slower).
  static constexpr int kPlaceBits = 10;
  std::array<Entry, std::size_t{1} << kPlaceBits> entries_{};
};

}  // namespace rotlab::support
