// The code snippets of every tool, read back the way each tool reads them. The test knows
// each tool only from its documentation (quaternion order, Euler formula, matrix layout,
// world axes), written here independently of the library's table, and rebuilds the rotation
// with Eigen from the snippet's numbers.
#include <rotlab/tools/conventions.hpp>

#include <rotlab/random.hpp>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace {

using rotlab::Rotation;
using rotlab::tools::Frame;
using rotlab::tools::Tool;
using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr double kDeg = std::numbers::pi / 180.0;

// The numbers of a snippet's code lines in order: comment and #include/import lines are
// skipped, trailing comments cut, and digits inside identifiers (Vector3d, deg2rad, tf2) are
// not numbers.
std::vector<double> codeNumbers(const std::string& snippet) {
  std::vector<double> numbers;
  std::istringstream lines(snippet);
  std::string line;
  while (std::getline(lines, line)) {
    const std::size_t first = line.find_first_not_of(' ');
    if (first == std::string::npos) continue;
    const std::string head = line.substr(first);
    if (head.rfind("//", 0) == 0 || head.rfind("#", 0) == 0 || head.rfind("%", 0) == 0 ||
        head.rfind("import", 0) == 0 || head.rfind("from ", 0) == 0)
      continue;
    for (const char* marker : {"//", "  %", "  #"})
      if (const std::size_t cut = line.find(marker); cut != std::string::npos) line.erase(cut);
    for (std::size_t i = 0; i < line.size();) {
      const char c = line[i];
      const bool starts = std::isdigit(static_cast<unsigned char>(c)) ||
                          ((c == '-' || c == '.') && i + 1 < line.size() &&
                           (std::isdigit(static_cast<unsigned char>(line[i + 1])) || line[i + 1] == '.'));
      const bool in_identifier =
          i > 0 && (std::isalnum(static_cast<unsigned char>(line[i - 1])) || line[i - 1] == '_');
      if (!starts || in_identifier) {
        ++i;
        continue;
      }
      std::size_t used = 0;
      numbers.push_back(std::stod(line.substr(i), &used));
      i += used;
      if (i < line.size() && line[i] == 'f') ++i;  // C# float suffix
    }
  }
  return numbers;
}

Quaterniond toEigen(const rotlab::Quaternion& q) { return Quaterniond(q.w, q.x, q.y, q.z); }
Matrix3d Rx(double a) { return AngleAxisd(a, Vector3d::UnitX()).toRotationMatrix(); }
Matrix3d Ry(double a) { return AngleAxisd(a, Vector3d::UnitY()).toRotationMatrix(); }
Matrix3d Rz(double a) { return AngleAxisd(a, Vector3d::UnitZ()).toRotationMatrix(); }

Matrix3d rowsOf(const std::vector<double>& v, std::size_t at) {
  Matrix3d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = v[at + static_cast<std::size_t>(3 * r + c)];
  return m;
}
Matrix3d columnsOf(const std::vector<double>& v, std::size_t at) { return rowsOf(v, at).transpose(); }

// What each tool makes of the snippet's numbers, from its documentation.
struct ReadBack {
  Matrix3d from_quaternion, from_euler, from_matrix;
};

ReadBack readBack(Tool tool, const std::vector<double>& x) {
  const auto wxyz = [&](std::size_t i) { return Quaterniond(x[i], x[i + 1], x[i + 2], x[i + 3]).toRotationMatrix(); };
  const auto xyzw = [&](std::size_t i) { return Quaterniond(x[i + 3], x[i], x[i + 1], x[i + 2]).toRotationMatrix(); };
  ReadBack r;
  switch (tool) {
    case Tool::Scipy:  // from_quat [x,y,z,w]; from_euler('ZYX', degrees): intrinsic; from_matrix rows
      r = {xyzw(0), Rz(x[4] * kDeg) * Ry(x[5] * kDeg) * Rx(x[6] * kDeg), rowsOf(x, 7)};
      EXPECT_EQ(x.size(), 16u);
      break;
    case Tool::Matlab:  // quaternion(w,x,y,z); eul2quat(deg2rad([z y x]), 'ZYX'); rows
      r = {wxyz(0), Rz(x[4] * kDeg) * Ry(x[5] * kDeg) * Rx(x[6] * kDeg), rowsOf(x, 7)};
      EXPECT_EQ(x.size(), 16u);
      break;
    case Tool::Eigen:  // Quaterniond(w,x,y,z); AngleAxis Z * Y * X (radians); << row by row
      r = {wxyz(0), Rz(x[4]) * Ry(x[5]) * Rx(x[6]), rowsOf(x, 7)};
      EXPECT_EQ(x.size(), 16u);
      break;
    case Tool::Glm:  // dquat(w,x,y,z); dquat(dvec3(x,y,z)) = Rz(z) Ry(y) Rx(x) (quaternion.inl); columns
      r = {wxyz(0), Rz(x[6]) * Ry(x[5]) * Rx(x[4]), columnsOf(x, 7)};
      EXPECT_EQ(x.size(), 16u);
      break;
    case Tool::Threejs: {  // Quaternion(x,y,z,w); Euler 'XYZ' = Rx Ry Rz (Matrix4.makeRotationFromEuler); set(rows of 4x4)
      Matrix3d m;
      for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) m(row, col) = x[7 + static_cast<std::size_t>(4 * row + col)];
      r = {xyzw(0), Rx(x[4]) * Ry(x[5]) * Rz(x[6]), m};
      EXPECT_EQ(x.size(), 23u);
      break;
    }
    case Tool::Unity: {  // Quaternion(x,y,z,w); Euler(x,y,z) degrees: z, then x, then y (Quaternion.Euler docs); SetRow(i, ...)
      Matrix3d m;
      for (int row = 0; row < 3; ++row) {
        EXPECT_EQ(x[7 + static_cast<std::size_t>(5 * row)], row);  // the row index
        for (int col = 0; col < 3; ++col) m(row, col) = x[8 + static_cast<std::size_t>(5 * row + col)];
      }
      r = {xyzw(0), Ry(x[5] * kDeg) * Rx(x[4] * kDeg) * Rz(x[6] * kDeg), m};
      EXPECT_EQ(x.size(), 22u);
      break;
    }
    case Tool::Godot:  // Quaternion(x,y,z,w); from_euler(Vector3(x,y,z)) YXZ = Ry Rx Rz (Basis::from_euler); Basis(columns)
      r = {xyzw(0), Ry(x[5]) * Rx(x[4]) * Rz(x[6]), columnsOf(x, 7)};
      EXPECT_EQ(x.size(), 16u);
      break;
    case Tool::Blender:  // Quaternion((w,x,y,z)); Euler((x,y,z), 'XYZ') = Rz Ry Rx (mathutils); Matrix(rows)
      r = {wxyz(0), Rz(x[6]) * Ry(x[5]) * Rx(x[4]), rowsOf(x, 7)};
      EXPECT_EQ(x.size(), 16u);
      break;
    case Tool::Ros:  // tf2::Quaternion(x,y,z,w); setRPY(roll, pitch, yaw) = Rz(yaw) Ry(pitch) Rx(roll); Matrix3x3(rows)
      r = {xyzw(0), Rz(x[6]) * Ry(x[5]) * Rx(x[4]), rowsOf(x, 7)};
      EXPECT_EQ(x.size(), 16u);
      break;
  }
  return r;
}

// The tool's world from its documentation: the tool's coordinates of the aircraft's nose
// (forward), left wing and fin (up), so that native = P rotlab with P's columns these three.
Matrix3d nativeFromRotlab(Tool tool) {
  Vector3d forward = Vector3d::UnitX(), left = Vector3d::UnitY(), up = Vector3d::UnitZ();
  switch (tool) {
    case Tool::Threejs: forward = {0, 0, 1}; left = {1, 0, 0}; up = {0, 1, 0}; break;   // glTF: +Z front, -X right
    case Tool::Unity: forward = {0, 0, 1}; left = {-1, 0, 0}; up = {0, 1, 0}; break;    // Vector3.forward/right/up
    case Tool::Godot: forward = {0, 0, -1}; left = {-1, 0, 0}; up = {0, 1, 0}; break;   // Vector3.FORWARD = -Z
    case Tool::Blender: forward = {0, -1, 0}; left = {1, 0, 0}; up = {0, 0, 1}; break;  // front view looks along +Y
    default: break;                                                                     // no world, or REP 103
  }
  Matrix3d p;
  p.col(0) = forward;
  p.col(1) = left;
  p.col(2) = up;
  return p;
}

double angleBetween(const Matrix3d& a, const Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

std::vector<Rotation> cases() {
  std::vector<Rotation> rotations = {
      Rotation::identity(),
      Rotation::fromAxisAngle({1, 1, 1}, 80 * kDeg),
      Rotation::fromAxisAngle({0, 0, 1}, std::numbers::pi),
      Rotation::fromAxisAngle({1, -2, 0.5}, std::numbers::pi - 1e-9),
  };
  // At and next to gimbal lock of every default sequence used.
  for (const char* name : {"ZYX", "xyz", "XYZ", "zxy", "YXZ"}) {
    const auto seq = rotlab::EulerSequence::parse(name);
    for (double middle : {90 * kDeg, -90 * kDeg, 90 * kDeg - 1e-10, 90 * kDeg + 3e-8, -90 * kDeg + 1e-6})
      rotations.push_back(Rotation::fromEuler(seq, {0.7, middle, -0.3}));
  }
  rotlab::RandomRotations random(20261216);
  for (int i = 0; i < 300; ++i) rotations.push_back(Rotation::fromQuaternion(random.next()));
  return rotations;
}

TEST(Snippets, EveryToolReadsBackTheRotationInBothFrames) {
  const auto rotations = cases();
  for (Tool tool : rotlab::tools::allTools()) {
    for (Frame frame : {Frame::Same, Frame::Native}) {
      const Matrix3d p = frame == Frame::Same ? Matrix3d::Identity() : nativeFromRotlab(tool);
      for (const Rotation& rotation : rotations) {
        const Matrix3d r = toEigen(rotation.quaternion()).toRotationMatrix();
        const Matrix3d expected = p * r * p.transpose();
        const std::string code = rotlab::tools::snippet(rotation, tool, frame);
        const ReadBack back = readBack(tool, codeNumbers(code));
        SCOPED_TRACE(rotlab::tools::keyword(tool) + " " + rotlab::tools::keyword(frame) + "\n" + code);
        EXPECT_LT(angleBetween(back.from_quaternion, expected), 1e-12);
        EXPECT_LT(angleBetween(back.from_euler, expected), 1e-12);
        EXPECT_LT((back.from_matrix - expected).cwiseAbs().maxCoeff(), 1e-15);
        if (testing::Test::HasFailure()) return;
      }
    }
  }
}

TEST(Snippets, NativeFramesKeepTheAircraftsTurn) {
  // The nose turned in rotlab, carried into the tool's world, is the tool's forward turned by
  // the tool's rotation.
  const Rotation rotation = Rotation::fromAxisAngle({0.3, -1, 2}, 1.1);
  for (Tool tool : rotlab::tools::allTools()) {
    const Matrix3d p = nativeFromRotlab(tool);
    const Rotation native = rotlab::tools::inToolFrame(rotation, tool, Frame::Native);
    const Matrix3d r_native = toEigen(native.quaternion()).toRotationMatrix();
    const rotlab::Vec3 nose = rotation.apply({1, 0, 0});
    const Vector3d nose_native = p * Vector3d(nose.x, nose.y, nose.z);
    EXPECT_LT((r_native * p.col(0) - nose_native).norm(), 1e-15) << rotlab::tools::keyword(tool);
    // Handedness as documented: Unity alone is left-handed.
    EXPECT_EQ(p.determinant() < 0, rotlab::tools::convention(tool).left_handed) << rotlab::tools::keyword(tool);
  }
}

TEST(Snippets, EachStartsWithItsConventionAndNamesTheContractVariables) {
  const Rotation rotation = Rotation::fromAxisAngle({1, 1, 1}, 80 * kDeg);
  const auto code = [&](Tool t) { return rotlab::tools::snippet(rotation, t); };
  EXPECT_EQ(code(Tool::Scipy).rfind("from scipy.spatial.transform import Rotation\n# SciPy:", 0), 0u);
  EXPECT_NE(code(Tool::Scipy).find("\nr = Rotation.from_quat(["), std::string::npos);
  EXPECT_EQ(code(Tool::Eigen).rfind("#include <Eigen/Geometry>\n// Eigen:", 0), 0u);
  EXPECT_NE(code(Tool::Eigen).find("\nEigen::Quaterniond q("), std::string::npos);
  EXPECT_EQ(code(Tool::Glm).rfind("#include <glm/", 0), 0u);
  EXPECT_NE(code(Tool::Glm).find("\nglm::dquat q("), std::string::npos);
  EXPECT_EQ(code(Tool::Threejs).rfind("import * as THREE from 'three';\n// three.js:", 0), 0u);
  EXPECT_NE(code(Tool::Threejs).find("\nconst q = new THREE.Quaternion("), std::string::npos);
  for (Tool t : rotlab::tools::allTools()) {
    const std::string c = code(t);
    EXPECT_EQ(c.find("nan"), std::string::npos) << c;
    EXPECT_EQ(c.back(), '\n');
  }
}

TEST(Snippets, ToolAndFrameWords) {
  for (Tool t : rotlab::tools::allTools()) {
    EXPECT_EQ(rotlab::tools::parseTool(rotlab::tools::keyword(t)), t);
    std::string upper = rotlab::tools::keyword(t);
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    EXPECT_EQ(rotlab::tools::parseTool(upper), t);
  }
  EXPECT_EQ(rotlab::tools::parseToolList("all").size(), 9u);
  EXPECT_EQ(rotlab::tools::parseToolList("scipy, eigen").size(), 2u);
  EXPECT_THROW(rotlab::tools::parseToolList("scipy,scipy"), rotlab::InputError);
  EXPECT_THROW(rotlab::tools::parseToolList("scipy,"), rotlab::InputError);
  EXPECT_THROW(rotlab::tools::parseTool("maya"), rotlab::InputError);
  try {
    rotlab::tools::parseTool("maya");
  } catch (const rotlab::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'maya'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("blender"), std::string::npos);
  }
  EXPECT_EQ(rotlab::tools::parseFrame("Native"), Frame::Native);
  EXPECT_THROW(rotlab::tools::parseFrame("world"), rotlab::InputError);
}

}  // namespace
