#include <rotlab/angle.hpp>

#include <cmath>

namespace rotlab {

double wrapToPi(double angle_rad) {
  if (angle_rad > -kPi && angle_rad <= kPi) return angle_rad;  // exact for in-range values
  // One period off (the common case after adding pi or subtracting two angles): for |a| in
  // [pi, 4 pi] the subtraction is exact (Sterbenz), so this is what remainder() returns.
  if (angle_rad > kPi && angle_rad <= 4.0 * kPi) {
    const double r = angle_rad - 2.0 * kPi;
    if (r <= kPi) return r;
  } else if (angle_rad <= -kPi && angle_rad >= -4.0 * kPi) {
    const double r = angle_rad + 2.0 * kPi;
    if (r > -kPi) return r;
  }
  double wrapped = std::remainder(angle_rad, 2.0 * kPi);          // in [-pi, pi]
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

double wrapTo180(double angle_deg) {
  if (angle_deg > -180.0 && angle_deg <= 180.0) return angle_deg;
  double wrapped = std::remainder(angle_deg, 360.0);  // exact: remainder is exact in IEEE
  if (wrapped <= -180.0) wrapped += 360.0;
  return wrapped;
}

}  // namespace rotlab
