#pragma once
// The rotation that takes one vector onto another (the lecture's open question on the slide
// "Rotations from One Vector to Another").

#include <rotlab/quaternion.hpp>
#include <rotlab/types.hpp>

namespace rotlab {

/// The minimal rotation (smallest angle, axis perpendicular to both) taking the direction of
/// `from` onto the direction of `to`; lengths are ignored. Computed with the half-way vector
/// h = (a + b)/|a + b| as q = (a.h, a x h), which stays accurate for nearly antiparallel
/// inputs. Parallel: the identity. Antiparallel (|a + b| <= 1e-12 after normalization): the
/// 180 deg rotation about the axis of completeToBasis(a).s, i.e. eq. (13)-(14) with rotlab's
/// deterministic tie-break - a documented choice, since every axis perpendicular to a works.
/// Throws InputError for a zero or non-finite vector.
Quaternion rotationBetween(const Vec3& from, const Vec3& to);

}  // namespace rotlab
