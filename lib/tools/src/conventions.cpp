// The table of tool conventions and the change of frame, see conventions.hpp.
#include <rotlab/tools/conventions.hpp>

#include <rotlab/support/text.hpp>

#include <array>
#include <cmath>

namespace rotlab::tools {

namespace {

// Signed permutations, rows = the tool's axes in rotlab's coordinates.
Mat3 rows(const std::array<double, 9>& r) { return matrixFromRows(r); }

const std::array<Convention, 9>& table() {
  static const std::array<Convention, 9> conventions = {
      Convention{"SciPy", "x, y, z, w (scalar last)", EulerSequence::parse("ZYX"),
                 "Rotation.from_euler('ZYX', [z, y, x]): no default; uppercase = intrinsic", false,
                 "none of its own (rotlab's axes)", Mat3(1.0)},
      Convention{"MATLAB", "w, x, y, z (scalar first)", EulerSequence::parse("ZYX"),
                 "eul2rotm([z y x]): default 'ZYX', intrinsic, radians", false, "none of its own (rotlab's axes)",
                 Mat3(1.0)},
      Convention{"Eigen", "w, x, y, z in the constructor; coeffs() stores x, y, z, w", EulerSequence::parse("ZYX"),
                 "AngleAxisd(z, UnitZ()) * AngleAxisd(y, UnitY()) * AngleAxisd(x, UnitX()): intrinsic", false,
                 "none of its own (rotlab's axes)", Mat3(1.0)},
      Convention{"GLM", "w, x, y, z in the constructor; stores x, y, z, w", EulerSequence::parse("xyz"),
                 "dquat(dvec3(x, y, z)) = R_z(z) R_y(y) R_x(x): extrinsic, radians", false,
                 "none of its own (rotlab's axes)", Mat3(1.0)},
      Convention{"three.js", "x, y, z, w (scalar last)", EulerSequence::parse("XYZ"),
                 "Euler(x, y, z, 'XYZ'): default, intrinsic, radians", false, "y up, z forward, x left (glTF)",
                 rows({0, 1, 0, 0, 0, 1, 1, 0, 0})},
      Convention{"Unity", "x, y, z, w (scalar last)", EulerSequence::parse("zxy"),
                 "Quaternion.Euler(x, y, z): z about z, then x about x, then y about y (fixed axes), degrees", true,
                 "y up, z forward, x right (left-handed)", rows({0, -1, 0, 0, 0, 1, 1, 0, 0})},
      Convention{"Godot", "x, y, z, w (scalar last)", EulerSequence::parse("YXZ"),
                 "Basis.from_euler(Vector3(x, y, z)): default order YXZ, intrinsic, radians", false,
                 "y up, -z forward, x right", rows({0, -1, 0, 0, 0, 1, -1, 0, 0})},
      Convention{"Blender", "w, x, y, z (scalar first)", EulerSequence::parse("xyz"),
                 "Euler((x, y, z), 'XYZ'): default, x then y then z about the fixed axes, radians", false,
                 "z up, -y forward, x left", rows({0, 1, 0, -1, 0, 0, 0, 0, 1})},
      Convention{"ROS", "x, y, z, w (scalar last)", EulerSequence::parse("xyz"),
                 "setRPY(roll, pitch, yaw): roll about x, then pitch about y, then yaw about z (fixed axes), radians",
                 false, "z up, x forward, y left (REP 103: rotlab's axes)", Mat3(1.0)},
  };
  return conventions;
}

}  // namespace

const std::vector<Tool>& allTools() {
  static const std::vector<Tool> tools = {Tool::Scipy, Tool::Matlab,  Tool::Eigen,   Tool::Glm, Tool::Threejs,
                                          Tool::Unity, Tool::Godot,   Tool::Blender, Tool::Ros};
  return tools;
}

std::string keyword(Tool tool) {
  static const std::array<const char*, 9> words = {"scipy", "matlab", "eigen",   "glm", "threejs",
                                                   "unity", "godot",  "blender", "ros"};
  return words[static_cast<std::size_t>(tool)];
}

namespace {
std::string toolWords() {
  std::string list;
  for (Tool t : allTools()) list += (list.empty() ? "" : ", ") + keyword(t);
  return list;
}
}  // namespace

Tool parseTool(std::string_view text) {
  const std::string word = support::toLower(support::trim(text));
  for (Tool t : allTools())
    if (keyword(t) == word) return t;
  throw InputError("unknown tool '" + std::string(text) + "'; expected one of " + toolWords() + " or all");
}

std::vector<Tool> parseToolList(std::string_view text) {
  if (support::toLower(support::trim(text)) == "all") return allTools();
  std::vector<Tool> tools;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string_view item = text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    if (support::trim(item).empty())
      throw InputError("empty tool name in '" + std::string(text) + "'; expected e.g. scipy,eigen or all");
    const Tool tool = parseTool(item);
    for (Tool seen : tools)
      if (seen == tool) throw InputError("tool '" + keyword(tool) + "' is named twice in '" + std::string(text) + "'");
    tools.push_back(tool);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return tools;
}

std::string keyword(Frame frame) { return frame == Frame::Same ? "same" : "native"; }

Frame parseFrame(std::string_view text) {
  const std::string word = support::toLower(support::trim(text));
  if (word == "same") return Frame::Same;
  if (word == "native") return Frame::Native;
  throw InputError("unknown frame '" + std::string(text) + "'; expected same or native");
}

const Convention& convention(Tool tool) { return table()[static_cast<std::size_t>(tool)]; }

Rotation inToolFrame(const Rotation& rotation, Tool tool, Frame frame) {
  if (frame == Frame::Same) return rotation;
  const Mat3& p = convention(tool).native_from_rotlab;
  const Quaternion& q = rotation.quaternion();
  // An axial vector moves with P and flips once more when P is a reflection: the
  // quaternion of P R P^T is (w, det(P) P v), exact for a signed permutation.
  const double flip = determinant(p) < 0.0 ? -1.0 : 1.0;
  const Vec3 v = flip * (p * q.vector());
  return Rotation::fromUnitQuaternionExact(Quaternion::fromScalarVector(q.w, v));
}

}  // namespace rotlab::tools
