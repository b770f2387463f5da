// The convention detective: pairs made with each reading are explained by it (or by an
// equivalent plainer reading), and unrelated pairs by none.
#include <rotlab/tools/identify.hpp>

#include <rotlab/angle.hpp>
#include <rotlab/random.hpp>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <numbers>
#include <random>

namespace {

using rotlab::EulerSequence;
using rotlab::Rotation;
using rotlab::tools::Reading;

// The rotation of a reading, built here with Eigen from the definition of each reading.
Eigen::Matrix3d independentMatrix(const Reading& r, std::array<double, 3> a) {
  if (r.reversed) std::swap(a[0], a[2]);
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  for (int i = 0; i < 3; ++i) {
    const double angle = r.radians ? a[static_cast<std::size_t>(i)] : a[static_cast<std::size_t>(i)] * std::numbers::pi / 180;
    const int axis = static_cast<int>(r.sequence.axis(i));
    const Eigen::Matrix3d basic = Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
    // intrinsic: R = R1 R2 R3 (each about the moved axes); extrinsic: R = R3 R2 R1.
    m = r.sequence.isIntrinsic() ? Eigen::Matrix3d(m * basic) : Eigen::Matrix3d(basic * m);
  }
  return r.passive ? Eigen::Matrix3d(m.transpose()) : m;
}

Rotation fromEigen(const Eigen::Matrix3d& m) {
  const Eigen::Quaterniond q(m);
  return Rotation::fromQuaternion(rotlab::Quaternion::fromWxyz(q.w(), q.x(), q.y(), q.z()));
}

int rank(const Reading& r) { return (r.radians ? 1 : 0) + (r.reversed ? 2 : 0) + (r.passive ? 4 : 0); }

TEST(Identify, EveryReadingIsFoundFirstOrAfterAnEquivalentPlainerOne) {
  std::mt19937_64 engine(7);
  std::uniform_real_distribution<double> angle(-170.0, 170.0);
  int checked = 0;
  for (bool passive : {false, true})
    for (bool reversed : {false, true})
      for (bool radians : {false, true})
        for (const EulerSequence& sequence : EulerSequence::all()) {
          Reading made;
          made.sequence = sequence;
          made.radians = radians;
          made.reversed = reversed;
          made.passive = passive;
          const double scale = radians ? std::numbers::pi / 180 : 1.0;  // radians within (-3, 3)
          const std::array<double, 3> a = {angle(engine) * scale, angle(engine) * scale * 0.5, angle(engine) * scale};
          const Rotation target = fromEigen(independentMatrix(made, a));
          const auto readings = rotlab::tools::identify(a, target);
          const auto matches = rotlab::tools::matchingReadings(readings, 1e-6);
          SCOPED_TRACE(made.description());
          ASSERT_FALSE(matches.empty());
          bool found = false;
          for (const Reading& m : matches) {
            found = found || (m.sequence == made.sequence && m.radians == radians && m.reversed == reversed &&
                              m.passive == passive);
            // Every match really gives the target.
            EXPECT_TRUE(fromEigen(independentMatrix(m, a)).isApprox(target, 1e-9)) << m.description();
          }
          EXPECT_TRUE(found);
          EXPECT_LE(rank(matches.front()), rank(made));
          ++checked;
        }
  EXPECT_EQ(checked, 192);
}

TEST(Identify, IntrinsicEqualsExtrinsicReversedAndThePlainerComesFirst) {
  // Intrinsic ZYX (a, b, c) is extrinsic xyz (c, b, a): as written, the extrinsic reading of
  // (c, b, a) is plainer than the intrinsic one with the order reversed.
  const std::array<double, 3> written = {30.0, 20.0, 10.0};
  const Rotation target = Rotation::fromEuler(EulerSequence::parse("xyz"),
                                              {rotlab::degToRad(30), rotlab::degToRad(20), rotlab::degToRad(10)});
  const auto matches = rotlab::tools::matchingReadings(rotlab::tools::identify(written, target), 1e-6);
  ASSERT_GE(matches.size(), 2u);
  EXPECT_EQ(matches[0].description(), "extrinsic xyz, degrees, angles as written, active");
  EXPECT_EQ(matches[1].description(), "intrinsic ZYX, degrees, angles in reversed order, active");
}

TEST(Identify, AnUnrelatedPairHasNoReadingAndTheClosestAreListed) {
  rotlab::RandomRotations random(99);
  for (int i = 0; i < 20; ++i) {
    const std::array<double, 3> a = {12.5 + i, -40.0 + 3 * i, 77.0 - i};
    const Rotation unrelated = Rotation::fromQuaternion(random.next());
    const auto readings = rotlab::tools::identify(a, unrelated);
    EXPECT_TRUE(rotlab::tools::matchingReadings(readings, 1e-6).empty());
    ASSERT_EQ(readings.size(), 192u);
    for (std::size_t k = 1; k < readings.size(); ++k) EXPECT_LE(readings[k - 1].error_deg, readings[k].error_deg);
    // The error is the angle between the reading's rotation and the target, computed here.
    const Eigen::Matrix3d m = independentMatrix(readings[0], a);
    const rotlab::Quaternion& q = unrelated.quaternion();
    const Eigen::Matrix3d t = Eigen::Quaterniond(q.w, q.x, q.y, q.z).toRotationMatrix();
    EXPECT_NEAR(Eigen::AngleAxisd(m.transpose() * t).angle() * 180 / std::numbers::pi, readings[0].error_deg, 1e-9);
  }
}

TEST(Identify, NonFiniteAnglesAreRefused) {
  EXPECT_THROW(rotlab::tools::identify({1.0, std::numeric_limits<double>::quiet_NaN(), 2.0}, Rotation::identity()),
               rotlab::InputError);
}

}  // namespace
