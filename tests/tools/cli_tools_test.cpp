// `rotlab convert --to code:...` and `rotlab identify` as a user runs them; numbers checked
// against Eigen, messages for bad input.
#include "run_rotlab.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <numbers>

namespace {

using rotlab_cli_test::runRotlab;

TEST(CodeOutput, JsonHasOneSnippetPerToolInTheOrderAsked) {
  const auto r = runRotlab({"convert", "--axis-angle", "1,1,1,80", "--to", "code:glm,scipy", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = rotlab_cli_test::parseJson(r.out);
  ASSERT_TRUE(json.contains("code"));
  EXPECT_EQ(json["code"].size(), 2u);
  EXPECT_LT(r.out.find("\"glm\""), r.out.find("\"scipy\""));  // in the order asked
  EXPECT_NE(json["code"]["scipy"].get<std::string>().find("r = Rotation.from_quat(["), std::string::npos);
  EXPECT_FALSE(json.contains("matrix"));  // only what --to asked for
}

TEST(CodeOutput, AllToolsReadableWithHeadingsAndNoOtherOutput) {
  const auto r = runRotlab({"convert", "--quat", "1,0,0,0", "--to", "code:all"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"SciPy", "MATLAB", "Eigen", "GLM", "three.js", "Unity", "Godot", "Blender", "ROS"})
    EXPECT_NE(r.out.find(std::string("--- ") + name + " (code:"), std::string::npos) << name;
  EXPECT_FALSE(rotlab_cli_test::mentionsNonFinite(r.out));
}

TEST(CodeOutput, NativeFrameMovesTheNumbersSameKeepsThem) {
  // 90 deg about rotlab's z (yaw left): in three.js's world (y up) that is 90 deg about +y.
  const auto same = runRotlab({"convert", "--axis-angle", "0,0,1,90", "--to", "code:threejs", "--json"});
  const auto native =
      runRotlab({"convert", "--axis-angle", "0,0,1,90", "--to", "code:threejs", "--frame", "native", "--json"});
  ASSERT_EQ(native.exit_code, 0) << native.err;
  const std::string s = rotlab_cli_test::parseJson(same.out)["code"]["threejs"];
  const std::string n = rotlab_cli_test::parseJson(native.out)["code"]["threejs"];
  const double s45 = std::sin(std::numbers::pi / 4), c45 = std::cos(std::numbers::pi / 4);
  char expected_same[128], expected_native[128];
  std::snprintf(expected_same, sizeof expected_same, "new THREE.Quaternion(0, 0, %.16g, %.16g)", s45, c45);
  std::snprintf(expected_native, sizeof expected_native, "new THREE.Quaternion(0, %.16g, 0, %.16g)", s45, c45);
  EXPECT_NE(s.find(expected_same), std::string::npos) << s;
  EXPECT_NE(n.find(expected_native), std::string::npos) << n;
}

TEST(CodeOutput, BadToolOrFrameIsNamed) {
  const auto tool = runRotlab({"convert", "--quat", "1,0,0,0", "--to", "code:maya"});
  EXPECT_EQ(tool.exit_code, 2);
  EXPECT_NE(tool.err.find("'maya'"), std::string::npos) << tool.err;
  const auto frame = runRotlab({"convert", "--quat", "1,0,0,0", "--to", "code:glm", "--frame", "world"});
  EXPECT_EQ(frame.exit_code, 2);
  EXPECT_NE(frame.err.find("'world'"), std::string::npos) << frame.err;
}

TEST(Identify, FindsTheReadingOfAPairMadeWithEigen) {
  // Angles (10, 20, 30) deg read as extrinsic zyx passive: R = (Rx(30) Ry(20) Rz(10))^T.
  const double d = std::numbers::pi / 180;
  const Eigen::Matrix3d m = (Eigen::AngleAxisd(30 * d, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(20 * d, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(10 * d, Eigen::Vector3d::UnitZ()))
                                .toRotationMatrix()
                                .transpose();
  std::string rows;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rows += (rows.empty() ? "" : ",") + std::to_string(m(r, c));
  const auto out = runRotlab({"identify", "--angles", "10,20,30", "--matrix", rows, "--json"});
  ASSERT_EQ(out.exit_code, 0) << out.err;
  const auto json = rotlab_cli_test::parseJson(out.out);
  ASSERT_FALSE(json["matches"].empty());
  bool found = false;
  for (const auto& reading : json["matches"])
    found = found || (reading["sequence"] == "zyx" && reading["direction"] == "passive" && reading["unit"] == "deg" &&
                      reading["order"] == "written");
  EXPECT_TRUE(found) << out.out;
}

TEST(Identify, NoReadingListsTheClosestAndExitsZero) {
  const auto out = runRotlab({"identify", "--angles", "1,2,3", "--rotation", "axis-angle 1,1,1 80"});
  EXPECT_EQ(out.exit_code, 0) << out.err;
  EXPECT_NE(out.out.find("No reading"), std::string::npos) << out.out;
  EXPECT_EQ(rotlab_cli_test::lines(out.out).size(), 6u) << out.out;  // the sentence and 5 readings
}

TEST(Identify, BadInputIsNamed) {
  EXPECT_EQ(runRotlab({"identify", "--angles", "1,2", "--rotation", "identity"}).exit_code, 2);
  EXPECT_EQ(runRotlab({"identify", "--angles", "1,2,3"}).exit_code, 2);
  const auto mirror = runRotlab({"identify", "--angles", "1,2,3", "--matrix", "1,0,0,0,1,0,0,0,-1"});
  EXPECT_EQ(mirror.exit_code, 2);
  EXPECT_NE(mirror.err.find("not a rotation"), std::string::npos) << mirror.err;
  // Two targets are one too many, said as such.
  const auto both = runRotlab({"identify", "--angles", "1,2,3", "--rotation", "identity", "--matrix", "1,0,0,0,1,0,0,0,1"});
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_TRUE(both.out.empty()) << both.out;
  EXPECT_NE(both.err.find("exactly one"), std::string::npos) << both.err;
  EXPECT_NE(both.err.find("--rotation and --matrix"), std::string::npos) << both.err;
  const auto neither = runRotlab({"identify", "--angles", "1,2,3"});
  EXPECT_NE(neither.err.find("needs the rotation"), std::string::npos) << neither.err;
  const auto nan = runRotlab({"identify", "--angles", "nan,2,3", "--rotation", "identity"});
  EXPECT_EQ(nan.exit_code, 2);
  EXPECT_FALSE(rotlab_cli_test::mentionsNonFinite(nan.out));
}

}  // namespace
