// Euler and Tait-Bryan angles: all 24 conventions (12 sequences, intrinsic and extrinsic).

#include "test_support.hpp"

#include <cstring>
#include <optional>
#include <set>

namespace {

using namespace rotlab_test;
using rotlab::EulerAnglesRad;
using rotlab::EulerSequence;
using rotlab::EulerSolution;

const std::vector<EulerSequence>& all24() { return EulerSequence::all(); }

TEST(EulerSequences, All24DistinctAndNamedAsSciPy) {
  ASSERT_EQ(all24().size(), 24u);
  std::set<std::string> names;
  const std::set<std::string> expected = {"ZXZ", "XYX", "YZY", "ZYZ", "XZX", "YXY", "XYZ", "YZX", "ZXY",
                                          "XZY", "ZYX", "YXZ", "zxz", "xyx", "yzy", "zyz", "xzx", "yxy",
                                          "xyz", "yzx", "zxy", "xzy", "zyx", "yxz"};
  for (std::size_t n = 0; n < all24().size(); ++n) {
    const EulerSequence& s = all24()[n];
    names.insert(s.name());
    EXPECT_EQ(s.isIntrinsic(), n < 12) << s.name();  // 12 intrinsic first
    EXPECT_EQ(s.isExtrinsic(), !s.isIntrinsic());
    EXPECT_EQ(s.isProperEuler(), s.axis(0) == s.axis(2));
    EXPECT_EQ(s.isTaitBryan(), !s.isProperEuler());
    EXPECT_NE(s.axis(0), s.axis(1));
    EXPECT_NE(s.axis(1), s.axis(2));
    EXPECT_EQ(EulerSequence::parse(s.name()), s);
    EXPECT_FALSE(s.description().empty());
    // names are uppercase exactly for intrinsic
    EXPECT_EQ(std::isupper(static_cast<unsigned char>(s.name()[0])) != 0, s.isIntrinsic());
  }
  EXPECT_EQ(names, expected);
  EXPECT_EQ(EulerSequence::parse("ZXZ").description().find("intrinsic"), 0u);
  EXPECT_EQ(EulerSequence::parse("zxz").description().find("extrinsic"), 0u);
  EXPECT_EQ(EulerSequence::intrinsic(rotlab::Axis::Z, rotlab::Axis::X, rotlab::Axis::Z).name(), "ZXZ");
  EXPECT_EQ(EulerSequence::extrinsic(rotlab::Axis::X, rotlab::Axis::Y, rotlab::Axis::Z).name(), "xyz");
}

TEST(EulerSequences, ParseRejectsBadNames) {
  for (const char* bad : {"ZZX", "XXY", "zz", "", "ABC", "xyzz", "XyZ", "xYz", "x y"}) {
    try {
      (void)EulerSequence::parse(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const rotlab::InputError& e) {
      if (std::string(bad).size() > 0) {
        EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
      }
    }
  }
}

TEST(EulerSequences, ReversedKindAndSingularValues) {
  for (const EulerSequence& s : all24()) {
    const EulerSequence r = s.reversedKind();
    EXPECT_NE(r.isIntrinsic(), s.isIntrinsic());
    EXPECT_EQ(r.axis(0), s.axis(2));
    EXPECT_EQ(r.axis(1), s.axis(1));
    EXPECT_EQ(r.axis(2), s.axis(0));
    EXPECT_EQ(r.reversedKind(), s);
    auto sing = s.singularMiddleAnglesRad();
    std::sort(sing.begin(), sing.end());
    if (s.isProperEuler()) {
      EXPECT_EQ(sing[0], 0.0);
      EXPECT_NEAR(sing[1], kPi, 1e-15);
    } else {
      EXPECT_NEAR(sing[0], -kPi / 2, 1e-15);
      EXPECT_NEAR(sing[1], kPi / 2, 1e-15);
    }
  }
}

// The independent reference: eulerToMatrix against products of Eigen::AngleAxisd built in
// the test (intrinsic ABC = R_A R_B R_C, extrinsic abc = R_c R_b R_a), for all 24, over
// random angles of any size. Three products of unit-size entries: 2e-15.
TEST(EulerCompose, AllSequencesMatchIndependentEigenReference) {
  TestRng rng(24);
  for (const EulerSequence& seq : all24()) {
    for (int n = 0; n < 300; ++n) {
      const EulerAnglesRad a{rng.uniform(-7, 7), rng.uniform(-7, 7), rng.uniform(-7, 7)};
      const Mat3 m = rotlab::eulerToMatrix(seq, a);
      EXPECT_LT(maxAbsDiff(m, eulerReference(seq, a)), 2e-15) << seq.name() << " " << str(a);
      EXPECT_LT(maxAbsDiff(eulerReferenceFast(seq, a), eulerReference(seq, a)), 2e-15) << "the two references";
      const Quaternion q = rotlab::eulerToQuaternion(seq, a);
      EXPECT_NEAR(quatNorm(q), 1.0, 1e-15);
      EXPECT_LT(maxAbsDiffUpToSign(q, fromEigen(eulerReferenceQuat(seq, a))), 2e-15) << seq.name() << " " << str(a);
      const rotlab::Rotation r = rotlab::Rotation::fromEuler(seq, a);
      EXPECT_LT(maxAbsDiff(r.matrix(), eulerReference(seq, a)), 2e-15) << seq.name();
    }
  }
}

// One hand-checked value per kind: intrinsic XYZ (90, 90, 0) = Rx(90) Ry(90): z -> x -> x;
// extrinsic xyz (90, 90, 0) = Ry(90) Rx(90): z -> -y -> -y.
TEST(EulerCompose, IntrinsicVersusExtrinsicByHand) {
  const EulerAnglesRad a{kPi / 2, kPi / 2, 0};
  EXPECT_LT(maxAbsDiff(rotlab::eulerToMatrix(EulerSequence::parse("XYZ"), a) * Vec3(0, 0, 1), Vec3(1, 0, 0)), 1e-15);
  EXPECT_LT(maxAbsDiff(rotlab::eulerToMatrix(EulerSequence::parse("xyz"), a) * Vec3(0, 0, 1), Vec3(0, -1, 0)), 1e-15);
}

// Intrinsic ABC == extrinsic cba with the angles reversed: composition and extraction.
TEST(EulerCompose, IntrinsicEqualsReversedExtrinsic) {
  TestRng rng(25);
  for (const EulerSequence& seq : all24()) {
    const EulerSequence rev = seq.reversedKind();
    for (int n = 0; n < 200; ++n) {
      const EulerAnglesRad a = randomPrimaryAngles(rng, seq, 1e-3);
      const EulerAnglesRad ar{a[2], a[1], a[0]};
      EXPECT_LT(maxAbsDiff(rotlab::eulerToMatrix(seq, a), rotlab::eulerToMatrix(rev, ar)), 2e-15) << seq.name();
      const Mat3 m = rotlab::eulerToMatrix(seq, a);
      const EulerSolution s1 = rotlab::matrixToEuler(m, seq);
      const EulerSolution s2 = rotlab::matrixToEuler(m, rev);
      EXPECT_LT(maxAngleDiff(s1.angles_rad, {s2.angles_rad[2], s2.angles_rad[1], s2.angles_rad[0]}), 1e-11)
          << seq.name() << " " << str(s1.angles_rad) << " vs " << str(s2.angles_rad);
    }
  }
}

// compose -> matrix -> extract and compose -> quaternion -> extract, all 24: the primary
// branch is in range and gives the angles back; the alternative branch is the other
// solution (checked against otherBranch() derived in test_support.hpp); both rebuild.
// The middle angle is kept 0.01 rad from lock, where the outer angles are well conditioned
// (error ~ eps / sin(distance) < 1e-13); tolerance 1e-11 on angles, 1e-14 on the rebuild.
TEST(EulerExtract, AllSequencesBothBranchesRebuild) {
  TestRng rng(26);
  for (const EulerSequence& seq : all24()) {
    for (int n = 0; n < 500; ++n) {
      const EulerAnglesRad a = randomPrimaryAngles(rng, seq, 0.01);
      const Eigen::Matrix3d ref = eulerReference(seq, a);
      const Quaternion q = fromEigen(eulerReferenceQuat(seq, a));
      for (int path = 0; path < 2; ++path) {
        const EulerSolution s = path == 0 ? rotlab::matrixToEuler(fromEigen(ref), seq) : rotlab::quaternionToEuler(q, seq);
        const char* how = path == 0 ? "matrixToEuler" : "quaternionToEuler";
        EXPECT_EQ(s.sequence, seq);
        EXPECT_FALSE(s.gimbal_lock) << how << " " << seq.name();
        EXPECT_EQ(s.free_combination_sign, 0);
        EXPECT_TRUE(s.freeCombinationText().empty());
        EXPECT_TRUE(inPrimaryRange(seq, s.angles_rad)) << how << " " << seq.name();
        EXPECT_LT(maxAngleDiff(s.angles_rad, a), 1e-11) << how << " " << seq.name() << " got " << str(s.angles_rad)
                                                        << " want " << str(a);
        EXPECT_LT(maxAbsDiff(ref, eulerReference(seq, s.angles_rad)), 1e-14) << how << " " << seq.name();
        ASSERT_TRUE(s.alternative_rad.has_value()) << how << " " << seq.name();
        const EulerAnglesRad alt = *s.alternative_rad;
        EXPECT_LT(maxAngleDiff(alt, otherBranch(seq, a)), 1e-11) << how << " " << seq.name() << " alt " << str(alt);
        EXPECT_LT(maxAbsDiff(ref, eulerReference(seq, alt)), 1e-14) << how << " " << seq.name() << " alt " << str(alt);
        EXPECT_GT(maxAngleDiff(alt, s.angles_rad), 1e-3);
        EXPECT_TRUE(std::isfinite(alt[0]) && std::isfinite(alt[1]) && std::isfinite(alt[2]));
        EXPECT_GT(alt[0], -kPi);
        EXPECT_LE(alt[0], kPi);
        EXPECT_GT(alt[2], -kPi);
        EXPECT_LE(alt[2], kPi);
        // distance from the singular middle angle
        const double dist = seq.isProperEuler() ? std::min(a[1], kPi - a[1]) : kPi / 2 - std::abs(a[1]);
        EXPECT_NEAR(s.distance_from_singularity_rad, dist, 1e-12) << how << " " << seq.name();
      }
    }
  }
}

// Outside the primary range, angles come back as the other branch (or wrapped); the
// rotation is always rebuilt.
TEST(EulerExtract, AnglesOutsideRangeRebuild) {
  TestRng rng(27);
  for (const EulerSequence& seq : all24()) {
    for (int n = 0; n < 200; ++n) {
      const EulerAnglesRad a{rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)};
      const Eigen::Matrix3d ref = eulerReference(seq, a);
      const EulerSolution s = rotlab::matrixToEuler(fromEigen(ref), seq);
      EXPECT_TRUE(inPrimaryRange(seq, s.angles_rad)) << seq.name();
      EXPECT_LT(maxAbsDiff(ref, eulerReference(seq, s.angles_rad)), 1e-12) << seq.name() << " " << str(a);
      // the primary is a or the other branch of a, modulo 2 pi
      if (s.distance_from_singularity_rad > 1e-3) {
        EXPECT_LT(std::min(maxAngleDiff(s.angles_rad, a), maxAngleDiff(s.angles_rad, otherBranch(seq, a))), 1e-10)
            << seq.name() << " " << str(a) << " got " << str(s.angles_rad);
      }
    }
  }
}

/// Expected sign of the free combination at gimbal lock, derived in the test:
/// proper Euler: middle 0 -> R_A(a + c) (+1); middle pi -> R_A(a) R_B(pi) R_A(c) =
/// R_A(a - c) R_B(pi) (-1), both kinds. Tait-Bryan intrinsic ABC at b = sigma 90 deg:
/// R_B(sigma 90) turns C into sigma s A (s = parity of ABC), so R = R_A(a + s sigma c) R_B;
/// extrinsic abc = intrinsic CBA with (c, b, a), whose parity is -s: sign = -s sigma.
int expectedFreeSign(const EulerSequence& seq, double middle_rad) {
  if (seq.isProperEuler()) return middle_rad < kPi / 2 ? 1 : -1;
  const int s = parity(idx(seq.axis(0)), idx(seq.axis(1)), idx(seq.axis(2)));
  const int sigma = middle_rad > 0 ? 1 : -1;
  return seq.isIntrinsic() ? s * sigma : -s * sigma;
}

std::vector<double> singularValues(const EulerSequence& seq) {
  return seq.isProperEuler() ? std::vector<double>{0.0, kPi} : std::vector<double>{kPi / 2, -kPi / 2};
}

// Exactly at gimbal lock (middle 0 or 180 deg proper, +-90 deg Tait-Bryan), both paths:
// flagged, third angle exactly 0, no alternative, the first angle is the free combination
// first + sign * third of the input (sign derived above), and the angles rebuild the
// rotation (1e-14: at exact lock nothing is lost).
TEST(EulerGimbalLock, ExactlyAtLockAllSequences) {
  TestRng rng(28);
  for (const EulerSequence& seq : all24()) {
    for (double middle : singularValues(seq)) {
      for (int n = 0; n < 50; ++n) {
        const double a = rng.uniform(-3, 3), c = rng.uniform(-3, 3);
        const EulerAnglesRad in{a, middle, c};
        const Eigen::Matrix3d ref = eulerReference(seq, in);
        const int sign = expectedFreeSign(seq, middle);
        for (int path = 0; path < 2; ++path) {
          const char* how = path == 0 ? "matrixToEuler" : "quaternionToEuler";
          const EulerSolution s = path == 0 ? rotlab::matrixToEuler(fromEigen(ref), seq)
                                            : rotlab::quaternionToEuler(fromEigen(eulerReferenceQuat(seq, in)), seq);
          ASSERT_TRUE(s.gimbal_lock) << how << " " << seq.name() << " middle " << middle;
          EXPECT_EQ(s.angles_rad[2], 0.0) << how << " " << seq.name();
          EXPECT_FALSE(s.alternative_rad.has_value()) << how << " " << seq.name();
          EXPECT_EQ(s.free_combination_sign, sign) << how << " " << seq.name() << " middle " << middle;
          EXPECT_NEAR(angleDiff(s.angles_rad[0], a + sign * c), 0.0, 1e-13)
              << how << " " << seq.name() << " middle " << middle << " got " << str(s.angles_rad);
          EXPECT_NEAR(angleDiff(s.angles_rad[1], middle), 0.0, 1e-15) << how << " " << seq.name();
          EXPECT_TRUE(inPrimaryRange(seq, s.angles_rad)) << how << " " << seq.name();
          EXPECT_LT(maxAbsDiff(ref, eulerReference(seq, s.angles_rad)), 1e-14) << how << " " << seq.name();
          EXPECT_LT(s.distance_from_singularity_rad, 1e-15);
          const std::string text = s.freeCombinationText();
          EXPECT_NE(text.find(sign > 0 ? " + " : " - "), std::string::npos) << text;
          EXPECT_NE(text.find("deg"), std::string::npos) << text;
        }
      }
    }
  }
}

// 1e-6 ... 1e-12 rad from the lock. No NaN; the middle angle correct to 1e-14 (an atan2 of an
// entry against a hypotenuse is well conditioned; an arcsin/arccos would be off by ~1e-8);
// the rotation rebuilt:
//  - outside the gimbal tolerance (1e-6, 1e-8 > 1e-9) the solution is exact: rebuild 1e-13
//    (an ill-conditioned split of the outer angles would give ~eps/distance = 2e-8 here);
//    both branches.
//  - inside it (1e-10, 1e-12), locked: third = 0, and the rebuild error is at most the lost
//    split, 2 * distance (euler.hpp: about 2 * tolerance) + 1e-14.
TEST(EulerGimbalLock, NearLockAllSequences) {
  TestRng rng(29);
  for (const EulerSequence& seq : all24()) {
    for (double singular : singularValues(seq)) {
      for (double delta : {1e-6, 1e-8, 1e-10, 1e-12}) {
        // step into the primary range from the singular value
        const double middle = (seq.isProperEuler() ? (singular == 0.0 ? delta : kPi - delta)
                                                   : (singular > 0 ? kPi / 2 - delta : -kPi / 2 + delta));
        for (int n = 0; n < 20; ++n) {
          const double a = rng.uniform(-3, 3), c = rng.uniform(-3, 3);
          const EulerAnglesRad in{a, middle, c};
          const Eigen::Matrix3d ref = eulerReference(seq, in);
          // three inputs: the matrix composed of basic rotations (entries with relative
          // rounding errors), the matrix of the quaternion (absolute rounding errors, which an
          // ill-conditioned split of the outer angles amplifies by 1/distance), the quaternion
          const Eigen::Quaterniond qref = eulerReferenceQuat(seq, in);
          for (int path = 0; path < 3; ++path) {
            const char* how = path == 0 ? "matrixToEuler(composed)"
                                        : (path == 1 ? "matrixToEuler(of quaternion)" : "quaternionToEuler");
            const EulerSolution s = path == 0   ? rotlab::matrixToEuler(fromEigen(ref), seq)
                                    : path == 1 ? rotlab::matrixToEuler(fromEigen(qref.toRotationMatrix()), seq)
                                                : rotlab::quaternionToEuler(fromEigen(qref), seq);
            const std::string where = std::string(how) + " " + seq.name() + " delta " + std::to_string(delta) +
                                      " in " + str(in) + " got " + str(s.angles_rad);
            ASSERT_TRUE(std::isfinite(s.angles_rad[0]) && std::isfinite(s.angles_rad[1]) &&
                        std::isfinite(s.angles_rad[2]))
                << where;
            EXPECT_TRUE(inPrimaryRange(seq, s.angles_rad)) << where;
            EXPECT_NEAR(s.angles_rad[1], middle, 1e-14) << where;
            EXPECT_NEAR(s.distance_from_singularity_rad, delta, 1e-14) << where;
            const double rebuild = maxAbsDiff(ref, eulerReference(seq, s.angles_rad));
            if (delta > rotlab::kGimbalToleranceRad) {
              EXPECT_FALSE(s.gimbal_lock) << where;
              EXPECT_LT(rebuild, 1e-13) << where;
              ASSERT_TRUE(s.alternative_rad.has_value()) << where;
              EXPECT_LT(maxAbsDiff(ref, eulerReference(seq, *s.alternative_rad)), 1e-13) << where;
            } else {
              EXPECT_TRUE(s.gimbal_lock) << where;
              EXPECT_EQ(s.angles_rad[2], 0.0) << where;
              EXPECT_LT(rebuild, 2 * delta + 1e-14) << where;
              const int sign = expectedFreeSign(seq, singular);
              EXPECT_EQ(s.free_combination_sign, sign) << where;
              EXPECT_NEAR(angleDiff(s.angles_rad[0], a + sign * c), 0.0, 2 * delta + 1e-13) << where;
            }
          }
        }
      }
    }
  }
}

// otherReading(s) against extracting the other reading itself: bit for bit the same solution
// away from gimbal lock (random rotations, and middle angles 1e-6..1e-8 from the lock), none at
// the lock; from quaternions and from matrices.
TEST(EulerExtract, OtherReadingIsTheOtherExtractionBitForBit) {
  TestRng rng(41);
  const auto same = [](const EulerAnglesRad& a, const EulerAnglesRad& b) {
    return std::memcmp(a.data(), b.data(), sizeof a) == 0;
  };
  int compared = 0, locked = 0;
  for (int n = 0; n < 4000; ++n) {
    for (const EulerSequence& seq : all24()) {
      Quaternion q = rng.unitQuaternion();
      if (n % 4 == 1) {  // near or at the lock of seq
        const double singular = singularValues(seq)[static_cast<std::size_t>(n / 4 % 2)];
        const double delta = n % 8 == 1 ? 0.0 : std::pow(10.0, -rng.uniform(6, 8));
        const double middle = seq.isProperEuler() ? (singular == 0.0 ? delta : kPi - delta)
                                                  : (singular > 0 ? kPi / 2 - delta : -kPi / 2 + delta);
        q = fromEigen(eulerReferenceQuat(seq, {rng.uniform(-3, 3), middle, rng.uniform(-3, 3)}));
      }
      for (int path = 0; path < 2; ++path) {
        const EulerSequence other = seq.reversedKind();
        const EulerSolution s = path == 0 ? rotlab::quaternionToEuler(q, seq) : rotlab::matrixToEuler(rotlab::quaternionToMatrix(q), seq);
        const EulerSolution direct = path == 0 ? rotlab::quaternionToEuler(q, other) : rotlab::matrixToEuler(rotlab::quaternionToMatrix(q), other);
        const std::optional<EulerSolution> read = rotlab::otherReading(s);
        const std::string where = seq.name() + (path == 0 ? " from q " : " from R ") + str(q);
        if (s.gimbal_lock) {
          EXPECT_FALSE(read.has_value()) << where;
          EXPECT_TRUE(direct.gimbal_lock) << where;
          ++locked;
          continue;
        }
        ASSERT_TRUE(read.has_value()) << where;
        EXPECT_EQ(read->sequence, other) << where;
        EXPECT_TRUE(same(read->angles_rad, direct.angles_rad)) << where << ": " << str(read->angles_rad) << " vs " << str(direct.angles_rad);
        ASSERT_EQ(read->alternative_rad.has_value(), direct.alternative_rad.has_value()) << where;
        if (direct.alternative_rad) {
          EXPECT_TRUE(same(*read->alternative_rad, *direct.alternative_rad)) << where;
        }
        EXPECT_EQ(read->gimbal_lock, direct.gimbal_lock) << where;
        EXPECT_EQ(read->free_combination_sign, direct.free_combination_sign) << where;
        EXPECT_EQ(read->distance_from_singularity_rad, direct.distance_from_singularity_rad) << where;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 150000);
  EXPECT_GT(locked, 2000);
}

// Rotation::euler(sequences) is euler(seq) for each, bit for bit, whatever the order and with
// repeats: random rotations and rotations at the lock of some sequences.
TEST(EulerExtract, AllSequencesAtOnceAreEachSequenceOnItsOwn) {
  TestRng rng(43);
  std::vector<EulerSequence> sequences = all24();
  std::vector<EulerSequence> mixed = {sequences[20], sequences[3], sequences[15], sequences[3], sequences[8], sequences[20]};
  for (int n = 0; n < 2000; ++n) {
    const EulerSequence& locked_seq = sequences[static_cast<std::size_t>(n) % sequences.size()];
    const Quaternion q = n % 2 == 0 ? rng.unitQuaternion()
                                    : fromEigen(eulerReferenceQuat(locked_seq, {rng.uniform(-3, 3), singularValues(locked_seq)[0],
                                                                                rng.uniform(-3, 3)}));
    const rotlab::Rotation r = rotlab::Rotation::fromQuaternion(q);
    for (const std::vector<EulerSequence>* list : {&sequences, &mixed}) {
      const std::vector<EulerSolution> all = r.euler(*list);
      ASSERT_EQ(all.size(), list->size());
      for (std::size_t i = 0; i < list->size(); ++i) {
        const EulerSolution one = r.euler((*list)[i]);
        const std::string where = (*list)[i].name() + " of " + str(q);
        EXPECT_EQ(all[i].sequence, one.sequence) << where;
        EXPECT_EQ(std::memcmp(all[i].angles_rad.data(), one.angles_rad.data(), sizeof one.angles_rad), 0) << where;
        ASSERT_EQ(all[i].alternative_rad.has_value(), one.alternative_rad.has_value()) << where;
        if (one.alternative_rad) {
          EXPECT_EQ(std::memcmp(all[i].alternative_rad->data(), one.alternative_rad->data(), sizeof *one.alternative_rad), 0) << where;
        }
        EXPECT_EQ(all[i].gimbal_lock, one.gimbal_lock) << where;
        EXPECT_EQ(all[i].free_combination_sign, one.free_combination_sign) << where;
        EXPECT_EQ(all[i].distance_from_singularity_rad, one.distance_from_singularity_rad) << where;
      }
    }
  }
}

// The free-combination text: "alpha + gamma = 42 deg" style, the number the first angle in
// degrees with the requested decimals.
TEST(EulerGimbalLock, FreeCombinationText) {
  const EulerSolution s = rotlab::matrixToEuler(fromEigen(eulerReference(EulerSequence::parse("ZXZ"), {0.5, 0.0, 0.233})),
                                                EulerSequence::parse("ZXZ"));
  ASSERT_TRUE(s.gimbal_lock);
  const std::string text = s.freeCombinationText(6);
  const std::size_t eq = text.find('=');
  ASSERT_NE(eq, std::string::npos) << text;
  EXPECT_NE(text.find("alpha + gamma"), std::string::npos) << text;
  const double value_deg = std::strtod(text.c_str() + eq + 1, nullptr);
  EXPECT_NEAR(value_deg, 0.733 * 180 / kPi, 1e-6) << text;  // 0.5 + 0.233 rad = 41.998 deg
  EXPECT_NE(text.find("deg"), std::string::npos) << text;
  const std::string two = s.freeCombinationText(2);
  EXPECT_NE(two.find("42.00"), std::string::npos) << two;
}

// A caller-chosen tolerance: 1e-6 rad from lock is locked with tolerance 1e-5, not with 1e-7.
TEST(EulerGimbalLock, ToleranceParameter) {
  for (const EulerSequence& seq : all24()) {
    const double middle = seq.isProperEuler() ? 1e-6 : kPi / 2 - 1e-6;
    const Mat3 m = fromEigen(eulerReference(seq, {0.5, middle, -0.25}));
    EXPECT_TRUE(rotlab::matrixToEuler(m, seq, 1e-5).gimbal_lock) << seq.name();
    EXPECT_FALSE(rotlab::matrixToEuler(m, seq, 1e-7).gimbal_lock) << seq.name();
    const Quaternion q = rotlab::matrixToQuaternion(m);
    EXPECT_TRUE(rotlab::quaternionToEuler(q, seq, 1e-5).gimbal_lock) << seq.name();
    EXPECT_FALSE(rotlab::quaternionToEuler(q, seq, 1e-7).gimbal_lock) << seq.name();
    // locked with a loose tolerance: the rebuild is off by at most ~2 * 1e-6
    const EulerSolution s = rotlab::matrixToEuler(m, seq, 1e-5);
    EXPECT_LT(maxAbsDiff(toEigen(m), eulerReference(seq, s.angles_rad)), 2 * 1e-6 + 1e-14) << seq.name();
  }
}

// quaternionToEuler normalizes a non-unit quaternion first (and the sign does not matter);
// non-finite input is refused.
TEST(EulerExtract, NonUnitQuaternionAndNonFiniteInput) {
  TestRng rng(30);
  for (const EulerSequence& seq : all24()) {
    for (int n = 0; n < 50; ++n) {
      const Quaternion q = rng.unitQuaternion();
      const EulerSolution s1 = rotlab::quaternionToEuler(q, seq);
      const EulerSolution s2 = rotlab::quaternionToEuler(-3.5 * q, seq);
      EXPECT_LT(maxAngleDiff(s1.angles_rad, s2.angles_rad), 1e-12) << seq.name();
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(rotlab::quaternionToEuler(Quaternion::fromWxyz(nan, 0, 0, 1), seq), rotlab::InputError);
    EXPECT_THROW(rotlab::quaternionToEuler(Quaternion::fromWxyz(0, 0, 0, 0), seq), rotlab::InputError);
    Mat3 m(1.0);
    rotlab::set(m, 0, 0, nan);
    EXPECT_THROW(rotlab::matrixToEuler(m, seq), rotlab::InputError);
    EXPECT_THROW(rotlab::eulerToMatrix(seq, {0, nan, 0}), rotlab::InputError);
  }
}

// A matrix whose entries rounding pushed past 1 (entry 1 + 4e-16): no NaN anywhere.
TEST(EulerGimbalLock, EntryPastOneNoNaN) {
  for (const EulerSequence& seq : all24()) {
    const double middle = seq.isProperEuler() ? 0.0 : kPi / 2;
    Eigen::Matrix3d m = eulerReference(seq, {0.3, middle, 0.0});
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (std::abs(m(i, j)) > 1 - 1e-12) m(i, j) = (m(i, j) > 0 ? 1 : -1) * (1 + 4e-16);
    const EulerSolution s = rotlab::matrixToEuler(fromEigen(m), seq);
    for (double v : s.angles_rad) EXPECT_TRUE(std::isfinite(v)) << seq.name();
    EXPECT_TRUE(s.gimbal_lock) << seq.name();
  }
}

}  // namespace
