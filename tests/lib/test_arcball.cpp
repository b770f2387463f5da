// Shoemake's arcball and the panes' ray geometry (rotlab/arcball.hpp), against Eigen and
// against the arcball's defining properties.

#include "test_support.hpp"

#include <rotlab/arcball.hpp>

namespace {

using namespace rotlab_test;
using rotlab::Rotation;

std::mt19937_64& rng() {
  static std::mt19937_64 engine(20261216);
  return engine;
}
double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng()); }
Eigen::Vector3d randomUnit() {
  Eigen::Vector3d v;
  do v = Eigen::Vector3d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
  while (v.norm() < 0.1 || v.norm() > 1.0);
  return v.normalized();
}
// A random point inside the ball's circle (x^2 + y^2 < 0.95).
std::pair<double, double> randomDisc() {
  double x, y;
  do {
    x = uniform(-1, 1);
    y = uniform(-1, 1);
  } while (x * x + y * y > 0.95);
  return {x, y};
}

TEST(Arcball, PointInsideLiesOnTheFrontHemisphere) {
  for (int i = 0; i < 200; ++i) {
    const auto [x, y] = randomDisc();
    const Vec3 p = rotlab::arcballPoint(x, y);
    EXPECT_DOUBLE_EQ(p.x, x);
    EXPECT_DOUBLE_EQ(p.y, y);
    EXPECT_NEAR(p.z, std::sqrt(1.0 - x * x - y * y), 1e-15);
    EXPECT_NEAR(toEigen(p).norm(), 1.0, 1e-15);
  }
  EXPECT_EQ(rotlab::arcballPoint(0.0, 0.0), Vec3(0.0, 0.0, 1.0));
}

TEST(Arcball, PointOutsideIsTheNearestRimPoint) {
  const Vec3 p = rotlab::arcballPoint(3.0, -4.0);
  EXPECT_NEAR(p.x, 0.6, 1e-15);
  EXPECT_NEAR(p.y, -0.8, 1e-15);
  EXPECT_EQ(p.z, 0.0);
  EXPECT_THROW(rotlab::arcballPoint(std::nan(""), 0.0), rotlab::InputError);
  EXPECT_THROW(rotlab::arcballPoint(0.0, INFINITY), rotlab::InputError);
}

TEST(Arcball, RotationTurnsAboutTheCrossProductByTwiceTheArc) {
  for (int i = 0; i < 300; ++i) {
    const auto [x0, y0] = randomDisc();
    const auto [x1, y1] = randomDisc();
    const Eigen::Vector3d a = toEigen(rotlab::arcballPoint(x0, y0));
    const Eigen::Vector3d b = toEigen(rotlab::arcballPoint(x1, y1));
    // Eigen's FromTwoVectors turns a onto b by the arc angle; the arcball turns twice as far.
    const Eigen::AngleAxisd arc(Eigen::Quaterniond::FromTwoVectors(a, b));
    const Eigen::Matrix3d expected = Eigen::AngleAxisd(2.0 * arc.angle(), arc.axis()).toRotationMatrix();
    const Rotation r = rotlab::arcballRotation(fromEigen(a), fromEigen(b));
    EXPECT_LT(maxAbsDiff(r.matrix(), expected), 1e-12) << "from " << str(fromEigen(a)) << " to " << str(fromEigen(b));
    const double arc_rad = std::acos(std::clamp(a.dot(b), -1.0, 1.0));
    // The library's angle is in [0, pi]: 2 arc folds back beyond a quarter turn of arc.
    const double expected_angle = 2.0 * arc_rad <= kPi ? 2.0 * arc_rad : 2.0 * kPi - 2.0 * arc_rad;
    EXPECT_NEAR(r.angleRad(), expected_angle, 1e-7);
  }
}

TEST(Arcball, RotationReflectsTheStartPointInTheEndPoint) {
  // With a, b as pure unit quaternions, q = [a.b, a x b] = -b a, so q a q* = b a b* = 2 (a.b) b - a:
  // the start point reflected in the end point's line.
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d a = randomUnit(), b = randomUnit();
    const Vec3 turned = rotlab::arcballRotation(fromEigen(a), fromEigen(b)).apply(fromEigen(a));
    EXPECT_LT(maxAbsDiff(turned, fromEigen(Eigen::Vector3d(2.0 * a.dot(b) * b - a))), 1e-12);
  }
}

TEST(Arcball, ArcsAlongOneGreatCircleAdd) {
  // Shoemake's path independence: on one great circle, p0 -> p1 then p1 -> p2 is p0 -> p2.
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d n = randomUnit();
    const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
    auto on_circle = [&](double t) { return fromEigen(Eigen::Vector3d(std::cos(t) * u + std::sin(t) * v)); };
    const double t0 = uniform(-3, 3), t1 = uniform(-3, 3), t2 = uniform(-3, 3);
    const Rotation stepwise = rotlab::arcballRotation(on_circle(t0), on_circle(t1))
                                  .then(rotlab::arcballRotation(on_circle(t1), on_circle(t2)));
    EXPECT_TRUE(stepwise.isApprox(rotlab::arcballRotation(on_circle(t0), on_circle(t2)), 1e-12));
  }
}

TEST(Arcball, AFullCircleOfTheMouseReturnsToTheStart) {
  // The mouse goes once around outside the ball: every point is on the rim (a great circle),
  // and the small steps compose to the identity.
  Rotation total;
  Vec3 previous = rotlab::arcballPoint(2.0, 0.0);
  for (int step = 1; step <= 360; ++step) {
    const double t = 2.0 * kPi * step / 360.0;
    const Vec3 p = rotlab::arcballPoint(2.0 * std::cos(t), 1.5 * std::sin(t));
    total = total.then(rotlab::arcballRotation(previous, p));
    previous = p;
  }
  EXPECT_LT(total.angleRad(), 1e-9);
  // Opposite rim points: an arc of 180 deg turns by 360 deg, i.e. not at all.
  EXPECT_TRUE(rotlab::arcballRotation(rotlab::arcballPoint(1, 0), rotlab::arcballPoint(-1, 0)).isApprox(Rotation()));
}

TEST(Arcball, ConstrainedPointsTurnAboutTheConstraintAxis) {
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d axis = randomUnit();
    const auto [x0, y0] = randomDisc();
    const auto [x1, y1] = randomDisc();
    const Vec3 a = rotlab::constrainToAxis(rotlab::arcballPoint(x0, y0), fromEigen(axis));
    const Vec3 b = rotlab::constrainToAxis(rotlab::arcballPoint(x1, y1), fromEigen(axis));
    for (const Vec3& p : {a, b}) {
      EXPECT_NEAR(toEigen(p).norm(), 1.0, 1e-14);
      EXPECT_NEAR(toEigen(p).dot(axis), 0.0, 1e-14);
      EXPECT_GE(p.z, 0.0);
    }
    const Rotation r = rotlab::arcballRotation(a, b);
    if (r.angleRad() < 1e-6) continue;
    EXPECT_NEAR(std::abs(toEigen(r.axisAngle().axis).dot(axis)), 1.0, 1e-12);
  }
}

TEST(Arcball, ConstrainedPointOfADegenerateCase) {
  // The point on the axis itself: Shoemake's defined answers.
  EXPECT_EQ(rotlab::constrainToAxis({0, 0, 1}, {0, 0, 2}), Vec3(1, 0, 0));
  const Vec3 p = rotlab::constrainToAxis({0, 1, 0}, {0, 1, 0});
  EXPECT_LT(maxAbsDiff(p, Vec3(-1, 0, 0)), 1e-15);
  const Vec3 q = rotlab::constrainToAxis({0.6, 0, 0.8}, {0.6, 0, 0.8});
  EXPECT_LT(maxAbsDiff(q, Vec3(0, 1, 0)), 1e-15);
  EXPECT_THROW(rotlab::constrainToAxis({0, 0, 1}, {0, 0, 0}), rotlab::InputError);
  EXPECT_THROW(rotlab::arcballRotation({0, 0, 0}, {0, 0, 1}), rotlab::InputError);
}

TEST(Arcball, RotationInFrameIsConjugation) {
  for (int i = 0; i < 100; ++i) {
    const Eigen::Matrix3d c = Eigen::AngleAxisd(uniform(0, kPi), randomUnit()).toRotationMatrix();
    const Eigen::Matrix3d a = Eigen::AngleAxisd(uniform(0, kPi), randomUnit()).toRotationMatrix();
    const Rotation in_world = rotlab::rotationInFrame(Rotation::fromMatrix(fromEigen(a)), fromEigen(c));
    EXPECT_LT(maxAbsDiff(in_world.matrix(), Eigen::Matrix3d(c.transpose() * a * c)), 1e-12);
  }
}

TEST(Arcball, SignedAngleAboutAnAxis) {
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d axis = randomUnit(), v = randomUnit();
    if (v.cross(axis).norm() < 0.05) continue;
    const double angle = uniform(-3.1, 3.1);
    const Eigen::Vector3d turned = Eigen::AngleAxisd(angle, axis) * v + uniform(-2, 2) * axis;
    EXPECT_NEAR(rotlab::signedAngleAboutRad(fromEigen(v), fromEigen(turned), fromEigen(Eigen::Vector3d(3.0 * axis))), angle, 1e-12);
  }
  EXPECT_EQ(rotlab::signedAngleAboutRad({0, 0, 1}, {1, 0, 0}, {0, 0, 1}), 0.0);
}

TEST(Arcball, NearestAxis) {
  const std::array<Vec3, 3> axes{Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  EXPECT_EQ(rotlab::nearestAxisIndex({0.2, -0.9, 0.3}, axes), 1);
  EXPECT_EQ(rotlab::nearestAxisIndex({0.1, 0.2, -0.9}, axes), 2);
  EXPECT_EQ(rotlab::nearestAxisIndex({1, 1, 0}, axes), 0);  // a tie: the lowest index
}

TEST(Arcball, RayMeetsSphere) {
  const Vec3 centre(0.5, -1.0, 2.0);
  const double radius = 1.3;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d origin = toEigen(centre) + uniform(3, 6) * randomUnit();
    // Aim near the centre: some rays hit, some miss.
    const Eigen::Vector3d target = toEigen(centre) + uniform(0, 2) * randomUnit();
    const rotlab::Ray ray{fromEigen(origin), fromEigen(Eigen::Vector3d(2.5 * (target - origin)))};
    const Eigen::Vector3d d = (target - origin).normalized();
    const double distance_to_line = (toEigen(centre) - origin).cross(d).norm();
    const auto hit = rotlab::raySphereHit(ray, centre, radius);
    ASSERT_EQ(hit.has_value(), distance_to_line <= radius);
    const Vec3 under = rotlab::spherePointUnderRay(ray, centre, radius);
    EXPECT_NEAR((toEigen(under) - toEigen(centre)).norm(), radius, 1e-12);
    if (hit) {
      EXPECT_NEAR((toEigen(*hit) - toEigen(centre)).norm(), radius, 1e-12);
      EXPECT_LT((toEigen(*hit) - origin).cross(d).norm(), 1e-12);  // on the ray
      EXPECT_LT((toEigen(*hit) - origin).dot(d), (toEigen(centre) - origin).dot(d));  // the front one
    } else {
      // On the silhouette: the radius to it is perpendicular to the ray.
      EXPECT_NEAR((toEigen(under) - toEigen(centre)).dot(d), 0.0, 1e-12);
    }
  }
  // From inside, the exit point; a sphere behind the origin is not hit.
  const auto exit = rotlab::raySphereHit({centre, {0, 0, 1}}, centre, radius);
  ASSERT_TRUE(exit.has_value());
  EXPECT_LT(maxAbsDiff(*exit, centre + Vec3(0, 0, radius)), 1e-15);
  EXPECT_FALSE(rotlab::raySphereHit({centre + Vec3(0, 0, 3), {0, 0, 1}}, centre, radius).has_value());
  EXPECT_THROW(rotlab::spherePointUnderRay({centre, {0, 0, 1}}, centre, 0.0), rotlab::InputError);
}

TEST(Arcball, RayMeetsPlane) {
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d n = randomUnit(), p = 2.0 * randomUnit(), origin = 5.0 * randomUnit();
    const Eigen::Vector3d d = randomUnit();
    const auto hit = rotlab::rayPlaneHit({fromEigen(origin), fromEigen(d)}, fromEigen(p), fromEigen(n));
    const double t = (p - origin).dot(n) / d.dot(n);
    ASSERT_EQ(hit.has_value(), t >= 0.0);
    if (hit) {
      EXPECT_NEAR((toEigen(*hit) - p).dot(n), 0.0, 1e-9);
      EXPECT_LT((toEigen(*hit) - origin).cross(d).norm(), 1e-9);
    }
  }
  EXPECT_FALSE(rotlab::rayPlaneHit({{0, 0, 1}, {1, 0, 0}}, {0, 0, 0}, {0, 0, 1}).has_value());
}

}  // namespace
