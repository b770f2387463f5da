#include "staged_animation.hpp"

#include <rotlab/interpolation.hpp>

#include <algorithm>
#include <cmath>

namespace rotlab::ui {

StagedAnimation::StagedAnimation(std::vector<AnimationStage> stages, double seconds_per_stage,
                                 std::optional<EulerSequence> euler_sequence)
    : stages_(std::move(stages)), seconds_per_stage_(seconds_per_stage), sequence_(std::move(euler_sequence)) {
  if (!std::isfinite(seconds_per_stage_) || !(seconds_per_stage_ > 0.0))
    throw InputError("the seconds per stage must be a finite positive number");
  if (stages_.empty()) throw InputError("a staged animation needs at least one stage");
  if (sequence_) {
    for (const AnimationStage& stage : stages_) {
      if (!stage.euler_angles_rad) throw InputError("a ring-by-ring animation needs the Euler angles of every stage");
      for (double a : *stage.euler_angles_rad)
        if (!std::isfinite(a)) throw InputError("an Euler angle of a stage must be a finite number");
    }
  }
}

void StagedAnimation::advance(double dt_s) {
  if (!(dt_s >= 0.0) || !std::isfinite(dt_s)) return;
  t_s_ = std::min(t_s_ + dt_s, durationSeconds());
}

int StagedAnimation::stageIndex() const {
  return std::min(static_cast<int>(t_s_ / seconds_per_stage_), stageCount() - 1);
}

StagedAnimation::Pose StagedAnimation::pose() const {
  const int n = stageCount();
  const int stage = stageIndex();
  const double u = std::clamp(t_s_ / seconds_per_stage_ - stage, 0.0, 1.0);
  const auto i = static_cast<std::size_t>(stage);
  const bool last = stage == n - 1 && u >= 1.0;
  if (sequence_) {
    // The angle path of a stage that turns one angle is one rotation about one axis (eq. (6):
    // for the moving axes R = R1 R2 R3), so the gimbal turns one ring at a time exactly.
    const EulerAnglesRad from = i == 0 ? EulerAnglesRad{0.0, 0.0, 0.0} : *stages_[i - 1].euler_angles_rad;
    const EulerAnglesRad& to = *stages_[i].euler_angles_rad;
    EulerAnglesRad a = from;
    for (std::size_t k = 0; k < 3; ++k) a[k] += u * (to[k] - from[k]);
    return {Rotation::fromEuler(*sequence_, a), a};
  }
  if (last) return {stages_[i].rotation, std::nullopt};  // exactly the result, not slerp's rounding
  const Rotation from = i == 0 ? Rotation::identity() : stages_[i - 1].rotation;
  return {slerp(from, stages_[i].rotation, u), std::nullopt};
}

}  // namespace rotlab::ui
