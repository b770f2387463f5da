// rotlab convert: the lecture's exercise in all 24 conventions, gimbal lock, bad input,
// --orthonormalize. Every expectation is computed here (long double), never pasted output.
#include "run_rotlab.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <set>

namespace rotlab_cli_test {
namespace {

// The exercise: 80 deg about (1,1,1)/sqrt(3).
const M3 kExercise = rodrigues({1, 1, 1}, degToRadL(80));

M3 fromAnglesDeg(const std::string& sequence, const nlohmann::json& angles_deg) {
  return eulerMatrix(sequence, degToRadL(angles_deg.at(0).get<double>()), degToRadL(angles_deg.at(1).get<double>()),
                     degToRadL(angles_deg.at(2).get<double>()));
}

// Ranges of docs/conventions.md, with a hair of slack for the degree conversion of +-180. The
// primary branch has them all; the other branch has the outer angles' range only (its middle
// angle is -b for proper Euler and 180 - b for Tait-Bryan, outside the primary range).
constexpr double kSlack = 1e-9;
bool outerInRange(double angle_deg) { return angle_deg > -180.0 - kSlack && angle_deg <= 180.0 + kSlack; }

void expectInRanges(const std::string& sequence, const nlohmann::json& angles_deg, bool primary = true) {
  const double a = angles_deg.at(0), b = angles_deg.at(1), c = angles_deg.at(2);
  EXPECT_TRUE(outerInRange(a)) << sequence << " first angle " << a;
  EXPECT_TRUE(outerInRange(c)) << sequence << " third angle " << c;
  if (!primary) return;
  if (isProperEuler(sequence)) {
    EXPECT_GE(b, 0.0 - kSlack) << sequence;
    EXPECT_LE(b, 180.0 + kSlack) << sequence;
  } else {
    EXPECT_GE(b, -90.0 - kSlack) << sequence;
    EXPECT_LE(b, 90.0 + kSlack) << sequence;
  }
}

TEST(ConvertExercise, AllTwentyFourConventionsRebuildTheRotation) {
  const Outcome run = runRotlab({"convert", "--axis-angle", "1,1,1,80", "--to", "euler:all", "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_FALSE(mentionsNonFinite(run.out));
  const auto json = parseJson(run.out);
  ASSERT_TRUE(json.contains("euler"));
  EXPECT_EQ(json.size(), 1u) << "only the keys asked for";
  const auto& euler = json["euler"];
  EXPECT_EQ(euler.size(), 24u);
  for (const auto& name : allSequenceNames()) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(euler.contains(name));
    const auto& entry = euler[name];
    // No entry of the exercise matrix is +-1 (all are 0.49, -0.37 or 0.79), so no sequence can
    // be at its gimbal lock: both branches must be given.
    EXPECT_FALSE(entry.at("gimbal_lock").get<bool>());
    EXPECT_FALSE(entry.contains("free_combination"));
    expectInRanges(name, entry.at("angles"));
    EXPECT_LT(maxAbsDiff(fromAnglesDeg(name, entry.at("angles")), kExercise), 1e-12L);
    ASSERT_TRUE(entry.at("alternative").is_array());
    expectInRanges(name, entry.at("alternative"), false);
    EXPECT_LT(maxAbsDiff(fromAnglesDeg(name, entry.at("alternative")), kExercise), 1e-12L);
    // The other branch really is different angles (the middle angle differs).
    EXPECT_GT(std::abs(entry["angles"][1].get<double>() - entry["alternative"][1].get<double>()), 1.0);
  }
}

TEST(ConvertExercise, IntrinsicIsExtrinsicReversed) {
  const auto json = parseJson(runRotlab({"convert", "--axis-angle", "1,1,1,80", "--to", "euler:ZXZ,zxz,XYZ,zyx", "--json"}).out);
  const auto& e = json.at("euler");
  // Intrinsic ZXZ (a,b,c) = extrinsic zxz (c,b,a); intrinsic XYZ (a,b,c) = extrinsic zyx (c,b,a).
  for (const auto& [intrinsic, extrinsic] : {std::pair{"ZXZ", "zxz"}, std::pair{"XYZ", "zyx"}}) {
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(e[intrinsic]["angles"][i].get<double>(), e[extrinsic]["angles"][2 - i].get<double>(), 1e-10);
  }
}

TEST(ConvertExercise, OtherRepresentationsMatchIndependentFormulas) {
  const Outcome run = runRotlab({"convert", "--axis-angle", "1,1,1,80", "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = parseJson(run.out);
  for (const char* key : {"matrix", "quaternion", "axis_angle", "rotvec", "euler"}) EXPECT_TRUE(json.contains(key)) << key;
  EXPECT_EQ(json["euler"].size(), 24u) << "the default is all, with all 24 conventions";
  EXPECT_LT(maxAbsDiff(jsonMatrix(json["matrix"]), kExercise), 1e-15L);

  // q = (cos 40, sin 40 (1,1,1)/sqrt 3), eq. (34), w first.
  const L s = std::sin(degToRadL(40)) / std::sqrt(3.0L);
  const auto& q = json["quaternion"];
  EXPECT_NEAR(q[0].get<double>(), static_cast<double>(std::cos(degToRadL(40))), 1e-15);
  for (int i = 1; i < 4; ++i) EXPECT_NEAR(q[i].get<double>(), static_cast<double>(s), 1e-15);

  const auto& aa = json["axis_angle"];
  EXPECT_NEAR(aa["angle"].get<double>(), 80.0, 1e-12);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(aa["axis"][i].get<double>(), 1 / std::sqrt(3.0), 1e-15);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(json["rotvec"][i].get<double>(), 80 / std::sqrt(3.0), 1e-12);
}

TEST(ConvertExercise, RadiansInAndOut) {
  const std::string angle_rad = "1.3962634015954636";  // 80 deg
  const Outcome run = runRotlab({"convert", "--axis-angle", std::string("1,1,1,") + angle_rad, "--rad", "--to", "axis-angle", "--to",
                             "euler:ZXZ", "--to", "rotvec", "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = parseJson(run.out);
  EXPECT_NEAR(json["axis_angle"]["angle"].get<double>(), 1.3962634015954636, 1e-14);
  EXPECT_NEAR(json["rotvec"][0].get<double>(), 1.3962634015954636 / std::sqrt(3.0), 1e-14);
  const auto& a = json["euler"]["ZXZ"]["angles"];
  const M3 rebuilt = eulerMatrix("ZXZ", a[0].get<double>(), a[1].get<double>(), a[2].get<double>());
  EXPECT_LT(maxAbsDiff(rebuilt, kExercise), 1e-12L);
}

TEST(ConvertExercise, ReadableOutputSpellsOutEveryConvention) {
  const Outcome run = runRotlab({"convert", "--axis-angle", "1,1,1,80", "--to", "euler:all"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(run.err.empty()) << run.err;
  EXPECT_FALSE(mentionsNonFinite(run.out));
  EXPECT_NE(run.out.find("axis-angle 1,1,1 80"), std::string::npos) << "the header echoes the input";
  EXPECT_NE(run.out.find("intrinsic Z-X'-Z''"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("extrinsic"), std::string::npos);
  std::size_t rows = 0;
  for (const auto& line : lines(run.out)) {
    for (const auto& name : allSequenceNames())
      if (line.rfind(std::string("  ") + name + " ", 0) == 0) ++rows;
  }
  EXPECT_EQ(rows, 24u) << run.out;
}

TEST(ConvertExercise, ReadableMatrixHasTheRequestedDecimals) {
  const Outcome run = runRotlab({"convert", "--axis-angle", "1,1,1,80", "--to", "matrix", "--precision", "3"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  // R11 = cos 80 + (1 - cos 80)/3, to three decimals and not four (computed here).
  const L r11 = kExercise[0][0];
  char three[16], four[16];
  std::snprintf(three, sizeof three, "%.3Lf", r11);
  std::snprintf(four, sizeof four, "%.4Lf", r11);
  EXPECT_NE(run.out.find(three), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find(four), std::string::npos) << "three decimals only: " << run.out;
}

TEST(ConvertInputs, EveryInputFormGivesTheSameRotation) {
  // 90 deg about z in every input form; expected matrix built here.
  const M3 expected = basic('z', degToRadL(90));
  const L h = std::sqrt(0.5L);
  char quat[64];
  std::snprintf(quat, sizeof quat, "%.17Lg,0,0,%.17Lg", h, h);
  const std::vector<std::vector<std::string>> inputs = {
      {"--axis-angle", "0,0,2,90"},
      {"--axis-angle", "0,0,-1,-90"},  // a negative number right after an option
      {"--quat", quat},
      {"--quat", "2,0,0,2"},  // normalized
      {"--matrix", "0,-1,0,1,0,0,0,0,1"},
      {"--euler", "ZXZ,90,0,0"},
      {"--euler", "xyz,0,0,90"},
      {"--rotvec", "0,0,90"},
      {"--rotvec", "0,0,1.5707963267948966", "--rad"},
      {"--text", "axis-angle 0,0,1 90"},
      {"--text", "rotvec 0 0 1.5707963267948966 rad"},
  };
  for (auto args : inputs) {
    SCOPED_TRACE(args[0] + " " + args[1]);
    args.insert(args.begin(), "convert");
    args.insert(args.end(), {"--to", "matrix", "--json"});
    const Outcome run = runRotlab(args);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_LT(maxAbsDiff(jsonMatrix(parseJson(run.out).at("matrix")), expected), 1e-15L);
  }
}

TEST(ConvertInputs, HugeDegreeAnglesAreReducedExactly) {
  // 10^n = 280 (mod 360) for n >= 3 (10^3 = 1000 = 2*360 + 280, and 280*10 = 2800 = 7*360 + 280),
  // so 1e15 deg is exactly -80 deg. Converting 1e15 deg to radians first would be off by ulps of
  // a 1.7e13 rad number (0.002 rad).
  const M3 expected_y = basic('y', degToRadL(-80));
  const M3 expected_zxz = mul(mul(basic('z', degToRadL(-80)), basic('x', degToRadL(-80))), basic('z', degToRadL(-80)));
  const std::vector<std::pair<std::vector<std::string>, M3>> cases = {
      {{"--axis-angle", "0,1,0,1e15"}, expected_y},
      {{"--text", "axis-angle 0,1,0 1e15"}, expected_y},
      {{"--euler", "ZXZ,1e15,1e15,1e15"}, expected_zxz},
      {{"--text", "euler ZXZ 1e15,1e15,1e15"}, expected_zxz},
  };
  for (const auto& [input, expected] : cases) {
    SCOPED_TRACE(input[0] + " " + input[1]);
    std::vector<std::string> args = {"convert", input[0], input[1], "--to", "matrix", "--json"};
    const Outcome run = runRotlab(args);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_LT(maxAbsDiff(jsonMatrix(parseJson(run.out).at("matrix")), expected), 1e-15L);
  }
  // An angle beyond 2^53 (a double does not hold every whole degree there) is refused, as is a
  // rotvec longer than 2^53: no arbitrary turn.
  for (const std::vector<std::string>& input : {std::vector<std::string>{"--axis-angle", "1,1,1,1e308"}, {"--euler", "ZXZ,1e300,0,0"},
                                                {"--rotvec", "0,0,1e20"}, {"--text", "axis-angle 1,0,0 1e300 rad"}}) {
    SCOPED_TRACE(input[0] + " " + input[1]);
    const Outcome run = runRotlab({"convert", input[0], input[1]});
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.err.find(input[0] + ": "), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("2^53"), std::string::npos) << run.err;
    EXPECT_EQ(run.out, "");
  }
}

TEST(ConvertGimbalLock, LockedSequenceReportsTheFreeCombination) {
  // Intrinsic ZYX with pitch 90: yaw and roll turn about the same axis; only yaw - roll is fixed.
  const Outcome run = runRotlab({"convert", "--euler", "ZYX,30,90,10", "--to", "euler:ZYX,ZXZ", "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = parseJson(run.out);
  const auto& zyx = json["euler"]["ZYX"];
  EXPECT_TRUE(zyx["gimbal_lock"].get<bool>());
  EXPECT_TRUE(zyx["alternative"].is_null());
  ASSERT_TRUE(zyx.contains("free_combination"));
  EXPECT_FALSE(zyx["free_combination"].get<std::string>().empty());
  EXPECT_EQ(zyx["angles"][2].get<double>(), 0.0) << "the third angle is set to 0";
  const M3 expected = eulerMatrix("ZYX", degToRadL(30), degToRadL(90), degToRadL(10));
  EXPECT_LT(maxAbsDiff(fromAnglesDeg("ZYX", zyx["angles"]), expected), 1e-12L);
  EXPECT_FALSE(json["euler"]["ZXZ"]["gimbal_lock"].get<bool>());

  // In radians the free combination speaks radians too.
  const Outcome rad = runRotlab({"convert", "--euler", "ZYX,0.5,1.5707963267948966,0.25", "--rad", "--to", "euler:ZYX", "--json"});
  ASSERT_EQ(rad.exit_code, 0) << rad.err;
  const auto rad_json = parseJson(rad.out)["euler"]["ZYX"];
  EXPECT_TRUE(rad_json["gimbal_lock"].get<bool>());
  EXPECT_NE(rad_json["free_combination"].get<std::string>().find("rad"), std::string::npos) << rad.out;
  EXPECT_NEAR(rad_json["angles"][0].get<double>(), 0.25, 1e-9) << "yaw - roll = 0.5 - 0.25";

  const Outcome readable = runRotlab({"convert", "--euler", "ZYX,30,90,10", "--to", "euler:ZYX"});
  ASSERT_EQ(readable.exit_code, 0);
  EXPECT_NE(readable.out.find("gimbal lock"), std::string::npos) << readable.out;
}

TEST(ConvertGimbalLock, ProperEulerAtZeroAndAtOneEighty) {
  for (const std::string middle : {"0", "180"}) {
    const Outcome run = runRotlab({"convert", "--euler", std::string("ZXZ,25,") + middle + ",15", "--to", "euler:ZXZ", "--json"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto json = parseJson(run.out);
    const auto& zxz = json["euler"]["ZXZ"];
    EXPECT_TRUE(zxz["gimbal_lock"].get<bool>()) << middle;
    const M3 expected = eulerMatrix("ZXZ", degToRadL(25), degToRadL(std::stod(middle)), degToRadL(15));
    EXPECT_LT(maxAbsDiff(fromAnglesDeg("ZXZ", zxz["angles"]), expected), 1e-12L) << middle;
  }
}

TEST(ConvertEdgeCases, NeverPrintsNonFiniteNumbers) {
  const std::vector<std::vector<std::string>> cases = {
      {"--text", "identity"},          {"--axis-angle", "1,1,1,180"},   {"--axis-angle", "1,0,0,1e-300"},
      {"--quat", "0,1,0,0"},           {"--quat", "-1,0,0,0"},           {"--rotvec", "0,0,0"},
      {"--euler", "XYZ,0,90,0"},       {"--euler", "xyx,0,180,0"},       {"--axis-angle", "1,1,1,540"},
      {"--matrix", "-1,0,0,0,-1,0,0,0,1"}, {"--quat", "1e-300,1e-300,0,0"},
  };
  for (auto args : cases) {
    args.insert(args.begin(), "convert");
    for (const bool json : {false, true}) {
      auto a = args;
      if (json) a.emplace_back("--json");
      SCOPED_TRACE(a[1] + " " + a[2] + (json ? " --json" : ""));
      const Outcome run = runRotlab(a);
      EXPECT_EQ(run.exit_code, 0) << run.err;
      EXPECT_FALSE(mentionsNonFinite(run.out)) << run.out;
      if (json) {
        const auto parsed = parseJson(run.out);
        const M3 m = jsonMatrix(parsed.at("matrix"));
        EXPECT_LT(orthogonalityErrorMax(m), 1e-14L);
        EXPECT_GE(parsed.at("quaternion")[0].get<double>(), 0.0) << "canonical sign w >= 0";
      }
    }
  }
}

struct BadInput {
  std::vector<std::string> args;
  std::string expected_in_message;  // case-insensitive
};

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

TEST(ConvertBadInput, ExitTwoWithAMessageNamingTheProblem) {
  const std::vector<BadInput> cases = {
      {{"convert", "--axis-angle", "0,0,0,30"}, "zero"},
      {{"convert", "--quat", "0,0,0,0"}, "zero"},
      {{"convert", "--quat", "nan,0,0,1"}, "nan"},
      {{"convert", "--axis-angle", "1,0,0,inf"}, "inf"},
      {{"convert", "--axis-angle", "1,0,0,1e999"}, "1e999"},
      {{"convert", "--quat", "1,0,0"}, "4"},
      {{"convert", "--quat", "1,0,0,0,5"}, "4"},
      {{"convert", "--matrix", "1,0,0,0,1,0,0,0"}, "9"},
      {{"convert", "--euler", "ZXZ,1,2"}, "3"},
      {{"convert", "--axis-angle", "1,0,zero,30"}, "zero"},
      {{"convert", "--matrix", "1,0,0,0,1,0,0,0,2"}, "rotation"},
      {{"convert", "--matrix", "1,0,0,0,1,0,0,0,-1"}, "rotation"},  // a reflection
      {{"convert", "--euler", "ZXQ,1,2,3"}, "zxq"},
      {{"convert", "--euler", "ZZX,1,2,3"}, "zzx"},
      {{"convert", "--euler", "ZXz,1,2,3"}, "zxz"},
      {{"convert", "--axis-angle", "1,1,1,80", "--to", "eulr"}, "eulr"},
      {{"convert", "--axis-angle", "1,1,1,80", "--to", "euler:ABC"}, "abc"},
      {{"convert", "--axis-angle", "1,1,1,80", "--to", "euler:"}, "euler"},
      {{"convert"}, "input"},
      {{"convert", "--quat", "1,0,0,0", "--axis-angle", "1,0,0,1"}, "exactly one"},
      {{"convert", "--text", "banana 1,2,3"}, "banana"},
      {{"convert", "--text", "axis-angle 1,1 80"}, "axis-angle"},
      {{"convert", "--axis-angle", "1,1,1,80", "--precision", "99"}, "precision"},
      {{"convert", "--axis-angle"}, "axis-angle"},
      {{"convert", "--bogus"}, "bogus"},
      {{"frobnicate"}, "frobnicate"},
  };
  for (const auto& c : cases) {
    std::string joined;
    for (const auto& a : c.args) joined += a + " ";
    SCOPED_TRACE(joined);
    const Outcome run = runRotlab(c.args);
    EXPECT_EQ(run.exit_code, 2) << run.out << run.err;
    EXPECT_TRUE(run.out.empty()) << run.out;
    EXPECT_EQ(run.err.rfind("rotlab: error: ", 0), 0u) << run.err;
    EXPECT_NE(lower(run.err).find(lower(c.expected_in_message)), std::string::npos) << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << "one line of message: " << run.err;
  }
}

TEST(ConvertOrthonormalize, NearlyARotationIsProjectedAndTheDistanceReported) {
  // Rz(30) with one entry off by 1e-3: refused as it stands, accepted with --orthonormalize.
  M3 m = basic('z', degToRadL(30));
  m[0][1] += 1e-3L;
  std::string entries;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      char buffer[40];
      std::snprintf(buffer, sizeof buffer, "%.17g", static_cast<double>(m[i][j]));
      if (!entries.empty()) entries += ',';
      entries += buffer;
    }
  const Outcome refused = runRotlab({"convert", "--matrix", entries});
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(lower(refused.err).find("rotation"), std::string::npos) << refused.err;

  const Outcome run = runRotlab({"convert", "--matrix", entries, "--orthonormalize", "--to", "matrix", "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = parseJson(run.out);
  const M3 r = jsonMatrix(json.at("matrix"));
  EXPECT_LT(orthogonalityErrorMax(r), 1e-14L);
  EXPECT_NEAR(static_cast<double>(det(r)), 1.0, 1e-14);
  EXPECT_LT(maxAbsDiff(r, basic('z', degToRadL(30))), 1e-3L);
  const double distance = json.at("orthonormalized").at("distance_frobenius").get<double>();
  EXPECT_GT(distance, 1e-4);
  EXPECT_LT(distance, 1e-3);
  EXPECT_GT(json["orthonormalized"]["input_orthogonality_error"].get<double>(), 1e-4);

  const Outcome readable = runRotlab({"convert", "--matrix", entries, "--orthonormalize", "--to", "quat"});
  ASSERT_EQ(readable.exit_code, 0) << readable.err;
  EXPECT_NE(readable.out.find("orthonormalized"), std::string::npos) << readable.out;

  // The text form goes through the same projection.
  const Outcome text = runRotlab({"convert", "--text", std::string("matrix ") + entries, "--orthonormalize", "--to", "matrix", "--json"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_LT(maxAbsDiff(jsonMatrix(parseJson(text.out).at("matrix")), r), 1e-15L);
}

TEST(ConvertOrthonormalize, AReflectionMovesFar) {
  const Outcome run = runRotlab({"convert", "--matrix", "1,0,0,0,1,0,0,0,-1", "--orthonormalize", "--to", "matrix", "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = parseJson(run.out);
  EXPECT_NEAR(static_cast<double>(det(jsonMatrix(json["matrix"]))), 1.0, 1e-14);
  EXPECT_GT(json["orthonormalized"]["distance_frobenius"].get<double>(), 1.0);
}

// When other rotations are as near (a reflection: M = diag(1, 1, -1) is as near to Rx(180) as
// to the identity, ||M - R||_F = 2 for both; the zero matrix is as near to every rotation), the
// report says so; for a near rotation it does not.
TEST(ConvertOrthonormalize, ANearestRotationThatIsNotUniqueIsNoted) {
  for (const std::string m : {"1,0,0,0,1,0,0,0,-1", "0,0,0,0,0,0,0,0,0", "-1,0,0,0,-1,0,0,0,-1"}) {
    SCOPED_TRACE(m);
    const Outcome readable = runRotlab({"convert", "--matrix", m, "--orthonormalize", "--to", "quat"});
    ASSERT_EQ(readable.exit_code, 0) << readable.err;
    EXPECT_NE(readable.out.find("not unique"), std::string::npos) << readable.out;
    const Outcome json = runRotlab({"convert", "--matrix", m, "--orthonormalize", "--to", "quat", "--json"});
    ASSERT_EQ(json.exit_code, 0) << json.err;
    EXPECT_EQ(parseJson(json.out)["orthonormalized"]["unique"], false) << json.out;
  }
  const Outcome near = runRotlab({"convert", "--matrix", "1,0,0,0,1,0,0,0,1.001", "--orthonormalize", "--to", "quat"});
  ASSERT_EQ(near.exit_code, 0) << near.err;
  EXPECT_EQ(near.out.find("not unique"), std::string::npos) << near.out;
  // diag(1, 1, 0) is singular, yet the identity is its one nearest rotation.
  const Outcome singular = runRotlab({"convert", "--matrix", "1,0,0,0,1,0,0,0,0", "--orthonormalize", "--to", "quat", "--json"});
  EXPECT_EQ(parseJson(singular.out)["orthonormalized"]["unique"], true) << singular.out;
}

TEST(ConvertOrthonormalize, HugeEntriesAreBadInputNotACrash) {
  const Outcome run = runRotlab({"convert", "--matrix", "1e308,0,0,0,1,0,0,0,1", "--orthonormalize", "--json"});
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_TRUE(run.out.empty()) << run.out;
  EXPECT_NE(run.err.find("1e+308"), std::string::npos) << run.err;
}

TEST(ConvertSelection, OnlyTheKeysAskedFor) {
  const Outcome run = runRotlab({"convert", "--quat", "1,0,0,0", "--to", "quat", "--to", "euler:xyz,ZXZ,xyz", "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = parseJson(run.out);
  EXPECT_EQ(json.size(), 2u);
  EXPECT_TRUE(json.contains("quaternion"));
  ASSERT_TRUE(json.contains("euler"));
  EXPECT_EQ(json["euler"].size(), 2u);
  EXPECT_TRUE(json["euler"].contains("xyz"));
  EXPECT_TRUE(json["euler"].contains("ZXZ"));
}

// The header's "|q| = ..." note for a non-unit --quat (found in review: 1e308 each printed
// "|q| = inf", 1e-320 printed "|q| = 0.000000"). The shown |q| is compared with the norm
// computed here in long double from the same four numbers.
TEST(ConvertEdgeCases, QuaternionNormNoteAtTheEndsOfTheDoubleRange) {
  struct Case {
    std::string quat;
    std::array<long double, 4> q;
  };
  const std::vector<Case> cases = {{"1e308,1e308,1e308,1e308", {1e308L, 1e308L, 1e308L, 1e308L}},
                                   {"1e-320,0,0,0", {1e-320L, 0, 0, 0}},
                                   {"3,0,4,0", {3, 0, 4, 0}}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.quat);
    const Outcome run = runRotlab({"convert", "--quat", c.quat, "--to", "quat"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_FALSE(mentionsNonFinite(run.out)) << run.out;
    const auto at = run.out.find("|q| = ");
    ASSERT_NE(at, std::string::npos) << run.out;
    const long double shown = std::strtold(run.out.c_str() + at + 6, nullptr);
    // The double nearest to each decimal input, squared and summed in long double.
    long double squared = 0;
    for (const long double x : c.q) squared += static_cast<long double>(static_cast<double>(x)) * static_cast<double>(x);
    const long double expected = std::sqrt(squared);
    EXPECT_LT(std::abs(shown - expected), 1e-5L * expected) << run.out;
  }
}

}  // namespace
}  // namespace rotlab_cli_test
