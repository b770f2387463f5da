// Personal variants: reproducible draws per student, and the degenerate variants left out.
#include "kinds.hpp"

#include <rotlab/angle.hpp>
#include <rotlab/exercise/variants.hpp>
#include <rotlab/interpolation.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rotlab::exercise {

using namespace detail;

namespace {

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xCBF29CE484222325ULL;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001B3ULL;
  }
  return h;
}

constexpr int kMaxDraws = 1000;

std::string numbers(const std::vector<double>& values) {
  std::string s;
  for (const double v : values) s += (s.empty() ? "" : ", ") + formatNumberExact(v);
  return s;
}
std::string quaternionAnswer(const Quaternion& q) { return "quat " + numbers(wxyz(q)); }
std::vector<double> reversed(std::vector<double> v) {
  std::reverse(v.begin(), v.end());
  return v;
}
std::vector<double> scalarLast(const std::vector<double>& q) { return {q[1], q[2], q[3], q[0]}; }

/// The key of `e` with other parameters: what a student who solved the wrong exercise answers.
template <class P, class Change>
std::vector<double> valuesWith(const Exercise& e, Change change) {
  Exercise changed = e;
  change(changed.as<P>());
  return solve(changed).values;
}

// At gimbal lock (a variant asked for with allow_gimbal_lock) the angles' order and the arcsin
// branch are no mistakes: only h + r (or h − r) is fixed, p = 90° is its own other branch, and
// the reversed angles often name the same rotation. Those mistakes are left out there.
struct Mistakes {
  const Exercise& e;
  const Key& key;
  std::vector<MistakenAnswer> out;

  void add(Mistake m, std::string answer) { out.push_back({m, std::move(answer)}); }

  void operator()(const AxisAngleToEuler& p) {
    add(Mistake::IntrinsicExtrinsicSwapped, numbers(valuesWith<AxisAngleToEuler>(e, [&](auto& c) { c.sequence = otherKind(p.sequence); })));
    if (!key.gimbal_lock) add(Mistake::AnglesInWrongOrder, numbers(reversed(key.values)));  // no mistake at gimbal lock (above)
    add(Mistake::SignOrHandedness, numbers(valuesWith<AxisAngleToEuler>(e, [&](auto& c) { c.angle_rad = -p.angle_rad; })));
  }
  void operator()(const EulerToMatrix& p) {
    add(Mistake::IntrinsicExtrinsicSwapped, numbers(valuesWith<EulerToMatrix>(e, [&](auto& c) { c.sequence = otherKind(p.sequence); })));
    add(Mistake::TransposedMatrix, numbers(rowsOf(glm::transpose(key.rotation->matrix()))));
    add(Mistake::AnglesInWrongOrder, numbers(valuesWith<EulerToMatrix>(e, [&](auto& c) {
          c.angles_rad = {p.angles_rad[2], p.angles_rad[1], p.angles_rad[0]};
        })));
  }
  void operator()(const MatrixToHeadPitchRoll& p) {
    add(Mistake::TransposedMatrix, numbers(valuesWith<MatrixToHeadPitchRoll>(e, [&](auto& c) { c.matrix = glm::transpose(p.matrix); })));
    if (key.gimbal_lock) return;  // no mistake at gimbal lock (above)
    add(Mistake::AnglesInWrongOrder, numbers(reversed(key.values)));
    const double half_turn = e.radians ? std::numbers::pi : 180.0;  // eq. (9): p and 180° − p share R32
    add(Mistake::OtherArcsinBranch, numbers({key.values[0], half_turn - key.values[1], key.values[2]}));
  }
  void operator()(const BasicRotation& p) {
    add(Mistake::TransposedMatrix, numbers(valuesWith<BasicRotation>(e, [&](auto& c) { c.angle_rad = -p.angle_rad; })));
  }
  void operator()(const AxisAngleToQuaternion& p) {
    const Vec3 n = glm::normalize(p.axis);
    add(Mistake::HalfAngleForgotten, numbers({std::cos(p.angle_rad), std::sin(p.angle_rad) * n.x, std::sin(p.angle_rad) * n.y,
                                              std::sin(p.angle_rad) * n.z}));
    const double c = std::cos(p.angle_rad / 2), s = std::sin(p.angle_rad / 2);
    add(Mistake::AxisNotNormalized, numbers({c, s * p.axis.x, s * p.axis.y, s * p.axis.z}));
    add(Mistake::SignOrHandedness, numbers({c, -s * n.x, -s * n.y, -s * n.z}));
    add(Mistake::ScalarLast, numbers(scalarLast(key.values)));
  }
  void operator()(const QuaternionAlgebra& p) {
    switch (p.operation) {
      case QuaternionOperation::Product: add(Mistake::CompositionOrder, numbers(wxyz(p.p * p.q))); break;
      case QuaternionOperation::Norm: add(Mistake::SquareRootForgotten, numbers({p.q.squaredNorm()})); break;
      case QuaternionOperation::Inverse: add(Mistake::NormDivisionForgotten, numbers(wxyz(p.q.conjugate()))); break;
      case QuaternionOperation::Conjugate: break;
    }
    if (key.values.size() == 4) add(Mistake::ScalarLast, numbers(scalarLast(key.values)));
  }
  void operator()(const RotateVector& p) {
    const Vec3 v = p.q.normalized().conjugate().rotate(p.vector);  // q* x q: the inverse rotation
    add(Mistake::TransposedMatrix, numbers({v.x, v.y, v.z}));
  }
  void operator()(const Compose& p) {
    add(Mistake::CompositionOrder, quaternionAnswer((p.first.rotation() * p.then.rotation()).quaternion()));
  }
  void operator()(const VectorOntoVector& p) {
    Exercise swapped = e;
    swapped.as<VectorOntoVector>() = VectorOntoVector{p.to, p.from};
    add(Mistake::TransposedMatrix, quaternionAnswer(solve(swapped).rotation->quaternion()));
  }
  void operator()(const Slerp& p) {
    const Quaternion a = p.from.normalized(), b = p.to.normalized();
    const ShortestPath path = p.shortest ? ShortestPath::Yes : ShortestPath::No;
    add(Mistake::InterpolationDirection, numbers(wxyz(slerp(a, b, 1.0 - p.t, path))));
    add(Mistake::NlerpInsteadOfSlerp, numbers(wxyz(nlerp(a, b, p.t, path))));
    if (p.shortest && dot(a, b) < 0) add(Mistake::LongArc, numbers(wxyz(slerp(a, b, p.t, ShortestPath::No))));
    add(Mistake::ScalarLast, numbers(scalarLast(key.values)));
  }
  void operator()(const IsRotation&) {}
  void operator()(const CompleteBasis& p) {  // t = r × s with r as written (eq. (15) on an axis not normalized)
    const Vec3 s_unit{key.values[0], key.values[1], key.values[2]};
    const Vec3 t = glm::cross(p.axis, s_unit);
    add(Mistake::AxisNotNormalized, numbers({s_unit.x, s_unit.y, s_unit.z, t.x, t.y, t.z}));
  }
  void operator()(const OrientToAnswer& p) {  // turned the wrong way; the turns in the other order
    add(Mistake::SignOrHandedness, quaternionAnswer(key.rotation->inverse().quaternion()));
    if (const std::optional<Rotation> swapped = orientSwappedOrder(p))
      add(Mistake::IntrinsicExtrinsicSwapped, quaternionAnswer(swapped->quaternion()));
  }
};

}  // namespace

std::vector<MistakenAnswer> typicalMistakeAnswers(const Exercise& exercise) {
  const Key key = solve(exercise);
  Mistakes m{exercise, key, {}};
  std::visit(m, exercise.parameters);
  return std::move(m.out);
}

std::optional<std::string> degeneracy(const Exercise& exercise, bool allow_gimbal_lock) {
  const Key key = solve(exercise);
  if (key.gimbal_lock && !allow_gimbal_lock) return "gimbal lock";
  for (const MistakenAnswer& m : typicalMistakeAnswers(exercise)) {
    try {
      if (check(exercise, key, m.answer).correct)
        return "a typical mistake (" + std::string(info(m.mistake).title) + ") gives an answer the checker accepts";
    } catch (const AnswerError&) {
      // a mistaken answer the checker cannot read is not accepted either
    }
  }
  return std::nullopt;
}

std::uint64_t studentSeed(std::uint64_t seed, std::string_view student_id) { return splitmix64(seed ^ fnv1a64(student_id)); }

std::vector<Exercise> personalExercises(const VariantOptions& options, const std::string& student_id) {
  if (options.count < 1 || options.count > kMaxSheetExercises)
    throw InputError("the exercise count must be 1-" + std::to_string(kMaxSheetExercises) + ", got " + std::to_string(options.count));
  const std::vector<Kind>& kinds = options.kinds.empty() ? allKinds() : options.kinds;
  const std::uint64_t base = studentSeed(options.seed, student_id);
  std::vector<Exercise> out;
  for (int i = 0; i < options.count; ++i) {
    const Kind kind = kinds[static_cast<std::size_t>(i) % kinds.size()];
    for (int draw = 0;; ++draw) {
      if (draw == kMaxDraws)
        throw InputError("no variant of " + kindName(kind) + " for the student '" + student_id + "' without a degenerate case in " +
                    std::to_string(kMaxDraws) + " draws");
      const std::uint64_t seed = splitmix64(base + (static_cast<std::uint64_t>(i) << 20) + static_cast<std::uint64_t>(draw));
      Exercise e = generate(kind, seed, std::to_string(i + 1));
      if (degeneracy(e, options.allow_gimbal_lock)) continue;
      e.student = student_id;
      out.push_back(std::move(e));
      break;
    }
  }
  return out;
}

}  // namespace rotlab::exercise
