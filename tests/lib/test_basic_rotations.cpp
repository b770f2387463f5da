// Basic rotations (eq. (3)-(5)), O(3) / SO(3) membership (eq. (1)-(2)), and the nearest rotation.

#include "test_support.hpp"

#include <Eigen/SVD>

namespace {

using namespace rotlab_test;
using rotlab::Axis;

// Eq. (3): every entry as printed. Same std::cos/std::sin on both sides, so equal up to a
// few ulps; the constant entries must be exactly 0 and 1.
TEST(BasicRotations, Eq3_RotationXEntryByEntry) {
  TestRng rng(3);
  for (int n = 0; n < 200; ++n) {
    const double phi = rng.uniform(-4 * kPi, 4 * kPi);
    const Mat3 r = rotlab::rotationX(phi);
    const double c = std::cos(phi), s = std::sin(phi);
    EXPECT_EQ(rotlab::at(r, 0, 0), 1.0);
    EXPECT_EQ(rotlab::at(r, 0, 1), 0.0);
    EXPECT_EQ(rotlab::at(r, 0, 2), 0.0);
    EXPECT_EQ(rotlab::at(r, 1, 0), 0.0);
    EXPECT_DOUBLE_EQ(rotlab::at(r, 1, 1), c);
    EXPECT_DOUBLE_EQ(rotlab::at(r, 1, 2), -s);
    EXPECT_EQ(rotlab::at(r, 2, 0), 0.0);
    EXPECT_DOUBLE_EQ(rotlab::at(r, 2, 1), s);
    EXPECT_DOUBLE_EQ(rotlab::at(r, 2, 2), c);
  }
}

// Eq. (4): note the sign pattern differs from (3) and (5): +sin in row 1, -sin in row 3.
TEST(BasicRotations, Eq4_RotationYEntryByEntry) {
  TestRng rng(4);
  for (int n = 0; n < 200; ++n) {
    const double phi = rng.uniform(-4 * kPi, 4 * kPi);
    const Mat3 r = rotlab::rotationY(phi);
    const double c = std::cos(phi), s = std::sin(phi);
    EXPECT_DOUBLE_EQ(rotlab::at(r, 0, 0), c);
    EXPECT_EQ(rotlab::at(r, 0, 1), 0.0);
    EXPECT_DOUBLE_EQ(rotlab::at(r, 0, 2), s);
    EXPECT_EQ(rotlab::at(r, 1, 0), 0.0);
    EXPECT_EQ(rotlab::at(r, 1, 1), 1.0);
    EXPECT_EQ(rotlab::at(r, 1, 2), 0.0);
    EXPECT_DOUBLE_EQ(rotlab::at(r, 2, 0), -s);
    EXPECT_EQ(rotlab::at(r, 2, 1), 0.0);
    EXPECT_DOUBLE_EQ(rotlab::at(r, 2, 2), c);
  }
}

TEST(BasicRotations, Eq5_RotationZEntryByEntry) {
  TestRng rng(5);
  for (int n = 0; n < 200; ++n) {
    const double phi = rng.uniform(-4 * kPi, 4 * kPi);
    const Mat3 r = rotlab::rotationZ(phi);
    const double c = std::cos(phi), s = std::sin(phi);
    EXPECT_DOUBLE_EQ(rotlab::at(r, 0, 0), c);
    EXPECT_DOUBLE_EQ(rotlab::at(r, 0, 1), -s);
    EXPECT_EQ(rotlab::at(r, 0, 2), 0.0);
    EXPECT_DOUBLE_EQ(rotlab::at(r, 1, 0), s);
    EXPECT_DOUBLE_EQ(rotlab::at(r, 1, 1), c);
    EXPECT_EQ(rotlab::at(r, 1, 2), 0.0);
    EXPECT_EQ(rotlab::at(r, 2, 0), 0.0);
    EXPECT_EQ(rotlab::at(r, 2, 1), 0.0);
    EXPECT_EQ(rotlab::at(r, 2, 2), 1.0);
  }
}

// Right-hand rule of eq. (3)-(5): +90 deg about z takes x to y, about x takes y to z, about
// y takes z to x (tolerance 1e-15: cos(pi/2) is 6e-17 in double, not 0).
TEST(BasicRotations, Eq3to5_RightHandRuleQuarterTurns) {
  const double q = kPi / 2;
  EXPECT_LT(maxAbsDiff(rotlab::rotationZ(q) * Vec3(1, 0, 0), Vec3(0, 1, 0)), 1e-15);
  EXPECT_LT(maxAbsDiff(rotlab::rotationX(q) * Vec3(0, 1, 0), Vec3(0, 0, 1)), 1e-15);
  EXPECT_LT(maxAbsDiff(rotlab::rotationY(q) * Vec3(0, 0, 1), Vec3(1, 0, 0)), 1e-15);
  EXPECT_LT(maxAbsDiff(rotlab::rotationZ(q) * Vec3(0, 1, 0), Vec3(-1, 0, 0)), 1e-15);
  EXPECT_LT(maxAbsDiff(rotlab::rotationY(q) * Vec3(1, 0, 0), Vec3(0, 0, -1)), 1e-15);
}

TEST(BasicRotations, Eq3to5_MatchEigenAngleAxisAndBasicRotation) {
  TestRng rng(35);
  for (int n = 0; n < 100; ++n) {
    const double phi = rng.uniform(-kPi, kPi);
    for (Axis a : {Axis::X, Axis::Y, Axis::Z}) {
      const Eigen::Matrix3d ref = Eigen::AngleAxisd(phi, unitAxis(a)).toRotationMatrix();
      EXPECT_LT(maxAbsDiff(rotlab::basicRotation(a, phi), ref), 1e-15);
    }
    EXPECT_EQ(maxAbsDiff(rotlab::basicRotation(Axis::X, phi), rotlab::rotationX(phi)), 0.0);
    EXPECT_EQ(maxAbsDiff(rotlab::basicRotation(Axis::Y, phi), rotlab::rotationY(phi)), 0.0);
    EXPECT_EQ(maxAbsDiff(rotlab::basicRotation(Axis::Z, phi), rotlab::rotationZ(phi)), 0.0);
  }
}

// Eq. (1): ||R^T R - I||_F, against Eigen on rotations (about 1e-16) and on matrices whose
// error we know in closed form.
TEST(Orthogonality, Eq1_OrthogonalityErrorAndDeterminant) {
  TestRng rng(1);
  for (int n = 0; n < 100; ++n) {
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m(i, j) = rng.uniform(-1, 1) + (i == j ? 1.0 : 0.0);
    const double ref_err = (m.transpose() * m - Eigen::Matrix3d::Identity()).norm();
    EXPECT_NEAR(rotlab::orthogonalityError(fromEigen(m)), ref_err, 1e-14 * (1 + ref_err));
    EXPECT_NEAR(rotlab::determinant(fromEigen(m)), m.determinant(), 1e-14);
  }
  // diag(1,1,2): R^T R - I = diag(0,0,3), Frobenius 3; det 2.
  const Mat3 d = rotlab::matrixFromRows({1, 0, 0, 0, 1, 0, 0, 0, 2});
  EXPECT_DOUBLE_EQ(rotlab::orthogonalityError(d), 3.0);
  EXPECT_DOUBLE_EQ(rotlab::determinant(d), 2.0);
  // A rotation: error at rounding level.
  const Mat3 r = rotlab::rotationX(0.3) * rotlab::rotationY(-1.1) * rotlab::rotationZ(2.0);
  EXPECT_LT(rotlab::orthogonalityError(r), 1e-15);
  EXPECT_NEAR(rotlab::determinant(r), 1.0, 1e-15);
}

// Eq. (1) vs (2): a reflection is in O(3) but not SO(3).
TEST(Orthogonality, Eq1_Eq2_ReflectionIsOrthogonalButNotRotation) {
  const Mat3 reflection = rotlab::matrixFromRows({1, 0, 0, 0, 1, 0, 0, 0, -1});
  EXPECT_TRUE(rotlab::isOrthogonal(reflection));
  EXPECT_FALSE(rotlab::isRotation(reflection));
  EXPECT_DOUBLE_EQ(rotlab::determinant(reflection), -1.0);
  const Mat3 r = rotlab::rotationZ(0.7) * rotlab::rotationX(1.3);
  EXPECT_TRUE(rotlab::isOrthogonal(r));
  EXPECT_TRUE(rotlab::isRotation(r));
  // -R: orthogonal, det -1 (a rotoreflection).
  const Mat3 minus_r = -1.0 * r;
  EXPECT_TRUE(rotlab::isOrthogonal(minus_r));
  EXPECT_FALSE(rotlab::isRotation(minus_r));
  // A scaled rotation is neither.
  const Mat3 scaled = 1.01 * r;
  EXPECT_FALSE(rotlab::isOrthogonal(scaled));
  EXPECT_FALSE(rotlab::isRotation(scaled));
}

TEST(Orthogonality, Eq2_ToleranceIsHonoured) {
  // Rotation with one entry disturbed by 1e-7: orthogonality error about 1.4e-7.
  Mat3 m = rotlab::rotationZ(0.4);
  rotlab::set(m, 0, 1, rotlab::at(m, 0, 1) + 1e-7);
  const double err = rotlab::orthogonalityError(m);
  EXPECT_GT(err, 1e-8);
  EXPECT_LT(err, 1e-6);
  EXPECT_TRUE(rotlab::isRotation(m));          // default tolerance 1e-6
  EXPECT_FALSE(rotlab::isRotation(m, 1e-8));
  EXPECT_TRUE(rotlab::isOrthogonal(m, 1e-6));
  EXPECT_FALSE(rotlab::isOrthogonal(m, 1e-8));
}

TEST(Orthogonality, MaxAbsDifference) {
  const Mat3 a = rotlab::matrixFromRows({1, 2, 3, 4, 5, 6, 7, 8, 9});
  const Mat3 b = rotlab::matrixFromRows({1, 2, 3, 4, 5.5, 6, 7, 8, 8.75});
  EXPECT_DOUBLE_EQ(rotlab::maxAbsDifference(a, b), 0.5);
  EXPECT_EQ(rotlab::maxAbsDifference(a, a), 0.0);
  // at() and matrixFromRows speak rows: R_{1,2} (1-based) is the second number.
  EXPECT_EQ(rotlab::at(a, 0, 1), 2.0);
  EXPECT_EQ(rotlab::at(a, 2, 0), 7.0);
}

/// Polar factor by SVD with the det fix: U diag(1, 1, det(U V^T)) V^T.
Eigen::Matrix3d polarRotation(const Eigen::Matrix3d& m) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

// Noise 1e-4 per entry: the nearest rotation moves at most ||noise||_F <= 3e-4 from the
// original, is in SO(3) to 1e-14, and equals the SVD polar factor to 1e-12 (both methods
// are well conditioned for a nearly orthogonal input).
TEST(NearestRotation, NoisyRotationComesBackAndMatchesSvdPolarFactor) {
  TestRng rng(11);
  for (int n = 0; n < 300; ++n) {
    const Eigen::Matrix3d r = toEigen(rng.unitQuaternion()).toRotationMatrix();
    Eigen::Matrix3d noise;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) noise(i, j) = rng.uniform(-1e-4, 1e-4);
    const Eigen::Matrix3d m = r + noise;
    const rotlab::NearestRotation nr = rotlab::nearestRotation(fromEigen(m));
    const Eigen::Matrix3d got = toEigen(nr.rotation);
    EXPECT_LE(maxAbsDiff(got, r), noise.norm());
    EXPECT_LT((got.transpose() * got - Eigen::Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_NEAR(got.determinant(), 1.0, 1e-14);
    EXPECT_LT(maxAbsDiff(got, polarRotation(m)), 1e-12);
    EXPECT_NEAR(nr.distance_frobenius, (m - got).norm(), 1e-14);
    EXPECT_NEAR(nr.input_determinant, m.determinant(), 1e-14);
    EXPECT_NEAR(nr.input_orthogonality_error, (m.transpose() * m - Eigen::Matrix3d::Identity()).norm(), 1e-14);
    // Its quaternion is the same rotation, canonical (w >= 0).
    EXPECT_LT(maxAbsDiff(toEigen(nr.quaternion).toRotationMatrix(), got), 1e-14);
    EXPECT_GE(nr.quaternion.w, 0.0);
  }
}

// Arbitrary matrices (including det < 0): still the best rotation, as the SVD says. For a
// random matrix the singular values can be close, where U and V are ill defined; the
// product stays defined unless the two smallest are nearly equal, so 1e-9 here.
TEST(NearestRotation, ArbitraryMatricesMatchSvdWithDetFix) {
  TestRng rng(12);
  int negative_det = 0;
  for (int n = 0; n < 300; ++n) {
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m(i, j) = rng.uniform(-1, 1);
    if (m.determinant() < 0) ++negative_det;
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(m);
    const auto sv = svd.singularValues();
    const double gap = std::min(sv(0) - sv(1), sv(1) - sv(2));
    if (gap < 1e-2) continue;  // the polar factor is ill conditioned there
    const rotlab::NearestRotation nr = rotlab::nearestRotation(fromEigen(m));
    const Eigen::Matrix3d got = toEigen(nr.rotation);
    EXPECT_LT(maxAbsDiff(got, polarRotation(m)), 1e-9) << "det " << m.determinant();
    EXPECT_NEAR(got.determinant(), 1.0, 1e-14);
  }
  EXPECT_GT(negative_det, 50);  // the loop did exercise the det fix
}

// Unique or not, by an independent computation: Eigen's SVD, singular values s1 >= s2 >= s3 and
// d = det(U V^T); the nearest rotation U diag(1, 1, d) V^T is unique unless s2 + d s3 = 0
// (every reflection, rank 1 or 0, and U diag(a, b, -b) V^T), random matrices always are.
TEST(NearestRotation, UniqueUnlessTheTwoSmallestSignedSingularValuesCancel) {
  const auto svdUnique = [](const Eigen::Matrix3d& m) {
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const auto s = svd.singularValues();
    const double d = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
    return s(1) + d * s(2) > 1e-9 * std::max(s(0), 1e-300);
  };
  TestRng rng(13);
  int degenerate = 0;
  for (int n = 0; n < 200; ++n) {
    const Eigen::Matrix3d u = toEigen(rng.unitQuaternion()).toRotationMatrix();
    const Eigen::Matrix3d v = toEigen(rng.unitQuaternion()).toRotationMatrix();
    const double a = rng.uniform(1, 3), b = rng.uniform(0.1, 1);
    std::vector<Eigen::Vector3d> diagonals = {{1, 1, -1}, {a, b, -b}, {a, 0, 0}, {0, 0, 0}, {a, b, b}, {a, b, 0}, {a, b, -0.5 * b}};
    Eigen::Matrix3d random;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) random(i, j) = rng.uniform(-1, 1);
    std::vector<Eigen::Matrix3d> matrices = {random};
    for (const auto& diagonal : diagonals) matrices.push_back(u * diagonal.asDiagonal() * v.transpose());
    for (const Eigen::Matrix3d& m : matrices) {
      const bool expected = svdUnique(m);
      degenerate += expected ? 0 : 1;
      EXPECT_EQ(rotlab::nearestRotation(fromEigen(m)).unique, expected) << m;
    }
  }
  EXPECT_EQ(degenerate, 4 * 200);  // diag(1,1,-1), (a,b,-b), (a,0,0) and 0 in every round
  EXPECT_FALSE(rotlab::nearestRotation(rotlab::matrixFromRows({1, 0, 0, 0, 1, 0, 0, 0, -1})).unique);
  EXPECT_FALSE(rotlab::nearestRotation(rotlab::matrixFromRows({0, 0, 0, 0, 0, 0, 0, 0, 0})).unique);
  EXPECT_TRUE(rotlab::nearestRotation(rotlab::rotationZ(0.3)).unique);
}

// "Works for any finite matrix": a rotation scaled by 1e300 (or 1e-300) has the rotation as
// its orthogonal polar factor; the result must be that rotation, finite, not an overflowed
// 4x4 eigenproblem.
TEST(NearestRotation, HugeAndTinyFiniteMatrices) {
  const Mat3 r = rotlab::rotationZ(0.3) * rotlab::rotationX(-1.2);
  for (double scale : {1e300, 1e-300}) {
    const rotlab::NearestRotation nr = rotlab::nearestRotation(scale * r);
    EXPECT_TRUE(nr.quaternion.isFinite()) << scale;
    EXPECT_LT(maxAbsDiff(nr.rotation, r), 1e-14) << scale;
  }
}

TEST(NearestRotation, ExactRotationIsAFixedPoint) {
  const Mat3 r = rotlab::rotationZ(1.0) * rotlab::rotationY(-0.5);
  const rotlab::NearestRotation nr = rotlab::nearestRotation(r);
  EXPECT_LT(maxAbsDiff(nr.rotation, r), 1e-15);
  EXPECT_LT(nr.distance_frobenius, 1e-15);
}

// Rotation::fromMatrix refuses a non-rotation (beyond 1e-6) and accepts a near one.
TEST(NearestRotation, RotationFromMatrixValidates) {
  const Mat3 reflection = rotlab::matrixFromRows({1, 0, 0, 0, 1, 0, 0, 0, -1});
  EXPECT_THROW(rotlab::Rotation::fromMatrix(reflection), rotlab::InputError);
  EXPECT_THROW(rotlab::Rotation::fromMatrix(rotlab::matrixFromRows({1, 0, 0, 0, 1, 0, 0, 0, 2})),
               rotlab::InputError);
  Mat3 near = rotlab::rotationX(0.2);
  rotlab::set(near, 1, 1, rotlab::at(near, 1, 1) + 1e-8);
  const rotlab::Rotation r = rotlab::Rotation::fromMatrix(near);
  EXPECT_LT(maxAbsDiff(r.matrix(), rotlab::rotationX(0.2)), 1e-7);
  EXPECT_LT(rotlab::orthogonalityError(r.matrix()), 1e-15);
  // fromMatrixOrthonormalized accepts anything finite.
  const rotlab::Rotation far = rotlab::Rotation::fromMatrixOrthonormalized(rotlab::matrixFromRows({2, 0, 0, 0, 1, 0, 0, 0, 1}));
  EXPECT_LT(maxAbsDiff(far.matrix(), Mat3(1.0)), 1e-15);
}

}  // namespace
