#pragma once
// The conventions of the tools students meet after the lecture, and code that builds a
// rotation in each of them.
//
// Every tool here uses the same quaternion algebra and the same right-hand-rule matrices on
// coordinate triples as rotlab (Unity too: its left-handedness changes how a turn looks on the
// screen, not the numbers). They differ in three things, which a snippet spells out:
//   - the order of the quaternion's components (scalar first or last) in the call users write;
//   - the Euler angles their users call by default (the sequence, the argument order, the unit);
//   - their world: which axis is up and which is forward, and the handedness.
//
// Frame::Same keeps the coordinates: the tool's x, y, z are rotlab's x, y, z, and every number
// of the rotation is as in rotlab. Frame::Native maps the aircraft's physical turn (nose +x,
// left wing +y, fin +z, right-handed: the body frame of ROS's REP 103, which is rotlab's) into
// the tool's world: native coordinates u = P r with the signed permutation P of the table in
// docs/conventions.md, and the rotation's matrix becomes P R P^T (exact: P only moves and
// negates entries).

#include <rotlab/euler.hpp>
#include <rotlab/rotation.hpp>
#include <rotlab/types.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace rotlab::tools {

enum class Tool { Scipy, Matlab, Eigen, Glm, Threejs, Unity, Godot, Blender, Ros };
/// All nine, in the order of the documentation's table.
const std::vector<Tool>& allTools();
/// "scipy", "matlab", "eigen", "glm", "threejs", "unity", "godot", "blender", "ros".
std::string keyword(Tool tool);
/// One keyword (case-insensitive); throws InputError listing the nine.
Tool parseTool(std::string_view text);
/// "all" or a comma-separated list of keywords (no duplicates); throws InputError.
std::vector<Tool> parseToolList(std::string_view text);

enum class Frame { Same, Native };
std::string keyword(Frame frame);  // "same", "native"
Frame parseFrame(std::string_view text);

/// What a user of the tool must know to build a rotation there.
struct Convention {
  std::string name;              // "SciPy", "three.js", ...
  std::string quaternion_order;  // e.g. "x, y, z, w (scalar last)"
  /// The Euler angles the tool's users reach for first, as a rotlab sequence: the rotation
  /// of the tool's call equals Rotation::fromEuler(default_euler, angles in sequence order).
  EulerSequence default_euler;
  std::string euler_call;        // e.g. "Quaternion.Euler(x, y, z): z, then x, then y, degrees"
  bool left_handed = false;
  std::string world;             // e.g. "y up, z forward, x right" (native frame)
  /// P: native coordinates = P * rotlab coordinates (a signed permutation; identity where the
  /// tool has no world of its own or shares rotlab's).
  Mat3 native_from_rotlab{1.0};
};
const Convention& convention(Tool tool);

/// The rotation as the tool sees it in `frame`: the same rotation for Frame::Same, P R P^T for
/// Frame::Native (its quaternion built exactly from R's: w kept, the vector part moved by P and
/// negated once more when P is a reflection, as an axial vector is).
Rotation inToolFrame(const Rotation& rotation, Tool tool, Frame frame);

/// Code a user pastes into the tool: a one-line comment with the convention, then the rotation
/// built from its quaternion (in the tool's order), from the tool's default Euler angles, and
/// from its matrix (in the tool's layout). Every number is printed with 17 significant digits,
/// so each construction gives the rotation back to rounding. Contracts kept for tests:
///   scipy    Python; leaves scipy.spatial.transform.Rotation objects r, r_euler, r_matrix
///   eigen    C++: #include lines first, then statements for main(): Eigen::Quaterniond q,
///            q_euler, Eigen::Matrix3d m
///   glm      C++ the same: glm::dquat q, q_euler, glm::dmat3 m
///   threejs  ES module (import * as THREE from 'three'): const q, q_euler (THREE.Quaternion),
///            const m (THREE.Matrix4)
///   matlab, unity (C#), godot (GDScript), blender (bpy / mathutils), ros (C++ tf2): q, the
///            Euler form and the matrix as those tools write them.
std::string snippet(const Rotation& rotation, Tool tool, Frame frame = Frame::Same);

}  // namespace rotlab::tools
