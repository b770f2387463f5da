// Exercise files and keys (JSON): the common keys of an exercise, and each kind's parameters
// read and written with one overload per parameter struct.
#include "format.hpp"

#include <rotlab/angle.hpp>
#include <rotlab/exercise/check.hpp>
#include <rotlab/exercise/io.hpp>
#include <rotlab/matrix.hpp>
#include <rotlab/support/files.hpp>
#include <rotlab/support/text.hpp>
#include <rotlab/text_form.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <set>
#include <variant>

namespace rotlab::exercise {

using json = nlohmann::ordered_json;
using namespace detail;

namespace {

std::string typeName(const json& j) { return j.type_name(); }

/// Reads one JSON object, remembering which keys were used so that unknown keys (typos) are
/// reported instead of ignored.
class ObjectReader {
 public:
  ObjectReader(const json& object, std::string where) : object_(object), where_(std::move(where)) {
    if (!object_.is_object()) throw InputError(where_ + ": expected a JSON object {...}, got " + typeName(object_));
  }
  bool has(const std::string& key) const { return object_.contains(key); }
  const json* find(const std::string& key) {
    used_.insert(key);
    const auto it = object_.find(key);
    return it == object_.end() ? nullptr : &*it;
  }
  const json& require(const std::string& key, const std::string& what) {
    const json* j = find(key);
    if (!j) fail("missing \"" + key + "\" (" + what + ")");
    return *j;
  }
  void ignore(const std::string& key) { used_.insert(key); }
  const std::string& where() const { return where_; }
  [[noreturn]] void fail(const std::string& message) const { throw InputError(where_ + ": " + message); }

  double valueOf(const json& j, const std::string& key) const {
    if (!j.is_number()) fail("\"" + key + "\" must be a number, got " + typeName(j) + " " + j.dump());
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail("\"" + key + "\" is not finite");
    return v;
  }
  double number(const std::string& key, const std::string& what) { return valueOf(require(key, what), key); }
  std::optional<double> optionalNumber(const std::string& key) {
    const json* j = find(key);
    if (!j) return std::nullopt;
    return valueOf(*j, key);
  }
  std::vector<double> numbers(const json& j, const std::string& key, std::size_t count) const {
    std::vector<double> out;
    if (j.is_array() && count == 9 && j.size() == 3 && j[0].is_array()) {  // [[r11, r12, r13], ...]
      for (const auto& row : j) {
        if (!row.is_array() || row.size() != 3) fail("\"" + key + "\" must be 9 numbers or 3 rows of 3 numbers");
        for (const auto& x : row) out.push_back(valueOf(x, key));
      }
      return out;
    }
    if (!j.is_array() || j.size() != count)
      fail("\"" + key + "\" must be an array of " + std::to_string(count) + " numbers, got " + j.dump());
    for (const auto& x : j) out.push_back(valueOf(x, key));
    return out;
  }
  Vec3 vector(const std::string& key, const std::string& what) {
    const auto v = numbers(require(key, what), key, 3);
    return {v[0], v[1], v[2]};
  }
  std::string string(const std::string& key, const std::string& what) {
    const json& j = require(key, what);
    if (!j.is_string()) fail("\"" + key + "\" must be a string (" + what + "), got " + j.dump());
    return j.get<std::string>();
  }
  bool boolean(const std::string& key, bool fallback) {
    const json* j = find(key);
    if (!j) return fallback;
    if (!j->is_boolean()) fail("\"" + key + "\" must be true or false, got " + j->dump());
    return j->get<bool>();
  }
  /// An angle given as KEY_deg or KEY_rad (exactly one of them), in radians.
  double angle(const std::string& base) {
    const json* deg = find(base + "_deg");
    const json* rad = find(base + "_rad");
    if (deg && rad) fail("give either \"" + base + "_deg\" or \"" + base + "_rad\", not both");
    if (!deg && !rad) fail("missing \"" + base + "_deg\" (or \"" + base + "_rad\")");
    return deg ? degToRad(valueOf(*deg, base + "_deg")) : valueOf(*rad, base + "_rad");
  }
  std::array<double, 3> angles(const std::string& base) {
    const json* deg = find(base + "_deg");
    const json* rad = find(base + "_rad");
    if (deg && rad) fail("give either \"" + base + "_deg\" or \"" + base + "_rad\", not both");
    if (!deg && !rad) fail("missing \"" + base + "_deg\" (or \"" + base + "_rad\"), three angles");
    const auto v = numbers(deg ? *deg : *rad, deg ? base + "_deg" : base + "_rad", 3);
    if (deg) return {degToRad(v[0]), degToRad(v[1]), degToRad(v[2])};
    return {v[0], v[1], v[2]};
  }
  /// A quaternion [w, x, y, z] or a rotation in the text form.
  Quaternion quaternion(const std::string& key, const std::string& what) {
    const json& j = require(key, what);
    if (j.is_string()) {
      try {
        return parseRotation(j.get<std::string>()).rotation.quaternion();
      } catch (const InputError& e) {
        fail("\"" + key + "\": " + e.what());
      }
    }
    const auto v = numbers(j, key, 4);
    return Quaternion::fromWxyz(v[0], v[1], v[2], v[3]);
  }
  /// Unknown keys are errors.
  void finish() const {
    for (auto it = object_.begin(); it != object_.end(); ++it)
      if (!used_.count(it.key())) {
        std::string known;
        for (const auto& k : used_) known += (known.empty() ? "" : ", ") + k;
        fail("unknown key \"" + it.key() + "\" (known here: " + known + ")");
      }
  }

 private:
  const json& object_;
  std::string where_;
  std::set<std::string> used_;
};

// ---------------------------------------------------------------------------------------------
// The parameters of each kind, read (the keys of the file format in io.hpp) and written back.

/// Runs `read`, reporting an InputError of the library (a bad sequence, a bad rotation text)
/// under the exercise's name and `key`.
template <class F>
auto readValue(ObjectReader& r, const std::string& key, F read) {
  try {
    return read();
  } catch (const InputError& err) {
    if (std::string(err.what()).rfind(r.where(), 0) == 0) throw;
    r.fail(key.empty() ? std::string(err.what()) : "\"" + key + "\": " + err.what());
  }
}

EulerSequence readSequence(ObjectReader& r) {
  return readValue(r, "", [&] { return EulerSequence::parse(r.string("sequence", "an Euler sequence such as ZXZ or xyz")); });
}

Mat3 readMatrix(ObjectReader& r) {
  const auto v = r.numbers(r.require("matrix", "nine entries, row by row"), "matrix", 9);
  return matrixFromRows({v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]});
}

Quaternion readWxyz(ObjectReader& r, const std::string& key, const std::string& what) {
  const auto v = r.numbers(r.require(key, what), key, 4);
  return Quaternion::fromWxyz(v[0], v[1], v[2], v[3]);
}

void readParameters(ObjectReader& r, AxisAngleToEuler& p) {
  p.axis = r.vector("axis", "the rotation axis [x, y, z]");
  p.angle_rad = r.angle("angle");
  p.sequence = readSequence(r);
}
void readParameters(ObjectReader& r, EulerToMatrix& p) {
  p.sequence = readSequence(r);
  p.angles_rad = r.angles("angles");
}
void readParameters(ObjectReader& r, MatrixToHeadPitchRoll& p) {
  if (r.has("rotation"))
    p.matrix = readValue(r, "rotation", [&] { return parseRotation(r.string("rotation", "a rotation in the text form")).rotation.matrix(); });
  else
    p.matrix = readMatrix(r);
}
void readParameters(ObjectReader& r, BasicRotation& p) {
  const std::string a = support::toLower(r.string("axis", "\"x\", \"y\" or \"z\""));
  if (a != "x" && a != "y" && a != "z") r.fail("\"axis\" must be \"x\", \"y\" or \"z\", got \"" + a + "\"");
  p.axis = static_cast<Axis>(a[0] - 'x');
  p.angle_rad = r.angle("angle");
}
void readParameters(ObjectReader& r, AxisAngleToQuaternion& p) {
  p.axis = r.vector("axis", "the rotation axis [x, y, z]");
  p.angle_rad = r.angle("angle");
}
void readParameters(ObjectReader& r, QuaternionAlgebra& p) {
  p.operation = readValue(r, "", [&] { return parseOperation(r.string("operation", "product, conjugate, norm or inverse")); });
  p.q = readWxyz(r, "q", "[w, x, y, z]");
  if (p.operation == QuaternionOperation::Product) p.p = readWxyz(r, "p", "[w, x, y, z], the right factor of q p");
}
void readParameters(ObjectReader& r, RotateVector& p) {
  p.q = r.has("rotation") ? r.quaternion("rotation", "a rotation in the text form") : r.quaternion("q", "the unit quaternion [w, x, y, z]");
  p.vector = r.vector("vector", "the vector [x, y, z] to rotate");
}
void readParameters(ObjectReader& r, Compose& p) {
  p.first = readValue(r, "first", [&] {
    return WrittenRotation::parse(r.string("first", "the first rotation, text form, e.g. \"axis-angle 1,0,0 90\""));
  });
  p.then = readValue(r, "then", [&] { return WrittenRotation::parse(r.string("then", "the second rotation, text form")); });
}
void readParameters(ObjectReader& r, VectorOntoVector& p) {
  p.from = r.vector("from", "the direction a");
  p.to = r.vector("to", "the direction b");
}
void readParameters(ObjectReader& r, Slerp& p) {
  p.from = r.quaternion("from", "q0 as [w, x, y, z] or a text form");
  p.to = r.quaternion("to", "q1 as [w, x, y, z] or a text form");
  p.t = r.number("t", "the parameter in [0, 1]");
  p.shortest = r.boolean("shortest", true);
}
void readParameters(ObjectReader& r, IsRotation& p) { p.matrix = readMatrix(r); }
void readParameters(ObjectReader& r, CompleteBasis& p) { p.axis = r.vector("axis", "the direction r"); }
void readParameters(ObjectReader& r, OrientToAnswer& p) {
  if (r.has("nose")) p.nose = r.vector("nose", "the nose direction [x, y, z] (the fin up)");
  else p.target = readValue(r, "target", [&] { return WrittenRotation::parse(r.string("target", "the orientation, text form, e.g. \"axis-angle 1,1,1 80\"")); });
}

/// `defaults_give_angle_tolerance`: the file's "defaults" set tolerance_deg (then it holds for
/// orient-to-answer too, instead of that kind's own default).
Exercise readExercise(const json& j, std::size_t position, const std::string& source, const Exercise& defaults,
                      bool defaults_give_angle_tolerance) {
  std::string where = source + ": exercise " + std::to_string(position + 1);
  if (j.is_object() && j.contains("id") && j["id"].is_string()) where += " (id \"" + j["id"].get<std::string>() + "\")";
  else if (j.is_object() && j.contains("id") && j["id"].is_number_integer()) where += " (id " + j["id"].dump() + ")";
  ObjectReader r(j, where);
  Exercise e = defaults;
  if (const json* id = r.find("id")) {
    if (id->is_string()) e.id = id->get<std::string>();
    else if (id->is_number_integer()) e.id = id->dump();
    else r.fail("\"id\" must be a string or an integer");
    if (e.id.empty()) r.fail("\"id\" is empty");
    if (e.id.find_first_of(",\"\n") != std::string::npos) r.fail("\"id\" must not contain commas, quotes or line breaks (the CSV refers to it)");
  } else {
    e.id = std::to_string(position + 1);
  }
  try {
    e.parameters = parametersOf(parseKind(r.string("kind", "one of " + kindNameList())));
  } catch (const InputError& err) {
    if (std::string(err.what()).rfind(where, 0) == 0) throw;
    r.fail(err.what());
  }
  if (auto v = r.optionalNumber("points")) e.points = *v;
  if (auto v = r.optionalNumber("tolerance_deg")) e.tolerance.angle_deg = *v;
  else if (e.kind() == Kind::OrientToAnswer && !defaults_give_angle_tolerance) e.tolerance.angle_deg = kOrientToleranceDeg;
  if (auto v = r.optionalNumber("tolerance")) e.tolerance.component = *v;
  e.radians = r.boolean("radians", false);
  if (const json* s = r.find("student")) {
    if (!s->is_string() || s->get<std::string>().empty()) r.fail("\"student\" must be a non-empty string (the student's id)");
    e.student = s->get<std::string>();
  }
  r.ignore("key");        // written by keyJson(); the key is always derived again
  r.ignore("statement");  // likewise
  if (const json* t = r.find("title")) {
    if (!t->is_string()) r.fail("\"title\" must be a string");
    e.title = t->get<std::string>();
  }
  std::visit([&](auto& p) { readParameters(r, p); }, e.parameters);
  r.finish();
  try {
    validate(e);
  } catch (const InputError& err) {
    throw InputError(source + ": " + err.what());
  }
  return e;
}

/// Values written back: a degree value like 80.00000000000001 (80 deg through radians) is
/// written as 80, since it came from there: a value within a few ulps of a number with at most
/// six decimals is written as that number; every other value exactly.
double clean(double x) {
  const double r = std::round(x * 1e6) / 1e6;
  return std::abs(r - x) <= 1e-13 * std::max(1.0, std::abs(x)) ? r : x;
}

json cleanArray(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(clean(x));
  return a;
}

json angleValue(double angle_rad, bool radians) { return clean(radians ? angle_rad : radToDeg(angle_rad)); }

void putAngle(json& j, const std::string& base, double angle_rad, bool radians) {
  j[base + (radians ? "_rad" : "_deg")] = angleValue(angle_rad, radians);
}

json vec3(const Vec3& v) { return cleanArray({v.x, v.y, v.z}); }
json q4(const Quaternion& q) { return cleanArray({q.w, q.x, q.y, q.z}); }
json m9(const Mat3& m) {
  const auto r = matrixRows(m);
  return cleanArray({r.begin(), r.end()});
}

void writeParameters(json& j, const AxisAngleToEuler& p, bool radians) {
  j["axis"] = vec3(p.axis);
  putAngle(j, "angle", p.angle_rad, radians);
  j["sequence"] = p.sequence.name();
}
void writeParameters(json& j, const EulerToMatrix& p, bool radians) {
  j["sequence"] = p.sequence.name();
  j[radians ? "angles_rad" : "angles_deg"] = json::array(
      {angleValue(p.angles_rad[0], radians), angleValue(p.angles_rad[1], radians), angleValue(p.angles_rad[2], radians)});
}
void writeParameters(json& j, const MatrixToHeadPitchRoll& p, bool) { j["matrix"] = m9(p.matrix); }
void writeParameters(json& j, const BasicRotation& p, bool radians) {
  j["axis"] = std::string(1, axisLetter(p.axis));
  putAngle(j, "angle", p.angle_rad, radians);
}
void writeParameters(json& j, const AxisAngleToQuaternion& p, bool radians) {
  j["axis"] = vec3(p.axis);
  putAngle(j, "angle", p.angle_rad, radians);
}
void writeParameters(json& j, const QuaternionAlgebra& p, bool) {
  j["operation"] = operationName(p.operation);
  j["q"] = q4(p.q);
  if (p.operation == QuaternionOperation::Product) j["p"] = q4(p.p);
}
void writeParameters(json& j, const RotateVector& p, bool) {
  j["q"] = q4(p.q);
  j["vector"] = vec3(p.vector);
}
void writeParameters(json& j, const Compose& p, bool) {
  j["first"] = p.first.text;  // as the teacher wrote them
  j["then"] = p.then.text;
}
void writeParameters(json& j, const VectorOntoVector& p, bool) {
  j["from"] = vec3(p.from);
  j["to"] = vec3(p.to);
}
void writeParameters(json& j, const Slerp& p, bool) {
  j["from"] = q4(p.from);
  j["to"] = q4(p.to);
  j["t"] = p.t;
  j["shortest"] = p.shortest;
}
void writeParameters(json& j, const IsRotation& p, bool) { j["matrix"] = m9(p.matrix); }
void writeParameters(json& j, const CompleteBasis& p, bool) { j["axis"] = vec3(p.axis); }
void writeParameters(json& j, const OrientToAnswer& p, bool) {
  if (p.nose) j["nose"] = vec3(*p.nose);
  else j["target"] = p.target.text;  // as the teacher wrote it
}

json exerciseJson(const Exercise& e) {
  json j;
  if (!e.student.empty()) j["student"] = e.student;
  j["id"] = e.id;
  j["kind"] = kindName(e.kind());
  if (!e.title.empty()) j["title"] = e.title;
  std::visit([&](const auto& p) { writeParameters(j, p, e.radians); }, e.parameters);
  if (e.radians) j["radians"] = true;
  const Exercise defaults;
  if (e.points != defaults.points) j["points"] = e.points;
  // Always for orient-to-answer: read back without it, that kind takes its own default.
  if (e.tolerance.angle_deg != defaults.tolerance.angle_deg || e.kind() == Kind::OrientToAnswer)
    j["tolerance_deg"] = e.tolerance.angle_deg;
  if (e.tolerance.component != defaults.tolerance.component) j["tolerance"] = e.tolerance.component;
  return j;
}

std::string lineColumn(std::string_view text, std::size_t byte) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

}  // namespace

ExerciseFile parseExerciseFile(std::string_view text, const std::string& source) {
  json root;
  try {
    root = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    // nlohmann's message: "[json.exception.parse_error.101] parse error at line 3, column 5: ..."
    const auto colon = what.find(": ");
    throw InputError(source + ": not valid JSON at " + lineColumn(text, e.byte) + ": " +
                     (colon == std::string::npos ? what : what.substr(colon + 2)));
  } catch (const json::out_of_range& e) {
    // A number such as 1e400: nlohmann's message "[json.exception.out_of_range.406] number
    // overflow parsing '1e400'" names the token but no position.
    std::string what = e.what();
    const auto bracket = what.find("] ");
    throw InputError(source + ": " + (bracket == std::string::npos ? what : what.substr(bracket + 2)) +
                     "; expected numbers within the double range (about ±1.8e308)");
  }
  ObjectReader top(root, source);
  ExerciseFile file;
  if (const json* t = top.find("title")) {
    if (!t->is_string()) top.fail("\"title\" must be a string");
    file.title = t->get<std::string>();
  }
  top.ignore("generated_by");
  Exercise defaults;
  bool defaults_give_angle_tolerance = false;
  if (const json* d = top.find("defaults")) {
    ObjectReader dr(*d, source + ": \"defaults\"");
    if (auto v = dr.optionalNumber("points")) defaults.points = *v;
    if (auto v = dr.optionalNumber("tolerance_deg")) {
      defaults.tolerance.angle_deg = *v;
      defaults_give_angle_tolerance = true;
    }
    if (auto v = dr.optionalNumber("tolerance")) defaults.tolerance.component = *v;
    defaults.radians = dr.boolean("radians", false);
    dr.finish();
  }
  const json& list = top.require("exercises", "the list of exercises");
  if (!list.is_array()) top.fail("\"exercises\" must be an array [...]");
  if (list.empty()) top.fail("\"exercises\" is empty");
  top.finish();
  std::set<std::pair<std::string, std::string>> ids;  // (student, id): a personal key repeats ids per student
  for (std::size_t i = 0; i < list.size(); ++i) {
    Exercise e = readExercise(list[i], i, source, defaults, defaults_give_angle_tolerance);
    const std::string where = source + ": exercise " + std::to_string(i + 1);
    if (i > 0 && e.student.empty() != file.exercises.front().student.empty())
      throw InputError(where + ": either every exercise names its \"student\" (a personal key) or none does");
    if (!ids.insert({e.student, e.id}).second)
      throw InputError(where + ": the id \"" + e.id + "\" is used twice" + (e.student.empty() ? "" : " for the student \"" + e.student + "\"") +
                       "; ids must be unique");
    file.exercises.push_back(std::move(e));
  }
  return file;
}

ExerciseFile loadExerciseFile(const std::filesystem::path& path) {
  return parseExerciseFile(support::readTextFile(path), path.filename().string());
}

Exercise loadExercise(const std::string& file_and_id) {
  std::string file = file_and_id, id;
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) {
    const auto colon = file_and_id.rfind(':');
    if (colon != std::string::npos && colon > 0) {
      file = file_and_id.substr(0, colon);
      id = file_and_id.substr(colon + 1);
    }
  }
  const ExerciseFile f = loadExerciseFile(file);
  // A personal key names an exercise as STUDENT/ID.
  const auto name = [](const Exercise& e) { return e.student.empty() ? e.id : e.student + "/" + e.id; };
  std::string ids;
  for (const auto& e : f.exercises) ids += (ids.empty() ? "" : ", ") + name(e);
  if (id.empty()) {
    if (f.exercises.size() == 1) return f.exercises.front();
    throw InputError(file + " holds " + std::to_string(f.exercises.size()) + " exercises; choose one with " + file +
                     ":ID (ids: " + ids + ")");
  }
  for (const auto& e : f.exercises)
    if (name(e) == id) return e;
  throw InputError(file + " has no exercise with the id '" + id + "' (ids: " + ids + ")");
}

std::string exerciseFileJson(const ExerciseFile& file) {
  json root;
  if (!file.title.empty()) root["title"] = file.title;
  root["exercises"] = json::array();
  for (const auto& e : file.exercises) root["exercises"].push_back(exerciseJson(e));
  return root.dump(2) + "\n";
}

std::string keyJson(const ExerciseFile& file) {
  json root;
  if (!file.title.empty()) root["title"] = file.title;
  root["generated_by"] = "rotlab: the key is derived from the parameters (and derived again when this file is read)";
  root["exercises"] = json::array();
  for (const auto& e : file.exercises) {
    json j = exerciseJson(e);
    const Statement st = statement(e);
    j["statement"] = st.text;
    const Key key = solve(e);
    json k;
    k["answer"] = key.text;
    if (!key.values.empty()) k["values"] = cleanArray(key.values);
    if (key.alternative) k["other_branch"] = cleanArray(*key.alternative);
    if (key.sequence) k["sequence"] = key.sequence->name();
    if (key.gimbal_lock) k["gimbal_lock"] = key.gimbal_note;
    if (key.shape == AnswerShape::Angles) k["unit"] = e.radians ? "rad" : "deg";
    k["answer_format"] = st.answer_format;
    k["points"] = e.points;
    k["tolerance_deg"] = e.tolerance.angle_deg;
    k["tolerance"] = e.tolerance.component;
    j["key"] = k;
    root["exercises"].push_back(j);
  }
  return root.dump(2) + "\n";
}

}  // namespace rotlab::exercise
