#pragma once
// Uniformly distributed random rotations, reproducible from a seed on every platform.

#include <rotlab/quaternion.hpp>

#include <cstdint>
#include <random>

namespace rotlab {

/// Shoemake's method (Graphics Gems III): three uniform numbers u1, u2, u3 in [0, 1) give
/// q = (sqrt(1-u1) sin(2 pi u2), sqrt(1-u1) cos(2 pi u2), sqrt(u1) sin(2 pi u3),
/// sqrt(u1) cos(2 pi u3)), uniform on S^3 and hence uniform (Haar) on SO(3).
/// Uses std::mt19937_64 (fully specified by the C++ standard) and its own conversion to
/// doubles (the standard distributions are implementation-defined), so a seed gives the same
/// rotations with every compiler.
class RandomRotations {
 public:
  explicit RandomRotations(std::uint64_t seed) : engine_(seed) {}
  Quaternion next();  // canonical sign
  /// A uniform double in [0, 1) with 53 random bits.
  double nextUniform();

 private:
  std::mt19937_64 engine_;
};

}  // namespace rotlab
