#pragma once
// Angle units and wrapping. The library computes in radians; people read degrees.

#include <cmath>
#include <numbers>

namespace rotlab {

inline constexpr double kPi = std::numbers::pi;

constexpr double degToRad(double angle_deg) { return angle_deg * (kPi / 180.0); }
constexpr double radToDeg(double angle_rad) { return angle_rad * (180.0 / kPi); }

/// Wraps an angle into (-pi, pi]. Exact for values already in range.
double wrapToPi(double angle_rad);

/// Wraps an angle in degrees into (-180, 180]. Uses an exact remainder in degrees, so
/// 540 deg -> 180 deg exactly (no detour through radians).
double wrapTo180(double angle_deg);

}  // namespace rotlab
