#include "keyframe_file.hpp"

#include "session/atomic_file.hpp"

#include <QFile>
#include <QFileInfo>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace rotlab::ui {

namespace {

constexpr const char* kFormatName = "rotlab-keyframes";
constexpr int kFormatVersion = 1;

Rotation parseKey(const nlohmann::json& key, std::size_t index) {
  const std::string where = "keyframe " + std::to_string(index + 1);
  if (!key.is_object()) throw InputError(where + ": expected an object like {\"quat\": [w, x, y, z]}");
  if (key.contains("quat")) {
    const auto& q = key["quat"];
    if (!q.is_array() || q.size() != 4)
      throw InputError(where + ": \"quat\" must be an array of 4 numbers [w, x, y, z]");
    double c[4];
    for (std::size_t i = 0; i < 4; ++i) {
      if (!q[i].is_number()) throw InputError(where + ": \"quat\" component " + std::to_string(i + 1) + " is not a number");
      c[i] = q[i].get<double>();
      if (!std::isfinite(c[i])) throw InputError(where + ": \"quat\" component " + std::to_string(i + 1) + " is not finite");
    }
    try {
      return Rotation::fromQuaternion(Quaternion::fromWxyz(c[0], c[1], c[2], c[3]));
    } catch (const InputError& e) {
      throw InputError(where + ": " + e.what());
    }
  }
  if (key.contains("rotation")) {
    if (!key["rotation"].is_string()) throw InputError(where + ": \"rotation\" must be a text form string");
    try {
      return parseRotation(key["rotation"].get<std::string>()).rotation;
    } catch (const InputError& e) {
      throw InputError(where + ": " + e.what());
    }
  }
  throw InputError(where + ": needs \"quat\": [w, x, y, z] or \"rotation\": \"<text form>\"");
}

}  // namespace

KeyframeSet parseKeyframeJson(const std::string& text) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number beyond the double range (1e400).
    throw InputError(std::string("not valid JSON: ") + e.what());
  }
  if (!doc.is_object()) throw InputError("expected a JSON object with a \"keyframes\" array");
  if (doc.contains("format") && doc["format"] != kFormatName)
    throw InputError(std::string("\"format\" must be \"") + kFormatName + "\"");
  if (doc.contains("version") && (!doc["version"].is_number_integer() || doc["version"].get<std::int64_t>() != kFormatVersion))
    throw InputError("unsupported \"version\" (this program reads version 1)");
  if (!doc.contains("keyframes") || !doc["keyframes"].is_array())
    throw InputError("missing \"keyframes\" array");

  KeyframeSet set;
  const auto& keys = doc["keyframes"];
  for (std::size_t i = 0; i < keys.size(); ++i) set.keys.push_back(parseKey(keys[i], i));
  if (doc.contains("sequence")) {
    if (!doc["sequence"].is_string()) throw InputError("\"sequence\" must be a string such as \"ZXZ\"");
    set.sequence = EulerSequence::parse(doc["sequence"].get<std::string>());
  }
  if (doc.contains("method")) {
    if (!doc["method"].is_string()) throw InputError("\"method\" must be a string such as \"slerp\"");
    set.method = parseInterpolationMethod(doc["method"].get<std::string>());
  }
  return set;
}

std::string keyframeJson(const KeyframeSet& set) {
  nlohmann::json doc;
  doc["format"] = kFormatName;
  doc["version"] = kFormatVersion;
  if (set.sequence) doc["sequence"] = set.sequence->name();
  if (set.method) doc["method"] = keyword(*set.method);
  nlohmann::json keys = nlohmann::json::array();
  for (const Rotation& key : set.keys) {
    const Quaternion& q = key.quaternion();
    keys.push_back({{"quat", {q.w, q.x, q.y, q.z}}});
  }
  doc["keyframes"] = keys;
  return doc.dump(2) + "\n";
}

KeyframeSet loadKeyframeFile(const QString& path) {
  if (QFileInfo(path).isDir()) throw InputError("keyframe file '" + path.toStdString() + "' is a folder, expected a file");
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    throw IoError("cannot read keyframe file '" + path.toStdString() + "': " + file.errorString().toStdString());
  const QByteArray bytes = file.readAll();
  try {
    return parseKeyframeJson(bytes.toStdString());
  } catch (const InputError& e) {
    throw InputError("keyframe file '" + path.toStdString() + "': " + e.what());
  }
}

void saveKeyframeFile(const QString& path, const KeyframeSet& set) {
  // Not QSaveFile: Qt 6.4's commits a short write as a success (see session/atomic_file.hpp).
  const std::string text = keyframeJson(set);
  writeFileAtomically(path, QByteArray(text.data(), static_cast<qsizetype>(text.size())));
}

}  // namespace rotlab::ui
