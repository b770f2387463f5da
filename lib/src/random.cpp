#include <rotlab/angle.hpp>
#include <rotlab/random.hpp>

#include <cmath>

namespace rotlab {

double RandomRotations::nextUniform() {
  // The top 53 bits of one 64-bit draw, scaled by 2^-53: exactly reproducible everywhere.
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

Quaternion RandomRotations::next() {
  const double u1 = nextUniform(), u2 = nextUniform(), u3 = nextUniform();
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const double t2 = 2.0 * kPi * u2, t3 = 2.0 * kPi * u3;
  // Shoemake's (x, y, z, w) = (a sin t2, a cos t2, b sin t3, b cos t3).
  return Quaternion::fromWxyz(b * std::cos(t3), a * std::sin(t2), a * std::cos(t2), b * std::sin(t3))
      .normalized()
      .canonical();
}

}  // namespace rotlab
