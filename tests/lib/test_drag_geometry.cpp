// The geometry of mouse drags (drag_geometry.hpp) against Eigen's lines, Pythagoras, a
// right-triangle construction of the silhouette, and brute-force searches.

#include "test_support.hpp"

#include <rotlab/drag_geometry.hpp>

#include <Eigen/Geometry>

namespace {

using namespace rotlab_test;
using rotlab::Vec2;
using rotlab::Ray;

std::mt19937_64& rng() {
  static std::mt19937_64 engine(20261216);
  return engine;
}
double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng()); }
Eigen::Vector3d randomVector(double scale) { return scale * Eigen::Vector3d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)); }
Eigen::Vector3d randomUnit() {
  for (;;) {
    const Eigen::Vector3d v = randomVector(1.0);
    if (v.norm() > 0.1 && v.norm() <= 1.0) return v.normalized();
  }
}

TEST(DragGeometry, AngleAlongScreenTangentIsTheLeastSquaresTurn) {
  for (int i = 0; i < 100; ++i) {
    const Vec2 velocity(uniform(-50, 50), uniform(-50, 50));
    const double angle = uniform(-1, 1);
    // A sideways component (perpendicular to the velocity) does not turn.
    const Vec2 sideways = uniform(-30, 30) * Vec2(-velocity.y, velocity.x);
    EXPECT_NEAR(rotlab::angleAlongScreenTangentRad(angle * velocity + sideways, velocity), angle, 1e-12);
  }
  EXPECT_EQ(rotlab::angleAlongScreenTangentRad(Vec2(3, 4), Vec2(0, 0)), 0.0);
}

// The crossings from the foot of the perpendicular from the centre onto the line, offset by
// the half chord sqrt(r^2 - h^2) (Pythagoras), with Eigen's line.
TEST(DragGeometry, RaySphereCrossingsByPythagoras) {
  int hits = 0;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d centre = randomVector(1.0), origin = centre + randomUnit() * uniform(2.0, 8.0);
    const double radius = uniform(0.5, 1.5);
    const Eigen::Vector3d direction = (centre + randomVector(2.0) - origin).normalized();
    const Eigen::ParametrizedLine<double, 3> line(origin, direction);
    const double s_foot = (centre - origin).dot(direction);
    const double h = (line.pointAt(s_foot) - centre).norm();
    const Ray ray{fromEigen(origin), fromEigen(Eigen::Vector3d(direction * 2.5))};
    const Vec3 eye = fromEigen(origin), c = fromEigen(centre);
    const auto far = rotlab::raySphereExitHit(ray, c, radius);
    if (std::abs(h - radius) < 1e-6) continue;  // grazing
    if (h > radius || s_foot < 0.0) {
      EXPECT_FALSE(far.has_value());
      continue;
    }
    ++hits;
    const double half_chord = std::sqrt(radius * radius - h * h);
    ASSERT_TRUE(far.has_value());
    EXPECT_LT(maxAbsDiff(*far, fromEigen(line.pointAt(s_foot + half_chord))), 1e-9);
    const Vec3 near = rotlab::spherePointUnderRayOnSide(ray, eye, c, radius, rotlab::SphereSide::Near);
    EXPECT_LT(maxAbsDiff(near, fromEigen(line.pointAt(s_foot - half_chord))), 1e-9);
    EXPECT_EQ(maxAbsDiff(rotlab::spherePointUnderRayOnSide(ray, eye, c, radius, rotlab::SphereSide::Far), *far), 0.0);
    EXPECT_EQ(rotlab::sphereSideSeenFrom(eye, near, c, radius), rotlab::SphereSide::Near);
    EXPECT_EQ(rotlab::sphereSideSeenFrom(eye, *far, c, radius), rotlab::SphereSide::Far);
  }
  EXPECT_GT(hits, 50);
}

// The silhouette circle by the right triangle eye-tangent point-centre: the tangent from
// the eye has length sqrt(d^2 - r^2) and meets the cone's axis at the angle asin(r / d).
// The returned point must be on that circle and no farther (in angle seen from the eye)
// from the ray than any of 3600 sampled circle points.
TEST(DragGeometry, NearestSilhouettePointIsOnTheTangentConeAndNearest) {
  for (int i = 0; i < 60; ++i) {
    const Eigen::Vector3d centre = randomVector(1.0);
    const double radius = uniform(0.5, 1.5), distance = uniform(1.3, 6.0) * radius;
    const Eigen::Vector3d eye = centre + distance * randomUnit();
    const Eigen::Vector3d axis = (centre - eye).normalized();
    const double half_angle = std::asin(radius / distance), tangent = std::sqrt(distance * distance - radius * radius);
    // A ray outside the cone (misses the sphere).
    Eigen::Vector3d side = axis.cross(randomUnit()).normalized();
    const double ray_angle = half_angle + uniform(0.05, 0.6);
    const Eigen::Vector3d direction = std::cos(ray_angle) * axis + std::sin(ray_angle) * side;

    const Vec3 point = rotlab::nearestSilhouettePoint(fromEigen(eye), fromEigen(direction), fromEigen(centre), radius);
    const Eigen::Vector3d p = toEigen(point);
    EXPECT_NEAR((p - centre).norm(), radius, 1e-12);
    EXPECT_NEAR((p - eye).norm(), tangent, 1e-9);
    EXPECT_NEAR((p - eye).dot(p - centre), 0.0, 1e-9);  // the sight line touches the sphere
    const auto angle_to_ray = [&](const Eigen::Vector3d& q) {
      return std::acos(std::clamp((q - eye).normalized().dot(direction), -1.0, 1.0));
    };
    const Eigen::Vector3d u = axis.unitOrthogonal(), v = axis.cross(u);
    double best_sampled = 10.0;
    for (int k = 0; k < 3600; ++k) {
      const double phi = 2.0 * kPi * k / 3600;
      const Eigen::Vector3d sight =
          std::cos(half_angle) * axis + std::sin(half_angle) * (std::cos(phi) * u + std::sin(phi) * v);
      best_sampled = std::min(best_sampled, angle_to_ray(eye + tangent * sight));
    }
    EXPECT_LE(angle_to_ray(p), best_sampled + 1e-12);
    EXPECT_NEAR(angle_to_ray(p), ray_angle - half_angle, 1e-9);
  }
  EXPECT_THROW(rotlab::nearestSilhouettePoint(Vec3(0.5, 0, 0), Vec3(1, 0, 0), Vec3(0.0), 1.0), rotlab::InputError);
  // Straight at the centre: the point towards the fallback up.
  const Vec3 p = rotlab::nearestSilhouettePoint(Vec3(4, 0, 0), Vec3(-1, 0, 0), Vec3(0.0), 1.0);
  EXPECT_GT(p.z, 0.9);
}

TEST(DragGeometry, SpherePointUnderRayFollowsTheSideAndKeepsToTheRim) {
  const Vec3 eye(5.0, 0.0, 0.0), centre(0.0);
  const Ray hit{eye, Vec3(-1.0, 0.1, 0.05)};
  EXPECT_GT(rotlab::spherePointUnderRayOnSide(hit, eye, centre, 1.0, rotlab::SphereSide::Near).x, 0.0);
  EXPECT_LT(rotlab::spherePointUnderRayOnSide(hit, eye, centre, 1.0, rotlab::SphereSide::Far).x, 0.0);
  const Ray miss{eye, Vec3(-1.0, 0.5, 0.0)};
  for (auto side : {rotlab::SphereSide::Near, rotlab::SphereSide::Far}) {
    const Vec3 p = rotlab::spherePointUnderRayOnSide(miss, eye, centre, 1.0, side);
    EXPECT_NEAR(glm::length(p), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(p - eye, p), 0.0, 1e-12);  // on the silhouette
    EXPECT_GT(p.y, 0.0);                            // on the ray's side
  }
}

TEST(DragGeometry, NearestOnPolylineAgreesWithDenseSampling) {
  for (int i = 0; i < 50; ++i) {
    std::vector<Vec2> vertices;
    const int n = 2 + i % 7;
    for (int k = 0; k < n; ++k) vertices.emplace_back(uniform(0, 400), uniform(0, 300));
    const Vec2 point(uniform(-50, 450), uniform(-50, 350));
    const bool closed = i % 2 == 0;
    const rotlab::PolylineHit hit = rotlab::nearestOnPolyline(point, vertices, closed);
    double sampled = 1e9;
    const int segments = closed ? n : n - 1;
    for (int s = 0; s < segments; ++s)
      for (int j = 0; j <= 2000; ++j) {
        const double t = j / 2000.0;
        const Vec2 q = (1 - t) * vertices[static_cast<std::size_t>(s)] + t * vertices[static_cast<std::size_t>((s + 1) % n)];
        sampled = std::min(sampled, std::hypot(q.x - point.x, q.y - point.y));
      }
    EXPECT_LE(hit.distance_px, sampled + 1e-9);
    EXPECT_GT(hit.distance_px, sampled - 0.5);  // the samples are at most 0.25 px apart here
    const Vec2 a = vertices[hit.segment], b = vertices[(hit.segment + 1) % static_cast<std::size_t>(n)];
    const Vec2 q = (1 - hit.t) * a + hit.t * b;
    EXPECT_NEAR(std::hypot(q.x - point.x, q.y - point.y), hit.distance_px, 1e-9);
  }
  EXPECT_THROW(rotlab::nearestOnPolyline(Vec2(0, 0), {Vec2(1, 1)}, false), rotlab::InputError);
}

}  // namespace
