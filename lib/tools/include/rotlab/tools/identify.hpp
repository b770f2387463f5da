#pragma once
// The convention detective: which reading of three angles gives a rotation?
//
// "My code gives other angles than the book": three numbers and the rotation they should
// stand for can disagree only by how they are read. A reading is one of the 24 Euler
// sequences, degrees or radians, the angles in the written or the reversed order, and active
// (the matrix R of the sequence) or passive (its transpose: the same angles describing the
// frame instead of the object). identify() tries all 24 x 2 x 2 x 2 = 192 readings.

#include <rotlab/euler.hpp>
#include <rotlab/rotation.hpp>

#include <array>
#include <string>
#include <vector>

namespace rotlab::tools {

struct Reading {
  EulerSequence sequence = EulerSequence::parse("ZXZ");
  bool radians = false;   // the angles are radians (else degrees)
  bool reversed = false;  // applied as (C, B, A) instead of (A, B, C)
  bool passive = false;   // the transpose of the sequence's matrix
  /// The angle of the rotation between this reading's rotation and the target, degrees.
  double error_deg = 0.0;

  /// e.g. "intrinsic ZXZ, degrees, angles as written, active".
  std::string description() const;
  /// The rotation this reading makes of the angles.
  Rotation rotationOf(const std::array<double, 3>& angles) const;
};

/// Every reading, best first: by error, and among readings within `tolerance_deg` of each
/// other's error the plainer one first (degrees before radians, written before reversed
/// order, active before passive, the 24 sequences in EulerSequence::all()'s order).
/// Throws InputError for a non-finite angle.
std::vector<Reading> identify(const std::array<double, 3>& angles, const Rotation& target,
                              double tolerance_deg = 1e-6);

/// The readings within tolerance_deg (empty when none explains the pair).
std::vector<Reading> matchingReadings(const std::vector<Reading>& readings, double tolerance_deg);

}  // namespace rotlab::tools
