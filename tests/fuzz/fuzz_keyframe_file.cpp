// Fuzz target: keyframe files (rotlab::ui::parseKeyframeJson, ui/src/keyframe_file.cpp).
// Properties: every key is a finite unit quaternion; the JSON written for the set
// (keyframeJson) parses back to the same set, key by key within 1e-15 and with the same
// sequence and method.

#include "fuzz_support.hpp"

#include "keyframe_file.hpp"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rotlab;
  const std::string text(fuzz::asText(data, size));
  ui::KeyframeSet set;
  try {
    set = ui::parseKeyframeJson(text);
  } catch (const InputError& e) {
    ROTLAB_FUZZ_CHECK(std::string_view(e.what()).size() > 0, text);
    return 0;
  }
  for (const Rotation& key : set.keys) {
    ROTLAB_FUZZ_CHECK(key.quaternion().isFinite(), text);
    ROTLAB_FUZZ_CHECK(std::abs(key.quaternion().norm() - 1.0) <= 1e-12, text);
  }
  const std::string written = ui::keyframeJson(set);
  ROTLAB_FUZZ_CHECK(!fuzz::printsNonFinite(written), written);
  ui::KeyframeSet back;
  try {
    back = ui::parseKeyframeJson(written);
  } catch (const InputError& e) {
    fuzz::fail("keyframeJson reads back", written + "\n" + e.what());
  }
  ROTLAB_FUZZ_CHECK(back.keys.size() == set.keys.size(), written);
  for (std::size_t i = 0; i < set.keys.size(); ++i)
    ROTLAB_FUZZ_CHECK(back.keys[i].isApprox(set.keys[i], 1e-15), written);
  ROTLAB_FUZZ_CHECK(back.sequence == set.sequence, written);
  ROTLAB_FUZZ_CHECK(back.method == set.method, written);
  return 0;
}
