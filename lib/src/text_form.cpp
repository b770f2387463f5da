#include <rotlab/angle.hpp>
#include <rotlab/support/text.hpp>
#include <rotlab/text_form.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace rotlab {

namespace {

// Splits at spaces and commas. Spaces may repeat; a comma separates exactly two fields, so
// "1,,2" or a leading or trailing comma is an empty field - a missing number - and refused.
std::vector<std::string_view> tokenize(std::string_view text) {
  std::vector<std::string_view> tokens;
  const auto space = [](char c) { return support::isAsciiSpace(c); };
  bool after_comma = false;  // a comma seen since the last token
  std::size_t i = 0;
  while (i < text.size()) {
    if (space(text[i])) {
      ++i;
      continue;
    }
    if (text[i] == ',') {
      if (after_comma || tokens.empty())
        throw InputError("empty field (a missing number) at position " + std::to_string(i + 1) + " of '" +
                         std::string(text) + "'");
      after_comma = true;
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && !space(text[j]) && text[j] != ',') ++j;
    tokens.push_back(text.substr(i, j - i));
    after_comma = false;
    i = j;
  }
  if (after_comma) throw InputError("'" + std::string(text) + "' ends with a comma: a number is missing");
  return tokens;
}

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

struct FormSpec {
  RotationForm form;
  const char* keyword;
  std::size_t count;   // numbers after the keyword (and sequence)
  const char* layout;  // for messages
  bool has_angles;
};

constexpr FormSpec kForms[] = {
    {RotationForm::AxisAngle, "axis-angle", 4, "X,Y,Z ANGLE", true},
    {RotationForm::Quaternion, "quat", 4, "W,X,Y,Z (scalar first)", false},
    {RotationForm::Euler, "euler", 3, "SEQ A,B,C", true},
    {RotationForm::Matrix, "matrix", 9, "R11,R12,R13,R21,R22,R23,R31,R32,R33 (row-major)", false},
    {RotationForm::RotationVector, "rotvec", 3, "X,Y,Z", true},
    {RotationForm::Identity, "identity", 0, "", false},
};

const FormSpec* findForm(std::string_view keyword) {
  const std::string k = support::toLower(keyword);
  for (const FormSpec& f : kForms)
    if (k == f.keyword) return &f;
  // A few spellings people use.
  if (k == "quaternion" || k == "q") return &kForms[1];
  if (k == "axisangle" || k == "axis_angle" || k == "aa") return &kForms[0];
  if (k == "rotation-vector" || k == "rotvec_rad" || k == "rv") return &kForms[4];
  if (k == "mat" || k == "m") return &kForms[3];
  return nullptr;
}

const FormSpec& specOf(RotationForm form) {
  for (const FormSpec& f : kForms)
    if (f.form == form) return f;
  return kForms[5];
}

}  // namespace

std::string formKeyword(RotationForm form) { return specOf(form).keyword; }

double parseNumber(std::string_view token, std::string_view what) {
  std::string_view t = token;
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  const std::string l = support::toLower(t);
  const std::string context = what.empty() ? std::string() : " (" + std::string(what) + ")";
  if (l.find("nan") != std::string::npos)
    throw InputError(quoted(token) + " is NaN; expected a finite number" + context);
  if (l.find("inf") != std::string::npos)
    throw InputError(quoted(token) + " is infinite; expected a finite number" + context);
  double value = 0.0;
  const char* begin = t.data();
  const char* end = t.data() + t.size();
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (t.empty() || ec == std::errc::invalid_argument || ptr != end)
    throw InputError(quoted(token) + " is not a number; expected a decimal number such as 1, -0.5 or 2e-3" + context);
  if (ec == std::errc::result_out_of_range || !std::isfinite(value))
    throw InputError(quoted(token) + " is out of the range of double precision" + context);
  return value;
}

std::vector<double> parseNumberList(std::string_view text, std::size_t expected_count, std::string_view what) {
  const auto tokens = tokenize(text);
  if (tokens.size() != expected_count)
    throw InputError(std::string(what) + ": expected " + std::to_string(expected_count) + " numbers, got " +
                     std::to_string(tokens.size()) + (tokens.empty() ? "" : " in " + quoted(text)));
  std::vector<double> values;
  values.reserve(tokens.size());
  for (auto t : tokens) values.push_back(parseNumber(t, what));
  return values;
}

ParsedRotation parseRotation(std::string_view text) {
  auto tokens = tokenize(text);
  if (tokens.empty())
    throw InputError("empty rotation text; expected e.g. 'axis-angle 1,1,1 80', 'quat 1,0,0,0', "
                     "'euler ZXZ 10,20,30', 'matrix r11,...,r33' or 'rotvec 0,0,90'");
  const FormSpec* spec = findForm(tokens.front());
  if (!spec)
    throw InputError("unknown rotation form " + quoted(tokens.front()) +
                     "; expected one of axis-angle, quat, euler, matrix, rotvec, identity");
  ParsedRotation out{Rotation(), spec->form, std::nullopt, false, {}};
  std::size_t first_number = 1;
  // Optional unit word at the end.
  std::size_t end = tokens.size();
  const std::string last = support::toLower(tokens.back());
  if (end > 1 && (last == "rad" || last == "deg" || last == "degrees" || last == "radians")) {
    if (!spec->has_angles)
      throw InputError(quoted(tokens.back()) + ": " + spec->keyword + " has no angles, so no unit may be given");
    out.radians = last == "rad" || last == "radians";
    --end;
  }
  if (spec->form == RotationForm::Euler) {
    if (end < 2) throw InputError("euler: expected a sequence name and 3 angles (euler SEQ A,B,C), e.g. 'euler ZXZ 10,20,30'");
    out.sequence = EulerSequence::parse(tokens[1]);
    first_number = 2;
  }
  const std::size_t got = end - first_number;
  if (got != spec->count) {
    std::string msg = std::string(spec->keyword) + ": expected " + std::to_string(spec->count) + " numbers (" +
                      spec->keyword + " " + spec->layout + "), got " + std::to_string(got);
    if (got > spec->count) msg += "; first extra token " + quoted(tokens[first_number + spec->count]);
    throw InputError(msg);
  }
  const std::string what = std::string(spec->keyword) + " " + spec->layout;
  for (std::size_t i = first_number; i < end; ++i) out.values.push_back(parseNumber(tokens[i], what));
  // Angles in degrees are reduced exactly (wrapTo180) before the conversion: 1e12 deg is then
  // exactly -80 deg, where 1e12 * pi/180 rad would carry the rounding of a 1.7e10 rad number
  // (and 1e20 deg would be any angle at all). A rotation vector's components are not angles
  // on their own (its length is), so they are only converted.
  const auto angle = [&](double v) { return out.radians ? v : degToRad(wrapTo180(v)); };
  const auto component = [&](double v) { return out.radians ? v : degToRad(v); };
  const auto& v = out.values;
  switch (spec->form) {
    case RotationForm::AxisAngle:
      out.rotation = Rotation::fromAxisAngle(Vec3(v[0], v[1], v[2]), angle(v[3]));
      break;
    case RotationForm::Quaternion:
      out.rotation = Rotation::fromQuaternion(Quaternion::fromWxyz(v[0], v[1], v[2], v[3]));
      break;
    case RotationForm::Euler:
      out.rotation = Rotation::fromEuler(*out.sequence, {angle(v[0]), angle(v[1]), angle(v[2])});
      break;
    case RotationForm::Matrix: {
      std::array<double, 9> rows{};
      std::copy(v.begin(), v.end(), rows.begin());
      out.rotation = Rotation::fromMatrix(matrixFromRows(rows));
      break;
    }
    case RotationForm::RotationVector:
      out.rotation = Rotation::fromRotationVector(Vec3(component(v[0]), component(v[1]), component(v[2])));
      break;
    case RotationForm::Identity:
      break;
  }
  return out;
}

std::string formatNumberExact(double value) {
  if (value == 0.0) return "0";
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, value);
  if (ec != std::errc()) return "0";
  return std::string(buf, ptr);
}

std::string formatNumberFixed(double value, int decimals) {
  // Fixed notation of a double has up to 309 integer digits (1e308), a sign, a point and the
  // decimals (at most 30): a smaller buffer would cut large values off to a wrong number.
  char buf[400];
  std::snprintf(buf, sizeof buf, "%.*f", std::clamp(decimals, 0, 30), value);
  std::string s(buf);
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

namespace {
std::string formatNumber(double value, const FormatOptions& options) {
  if (options.precision >= 17) return formatNumberExact(value);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", std::clamp(options.precision, 1, 17), value);
  std::string s(buf);
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}
}  // namespace

std::string formatRotation(const Rotation& rotation, RotationForm form, const std::optional<EulerSequence>& sequence,
                           const FormatOptions& options) {
  const auto num = [&](double v) { return formatNumber(v, options); };
  const auto angle = [&](double v_rad) { return num(options.radians ? v_rad : radToDeg(v_rad)); };
  const std::string unit = options.radians ? " rad" : "";
  std::string s = formKeyword(form);
  switch (form) {
    case RotationForm::AxisAngle: {
      const AxisAngle aa = rotation.axisAngle();
      s += " " + num(aa.axis.x) + "," + num(aa.axis.y) + "," + num(aa.axis.z) + " " + angle(aa.angle_rad) + unit;
      break;
    }
    case RotationForm::Quaternion: {
      const Quaternion& q = rotation.quaternion();
      s += " " + num(q.w) + "," + num(q.x) + "," + num(q.y) + "," + num(q.z);
      break;
    }
    case RotationForm::Euler: {
      if (!sequence) throw InputError("formatting as euler needs a sequence (e.g. ZXZ)");
      const EulerSolution e = rotation.euler(*sequence);
      s += " " + sequence->name() + " " + angle(e.angles_rad[0]) + "," + angle(e.angles_rad[1]) + "," +
           angle(e.angles_rad[2]) + unit;
      break;
    }
    case RotationForm::Matrix: {
      const auto rows = matrixRows(rotation.matrix());
      for (std::size_t i = 0; i < 9; ++i) s += (i ? "," : " ") + num(rows[i]);
      break;
    }
    case RotationForm::RotationVector: {
      const Vec3 r = rotation.rotationVector();
      s += " " + angle(r.x) + "," + angle(r.y) + "," + angle(r.z) + unit;
      break;
    }
    case RotationForm::Identity:
      break;
  }
  return s;
}

}  // namespace rotlab
