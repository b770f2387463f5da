#pragma once
// Shoemake's arcball (K. Shoemake, "ARCBALL: A User Interface for Specifying Three-Dimensional
// Orientation Using a Mouse", Graphics Interface 1992) and the small pieces of geometry the
// explorer's panes need to turn things with the mouse: rays against spheres and planes, the
// signed angle about an axis.
//
// Ball coordinates: the ball is the unit sphere seen from +z; a mouse position inside the
// ball's circle, measured from its centre in units of its radius (x right, y up), lies on the
// front hemisphere. A drag from ball point p0 to ball point p1 turns by the unit quaternion
// q = [p0 . p1, p0 x p1], the polar form (cos phi, sin phi u) of eq. (32)-(33) with phi the arc
// angle between p0 and p1, which by eq. (34) turns about u = p0 x p1 / |p0 x p1| by TWICE the
// arc angle. The rotation therefore depends only on the
// drag's two end points, and a mouse moved once around the ball's rim (end = start) turns by
// nothing. All vectors are in one frame (a camera's, for a pane); map the result to another
// frame with rotationInFrame().

#include <rotlab/rotation.hpp>
#include <rotlab/types.hpp>

#include <array>
#include <optional>

namespace rotlab {

/// The ball point under (x, y) in ball coordinates (unit radius): (x, y, sqrt(1 - x^2 - y^2))
/// inside the circle; outside it the nearest rim point (x, y) / |(x, y)| with z = 0. Always a
/// unit vector with z >= 0. Throws InputError for a non-finite coordinate.
Vec3 arcballPoint(double x, double y);

/// Shoemake's constrained point: `point` projected onto the great circle perpendicular to
/// `axis` (normalized here), normalized, and taken to the front hemisphere (negated when its
/// z < 0). When `point` is parallel to the axis (no projection), the great circle's point
/// (1, 0, 0) for an axis along z, otherwise the unit vector (-axis.y, axis.x, 0) / |...|.
/// Throws InputError for a zero or non-finite axis or a non-finite point.
Vec3 constrainToAxis(const Vec3& point, const Vec3& axis);

/// The arcball rotation of a drag from ball point `from` to ball point `to` (both normalized
/// here): the unit quaternion [from . to, from x to], i.e. about from x to by twice the angle
/// between them. Throws InputError for a zero or non-finite vector.
Rotation arcballRotation(const Vec3& from, const Vec3& to);

/// The rotation `a` written in a frame whose coordinates are c * (world coordinates) (c a
/// rotation matrix, e.g. a camera's view rotation), expressed in world coordinates:
/// c^T a c, the same angle about the axis c^T u.
Rotation rotationInFrame(const Rotation& a, const Mat3& world_to_frame);

/// The signed angle, in (-pi, pi], that turns the projection of `from` onto the plane
/// perpendicular to `axis` into that of `to`, positive counter-clockwise seen from the tip of
/// the axis (right-hand rule). 0 when either projection vanishes. Throws InputError for a zero
/// or non-finite axis.
double signedAngleAboutRad(const Vec3& from, const Vec3& to, const Vec3& axis);

/// Index (0, 1 or 2) of the candidate most nearly parallel or antiparallel to `direction`
/// (largest |dot| of the normalized vectors); the lowest index on a tie.
int nearestAxisIndex(const Vec3& direction, const std::array<Vec3, 3>& candidates);

/// A ray origin + t direction, t >= 0 (direction need not be unit).
struct Ray {
  Vec3 origin;
  Vec3 direction;
};

/// The first point where the ray meets the sphere (the front one seen from the origin), or
/// nothing when it misses it or the sphere lies behind the origin.
std::optional<Vec3> raySphereHit(const Ray& ray, const Vec3& centre, double radius);

/// The sphere's point under the ray: the first hit, or, when the ray misses, the point of
/// the sphere nearest to the ray (on its silhouette), so a drag off the sphere slides along
/// its rim. Throws InputError for a zero ray direction or a radius <= 0.
Vec3 spherePointUnderRay(const Ray& ray, const Vec3& centre, double radius);

/// Where the ray meets the plane through `point` with normal `normal`, or nothing when the
/// ray is parallel to the plane (|cos| < 1e-9) or the plane is behind the origin.
std::optional<Vec3> rayPlaneHit(const Ray& ray, const Vec3& point, const Vec3& normal);

}  // namespace rotlab
