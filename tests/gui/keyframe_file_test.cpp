// Keyframe JSON files: exact round trip, and every malformed file refused with a message that
// names the problem.
#include "keyframe_file.hpp"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

namespace rotlab::ui {
namespace {

std::string messageOf(const std::string& json) {
  try {
    parseKeyframeJson(json);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(KeyframeFile, RoundTripIsExact) {
  KeyframeSet set;
  set.keys = {Rotation::identity(), Rotation::fromAxisAngle(Vec3(1, 2, 3), 2.5),
              Rotation::fromQuaternion(Quaternion::fromWxyz(0.1, -0.7, 0.3, 0.2))};
  set.sequence = EulerSequence::parse("xzy");
  set.method = InterpolationMethod::Squad;
  const KeyframeSet back = parseKeyframeJson(keyframeJson(set));
  ASSERT_EQ(back.keys.size(), 3u);
  // 17 significant digits print each component exactly; normalizing again on reading may move
  // the last bit, nothing more.
  for (std::size_t i = 0; i < 3; ++i) EXPECT_LE(maxAbsDifference(back.keys[i].quaternion(), set.keys[i].quaternion()), 4e-16);
  EXPECT_EQ(back.sequence, set.sequence);
  EXPECT_EQ(back.method, set.method);
}

TEST(KeyframeFile, AcceptsTextForms) {
  const KeyframeSet set = parseKeyframeJson(
      R"({"keyframes": [{"rotation": "axis-angle 0,0,1 90"}, {"quat": [0, 1, 0, 0]}]})");
  ASSERT_EQ(set.keys.size(), 2u);
  const Vec3 v = set.keys[0].apply(Vec3(1, 0, 0));
  EXPECT_NEAR(v.y, 1.0, 1e-15);
  EXPECT_NEAR(set.keys[1].angleRad(), kPi, 1e-15);
  EXPECT_FALSE(set.sequence.has_value());
}

TEST(KeyframeFile, MalformedFilesAreRefusedWithAReason) {
  EXPECT_NE(messageOf("{").find("not valid JSON"), std::string::npos);
  EXPECT_NE(messageOf("[]").find("object"), std::string::npos);
  EXPECT_NE(messageOf("{}").find("keyframes"), std::string::npos);
  EXPECT_NE(messageOf(R"({"keyframes": [{"quat": [1, 0, 0]}]})").find("keyframe 1"), std::string::npos);
  EXPECT_NE(messageOf(R"({"keyframes": [{"quat": [1,0,0,0]}, {"quat": [0, 0, 0, 0]}]})").find("keyframe 2"),
            std::string::npos);
  EXPECT_NE(messageOf(R"({"keyframes": [{"quat": [1, "a", 0, 0]}]})").find("not a number"), std::string::npos);
  EXPECT_NE(messageOf(R"({"keyframes": [{"rotation": "axis-angle 0,0,0 5"}]})").find("keyframe 1"),
            std::string::npos);
  EXPECT_NE(messageOf(R"({"keyframes": [{"angle": 5}]})").find("needs"), std::string::npos);
  EXPECT_NE(messageOf(R"({"keyframes": [], "method": "cubic"})").find("cubic"), std::string::npos);
  EXPECT_NE(messageOf(R"({"keyframes": [], "sequence": "ABC"})"), "(accepted)");
  EXPECT_NE(messageOf(R"({"format": "other", "keyframes": []})").find("format"), std::string::npos);
  EXPECT_NE(messageOf(R"({"version": 7, "keyframes": []})").find("version"), std::string::npos);
  // Found by fuzzing: a number beyond the double range escaped as nlohmann's out_of_range
  // (std::terminate), and 2^32 + 1 wrapped to version 1.
  EXPECT_NE(messageOf(R"({"keyframes": [{"quat": [1, 0, 0, 1e400]}]})").find("not valid JSON"), std::string::npos);
  EXPECT_NE(messageOf(R"({"version": 4294967297, "keyframes": []})").find("version"), std::string::npos);
}

TEST(KeyframeFile, SaveIsAtomicAndLoadNamesTheFile) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString path = dir.filePath("keys.json");
  KeyframeSet set;
  set.keys = {Rotation::fromAxisAngle(Vec3(0, 1, 0), 1.0)};
  saveKeyframeFile(path, set);
  EXPECT_LE(maxAbsDifference(loadKeyframeFile(path).keys.front().quaternion(), set.keys.front().quaternion()), 4e-16);
  // Only the target is left in the folder (no temporary files).
  EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 1);
  // Unwritable target: refused, with the path in the message.
  EXPECT_THROW(saveKeyframeFile(dir.filePath("missing/dir/keys.json"), set), std::runtime_error);
  try {
    loadKeyframeFile(dir.filePath("nope.json"));
    FAIL() << "a missing file was accepted";
  } catch (const IoError& e) {  // the system's refusal; a malformed file below is InputError
    EXPECT_NE(std::string(e.what()).find("nope.json"), std::string::npos);
  }
  QFile bad(dir.filePath("bad.json"));
  ASSERT_TRUE(bad.open(QIODevice::WriteOnly));
  bad.write("{\"keyframes\": 3}");
  bad.close();
  EXPECT_THROW(loadKeyframeFile(bad.fileName()), InputError);
}

}  // namespace
}  // namespace rotlab::ui
