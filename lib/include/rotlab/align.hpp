#pragma once
// The rotation that takes one vector onto another (the lecture's open question on the slide
// "Rotations from One Vector to Another").

#include <rotlab/quaternion.hpp>
#include <rotlab/types.hpp>

namespace rotlab {

/// The minimal rotation (smallest angle, axis perpendicular to both) taking the direction of
/// `from` onto the direction of `to`; lengths are ignored. The axis is the normalized cross
/// product (computed with compensated products, so it stays accurate for nearly parallel and
/// nearly antiparallel inputs) and the angle atan2(|a x b|, a . b). Parallel: the identity.
/// Antiparallel (|a x b| <= 4 eps for the normalized vectors, with a . b < 0): the 180 deg rotation about
/// completeToBasis(a).s, i.e. eq. (13)-(14) with rotlab's deterministic tie-break - a
/// documented choice, since every axis perpendicular to a works.
/// Throws InputError for a zero or non-finite vector.
Quaternion rotationBetween(const Vec3& from, const Vec3& to);

/// rotationBetween's rotation and which case it took.
struct VectorAlignment {
  Quaternion rotation;
  bool antiparallel = false;  // the 180 deg turn about eq. (13)-(14)'s s (any perpendicular axis works)
};
VectorAlignment alignVectors(const Vec3& from, const Vec3& to);

/// The direction of v as a unit vector, also when |v| under- or overflows (components near the
/// ends of the double range). Throws InputError naming `which` ("from", "to") for a zero or
/// non-finite vector.
Vec3 unitDirection(const Vec3& v, const char* which);

}  // namespace rotlab
