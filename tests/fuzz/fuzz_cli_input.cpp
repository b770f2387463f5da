// Fuzz target: the CLI's option readers (app/cli/input.cpp): --axis-angle, --quat, --matrix
// (with and without --orthonormalize), --euler, --rotvec, rotation texts, vectors and number
// sequences. The first byte picks the reader, the rest is the option's value.
// Properties: a read rotation is finite and unit; its echo (the input restated, shown in the
// output header) never prints NaN or inf and, for the text readers, reads back as the same
// rotation; a reported |q| or orthonormalization distance is finite.

#include "fuzz_support.hpp"

#include "input.hpp"

#include <rotlab/rotlab.hpp>

#include <cmath>

namespace {

using namespace rotlab;

void checkRotation(const cli::InputRotation& in, std::string_view value) {
  const Quaternion& q = in.rotation.quaternion();
  ROTLAB_FUZZ_CHECK(q.isFinite(), value);
  ROTLAB_FUZZ_CHECK(std::abs(q.norm() - 1.0) <= 1e-12, value);
  ROTLAB_FUZZ_CHECK(!fuzz::printsNonFinite(in.echo), in.echo);
  if (in.quaternion_norm) {
    // long double on purpose (input.hpp): |q| of four doubles near 1e308 exceeds the double range.
    ROTLAB_FUZZ_CHECK(std::isfinite(*in.quaternion_norm), value);
    ROTLAB_FUZZ_CHECK(*in.quaternion_norm > 0.0L, value);
  }
  if (in.orthonormalized) {
    ROTLAB_FUZZ_CHECK(std::isfinite(in.orthonormalized->distance_frobenius), value);
    ROTLAB_FUZZ_CHECK(in.orthonormalized->quaternion.isFinite(), value);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int reader = data[0] % 10;
  const std::string_view value = fuzz::asText(data + 1, size - 1);
  try {
    switch (reader) {
      case 0: checkRotation(cli::readAxisAngleOption(value, false), value); break;
      case 1: checkRotation(cli::readAxisAngleOption(value, true), value); break;
      case 2: checkRotation(cli::readQuaternionOption(value), value); break;
      case 3: checkRotation(cli::readMatrixOption(value, false), value); break;
      case 4: checkRotation(cli::readMatrixOption(value, true), value); break;
      case 5: checkRotation(cli::readEulerOption(value, data[0] >= 128), value); break;
      case 6: checkRotation(cli::readRotationVectorOption(value, data[0] >= 128), value); break;
      case 7: {
        const bool orthonormalize = data[0] >= 128;
        const cli::InputRotation in = cli::readRotationTextOption("--from", value, orthonormalize);
        checkRotation(in, value);
        // The echo is the trimmed text: what was read is what is shown.
        ROTLAB_FUZZ_CHECK(in.echo == cli::trim(value), in.echo);
        break;
      }
      case 8: {
        const Vec3 v = cli::readVector(value, "--vector");
        ROTLAB_FUZZ_CHECK(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z), value);
        break;
      }
      default: {
        const auto numbers = parseNumberSequence(value, "--t");
        ROTLAB_FUZZ_CHECK(!numbers.empty(), value);
        for (const double n : numbers) ROTLAB_FUZZ_CHECK(std::isfinite(n), value);
        break;
      }
    }
  } catch (const InputError& e) {
    ROTLAB_FUZZ_CHECK(std::string_view(e.what()).size() > 0, value);
  }
  return 0;
}
