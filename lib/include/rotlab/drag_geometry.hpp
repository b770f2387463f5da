#pragma once
// More geometry of grabbing a rotation with the mouse (besides arcball.hpp's rays, planes and
// spheres), for the explorer's ring and sphere drags: the back side of a sphere and its exact
// silhouette seen from the eye, the turn that follows a motion along a projected tangent, and
// how far a screen point lies from a projected curve. Plain vector geometry (no windowing, no
// rendering).

#include <rotlab/arcball.hpp>
#include <rotlab/types.hpp>

#include <glm/vec2.hpp>

#include <cstddef>
#include <optional>
#include <vector>

namespace rotlab {

using Vec2 = glm::dvec2;

/// The turn that moves a point by `motion_px` on the screen when the point's image moves by
/// `velocity_px_per_rad` per radian of the turn: the least-squares angle
/// (motion . velocity) / |velocity|^2, for a drag where the turn's plane is seen edge-on.
/// 0 for a zero velocity.
double angleAlongScreenTangentRad(const Vec2& motion_px, const Vec2& velocity_px_per_rad);

/// The two halves of a sphere as seen from an eye outside it, split by its silhouette.
enum class SphereSide { Near, Far };

/// Which side of the silhouette seen from `eye` the point on the sphere lies on: Near when
/// (point - centre) . (eye - centre) >= radius^2 (visible in front), Far otherwise.
SphereSide sphereSideSeenFrom(const Vec3& eye, const Vec3& point, const Vec3& centre, double radius);

/// The second point where the ray crosses the sphere (the far one, where it leaves the
/// sphere), or none when it misses it or leaves it behind the origin.
std::optional<Vec3> raySphereExitHit(const Ray& ray, const Vec3& centre, double radius);

/// The point of the sphere's silhouette, seen from `eye` (outside the sphere), nearest to
/// the ray from the eye along `direction`: the silhouette is the circle where the tangent
/// cone from the eye touches the sphere, centre c + (r^2 / d^2) (eye - c), radius
/// r sqrt(1 - r^2 / d^2) with d = |eye - c|; the nearest point lies in the plane of the
/// cone's axis and the ray. For a ray straight at the centre, any silhouette point would do:
/// the one towards `fallback_up` (projected onto the silhouette's plane) is returned.
/// Throws InputError for an eye inside or on the sphere, or a non-positive radius.
Vec3 nearestSilhouettePoint(const Vec3& eye, const Vec3& direction, const Vec3& centre, double radius,
                            const Vec3& fallback_up = Vec3(0.0, 0.0, 1.0));

/// The point of the sphere under the ray on the given side of the silhouette seen from
/// `eye` (the first crossing, raySphereHit, for Near; the second for Far), or the nearest
/// silhouette point when the ray misses the sphere: a point dragged over the front or the
/// back of the sphere follows the mouse and stays on the rim when the mouse leaves it.
Vec3 spherePointUnderRayOnSide(const Ray& ray, const Vec3& eye, const Vec3& centre, double radius,
                               SphereSide side);

/// The point of a polyline (vertices in pixels) nearest to `point_px`.
struct PolylineHit {
  double distance_px = 0.0;
  std::size_t segment = 0;  // from vertex `segment` to vertex `segment + 1` (mod n if closed)
  double t = 0.0;           // in [0, 1] along that segment
};
/// Closed: the last vertex joins the first. Throws InputError for fewer than two vertices.
PolylineHit nearestOnPolyline(const Vec2& point_px, const std::vector<Vec2>& vertices_px, bool closed);

}  // namespace rotlab
