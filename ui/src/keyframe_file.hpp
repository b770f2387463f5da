#pragma once
// Keyframe sets as JSON files (nlohmann_json). The format, version 1:
//
//   {
//     "format": "rotlab-keyframes", "version": 1,
//     "sequence": "ZXZ",                 // optional: the Euler sequence (for Euler-angle lerp)
//     "method": "slerp",                 // optional: slerp | nlerp | euler-lerp | matrix-lerp | squad
//     "keyframes": [
//       {"quat": [1, 0, 0, 0]},          // unit quaternion, scalar first (w, x, y, z)
//       {"rotation": "axis-angle 0,0,1 90"}   // or any text form of the library
//     ]
//   }
//
// Reading never modifies the file; writing goes to a temporary file that is renamed over the
// target (writeFileAtomically), so a failed write leaves the old file whole.

#include <rotlab/animation.hpp>

#include <rotlab/rotlab.hpp>

#include <QString>

#include <optional>
#include <string>
#include <vector>

namespace rotlab::ui {

struct KeyframeSet {
  std::vector<Rotation> keys;
  std::optional<EulerSequence> sequence;
  std::optional<InterpolationMethod> method;
};

/// Parses the JSON text; throws InputError naming the problem (and the keyframe's index).
KeyframeSet parseKeyframeJson(const std::string& text);
/// The JSON text of a set (quaternions with 17 significant digits: exact round trip).
std::string keyframeJson(const KeyframeSet& set);

/// Reads a file; throws InputError naming the file for unreadable or invalid content.
KeyframeSet loadKeyframeFile(const QString& path);
/// Writes atomically; throws IoError naming the file on failure.
void saveKeyframeFile(const QString& path, const KeyframeSet& set);

}  // namespace rotlab::ui
