#include <rotlab/support/shortest_double.hpp>

#include <array>
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>

namespace rotlab::support {
namespace {

using u64 = std::uint64_t;
__extension__ typedef unsigned __int128 u128;  // GCC and clang on 64-bit targets

constexpr u64 kMask63 = (u64{1} << 63) - 1;

// floor(e log2 10), floor(q log10 2) and floor(q log10 2 + log10 3/4), exact for the exponents
// of doubles (Giulietti's fixed-point constants; the tests format every power of two).
constexpr int floorLog2Pow10(int e) { return static_cast<int>((static_cast<std::int64_t>(e) * 913124641741) >> 38); }
constexpr int floorLog10Pow2(int q) { return static_cast<int>((static_cast<std::int64_t>(q) * 661971961083) >> 41); }
constexpr int floorLog10ThreeQuartersPow2(int q) {
  return static_cast<int>((static_cast<std::int64_t>(q) * 661971961083 - 274743187321) >> 41);
}

// g(e) = floor(10^e 2^-r) + 1 with r = floorLog2Pow10(e) - 125, so 2^125 <= g < 2^126: 10^e
// rounded up to 126 bits, split as g = hi 2^63 + lo. Only e = 0..324 are needed: the values
// formatted here are below 2^53, so their decimal exponent k = -e is at most 0.
struct Pow10 {
  u64 hi;
  u64 lo;
};
constexpr int kLargestPow10 = 324;

constexpr std::array<Pow10, kLargestPow10 + 1> makePow10Table() {
  std::array<Pow10, kLargestPow10 + 1> table{};
  std::array<u64, 18> power{};  // 10^e, little-endian 64-bit limbs (10^324 < 2^1077)
  power[0] = 1;
  for (int e = 0; e <= kLargestPow10; ++e) {
    if (e > 0) {
      u64 carry = 0;
      for (u64& limb : power) {
        const u128 product = static_cast<u128>(limb) * 10 + carry;
        limb = static_cast<u64>(product);
        carry = static_cast<u64>(product >> 64);
      }
    }
    const int r = floorLog2Pow10(e) - 125;  // bit r of 10^e becomes bit 0 of g (r < 0: zeros below)
    const auto bit = [&](int i) -> u64 { return i < 0 ? 0 : (power[static_cast<std::size_t>(i / 64)] >> (i % 64)) & 1; };
    u64 lo = 0;
    u64 hi = 0;
    for (int j = 0; j < 63; ++j) lo |= bit(r + j) << j;
    for (int j = 0; j < 63; ++j) hi |= bit(r + 63 + j) << j;
    lo += 1;  // floor + 1
    if (lo > kMask63) {
      lo &= kMask63;
      hi += 1;
    }
    table[static_cast<std::size_t>(e)] = {hi, lo};
  }
  return table;
}

constexpr std::array<Pow10, kLargestPow10 + 1> kPow10 = makePow10Table();
static_assert(kPow10[0].hi == u64{1} << 62 && kPow10[0].lo == 1, "g(0) = 2^125 + 1");
static_assert(kPow10[1].hi == u64{5} << 60 && kPow10[1].lo == 1, "g(1) = 10 * 2^122 + 1");

// g cp / 2^127 rounded to odd (the lowest bit set when bits were dropped), computed as the
// paper computes it so that its proof of exactness holds.
inline u64 roundToOdd(const Pow10& g, u64 cp) {
  const u64 x1 = static_cast<u64>((static_cast<u128>(g.lo) * cp) >> 64);
  const u128 y = static_cast<u128>(g.hi) * cp;
  const u64 y0 = static_cast<u64>(y);
  const u64 y1 = static_cast<u64>(y >> 64);
  const u64 z = (y0 >> 1) + x1;
  const u64 vbp = y1 + (z >> 63);
  return vbp | (((z & kMask63) + kMask63) >> 63);
}

struct Decimal {
  u64 digits;    // may end in zeros (writeDecimal strips them)
  int exponent;  // the value is digits 10^exponent
};

// The shortest decimal in the rounding interval of c 2^q (c even: the interval is closed),
// the closest of those, ties to even digits.
Decimal schubfach(u64 c, int q, bool lower_boundary_closer) {
  const u64 out = c & 1;  // 1: the interval's ends read back as the neighbours
  const u64 cb = c << 2;
  const u64 cbr = cb + 2;
  u64 cbl;
  int k;
  if (lower_boundary_closer) {  // c = 2^52: the neighbour below is half as far
    cbl = cb - 1;
    k = floorLog10ThreeQuartersPow2(q);
  } else {
    cbl = cb - 2;
    k = floorLog10Pow2(q);
  }
  const int h = q + floorLog2Pow10(-k) + 2;  // 1..4
  const Pow10& g = kPow10[static_cast<std::size_t>(-k)];
  const u64 vb = roundToOdd(g, cb << h);  // 4 v 10^-k, and the interval's ends likewise
  const u64 vbl = roundToOdd(g, cbl << h);
  const u64 vbr = roundToOdd(g, cbr << h);
  // The candidates are selected without branches: which one wins depends on digits far down
  // in the value, so a branch would be mispredicted about as often as not.
  const u64 s = vb >> 2;
  const u64 sp10 = 10 * (s / 10);  // one digit fewer: the interval holds at most one multiple of 10
  const u64 tp10 = sp10 + 10;
  const bool upin = vbl + out <= sp10 << 2;
  const bool wpin = (tp10 << 2) + out <= vbr;
  const u64 t = s + 1;
  const bool uin = vbl + out <= s << 2;
  const bool win = (t << 2) + out <= vbr;
  const std::int64_t cmp = static_cast<std::int64_t>(vb - ((s + t) << 1));  // 4v 10^-k - (4s + 2)
  // By arithmetic on the conditions (& | ^, never && || ?:, which compilers turn into branches).
  const bool closer_to_s = (cmp < 0) | ((cmp == 0) & ((s & 1) == 0));
  const bool one_of_s_t_in = uin ^ win;
  const bool take_s = (one_of_s_t_in & uin) | (!one_of_s_t_in & closer_to_s);
  const u64 longer = t - static_cast<u64>(take_s);        // s or t
  const bool take_shorter = upin ^ wpin;
  const u64 use_shorter = u64{0} - static_cast<u64>(take_shorter);  // all ones or zero
  // The shorter one, sp10 or tp10, leaves as a tenth of itself with the exponent one up: so the
  // loop of writeDecimal that strips trailing zeros seldom turns (its branch was mispredicted
  // whenever the shorter one was chosen). sp10 / 10 = s / 10; s >= 10^15, so it has digits.
  const u64 shorter_tenth = s / 10 + 1 - static_cast<u64>(upin);
  return {longer ^ ((longer ^ shorter_tenth) & use_shorter), k + static_cast<int>(take_shorter)};
}

constexpr std::array<u64, 20> kPowersOf10 = [] {
  std::array<u64, 20> p{};
  p[0] = 1;
  for (std::size_t i = 1; i < p.size(); ++i) p[i] = p[i - 1] * 10;
  return p;
}();

inline int digitCount(u64 d) {  // d > 0
  const int guess = (std::bit_width(d) * 1233) >> 12;  // floor(bits log10 2)
  return guess + (d >= kPowersOf10[static_cast<std::size_t>(guess)] ? 1 : 0);
}

constexpr std::array<char, 200> kDigitPairs = [] {
  std::array<char, 200> t{};
  for (int i = 0; i < 100; ++i) {
    t[static_cast<std::size_t>(2 * i)] = static_cast<char>('0' + i / 10);
    t[static_cast<std::size_t>(2 * i + 1)] = static_cast<char>('0' + i % 10);
  }
  return t;
}();

inline void writePair(char* at, unsigned pair) { std::memcpy(at, &kDigitPairs[2 * pair], 2); }

inline void writeEightDigits(char* at, std::uint32_t x) {  // x < 10^8, leading zeros written
  const std::uint32_t high = x / 10000;
  const std::uint32_t low = x % 10000;
  writePair(at, high / 100);
  writePair(at + 2, high % 100);
  writePair(at + 4, low / 100);
  writePair(at + 6, low % 100);
}

constexpr int kDigitsWritten = 18;

// Writes d < 10^18 as 18 digits with leading zeros, in the same steps whatever its length.
inline void writeDigits(char* at, u64 d) {
  const auto top = static_cast<unsigned>(d / 10000000000000000);
  const u64 rest = d % 10000000000000000;
  writePair(at, top);
  writeEightDigits(at + 2, static_cast<std::uint32_t>(rest / 100000000));
  writeEightDigits(at + 10, static_cast<std::uint32_t>(rest % 100000000));
}

char* writeDecimal(char* out, Decimal dec) {
  while (dec.digits % 10 == 0) {  // (digits > 0)
    dec.digits /= 10;
    ++dec.exponent;
  }
  const int n = digitCount(dec.digits);
  const int e = dec.exponent;
  const int x = e + n - 1;  // the exponent of scientific notation
  const int fixed_length = x >= 0 ? (e >= 0 ? n + e : n + 1) : n + 1 - x;
  const int scientific_length = n + (n > 1 ? 1 : 0) + 2 + (x <= -100 || x >= 100 ? 3 : 2);
  // The digits go out in fixed-size copies (no length-dependent copy loop); the copies may
  // write past the text's end, within the caller's kShortestDoubleRoom.
  char written[kDigitsWritten + 40];
  writeDigits(written, dec.digits);
  const char* digits = written + (kDigitsWritten - n);
  if (scientific_length < fixed_length) {
    out[0] = digits[0];
    out[1] = '.';
    std::memcpy(out + 2, digits + 1, 16);
    out += n > 1 ? n + 1 : 1;
    *out++ = 'e';
    *out++ = x < 0 ? '-' : '+';
    unsigned magnitude = static_cast<unsigned>(x < 0 ? -x : x);
    if (magnitude >= 100) {
      *out++ = static_cast<char>('0' + magnitude / 100);
      magnitude %= 100;
    }
    writePair(out, magnitude);
    return out + 2;
  }
  if (x < 0) {  // 0.000ddd: at most 3 zeros, from 1e-05 on scientific is shorter
    std::memcpy(out, "0.000", 5);
    out += 1 - x;
    std::memcpy(out, digits, kDigitsWritten);
    return out + n;
  }
  std::memcpy(out, digits, kDigitsWritten);
  if (e >= 0) {  // ddd000: at most 5 zeros, from 1e+05 on scientific is shorter
    out += n;
    for (int i = 0; i < e; ++i) *out++ = '0';
    return out;
  }
  const int whole = x + 1;  // ddd.ddd
  out[whole] = '.';
  std::memcpy(out + whole + 1, digits + whole, kDigitsWritten);
  return out + n + 1;
}

}  // namespace

char* shortestChars(char* out, double value) {
  const u64 bits = std::bit_cast<u64>(value);
  const int biased_exponent = static_cast<int>((bits >> 52) & 0x7ff);
  // Normal and below 2^53 (c 2^q with q <= 0); the rest is std::to_chars's.
  if (biased_exponent == 0 || biased_exponent > 1075) return std::to_chars(out, out + kShortestDoubleChars, value).ptr;
  *out = '-';
  out += bits >> 63;  // without a branch: signs of data are as likely as not
  const u64 fraction = bits & ((u64{1} << 52) - 1);
  const u64 c = (u64{1} << 52) | fraction;
  const int q = biased_exponent - 1075;
  if (q == 0) return writeDecimal(out, {c, 0});
  const int shift = -q;
  if (shift < 53 && ((c >> shift) << shift) == c) return writeDecimal(out, {c >> shift, 0});  // an integer
  return writeDecimal(out, schubfach(c, q, fraction == 0 && biased_exponent > 1));
}

char* ShortestCharsCache::write(char* out, double value) {
  const u64 bits = std::bit_cast<u64>(value);
  const u64 magnitude = bits & ~(u64{1} << 63);
  if ((magnitude >> 52) == 0x7ff) return shortestChars(out, value);  // not finite: not kept
  *out = '-';
  out += bits >> 63;
  Entry& entry = entries_[static_cast<std::size_t>((magnitude * 0x9e3779b97f4a7c15) >> (64 - kPlaceBits))];  // Fibonacci hashing
  if (entry.magnitude_bits == magnitude) {
    std::memcpy(out, entry.text, sizeof entry.text);
    return out + entry.length;
  }
  char* end = shortestChars(out, std::bit_cast<double>(magnitude));
  std::memcpy(entry.text, out, sizeof entry.text);  // (the bytes after the text are in the room)
  entry.length = static_cast<std::uint8_t>(end - out);
  entry.magnitude_bits = magnitude;
  return end;
}

}  // namespace rotlab::support
