// The one text form for rotations (text_form.hpp): parsing, printing, round trips, errors.

#include "test_support.hpp"

#include <cstdlib>

namespace {

using namespace rotlab_test;
using rotlab::EulerSequence;
using rotlab::ParsedRotation;
using rotlab::RotationForm;

double deg(double d) { return d * kPi / 180.0; }

// Parsing each form gives the rotation built here independently (Eigen), 1e-14 on entries.
TEST(TextForm, ParsesEachForm) {
  {
    const ParsedRotation p = rotlab::parseRotation("axis-angle 1,1,1 80");
    EXPECT_EQ(p.form, RotationForm::AxisAngle);
    EXPECT_FALSE(p.radians);
    EXPECT_EQ(p.values, (std::vector<double>{1, 1, 1, 80}));
    EXPECT_LT(maxAbsDiff(p.rotation.matrix(), Eigen::AngleAxisd(deg(80), Eigen::Vector3d(1, 1, 1).normalized()).toRotationMatrix()),
              1e-14);
  }
  {
    const ParsedRotation p = rotlab::parseRotation("quat 0.766,0.371,0.371,0.371");
    EXPECT_EQ(p.form, RotationForm::Quaternion);
    const Eigen::Quaterniond e = Eigen::Quaterniond(0.766, 0.371, 0.371, 0.371).normalized();  // w first
    EXPECT_LT(maxAbsDiffUpToSign(p.rotation.quaternion(), fromEigen(e)), 1e-15);
  }
  {
    const ParsedRotation p = rotlab::parseRotation("euler ZXZ 70.85,63.31,-19.15");
    EXPECT_EQ(p.form, RotationForm::Euler);
    ASSERT_TRUE(p.sequence.has_value());
    EXPECT_EQ(p.sequence->name(), "ZXZ");
    EXPECT_LT(maxAbsDiff(p.rotation.matrix(), eulerReference(EulerSequence::parse("ZXZ"), {deg(70.85), deg(63.31), deg(-19.15)})),
              1e-14);
  }
  {
    const ParsedRotation p = rotlab::parseRotation("euler xyz 10 20 30");  // extrinsic, spaces
    EXPECT_EQ(p.sequence->name(), "xyz");
    EXPECT_LT(maxAbsDiff(p.rotation.matrix(), eulerReference(EulerSequence::parse("xyz"), {deg(10), deg(20), deg(30)})), 1e-14);
  }
  {
    // 90 deg about z, written as a row-major matrix: rows (0,-1,0), (1,0,0), (0,0,1).
    const ParsedRotation p = rotlab::parseRotation("matrix 0,-1,0,1,0,0,0,0,1");
    EXPECT_EQ(p.form, RotationForm::Matrix);
    EXPECT_LT(maxAbsDiff(p.rotation.apply({1, 0, 0}), Vec3(0, 1, 0)), 1e-15);
    EXPECT_EQ(p.values.size(), 9u);
  }
  {
    const ParsedRotation p = rotlab::parseRotation("rotvec 0,0,90");  // degrees: 90 deg about z
    EXPECT_EQ(p.form, RotationForm::RotationVector);
    EXPECT_LT(maxAbsDiff(p.rotation.apply({1, 0, 0}), Vec3(0, 1, 0)), 1e-15);
  }
  {
    const ParsedRotation p = rotlab::parseRotation("rotvec 0.1,0.2,0.3 rad");
    EXPECT_TRUE(p.radians);
    const Eigen::Vector3d v(0.1, 0.2, 0.3);
    EXPECT_LT(maxAbsDiff(p.rotation.matrix(), Eigen::AngleAxisd(v.norm(), v.normalized()).toRotationMatrix()), 1e-15);
  }
  {
    const ParsedRotation p = rotlab::parseRotation("axis-angle 0,0,1 1.5707963267948966 rad");
    EXPECT_TRUE(p.radians);
    EXPECT_LT(maxAbsDiff(p.rotation.apply({1, 0, 0}), Vec3(0, 1, 0)), 1e-15);
    const ParsedRotation d = rotlab::parseRotation("axis-angle 0,0,1 90 deg");
    EXPECT_FALSE(d.radians);
    EXPECT_TRUE(d.rotation.isApprox(p.rotation, 1e-15));
    const ParsedRotation e = rotlab::parseRotation("euler ZYX 1,0.5,-0.25 rad");
    EXPECT_LT(maxAbsDiff(e.rotation.matrix(), eulerReference(EulerSequence::parse("ZYX"), {1, 0.5, -0.25})), 1e-15);
  }
  {
    const ParsedRotation p = rotlab::parseRotation("identity");
    EXPECT_EQ(p.form, RotationForm::Identity);
    EXPECT_TRUE(p.rotation.isApprox(rotlab::Rotation::identity()));
  }
  // every one of the 24 sequence names
  for (const EulerSequence& seq : EulerSequence::all()) {
    const ParsedRotation p = rotlab::parseRotation("euler " + seq.name() + " 10,-20,30");
    ASSERT_TRUE(p.sequence.has_value());
    EXPECT_EQ(*p.sequence, seq);
    EXPECT_LT(maxAbsDiff(p.rotation.matrix(), eulerReference(seq, {deg(10), deg(-20), deg(30)})), 1e-14) << seq.name();
  }
  // separators: commas and/or spaces, surrounding whitespace
  EXPECT_TRUE(rotlab::parseRotation("  quat 1, 0, 0, 0  ").rotation.isApprox(rotlab::Rotation::identity()));
  EXPECT_TRUE(rotlab::parseRotation("quat 1 0 0 0").rotation.isApprox(rotlab::Rotation::identity()));
}

// A subnormal but non-zero quaternion is a valid input (any non-zero finite quaternion,
// rotation.hpp): the identity, not a NaN rotation.
TEST(TextForm, TinyQuaternionIsIdentityNotNaN) {
  for (const char* text : {"quat 1e-320,0,0,0", "quat -1e-320,0,0,0", "quat 1e-310,1e-310,1e-310,1e-310"}) {
    try {
      const Quaternion q = rotlab::parseRotation(text).rotation.quaternion();
      EXPECT_TRUE(q.isFinite()) << text << " gave " << str(q);
      EXPECT_NEAR(quatNorm(q), 1.0, 1e-12) << text << " gave " << str(q);
    } catch (const rotlab::InputError& e) {
      ADD_FAILURE() << text << " refused: " << e.what();
    }
  }
  const Quaternion q = rotlab::parseRotation("quat 1e-320,0,0,0").rotation.quaternion();
  EXPECT_LT(maxAbsDiffUpToSign(q, Quaternion::identity()), 1e-15) << str(q);
}

TEST(TextForm, FormKeywords) {
  EXPECT_EQ(rotlab::formKeyword(RotationForm::AxisAngle), "axis-angle");
  EXPECT_EQ(rotlab::formKeyword(RotationForm::Quaternion), "quat");
  EXPECT_EQ(rotlab::formKeyword(RotationForm::Euler), "euler");
  EXPECT_EQ(rotlab::formKeyword(RotationForm::Matrix), "matrix");
  EXPECT_EQ(rotlab::formKeyword(RotationForm::RotationVector), "rotvec");
  EXPECT_EQ(rotlab::formKeyword(RotationForm::Identity), "identity");
}

// formatRotation -> parseRotation gives the rotation back. The 17-digit numbers read back as
// the very same doubles: exactly the quaternion / matrix entries / radian rotation vector
// that was printed. The rotation itself passes through a conversion (normalization,
// projection, deg<->rad), so it comes back to 1e-15 on quaternion components.
TEST(TextForm, FormatParseRoundTrip) {
  TestRng rng(77);
  const std::vector<EulerSequence> seqs = {EulerSequence::parse("ZXZ"), EulerSequence::parse("xyz"),
                                           EulerSequence::parse("YXZ"), EulerSequence::parse("zyz")};
  for (int n = 0; n < 500; ++n) {
    const rotlab::Rotation r = rotlab::Rotation::fromQuaternion(rng.unitQuaternion());
    for (bool radians : {false, true}) {
      const rotlab::FormatOptions opt{radians, 17};
      for (RotationForm form : {RotationForm::AxisAngle, RotationForm::Quaternion, RotationForm::Matrix,
                                RotationForm::RotationVector}) {
        const std::string text = rotlab::formatRotation(r, form, std::nullopt, opt);
        const ParsedRotation p = rotlab::parseRotation(text);
        EXPECT_EQ(p.form, form) << text;
        // quat and matrix carry no angles, so no "rad" for them
        const bool has_angles = form == RotationForm::AxisAngle || form == RotationForm::RotationVector;
        EXPECT_EQ(p.radians, radians && has_angles) << text;
        EXPECT_LT(maxAbsDiffUpToSign(p.rotation.quaternion(), r.quaternion()), 1e-15) << text;
        if (form == RotationForm::Quaternion) {
          const Quaternion q = r.quaternion();
          EXPECT_EQ(p.values, (std::vector<double>{q.w, q.x, q.y, q.z})) << text;
        }
        if (form == RotationForm::Matrix) {
          const auto rows = rotlab::matrixRows(r.matrix());
          EXPECT_EQ(p.values, std::vector<double>(rows.begin(), rows.end())) << text;
        }
        if (form == RotationForm::RotationVector && radians) {
          const Vec3 w = r.rotationVector();
          EXPECT_EQ(p.values, (std::vector<double>{w.x, w.y, w.z})) << text;
        }
      }
      for (const EulerSequence& seq : seqs) {
        const std::string text = rotlab::formatRotation(r, RotationForm::Euler, seq, opt);
        const ParsedRotation p = rotlab::parseRotation(text);
        EXPECT_EQ(p.form, RotationForm::Euler) << text;
        ASSERT_TRUE(p.sequence.has_value()) << text;
        EXPECT_EQ(*p.sequence, seq) << text;
        EXPECT_LT(maxAbsDiffUpToSign(p.rotation.quaternion(), r.quaternion()), 1e-14) << text;
        if (radians) {
          const auto a = r.euler(seq).angles_rad;
          EXPECT_EQ(p.values, (std::vector<double>{a[0], a[1], a[2]})) << text;
        }
      }
    }
  }
  const std::string id = rotlab::formatRotation(rotlab::Rotation::identity(), RotationForm::Identity);
  EXPECT_TRUE(rotlab::parseRotation(id).rotation.isApprox(rotlab::Rotation::identity())) << id;
}

TEST(TextForm, NumberFormatting) {
  TestRng rng(78);
  for (int n = 0; n < 2000; ++n) {
    const double x = std::ldexp(rng.uniform(-1, 1), static_cast<int>(rng.uniform(-60, 60)));
    const std::string s = rotlab::formatNumberExact(x);
    EXPECT_EQ(std::strtod(s.c_str(), nullptr), x) << s;
    EXPECT_EQ(rotlab::parseNumber(s, "test"), x) << s;
  }
  EXPECT_EQ(rotlab::formatNumberExact(0.1), "0.1");  // shortest, not 0.10000000000000001
  EXPECT_EQ(rotlab::formatNumberExact(-0.0), "0");
  EXPECT_EQ(rotlab::formatNumberExact(80.0), "80");
  EXPECT_EQ(rotlab::formatNumberFixed(1.23456, 2), "1.23");
  EXPECT_EQ(rotlab::formatNumberFixed(-1.5, 1), "-1.5");
  for (double tiny : {-1e-9, -0.0, -0.0004}) {
    const std::string s = rotlab::formatNumberFixed(tiny, 3);
    EXPECT_NE(s.front(), '-') << s;  // never -0
    EXPECT_EQ(std::strtod(s.c_str(), nullptr), 0.0) << s;
  }
  EXPECT_EQ(rotlab::parseNumberList("1, 2 ,3", 3, "three numbers"), (std::vector<double>{1, 2, 3}));
  // Large values print whole, not cut off at a buffer's end (found by fuzz_number_list).
  for (double big : {1e308, -1.7976931348623157e308, 1e100}) {
    for (int decimals : {0, 4, 30}) {
      const std::string s = rotlab::formatNumberFixed(big, decimals);
      EXPECT_EQ(std::strtod(s.c_str(), nullptr), big) << s;
    }
  }
}

/// Asserts that `text` is refused with an InputError whose message contains every one of
/// `needles` (case-insensitive).
void expectRejected(const std::string& text, const std::vector<std::string>& needles) {
  try {
    const ParsedRotation p = rotlab::parseRotation(text);
    ADD_FAILURE() << "accepted '" << text << "' as " << str(p.rotation.quaternion());
  } catch (const rotlab::InputError& e) {
    std::string what = e.what();
    std::string lower = what;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (std::string needle : needles) {
      for (char& c : needle) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      EXPECT_NE(lower.find(needle), std::string::npos) << "'" << text << "': message \"" << what << "\" lacks \"" << needle << "\"";
    }
  } catch (const std::exception& e) {
    ADD_FAILURE() << "'" << text << "' threw a non-InputError: " << e.what();
  }
}

// Every bad input throws InputError naming the bad token (or, for a wrong count, the form and
// the expected count).
TEST(TextForm, BadInputNamesTheToken) {
  expectRejected("axis-angel 1,1,1 80", {"axis-angel"});
  expectRejected("rotate 1,2,3", {"rotate"});
  expectRejected("", {});
  expectRejected("   ", {});
  expectRejected("axis-angle 1,1,1", {"axis-angle", "4"});            // too few
  expectRejected("axis-angle 1,1,1,80,5", {"axis-angle", "4"});       // too many
  expectRejected("quat 1,0,0", {"quat", "4"});
  expectRejected("quat 1,0,0,0,0", {"quat", "4"});
  expectRejected("quat", {"quat"});
  expectRejected("euler ZXZ 1,2", {"3"});
  expectRejected("euler ZXZ 1,2,3,4", {"3"});
  expectRejected("matrix 1,0,0,0,1,0,0,0", {"matrix", "9"});
  expectRejected("rotvec 1,2", {"rotvec", "3"});
  expectRejected("quat 1,abc,0,0", {"abc"});
  expectRejected("axis-angle 1,1,1 eighty", {"eighty"});
  expectRejected("quat 1,0x,0,0", {"0x"});
  expectRejected("quat 1,1.5.2,0,0", {"1.5.2"});
  expectRejected("quat nan,0,0,0", {"nan"});
  expectRejected("quat 1,0,0,inf", {"inf"});
  expectRejected("axis-angle 1,1,1 -inf", {"-inf"});
  expectRejected("quat 1,1e999,0,0", {"1e999"});  // overflows to inf
  expectRejected("axis-angle 0,0,0 80", {"zero"});
  expectRejected("quat 0,0,0,0", {"zero"});
  expectRejected("euler ZZX 1,2,3", {"ZZX"});
  expectRejected("euler ABC 1,2,3", {"ABC"});
  expectRejected("euler 1,2,3", {});
  expectRejected("matrix 1,0,0,0,1,0,0,0,2", {"rotation"});   // scaled
  expectRejected("matrix 1,0,0,0,1,0,0,0,-1", {"rotation"});  // a reflection: det -1
  expectRejected("matrix 1,2,3,4,5,6,7,8,9", {"rotation"});
  expectRejected("identity 1", {"1"});
  expectRejected("axis-angle 1,1,1 80 rad rad", {"rad"});
  expectRejected("axis-angle 1,1,1 80 furlongs", {"furlongs"});
}

// Random texts from a vocabulary of keywords, sequences, numbers good and bad, units and
// separators: each either parses to a finite unit quaternion or throws InputError with a
// non-empty message; nothing else (no other exception, no NaN rotation).
TEST(TextForm, RandomTextsParseOrThrowInputError) {
  const std::vector<std::string> vocab = {"axis-angle", "quat", "euler", "matrix", "rotvec", "identity", "ZXZ", "xyz",
                                          "ZZX", "rad", "deg", "0", "1", "-1", "0.5", "80", "1e-320", "1e308", "-0",
                                          "nan", "inf", "abc", ",", " ", ",,", "1e999", "+", "-", ".", "3.", "1,1,1"};
  TestRng rng(79);
  int parsed = 0;
  for (int n = 0; n < 20000; ++n) {
    std::string text;
    if (n % 2 == 0) {  // well-formed shape: keyword, the right count of numbers from a mixed bag
      const std::vector<std::string> numbers = {"0", "1", "-1", "0.5", "80", "-0", "1e-320", "1e-200", "1e308", "3."};
      const char* kw[] = {"axis-angle", "quat", "euler ZXZ", "euler yxz", "matrix", "rotvec"};
      const int counts[] = {4, 4, 3, 3, 9, 3};
      const int f = static_cast<int>(rng.uniform(0, 6)) % 6;
      text = kw[f];
      for (int i = 0; i < counts[f]; ++i)
        text += (i == 0 ? " " : ",") + numbers[static_cast<std::size_t>(rng.uniform(0, 10)) % numbers.size()];
      if (rng.unit() < 0.3) text += " rad";
    }
    const int words = n % 2 == 0 ? 0 : 1 + static_cast<int>(rng.uniform(0, 12));
    for (int w = 0; w < words; ++w) {
      // start with a keyword most of the time, so that the forms themselves get exercised
      const std::size_t pick = (w == 0 && rng.unit() < 0.8) ? static_cast<std::size_t>(rng.uniform(0, 6))
                                                            : static_cast<std::size_t>(rng.uniform(0, vocab.size()));
      text += vocab[std::min(pick, vocab.size() - 1)];
      text += rng.unit() < 0.5 ? " " : ",";
    }
    try {
      const ParsedRotation p = rotlab::parseRotation(text);
      const Quaternion q = p.rotation.quaternion();
      ASSERT_TRUE(q.isFinite()) << "'" << text << "' gave " << str(q);
      ASSERT_NEAR(quatNorm(q), 1.0, 1e-12) << "'" << text << "'";
      ++parsed;
    } catch (const rotlab::InputError& e) {
      ASSERT_GT(std::string(e.what()).size(), 10u) << "'" << text << "'";
    } catch (const std::exception& e) {
      FAIL() << "'" << text << "' threw a non-InputError: " << e.what();
    }
  }
  EXPECT_GT(parsed, 100);  // the vocabulary does produce valid texts too
}

TEST(TextForm, ParseNumberErrors) {
  for (const char* bad : {"abc", "nan", "inf", "-inf", "1e999", "", "1,5", "--1"}) {
    try {
      (void)rotlab::parseNumber(bad, "the angle");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const rotlab::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("the angle"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(rotlab::parseNumberList("1,2", 3, "X,Y,Z"), rotlab::InputError);
  EXPECT_THROW(rotlab::parseNumberList("1,2,3,4", 3, "X,Y,Z"), rotlab::InputError);
  EXPECT_EQ(rotlab::parseNumber("-2.5e-3", "x"), -2.5e-3);
  EXPECT_EQ(rotlab::parseNumber("+7", "x"), 7.0);
}

// A matrix typed with 7 decimals is a rotation within 1e-6 (accepted, then projected onto
// SO(3)); with 3 decimals it is not (refused, the message says why).
TEST(TextForm, MatrixToleranceAsTyped) {
  const double c = std::cos(deg(30)), s = std::sin(deg(30));
  char buf[256];
  std::snprintf(buf, sizeof buf, "matrix %.7f,%.7f,0,%.7f,%.7f,0,0,0,1", c, -s, s, c);
  const ParsedRotation p = rotlab::parseRotation(buf);
  EXPECT_LT(rotlab::orthogonalityError(p.rotation.matrix()), 1e-15) << buf;
  EXPECT_LT(maxAbsDiff(p.rotation.matrix(), Eigen::AngleAxisd(deg(30), Eigen::Vector3d::UnitZ()).toRotationMatrix()), 1e-7);
  std::snprintf(buf, sizeof buf, "matrix %.3f,%.3f,0,%.3f,%.3f,0,0,0,1", c, -s, s, c);
  expectRejected(buf, {"rotation"});
}

// ---- dialects (ParseOptions) ----

const rotlab::ParseOptions kAnswers{false, true};

bool sameQuaternion(const rotlab::Rotation& a, const rotlab::Rotation& b) {
  const Quaternion &p = a.quaternion(), &q = b.quaternion();
  return p.w == q.w && p.x == q.x && p.y == q.y && p.z == q.z;
}

// Every answer spelling gives exactly the rotation of the canonical text form.
TEST(TextDialects, AnswerAliasesAndSpellings) {
  const struct {
    const char* answer;
    const char* canonical;
  } cases[] = {
      {"q 0.5,0.5,0.5,0.5", "quat 0.5,0.5,0.5,0.5"},
      {"quaternion 0.5 0.5 0.5 0.5", "quat 0.5,0.5,0.5,0.5"},
      {"r 0,-1,0,1,0,0,0,0,1", "matrix 0,-1,0,1,0,0,0,0,1"},
      {"m 0,-1,0,1,0,0,0,0,1", "matrix 0,-1,0,1,0,0,0,0,1"},
      {"axisangle 1,1,1 80", "axis-angle 1,1,1 80"},
      {"axis_angle 1,1,1 80", "axis-angle 1,1,1 80"},
      {"AXIS-ANGLE 1,1,1 80", "axis-angle 1,1,1 80"},
      {"axis-angle 0,0,1 \xE2\x88\x92" "90", "axis-angle 0,0,1 -90"},          // U+2212 MINUS SIGN
      {"axis-angle 0,0,1 90\xC2\xB0", "axis-angle 0,0,1 90"},                  // degree sign
      {"euler ZXZ 10\xC2\xB0, \xE2\x88\x92" "20\xC2\xB0, 30\xC2\xB0", "euler ZXZ 10,-20,30"},
      {"axis-angle 0,0,1 1.5rad", "axis-angle 0,0,1 1.5 rad"},
      {"axis-angle 0,0,1 30deg", "axis-angle 0,0,1 30"},
      {"axis-angle rad 0,0,1 1.5", "axis-angle 0,0,1 1.5 rad"},                // the unit anywhere
      {"axis-angle 0,0,1 1.5 radian", "axis-angle 0,0,1 1.5 rad"},
      {"axis-angle 0,0,1 30 degree", "axis-angle 0,0,1 30"},
      {"quat (0.5; 0.5; 0.5; 0.5)", "quat 0.5,0.5,0.5,0.5"},                   // brackets, ';'
      {"[0.5, 0.5, 0.5, 0.5]", "quat 0.5,0.5,0.5,0.5"},                        // four numbers: a quaternion
      {"{0,-1,0},{1,0,0},{0,0,1}", "matrix 0,-1,0,1,0,0,0,0,1"},               // nine: a matrix
      {"w = 0.5, x = 0.5, y = 0.5, z = 0.5", "quat 0.5,0.5,0.5,0.5"},          // labels dropped
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.answer);
    const ParsedRotation a = rotlab::parseRotation(c.answer, kAnswers);
    const ParsedRotation p = rotlab::parseRotation(c.canonical);
    EXPECT_TRUE(sameQuaternion(a.rotation, p.rotation)) << str(a.rotation.quaternion()) << " vs " << str(p.rotation.quaternion());
    EXPECT_EQ(a.form, p.form);
    EXPECT_EQ(a.radians, p.radians);
    // The plain dialect keeps its grammar: none of these spellings except its own aliases.
    const std::string first = rotlab::readRotationWords(c.canonical).keyword;
    const bool plain_alias = std::string(c.answer).rfind("axisangle", 0) == 0 || std::string(c.answer).rfind("axis_angle", 0) == 0 ||
                             std::string(c.answer).rfind("AXIS-ANGLE", 0) == 0 || std::string(c.answer).rfind("q ", 0) == 0 ||
                             std::string(c.answer).rfind("quaternion", 0) == 0 || std::string(c.answer).rfind("m ", 0) == 0;
    if (plain_alias) {
      EXPECT_TRUE(sameQuaternion(rotlab::parseRotation(c.answer).rotation, p.rotation)) << first;
    } else {
      EXPECT_THROW((void)rotlab::parseRotation(c.answer), rotlab::InputError) << "the plain dialect accepted it";
    }
  }
  // Against Eigen: the Unicode minus is a minus.
  const ParsedRotation m = rotlab::parseRotation("axis-angle 0,0,1 \xE2\x88\x92" "90\xC2\xB0", kAnswers);
  EXPECT_LT(maxAbsDiff(m.rotation.matrix(), Eigen::AngleAxisd(deg(-90), Eigen::Vector3d::UnitZ()).toRotationMatrix()), 1e-15);
}

TEST(TextDialects, AnswerWords) {
  const auto labels = rotlab::readRotationWords("h = 40, p = 25, r = \xE2\x88\x92" "15", kAnswers);
  EXPECT_EQ(labels.keyword, "");
  EXPECT_EQ(labels.numbers, (std::vector<double>{40, 25, -15}));
  EXPECT_EQ(labels.unit, rotlab::AngleUnit::Unspecified);
  EXPECT_EQ(rotlab::readRotationWords("SO(3)", kAnswers).keyword, "so3");
  EXPECT_EQ(rotlab::readRotationWords("O(3)", kAnswers).keyword, "o3");
  EXPECT_EQ(rotlab::readRotationWords("Rotation", kAnswers).keyword, "rotation");
  const auto glued = rotlab::readRotationWords("1.2rad, 3.rad", kAnswers);
  EXPECT_EQ(glued.numbers, (std::vector<double>{1.2, 3.0}));
  EXPECT_EQ(glued.unit, rotlab::AngleUnit::Radians);
  const auto e = rotlab::readRotationWords("euler zxz 10 20 30 deg", kAnswers);
  EXPECT_EQ(e.keyword, "euler");
  ASSERT_TRUE(e.sequence.has_value());
  EXPECT_EQ(e.sequence->name(), "zxz");
  EXPECT_EQ(e.unit, rotlab::AngleUnit::Degrees);
  // The plain dialect refuses every one of these spellings.
  for (const char* text : {"h = 40, p = 25, r = -15", "SO(3)", "r 1,0,0,0,1,0,0,0,1", "quat 1;0;0;0", "quat (1,0,0,0)",
                           "axis-angle 0,0,1 30deg", "axis-angle 0,0,1 30\xC2\xB0", "axis-angle 0,0,1 \xE2\x88\x92" "30",
                           "axis-angle 0,0,1 1 radian", "1,0,0,0", "axis-angle rad 0,0,1 1"})
    EXPECT_THROW((void)rotlab::readRotationWords(text), rotlab::InputError) << text;
}

TEST(TextDialects, AnswerErrorsNameTheToken) {
  const auto rejected = [](const std::string& text, const std::string& needle) {
    try {
      (void)rotlab::parseRotation(text, kAnswers);
      ADD_FAILURE() << "accepted '" << text << "'";
    } catch (const rotlab::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << text << ": " << e.what();
    }
  };
  rejected("", "empty");
  rejected(" ;, ", "empty");
  rejected("quat 1, 1.2.3, 0, 0", "'1.2.3'");
  rejected("quat 1, 0, 0, 0 banana", "'banana'");
  rejected("euler", "sequence");
  rejected("euler ZZX 1,2,3", "ZZX");
  rejected("yes", "'yes'");
  rejected("1, 2, 3", "got 3 numbers");
  rejected("quat 1,0,0", "quat: expected 4 numbers");
  rejected("axis-angle 0,0,0 90", "zero");
}

// Degrees are reduced exactly modulo 360 before they become radians, in both dialects and
// for words put together by a caller: 1e12 deg is exactly -80 deg (1e12 = 2777777777 * 360 + 280).
TEST(TextDialects, DegreesReducedExactlyEverywhere) {
  const rotlab::Rotation minus80 = rotlab::parseRotation("axis-angle 0,0,1 -80").rotation;
  EXPECT_LT(maxAbsDiff(minus80.matrix(), Eigen::AngleAxisd(deg(-80), Eigen::Vector3d::UnitZ()).toRotationMatrix()), 1e-15);
  EXPECT_TRUE(sameQuaternion(rotlab::parseRotation("axis-angle 0,0,1 1e12").rotation, minus80));
  EXPECT_TRUE(sameQuaternion(rotlab::parseRotation("axis-angle 0,0,1 1e12\xC2\xB0", kAnswers).rotation, minus80));
  EXPECT_TRUE(sameQuaternion(rotlab::parseRotation("axisangle 0,0,1 1e12deg", kAnswers).rotation, minus80));
  rotlab::RotationWords words;
  words.keyword = "axis-angle";
  words.numbers = {0, 0, 1, 1e12};
  EXPECT_TRUE(sameQuaternion(rotlab::rotationFromWords(words).rotation, minus80));
  EXPECT_EQ(rotlab::angleRadFromText(1e12, rotlab::AngleUnit::Degrees), rotlab::angleRadFromText(-80, rotlab::AngleUnit::Unspecified));
  EXPECT_EQ(rotlab::angleRadFromText(1e12, rotlab::AngleUnit::Radians), 1e12);
  const rotlab::Rotation e = rotlab::parseRotation("euler ZXZ 10,-20,30").rotation;
  EXPECT_TRUE(sameQuaternion(rotlab::parseRotation("euler ZXZ 370,-380,1e12", kAnswers).rotation,
                             rotlab::parseRotation("euler ZXZ 10,-20,-80").rotation));
  EXPECT_TRUE(sameQuaternion(rotlab::parseRotation("euler ZXZ 370 -380 390").rotation, e));
}

TEST(TextDialects, Orthonormalize) {
  const rotlab::ParseOptions project{true, false};
  expectRejected("matrix 1,0,0,0,1,0,0,0,1.01", {"not a rotation"});
  const ParsedRotation p = rotlab::parseRotation("matrix 1,0,0,0,1,0,0,0,1.01", project);
  ASSERT_TRUE(p.orthonormalized.has_value());
  // diag(1,1,1.01): the nearest rotation is I, 0.01 away; ||M^T M - I||_F = 1.01^2 - 1.
  EXPECT_TRUE(p.rotation.isApprox(rotlab::Rotation::identity(), 1e-15));
  EXPECT_NEAR(p.orthonormalized->distance_frobenius, 0.01, 1e-15);
  EXPECT_NEAR(p.orthonormalized->input_orthogonality_error, 1.01 * 1.01 - 1.0, 1e-15);
  EXPECT_FALSE(rotlab::parseRotation("quat 1,0,0,0", project).orthonormalized.has_value());
  EXPECT_FALSE(rotlab::parseRotation("matrix 1,0,0,0,1,0,0,0,1").orthonormalized.has_value());
  try {
    (void)rotlab::parseRotation("matrix 1e308,1e308,0,0,1,0,0,0,1", project);
    ADD_FAILURE() << "accepted";
  } catch (const rotlab::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("too large to orthonormalize"), std::string::npos) << e.what();
  }
  // The answer dialect projects too when asked.
  EXPECT_TRUE(rotlab::parseRotation("r 1 0 0; 0 1 0; 0 0 1.01", {true, true}).orthonormalized.has_value());
}

}  // namespace
