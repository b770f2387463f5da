#pragma once
// A rotation as people write it in a question: "80 deg about (1,1,1)", the lecture's exercise.

#include <rotlab/types.hpp>

#include <string_view>

namespace rotlab::exercise {

/// An angle about an axis, as written: the axis not normalized (so "(1,1,1)" stays (1, 1, 1)).
struct AxisAnglePhrase {
  Vec3 axis{0.0, 0.0, 1.0};
  double angle_rad = 0.0;
  bool radians = false;  // the angle was written in radians
};

/// Reads "ANGLE [deg|degrees|°|rad|radians] about|around [the axis] (X, Y, Z)", optionally
/// followed by "/sqrt(N)" (the axis is a direction, its length does not matter), e.g.
/// "80 deg about (1,1,1)", "80° around 1,1,1", "1.396 rad about the axis (1, 1, 1)/sqrt(3)";
/// or any text form of rotlab::parseRotation (an axis-angle as written, the others by their
/// axis and angle). Throws InputError with the text form's message and an example phrase.
AxisAnglePhrase parseRotationPhrase(std::string_view text);

}  // namespace rotlab::exercise
