// The "80 deg about (1,1,1)" phrase, and the text form as its fallback.
#include <rotlab/angle.hpp>
#include <rotlab/error.hpp>
#include <rotlab/exercise/phrase.hpp>
#include <rotlab/text_form.hpp>

#include <regex>
#include <string>

namespace rotlab::exercise {

AxisAnglePhrase parseRotationPhrase(std::string_view text) {
  static const std::regex phrase(
      R"(^\s*([-+]?[0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)\s*(deg|degrees|°|rad|radians)?\s+(?:about|around)\s+(?:the\s+axis\s+)?\(?\s*([-+0-9.eE]+)\s*[, ]\s*([-+0-9.eE]+)\s*[, ]\s*([-+0-9.eE]+)\s*\)?\s*(?:/\s*sqrt\s*\(?\s*[0-9.]+\s*\)?)?\s*$)",
      std::regex::icase);
  const std::string s(text);
  AxisAnglePhrase out;
  std::smatch m;
  if (std::regex_match(s, m, phrase)) {
    out.radians = m[2].matched && (m[2].str()[0] == 'r' || m[2].str()[0] == 'R');
    const double value = parseNumber(m[1].str(), "the angle");
    out.axis = Vec3(parseNumber(m[3].str(), "the axis x"), parseNumber(m[4].str(), "the axis y"),
                    parseNumber(m[5].str(), "the axis z"));
    out.angle_rad = out.radians ? value : degToRad(value);
    return out;
  }
  ParsedRotation p;
  try {
    p = parseRotation(text);
  } catch (const InputError& err) {
    throw InputError(std::string(err.what()) + "; or write e.g. \"80 deg about (1,1,1)\"");
  }
  if (p.form == RotationForm::AxisAngle) {
    out.axis = Vec3(p.values[0], p.values[1], p.values[2]);
    out.angle_rad = p.radians ? p.values[3] : degToRad(p.values[3]);
    out.radians = p.radians;
  } else {
    const AxisAngle aa = p.rotation.axisAngle();
    out.axis = aa.axis;
    out.angle_rad = aa.angle_rad;
  }
  return out;
}

}  // namespace rotlab::exercise
