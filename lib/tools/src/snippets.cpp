// Code that builds a rotation in each tool, see conventions.hpp. Each writer prints the
// convention comment, then the quaternion in the tool's order, the tool's default Euler call
// and the matrix in the tool's layout.
#include <rotlab/tools/conventions.hpp>

#include <rotlab/angle.hpp>
#include <rotlab/text_form.hpp>

#include <array>
#include <string>

namespace rotlab::tools {

namespace {

std::string n(double value) { return formatNumberExact(value); }

// A float literal for C# (Unity): the shortest double text with an f suffix; C# reads it and
// rounds to float, Unity's precision.
std::string f(double value) {
  std::string s = formatNumberExact(value);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s + "f";
}

// The rotation's data in the tool's frame.
struct Data {
  Quaternion q;
  std::array<double, 9> rows;   // R row-major
  EulerAnglesRad euler_rad;     // in the tool's default sequence, sequence order
  std::string frame_note;       // appended to the convention comment
};

Data dataFor(const Rotation& rotation, Tool tool, Frame frame) {
  const Rotation r = inToolFrame(rotation, tool, frame);
  const Convention& c = convention(tool);
  Data d;
  d.q = r.quaternion();
  d.rows = matrixRows(r.matrix());
  // A zero gimbal tolerance: near the singularity the quaternion extraction (Bernardes &
  // Viollet) still gives angles that rebuild the rotation to rounding; the library's default
  // tolerance would trade that for a clean "third angle 0" display.
  d.euler_rad = r.euler(c.default_euler, 0.0).angles_rad;
  if (frame == Frame::Native)
    d.frame_note = "; frame: " + c.world;
  return d;
}

double deg(const Data& d, int i) { return radToDeg(d.euler_rad[static_cast<std::size_t>(i)]); }
double rad(const Data& d, int i) { return d.euler_rad[static_cast<std::size_t>(i)]; }
std::string m(const Data& d, int row, int col) { return n(d.rows[static_cast<std::size_t>(3 * row + col)]); }

std::string scipy(const Data& d) {
  std::string s = "from scipy.spatial.transform import Rotation\n";
  s += "# SciPy: from_quat takes [x, y, z, w] (scalar last); from_euler has no default: 'ZYX' (uppercase = intrinsic) "
       "is yaw, pitch, roll; from_matrix takes rows" + d.frame_note + "\n";
  s += "r = Rotation.from_quat([" + n(d.q.x) + ", " + n(d.q.y) + ", " + n(d.q.z) + ", " + n(d.q.w) + "])\n";
  s += "r_euler = Rotation.from_euler('ZYX', [" + n(deg(d, 0)) + ", " + n(deg(d, 1)) + ", " + n(deg(d, 2)) +
       "], degrees=True)\n";
  s += "r_matrix = Rotation.from_matrix([[" + m(d, 0, 0) + ", " + m(d, 0, 1) + ", " + m(d, 0, 2) + "], [" + m(d, 1, 0) +
       ", " + m(d, 1, 1) + ", " + m(d, 1, 2) + "], [" + m(d, 2, 0) + ", " + m(d, 2, 1) + ", " + m(d, 2, 2) + "]])\n";
  return s;
}

std::string matlab(const Data& d) {
  std::string s = "% MATLAB (Robotics System Toolbox): quaternion(w, x, y, z) and [w x y z] take the scalar first; "
                  "eul2rotm and eul2quat default to 'ZYX' (intrinsic, [z y x], radians); matrices act on column "
                  "vectors" + d.frame_note + "\n";
  s += "q = quaternion(" + n(d.q.w) + ", " + n(d.q.x) + ", " + n(d.q.y) + ", " + n(d.q.z) + ");\n";
  s += "q_euler = quaternion(eul2quat(deg2rad([" + n(deg(d, 0)) + " " + n(deg(d, 1)) + " " + n(deg(d, 2)) +
       "]), 'ZYX'));\n";
  s += "R = [" + m(d, 0, 0) + " " + m(d, 0, 1) + " " + m(d, 0, 2) + "; " + m(d, 1, 0) + " " + m(d, 1, 1) + " " +
       m(d, 1, 2) + "; " + m(d, 2, 0) + " " + m(d, 2, 1) + " " + m(d, 2, 2) + "];  % = rotmat(q, 'point')\n";
  return s;
}

std::string eigen(const Data& d) {
  std::string s = "#include <Eigen/Geometry>\n";
  s += "// Eigen: Quaterniond(w, x, y, z) takes the scalar first (coeffs() stores x, y, z, w); Euler angles as a "
       "product of AngleAxisd, here z, then y', then x'' (intrinsic ZYX, = m.eulerAngles(2, 1, 0)); "
       "Matrix3d's << fills row by row" + d.frame_note + "\n";
  s += "Eigen::Quaterniond q(" + n(d.q.w) + ", " + n(d.q.x) + ", " + n(d.q.y) + ", " + n(d.q.z) + ");\n";
  s += "Eigen::Quaterniond q_euler = Eigen::AngleAxisd(" + n(rad(d, 0)) + ", Eigen::Vector3d::UnitZ()) *\n"
       "                             Eigen::AngleAxisd(" + n(rad(d, 1)) + ", Eigen::Vector3d::UnitY()) *\n"
       "                             Eigen::AngleAxisd(" + n(rad(d, 2)) + ", Eigen::Vector3d::UnitX());\n";
  s += "Eigen::Matrix3d m;\n";
  s += "m << " + m(d, 0, 0) + ", " + m(d, 0, 1) + ", " + m(d, 0, 2) + ",\n     " + m(d, 1, 0) + ", " + m(d, 1, 1) +
       ", " + m(d, 1, 2) + ",\n     " + m(d, 2, 0) + ", " + m(d, 2, 1) + ", " + m(d, 2, 2) + ";\n";
  return s;
}

std::string glm(const Data& d) {
  std::string s = "#include <glm/glm.hpp>\n#include <glm/gtc/quaternion.hpp>\n";
  s += "// GLM: dquat(w, x, y, z) takes the scalar first but stores x, y, z, w; dquat(dvec3(x, y, z)) of Euler "
       "angles is R_z(z) R_y(y) R_x(x) (extrinsic x, y, z, radians); dmat3 is column-major: its constructor "
       "takes the columns" + d.frame_note + "\n";
  s += "glm::dquat q(" + n(d.q.w) + ", " + n(d.q.x) + ", " + n(d.q.y) + ", " + n(d.q.z) + ");\n";
  s += "glm::dquat q_euler(glm::dvec3(" + n(rad(d, 0)) + ", " + n(rad(d, 1)) + ", " + n(rad(d, 2)) + "));\n";
  s += "glm::dmat3 m(" + m(d, 0, 0) + ", " + m(d, 1, 0) + ", " + m(d, 2, 0) + ",   // column 1\n" +
       "             " + m(d, 0, 1) + ", " + m(d, 1, 1) + ", " + m(d, 2, 1) + ",   // column 2\n" +
       "             " + m(d, 0, 2) + ", " + m(d, 1, 2) + ", " + m(d, 2, 2) + ");  // column 3\n";
  return s;
}

std::string threejs(const Data& d) {
  std::string s = "import * as THREE from 'three';\n";
  s += "// three.js: Quaternion(x, y, z, w) takes the scalar last; Euler(x, y, z, 'XYZ') is the default order: x, "
       "then y', then z'' (intrinsic), radians; Matrix4.set takes rows" + d.frame_note + "\n";
  s += "const q = new THREE.Quaternion(" + n(d.q.x) + ", " + n(d.q.y) + ", " + n(d.q.z) + ", " + n(d.q.w) + ");\n";
  s += "const qEuler = new THREE.Quaternion().setFromEuler(new THREE.Euler(" + n(rad(d, 0)) + ", " + n(rad(d, 1)) +
       ", " + n(rad(d, 2)) + ", 'XYZ'));\n";
  s += "const m = new THREE.Matrix4().set(" + m(d, 0, 0) + ", " + m(d, 0, 1) + ", " + m(d, 0, 2) + ", 0,\n" +
       "                                  " + m(d, 1, 0) + ", " + m(d, 1, 1) + ", " + m(d, 1, 2) + ", 0,\n" +
       "                                  " + m(d, 2, 0) + ", " + m(d, 2, 1) + ", " + m(d, 2, 2) + ", 0,\n" +
       "                                  0, 0, 0, 1);\n";
  return s;
}

std::string unity(const Data& d) {
  // The default sequence is extrinsic z, x, y with angles (z, x, y); Quaternion.Euler takes x, y, z.
  std::string s = "// Unity (C#): new Quaternion(x, y, z, w) takes the scalar last; Quaternion.Euler(x, y, z) turns z "
                  "about z, then x about x, then y about y (fixed axes), degrees; Matrix4x4.SetRow takes rows; "
                  "floats" + d.frame_note + "\n";
  s += "Quaternion q = new Quaternion(" + f(d.q.x) + ", " + f(d.q.y) + ", " + f(d.q.z) + ", " + f(d.q.w) + ");\n";
  s += "Quaternion qEuler = Quaternion.Euler(" + f(deg(d, 1)) + ", " + f(deg(d, 2)) + ", " + f(deg(d, 0)) + ");\n";
  s += "Matrix4x4 m = Matrix4x4.identity;\n";
  for (int row = 0; row < 3; ++row)
    s += "m.SetRow(" + std::to_string(row) + ", new Vector4(" + f(d.rows[static_cast<std::size_t>(3 * row)]) + ", " +
         f(d.rows[static_cast<std::size_t>(3 * row + 1)]) + ", " + f(d.rows[static_cast<std::size_t>(3 * row + 2)]) +
         ", 0f));\n";
  return s;
}

std::string godot(const Data& d) {
  // The default order YXZ: angles (y, x, z) in sequence order; Vector3 takes x, y, z.
  std::string s = "# Godot 4 (GDScript): Quaternion(x, y, z, w) takes the scalar last; from_euler(Vector3(x, y, z)) uses "
                  "the default order YXZ: y, then x', then z'' (intrinsic), radians; Basis(x_axis, y_axis, z_axis) "
                  "takes the columns" + d.frame_note + "\n";
  s += "var q = Quaternion(" + n(d.q.x) + ", " + n(d.q.y) + ", " + n(d.q.z) + ", " + n(d.q.w) + ")\n";
  s += "var q_euler = Quaternion.from_euler(Vector3(" + n(rad(d, 1)) + ", " + n(rad(d, 0)) + ", " + n(rad(d, 2)) +
       "))\n";
  s += "var m = Basis(Vector3(" + m(d, 0, 0) + ", " + m(d, 1, 0) + ", " + m(d, 2, 0) + "), Vector3(" + m(d, 0, 1) +
       ", " + m(d, 1, 1) + ", " + m(d, 2, 1) + "), Vector3(" + m(d, 0, 2) + ", " + m(d, 1, 2) + ", " + m(d, 2, 2) +
       "))\n";
  return s;
}

std::string blender(const Data& d) {
  std::string s = "from mathutils import Euler, Matrix, Quaternion\n";
  s += "# Blender (bpy, mathutils): Quaternion((w, x, y, z)) takes the scalar first; Euler((x, y, z), 'XYZ') is the "
       "default: x, then y, then z about the fixed axes, radians; Matrix takes rows; on an object: "
       "obj.rotation_mode = 'QUATERNION'; obj.rotation_quaternion = q" + d.frame_note + "\n";
  s += "q = Quaternion((" + n(d.q.w) + ", " + n(d.q.x) + ", " + n(d.q.y) + ", " + n(d.q.z) + "))\n";
  s += "q_euler = Euler((" + n(rad(d, 0)) + ", " + n(rad(d, 1)) + ", " + n(rad(d, 2)) + "), 'XYZ').to_quaternion()\n";
  s += "m = Matrix(((" + m(d, 0, 0) + ", " + m(d, 0, 1) + ", " + m(d, 0, 2) + "), (" + m(d, 1, 0) + ", " + m(d, 1, 1) +
       ", " + m(d, 1, 2) + "), (" + m(d, 2, 0) + ", " + m(d, 2, 1) + ", " + m(d, 2, 2) + ")))\n";
  return s;
}

std::string ros(const Data& d) {
  std::string s = "#include <tf2/LinearMath/Matrix3x3.h>\n#include <tf2/LinearMath/Quaternion.h>\n";
  s += "// ROS (tf2; geometry_msgs/Quaternion has the same x, y, z, w fields): tf2::Quaternion(x, y, z, w) takes the "
       "scalar last; setRPY(roll, pitch, yaw) turns roll about x, then pitch about y, then yaw about z (fixed axes), "
       "radians; Matrix3x3 takes rows; REP 103 axes: x forward, y left, z up" + d.frame_note + "\n";
  s += "tf2::Quaternion q(" + n(d.q.x) + ", " + n(d.q.y) + ", " + n(d.q.z) + ", " + n(d.q.w) + ");\n";
  s += "tf2::Quaternion q_rpy;\n";
  s += "q_rpy.setRPY(" + n(rad(d, 0)) + ", " + n(rad(d, 1)) + ", " + n(rad(d, 2)) + ");\n";
  s += "tf2::Matrix3x3 m(" + m(d, 0, 0) + ", " + m(d, 0, 1) + ", " + m(d, 0, 2) + ",\n                 " + m(d, 1, 0) +
       ", " + m(d, 1, 1) + ", " + m(d, 1, 2) + ",\n                 " + m(d, 2, 0) + ", " + m(d, 2, 1) + ", " +
       m(d, 2, 2) + ");\n";
  return s;
}

}  // namespace

std::string snippet(const Rotation& rotation, Tool tool, Frame frame) {
  const Data d = dataFor(rotation, tool, frame);
  switch (tool) {
    case Tool::Scipy: return scipy(d);
    case Tool::Matlab: return matlab(d);
    case Tool::Eigen: return eigen(d);
    case Tool::Glm: return glm(d);
    case Tool::Threejs: return threejs(d);
    case Tool::Unity: return unity(d);
    case Tool::Godot: return godot(d);
    case Tool::Blender: return blender(d);
    case Tool::Ros: return ros(d);
  }
  throw InputError("unknown tool");
}

}  // namespace rotlab::tools
