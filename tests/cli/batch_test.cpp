// rotlab convert --batch: one JSON line per input line, bad lines reported in place.
#include "run_rotlab.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rotlab_cli_test {
namespace {

const std::string kMixed =
    "# rotations for the batch test\n"          // 1 skipped
    "axis-angle 0,0,1 90\n"                     // 2
    "quat 1,2,3\n"                              // 3 bad: three numbers
    "\n"                                        // 4 skipped
    "euler ZXZ 10,20,30\n"                      // 5
    "matrix 1,0,0,0,1,0,0,0,2\n"                // 6 bad: not a rotation
    "   # an indented comment\n"                // 7 skipped
    "rotvec 0,0,1.5707963267948966 rad\n";      // 8

void checkMixed(const Outcome& run) {
  EXPECT_EQ(run.exit_code, 2) << "a bad line makes the exit status 2";
  EXPECT_FALSE(mentionsNonFinite(run.out));
  const auto out = lines(run.out);
  ASSERT_EQ(out.size(), 5u) << run.out;
  const std::vector<int> expected_lines = {2, 3, 5, 6, 8};
  std::vector<nlohmann::json> results;
  for (std::size_t i = 0; i < out.size(); ++i) {
    results.push_back(parseJson(out[i]));
    EXPECT_EQ(results[i].at("line").get<int>(), expected_lines[i]) << out[i];
  }
  // Good lines: full objects, checked against matrices built here.
  EXPECT_LT(maxAbsDiff(jsonMatrix(results[0].at("matrix")), basic('z', degToRadL(90))), 1e-15L);
  EXPECT_LT(maxAbsDiff(jsonMatrix(results[2].at("matrix")), eulerMatrix("ZXZ", degToRadL(10), degToRadL(20), degToRadL(30))),
            1e-15L);
  EXPECT_LT(maxAbsDiff(jsonMatrix(results[4].at("matrix")), rodrigues({0, 0, 1}, kPiL / 2)), 1e-15L);
  for (const std::size_t good : {0u, 2u, 4u}) {
    EXPECT_FALSE(results[good].contains("error"));
    EXPECT_EQ(results[good].at("euler").size(), 24u);
    for (const char* key : {"quaternion", "axis_angle", "rotvec"}) EXPECT_TRUE(results[good].contains(key)) << key;
  }
  // Bad lines: {"line": N, "error": "..."} and nothing else.
  for (const std::size_t bad : {1u, 3u}) {
    EXPECT_EQ(results[bad].size(), 2u) << out[bad];
    ASSERT_TRUE(results[bad].contains("error"));
    EXPECT_FALSE(results[bad]["error"].get<std::string>().empty());
  }
  EXPECT_NE(results[3]["error"].get<std::string>().find("rotation"), std::string::npos) << out[3];
  EXPECT_NE(run.err.find("2 of 5"), std::string::npos) << run.err;
}

TEST(Batch, BadLinesInTheMiddleFromAFile) {
  TempDir dir;
  checkMixed(runRotlab({"convert", "--batch", dir.file("rotations.txt", kMixed)}));
}

TEST(Batch, BadLinesInTheMiddleFromStdin) { checkMixed(runRotlab({"convert", "--batch", "-"}, kMixed)); }

TEST(Batch, WindowsLineEndings) {
  std::string crlf;
  for (const char c : kMixed) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  checkMixed(runRotlab({"convert", "--batch", "-"}, crlf));
}

TEST(Batch, AllGoodLinesExitZeroAndHonourTo) {
  const Outcome run = runRotlab({"convert", "--batch", "-", "--to", "quat"}, "identity\nquat 0,0,0,-2\naxis-angle 1,0,0 -90");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(run.err.empty()) << run.err;
  const auto out = lines(run.out);
  ASSERT_EQ(out.size(), 3u);
  const L h = std::sqrt(0.5L);
  const std::vector<std::array<L, 4>> expected = {{1, 0, 0, 0}, {0, 0, 0, 1}, {h, -h, 0, 0}};
  for (std::size_t i = 0; i < 3; ++i) {
    const auto json = parseJson(out[i]);
    EXPECT_EQ(json.size(), 2u) << out[i];
    EXPECT_EQ(json["line"].get<int>(), static_cast<int>(i) + 1);
    for (int k = 0; k < 4; ++k)
      EXPECT_NEAR(json["quaternion"][k].get<double>(), static_cast<double>(expected[i][static_cast<std::size_t>(k)]), 1e-15)
          << out[i];
  }
}

TEST(Batch, ManyLinesStreamInOrder) {
  // Generated here (not by rotlab): angle i/1000 deg about z, for i = 0 .. 19999.
  constexpr int kLines = 20000;
  std::string input;
  for (int i = 0; i < kLines; ++i) input += "axis-angle 0,0,1 " + std::to_string(i / 1000.0) + "\n";
  const Outcome run = runRotlab({"convert", "--batch", "-", "--to", "axis-angle"}, input);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto out = lines(run.out);
  ASSERT_EQ(out.size(), static_cast<std::size_t>(kLines));
  for (int i = 0; i < kLines; i += 997) {
    const auto json = parseJson(out[static_cast<std::size_t>(i)]);
    EXPECT_EQ(json["line"].get<int>(), i + 1);
    EXPECT_NEAR(json["axis_angle"]["angle"].get<double>(), std::stod(std::to_string(i / 1000.0)), 1e-9);
  }
}

TEST(Batch, OrthonormalizeAppliesToMatrixLines) {
  const std::string input = "matrix 1,0.001,0,0,1,0,0,0,1\nquat 1,0,0,0\n";
  const Outcome refused = runRotlab({"convert", "--batch", "-", "--to", "matrix"}, input);
  EXPECT_EQ(refused.exit_code, 2);
  const Outcome run = runRotlab({"convert", "--batch", "-", "--to", "matrix", "--orthonormalize"}, input);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto out = lines(run.out);
  ASSERT_EQ(out.size(), 2u);
  const auto first = parseJson(out[0]);
  EXPECT_LT(orthogonalityErrorMax(jsonMatrix(first["matrix"])), 1e-14L);
  EXPECT_GT(first["orthonormalized"]["distance_frobenius"].get<double>(), 0.0);
  EXPECT_FALSE(parseJson(out[1]).contains("orthonormalized"));
}

TEST(Batch, InvalidUtf8InABadLineStillGivesValidJson) {
  const Outcome run = runRotlab({"convert", "--batch", "-"}, "quat \xff\xfe,1,2\n");
  EXPECT_EQ(run.exit_code, 2);
  const auto out = lines(run.out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(parseJson(out[0]).contains("error"));
}

// A text form is one short line; a longer line (a binary file, /dev/zero) ends the run with
// a message instead of being read into memory without end.
TEST(Batch, AnOverlongLineEndsTheRunNamingIt) {
  const std::string longest(65536 - 8, ' ');
  const Outcome run = runRotlab({"convert", "--batch", "-", "--to", "quat"},
                                "identity" + longest + "\nquat 1,0,0,0\n" + std::string(70000, '1') + "\nidentity\n");
  EXPECT_EQ(run.exit_code, 2);
  const auto out = lines(run.out);
  ASSERT_EQ(out.size(), 2u) << "the lines before the long one are converted";
  EXPECT_EQ(parseJson(out[0]).at("line").get<int>(), 1);  // exactly 65536 characters is allowed
  EXPECT_FALSE(parseJson(out[0]).contains("error"));
  EXPECT_EQ(parseJson(out[1]).at("line").get<int>(), 2);
  EXPECT_NE(run.err.find("line 3 of the batch input '-' is longer than 65536 bytes"), std::string::npos) << run.err;
  // One byte more is refused; the cap counts the \r of a CRLF line, and a last line without
  // a newline has the same limit.
  for (const std::string& input : {"identity" + longest + " \n", "identity" + longest + "\r\n", "identity" + longest + " "}) {
    const Outcome over = runRotlab({"convert", "--batch", "-"}, input);
    EXPECT_EQ(over.exit_code, 2);
    EXPECT_TRUE(over.out.empty()) << over.out.substr(0, 200);
    EXPECT_NE(over.err.find("line 1 of the batch input '-' is longer than 65536 bytes"), std::string::npos) << over.err;
  }
  const Outcome at_end = runRotlab({"convert", "--batch", "-", "--to", "quat"}, "quat 1,2\nidentity" + longest);
  EXPECT_EQ(at_end.exit_code, 2) << "line 1 is bad";
  ASSERT_EQ(lines(at_end.out).size(), 2u) << "65536 bytes without a newline at the end are one line";
  EXPECT_FALSE(parseJson(lines(at_end.out)[1]).contains("error"));
}

TEST(Batch, DevZeroIsRefusedNotReadForever) {
  const Outcome run = runRotlab({"convert", "--batch", "/dev/zero"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(run.out.empty());
  EXPECT_NE(run.err.find("line 1 of the batch input '/dev/zero' is longer than 65536 bytes"), std::string::npos) << run.err;
}

TEST(Batch, LastLineWithoutNewlineAndNulBytes) {
  // "identity" alone would convert: the NUL is part of the line, not its end.
  const Outcome run = runRotlab({"convert", "--batch", "-", "--to", "quat"}, std::string("identity\0x\nidentity", 19));
  EXPECT_EQ(run.exit_code, 2);
  const auto out = lines(run.out);
  ASSERT_EQ(out.size(), 2u) << run.out;
  EXPECT_TRUE(parseJson(out[0]).contains("error")) << out[0];
  EXPECT_EQ(parseJson(out[1]).at("line").get<int>(), 2);
  EXPECT_EQ(parseJson(out[1]).at("quaternion"), nlohmann::json::parse("[1.0, 0.0, 0.0, 0.0]"));
}

}  // namespace
}  // namespace rotlab_cli_test
