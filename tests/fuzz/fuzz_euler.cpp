// Fuzz target: Euler sequence names (rotlab::EulerSequence::parse) and, when the input carries
// three angles after the name, Euler angle extraction. Input: the name, then optionally a
// newline and 24 bytes read as three doubles (radians).
// Properties: an accepted name prints back as a name parsed to the same sequence; extracted
// angles lie in the ranges of docs/conventions.md and rebuild the rotation (both branches), within
// 1e-12, or 4 * kGimbalToleranceRad at gimbal lock where only the pair's sum is determined.

#include "fuzz_support.hpp"

#include <rotlab/rotlab.hpp>

#include <cmath>
#include <cstring>
#include <numbers>

namespace {

using namespace rotlab;

// The primary branch (docs/conventions.md). The other branch negates the middle angle (proper
// Euler) or mirrors it about +-pi/2 (Tait-Bryan), so only its first and third angle share
// these ranges; its middle angle lies in [-pi, pi].
void checkRanges(const EulerSequence& seq, const EulerAnglesRad& a, const std::string& what, bool primary = true) {
  constexpr double pi = std::numbers::pi;
  for (const double v : a) ROTLAB_FUZZ_CHECK(std::isfinite(v), what);
  ROTLAB_FUZZ_CHECK(a[0] > -pi && a[0] <= pi, what + " first angle outside (-pi, pi]");
  ROTLAB_FUZZ_CHECK(a[2] > -pi && a[2] <= pi, what + " third angle outside (-pi, pi]");
  if (!primary)
    ROTLAB_FUZZ_CHECK(a[1] >= -pi && a[1] <= pi, what + " middle angle outside [-pi, pi]");
  else if (seq.isProperEuler())
    ROTLAB_FUZZ_CHECK(a[1] >= 0.0 && a[1] <= pi, what + " middle angle outside [0, pi]");
  else
    ROTLAB_FUZZ_CHECK(a[1] >= -pi / 2 && a[1] <= pi / 2, what + " middle angle outside [-pi/2, pi/2]");
}

std::string anglesText(const EulerAnglesRad& a) {
  return formatNumberExact(a[0]) + "," + formatNumberExact(a[1]) + "," + formatNumberExact(a[2]) + " rad";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input = fuzz::asText(data, size);
  const std::size_t newline = input.find('\n');
  const std::string_view name = input.substr(0, newline);
  std::optional<EulerSequence> parsed;
  try {
    parsed = EulerSequence::parse(name);
  } catch (const InputError&) {
    return 0;
  }
  const EulerSequence seq = *parsed;
  ROTLAB_FUZZ_CHECK(EulerSequence::parse(seq.name()) == seq, seq.name());
  ROTLAB_FUZZ_CHECK(seq.reversedKind().reversedKind() == seq, seq.name());
  ROTLAB_FUZZ_CHECK(seq.reversedKind().isIntrinsic() != seq.isIntrinsic(), seq.name());
  ROTLAB_FUZZ_CHECK(!seq.description().empty(), seq.name());
  bool listed = false;
  for (const EulerSequence& s : EulerSequence::all()) listed = listed || s == seq;
  ROTLAB_FUZZ_CHECK(listed, seq.name());

  if (newline == std::string_view::npos || size - newline - 1 < 3 * sizeof(double)) return 0;
  EulerAnglesRad angles_rad{};
  std::memcpy(angles_rad.data(), data + newline + 1, 3 * sizeof(double));
  for (const double a : angles_rad)
    if (!std::isfinite(a) || std::abs(a) > 1e6) return 0;  // finite input only (parseNumber's job)

  const Rotation r = Rotation::fromEuler(seq, angles_rad);
  const std::string what = seq.name() + " " + anglesText(angles_rad);
  ROTLAB_FUZZ_CHECK(r.quaternion().isFinite(), what);
  // Intrinsic ABC equals extrinsic cba with the angles reversed (euler.hpp).
  const Rotation reversed =
      Rotation::fromEuler(seq.reversedKind(), {angles_rad[2], angles_rad[1], angles_rad[0]});
  ROTLAB_FUZZ_CHECK(reversed.isApprox(r, 1e-12), what + " vs its reversed kind");
  ROTLAB_FUZZ_CHECK(Rotation::fromQuaternion(eulerToQuaternion(seq, angles_rad)).isApprox(r, 1e-12), what);

  const EulerSolution solution = r.euler(seq);
  const double tolerance = solution.gimbal_lock ? 4.0 * kGimbalToleranceRad : 1e-12;
  checkRanges(seq, solution.angles_rad, what + " -> " + anglesText(solution.angles_rad));
  ROTLAB_FUZZ_CHECK(Rotation::fromEuler(seq, solution.angles_rad).isApprox(r, tolerance),
                    what + " -> " + anglesText(solution.angles_rad));
  if (solution.gimbal_lock) {
    ROTLAB_FUZZ_CHECK(!solution.alternative_rad.has_value(), what);
    ROTLAB_FUZZ_CHECK(solution.angles_rad[2] == 0.0, what);
  } else {
    ROTLAB_FUZZ_CHECK(solution.alternative_rad.has_value(), what);
    checkRanges(seq, *solution.alternative_rad, what + " other branch " + anglesText(*solution.alternative_rad), false);
    ROTLAB_FUZZ_CHECK(Rotation::fromEuler(seq, *solution.alternative_rad).isApprox(r, tolerance),
                      what + " other branch -> " + anglesText(*solution.alternative_rad));
  }
  return 0;
}
