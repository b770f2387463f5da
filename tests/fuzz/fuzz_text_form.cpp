// Fuzz target: the rotation text form (rotlab::parseRotation), then the properties every
// parsed rotation must have: finite, unit, canonical sign (docs/conventions.md), and every form
// formatRotation prints reads back as the same rotation (17 digits: within 1e-12) without
// ever printing NaN or inf.

#include "fuzz_support.hpp"

#include <rotlab/rotlab.hpp>

#include <cmath>
#include <optional>

namespace {

using namespace rotlab;

std::string describe(const Rotation& r) { return formatRotation(r, RotationForm::Quaternion); }

void checkRoundTrip(const Rotation& rotation, RotationForm form, const std::optional<EulerSequence>& sequence,
                    bool radians) {
  FormatOptions exact;
  exact.radians = radians;
  const std::string text = formatRotation(rotation, form, sequence, exact);
  ROTLAB_FUZZ_CHECK(!fuzz::printsNonFinite(text), text);
  ParsedRotation back;
  try {
    back = parseRotation(text);
  } catch (const InputError& e) {
    fuzz::fail("formatRotation output reads back", text + " -> " + e.what());
  }
  ROTLAB_FUZZ_CHECK(back.form == form, text);
  // Euler angles at gimbal lock carry the free pair in the first angle: the rebuilt rotation is
  // within about 2 * kGimbalToleranceRad (euler.hpp); everywhere else 17 digits are exact.
  const bool locked = form == RotationForm::Euler && rotation.euler(*sequence).gimbal_lock;
  const double tolerance = locked ? 4.0 * kGimbalToleranceRad : 1e-12;
  ROTLAB_FUZZ_CHECK(back.rotation.isApprox(rotation, tolerance), describe(rotation) + " printed as " + text +
                                                                    " reads back as " + describe(back.rotation));

  // Display precision (6 digits): never NaN; reads back close (matrices may fall outside the
  // 1e-6 rotation test after rounding, so they are only printed).
  FormatOptions display = exact;
  display.precision = 6;
  const std::string shown = formatRotation(rotation, form, sequence, display);
  ROTLAB_FUZZ_CHECK(!fuzz::printsNonFinite(shown), shown);
  if (form != RotationForm::Matrix) {
    try {
      const Rotation near = parseRotation(shown).rotation;
      ROTLAB_FUZZ_CHECK(near.isApprox(rotation, 1e-4), describe(rotation) + " shown as " + shown);
    } catch (const InputError& e) {
      fuzz::fail("6-digit output reads back", shown + " -> " + e.what());
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::asText(data, size);
  ParsedRotation parsed;
  try {
    parsed = parseRotation(text);
  } catch (const InputError& e) {
    ROTLAB_FUZZ_CHECK(std::string_view(e.what()).size() > 0, "empty error message");
    return 0;
  }
  const Quaternion& q = parsed.rotation.quaternion();
  ROTLAB_FUZZ_CHECK(q.isFinite(), text);
  ROTLAB_FUZZ_CHECK(std::abs(q.norm() - 1.0) <= 1e-12, describe(parsed.rotation));
  ROTLAB_FUZZ_CHECK(q.w >= 0.0, describe(parsed.rotation));
  for (const double v : parsed.values) ROTLAB_FUZZ_CHECK(std::isfinite(v), text);
  ROTLAB_FUZZ_CHECK(parsed.form != RotationForm::Euler || parsed.sequence.has_value(), text);

  const EulerSequence zxz = EulerSequence::parse("ZXZ");
  const EulerSequence xyz = EulerSequence::parse("xyz");
  for (const bool radians : {false, true}) {
    for (const RotationForm form : {RotationForm::AxisAngle, RotationForm::Quaternion, RotationForm::Matrix,
                                    RotationForm::RotationVector})
      checkRoundTrip(parsed.rotation, form, std::nullopt, radians);
    for (const EulerSequence& seq : {parsed.sequence.value_or(zxz), zxz, xyz})
      checkRoundTrip(parsed.rotation, RotationForm::Euler, seq, radians);
  }
  return 0;
}
