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

}  // namespace rotlab
