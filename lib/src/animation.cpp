// Interpolation method words and KeyframePath (animation.hpp).
#include <rotlab/animation.hpp>

#include <rotlab/error.hpp>

#include <algorithm>
#include <cmath>

namespace rotlab {

namespace {

struct MethodWord {
  InterpolationMethod method;
  const char* word;
};
constexpr MethodWord kMethodWords[] = {{InterpolationMethod::Slerp, "slerp"},
                                       {InterpolationMethod::Nlerp, "nlerp"},
                                       {InterpolationMethod::EulerLerp, "euler-lerp"},
                                       {InterpolationMethod::MatrixLerp, "matrix-lerp"},
                                       {InterpolationMethod::Squad, "squad"}};

constexpr std::size_t kMaxWordInMessage = 40;

std::string quotedWord(std::string_view word) {
  return "'" + std::string(word.substr(0, kMaxWordInMessage)) + "'";
}

struct Segment {
  std::size_t i;  // first key of the segment
  double t;       // local parameter in [0, 1]
};

Segment locate(double u, std::size_t key_count) {
  if (key_count < 2 || !(u > 0.0)) return {0, 0.0};  // also catches NaN
  const double last = static_cast<double>(key_count - 1);
  if (u >= last) return {key_count - 2, 1.0};
  const double i = std::floor(u);
  return {static_cast<std::size_t>(i), u - i};
}

}  // namespace

std::string keyword(InterpolationMethod method) {
  for (const auto& mw : kMethodWords)
    if (mw.method == method) return mw.word;
  return "slerp";
}

InterpolationMethod parseInterpolationMethod(std::string_view word) {
  for (const auto& mw : kMethodWords)
    if (word == mw.word) return mw.method;
  throw InputError("unknown interpolation method " + quotedWord(word) +
                   ": expected slerp, nlerp, euler-lerp, matrix-lerp or squad");
}

MethodChoice parseMethodChoice(std::string_view word) {
  if (word == "all") return {true, InterpolationMethod::Slerp};
  for (const auto& mw : kMethodWords)
    if (word == mw.word) return {false, mw.method};
  throw InputError(quotedWord(word) + " is not a method; expected slerp, nlerp, euler-lerp, matrix-lerp, squad or all");
}

std::string keyword(const MethodChoice& choice) { return choice.compare_all ? "all" : keyword(choice.method); }

KeyframePath::KeyframePath(std::vector<Rotation> keys, const EulerSequence& sequence)
    : keys_(std::move(keys)), sequence_(sequence) {
  if (keys_.empty()) throw InputError("an animation needs at least one keyframe, got none");
  key_euler_rad_.reserve(keys_.size());
  std::vector<Quaternion> quats;
  quats.reserve(keys_.size());
  for (const Rotation& key : keys_) {
    key_euler_rad_.push_back(key.euler(sequence_).angles_rad);
    quats.push_back(key.quaternion());
  }
  spline_.emplace(std::move(quats));
}

EulerAnglesRad KeyframePath::eulerAnglesAt(double u) const {
  if (keys_.size() == 1) return key_euler_rad_.front();
  const Segment s = locate(u, keys_.size());
  return lerpEulerAngles(key_euler_rad_[s.i], key_euler_rad_[s.i + 1], s.t);
}

Rotation KeyframePath::evaluate(InterpolationMethod method, double u) const {
  if (keys_.size() == 1) return keys_.front();
  const Segment s = locate(u, keys_.size());
  const Rotation& a = keys_[s.i];
  const Rotation& b = keys_[s.i + 1];
  switch (method) {
    case InterpolationMethod::Slerp:
      return slerp(a, b, s.t);
    case InterpolationMethod::Nlerp:
      return Rotation::fromQuaternion(nlerp(a.quaternion(), b.quaternion(), s.t, ShortestPath::Yes));
    case InterpolationMethod::EulerLerp:
      return Rotation::fromEuler(sequence_, eulerAnglesAt(u));
    case InterpolationMethod::MatrixLerp:
      // Eq. (39): the lerped matrix is not a rotation; show its nearest rotation.
      return Rotation::fromMatrixOrthonormalized(lerpMatrices(a.matrix(), b.matrix(), s.t).matrix);
    case InterpolationMethod::Squad: {
      const double last = lastU();
      return Rotation::fromQuaternion(spline_->evaluate(std::clamp(std::isnan(u) ? 0.0 : u, 0.0, last)));
    }
  }
  return a;
}

}  // namespace rotlab
