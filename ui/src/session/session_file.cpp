#include <rotlab/ui/session_file.hpp>

#include "keyframe_file.hpp"
#include "session/atomic_file.hpp"

#include <QFile>

#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>

namespace rotlab::ui::session {

namespace {

constexpr const char* kFormatName = "rotlab-session";

using nlohmann::json;

json quatJson(const Rotation& r) {
  const Quaternion& q = r.quaternion();
  return json::array({q.w, q.x, q.y, q.z});
}

json keysJson(const std::vector<Rotation>& keys) {
  json a = json::array();
  for (const Rotation& k : keys) a.push_back(quatJson(k));
  return a;
}

const json& field(const json& obj, const char* name, const std::string& where = "") {
  const auto it = obj.find(name);
  if (it == obj.end()) throw InputError("missing \"" + where + name + "\"");
  return *it;
}

double number(const json& v, const std::string& what) {
  if (!v.is_number()) throw InputError("\"" + what + "\" must be a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw InputError("\"" + what + "\" must be finite");
  return d;
}

bool boolean(const json& v, const std::string& what) {
  if (!v.is_boolean()) throw InputError("\"" + what + "\" must be true or false");
  return v.get<bool>();
}

std::string text(const json& v, const std::string& what) {
  if (!v.is_string()) throw InputError("\"" + what + "\" must be a string");
  return v.get<std::string>();
}

Rotation parseQuat(const json& v, const std::string& what) {
  if (!v.is_array() || v.size() != 4) throw InputError("\"" + what + "\" must be an array [w, x, y, z]");
  double c[4];
  for (std::size_t i = 0; i < 4; ++i) c[i] = number(v[i], what + "[" + std::to_string(i) + "]");
  try {
    return Rotation::fromUnitQuaternionExact(Quaternion::fromWxyz(c[0], c[1], c[2], c[3]));
  } catch (const InputError& e) {
    throw InputError("\"" + what + "\": " + e.what());
  }
}

std::vector<Rotation> parseKeys(const json& v, const std::string& what) {
  if (!v.is_array()) throw InputError("\"" + what + "\" must be an array of [w, x, y, z]");
  std::vector<Rotation> keys;
  for (std::size_t i = 0; i < v.size(); ++i) keys.push_back(parseQuat(v[i], what + "[" + std::to_string(i) + "]"));
  return keys;
}

QByteArray parseBase64(const json& v, const std::string& what) {
  const std::string s = text(v, what);
  const auto result = QByteArray::fromBase64Encoding(QByteArray::fromStdString(s), QByteArray::AbortOnBase64DecodingErrors);
  if (!result) throw InputError("\"" + what + "\" is not base64");
  return *result;
}


}  // namespace

std::string sessionJson(const SessionData& d) {
  const RotationModel::Snapshot& m = d.model;
  json doc;
  doc["format"] = kFormatName;
  doc["version"] = kSessionFormatVersion;
  doc["saved_at"] = d.saved_at_utc.toStdString();
  doc["clean_exit"] = d.clean_exit;
  doc["rotation"] = quatJson(m.rotation);
  doc["sequence"] = m.sequence.name();
  doc["euler_angles_rad"] = json::array({m.euler_angles_rad[0], m.euler_angles_rad[1], m.euler_angles_rad[2]});
  doc["keyframes"] = keysJson(m.keyframes);
  doc["method"] = keyword(m.method);
  doc["compare_all"] = m.compare_all;
  doc["looping"] = m.looping;
  doc["speed_segments_per_s"] = m.speed_segments_per_s;
  doc["playhead_u"] = m.playhead_u;
  doc["traced_body_axis"] = std::string(1, axisLetter(m.traced_body_axis));
  doc["show_start_ghost"] = m.show_start_ghost;
  doc["gimbal_warning_band_rad"] = m.gimbal_warning_band_rad;
  doc["keyframe_file"] = {{"path", m.keyframe_file_path}, {"saved_keyframes", keysJson(m.saved_keyframes)}};
  json window = json::object();
  if (!d.window_geometry.isEmpty()) window["geometry"] = d.window_geometry.toBase64().toStdString();
  if (!d.window_state.isEmpty()) window["state"] = d.window_state.toBase64().toStdString();
  doc["window"] = window;
  return doc.dump(2) + "\n";
}

SessionData parseSessionJson(const std::string& source) {
  json doc;
  try {
    doc = json::parse(source);
  } catch (const json::exception& e) {
    throw InputError(std::string("not valid JSON: ") + e.what());
  }
  if (!doc.is_object()) throw InputError("expected a JSON object");
  if (text(field(doc, "format"), "format") != kFormatName)
    throw InputError(std::string("\"format\" must be \"") + kFormatName + "\"");
  const json& version = field(doc, "version");
  if (!version.is_number_integer() || version.get<long long>() != kSessionFormatVersion)
    throw InputError("unsupported \"version\" (this program reads version " + std::to_string(kSessionFormatVersion) + ")");

  SessionData d;
  RotationModel::Snapshot& m = d.model;
  d.saved_at_utc = QString::fromStdString(text(field(doc, "saved_at"), "saved_at"));
  d.clean_exit = boolean(field(doc, "clean_exit"), "clean_exit");
  m.rotation = parseQuat(field(doc, "rotation"), "rotation");
  try {
    m.sequence = EulerSequence::parse(text(field(doc, "sequence"), "sequence"));
  } catch (const InputError& e) {
    throw InputError(std::string("\"sequence\": ") + e.what());
  }
  const json& angles = field(doc, "euler_angles_rad");
  if (!angles.is_array() || angles.size() != 3) throw InputError("\"euler_angles_rad\" must be an array of 3 numbers");
  for (std::size_t i = 0; i < 3; ++i) m.euler_angles_rad[i] = number(angles[i], "euler_angles_rad[" + std::to_string(i) + "]");
  m.keyframes = parseKeys(field(doc, "keyframes"), "keyframes");
  try {
    m.method = parseInterpolationMethod(text(field(doc, "method"), "method"));
  } catch (const InputError& e) {
    throw InputError(std::string("\"method\": ") + e.what());
  }
  m.compare_all = boolean(field(doc, "compare_all"), "compare_all");
  m.looping = boolean(field(doc, "looping"), "looping");
  m.speed_segments_per_s = number(field(doc, "speed_segments_per_s"), "speed_segments_per_s");
  m.playhead_u = number(field(doc, "playhead_u"), "playhead_u");
  const std::string axis = text(field(doc, "traced_body_axis"), "traced_body_axis");
  if (axis == "x") m.traced_body_axis = Axis::X;
  else if (axis == "y") m.traced_body_axis = Axis::Y;
  else if (axis == "z") m.traced_body_axis = Axis::Z;
  else throw InputError("\"traced_body_axis\" must be \"x\", \"y\" or \"z\", got \"" + axis + "\"");
  m.show_start_ghost = boolean(field(doc, "show_start_ghost"), "show_start_ghost");
  m.gimbal_warning_band_rad = number(field(doc, "gimbal_warning_band_rad"), "gimbal_warning_band_rad");
  const json& file = field(doc, "keyframe_file");
  if (!file.is_object()) throw InputError("\"keyframe_file\" must be an object");
  m.keyframe_file_path = text(field(file, "path", "keyframe_file."), "keyframe_file.path");
  m.saved_keyframes = parseKeys(field(file, "saved_keyframes", "keyframe_file."), "keyframe_file.saved_keyframes");
  const json& window = field(doc, "window");
  if (!window.is_object()) throw InputError("\"window\" must be an object");
  if (window.contains("geometry")) d.window_geometry = parseBase64(window["geometry"], "window.geometry");
  if (window.contains("state")) d.window_state = parseBase64(window["state"], "window.state");

  // The model's own checks (angles against the rotation, playhead range, ...), without
  // touching any model: a throwaway one takes the snapshot.
  try {
    RotationModel probe;
    probe.restore(m);
  } catch (const InputError& e) {
    throw InputError(std::string("inconsistent state: ") + e.what());
  }
  return d;
}

SessionData readSessionFile(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    throw IoError("cannot read '" + path.toStdString() + "': " + file.errorString().toStdString());
  const QByteArray bytes = file.readAll();
  if (file.error() != QFileDevice::NoError)
    throw IoError("cannot read '" + path.toStdString() + "': " + file.errorString().toStdString());
  try {
    return parseSessionJson(bytes.toStdString());
  } catch (const InputError& e) {
    throw InputError("'" + path.toStdString() + "': " + e.what());
  }
}

void writeTextFileAtomically(const QString& path, const std::string& content) {
  writeFileAtomically(path, QByteArray::fromStdString(content));
}

}  // namespace rotlab::ui::session
