#pragma once
// The tests' own MT19937-64, written from the parameters of the C++ standard ([rand.eng.mers]
// with [rand.predef]), independent of std::mt19937_64: the seeded generators of the library and
// the exercise engine promise the same numbers with every compiler, and the tests pin them
// against this.

#include <array>
#include <cstddef>
#include <cstdint>

namespace rotlab_test {

// MT19937-64 from its parameters: w = 64, n = 312, m = 156, r = 31, a = 0xB5026F5AA96619E9,
// u = 29, d = 0x5555555555555555, s = 17, b = 0x71D67FFFEDA60000, t = 37,
// c = 0xFFF7EEE000000000, l = 43, f = 6364136223846793005.
class Mt19937_64Reference {
 public:
  explicit Mt19937_64Reference(std::uint64_t seed) {
    state_[0] = seed;
    for (std::size_t i = 1; i < kN; ++i)
      state_[i] = 6364136223846793005ULL * (state_[i - 1] ^ (state_[i - 1] >> 62)) + i;
  }
  std::uint64_t operator()() {
    if (index_ == kN) twist();
    std::uint64_t y = state_[index_++];
    y ^= (y >> 29) & 0x5555555555555555ULL;
    y ^= (y << 17) & 0x71D67FFFEDA60000ULL;
    y ^= (y << 37) & 0xFFF7EEE000000000ULL;
    y ^= y >> 43;
    return y;
  }

 private:
  static constexpr std::size_t kN = 312, kM = 156;
  void twist() {
    for (std::size_t k = 0; k < kN; ++k) {
      const std::uint64_t x = (state_[k] & 0xFFFFFFFF80000000ULL) | (state_[(k + 1) % kN] & 0x7FFFFFFFULL);
      std::uint64_t xa = x >> 1;
      if (x & 1U) xa ^= 0xB5026F5AA96619E9ULL;
      state_[k] = state_[(k + kM) % kN] ^ xa;
    }
    index_ = 0;
  }
  std::array<std::uint64_t, kN> state_{};
  std::size_t index_ = kN;
};

}  // namespace rotlab_test
