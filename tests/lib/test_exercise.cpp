// The lecture's exercise: the Euler angles of a rotation by 80 deg about (1,1,1)/sqrt(3), in
// all 24 conventions, checked against an independent computation in the test:
//  - the matrix from Eigen::AngleAxisd,
//  - our own extraction formulas (test_support.hpp, plain asin/acos, derived by hand),
//  - Eigen's eulerAngles() for the intrinsic sequences (first angle in [0, pi], so it is one of
//    the two branches modulo 2 pi),
//  - and the angles must rebuild the rotation.
// The exercise rotation is far from every gimbal lock, so 1e-12 on angles, 1e-14 on entries.

#include "test_support.hpp"

namespace {

using namespace rotlab_test;
using rotlab::EulerAnglesRad;
using rotlab::EulerSequence;

Eigen::Matrix3d exerciseMatrix() {
  return Eigen::AngleAxisd(80.0 * kPi / 180.0, Eigen::Vector3d(1, 1, 1).normalized()).toRotationMatrix();
}

TEST(Exercise, EightyDegreesAboutOneOneOneAllConventions) {
  const Eigen::Matrix3d m = exerciseMatrix();
  const Quaternion q = fromEigen(Eigen::Quaterniond(Eigen::AngleAxisd(80.0 * kPi / 180.0, Eigen::Vector3d(1, 1, 1).normalized())));
  const rotlab::Rotation r = rotlab::Rotation::fromAxisAngle({1, 1, 1}, rotlab::degToRad(80));
  EXPECT_LT(maxAbsDiff(r.matrix(), m), 1e-15);
  for (const EulerSequence& seq : EulerSequence::all()) {
    SCOPED_TRACE(seq.name());
    const EulerAnglesRad own = ownExtraction(m, seq);
    ASSERT_LT(maxAbsDiff(eulerReference(seq, own), m), 1e-14) << "own extraction broken";
    const rotlab::EulerSolution sm = rotlab::matrixToEuler(fromEigen(m), seq);
    const rotlab::EulerSolution sq = rotlab::quaternionToEuler(q, seq);
    const rotlab::EulerSolution sr = r.euler(seq);
    for (const rotlab::EulerSolution* s : {&sm, &sq, &sr}) {
      EXPECT_FALSE(s->gimbal_lock);
      EXPECT_TRUE(inPrimaryRange(seq, s->angles_rad));
      EXPECT_LT(maxAngleDiff(s->angles_rad, own), 1e-12) << str(s->angles_rad) << " vs own " << str(own);
      EXPECT_LT(maxAbsDiff(eulerReference(seq, s->angles_rad), m), 1e-14);
      ASSERT_TRUE(s->alternative_rad.has_value());
      EXPECT_LT(maxAngleDiff(*s->alternative_rad, otherBranch(seq, own)), 1e-12);
      EXPECT_LT(maxAbsDiff(eulerReference(seq, *s->alternative_rad), m), 1e-14);
    }
    if (seq.isIntrinsic()) {
      const Eigen::Vector3d e = m.eulerAngles(idx(seq.axis(0)), idx(seq.axis(1)), idx(seq.axis(2)));
      const EulerAnglesRad ea{e(0), e(1), e(2)};
      ASSERT_LT(maxAbsDiff(eulerReference(seq, ea), m), 1e-14) << "Eigen's eulerAngles convention misread";
      EXPECT_LT(std::min(maxAngleDiff(sm.angles_rad, ea), maxAngleDiff(*sm.alternative_rad, ea)), 1e-12)
          << "Eigen " << str(ea) << " is neither branch";
    }
  }
}

// A few values by hand (degrees, to 0.01 deg) from the lecture's exercise, to read the test:
// by symmetry of the axis (1,1,1) the conventions related by a cyclic relabelling x->y->z
// have identical angles (ZXZ == XYX == YZY, XYZ == YZX == ZXY, ...). That is a property of the
// input, not of the code, and a strong check that all sequences are handled alike.
TEST(Exercise, CyclicSymmetryOfTheAxis) {
  const Mat3 m = fromEigen(exerciseMatrix());
  const char* groups[][3] = {{"ZXZ", "XYX", "YZY"}, {"ZYZ", "XZX", "YXY"}, {"XYZ", "YZX", "ZXY"}, {"XZY", "ZYX", "YXZ"},
                             {"zxz", "xyx", "yzy"}, {"zyz", "xzx", "yxy"}, {"xyz", "yzx", "zxy"}, {"xzy", "zyx", "yxz"}};
  for (const auto& g : groups) {
    const auto a = rotlab::matrixToEuler(m, EulerSequence::parse(g[0])).angles_rad;
    for (int k = 1; k < 3; ++k) {
      const auto b = rotlab::matrixToEuler(m, EulerSequence::parse(g[k])).angles_rad;
      EXPECT_LT(maxAngleDiff(a, b), 1e-12) << g[0] << " vs " << g[k] << ": " << str(a) << " " << str(b);
    }
  }
}

// The text form's example "euler ZXZ 70.85,63.31,-19.15" is the exercise's ZXZ answer rounded to
// two decimals: our own extraction gives (70.848, 63.314, -19.152) deg, and so does the library.
TEST(Exercise, TextFormExampleValuesMatchOwnExtraction) {
  const EulerAnglesRad own = ownExtraction(exerciseMatrix(), EulerSequence::parse("ZXZ"));
  const double a = own[0] * 180 / kPi, b = own[1] * 180 / kPi, c = own[2] * 180 / kPi;
  // the library agrees with our own numbers (independent of the example's rounding)
  const auto lib = rotlab::matrixToEuler(fromEigen(exerciseMatrix()), EulerSequence::parse("ZXZ")).angles_rad;
  EXPECT_NEAR(lib[0] * 180 / kPi, a, 1e-10);
  EXPECT_NEAR(lib[1] * 180 / kPi, b, 1e-10);
  EXPECT_NEAR(lib[2] * 180 / kPi, c, 1e-10);
  EXPECT_NEAR(a, 70.85, 0.01);
  EXPECT_NEAR(b, 63.31, 0.01);
  EXPECT_NEAR(c, -19.15, 0.01);
}

}  // namespace
