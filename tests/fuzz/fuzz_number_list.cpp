// Fuzz target: the number lists of the CLI and the text form (rotlab::parseNumberList and
// parseNumber). The first byte picks the expected count (0-15); the rest is the text.
// Properties: an accepted list has exactly that many finite numbers, each of which prints
// (formatNumberExact) to a text that parses back to the identical double.

#include "fuzz_support.hpp"

#include <rotlab/rotlab.hpp>

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t expected_count = data[0] % 16;
  const std::string_view text = rotlab::fuzz::asText(data + 1, size - 1);
  std::vector<double> values;
  try {
    values = rotlab::parseNumberList(text, expected_count, "fuzz list");
  } catch (const rotlab::InputError&) {
    return 0;
  }
  ROTLAB_FUZZ_CHECK(values.size() == expected_count, text);
  for (const double v : values) {
    ROTLAB_FUZZ_CHECK(std::isfinite(v), text);
    const std::string exact = rotlab::formatNumberExact(v);
    ROTLAB_FUZZ_CHECK(!rotlab::fuzz::printsNonFinite(exact), exact);
    double back = 0.0;
    try {
      back = rotlab::parseNumber(exact, "round trip");
    } catch (const rotlab::InputError& e) {
      rotlab::fuzz::fail("formatNumberExact reads back", exact + ": " + e.what());
    }
    // Exact, except that -0 prints as 0 (text_form.hpp).
    ROTLAB_FUZZ_CHECK(back == v, exact);
    for (const int decimals : {0, 3, 6, 30}) {
      const std::string fixed = rotlab::formatNumberFixed(v, decimals);
      ROTLAB_FUZZ_CHECK(!rotlab::fuzz::printsNonFinite(fixed), fixed);
      const bool zero = fixed.find_first_not_of("-0.") == std::string::npos;
      ROTLAB_FUZZ_CHECK(!(zero && fixed.front() == '-'), fixed);  // never "-0.000"
      // The printed value is v rounded to `decimals` decimals (not cut off, whatever its size).
      double shown = 0.0;
      try {
        shown = rotlab::parseNumber(fixed, "fixed");
      } catch (const rotlab::InputError& e) {
        rotlab::fuzz::fail("formatNumberFixed reads back", fixed + ": " + e.what());
      }
      const double allowed = 0.5 * std::pow(10.0, -decimals) + 4e-16 * std::abs(v);
      ROTLAB_FUZZ_CHECK(std::abs(shown - v) <= allowed, exact + " printed with " + std::to_string(decimals) +
                                                             " decimals as " + fixed);
    }
  }
  return 0;
}
