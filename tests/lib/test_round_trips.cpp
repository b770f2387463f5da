// Round trips matrix <-> quaternion <-> axis-angle <-> rotation vector <-> all 24 Euler
// conventions, over 10^4 seeded random rotations (rotlab::RandomRotations) and an edge list.
//
// Tolerances (stated once, used below):
//  - kEntry = 1e-13: matrix entries / quaternion components after a chain of conversions.
//    Each conversion is a few ulps (1e-16 .. 1e-15); the chains here have up to four links.
//  - kEuler = 1e-12: rebuild from extracted Euler angles. Random rotations come arbitrarily
//    close to gimbal lock; a well-done extraction rebuilds to ~1e-15 regardless, and 1e-12
//    still catches an ill-conditioned split of the outer angles (error eps / distance) for
//    rotations within 2e-4 rad of lock. Within the gimbal tolerance (1e-9) the documented loss
//    is 2 * distance (euler.hpp), so those rotations get 2 * distance + kEuler.

#include "test_support.hpp"

#include <cstdio>
#include <cstring>
#include <limits>

namespace {

using namespace rotlab_test;
using rotlab::EulerAnglesRad;
using rotlab::EulerSequence;
using rotlab::EulerSolution;

constexpr double kEntry = 1e-13;
constexpr double kEuler = 1e-12;

/// All round trips for one rotation, given as a unit quaternion (any sign).
void checkAllRoundTrips(const Quaternion& q_in, const std::string& label) {
  SCOPED_TRACE(label + " q=" + str(q_in));
  const Quaternion q = q_in;
  const Eigen::Matrix3d ref = toEigen(q).normalized().toRotationMatrix();  // Eigen's, independent

  // quaternion -> matrix -> quaternion
  const Mat3 m = rotlab::quaternionToMatrix(q);
  ASSERT_LT(maxAbsDiff(m, ref), kEntry);
  EXPECT_LT(rotlab::orthogonalityError(m), 1e-14);
  const Quaternion qm = rotlab::matrixToQuaternion(m);
  EXPECT_LT(maxAbsDiffUpToSign(qm, q), kEntry) << str(qm);
  EXPECT_NEAR(quatNorm(qm), 1.0, 1e-15);
  EXPECT_GE(qm.w, 0.0);  // canonical
  if (qm.w == 0.0) {
    const double first = qm.x != 0 ? qm.x : (qm.y != 0 ? qm.y : qm.z);
    EXPECT_GT(first, 0.0) << "w == 0 and the first non-zero component is not positive: " << str(qm);
  }

  // quaternion <-> axis-angle, matrix <-> axis-angle
  const rotlab::AxisAngle aa = rotlab::quaternionToAxisAngle(q);
  EXPECT_GE(aa.angle_rad, 0.0);
  EXPECT_LE(aa.angle_rad, kPi);
  EXPECT_NEAR(glm::length(aa.axis), 1.0, 1e-15);
  EXPECT_LT(maxAbsDiffUpToSign(Quaternion::fromAxisAngle(aa.axis, aa.angle_rad), q), kEntry);
  EXPECT_LT(maxAbsDiff(rotlab::axisAngleToMatrixRodrigues(aa.axis, aa.angle_rad), ref), kEntry);
  EXPECT_LT(maxAbsDiff(rotlab::axisAngleToMatrixBasis(aa.axis, aa.angle_rad), ref), kEntry);
  const rotlab::AxisAngle am = rotlab::matrixToAxisAngle(m);
  EXPECT_LT(maxAbsDiff(rotlab::axisAngleToMatrixRodrigues(am.axis, am.angle_rad), ref), kEntry);
  EXPECT_NEAR(am.angle_rad, aa.angle_rad, kEntry);

  // quaternion <-> rotation vector
  const Vec3 w = rotlab::quaternionToRotationVector(q);
  EXPECT_LE(glm::length(w), kPi + 1e-15);
  EXPECT_LT(maxAbsDiffUpToSign(rotlab::rotationVectorToQuaternion(w), q), kEntry);
  EXPECT_NEAR(glm::length(w), aa.angle_rad, kEntry);

  // the Rotation value type
  const rotlab::Rotation r = rotlab::Rotation::fromQuaternion(q);
  EXPECT_LT(maxAbsDiff(r.matrix(), ref), kEntry);
  EXPECT_LT(maxAbsDiffUpToSign(rotlab::Rotation::fromMatrix(m).quaternion(), q), kEntry);
  EXPECT_LT(maxAbsDiff(rotlab::Rotation::fromAxisAngle(aa.axis, aa.angle_rad).matrix(), ref), kEntry);
  EXPECT_LT(maxAbsDiff(rotlab::Rotation::fromRotationVector(w).matrix(), ref), kEntry);
  EXPECT_NEAR(r.angleRad(), aa.angle_rad, kEntry);

  // all 24 Euler conventions, from the matrix and from the quaternion, both branches
  for (const EulerSequence& seq : EulerSequence::all()) {
    for (int path = 0; path < 2; ++path) {
      const EulerSolution s = path == 0 ? rotlab::matrixToEuler(m, seq) : rotlab::quaternionToEuler(q, seq);
      // built only when a check fails (gtest evaluates the streamed message lazily)
      const auto where = [&] {
        return std::string(path == 0 ? "matrixToEuler " : "quaternionToEuler ") + seq.name() + " got " +
               str(s.angles_rad);
      };
      ASSERT_TRUE(inPrimaryRange(seq, s.angles_rad)) << where();
      const double allowed = kEuler + (s.gimbal_lock ? 2 * s.distance_from_singularity_rad : 0.0);
      EXPECT_LT(maxAbsDiff(ref, eulerReferenceFast(seq, s.angles_rad)), allowed) << where();
      EXPECT_LT(maxAbsDiffUpToSign(rotlab::eulerToQuaternion(seq, s.angles_rad), q), allowed) << where();
      EXPECT_EQ(s.gimbal_lock, s.distance_from_singularity_rad <= rotlab::kGimbalToleranceRad) << where();
      if (s.gimbal_lock) {
        EXPECT_EQ(s.angles_rad[2], 0.0) << where();
        EXPECT_FALSE(s.alternative_rad.has_value()) << where();
      } else {
        ASSERT_TRUE(s.alternative_rad.has_value()) << where();
        EXPECT_LT(maxAbsDiff(ref, eulerReferenceFast(seq, *s.alternative_rad)), kEuler)
            << where() << " alternative " << str(*s.alternative_rad);
      }
    }
    // matrix and quaternion paths agree where the angles are well conditioned
    const EulerSolution sm = rotlab::matrixToEuler(m, seq), sq = rotlab::quaternionToEuler(q, seq);
    if (sm.distance_from_singularity_rad > 1e-3) {
      EXPECT_LT(maxAngleDiff(sm.angles_rad, sq.angles_rad), 1e-11) << seq.name();
    }
  }
}

TEST(RoundTrips, TenThousandRandomRotations) {
  rotlab::RandomRotations random(20260414);
  for (int n = 0; n < 10000; ++n) {
    Quaternion q = random.next();
    if (n % 2) q = -q;  // negative w half the time
    checkAllRoundTrips(q, "random #" + std::to_string(n));
    if (::testing::Test::HasFailure()) {  // one report is enough; do not flood the log
      ADD_FAILURE() << "stopping after the first failing random rotation #" << n;
      return;
    }
  }
}

TEST(RoundTrips, EdgeList) {
  const double s3 = 1.0 / std::sqrt(3.0);
  const double h = std::sqrt(0.5);
  struct Edge {
    const char* name;
    Quaternion q;
  };
  std::vector<Edge> edges = {
      {"identity", Quaternion::identity()},
      {"minus identity", Quaternion::fromWxyz(-1, 0, 0, 0)},
      {"1e-9 rad about (1,2,3)", Quaternion::fromAxisAngle({1, 2, 3}, 1e-9)},
      {"1e-9 rad about z", Quaternion::fromAxisAngle({0, 0, 1}, 1e-9)},
      {"exactly 180 about x", Quaternion::fromWxyz(0, 1, 0, 0)},
      {"exactly 180 about y", Quaternion::fromWxyz(0, 0, 1, 0)},
      {"exactly 180 about z", Quaternion::fromWxyz(0, 0, 0, 1)},
      {"exactly 180 about -x", Quaternion::fromWxyz(0, -1, 0, 0)},
      {"exactly 180 about (1,1,1)", Quaternion::fromWxyz(0, s3, s3, s3)},
      {"exactly 180 about -(1,1,1)", Quaternion::fromWxyz(0, -s3, -s3, -s3)},
      {"w = 0, (0, -0.6, 0, 0.8)", Quaternion::fromWxyz(0, -0.6, 0, 0.8)},
      {"w = 0, (0, 0, -h, h)", Quaternion::fromWxyz(0, 0, -h, h)},
      {"negative w", Quaternion::fromWxyz(-0.5, 0.5, 0.5, 0.5)},
      {"negative w near -1", Quaternion::fromAxisAngle({0.2, -0.4, 1}, 2 * kPi - 1e-7)},
      {"pi - 1e-9 about (1,1,1)", Quaternion::fromAxisAngle({1, 1, 1}, kPi - 1e-9)},
      {"90 about x", Quaternion::fromWxyz(h, h, 0, 0)},
      {"80 about (1,1,1) (the exercise)", Quaternion::fromAxisAngle({1, 1, 1}, rotlab::degToRad(80))},
  };
  for (const Edge& e : edges) checkAllRoundTrips(e.q, e.name);

  // Each sequence at its gimbal lock and 1e-6 ... 1e-12 rad away, built as a QUATERNION
  // (so the matrix entries carry absolute, not relative, rounding errors).
  for (const EulerSequence& seq : EulerSequence::all()) {
    const std::vector<double> singular =
        seq.isProperEuler() ? std::vector<double>{0.0, kPi} : std::vector<double>{kPi / 2, -kPi / 2};
    for (double sv : singular) {
      for (double delta : {0.0, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12}) {
        const double toward = (seq.isProperEuler() ? (sv == 0.0 ? 1.0 : -1.0) : (sv > 0 ? -1.0 : 1.0));
        const EulerAnglesRad a{0.7, sv + toward * delta, -1.9};
        const Quaternion q = fromEigen(eulerReferenceQuat(seq, a));
        checkAllRoundTrips(q, seq.name() + " middle " + str(a));
      }
    }
  }
}

// Files store a rotation's quaternion; loading it back must give the same bits, which
// re-normalizing does not (the count printed below is why fromUnitQuaternionExact exists).
TEST(RoundTrips, UnitQuaternionExactKeepsEveryBit) {
  using rotlab::Rotation;
  const auto same_bits = [](const Quaternion& a, const Quaternion& b) {
    return std::memcmp(&a, &b, sizeof(Quaternion)) == 0;
  };
  TestRng rng(77);
  int renormalization_moved = 0;
  for (int n = 0; n < 5000; ++n) {
    const Quaternion q = Rotation::fromQuaternion(rng.anyQuaternion()).quaternion();  // unit, canonical
    ASSERT_TRUE(same_bits(Rotation::fromUnitQuaternionExact(q).quaternion(), q)) << str(q);
    // The other sign of the same rotation comes back canonical, still bit for bit (negation).
    ASSERT_TRUE(same_bits(Rotation::fromUnitQuaternionExact(-q).quaternion(), q)) << str(q);
    if (!same_bits(Rotation::fromQuaternion(q).quaternion(), q)) ++renormalization_moved;
  }
  std::printf("re-normalizing moved %d of 5000 unit quaternions by an ulp\n", renormalization_moved);
  // w == 0 and signed zeros: the first non-zero component decides the sign, -0.0 does not.
  const Quaternion half_turn = Rotation::fromUnitQuaternionExact(Quaternion::fromWxyz(0.0, 0.0, -1.0, 0.0)).quaternion();
  EXPECT_TRUE(same_bits(half_turn, Quaternion::fromWxyz(-0.0, -0.0, 1.0, -0.0))) << str(half_turn);
  const Quaternion signed_zero = Quaternion::fromWxyz(-0.0, 0.0, 1.0, 0.0);
  EXPECT_TRUE(same_bits(Rotation::fromUnitQuaternionExact(signed_zero).quaternion(), signed_zero));
  // Within the tolerance it keeps q, beyond it normalizes as fromQuaternion does: a Rotation
  // is always unit to ~1e-14.
  const Quaternion nearly = Quaternion::fromWxyz(1.0 + 2e-15, 0.0, 0.0, 0.0);
  EXPECT_EQ(Rotation::fromUnitQuaternionExact(nearly).quaternion().w, 1.0 + 2e-15);
  for (double w : {1.0 + 1e-9, -2.0, 0.5}) {
    const Rotation r = Rotation::fromUnitQuaternionExact(Quaternion::fromWxyz(w, 0.0, 0.0, 0.0));
    EXPECT_EQ(r.quaternion().w, 1.0) << w;
  }
  EXPECT_THROW(Rotation::fromUnitQuaternionExact(Quaternion::fromWxyz(0, 0, 0, 0)), rotlab::InputError);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(Rotation::fromUnitQuaternionExact(Quaternion::fromWxyz(nan, 0, 0, 0)), rotlab::InputError);
}

}  // namespace
