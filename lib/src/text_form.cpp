#include <rotlab/angle.hpp>
#include <rotlab/support/shortest_double.hpp>
#include <rotlab/support/text.hpp>
#include <rotlab/text_form.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace rotlab {

namespace {

using support::toLower;

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

// Splits at spaces and commas. Spaces may repeat; a comma separates exactly two fields, so
// "1,,2" or a leading or trailing comma is an empty field - a missing number - and refused.
// What a byte is to tokenize(): part of a token, a space (support::isAsciiSpace) or a comma.
enum class ByteKind : unsigned char { Token, Space, Comma };
constexpr std::array<ByteKind, 256> kByteKinds = [] {
  std::array<ByteKind, 256> kinds{};
  for (int c = 0; c < 256; ++c) {
    const char byte = static_cast<char>(c);
    kinds[static_cast<std::size_t>(c)] = byte == ',' ? ByteKind::Comma : support::isAsciiSpace(byte) ? ByteKind::Space : ByteKind::Token;
  }
  return kinds;
}();
inline ByteKind kindOf(char c) { return kByteKinds[static_cast<unsigned char>(c)]; }

std::vector<std::string_view> tokenize(std::string_view text) {
  std::vector<std::string_view> tokens;
  tokens.reserve(16);  // a matrix: keyword and 9 numbers
  bool after_comma = false;  // a comma seen since the last token
  std::size_t i = 0;
  while (i < text.size()) {
    const ByteKind kind = kindOf(text[i]);
    if (kind == ByteKind::Space) {
      ++i;
      continue;
    }
    if (kind == ByteKind::Comma) {
      if (after_comma || tokens.empty())
        throw InputError("empty field (a missing number) at position " + std::to_string(i + 1) + " of '" +
                         std::string(text) + "'");
      after_comma = true;
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < text.size() && kindOf(text[j]) == ByteKind::Token) ++j;
    tokens.push_back(text.substr(i, j - i));
    after_comma = false;
    i = j;
  }
  if (after_comma) throw InputError("'" + std::string(text) + "' ends with a comma: a number is missing");
  return tokens;
}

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

const FormSpec* formWithKeyword(std::string_view keyword) {
  for (const FormSpec& f : kForms)
    if (keyword == f.keyword) return &f;
  return nullptr;
}

const FormSpec* findForm(std::string_view keyword, bool answer_spellings) {
  // As written most of the time (a batch file's every line), so looked up before lowering.
  if (const FormSpec* f = formWithKeyword(keyword)) return f;
  const std::string k = toLower(keyword);
  if (const FormSpec* f = formWithKeyword(k)) return f;
  // A few spellings people use.
  if (k == "quaternion" || k == "q") return &kForms[1];
  if (k == "axisangle" || k == "axis_angle" || k == "aa") return &kForms[0];
  if (k == "rotation-vector" || k == "rotvec_rad" || k == "rv") return &kForms[4];
  if (k == "mat" || k == "m" || (answer_spellings && k == "r")) return &kForms[3];
  return nullptr;
}

const FormSpec& specOf(RotationForm form) {
  for (const FormSpec& f : kForms)
    if (f.form == form) return f;
  return kForms[5];
}

std::optional<AngleUnit> unitWord(std::string_view lowered, bool answer_spellings) {
  if (lowered == "rad" || lowered == "radians" || (answer_spellings && lowered == "radian")) return AngleUnit::Radians;
  if (lowered == "deg" || lowered == "degrees" || (answer_spellings && lowered == "degree")) return AngleUnit::Degrees;
  return std::nullopt;
}

// The unit a trailing word names; a word longer than "radians" names none (and is not lowered).
std::optional<AngleUnit> trailingUnit(std::string_view word, bool answer_spellings) {
  if (word.size() > 7) return std::nullopt;
  return unitWord(toLower(word), answer_spellings);
}

// A whole finite number (digits, point, sign and exponent only, so neither "nan" nor "inf"),
// without building messages; nullopt for anything else, which parseNumber then explains.
std::optional<double> plainNumber(std::string_view t) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  if (t.empty()) return std::nullopt;
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (ec == std::errc{} && ptr == t.data() + t.size() && std::isfinite(value)) return value;
  return std::nullopt;
}

// ---- the plain dialect ----

RotationWords readPlainWords(std::string_view text) {
  const auto tokens = tokenize(text);
  if (tokens.empty())
    throw InputError("empty rotation text; expected e.g. 'axis-angle 1,1,1 80', 'quat 1,0,0,0', "
                     "'euler ZXZ 10,20,30', 'matrix r11,...,r33' or 'rotvec 0,0,90'");
  const FormSpec* spec = findForm(tokens.front(), false);
  if (!spec)
    throw InputError("unknown rotation form " + quoted(tokens.front()) +
                     "; expected one of axis-angle, quat, euler, matrix, rotvec, identity");
  RotationWords words;
  words.keyword = spec->keyword;
  std::size_t first_number = 1;
  // Optional unit word at the end.
  std::size_t end = tokens.size();
  if (const auto unit = trailingUnit(tokens.back(), false); end > 1 && unit) {
    if (!spec->has_angles)
      throw InputError(quoted(tokens.back()) + ": " + spec->keyword + " has no angles, so no unit may be given");
    words.unit = *unit;
    --end;
  }
  if (spec->form == RotationForm::Euler) {
    if (end < 2) throw InputError("euler: expected a sequence name and 3 angles (euler SEQ A,B,C), e.g. 'euler ZXZ 10,20,30'");
    words.sequence = EulerSequence::parse(tokens[1]);
    first_number = 2;
  }
  const std::size_t got = end - first_number;
  if (got != spec->count) {
    std::string msg = std::string(spec->keyword) + ": expected " + std::to_string(spec->count) + " numbers (" +
                      spec->keyword + " " + spec->layout + "), got " + std::to_string(got);
    if (got > spec->count) msg += "; first extra token " + quoted(tokens[first_number + spec->count]);
    throw InputError(msg);
  }
  words.numbers.reserve(spec->count);
  for (std::size_t i = first_number; i < end; ++i) {
    const std::optional<double> number = plainNumber(tokens[i]);
    words.numbers.push_back(number ? *number : parseNumber(tokens[i], std::string(spec->keyword) + " " + spec->layout));
  }
  return words;
}

// ---- the answer dialect ----

// Students paste Unicode: the minus sign U+2212 and the degree sign; "SO(3)" and "O(3)" are
// one word each (parentheses separate numbers otherwise).
std::string normalizeAnswerText(std::string_view text) {
  std::string s(text);
  const auto replaceAll = [&](std::string_view from, std::string_view to) {
    for (std::size_t pos = s.find(from); pos != std::string::npos; pos = s.find(from, pos + to.size()))
      s.replace(pos, from.size(), to);
  };
  replaceAll("\xE2\x88\x92", "-");  // − MINUS SIGN
  replaceAll("\xC2\xB0", " deg ");  // ° DEGREE SIGN
  for (const auto& [group, word] : {std::pair<std::string_view, std::string_view>{"SO(3)", "SO3"},
                                    {"so(3)", "so3"}, {"O(3)", "O3"}, {"o(3)", "o3"}})
    replaceAll(group, word);
  return s;
}

// std::from_chars reads all of `t` (after one '+') as a double, perhaps NaN, infinite or out
// of range.
bool readsWholeAsDouble(std::string_view t) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  return !t.empty() && ec != std::errc::invalid_argument && ptr == t.data() + t.size();
}

bool startsNumber(char c) { return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.'; }

std::vector<std::string> answerTokens(std::string_view raw) {
  const std::string text = normalizeAnswerText(raw);
  const auto separator = [](char c) {
    return support::isAsciiSpace(c) || c == ',' || c == ';' || c == '(' || c == ')' || c == '[' || c == ']' ||
           c == '{' || c == '}' || c == '=';
  };
  std::vector<std::string> tokens;
  std::string current;
  // A word written before '=' is a label ("h = 40, p = 25, r = -15", "s = (...), t = (...)"):
  // dropped, so that only the values remain.
  for (char c : text) {
    if (!separator(c)) {
      current += c;
      continue;
    }
    if (!current.empty()) tokens.push_back(current);
    current.clear();
    if (c == '=' && !tokens.empty() && !(startsNumber(tokens.back()[0]) && tokens.back()[0] != '+')) tokens.pop_back();
  }
  if (!current.empty()) tokens.push_back(current);
  return tokens;
}

RotationWords readAnswerWords(std::string_view raw) {
  const std::vector<std::string> tokens = answerTokens(raw);
  if (tokens.empty()) throw InputError("the answer is empty");
  RotationWords words;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    std::string t = toLower(tokens[i]);
    if (const auto unit = unitWord(t, true)) {
      words.unit = *unit;
      continue;
    }
    // A number with a unit glued on: "1.2rad", "30deg".
    for (const auto& [suffix, unit] : {std::pair<std::string_view, AngleUnit>{"rad", AngleUnit::Radians}, {"deg", AngleUnit::Degrees}}) {
      if (t.size() > suffix.size() && t.compare(t.size() - suffix.size(), suffix.size(), suffix) == 0) {
        const char before = t[t.size() - suffix.size() - 1];
        if ((before >= '0' && before <= '9') || before == '.') {
          t.erase(t.size() - suffix.size());
          words.unit = unit;
        }
      }
    }
    // A token std::from_chars reads whole is a number, finite or not ("nan", "-inf", "1e999"):
    // parseNumber refuses the non-finite ones by name. Other tokens that start like a number
    // ("1.2.3") cannot be read.
    if (readsWholeAsDouble(t)) {
      words.numbers.push_back(parseNumber(std::string_view(tokens[i]).substr(0, t.size()), "in the answer"));
      continue;
    }
    if (startsNumber(t[0])) throw InputError("cannot read '" + tokens[i] + "' in the answer as a number");
    if (!words.keyword.empty() || !words.numbers.empty())
      throw InputError("cannot read the word '" + tokens[i] + "' in the answer '" + std::string(raw) +
                       "': expected numbers, with at most one leading word (quat, matrix, euler SEQ, axis-angle, rotvec) "
                       "and \"rad\" or \"deg\" at the end");
    const FormSpec* spec = findForm(t, true);
    words.keyword = spec ? spec->keyword : t;
    if (spec && spec->form == RotationForm::Euler) {
      if (i + 1 >= tokens.size()) throw InputError("'euler' must be followed by a sequence such as ZXZ");
      words.sequence = EulerSequence::parse(tokens[++i]);
    }
  }
  return words;
}

std::string joinNumbers(const std::vector<double>& values) {
  std::string text;
  for (std::size_t i = 0; i < values.size(); ++i) text += (i ? "," : "") + formatNumberExact(values[i]);
  return text;
}

}  // namespace

std::string formKeyword(RotationForm form) { return specOf(form).keyword; }

void checkTextAngle(double angle, AngleUnit unit, std::string_view what) {
  if (std::abs(angle) <= kLargestTextAngle) return;
  const bool radians = unit == AngleUnit::Radians;
  // An angle as written is finite (parseNumber); a length computed from finite numbers (a
  // rotvec's) may overflow, and is then named so rather than printed as inf.
  const std::string size = std::isfinite(angle) ? " " + formatNumberExact(angle) + (radians ? " rad" : " deg") + " is too large:"
                                                : " overflows:";
  throw InputError(std::string(what) + size + " beyond 2^53 (about 9.0e15) a double does not hold every whole " +
                   (radians ? "radian" : "degree") + ", so no turn can be read from it; reduce it by whole turns (" +
                   (radians ? "2 pi rad" : "360 deg") + ") first");
}

double angleRadFromText(double angle, AngleUnit unit) {
  checkTextAngle(angle, unit, "angle");
  return unit == AngleUnit::Radians ? angle : degToRad(wrapTo180(angle));
}

double parseNumber(std::string_view token, std::string_view what) {
  if (const std::optional<double> number = plainNumber(token)) return *number;
  std::string_view t = token;
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  double value = 0.0;
  const char* begin = t.data();
  const char* end = t.data() + t.size();
  const std::string l = toLower(t);
  const std::string context = what.empty() ? std::string() : " (" + std::string(what) + ")";
  if (l.find("nan") != std::string::npos)
    throw InputError(quoted(token) + " is NaN; expected a finite number" + context);
  if (l.find("inf") != std::string::npos)
    throw InputError(quoted(token) + " is infinite; expected a finite number" + context);
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (t.empty() || ec == std::errc::invalid_argument || ptr != end)
    throw InputError(quoted(token) + " is not a number; expected a decimal number such as 1, -0.5 or 2e-3" + context);
  if (ec == std::errc::result_out_of_range || !std::isfinite(value))
    throw InputError(quoted(token) + " is out of the range of double precision" + context);
  return value;
}

std::vector<double> parseNumberSequence(std::string_view text, std::string_view what) {
  std::vector<std::string_view> tokens;
  try {
    tokens = tokenize(text);
  } catch (const InputError& e) {
    throw InputError(std::string(what) + ": " + e.what());
  }
  if (tokens.empty()) throw InputError(std::string(what) + ": expected at least one number, got " + quoted(text));
  std::vector<double> values;
  values.reserve(tokens.size());
  for (auto t : tokens) values.push_back(parseNumber(t, what));
  return values;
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

RotationWords readRotationWords(std::string_view text, const ParseOptions& options) {
  return options.answer_spellings ? readAnswerWords(text) : readPlainWords(text);
}

ParsedRotation rotationFromWords(const RotationWords& words, const ParseOptions& options) {
  const std::vector<double>& v = words.numbers;
  const FormSpec* spec = nullptr;
  if (!words.keyword.empty()) {
    spec = findForm(words.keyword, options.answer_spellings);
    if (!spec)
      throw InputError(options.answer_spellings
                           ? "unknown word '" + words.keyword + "' in the answer; expected quat, matrix, axis-angle, euler SEQ, rotvec or identity"
                           : "unknown rotation form " + quoted(words.keyword) + "; expected one of axis-angle, quat, euler, matrix, rotvec, identity");
  } else if (options.answer_spellings && (v.size() == 4 || v.size() == 9)) {
    spec = &specOf(v.size() == 4 ? RotationForm::Quaternion : RotationForm::Matrix);
  } else {
    throw InputError("expected a rotation: four numbers (a quaternion w, x, y, z), nine (a matrix), or a text form "
                     "such as \"axis-angle 1,0,0 90\"; got " + std::to_string(v.size()) + " numbers");
  }
  if (v.size() != spec->count)
    throw InputError(std::string(spec->keyword) + ": expected " + std::to_string(spec->count) + " numbers (" +
                     spec->keyword + " " + spec->layout + "), got " + std::to_string(v.size()));
  if (spec->form == RotationForm::Euler && !words.sequence)
    throw InputError("euler: expected a sequence name and 3 angles (euler SEQ A,B,C), e.g. 'euler ZXZ 10,20,30'");
  ParsedRotation out;
  out.form = spec->form;
  out.sequence = words.sequence;
  out.radians = words.unit == AngleUnit::Radians;
  out.values = v;
  // A rotation vector's components are not angles on their own (its length is), so they are
  // only converted, never reduced.
  const auto angle = [&](double a) { return angleRadFromText(a, words.unit); };
  const auto component = [&](double c) { return out.radians ? c : degToRad(c); };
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
      const Mat3 m = matrixFromRows(rows);
      if (!options.orthonormalize) {
        out.rotation = Rotation::fromMatrix(m);
        break;
      }
      const NearestRotation n = nearestRotation(m);
      // Entries near the double range overflow inside the projection (seen with 1e308).
      if (!n.quaternion.isFinite() || !std::isfinite(n.distance_frobenius) || !std::isfinite(n.input_orthogonality_error) ||
          !std::isfinite(n.input_determinant))
        throw InputError("matrix '" + joinNumbers(v) + "' is too large to orthonormalize; expected entries of a nearly orthogonal matrix");
      out.rotation = Rotation::fromQuaternion(n.quaternion);
      out.orthonormalized = n;
      break;
    }
    case RotationForm::RotationVector:
      checkTextAngle(std::hypot(v[0], v[1], v[2]), out.radians ? AngleUnit::Radians : AngleUnit::Degrees,
                     "rotvec " + joinNumbers(v) + ": its length");
      out.rotation = Rotation::fromRotationVector(Vec3(component(v[0]), component(v[1]), component(v[2])));
      break;
    case RotationForm::Identity:
      break;
  }
  return out;
}

ParsedRotation parseRotation(std::string_view text, const ParseOptions& options) {
  return rotationFromWords(readRotationWords(text, options), options);
}
std::string formatNumberExact(double value) {
  if (value == 0.0) return "0";
  char buf[support::kShortestDoubleRoom];
  return std::string(buf, support::shortestChars(buf, value));
}

std::string formatNumberFixed(double value, int decimals) {
  // Fixed notation of a double has up to 309 integer digits (1e308), a sign, a point and the
  // decimals (at most 30): a smaller buffer would cut large values off to a wrong number.
  // std::to_chars in fixed format with a precision prints what printf's "%.*f" prints.
  char buf[400];
  const auto result = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, std::clamp(decimals, 0, 30));
  std::string s(buf, result.ptr);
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
