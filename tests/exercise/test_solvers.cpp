// Every kind's solver against the tests' own computation (own_math.hpp), over many generated
// exercises and the lecture's own case.
#include "own_math.hpp"

#include <rotlab/exercise/exercise.hpp>
#include <rotlab/exercise/solution.hpp>
#include <rotlab/matrix.hpp>
#include <rotlab/text_form.hpp>

#include <gtest/gtest.h>

#include <cstdio>
#include <set>

namespace {

using namespace rotlab;
using namespace rotlab::exercise;

own::V3 v3(const Vec3& v) { return {v.x, v.y, v.z}; }
own::Q4 q4(const Quaternion& q) { return {q.w, q.x, q.y, q.z}; }
own::M3 m3(const Mat3& m) {
  own::M3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = at(m, i, j);
  return r;
}
own::M3 rowsToM3(const std::vector<double>& v) { return own::fromRows(v.data()); }

constexpr int kSeeds = 150;

/// Parses "axis-angle X,Y,Z ANGLE" (degrees) the test's own way.
own::Q4 axisAngleText(const std::string& text) {
  double x, y, z, a;
  EXPECT_EQ(std::sscanf(text.c_str(), "axis-angle %lf,%lf,%lf %lf", &x, &y, &z, &a), 4) << text;
  return own::fromAxisAngle({x, y, z}, own::rad(a));
}

TEST(ExerciseSolvers, KindNamesRoundTrip) {
  std::set<std::string> names;
  for (Kind k : allKinds()) {
    EXPECT_EQ(parseKind(kindName(k)), k);
    EXPECT_EQ(parseKind(std::to_string(static_cast<int>(k))), k);
    names.insert(kindName(k));
  }
  EXPECT_EQ(names.size(), 13u);
  EXPECT_THROW(parseKind("euler"), InputError);
  EXPECT_THROW(parseKind("14"), InputError);
}

TEST(ExerciseSolvers, GeneratorsAreReproducible) {
  for (Kind k : allKinds()) {
    const Key a = solve(generate(k, 99)), b = solve(generate(k, 99));
    EXPECT_EQ(a.text, b.text) << kindName(k);
    EXPECT_NE(statement(generate(k, 99)).text, "") << kindName(k);
  }
}

TEST(ExerciseSolvers, AxisAngleToEulerMatchesRodriguesForAll24Sequences) {
  int checked = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    Exercise e = generate(Kind::AxisAngleToEuler, static_cast<std::uint64_t>(seed));
    for (const char* seq : {"ZXZ", "xyz", "YXZ", "zyx"}) {  // the generated one plus fixed ones
      for (int pass = 0; pass < 2; ++pass) {
        if (pass == 1) e.as<AxisAngleToEuler>().sequence = EulerSequence::parse(seq);
        const Key key = solve(e);
        const own::M3 expected = own::rodrigues(v3(e.as<AxisAngleToEuler>().axis), e.as<AxisAngleToEuler>().angle_rad);
        const std::string name = e.as<AxisAngleToEuler>().sequence.name();
        const own::M3 got = own::euler(name, own::rad(key.values[0]), own::rad(key.values[1]), own::rad(key.values[2]));
        ASSERT_LT(own::maxDiff(got, expected), 1e-9) << name << " seed " << seed;
        if (key.alternative) {
          const auto& a = *key.alternative;
          EXPECT_LT(own::maxDiff(own::euler(name, own::rad(a[0]), own::rad(a[1]), own::rad(a[2])), expected), 1e-9);
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(ExerciseSolvers, LectureExerciseInEverySequence) {
  // "Find the Euler angles for a rotation of 80 deg about (1,1,1)/sqrt(3)".
  for (const EulerSequence& seq : EulerSequence::all()) {
    const Key key = solve(lectureEulerExercise(seq));
    const own::M3 R = own::rodrigues({1, 1, 1}, own::rad(80));
    EXPECT_LT(own::maxDiff(own::euler(seq.name(), own::rad(key.values[0]), own::rad(key.values[1]), own::rad(key.values[2])), R), 1e-9)
        << seq.name();
    ASSERT_TRUE(key.alternative.has_value()) << "80 deg about (1,1,1) is nowhere near gimbal lock";
  }
}

TEST(ExerciseSolvers, EulerToMatrixIsTheProductOfBasicRotations) {
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Exercise e = generate(Kind::EulerToMatrix, static_cast<std::uint64_t>(seed));
    const Key key = solve(e);
    const own::M3 expected = own::euler(e.as<EulerToMatrix>().sequence.name(), e.as<EulerToMatrix>().angles_rad[0], e.as<EulerToMatrix>().angles_rad[1], e.as<EulerToMatrix>().angles_rad[2]);
    ASSERT_LT(own::maxDiff(rowsToM3(key.values), expected), 1e-12) << e.as<EulerToMatrix>().sequence.name();
  }
}

TEST(ExerciseSolvers, HeadPitchRollRebuildTheMatrixByEq7IncludingGimbalLock) {
  int locked = 0, near = 0, regular = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Exercise e = generate(Kind::MatrixToHeadPitchRoll, static_cast<std::uint64_t>(seed));
    const Key key = solve(e);
    const double h = own::rad(key.values[0]), p = own::rad(key.values[1]), r = own::rad(key.values[2]);
    // E(h, p, r) = R_z(r) R_x(p) R_y(h), eq. (7).
    const own::M3 E = own::mul(own::mul(own::rz(r), own::rx(p)), own::ry(h));
    ASSERT_LT(own::maxDiff(E, m3(e.as<MatrixToHeadPitchRoll>().matrix)), 1e-8) << "seed " << seed;
    const double r32 = at(e.as<MatrixToHeadPitchRoll>().matrix, 2, 1);
    if (std::abs(std::abs(r32) - 1.0) < 1e-12) {
      ++locked;
      EXPECT_TRUE(key.gimbal_lock);
      EXPECT_FALSE(key.alternative.has_value());
    } else if (std::abs(r32) > 0.999) {
      ++near;
      EXPECT_FALSE(key.gimbal_lock);
      ASSERT_TRUE(key.alternative.has_value());
    } else {
      ++regular;
    }
    if (key.alternative) {
      const auto& a = *key.alternative;
      const own::M3 E2 = own::mul(own::mul(own::rz(own::rad(a[2])), own::rx(own::rad(a[1]))), own::ry(own::rad(a[0])));
      EXPECT_LT(own::maxDiff(E2, m3(e.as<MatrixToHeadPitchRoll>().matrix)), 1e-8);
    }
  }
  EXPECT_GT(locked, 10);
  EXPECT_GT(near, 10);
  EXPECT_GT(regular, 10);
}

TEST(ExerciseSolvers, BasicRotationsAreEq3To5) {
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Exercise e = generate(Kind::BasicRotation, static_cast<std::uint64_t>(seed));
    const Key key = solve(e);
    ASSERT_LT(own::maxDiff(rowsToM3(key.values), own::basic(axisLetter(e.as<BasicRotation>().axis), e.as<BasicRotation>().angle_rad)), 1e-15);
  }
}

TEST(ExerciseSolvers, AxisAngleToQuaternionIsEq34) {
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Exercise e = generate(Kind::AxisAngleToQuaternion, static_cast<std::uint64_t>(seed));
    const Key key = solve(e);
    const own::Q4 q = own::fromAxisAngle(v3(e.as<AxisAngleToQuaternion>().axis), e.as<AxisAngleToQuaternion>().angle_rad);
    ASSERT_LT(own::qMaxDiffUpToSign({key.values[0], key.values[1], key.values[2], key.values[3]}, q), 1e-12);
  }
}

TEST(ExerciseSolvers, QuaternionAlgebraIsEq23To31) {
  std::set<QuaternionOperation> seen;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Exercise e = generate(Kind::QuaternionAlgebra, static_cast<std::uint64_t>(seed));
    const Key key = solve(e);
    seen.insert(e.as<QuaternionAlgebra>().operation);
    const own::Q4 q = q4(e.as<QuaternionAlgebra>().q), p = q4(e.as<QuaternionAlgebra>().p);
    switch (e.as<QuaternionAlgebra>().operation) {
      case QuaternionOperation::Product: {
        const own::Q4 r = own::hamilton(q, p);
        for (int i = 0; i < 4; ++i) EXPECT_NEAR(key.values[static_cast<std::size_t>(i)], r[static_cast<std::size_t>(i)], 1e-12);
        break;
      }
      case QuaternionOperation::Conjugate:
        for (int i = 0; i < 4; ++i) EXPECT_EQ(key.values[static_cast<std::size_t>(i)], own::conj(q)[static_cast<std::size_t>(i)]);
        break;
      case QuaternionOperation::Norm: EXPECT_NEAR(key.values[0], own::qnorm(q), 1e-12); break;
      case QuaternionOperation::Inverse: {
        const own::Q4 one = own::hamilton(q, {key.values[0], key.values[1], key.values[2], key.values[3]});
        EXPECT_NEAR(one[0], 1.0, 1e-12);
        for (int i = 1; i < 4; ++i) EXPECT_NEAR(one[static_cast<std::size_t>(i)], 0.0, 1e-12);
        break;
      }
    }
  }
  EXPECT_EQ(seen.size(), 4u);
}

TEST(ExerciseSolvers, RotateVectorIsTheSandwichOfEq37) {
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Exercise e = generate(Kind::RotateVector, static_cast<std::uint64_t>(seed));
    const Key key = solve(e);
    const own::V3 r = own::rotate(q4(e.as<RotateVector>().q), v3(e.as<RotateVector>().vector));
    for (int i = 0; i < 3; ++i) ASSERT_NEAR(key.values[static_cast<std::size_t>(i)], r[static_cast<std::size_t>(i)], 1e-12);
  }
}

TEST(ExerciseSolvers, ComposeIsSecondTimesFirst) {
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Exercise e = generate(Kind::Compose, static_cast<std::uint64_t>(seed));
    const Key key = solve(e);
    const own::Q4 qa = axisAngleText(e.as<Compose>().first.text), qb = axisAngleText(e.as<Compose>().then.text);
    const own::Q4 got{key.values[0], key.values[1], key.values[2], key.values[3]};
    ASSERT_LT(own::qMaxDiffUpToSign(got, own::hamilton(qb, qa)), 1e-12);
    // And with matrices: first A, then B is B A.
    ASSERT_LT(own::maxDiff(own::matrixOf(got), own::mul(own::matrixOf(qb), own::matrixOf(qa))), 1e-12);
    // The generator only poses compositions whose order matters.
    EXPECT_GT(own::qMaxDiffUpToSign(own::hamilton(qb, qa), own::hamilton(qa, qb)), 1e-6);
  }
}

TEST(ExerciseSolvers, VectorOntoVectorTakesAOntoBMinimally) {
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Exercise e = generate(Kind::VectorOntoVector, static_cast<std::uint64_t>(seed));
    const Key key = solve(e);
    const own::Q4 q{key.values[0], key.values[1], key.values[2], key.values[3]};
    const own::V3 a = own::unit(v3(e.as<VectorOntoVector>().from)), b = own::unit(v3(e.as<VectorOntoVector>().to));
    const own::V3 ra = own::rotate(q, a);
    for (int i = 0; i < 3; ++i) ASSERT_NEAR(ra[static_cast<std::size_t>(i)], b[static_cast<std::size_t>(i)], 1e-12);
    // Minimal: the rotation angle is the angle between a and b.
    EXPECT_NEAR(2 * std::acos(std::min(1.0, std::abs(q[0]))), std::acos(own::dot(a, b)), 1e-9);
  }
}

TEST(ExerciseSolvers, SlerpIsTheConstantSpeedFormula) {
  int long_way = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    Exercise e = generate(Kind::Slerp, static_cast<std::uint64_t>(seed));
    for (bool shortest : {true, false}) {
      e.as<Slerp>().shortest = shortest;
      const Key key = solve(e);
      const own::Q4 expected = own::slerp(q4(e.as<Slerp>().from.normalized()), q4(e.as<Slerp>().to.normalized()), e.as<Slerp>().t, shortest);
      ASSERT_LT(own::qMaxDiffUpToSign({key.values[0], key.values[1], key.values[2], key.values[3]}, expected), 1e-12);
    }
    if (own::qdot(q4(e.as<Slerp>().from), q4(e.as<Slerp>().to)) < 0) ++long_way;
  }
  EXPECT_GT(long_way, 10);  // the shorter-arc choice is exercised
}

TEST(ExerciseSolvers, IsRotationClassifiesByEq1And2) {
  std::set<MatrixClass> seen;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Exercise e = generate(Kind::IsRotation, static_cast<std::uint64_t>(seed));
    const Key key = solve(e);
    const own::M3 m = m3(e.as<IsRotation>().matrix);
    const own::M3 mtm = own::mul(own::transpose(m), m);
    double err = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) err = std::max(err, std::abs(mtm[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] - (i == j ? 1.0 : 0.0)));
    const MatrixClass expected = err > 0.01 ? MatrixClass::NotOrthogonal : own::det(m) > 0 ? MatrixClass::Rotation : MatrixClass::Reflection;
    EXPECT_EQ(key.matrix_class, expected) << "seed " << seed;
    seen.insert(key.matrix_class);
  }
  EXPECT_EQ(seen.size(), 3u);
}

TEST(ExerciseSolvers, CompleteBasisIsEq13To15) {
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Exercise e = generate(Kind::CompleteBasis, static_cast<std::uint64_t>(seed));
    const Key key = solve(e);
    const own::V3 r = own::unit(v3(e.as<CompleteBasis>().axis));
    const own::V3 s{key.values[0], key.values[1], key.values[2]}, t{key.values[3], key.values[4], key.values[5]};
    EXPECT_NEAR(own::norm(s), 1.0, 1e-12);
    EXPECT_NEAR(own::dot(s, r), 0.0, 1e-12);
    const own::V3 rs = own::cross(r, s);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(t[static_cast<std::size_t>(i)], rs[static_cast<std::size_t>(i)], 1e-12);
    // Eq. (13) when the smallest |component| is unique.
    const double ax = std::abs(r[0]), ay = std::abs(r[1]), az = std::abs(r[2]);
    own::V3 st{};
    bool unique = true;
    if (ax < ay && ax < az) st = {0, -r[2], r[1]};
    else if (ay < ax && ay < az) st = {-r[2], 0, r[0]};
    else if (az < ax && az < ay) st = {-r[1], r[0], 0};
    else unique = false;
    if (unique) {
      const own::V3 su = own::unit(st);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(s[static_cast<std::size_t>(i)], su[static_cast<std::size_t>(i)], 1e-12);
    }
  }
}

TEST(ExerciseSolvers, ValidationNamesTheProblem) {
  Exercise e = lectureEulerExercise();
  e.as<AxisAngleToEuler>().axis = Vec3(0.0);
  try {
    solve(e);
    FAIL() << "a zero axis was accepted";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("axis"), std::string::npos) << err.what();
  }
  Exercise m = generate(Kind::MatrixToHeadPitchRoll, 1);
  m.as<MatrixToHeadPitchRoll>().matrix = Mat3(2.0);
  EXPECT_THROW(solve(m), InputError);
  Exercise q = generate(Kind::QuaternionAlgebra, 1);
  q.as<QuaternionAlgebra>().operation = QuaternionOperation::Inverse;
  q.as<QuaternionAlgebra>().q = Quaternion::fromWxyz(0, 0, 0, 0);
  EXPECT_THROW(solve(q), InputError);
}

// ---------------------------------------------------------------------------------------------
// Worked solutions

TEST(ExerciseSolutions, LectureExerciseShowsRodriguesExtractionRotationsQuaternionAndBothBranches) {
  const Solution s = solveStepByStep(lectureEulerExercise());
  const std::string text = formatSolution(s);
  for (const char* part : {"Rodrigues", "atan2", "other branch", "The three rotations", "quaternion", "0.766"})
    EXPECT_NE(text.find(part), std::string::npos) << part << "\n" << text;
  EXPECT_EQ(text.find("nan"), std::string::npos);
  // The stages end at the rotation itself (for the GUI's animation), one per Euler rotation.
  ASSERT_EQ(s.stages.size(), 3u);
  const own::M3 R = own::rodrigues({1, 1, 1}, own::rad(80));
  EXPECT_LT(own::maxDiff(m3(s.stages.back().matrix()), R), 1e-9);
}

TEST(ExerciseSolutions, ExtractionFormulasAgreeWithTheKeyInEverySequence) {
  // The solution prints its own generic extraction formulas; the numbers it derives must be the
  // key's (outside gimbal lock), for all 24 sequences.
  for (const EulerSequence& seq : EulerSequence::all()) {
    Exercise e = generate(Kind::AxisAngleToEuler, 5);
    e.as<AxisAngleToEuler>().sequence = seq;
    const Key key = solve(e);
    const std::string text = formatSolution(solveStepByStep(e));
    for (double v : key.values) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.4f", v);
      std::string s = buf;
      while (s.back() == '0') s.pop_back();
      if (s.back() == '.') s.pop_back();
      if (s == "-0") s = "0";
      EXPECT_NE(text.find("= " + s + "°"), std::string::npos) << seq.name() << " " << s << "\n" << text;
    }
  }
}

TEST(ExerciseSolutions, EveryKindHasAWorkedSolutionWithoutNaN) {
  for (Kind k : allKinds())
    for (int seed = 1; seed <= 20; ++seed) {
      const Solution s = solveStepByStep(generate(k, static_cast<std::uint64_t>(seed)));
      const std::string text = formatSolution(s);
      EXPECT_FALSE(s.steps.empty());
      EXPECT_FALSE(s.answer.empty());
      EXPECT_EQ(text.find("nan"), std::string::npos) << text;
      EXPECT_EQ(text.find("inf"), std::string::npos) << text;
      EXPECT_EQ(s.stages.size(), s.stage_labels.size());
    }
}

}  // namespace
