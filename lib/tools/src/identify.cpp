// The convention detective, see identify.hpp.
#include <rotlab/tools/identify.hpp>

#include <rotlab/angle.hpp>

#include <algorithm>
#include <cmath>

namespace rotlab::tools {

std::string Reading::description() const {
  std::string s = (sequence.isIntrinsic() ? "intrinsic " : "extrinsic ") + sequence.name();
  s += radians ? ", radians" : ", degrees";
  s += reversed ? ", angles in reversed order" : ", angles as written";
  s += passive ? ", passive (transposed)" : ", active";
  return s;
}

Rotation Reading::rotationOf(const std::array<double, 3>& angles) const {
  EulerAnglesRad a{};
  for (std::size_t i = 0; i < 3; ++i) {
    const double value = reversed ? angles[2 - i] : angles[i];
    a[i] = radians ? value : degToRad(value);
  }
  const Rotation r = Rotation::fromEuler(sequence, a);
  return passive ? r.inverse() : r;
}

std::vector<Reading> identify(const std::array<double, 3>& angles, const Rotation& target, double tolerance_deg) {
  for (double a : angles)
    if (!std::isfinite(a)) throw InputError("the angles must be finite numbers");
  std::vector<Reading> readings;
  readings.reserve(192);
  // Built plainest first; the stable sort below keeps that order among equal errors.
  for (bool passive : {false, true})
    for (bool reversed : {false, true})
      for (bool radians : {false, true})
        for (const EulerSequence& sequence : EulerSequence::all()) {
          Reading r;
          r.sequence = sequence;
          r.radians = radians;
          r.reversed = reversed;
          r.passive = passive;
          const Rotation between = r.rotationOf(angles).inverse() * target;
          r.error_deg = radToDeg(between.angleRad());
          readings.push_back(r);
        }
  const auto rank = [](const Reading& r) {
    return (r.radians ? 1 : 0) + (r.reversed ? 2 : 0) + (r.passive ? 4 : 0);
  };
  std::stable_sort(readings.begin(), readings.end(), [&](const Reading& a, const Reading& b) {
    const bool a_fits = a.error_deg <= tolerance_deg, b_fits = b.error_deg <= tolerance_deg;
    if (a_fits != b_fits) return a_fits;
    if (a_fits) return rank(a) < rank(b);
    return a.error_deg < b.error_deg;
  });
  return readings;
}

std::vector<Reading> matchingReadings(const std::vector<Reading>& readings, double tolerance_deg) {
  std::vector<Reading> out;
  for (const Reading& r : readings)
    if (r.error_deg <= tolerance_deg) out.push_back(r);
  return out;
}

}  // namespace rotlab::tools
