#pragma once
// StagedAnimation: the arithmetic of RotationModel's staged animation (the model owns it and
// its clock). Stage i runs from the end of stage i-1 (the identity for the first) to stages[i]
// in seconds_per_stage: slerp between the stage rotations, or, ring by ring, the Euler angles
// of a sequence lerped (the first stage from zero angles). No Qt.

#include <rotlab/ui/rotation_model.hpp>

#include <optional>
#include <vector>

namespace rotlab::ui {

class StagedAnimation {
 public:
  /// Throws InputError for seconds_per_stage not finite and > 0, for no stages, or for a
  /// sequence given while a stage lacks its angles.
  StagedAnimation(std::vector<AnimationStage> stages, double seconds_per_stage,
                  std::optional<EulerSequence> euler_sequence);

  /// What the model shows at the current time.
  struct Pose {
    Rotation rotation;
    std::optional<EulerAnglesRad> euler_angles_rad;  // ring by ring: the angles as lerped
  };
  Pose pose() const;
  /// Moves the time on by dt_s (ignored unless finite and >= 0), up to the end.
  void advance(double dt_s);
  bool finished() const { return t_s_ >= durationSeconds(); }
  double durationSeconds() const { return seconds_per_stage_ * static_cast<double>(stages_.size()); }
  /// The stage the time is in (the last one at the end).
  int stageIndex() const;
  int stageCount() const { return static_cast<int>(stages_.size()); }
  const std::optional<EulerSequence>& eulerSequence() const { return sequence_; }

 private:
  std::vector<AnimationStage> stages_;
  double seconds_per_stage_;
  std::optional<EulerSequence> sequence_;
  double t_s_ = 0.0;
};

}  // namespace rotlab::ui
