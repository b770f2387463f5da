// The one matrix classifier (eq. (1)-(2)): classifyMatrix() against an independent computation
// with Eigen (||M^T M - I||_F by Eigen's norm(), det by Eigen's LU), and isRotation() /
// isOrthogonal() / Rotation::fromMatrix() agreeing with it.
#include "test_support.hpp"

using namespace rotlab_test;
using rotlab::MatrixClass;

namespace {

// The class by the definition: orthogonal within tol by Eigen's Frobenius norm, then det's sign.
MatrixClass expectedClass(const Eigen::Matrix3d& m, double tol) {
  const double err = (m.transpose() * m - Eigen::Matrix3d::Identity()).norm();
  if (!(err <= tol)) return MatrixClass::NotOrthogonal;
  return m.determinant() > 0 ? MatrixClass::Rotation : MatrixClass::Reflection;
}

Eigen::Matrix3d randomRotation(TestRng& rng) {
  const Eigen::Vector3d axis(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  return Eigen::AngleAxisd(rng.uniform(-kPi, kPi), axis.normalized()).toRotationMatrix();
}

}  // namespace

TEST(MatrixClass, Names) {
  EXPECT_EQ(rotlab::matrixClassName(MatrixClass::Rotation), "rotation");
  EXPECT_EQ(rotlab::matrixClassName(MatrixClass::Reflection), "reflection");
  EXPECT_EQ(rotlab::matrixClassName(MatrixClass::NotOrthogonal), "not-orthogonal");
}

// Rotations, reflections (a rotation times diag(1,1,-1)) and perturbed ones at errors around
// the tolerance: the class and both figures agree with Eigen.
TEST(MatrixClass, Eq1_Eq2_AgainstEigen) {
  TestRng rng(11);
  const Eigen::Matrix3d flip = Eigen::Vector3d(1, 1, -1).asDiagonal();
  int seen[3] = {0, 0, 0};
  for (int n = 0; n < 600; ++n) {
    Eigen::Matrix3d m = randomRotation(rng);
    if (n % 2 == 1) m = m * flip;
    // Perturbations from none to 1e-4 entry-wise, so both sides of 1e-6 and 1e-3 occur.
    const double size = n % 3 == 0 ? 0.0 : std::pow(10.0, rng.uniform(-9, -4));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m(i, j) += size * rng.uniform(-1, 1);
    for (const double tol : {1e-6, 1e-3}) {
      const auto c = rotlab::classifyMatrix(fromEigen(m), tol);
      const double ref_err = (m.transpose() * m - Eigen::Matrix3d::Identity()).norm();
      // Away from the boundary (rounding could move an error of exactly tol either way).
      if (std::abs(ref_err - tol) > 1e-12) {
        EXPECT_EQ(c.matrix_class, expectedClass(m, tol)) << "n " << n << " err " << ref_err;
        EXPECT_EQ(rotlab::isRotation(fromEigen(m), tol), c.matrix_class == MatrixClass::Rotation);
        EXPECT_EQ(rotlab::isOrthogonal(fromEigen(m), tol), c.matrix_class != MatrixClass::NotOrthogonal);
      }
      EXPECT_NEAR(c.orthogonality_error, ref_err, 1e-14);
      EXPECT_NEAR(c.determinant, m.determinant(), 1e-14);
      ++seen[static_cast<int>(c.matrix_class)];
    }
  }
  for (int k = 0; k < 3; ++k) EXPECT_GT(seen[k], 50) << "class " << k << " is tested";
}

// The documented bound: within the tolerance, det is +-1 to about 1.5 times the error, so
// the sign of det is all that is left to decide.
TEST(MatrixClass, DeterminantNearPlusMinusOneWhenOrthogonal) {
  TestRng rng(12);
  for (int n = 0; n < 300; ++n) {
    Eigen::Matrix3d m = randomRotation(rng);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m(i, j) += 3e-4 * rng.uniform(-1, 1);
    const auto c = rotlab::classifyMatrix(fromEigen(m), 1e-2);
    ASSERT_EQ(c.matrix_class, MatrixClass::Rotation);
    const double e = c.orthogonality_error;
    EXPECT_LE(std::abs(c.determinant), std::pow(1 + e, 1.5) + 1e-15);
    EXPECT_GE(std::abs(c.determinant), std::pow(1 - e, 1.5) - 1e-15);
  }
}

TEST(MatrixClass, ClosedFormCases) {
  // diag(1,1,1+d): error |(1+d)^2 - 1|, det 1+d.
  const double d = 1e-7;
  const auto near = rotlab::classifyMatrix(rotlab::matrixFromRows({1, 0, 0, 0, 1, 0, 0, 0, 1 + d}));
  EXPECT_EQ(near.matrix_class, MatrixClass::Rotation);
  EXPECT_NEAR(near.orthogonality_error, 2 * d + d * d, 1e-15);
  const auto far = rotlab::classifyMatrix(rotlab::matrixFromRows({1, 0, 0, 0, 1, 0, 0, 0, 1 + 1e-5}));
  EXPECT_EQ(far.matrix_class, MatrixClass::NotOrthogonal);
  const auto minus_identity = rotlab::classifyMatrix(rotlab::matrixFromRows({-1, 0, 0, 0, -1, 0, 0, 0, -1}));
  EXPECT_EQ(minus_identity.matrix_class, MatrixClass::Reflection);
  EXPECT_EQ(minus_identity.determinant, -1.0);
  // The zero matrix: error sqrt(3), det 0.
  const auto zero = rotlab::classifyMatrix(Mat3(0.0));
  EXPECT_EQ(zero.matrix_class, MatrixClass::NotOrthogonal);
  EXPECT_DOUBLE_EQ(zero.orthogonality_error, std::sqrt(3.0));
  // A NaN entry is never orthogonal.
  Mat3 nan_entry(1.0);
  rotlab::set(nan_entry, 1, 2, std::nan(""));
  EXPECT_EQ(rotlab::classifyMatrix(nan_entry, 1e9).matrix_class, MatrixClass::NotOrthogonal);
}

// Rotation::fromMatrix accepts exactly what the classifier calls a rotation.
TEST(MatrixClass, FromMatrixAgrees) {
  TestRng rng(13);
  for (int n = 0; n < 200; ++n) {
    Eigen::Matrix3d m = randomRotation(rng);
    if (n % 4 == 1) m = -m;
    const double size = std::pow(10.0, rng.uniform(-9, -5));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m(i, j) += size * rng.uniform(-1, 1);
    const Mat3 r = fromEigen(m);
    bool accepted = true;
    try {
      (void)rotlab::Rotation::fromMatrix(r);
    } catch (const rotlab::InputError&) {
      accepted = false;
    }
    EXPECT_EQ(accepted, rotlab::isRotation(r)) << "n " << n;
  }
}
