// rotlab::support::JsonWriter and appendJsonString against nlohmann::json, an independent
// implementation: the same escaping of any bytes (invalid UTF-8 included), the same text as
// dump() / dump(2) for random trees, and numbers that read back to the same double.
#include <rotlab/support/json_writer.hpp>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace {

using rotlab::support::JsonWriter;

std::string nlohmannString(const std::string& s) {
  return nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string hex(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    constexpr char kDigits[] = "0123456789abcdef";
    out += kDigits[c >> 4];
    out += kDigits[c & 0xF];
    out += ' ';
  }
  return out;
}

// Bytes where UTF-8 and JSON escaping have their edges, and plain text between them.
std::string randomBytes(std::mt19937_64& rng) {
  static constexpr unsigned char kEdges[] = {0x00, 0x01, 0x08, 0x09, 0x0A, 0x0C, 0x0D, 0x1F, '"',  '\\', '/',
                                             0x7F, 0x80, 0x8F, 0x90, 0x9F, 0xA0, 0xBF, 0xC0, 0xC1, 0xC2, 0xDF,
                                             0xE0, 0xE1, 0xEC, 0xED, 0xEE, 0xEF, 0xF0, 0xF1, 0xF3, 0xF4, 0xF5, 0xFF};
  std::uniform_int_distribution<int> length(0, 24);
  std::uniform_int_distribution<int> kind(0, 3);
  std::uniform_int_distribution<std::size_t> edge(0, sizeof kEdges - 1);
  std::uniform_int_distribution<int> ascii(0x20, 0x7E);
  std::uniform_int_distribution<int> any(0, 255);
  std::string s;
  for (int i = length(rng); i > 0; --i) {
    switch (kind(rng)) {
      case 0: s += static_cast<char>(kEdges[edge(rng)]); break;
      case 1: s += static_cast<char>(ascii(rng)); break;
      case 2: s += static_cast<char>(any(rng)); break;
      default: s += "\xC3\xA9\xE2\x82\xAC\xF0\x9F\x99\x82";  // é € and an emoji, well formed
    }
  }
  return s;
}

TEST(JsonWriter, StringsAreEscapedAsNlohmannEscapesThemWithReplacement) {
  std::mt19937_64 rng(20261217);
  for (int n = 0; n < 50000; ++n) {
    const std::string s = randomBytes(rng);
    std::string ours;
    rotlab::support::appendJsonString(ours, s);
    ASSERT_EQ(ours, nlohmannString(s)) << "input bytes: " << hex(s);
  }
  // Every single byte and every pair of bytes.
  for (int a = 0; a < 256; ++a) {
    for (int b = -1; b < 256; ++b) {
      std::string s(1, static_cast<char>(a));
      if (b >= 0) s += static_cast<char>(b);
      std::string ours;
      rotlab::support::appendJsonString(ours, s);
      ASSERT_EQ(ours, nlohmannString(s)) << a << " " << b;
    }
  }
}

// A random tree of objects, arrays, integers, strings, booleans and nulls, written with the
// writer and built as nlohmann::ordered_json at the same time.
void writeRandom(std::mt19937_64& rng, JsonWriter& w, nlohmann::ordered_json& j, int depth) {
  std::uniform_int_distribution<int> pick(0, depth >= 4 ? 3 : 5);
  std::uniform_int_distribution<int> size(0, 4);
  std::uniform_int_distribution<long long> integer(-1000000, 1000000);
  switch (pick(rng)) {
    case 0: {
      const long long v = integer(rng);
      w.integer(v);
      j = v;
      break;
    }
    case 1: {
      const std::string s = randomBytes(rng);
      w.string(s);
      j = nlohmann::ordered_json::parse(nlohmannString(s));  // the replaced text
      break;
    }
    case 2: {
      const bool v = integer(rng) % 2 == 0;
      w.boolean(v);
      j = v;
      break;
    }
    case 3:
      w.null();
      j = nullptr;
      break;
    case 4: {
      w.beginArray();
      j = nlohmann::ordered_json::array();
      for (int i = size(rng); i > 0; --i) {
        nlohmann::ordered_json item;
        writeRandom(rng, w, item, depth + 1);
        j.push_back(item);
      }
      w.endArray();
      break;
    }
    default: {
      w.beginObject();
      j = nlohmann::ordered_json::object();
      const int members = size(rng);
      for (int i = 0; i < members; ++i) {
        const std::string name = "k" + std::to_string(i) + (i % 2 ? "\"\\\n" : "");
        w.key(name);
        nlohmann::ordered_json item;
        writeRandom(rng, w, item, depth + 1);
        j[name] = item;
      }
      w.endObject();
    }
  }
}

TEST(JsonWriter, TreesAreLaidOutAsNlohmannDumpsThem) {
  std::mt19937_64 rng(7);
  for (int n = 0; n < 3000; ++n) {
    std::string compact;
    std::string indented;
    JsonWriter c(compact);
    JsonWriter i(indented, JsonWriter::Layout::Indented);
    nlohmann::ordered_json expected;
    std::mt19937_64 same = rng;
    writeRandom(rng, c, expected, 0);
    nlohmann::ordered_json again;
    writeRandom(same, i, again, 0);
    ASSERT_EQ(expected, again);
    ASSERT_EQ(compact, expected.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace));
    ASSERT_EQ(indented, expected.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace));
  }
}

TEST(JsonWriter, NumbersReadBackToTheSameDouble) {
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<std::uint64_t> bits;
  for (int n = 0; n < 200000; ++n) {
    double x = std::bit_cast<double>(bits(rng));
    if (!std::isfinite(x)) continue;
    if (n % 4 == 0) x = std::ldexp(static_cast<double>(bits(rng) % 100000), -static_cast<int>(bits(rng) % 40));
    std::string out;
    JsonWriter(out).beginArray().number(x).endArray();
    ASSERT_EQ(out.front(), '[');
    ASSERT_EQ(out.back(), ']');
    const std::string text = out.substr(1, out.size() - 2);
    const double back = nlohmann::json::parse(text).get<double>();
    if (x == 0.0) {
      EXPECT_EQ(text, "0");  // also -0
    } else {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(x)) << text;
    }
    // numbers() writes what a loop of number() writes.
    const double three[] = {x, -x, 0.5};
    std::string batch;
    std::string loop;
    JsonWriter(batch).numbers(three, 3);
    JsonWriter(loop).beginArray().number(x).number(-x).number(0.5).endArray();
    ASSERT_EQ(batch, loop);
  }
}

TEST(JsonWriter, NonFiniteNumbersNeverReachTheText) {
  for (double x : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                   -std::numeric_limits<double>::infinity()}) {
    std::string out;
    JsonWriter w(out);
    w.beginArray();
    EXPECT_THROW(w.number(x), std::logic_error);
    const double values[] = {1.0, x};
    EXPECT_THROW(w.numbers(values, 2), std::logic_error);
    w.endArray();  // the array is complete: its text is in `out`
    EXPECT_EQ(out.front(), '[');
    EXPECT_EQ(out.find("nan"), std::string::npos);
    EXPECT_EQ(out.find("inf"), std::string::npos);
  }
}

TEST(JsonWriter, MembersPickTheKindOfValue) {
  std::string out;
  JsonWriter w(out, JsonWriter::Layout::Indented);
  w.beginObject().member("text", std::string("a")).member("flag", true).member("count", std::size_t{3});
  w.member("ratio", 0.25).member("literal", "b").key("empty").beginArray().endArray();
  w.key("nothing").beginObject().endObject().endObject();
  const nlohmann::ordered_json expected = {{"text", "a"}, {"flag", true}, {"count", 3}, {"ratio", 0.25},
                                           {"literal", "b"}, {"empty", nlohmann::ordered_json::array()},
                                           {"nothing", nlohmann::ordered_json::object()}};
  EXPECT_EQ(out, expected.dump(2));
}

}  // namespace
