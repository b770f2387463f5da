// rotlab compose, slerp, align, random, gui/render hand-over, --help and --version.
#include "run_rotlab.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <array>
#include <cmath>
#include <filesystem>

namespace rotlab_cli_test {
namespace {

std::array<L, 4> jsonQuat(const nlohmann::json& q) {
  return {q.at(0).get<double>(), q.at(1).get<double>(), q.at(2).get<double>(), q.at(3).get<double>()};
}
// Up to sign (q and -q are the same rotation).
L quatDistance(const std::array<L, 4>& a, const std::array<L, 4>& b) {
  L plus = 0, minus = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    plus = std::max(plus, std::abs(a[i] - b[i]));
    minus = std::max(minus, std::abs(a[i] + b[i]));
  }
  return std::min(plus, minus);
}
std::array<L, 4> axisAngleQuat(std::array<L, 3> axis, L angle_deg) {
  const L n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  const L h = degToRadL(angle_deg) / 2;
  return {std::cos(h), std::sin(h) * axis[0] / n, std::sin(h) * axis[1] / n, std::sin(h) * axis[2] / n};
}

// ---- compose ----------------------------------------------------------------------------------

TEST(Compose, AppliedLeftToRight) {
  const M3 rx = basic('x', degToRadL(90)), ry = basic('y', degToRadL(90));
  const Outcome xy = runRotlab({"compose", "axis-angle 1,0,0 90", "axis-angle 0,1,0 90", "--to", "matrix", "--json"});
  const Outcome yx = runRotlab({"compose", "axis-angle 0,1,0 90", "axis-angle 1,0,0 90", "--to", "matrix", "--json"});
  ASSERT_EQ(xy.exit_code, 0) << xy.err;
  ASSERT_EQ(yx.exit_code, 0) << yx.err;
  const M3 m_xy = jsonMatrix(parseJson(xy.out).at("matrix"));
  const M3 m_yx = jsonMatrix(parseJson(yx.out).at("matrix"));
  // First x90, then y90: v' = Ry (Rx v), so R = Ry Rx (column vectors, eq. (38)).
  EXPECT_LT(maxAbsDiff(m_xy, mul(ry, rx)), 1e-15L);
  EXPECT_LT(maxAbsDiff(m_yx, mul(rx, ry)), 1e-15L);
  EXPECT_GT(maxAbsDiff(m_xy, m_yx), 0.5L) << "rotations do not commute";
  // Where x goes: x90 keeps x, then y90 sends x to -z.
  const auto x_image = applyMatrix(m_xy, {1, 0, 0});
  EXPECT_NEAR(static_cast<double>(x_image[2]), -1.0, 1e-15);
}

TEST(Compose, ThreeRotationsAndTheStatedOrder) {
  const Outcome run = runRotlab({"compose", "axis-angle 0,0,1 30", "euler ZXZ 10,20,30", "quat 0,1,0,0", "--to", "matrix", "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const M3 expected = mul(basic('x', kPiL), mul(eulerMatrix("ZXZ", degToRadL(10), degToRadL(20), degToRadL(30)),
                                               basic('z', degToRadL(30))));
  const auto json = parseJson(run.out);
  EXPECT_LT(maxAbsDiff(jsonMatrix(json["matrix"]), expected), 1e-15L);
  EXPECT_EQ(json["applied"].size(), 3u);

  const Outcome readable = runRotlab({"compose", "axis-angle 1,0,0 90", "axis-angle 0,1,0 90", "--to", "quat"});
  ASSERT_EQ(readable.exit_code, 0) << readable.err;
  EXPECT_NE(readable.out.find("left to right"), std::string::npos) << readable.out;
  EXPECT_NE(readable.out.find("R = R2 R1"), std::string::npos) << readable.out;
}

TEST(Compose, BadInput) {
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"compose", "identity"}, {"compose", "identity", "quat 0,0,0,0"}, {"compose"}}) {
    const Outcome run = runRotlab(args);
    EXPECT_EQ(run.exit_code, 2) << args.size();
    EXPECT_EQ(run.err.rfind("rotlab: error: ", 0), 0u) << run.err;
  }
  EXPECT_NE(runRotlab({"compose", "identity", "quat 0,0,0,0"}).err.find("rotation 2"), std::string::npos);
}

// ---- slerp ------------------------------------------------------------------------------------

TEST(Slerp, EndpointsAndMidpointInBothForms) {
  for (const std::string form : {"standard", "lecture"}) {
    SCOPED_TRACE(form);
    const Outcome run = runRotlab({"slerp", "--from", "axis-angle 0,0,1 10", "--to", "axis-angle 0,0,1 70", "--t",
                               "0,0.5,1", "--form", form, "--json"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto json = parseJson(run.out);
    const auto& samples = json.at("samples");
    ASSERT_EQ(samples.size(), 3u);
    // t = 0 gives --from, t = 1 gives --to, the midpoint is halfway along the arc (40 deg).
    const L expected_deg[3] = {10, 40, 70};
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_LT(quatDistance(jsonQuat(samples[i]["quaternion"]), axisAngleQuat({0, 0, 1}, expected_deg[i])), 1e-15L) << i;
      EXPECT_LT(maxAbsDiff(jsonMatrix(samples[i]["matrix"]), basic('z', degToRadL(expected_deg[i]))), 1e-15L) << i;
    }
  }
}

TEST(Slerp, ShortestPathChoice) {
  // Canonical quaternions (w >= 0) with a negative dot product: q0 = (0.6, 0.8, 0, 0),
  // q1 = (0.6, -0.8, 0, 0). On the great arc the midpoint is (q0 + q1)/|q0 + q1| = (1, 0, 0, 0)
  // taken literally, or (q0 - q1)/|q0 - q1| = (0, 1, 0, 0) the short way.
  const std::array<L, 4> identity{1, 0, 0, 0}, half_turn_x{0, 1, 0, 0};
  struct Case {
    std::string form, flag;
    std::array<L, 4> midpoint;
  };
  const std::vector<Case> cases = {{"standard", "", half_turn_x},         {"standard", "--shortest", half_turn_x},
                                   {"standard", "--no-shortest", identity}, {"lecture", "", identity},
                                   {"lecture", "--no-shortest", identity},  {"lecture", "--shortest", half_turn_x}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.form + " " + c.flag);
    std::vector<std::string> args = {"slerp", "--from", "quat 0.6,0.8,0,0", "--to", "quat 0.6,-0.8,0,0",
                                     "--t",   "0,0.5,1", "--form", c.form, "--json"};
    if (!c.flag.empty()) args.push_back(c.flag);
    const Outcome run = runRotlab(args);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto json = parseJson(run.out);
    const auto& samples = json.at("samples");
    EXPECT_LT(quatDistance(jsonQuat(samples[1]["quaternion"]), c.midpoint), 1e-12L);
    EXPECT_LT(quatDistance(jsonQuat(samples[0]["quaternion"]), {0.6L, 0.8L, 0, 0}), 1e-15L);
    EXPECT_LT(quatDistance(jsonQuat(samples[2]["quaternion"]), {0.6L, -0.8L, 0, 0}), 1e-15L);
  }
}

TEST(Slerp, ReadableStatesTheDirection) {
  const Outcome run = runRotlab({"slerp", "--from", "identity", "--to", "axis-angle 1,0,0 90", "--t", "0,0.25,1", "--form",
                             "lecture"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("t = 0 gives --from"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("22.5"), std::string::npos) << "a quarter of 90 deg: " << run.out;
  EXPECT_FALSE(mentionsNonFinite(run.out));
  const Outcome help = runRotlab({"slerp", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("from q2 at t = 0 to q1 at t = 1"), std::string::npos) << help.out;
}

TEST(Slerp, BadInput) {
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"slerp", "--from", "identity", "--to", "identity", "--t", "0.5,x"},
           {"slerp", "--from", "identity", "--to", "identity", "--t", "nan"},
           {"slerp", "--from", "identity", "--to", "identity", "--t", "0,1e308"},
           {"slerp", "--from", "identity", "--to", "identity", "--t", ""},
           {"slerp", "--from", "identity", "--to", "identity", "--t", "0.5", "--form", "fast"},
           {"slerp", "--from", "identity", "--to", "identity", "--t", "0.5", "--shortest", "--no-shortest"},
           {"slerp", "--from", "quat 0,0,0,0", "--to", "identity", "--t", "0.5"},
           {"slerp", "--to", "identity", "--t", "0.5"}}) {
    const Outcome run = runRotlab(args);
    EXPECT_EQ(run.exit_code, 2) << args.back();
    EXPECT_EQ(run.err.rfind("rotlab: error: ", 0), 0u) << run.err;
    EXPECT_TRUE(run.out.empty()) << run.out;
  }
  const auto bad_from = runRotlab({"slerp", "--from", "quat 0,0,0,0", "--to", "identity", "--t", "0.5"});
  EXPECT_NE(bad_from.err.find("--from"), std::string::npos) << bad_from.err;
  const auto bad_t = runRotlab({"slerp", "--from", "identity", "--to", "identity", "--t", "0.5,x"});
  EXPECT_NE(bad_t.err.find("'x'"), std::string::npos) << bad_t.err;
  // An empty field is a missing value, refused as in every other list of numbers.
  for (const std::string t : {"0,,1", ",0.5", "0.5,", "0, ,1"}) {
    const auto empty = runRotlab({"slerp", "--from", "identity", "--to", "axis-angle 0,0,1 90", "--t", t});
    EXPECT_EQ(empty.exit_code, 2) << t;
    EXPECT_TRUE(empty.out.empty()) << empty.out;
    EXPECT_EQ(empty.err.rfind("rotlab: error: --t: ", 0), 0u) << empty.err;
    EXPECT_NE(empty.err.find("'" + t + "'"), std::string::npos) << empty.err;
    EXPECT_TRUE(empty.err.find("empty field") != std::string::npos || empty.err.find("a number is missing") != std::string::npos)
        << empty.err;
  }
}

// ---- align ------------------------------------------------------------------------------------

nlohmann::json alignJson(const std::string& from, const std::string& to) {
  const Outcome run = runRotlab({"align", "--from-vector", from, "--to-vector", to, "--to", "matrix", "--to", "axis-angle", "--json"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  return parseJson(run.out);
}

TEST(Align, TakesFromOntoTo) {
  const auto json = alignJson("1,0,0", "0,1,0");
  EXPECT_LT(maxAbsDiff(jsonMatrix(json["matrix"]), basic('z', degToRadL(90))), 1e-15L);
  EXPECT_FALSE(json["antiparallel"].get<bool>());

  // A general pair: R a/|a| = b/|b|, the axis is perpendicular to both, the angle is between them.
  const std::array<L, 3> a{0.3L, -2, 5}, b{-1, 4, 0.5L};
  const auto general = alignJson("0.3,-2,5", "-1,4,0.5");
  const auto ra = applyMatrix(jsonMatrix(general["matrix"]), a);
  const L na = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]), nb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(static_cast<double>(ra[i] / na), static_cast<double>(b[i] / nb), 1e-14);
  const auto& axis = general["axis_angle"]["axis"];
  L dot_a = 0, dot_b = 0, dot_ab = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    dot_a += axis[i].get<double>() * a[i];
    dot_b += axis[i].get<double>() * b[i];
    dot_ab += a[i] * b[i];
  }
  EXPECT_NEAR(static_cast<double>(dot_a), 0.0, 1e-14);
  EXPECT_NEAR(static_cast<double>(dot_b), 0.0, 1e-14);
  EXPECT_NEAR(general["axis_angle"]["angle"].get<double>(),
              static_cast<double>(std::acos(dot_ab / (na * nb)) * 180 / kPiL), 1e-12);
}

TEST(Align, ParallelIsTheIdentity) {
  const auto json = alignJson("1,2,3", "2,4,6");
  EXPECT_LT(maxAbsDiff(jsonMatrix(json["matrix"]), identityL()), 1e-15L);
  EXPECT_NEAR(json["axis_angle"]["angle"].get<double>(), 0.0, 1e-12);
}

TEST(Align, AntiparallelIsAHalfTurnAboutAPerpendicularAxis) {
  for (const auto& [from, to, v] : {std::tuple{"1,0,0", "-1,0,0", std::array<L, 3>{1, 0, 0}},
                                    std::tuple{"1,1,1", "-2,-2,-2", std::array<L, 3>{1, 1, 1}},
                                    std::tuple{"0,0,-3", "0,0,1", std::array<L, 3>{0, 0, -1}}}) {
    SCOPED_TRACE(from);
    const auto json = alignJson(from, to);
    EXPECT_TRUE(json["antiparallel"].get<bool>());
    EXPECT_NEAR(json["axis_angle"]["angle"].get<double>(), 180.0, 1e-12);
    const M3 r = jsonMatrix(json["matrix"]);
    EXPECT_LT(orthogonalityErrorMax(r), 1e-15L);
    const auto rv = applyMatrix(r, v);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(static_cast<double>(rv[i]), static_cast<double>(-v[i]), 1e-15);
  }
  // Deterministic: the same answer every time.
  EXPECT_EQ(runRotlab({"align", "--from-vector", "1,1,1", "--to-vector", "-1,-1,-1", "--json"}).out,
            runRotlab({"align", "--from-vector", "1,1,1", "--to-vector", "-1,-1,-1", "--json"}).out);
}

// Lengths at the ends of the double range (|v| underflows or overflows): the readable check line
// still shows the unit directions, the vectors are echoed as given, and no NaN or inf appears.
TEST(Align, TinyAndHugeVectorsKeepTheirDirections) {
  for (const auto& [from, to, angle] : {std::tuple{"1e-170,0,0", "0,1e-170,0", 90.0}, std::tuple{"1e-320,0,0", "0,0,2e-320", 90.0},
                                        std::tuple{"1e308,1e308,0", "0,1,0", 45.0}, std::tuple{"1e-300,0,0", "-1e300,0,0", 180.0}}) {
    SCOPED_TRACE(std::string(from) + " -> " + to);
    const Outcome run = runRotlab({"align", "--from-vector", from, "--to-vector", to, "--to", "axis-angle"});
    EXPECT_EQ(run.exit_code, 0) << run.err;
    for (const char* bad : {"nan", "inf"}) EXPECT_EQ(run.out.find(bad), std::string::npos) << run.out;
    // Echoed as given: neither rounded to zeros nor written out in hundreds of digits.
    const std::string echo = run.out.substr(0, run.out.find('\n'));
    EXPECT_EQ(echo.find("0.000000, 0.000000, 0.000000"), std::string::npos) << echo;
    EXPECT_EQ(echo.find("0000000000"), std::string::npos) << echo;
    const std::string check = run.out.substr(run.out.find("check:"), run.out.find('\n', run.out.find("check:")) - run.out.find("check:"));
    // R from/|from| = to/|to|: the two triples of the check line are the same unit vector.
    const std::size_t first = check.find('('), second = check.find('(', first + 1);
    EXPECT_EQ(check.substr(first, check.find(')', first) - first), check.substr(second, check.find(')', second) - second)) << check;
    EXPECT_NE(check.find("1.000000"), std::string::npos) << check;
    EXPECT_NEAR(alignJson(from, to)["axis_angle"]["angle"].get<double>(), angle, 1e-12);
  }
}

TEST(Align, ZeroOrNonFiniteVectorsAreRefused) {
  for (const auto& [from, to] : {std::pair{"0,0,0", "1,0,0"}, std::pair{"1,0,0", "0,0,0"}, std::pair{"1,nan,0", "1,0,0"},
                                 std::pair{"1,0", "1,0,0"}}) {
    const Outcome run = runRotlab({"align", "--from-vector", from, "--to-vector", to});
    EXPECT_EQ(run.exit_code, 2) << from << " " << to;
    EXPECT_EQ(run.err.rfind("rotlab: error: ", 0), 0u) << run.err;
  }
}

// ---- random -----------------------------------------------------------------------------------

TEST(Random, ReproducibleForASeed) {
  const Outcome a = runRotlab({"random", "--seed", "12345", "--count", "50"});
  const Outcome b = runRotlab({"random", "--seed", "12345", "--count", "50"});
  const Outcome c = runRotlab({"random", "--seed", "12346", "--count", "50"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out, c.out);
  const auto rows = lines(a.out);
  ASSERT_EQ(rows.size(), 50u);
  for (const auto& row : rows) {
    ASSERT_EQ(row.rfind("quat ", 0), 0u) << row;
    L w = 0, x = 0, y = 0, z = 0;
    ASSERT_EQ(std::sscanf(row.c_str(), "quat %Lf,%Lf,%Lf,%Lf", &w, &x, &y, &z), 4) << row;
    EXPECT_NEAR(static_cast<double>(w * w + x * x + y * y + z * z), 1.0, 1e-15);
    EXPECT_GE(w, 0) << row;
  }
  // The text lines read back through --batch, and the first of 50 is the first of 3.
  const Outcome batch = runRotlab({"convert", "--batch", "-", "--to", "quat"}, a.out);
  EXPECT_EQ(batch.exit_code, 0) << batch.err;
  EXPECT_EQ(lines(batch.out).size(), 50u);
  EXPECT_EQ(lines(runRotlab({"random", "--seed", "12345", "--count", "3"}).out)[0], rows[0]);
}

TEST(Random, JsonLines) {
  const Outcome run = runRotlab({"random", "--seed", "7", "--count", "4", "--json", "--to", "matrix"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto rows = lines(run.out);
  ASSERT_EQ(rows.size(), 4u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto json = parseJson(rows[i]);
    EXPECT_EQ(json["index"].get<std::size_t>(), i + 1);
    const M3 r = jsonMatrix(json["matrix"]);
    EXPECT_LT(orthogonalityErrorMax(r), 1e-14L);
    EXPECT_NEAR(static_cast<double>(det(r)), 1.0, 1e-14);
  }
  for (const auto& bad : std::vector<std::vector<std::string>>{
           {"random", "--seed", "1", "--count", "0"}, {"random", "--seed", "x", "--count", "2"}, {"random", "--count", "2"}}) {
    EXPECT_EQ(runRotlab(bad).exit_code, 2) << bad[2];
  }
}

// Found in review: CLI11 alone read "--seed -1" as 2^64 - 1 and saturated 2^64 to it, so two
// typos silently gave the same rotations as the largest seed. Both are bad input now; the
// largest seed itself is fine. The same check guards `exercise new` and `exercise sheet`.
TEST(Random, SeedOutsideTheUnsigned64BitRangeIsRefused) {
  const std::string largest = "18446744073709551615";  // 2^64 - 1
  const Outcome ok = runRotlab({"random", "--seed", largest, "--count", "1"});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  for (const std::string seed : {"-1", "18446744073709551616", "99999999999999999999999", "+5", "1e3", ""}) {
    SCOPED_TRACE("--seed '" + seed + "'");
    const Outcome run = runRotlab({"random", "--seed", seed, "--count", "1"});
    EXPECT_EQ(run.exit_code, 2) << run.out;
    EXPECT_TRUE(run.out.empty()) << run.out;
    EXPECT_NE(run.err.find("seed"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("18446744073709551615"), std::string::npos) << "names the range: " << run.err;
  }
}

// Every integer option is read by one rule: a whole number in the option's range (a leading +
// allowed), the value named as it was written, never a saturated 9223372036854775807. The
// ranges are those the --help pages state.
TEST(IntegerOptions, AreWholeNumbersInTheirRangeNamedAsWritten) {
  struct Case {
    std::vector<std::string> args;
    std::string option, range, value;
  };
  const std::vector<Case> cases = {
      {{"convert", "--batch", "-", "--threads", "abc"}, "--threads", "from 1 to 256", "abc"},
      {{"convert", "--batch", "-", "--threads", "0"}, "--threads", "from 1 to 256", "0"},
      {{"convert", "--batch", "-", "--threads", "2.5"}, "--threads", "from 1 to 256", "2.5"},
      {{"random", "--seed", "1", "--count", "1e20"}, "--count", "from 1 to 100000000", "1e20"},
      {{"random", "--seed", "1", "--count", "99999999999999999999"}, "--count", "from 1 to 100000000", "99999999999999999999"},
      {{"random", "--seed", "1", "--count", "0"}, "--count", "from 1 to 100000000", "0"},
      {{"random", "--seed", "1", "--count", "-5"}, "--count", "from 1 to 100000000", "-5"},
      {{"convert", "--quat", "1,0,0,0", "--precision", "99"}, "--precision", "from 0 to 17", "99"},
      // One sign at most: "+-0" is no number, although 0 is in the range.
      {{"convert", "--quat", "1,0,0,0", "--precision", "+-0"}, "--precision", "from 0 to 17", "+-0"},
      {{"convert", "--quat", "1,0,0,0", "--precision", "+"}, "--precision", "from 0 to 17", "+"},
      {{"identify", "--angles", "1,2,3", "--rotation", "identity", "--closest", "x"}, "--closest", "from 1 to 192", "x"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.option + " " + c.value);
    const Outcome run = runRotlab(c.args, "identity\n");
    EXPECT_EQ(run.exit_code, 2) << run.err;
    EXPECT_TRUE(run.out.empty()) << run.out;
    EXPECT_NE(run.err.find(c.option + ": must be a whole number " + c.range + ", got '" + c.value + "'"), std::string::npos) << run.err;
    EXPECT_EQ(run.err.find("9223372036854775807"), std::string::npos) << run.err;
    EXPECT_EQ(run.err.find("Value"), std::string::npos) << "not CLI11's wording: " << run.err;
  }
  // The ends of the ranges are accepted, and a leading +.
  EXPECT_EQ(runRotlab({"convert", "--batch", "-", "--threads", "256"}, "identity\n").exit_code, 0);
  EXPECT_EQ(runRotlab({"convert", "--batch", "-", "--threads", "+2"}, "identity\n").exit_code, 0);
  // --help states each range.
  for (const auto& [command, option, range] : std::vector<std::array<std::string, 3>>{
           {"convert", "--threads", "[1 - 256]"}, {"convert", "--precision", "[0 - 17]"},
           {"random", "--count", "[1 - 100000000]"}, {"identify", "--closest", "[1 - 192]"}}) {
    const Outcome help = runRotlab({command, "--help"});
    const std::size_t at = help.out.find(option);
    ASSERT_NE(at, std::string::npos) << command << " --help: " << help.out;
    EXPECT_NE(help.out.substr(at, help.out.find('\n', at) - at).find(range), std::string::npos)
        << command << " " << option << ": " << help.out.substr(at, 80);
  }
  EXPECT_EQ(runRotlab({"random", "--seed", "1", "--count", "1"}).exit_code, 0);
  EXPECT_EQ(runRotlab({"convert", "--quat", "1,0,0,0", "--precision", "0"}).exit_code, 0);
}

// ---- gui / render hand-over -----------------------------------------------------------------

TEST(HandOver, MissingGuiIsAClearError) {
  TempDir dir;
  const std::string rotlab = dir.path() + "/rotlab";
  std::filesystem::copy_file(ROTLAB_EXE, rotlab);
  for (const std::string verb : {"gui", "render"}) {
    const Outcome run = runRotlab({verb, "--help"}, "", rotlab);
    EXPECT_EQ(run.exit_code, 2) << verb;
    EXPECT_NE(run.err.find("rotlab-gui"), std::string::npos) << run.err;
  }
}

TEST(HandOver, ArgumentsArePassedOn) {
  TempDir dir;
  const std::string rotlab = dir.path() + "/rotlab";
  std::filesystem::copy_file(ROTLAB_EXE, rotlab);
  // A stand-in rotlab-gui that prints its arguments one per line.
  const std::string gui = dir.file("rotlab-gui", "#!/bin/sh\nfor a in \"$@\"; do echo \"$a\"; done\nexit 3\n");
  ::chmod(gui.c_str(), 0755);
  const Outcome render = runRotlab({"render", "--out", "a b.png", "--size", "10"}, "", rotlab);
  EXPECT_EQ(render.exit_code, 3) << "the GUI's exit status comes back: " << render.err;
  EXPECT_EQ(lines(render.out), (std::vector<std::string>{"--render", "--out", "a b.png", "--size", "10"}));
  const Outcome open = runRotlab({"gui", "--rotation", "axis-angle 1,1,1 80"}, "", rotlab);
  EXPECT_EQ(lines(open.out), (std::vector<std::string>{"--rotation", "axis-angle 1,1,1 80"}));
}

// ---- help and version -----------------------------------------------------------------------

TEST(Help, VersionAndExamples) {
  const Outcome version = runRotlab({"--version"});
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.out.find("rotlab " ROTLAB_VERSION), std::string::npos) << version.out;

  const Outcome help = runRotlab({"--help"});
  EXPECT_EQ(help.exit_code, 0);
  for (const char* text : {"convert", "slerp", "align", "compose", "random", "gui", "render",
                           "rotlab convert --axis-angle 1,1,1,80 --to euler:all", "Exit status"}) {
    EXPECT_NE(help.out.find(text), std::string::npos) << text;
  }
  const Outcome convert = runRotlab({"convert", "--help"});
  EXPECT_EQ(convert.exit_code, 0);
  for (const char* text : {"Blank lines and lines starting with # are", "euler:all", "--orthonormalize", "--batch",
                           "the lecture's exercise", "exit status"}) {
    EXPECT_NE(convert.out.find(text), std::string::npos) << text;
  }
  for (const char* sub : {"align", "compose", "random"}) {
    const Outcome r = runRotlab({sub, "--help"});
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_NE(r.out.find("Examples"), std::string::npos) << sub;
  }
  const Outcome none = runRotlab({});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("convert"), std::string::npos);
}

}  // namespace
}  // namespace rotlab_cli_test
