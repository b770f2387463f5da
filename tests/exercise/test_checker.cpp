// The checker: every correct form of an answer is accepted (property tests over random
// exercises), every diagnosis is triggered by a real wrong answer (made by the test's own
// arithmetic, simulating the mistake) and never by a right one, and bad answers are errors.
#include "own_math.hpp"

#include <rotlab/angle.hpp>
#include <rotlab/exercise/check.hpp>
#include <rotlab/exercise/exercise.hpp>
#include <rotlab/text_form.hpp>

#include <gtest/gtest.h>

#include <map>
#include <set>

namespace {

using namespace rotlab;
using namespace rotlab::exercise;

own::V3 v3(const Vec3& v) { return {v.x, v.y, v.z}; }
own::Q4 q4(const Quaternion& q) { return {q.w, q.x, q.y, q.z}; }

std::string text(const std::vector<double>& v, int digits = 8) {
  std::string s;
  char buf[64];
  for (std::size_t i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.*f", digits, v[i]);
    s += (i ? ", " : "") + std::string(buf);
  }
  return s;
}
template <std::size_t N>
std::string text(const std::array<double, N>& v, int digits = 8) {
  return text(std::vector<double>(v.begin(), v.end()), digits);
}

constexpr int kSeeds = 60;

void expectCorrect(const Exercise& e, const std::string& answer) {
  const Verdict v = check(e, answer);
  EXPECT_TRUE(v.correct) << kindName(e.kind()) << " " << e.id << ": '" << answer << "' rejected: " << verdictLine(v) << " / "
                         << v.error_text;
  EXPECT_FALSE(v.diagnosis.has_value()) << "a right answer got a diagnosis";
  EXPECT_EQ(v.points, e.points);
}

/// Asserts the answer is wrong with the given diagnosis; returns whether it was.
bool expectDiagnosis(const Exercise& e, const std::string& answer, Mistake mistake) {
  const Verdict v = check(e, answer);
  EXPECT_FALSE(v.correct) << kindName(e.kind()) << " '" << answer << "'";
  EXPECT_TRUE(v.diagnosis.has_value()) << kindName(e.kind()) << " " << e.id << " '" << answer << "': no diagnosis, expected "
                                       << info(mistake).id << " (" << v.error_text << ")";
  if (!v.diagnosis) return false;
  EXPECT_EQ(info(v.diagnosis->mistake).id, std::string(info(mistake).id)) << kindName(e.kind()) << " " << e.id << " '" << answer
                                                                          << "': " << v.diagnosis->explanation;
  EXPECT_FALSE(v.diagnosis->explanation.empty());
  EXPECT_EQ(v.diagnosis->explanation.find('\n'), std::string::npos) << "one line";
  EXPECT_NE(v.diagnosis->equation.find("eq. ("), std::string::npos) << info(mistake).id << " cites no equation";
  return v.diagnosis->mistake == mistake;
}

double distanceDeg(const own::M3& a, const own::M3& b) {
  const own::M3 d = own::mul(own::transpose(a), b);
  return own::deg(std::acos(std::clamp((d[0][0] + d[1][1] + d[2][2] - 1) / 2, -1.0, 1.0)));
}

own::M3 eulerDeg(const EulerSequence& s, const std::vector<double>& a) {
  return own::euler(s.name(), own::rad(a[0]), own::rad(a[1]), own::rad(a[2]));
}

/// The rotation of an Euler-angle exercise (or the matrix of kind 11), by the test's own arithmetic.
own::M3 target(const Exercise& e) {
  if (e.kind() == Kind::AxisAngleToEuler) return own::rodrigues(v3(e.as<AxisAngleToEuler>().axis), e.as<AxisAngleToEuler>().angle_rad);
  const Mat3& shown = e.kind() == Kind::IsRotation ? e.as<IsRotation>().matrix : e.as<MatrixToHeadPitchRoll>().matrix;
  own::M3 m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = at(shown, i, j);
  return m;
}

// ---------------------------------------------------------------------------------------------
// Every correct form is accepted

TEST(ExerciseChecker, TheSolversOwnKeyIsAcceptedForEveryKind) {
  for (Kind k : allKinds())
    for (int seed = 1; seed <= kSeeds; ++seed) {
      const Exercise e = generate(k, static_cast<std::uint64_t>(seed));
      expectCorrect(e, solve(e).text);
    }
}

TEST(ExerciseChecker, EulerAnswersInEveryCorrectForm) {
  for (Kind k : {Kind::AxisAngleToEuler, Kind::MatrixToHeadPitchRoll})
    for (int seed = 1; seed <= kSeeds; ++seed) {
      const Exercise e = generate(k, static_cast<std::uint64_t>(seed));
      const Key key = solve(e);
      const EulerSequence seq = *key.sequence;
      const own::M3 R = target(e);
      const auto& a = key.values;
      ASSERT_LT(own::maxDiff(eulerDeg(seq, a), R), 1e-9);
      expectCorrect(e, text(a, 2));  // rounded to two decimals
      if (!key.gimbal_lock) expectCorrect(e, text(a, 1));  // one decimal: each angle within 0.05 deg
      expectCorrect(e, "euler " + seq.name() + " " + text(a, 4));
      // Wrapped by 360 degrees.
      expectCorrect(e, text({a[0] + 360, a[1] - 360, a[2] - 720}, 6));
      // Radians, when the answer says so.
      expectCorrect(e, text({own::rad(a[0]), own::rad(a[1]), own::rad(a[2])}, 8) + " rad");
      // Unicode from a word processor: degree signs and minus signs.
      std::string unicode;
      for (std::size_t i = 0; i < 3; ++i) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.4f", std::abs(a[i]));
        unicode += std::string(i ? ", " : "") + (a[i] < 0 ? "\xE2\x88\x92" : "") + buf + "\xC2\xB0";
      }
      expectCorrect(e, unicode);
      // Labelled values.
      expectCorrect(e, "a = " + text({a[0]}, 4) + ", b = " + text({a[1]}, 4) + ", c = " + text({a[2]}, 4));
      if (!key.gimbal_lock) {
        // The other branch, computed here: proper Euler (a+180, -b, c+180), Tait-Bryan (a+180, 180-b, c+180).
        const std::vector<double> other{a[0] + 180, seq.isProperEuler() ? -a[1] : 180 - a[1], a[2] - 180};
        ASSERT_LT(own::maxDiff(eulerDeg(seq, other), R), 1e-9) << "the test's own other branch";
        expectCorrect(e, text(other, 6));
      } else {
        // Every split of the locked pair: shift the first angle by d and the third by -d or +d;
        // the test's own matrices decide which one is the same rotation.
        int accepted = 0;
        for (double d : {17.0, -63.0}) {
          for (double sign : {1.0, -1.0}) {
            const std::vector<double> split{a[0] + d, a[1], a[2] - sign * d};
            if (own::maxDiff(eulerDeg(seq, split), R) < 1e-9) {
              expectCorrect(e, text(split, 6));
              ++accepted;
            }
          }
        }
        EXPECT_EQ(accepted, 2) << "exactly one of the two splits is the same rotation, for each d";
      }
    }
}

TEST(ExerciseChecker, RadiansWhenTheExerciseSaysSo) {
  for (int seed = 1; seed <= 20; ++seed) {
    Exercise e = generate(Kind::AxisAngleToEuler, static_cast<std::uint64_t>(seed));
    const Key deg_key = solve(e);
    e.radians = true;
    const Key key = solve(e);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(key.values[i], own::rad(deg_key.values[i]), 1e-12);
    expectCorrect(e, text(key.values, 6));                          // radians, as asked
    expectCorrect(e, text(deg_key.values, 4) + " deg");             // degrees, said so
    const Verdict wrong = check(e, text(deg_key.values, 4));         // degrees, read as radians
    EXPECT_FALSE(wrong.correct);
  }
}

TEST(ExerciseChecker, QuaternionsAsQOrMinusQAndRoundedToFourDecimals) {
  for (Kind k : {Kind::AxisAngleToQuaternion, Kind::Slerp})
    for (int seed = 1; seed <= kSeeds; ++seed) {
      const Exercise e = generate(k, static_cast<std::uint64_t>(seed));
      own::Q4 q{};
      if (k == Kind::AxisAngleToQuaternion) q = own::fromAxisAngle(v3(e.as<AxisAngleToQuaternion>().axis), e.as<AxisAngleToQuaternion>().angle_rad);
      else {
        const auto& p = e.as<Slerp>();
        q = own::slerp(q4(p.from.normalized()), q4(p.to.normalized()), p.t, p.shortest);
      }
      expectCorrect(e, text(q, 4));
      expectCorrect(e, "quat " + text(own::neg(q), 6));
      expectCorrect(e, "(" + text(own::neg(q), 4) + ")");
    }
}

TEST(ExerciseChecker, RotationsInAnyForm) {
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Exercise e = generate(Kind::Compose, static_cast<std::uint64_t>(seed));
    const Key key = solve(e);
    const own::Q4 q{key.values[0], key.values[1], key.values[2], key.values[3]};
    expectCorrect(e, text(q, 4));
    expectCorrect(e, text(own::neg(q), 4));
    expectCorrect(e, own::listM(own::matrixOf(q), 4));            // nine plain numbers
    expectCorrect(e, "matrix " + own::listM(own::matrixOf(q), 5));
    // Axis-angle computed here from q.
    const double angle_deg = own::deg(2 * std::acos(std::clamp(q[0], -1.0, 1.0)));
    const double s = std::sqrt(std::max(0.0, 1 - q[0] * q[0]));
    if (s > 1e-6) expectCorrect(e, "axis-angle " + text({q[1] / s, q[2] / s, q[3] / s}, 8) + " " + text({angle_deg}, 6));
    expectCorrect(e, "axis-angle " + text({-q[1], -q[2], -q[3]}, 8) + " " + text({-angle_deg}, 6));
  }
}

TEST(ExerciseChecker, AnyRotationTakingAOntoBIsCorrect) {
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Exercise e = generate(Kind::VectorOntoVector, static_cast<std::uint64_t>(seed));
    const Key key = solve(e);
    const own::Q4 minimal{key.values[0], key.values[1], key.values[2], key.values[3]};
    const own::V3 b = own::unit(v3(e.as<VectorOntoVector>().to));
    // First the minimal rotation, then any turn about b: still takes a onto b.
    const own::Q4 twist = own::fromAxisAngle(b, own::rad(40.0 + seed));
    const own::Q4 other = own::hamilton(twist, minimal);
    const Verdict v = check(e, text(other, 6));
    EXPECT_TRUE(v.correct) << v.error_text;
    EXPECT_FALSE(v.notes.empty()) << "says it is not the minimal one";
    expectCorrect(e, "matrix " + own::listM(own::matrixOf(other), 6));
  }
}

// Parallel and antiparallel a, b (the lecture's open question at its ends): a × b = 0. A wrong
// answer is a verdict, not an error (found in review: it threw "rotation axis has a NaN").
TEST(ExerciseChecker, VectorOntoVectorWithParallelAndAntiparallelDirections) {
  for (const own::V3& to : {own::V3{-1, 0, 0}, own::V3{2, 0, 0}}) {
    Exercise e;
    e.parameters = VectorOntoVector{};
    e.id = "ends";
    e.as<VectorOntoVector>().from = Vec3(1, 0, 0);
    e.as<VectorOntoVector>().to = Vec3(to[0], to[1], to[2]);
    const bool antiparallel = to[0] < 0;
    // Every half turn about an axis perpendicular to a takes a onto -a; the identity takes a onto 2a/|2a|.
    const own::Q4 right = antiparallel ? own::fromAxisAngle(own::unit({0, 1, 1}), own::pi) : own::Q4{1, 0, 0, 0};
    const own::V3 image = own::rotate(right, {1, 0, 0});
    ASSERT_LT(std::abs(own::dot(image, own::unit(to)) - 1.0), 1e-12);  // the test's own arithmetic agrees
    expectCorrect(e, "quat " + text(right, 9));
    // A quarter turn about z takes a to (0, 1, 0): 90 degrees from b either way.
    const own::Q4 wrong = own::fromAxisAngle({0, 0, 1}, own::rad(90));
    Verdict v;
    ASSERT_NO_THROW(v = check(e, "quat " + text(wrong, 9))) << (antiparallel ? "antiparallel" : "parallel");
    EXPECT_FALSE(v.correct);
    ASSERT_TRUE(v.error.has_value());
    EXPECT_NEAR(*v.error, 90.0, 1e-6);
  }
}

TEST(ExerciseChecker, AnyRightHandedOrthonormalCompletionIsCorrect) {
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Exercise e = generate(Kind::CompleteBasis, static_cast<std::uint64_t>(seed));
    const Key key = solve(e);
    const own::V3 r = own::unit(v3(e.as<CompleteBasis>().axis));
    const own::V3 s0{key.values[0], key.values[1], key.values[2]};
    const own::V3 s = own::rotate(own::fromAxisAngle(r, own::rad(33.0)), s0);  // another s perpendicular to r
    const own::V3 t = own::cross(r, s);
    expectCorrect(e, text(s, 6) + "; " + text(t, 6));
    expectCorrect(e, "s = (" + text(s, 6) + "), t = (" + text(t, 6) + ")");
  }
}

TEST(ExerciseChecker, ClassificationWords) {
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Exercise e = generate(Kind::IsRotation, static_cast<std::uint64_t>(seed));
    const own::M3 m = target(e);
    const own::M3 mtm = own::mul(own::transpose(m), m);
    const bool orthogonal = std::abs(mtm[0][0] - 1) < 0.01 && std::abs(mtm[1][1] - 1) < 0.01 && std::abs(mtm[2][2] - 1) < 0.01 &&
                            std::abs(mtm[0][1]) < 0.01 && std::abs(mtm[0][2]) < 0.01 && std::abs(mtm[1][2]) < 0.01;
    if (orthogonal && own::det(m) > 0) {
      expectCorrect(e, "yes");
      expectCorrect(e, "Rotation");
      expectCorrect(e, "SO(3)");
      expectDiagnosis(e, "no", Mistake::RotationRejected);
    } else if (orthogonal) {
      expectCorrect(e, "no");
      expectCorrect(e, "reflection");
      expectCorrect(e, "O(3)");
      expectDiagnosis(e, "yes", Mistake::ReflectionTakenForRotation);
    } else {
      expectCorrect(e, "no");
      expectCorrect(e, "not-orthogonal");
      expectDiagnosis(e, "rotation", Mistake::NotOrthogonal);
      expectDiagnosis(e, "reflection", Mistake::NotOrthogonal);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Every diagnosis, triggered by a real wrong answer

/// Runs `make` over seeds; for each exercise where the mistaken answer is really wrong (decided
/// by `really_wrong`), the diagnosis must be `mistake`. At least `min_cases` must occur.
template <class Make>
void forSeeds(Kind kind, Mistake mistake, Make make, int min_cases = 10) {
  int cases = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    Exercise e = generate(kind, static_cast<std::uint64_t>(seed));
    std::string answer;
    if (!make(e, answer)) continue;
    ++cases;
    expectDiagnosis(e, answer, mistake);
  }
  EXPECT_GE(cases, min_cases) << info(mistake).id;
}

TEST(ExerciseDiagnoses, IntrinsicExtrinsicSwapped) {
  // Proper Euler: the angles in reversed order (= the extrinsic reading).
  forSeeds(Kind::AxisAngleToEuler, Mistake::IntrinsicExtrinsicSwapped, [](Exercise& e, std::string& answer) {
    e.as<AxisAngleToEuler>().sequence = EulerSequence::parse("ZXZ");
    const auto a = solve(e).values;
    const std::vector<double> reversed{a[2], a[1], a[0]};
    if (distanceDeg(eulerDeg(e.as<AxisAngleToEuler>().sequence, reversed), target(e)) < 1.0) return false;
    answer = text(reversed, 4);
    return true;
  });
  // Tait-Bryan: the angles of extrinsic xyz given for intrinsic XYZ.
  forSeeds(Kind::AxisAngleToEuler, Mistake::IntrinsicExtrinsicSwapped, [](Exercise& e, std::string& answer) {
    e.as<AxisAngleToEuler>().sequence = EulerSequence::parse("ZYX");
    const auto z = solve(e).values;           // intrinsic ZYX angles (c, b, a)
    e.as<AxisAngleToEuler>().sequence = EulerSequence::parse("XYZ");  // asked: intrinsic XYZ
    const std::vector<double> extrinsic_xyz{z[2], z[1], z[0]};  // extrinsic xyz (a, b, c) = intrinsic ZYX (c, b, a)
    if (distanceDeg(eulerDeg(EulerSequence::parse("xyz"), extrinsic_xyz), target(e)) > 1e-6) return false;
    if (distanceDeg(eulerDeg(e.as<AxisAngleToEuler>().sequence, extrinsic_xyz), target(e)) < 1.0) return false;
    answer = text(extrinsic_xyz, 4);
    return true;
  });
  // The matrix multiplied in the other order.
  forSeeds(Kind::EulerToMatrix, Mistake::IntrinsicExtrinsicSwapped, [](Exercise& e, std::string& answer) {
    std::string other = e.as<EulerToMatrix>().sequence.name();
    for (char& c : other) c = static_cast<char>(std::isupper(static_cast<unsigned char>(c)) ? std::tolower(c) : std::toupper(c));
    const own::M3 wrong = own::euler(other, e.as<EulerToMatrix>().angles_rad[0], e.as<EulerToMatrix>().angles_rad[1], e.as<EulerToMatrix>().angles_rad[2]);
    if (own::maxDiff(wrong, own::euler(e.as<EulerToMatrix>().sequence.name(), e.as<EulerToMatrix>().angles_rad[0], e.as<EulerToMatrix>().angles_rad[1], e.as<EulerToMatrix>().angles_rad[2])) < 0.01) return false;
    answer = own::listM(wrong, 5);
    return true;
  });
}

TEST(ExerciseDiagnoses, AnglesInWrongOrder) {
  forSeeds(Kind::AxisAngleToEuler, Mistake::AnglesInWrongOrder, [](Exercise& e, std::string& answer) {
    e.as<AxisAngleToEuler>().sequence = EulerSequence::parse("XYZ");
    const auto a = solve(e).values;
    const std::vector<double> swapped{a[1], a[0], a[2]};
    if (distanceDeg(eulerDeg(e.as<AxisAngleToEuler>().sequence, swapped), target(e)) < 1.0) return false;
    answer = text(swapped, 4);
    return true;
  });
  forSeeds(Kind::MatrixToHeadPitchRoll, Mistake::AnglesInWrongOrder, [](Exercise& e, std::string& answer) {
    const Key key = solve(e);
    if (key.gimbal_lock) return false;
    const auto a = key.values;
    const std::vector<double> rph{a[2], a[1], a[0]};  // written r, p, h
    if (distanceDeg(eulerDeg(*key.sequence, rph), target(e)) < 1.0) return false;
    answer = text(rph, 4);
    return true;
  });
  forSeeds(Kind::EulerToMatrix, Mistake::AnglesInWrongOrder, [](Exercise& e, std::string& answer) {
    const auto& a = e.as<EulerToMatrix>().angles_rad;
    const own::M3 right = own::euler(e.as<EulerToMatrix>().sequence.name(), a[0], a[1], a[2]);
    const own::M3 wrong = own::euler(e.as<EulerToMatrix>().sequence.name(), a[1], a[0], a[2]);
    if (own::maxDiff(wrong, right) < 0.01) return false;
    answer = own::listM(wrong, 5);
    return true;
  });
}

TEST(ExerciseDiagnoses, UnitMixup) {
  forSeeds(Kind::AxisAngleToEuler, Mistake::UnitMixup, [](Exercise& e, std::string& answer) {
    const auto a = solve(e).values;
    answer = text({own::rad(a[0]), own::rad(a[1]), own::rad(a[2])}, 5);  // radians, no "rad"
    return true;
  });
  // A calculator in radian mode: the angle's number taken as radians (Rodrigues, own).
  forSeeds(Kind::AxisAngleToEuler, Mistake::UnitMixup, [](Exercise& e, std::string& answer) {
    Exercise radian_mode = e;
    radian_mode.as<AxisAngleToEuler>().angle_rad = own::deg(e.as<AxisAngleToEuler>().angle_rad);  // 80 -> 80 rad
    const auto a = solve(radian_mode).values;
    if (distanceDeg(own::rodrigues(v3(e.as<AxisAngleToEuler>().axis), own::deg(e.as<AxisAngleToEuler>().angle_rad)), target(e)) < 1.0) return false;
    answer = text(a, 4);
    return true;
  });
  forSeeds(Kind::BasicRotation, Mistake::UnitMixup, [](Exercise& e, std::string& answer) {
    const own::M3 wrong = own::basic(axisLetter(e.as<BasicRotation>().axis), own::deg(e.as<BasicRotation>().angle_rad));
    if (own::maxDiff(wrong, own::basic(axisLetter(e.as<BasicRotation>().axis), e.as<BasicRotation>().angle_rad)) < 0.01) return false;
    answer = own::listM(wrong, 5);
    return true;
  });
}

TEST(ExerciseDiagnoses, TransposedMatrix) {
  forSeeds(Kind::EulerToMatrix, Mistake::TransposedMatrix, [](Exercise& e, std::string& answer) {
    const own::M3 R = own::euler(e.as<EulerToMatrix>().sequence.name(), e.as<EulerToMatrix>().angles_rad[0], e.as<EulerToMatrix>().angles_rad[1], e.as<EulerToMatrix>().angles_rad[2]);
    if (own::maxDiff(R, own::transpose(R)) < 0.01) return false;
    answer = own::listM(own::transpose(R), 5);
    return true;
  });
  forSeeds(Kind::RotateVector, Mistake::TransposedMatrix, [](Exercise& e, std::string& answer) {
    const own::Q4 q = q4(e.as<RotateVector>().q);
    const own::V3 wrong = own::rotate(own::conj(q), v3(e.as<RotateVector>().vector)), right = own::rotate(q, v3(e.as<RotateVector>().vector));
    if (own::norm({wrong[0] - right[0], wrong[1] - right[1], wrong[2] - right[2]}) < 0.01) return false;
    answer = text(wrong, 5);
    return true;
  });
  forSeeds(Kind::Compose, Mistake::TransposedMatrix, [](Exercise& e, std::string& answer) {
    const own::Q4 q{solve(e).values[0], solve(e).values[1], solve(e).values[2], solve(e).values[3]};
    if (std::abs(q[0]) < 0.01 || std::abs(q[0]) > 0.9999) return false;  // 180 deg: its own inverse
    // Skip when (B A)^-1 = A B (both half turns): then "the wrong order" explains it as well.
    double x, y, z, a, x2, y2, z2, a2;
    std::sscanf(e.as<Compose>().first.text.c_str(), "axis-angle %lf,%lf,%lf %lf", &x, &y, &z, &a);
    std::sscanf(e.as<Compose>().then.text.c_str(), "axis-angle %lf,%lf,%lf %lf", &x2, &y2, &z2, &a2);
    const own::Q4 ab = own::hamilton(own::fromAxisAngle({x, y, z}, own::rad(a)), own::fromAxisAngle({x2, y2, z2}, own::rad(a2)));
    if (own::qMaxDiffUpToSign(ab, own::conj(q)) < 0.01) return false;
    answer = text(own::conj(q), 5);
    return true;
  });
}

TEST(ExerciseDiagnoses, HalfAngleForgotten) {
  forSeeds(Kind::AxisAngleToQuaternion, Mistake::HalfAngleForgotten, [](Exercise& e, std::string& answer) {
    const own::V3 n = own::unit(v3(e.as<AxisAngleToQuaternion>().axis));
    const double phi = e.as<AxisAngleToQuaternion>().angle_rad;
    const own::Q4 wrong{std::cos(phi), std::sin(phi) * n[0], std::sin(phi) * n[1], std::sin(phi) * n[2]};
    if (own::qMaxDiffUpToSign(wrong, own::fromAxisAngle(n, phi)) < 0.01) return false;
    answer = text(wrong, 5);
    return true;
  });
  forSeeds(Kind::VectorOntoVector, Mistake::HalfAngleForgotten, [](Exercise& e, std::string& answer) {
    const own::V3 a = own::unit(v3(e.as<VectorOntoVector>().from)), b = own::unit(v3(e.as<VectorOntoVector>().to));
    const own::V3 n = own::unit(own::cross(a, b));
    const double theta = std::acos(own::dot(a, b));
    if (theta > own::rad(170)) return false;  // 2 theta ~ 360: close to right
    // Skip when the rotation by 2 theta also turns b onto a (theta = 120 deg): then "reversed" explains it too.
    const own::V3 rb = own::rotate(own::fromAxisAngle(n, 2 * theta), b);
    if (own::norm({rb[0] - a[0], rb[1] - a[1], rb[2] - a[2]}) < 0.01) return false;
    answer = text({std::cos(theta), std::sin(theta) * n[0], std::sin(theta) * n[1], std::sin(theta) * n[2]}, 6);
    return true;
  });
}

TEST(ExerciseDiagnoses, ScalarLast) {
  forSeeds(Kind::AxisAngleToQuaternion, Mistake::ScalarLast, [](Exercise& e, std::string& answer) {
    const own::Q4 q = own::fromAxisAngle(v3(e.as<AxisAngleToQuaternion>().axis), e.as<AxisAngleToQuaternion>().angle_rad);
    const own::Q4 xyzw{q[1], q[2], q[3], q[0]};
    if (own::qMaxDiffUpToSign(xyzw, q) < 0.01) return false;
    answer = text(xyzw, 5);
    return true;
  });
  forSeeds(Kind::QuaternionAlgebra, Mistake::ScalarLast, [](Exercise& e, std::string& answer) {
    e.as<QuaternionAlgebra>().operation = QuaternionOperation::Product;
    const own::Q4 r = own::hamilton(q4(e.as<QuaternionAlgebra>().q), q4(e.as<QuaternionAlgebra>().p));
    if (std::abs(r[0] - r[1]) < 0.01 && std::abs(r[1] - r[2]) < 0.01 && std::abs(r[2] - r[3]) < 0.01) return false;
    answer = text({r[1], r[2], r[3], r[0]}, 3);
    return true;
  });
}

TEST(ExerciseDiagnoses, SignOrHandedness) {
  forSeeds(Kind::BasicRotation, Mistake::SignOrHandedness, [](Exercise& e, std::string& answer) {
    if (std::abs(std::sin(e.as<BasicRotation>().angle_rad)) < 0.01) return false;
    answer = own::listM(own::basic(axisLetter(e.as<BasicRotation>().axis), -e.as<BasicRotation>().angle_rad), 5);  // -sin on the other side
    return true;
  });
  forSeeds(Kind::CompleteBasis, Mistake::SignOrHandedness, [](Exercise& e, std::string& answer) {
    const Key key = solve(e);
    const own::V3 r = own::unit(v3(e.as<CompleteBasis>().axis)), s{key.values[0], key.values[1], key.values[2]};
    answer = text(s, 6) + ", " + text(own::cross(s, r), 6);  // t = s x r: left-handed
    return true;
  });
  forSeeds(Kind::AxisAngleToEuler, Mistake::SignOrHandedness, [](Exercise& e, std::string& answer) {
    e.as<AxisAngleToEuler>().sequence = EulerSequence::parse("ZYX");
    const Key key = solve(e);
    if (key.gimbal_lock) return false;
    const std::vector<double> wrong{key.values[0], key.values[1], -key.values[2]};
    if (distanceDeg(eulerDeg(e.as<AxisAngleToEuler>().sequence, wrong), target(e)) < 1.0) return false;
    // Skip when the same numbers are also right for extrinsic zyx (axes in the yz plane do that):
    // then "intrinsic and extrinsic swapped" explains them just as well.
    if (distanceDeg(eulerDeg(EulerSequence::parse("zyx"), wrong), target(e)) < 0.1) return false;
    answer = text(wrong, 4);
    return true;
  });
}

TEST(ExerciseDiagnoses, OtherArcsinBranch) {
  forSeeds(Kind::MatrixToHeadPitchRoll, Mistake::OtherArcsinBranch, [](Exercise& e, std::string& answer) {
    const Key key = solve(e);
    if (key.gimbal_lock || std::abs(key.values[1]) > 80) return false;
    const std::vector<double> wrong{key.values[0], 180 - key.values[1], key.values[2]};  // p' = 180 - p only
    answer = text(wrong, 4);
    return true;
  }, 5);
}

TEST(ExerciseDiagnoses, CompositionOrder) {
  forSeeds(Kind::Compose, Mistake::CompositionOrder, [](Exercise& e, std::string& answer) {
    double x, y, z, a, x2, y2, z2, a2;
    std::sscanf(e.as<Compose>().first.text.c_str(), "axis-angle %lf,%lf,%lf %lf", &x, &y, &z, &a);
    std::sscanf(e.as<Compose>().then.text.c_str(), "axis-angle %lf,%lf,%lf %lf", &x2, &y2, &z2, &a2);
    const own::Q4 qa = own::fromAxisAngle({x, y, z}, own::rad(a)), qb = own::fromAxisAngle({x2, y2, z2}, own::rad(a2));
    answer = text(own::hamilton(qa, qb), 5);  // A B instead of B A
    return true;
  });
  forSeeds(Kind::QuaternionAlgebra, Mistake::CompositionOrder, [](Exercise& e, std::string& answer) {
    e.as<QuaternionAlgebra>().operation = QuaternionOperation::Product;
    const own::Q4 pq = own::hamilton(q4(e.as<QuaternionAlgebra>().p), q4(e.as<QuaternionAlgebra>().q)), qp = own::hamilton(q4(e.as<QuaternionAlgebra>().q), q4(e.as<QuaternionAlgebra>().p));
    if (own::qMaxDiffUpToSign(pq, qp) < 0.01 && std::abs(pq[0] - qp[0]) < 0.01) return false;
    answer = text(pq, 3);
    return true;
  });
}

TEST(ExerciseDiagnoses, AxisNotNormalized) {
  forSeeds(Kind::AxisAngleToQuaternion, Mistake::AxisNotNormalized, [](Exercise& e, std::string& answer) {
    const own::V3 raw = v3(e.as<AxisAngleToQuaternion>().axis);
    if (std::abs(own::norm(raw) - 1) < 1e-9) return false;
    const double h = e.as<AxisAngleToQuaternion>().angle_rad / 2;
    const own::Q4 wrong{std::cos(h), std::sin(h) * raw[0], std::sin(h) * raw[1], std::sin(h) * raw[2]};
    if (own::qMaxDiffUpToSign(wrong, own::fromAxisAngle(raw, e.as<AxisAngleToQuaternion>().angle_rad)) < 0.01) return false;
    answer = text(wrong, 5);
    return true;
  });
  forSeeds(Kind::CompleteBasis, Mistake::AxisNotNormalized, [](Exercise& e, std::string& answer) {
    const own::V3 r = own::unit(v3(e.as<CompleteBasis>().axis));
    const double ax = std::abs(r[0]), ay = std::abs(r[1]), az = std::abs(r[2]);
    // s~ of eq. (13) without eq. (14), with the test's own case selection (ties: first).
    own::V3 st = (ax <= ay && ax <= az) ? own::V3{0, -r[2], r[1]} : (ay <= az) ? own::V3{-r[2], 0, r[0]} : own::V3{-r[1], r[0], 0};
    if (std::abs(own::norm(st) - 1) < 0.01) st = own::scale(2.0, st);
    answer = text(st, 6) + ", " + text(own::cross(r, st), 6);
    return true;
  });
  forSeeds(Kind::VectorOntoVector, Mistake::AxisNotNormalized, [](Exercise& e, std::string& answer) {
    const own::V3 a = own::unit(v3(e.as<VectorOntoVector>().from)), b = own::unit(v3(e.as<VectorOntoVector>().to));
    const own::V3 axb = own::cross(a, b);  // length sin(theta), not 1
    const double theta = std::acos(own::dot(a, b));
    if (std::abs(own::norm(axb) - 1) < 0.05) return false;
    answer = text({std::cos(theta / 2), std::sin(theta / 2) * axb[0], std::sin(theta / 2) * axb[1], std::sin(theta / 2) * axb[2]}, 6);
    return true;
  });
}

TEST(ExerciseDiagnoses, WrongSequence) {
  forSeeds(Kind::AxisAngleToEuler, Mistake::WrongSequence, [](Exercise& e, std::string& answer) {
    e.as<AxisAngleToEuler>().sequence = EulerSequence::parse("ZXZ");
    Exercise other = e;
    other.as<AxisAngleToEuler>().sequence = EulerSequence::parse("zyx");
    const auto a = solve(other).values;
    if (distanceDeg(eulerDeg(other.as<AxisAngleToEuler>().sequence, a), target(e)) > 1e-6) return false;
    answer = "euler zyx " + text(a, 4);
    return true;
  });
}

TEST(ExerciseDiagnoses, QuaternionAlgebraMistakes) {
  forSeeds(Kind::QuaternionAlgebra, Mistake::SquareRootForgotten, [](Exercise& e, std::string& answer) {
    e.as<QuaternionAlgebra>().operation = QuaternionOperation::Norm;
    const double n2 = own::qdot(q4(e.as<QuaternionAlgebra>().q), q4(e.as<QuaternionAlgebra>().q));
    if (std::abs(n2 - 1) < 0.01) return false;
    answer = text({n2}, 4);
    return true;
  });
  forSeeds(Kind::QuaternionAlgebra, Mistake::NormDivisionForgotten, [](Exercise& e, std::string& answer) {
    e.as<QuaternionAlgebra>().operation = QuaternionOperation::Inverse;
    if (std::abs(own::qnorm(q4(e.as<QuaternionAlgebra>().q)) - 1) < 0.01) return false;
    answer = text(own::conj(q4(e.as<QuaternionAlgebra>().q)), 4);
    return true;
  });
  forSeeds(Kind::QuaternionAlgebra, Mistake::SignOrHandedness, [](Exercise& e, std::string& answer) {
    e.as<QuaternionAlgebra>().operation = QuaternionOperation::Conjugate;
    if (e.as<QuaternionAlgebra>().q.w == 0) return false;
    answer = text(own::neg(q4(e.as<QuaternionAlgebra>().q)), 1);  // every component negated
    return true;
  });
}

TEST(ExerciseDiagnoses, SlerpMistakes) {
  forSeeds(Kind::Slerp, Mistake::InterpolationDirection, [](Exercise& e, std::string& answer) {
    if (e.as<Slerp>().t == 0.5) return false;  // 1 - t = t: the same point
    answer = text(own::slerp(q4(e.as<Slerp>().from), q4(e.as<Slerp>().to), 1 - e.as<Slerp>().t, e.as<Slerp>().shortest), 6);
    return true;
  }, 5);
  forSeeds(Kind::Slerp, Mistake::LongArc, [](Exercise& e, std::string& answer) {
    if (own::qdot(q4(e.as<Slerp>().from), q4(e.as<Slerp>().to)) >= 0) return false;
    answer = text(own::slerp(q4(e.as<Slerp>().from), q4(e.as<Slerp>().to), e.as<Slerp>().t, false), 6);
    return true;
  }, 5);
  forSeeds(Kind::Slerp, Mistake::NlerpInsteadOfSlerp, [](Exercise& e, std::string& answer) {
    const own::Q4 n = own::nlerp(q4(e.as<Slerp>().from), q4(e.as<Slerp>().to), e.as<Slerp>().t, e.as<Slerp>().shortest), s = own::slerp(q4(e.as<Slerp>().from), q4(e.as<Slerp>().to), e.as<Slerp>().t, e.as<Slerp>().shortest);
    if (own::qMaxDiffUpToSign(n, s) < 0.005) return false;  // indistinguishable within the tolerance
    answer = text(n, 6);
    return true;
  }, 3);
}

TEST(ExerciseDiagnoses, EveryMistakeIsCoveredByATestAndCitesTheLecture) {
  // The tests above trigger each of these; this guards against a new mistake without a test.
  EXPECT_EQ(allMistakes().size(), 20u);
  std::set<std::string> ids;
  for (Mistake m : allMistakes()) {
    EXPECT_NE(std::string(info(m).equation).find("eq. ("), std::string::npos) << info(m).id;
    EXPECT_EQ(parseMistake(info(m).id), m);
    ids.insert(info(m).id);
  }
  EXPECT_EQ(ids.size(), allMistakes().size());
}

TEST(ExerciseDiagnoses, AnArbitraryWrongAnswerGetsADistanceAndAHint) {
  for (Kind k : {Kind::AxisAngleToEuler, Kind::MatrixToHeadPitchRoll, Kind::AxisAngleToQuaternion, Kind::Compose}) {
    const Exercise e = generate(k, 3);
    const std::string answer = k == Kind::AxisAngleToQuaternion || k == Kind::Compose ? "0.1, 0.7, 0.7, 0.1" : "11, 22, 33";
    const Verdict v = check(e, answer);
    EXPECT_FALSE(v.correct);
    ASSERT_TRUE(v.error.has_value());
    EXPECT_TRUE(std::isfinite(*v.error));
    EXPECT_GT(*v.error, 1.0);
    EXPECT_FALSE(v.error_text.empty());
    if (!v.diagnosis) {
      EXPECT_FALSE(v.hint.empty());
    }
  }
}

TEST(ExerciseDiagnoses, HugeVectorAnswersGetFiniteLengths) {
  // Found by fuzzing: |(1e308, 1e308, 1e308)| overflowed, and the hint said "length ?".
  const Exercise e = generate(Kind::RotateVector, 1);
  const Verdict v = check(e, "1e308, 1e308, 1e308");
  EXPECT_FALSE(v.correct);
  EXPECT_EQ(v.error_text.find('?'), std::string::npos) << v.error_text;
  EXPECT_NE(v.error_text.find("direction off by"), std::string::npos) << v.error_text;
}

TEST(ExerciseDiagnoses, HugeMatrixAnswersAreNamedNotQuestionMarks) {
  // Found by fuzzing: entries near 1e81 overflowed RᵀR − I, and the text said "norm ?".
  const Exercise e = generate(Kind::Compose, 1);
  const Verdict v = check(e, "420, 3e81, 8, 0, 20, 8e31, 8, 420, 4");
  EXPECT_FALSE(v.correct);
  EXPECT_EQ(v.error_text.find('?'), std::string::npos) << v.error_text;
  EXPECT_NE(v.error_text.find("3e+81"), std::string::npos) << v.error_text;
}

TEST(ExerciseChecker, UnreadableAnswersAreErrorsNamingTheProblem) {
  const Exercise e = lectureEulerExercise();
  for (const char* bad : {"", "   ", "70, 63", "70, 63, x", "abc", "70 63 -19 5", "quat 1,0,0,0", "euler ZQZ 1,2,3", "nan, 1, 2",
                          "1e999, 1, 2", "1e308, 1e308, 1e308", "70, 1e300 rad, 3"}) {
    EXPECT_THROW(check(e, bad), AnswerError) << "'" << bad << "'";
  }
  try {
    check(e, "70, 63, x");
  } catch (const AnswerError& err) {
    EXPECT_NE(std::string(err.what()).find("'x'"), std::string::npos) << err.what();
  }
  const Exercise q = generate(Kind::AxisAngleToQuaternion, 1);
  EXPECT_THROW(check(q, "1, 2, 3"), AnswerError);
  const Exercise c = generate(Kind::IsRotation, 1);
  EXPECT_THROW(check(c, "maybe"), AnswerError);
}

// A NaN or an infinity in an answer is refused as parseNumber refuses it in any text (the same
// words, the token as written), not taken for a leading word such as "quat".
TEST(ExerciseChecker, NonFiniteNumbersInAnAnswerAreRefusedAsNumbers) {
  const Exercise e = lectureEulerExercise();
  // What each token is, in words.
  const std::vector<std::pair<std::string, std::string>> kinds = {
      {"nan", "is NaN"},          {"NaN", "is NaN"},          {"-nan", "is NaN"},
      {"inf", "is infinite"},     {"-inf", "is infinite"},    {"+inf", "is infinite"},
      {"Infinity", "is infinite"}, {"1e999", "is out of the range"}};
  for (const auto& [token, kind] : kinds) {
    for (const std::string& answer : {token + ",1,2", "70.85, " + token + ", -19.15", "1 2 " + token}) {
      SCOPED_TRACE(answer);
      std::string library;  // parseNumber's own words for the token, before its context
      try {
        (void)rotlab::parseNumber(token, "");
      } catch (const rotlab::InputError& err) {
        library = err.what();
      }
      ASSERT_FALSE(library.empty());
      try {
        (void)check(e, answer);
        ADD_FAILURE() << "accepted";
      } catch (const AnswerError& err) {
        const std::string message = err.what();
        EXPECT_NE(message.find(library), std::string::npos) << message;
        EXPECT_NE(message.find("'" + token + "' " + kind), std::string::npos) << message;
        EXPECT_EQ(message.find("starts with"), std::string::npos) << message;
      }
    }
  }
}

// Angles of an answer are read as every text's angles: degrees reduced modulo 360 exactly. 80 deg
// about z in intrinsic XYZ is (0, 0, 80); 4503599627370200 = 360 * 12509998964917 + 80 < 2^53 is
// exactly 80 deg (converted to radians unreduced it would carry a 0.9 deg rounding).
TEST(ExerciseChecker, HugeExactAnglesInAnAnswerAreReducedLikeAnyText) {
  Exercise e = lectureEulerExercise();
  e.parameters = AxisAngleToEuler{rotlab::Vec3(0, 0, 1), rotlab::degToRad(80.0), rotlab::EulerSequence::parse("XYZ")};
  const Verdict v = check(e, "0, 0, 4503599627370200");
  EXPECT_TRUE(v.correct) << v.error_text;
  EXPECT_TRUE(check(e, "0, 0, 80").correct);
  EXPECT_THROW(check(e, "0, 0, 1e20"), AnswerError);  // beyond 2^53: no turn to read
}

TEST(ExerciseChecker, TolerancesAreHonoured) {
  Exercise e = lectureEulerExercise();
  const auto a = solve(e).values;
  expectCorrect(e, text({a[0] + 0.05, a[1], a[2]}, 4));
  EXPECT_FALSE(check(e, text({a[0] + 0.5, a[1], a[2]}, 4)).correct);
  e.tolerance.angle_deg = 1.0;
  expectCorrect(e, text({a[0] + 0.5, a[1], a[2]}, 4));
}

}  // namespace
