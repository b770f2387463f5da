#include <rotlab/ui/rotation_model.hpp>

#include "history/model_history.hpp"
#include "model_checks.hpp"
#include "staged_animation.hpp"

#include <algorithm>
#include <cmath>

namespace rotlab::ui {

namespace {

// The GUI's "near gimbal lock" band around the singular middle angle. Far wider than the
// library's 1e-9 rad: a student should see the warning while approaching the singularity.
constexpr double kDefaultGimbalBandRad = degToRad(10.0);
constexpr int kTickIntervalMs = 16;  // ~60 Hz

// Whether the middle angle is within the band of one of its singular values (0/180 deg for
// proper Euler, +-90 deg for Tait-Bryan), measured on the circle.
bool middleAngleNearLock(const EulerSequence& seq, double middle_rad, double band_rad) {
  double distance_rad = kPi;
  for (double singular_rad : seq.singularMiddleAnglesRad())
    distance_rad = std::min(distance_rad, std::abs(wrapToPi(middle_rad - singular_rad)));
  return distance_rad <= band_rad;
}

}  // namespace

std::string presetName(Preset preset) {
  switch (preset) {
    case Preset::Identity: return "Identity";
    case Preset::Eighty_deg_about_111: return "80\u00b0 about (1, 1, 1)";
    case Preset::GimbalLock: return "Gimbal lock (middle angle singular)";
    case Preset::CameraHeadPitchRoll: return "Camera head/pitch/roll (extrinsic y-x-z, eq. (7))";
    case Preset::AircraftYawPitchRoll: return "Aircraft yaw/pitch/roll (intrinsic Z-Y'-X'')";
  }
  return {};
}

RotationModel::RotationModel(QObject* parent) : QObject(parent), gimbal_band_rad_(kDefaultGimbalBandRad) {
  timer_.setInterval(kTickIntervalMs);
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &RotationModel::onTick);
  history_ = std::make_unique<ModelHistory>([this] { return editState(); },
                                            [this](const EditState& s) { applyEditState(s); });
}

RotationModel::~RotationModel() = default;

QUndoStack* RotationModel::undoStack() const { return history_->stack(); }
void RotationModel::beginGesture(const QString& label) { history_->begin(label); }
void RotationModel::endGesture() { history_->end(); }

EditState RotationModel::editState() const {
  return {rotation_, sequence_, euler_rad_, keys_, saved_keys_, key_file_path_};
}

void RotationModel::takeEditState(const EditState& s) {
  endStages();
  playing_ = false;  // undo or restore while playing pauses first
  timer_.stop();
  rotation_ = s.rotation;
  sequence_ = s.sequence;
  euler_rad_ = s.euler_angles_rad;
  keys_ = s.keyframes;
  saved_keys_ = s.saved_keyframes;
  key_file_path_ = s.keyframe_file_path;
}

void RotationModel::applyEditState(const EditState& s) {
  takeEditState(s);
  rebuildPath();
  emit changed();
}

EulerSolution RotationModel::eulerSolution() const { return rotation_.euler(sequence_); }

bool RotationModel::gimbalNearLock() const {
  // The middle angle as shown on the slider.
  return middleAngleNearLock(sequence_, euler_rad_[1], gimbal_band_rad_);
}

void RotationModel::setRotationInternal(const Rotation& rotation) {
  rotation_ = rotation;
  euler_rad_ = rotation_.euler(sequence_).angles_rad;
}

void RotationModel::setRotation(const Rotation& rotation) {
  const auto step = history_->step(tr("Set rotation"));
  endStages();
  setRotationInternal(rotation);
  emit changed();
}

void RotationModel::setEulerAnglesRad(const EulerAnglesRad& angles_rad) {
  for (double a : angles_rad) requireFinite(a, "an Euler angle");
  const auto step = history_->step(tr("Set Euler angles"));
  endStages();
  rotation_ = Rotation::fromEuler(sequence_, angles_rad);
  euler_rad_ = angles_rad;
  emit changed();
}

void RotationModel::setEulerAngleRad(int index, double angle_rad) {
  requireIndex(index, 3, "Euler angle");
  const auto step = history_->step(tr("Set Euler angle %1").arg(index + 1));
  EulerAnglesRad angles = euler_rad_;
  angles[static_cast<std::size_t>(index)] = angle_rad;
  setEulerAnglesRad(angles);
}

void RotationModel::setSequence(const EulerSequence& sequence) {
  if (sequence == sequence_) return;
  const auto step = history_->step(tr("Change sequence to %1").arg(QString::fromStdString(sequence.name())));
  endStages();
  sequence_ = sequence;
  euler_rad_ = rotation_.euler(sequence_).angles_rad;
  rebuildPath();  // Euler-angle lerp depends on the sequence
  if (!keys_.empty() && method_ == InterpolationMethod::EulerLerp && playing_) showPlayhead();
  emit changed();
}

void RotationModel::setQuaternion(const Quaternion& q) {
  const auto step = history_->step(tr("Set quaternion"));
  setRotation(Rotation::fromQuaternion(q));  // validates: zero / non-finite throw
}

void RotationModel::setAxisAngle(const Vec3& axis, double angle_rad) {
  requireFinite(angle_rad, "the angle");
  const auto step = history_->step(tr("Set axis-angle"));
  setRotation(Rotation::fromAxisAngle(axis, angle_rad));
}

void RotationModel::setFromText(const std::string& text) {
  {
    const auto step = history_->step(tr("Rotation from text"));
    const ParsedRotation parsed = parseRotation(text);
    if (parsed.form == RotationForm::Euler && parsed.sequence && parsed.values.size() == 3) {
      // Keep the angles exactly as typed (and switch to the typed sequence).
      EulerAnglesRad angles_rad{};
      for (std::size_t i = 0; i < 3; ++i)
        angles_rad[i] = parsed.radians ? parsed.values[i] : degToRad(parsed.values[i]);
      for (double a : angles_rad) requireFinite(a, "an Euler angle");
      const bool sequence_changed = !(*parsed.sequence == sequence_);
      endStages();
      sequence_ = *parsed.sequence;
      if (sequence_changed) rebuildPath();
      rotation_ = parsed.rotation;
      euler_rad_ = angles_rad;
      emit changed();
    } else {
      setRotation(parsed.rotation);
    }
  }
}

void RotationModel::applyPreset(Preset preset) {
  const auto step = history_->step(tr("Preset %1").arg(QString::fromStdString(presetName(preset))));
  switch (preset) {
    case Preset::Identity: setRotation(Rotation::identity()); return;
    case Preset::Eighty_deg_about_111: setRotation(Rotation::fromAxisAngle(Vec3(1.0, 1.0, 1.0), degToRad(80.0))); return;
    case Preset::GimbalLock: {
      const auto singular = sequence_.singularMiddleAnglesRad();
      const double middle_rad = std::max(singular[0], singular[1]);  // +90 deg or 180 deg
      setEulerAnglesRad({degToRad(30.0), middle_rad, degToRad(20.0)});
      return;
    }
    case Preset::CameraHeadPitchRoll: {
      const EulerSequence seq = cameraHeadPitchRollSequence();
      if (!(seq == sequence_)) {
        sequence_ = seq;
        rebuildPath();
      }
      setEulerAnglesRad({degToRad(30.0), degToRad(20.0), degToRad(10.0)});  // head, pitch, roll
      return;
    }
    case Preset::AircraftYawPitchRoll: {
      const EulerSequence seq = aircraftYawPitchRollSequence();
      if (!(seq == sequence_)) {
        sequence_ = seq;
        rebuildPath();
      }
      setEulerAnglesRad({degToRad(45.0), degToRad(20.0), degToRad(30.0)});  // yaw, pitch, roll
      return;
    }
  }
}

void RotationModel::setGimbalWarningBandRad(double band_rad) {
  requireFinite(band_rad, "the gimbal warning band");
  if (band_rad < 0.0) throw InputError("the gimbal warning band must not be negative");
  gimbal_band_rad_ = band_rad;
  emit changed();
}

void RotationModel::setShowStartGhost(bool show) {
  if (show == show_ghost_) return;
  show_ghost_ = show;
  emit changed();
}

void RotationModel::setTracedBodyAxis(Axis axis) {
  if (axis == traced_axis_) return;
  traced_axis_ = axis;
  emit changed();
}

// --- keyframes ---------------------------------------------------------------------------

void RotationModel::rebuildPath() {
  if (keys_.empty()) {
    path_.reset();
  } else {
    path_ = std::make_unique<KeyframePath>(keys_, sequence_);
  }
  u_ = std::clamp(u_, 0.0, lastU());
  if (keys_.size() < 2 && playing_) {
    playing_ = false;
    timer_.stop();
  }
}

void RotationModel::addKeyframe() {
  const auto step = history_->step(tr("Add keyframe"));
  keys_.push_back(rotation_);
  rebuildPath();
  u_ = lastU();  // the playhead sits on the key just added
  emit changed();
}

void RotationModel::insertKeyframe(int index, const Rotation& rotation) {
  if (index < 0 || static_cast<std::size_t>(index) > keys_.size())
    throw InputError("cannot insert a keyframe at position " + std::to_string(index));
  const auto step = history_->step(tr("Insert keyframe %1").arg(index + 1));
  keys_.insert(keys_.begin() + index, rotation);
  rebuildPath();
  emit changed();
}

void RotationModel::replaceKeyframe(int index, const Rotation& rotation) {
  requireIndex(index, keys_.size(), "keyframe");
  const auto step = history_->step(tr("Replace keyframe %1").arg(index + 1));
  keys_[static_cast<std::size_t>(index)] = rotation;
  rebuildPath();
  emit changed();
}

void RotationModel::removeKeyframe(int index) {
  requireIndex(index, keys_.size(), "keyframe");
  const auto step = history_->step(tr("Remove keyframe %1").arg(index + 1));
  keys_.erase(keys_.begin() + index);
  rebuildPath();
  emit changed();
}

void RotationModel::moveKeyframe(int from, int to) {
  requireIndex(from, keys_.size(), "keyframe");
  requireIndex(to, keys_.size(), "keyframe");
  if (from == to) return;
  const auto step = history_->step(tr("Move keyframe %1 to %2").arg(from + 1).arg(to + 1));
  const Rotation moved = keys_[static_cast<std::size_t>(from)];
  keys_.erase(keys_.begin() + from);
  keys_.insert(keys_.begin() + to, moved);
  rebuildPath();
  emit changed();
}

void RotationModel::setKeyframes(std::vector<Rotation> keys) {
  const auto step = history_->step(tr("Set keyframes"));
  if (!keys.empty()) endStages();  // the playhead's rotation is shown
  keys_ = std::move(keys);
  u_ = 0.0;
  rebuildPath();
  if (!keys_.empty()) showPlayhead();
  emit changed();
}

void RotationModel::clearKeyframes() {
  const auto step = history_->step(tr("Clear keyframes"));
  setKeyframes({});
}

bool RotationModel::keyframesModified() const { return !keys_.empty() && !sameRotations(keys_, saved_keys_); }

void RotationModel::markKeyframesSaved(const std::string& path) {
  history_->keyframesSaved(key_file_path_, path, keys_);
  saved_keys_ = keys_;
  key_file_path_ = path;
  emit changed();
}

void RotationModel::revertKeyframes() {
  // Unlike setKeyframes, the current rotation stays where it is.
  const auto step = history_->step(tr("Revert keyframes"));
  keys_ = saved_keys_;
  rebuildPath();
  emit changed();
}

RotationModel::Snapshot RotationModel::snapshot() const {
  Snapshot s;
  s.rotation = rotation_;
  s.sequence = sequence_;
  s.euler_angles_rad = euler_rad_;
  s.keyframes = keys_;
  s.method = method_;
  s.compare_all = compare_all_;
  s.looping = looping_;
  s.speed_segments_per_s = speed_;
  s.playhead_u = u_;
  s.traced_body_axis = traced_axis_;
  s.show_start_ghost = show_ghost_;
  s.gimbal_warning_band_rad = gimbal_band_rad_;
  s.keyframe_file_path = key_file_path_;
  s.saved_keyframes = saved_keys_;
  return s;
}

void RotationModel::restore(const Snapshot& s) {
  checkSnapshot(s);  // everything is checked before anything changes
  takeEditState({s.rotation, s.sequence, s.euler_angles_rad, s.keyframes, s.saved_keyframes, s.keyframe_file_path});
  method_ = s.method;
  compare_all_ = s.compare_all;
  looping_ = s.looping;
  speed_ = s.speed_segments_per_s;
  traced_axis_ = s.traced_body_axis;
  show_ghost_ = s.show_start_ghost;
  gimbal_band_rad_ = s.gimbal_warning_band_rad;
  u_ = s.playhead_u;
  rebuildPath();
  history_->clear();  // a loaded session starts a new history
  emit changed();
}

void RotationModel::goToKeyframe(int index) {
  requireIndex(index, keys_.size(), "keyframe");
  const auto step = history_->step(tr("Go to keyframe %1").arg(index + 1));
  endStages();
  u_ = static_cast<double>(index);
  setRotationInternal(keys_[static_cast<std::size_t>(index)]);
  emit changed();
}

void RotationModel::setAircraftModelPath(const std::string& path) {
  if (path == aircraft_model_path_) return;
  aircraft_model_path_ = path;
  emit changed();
}

void RotationModel::setStudiedMatrix(const Mat3& m) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (!std::isfinite(m[c][r])) throw InputError("a matrix under study needs finite entries");
  if (m == studied_matrix_) return;
  studied_matrix_ = m;
  emit changed();
}

void RotationModel::setPaneTextDpi(int dpi) {
  if (dpi < 36 || dpi > 600) throw InputError("pane text DPI " + std::to_string(dpi) + " is outside [36, 600]");
  if (dpi == pane_text_dpi_) return;
  pane_text_dpi_ = dpi;
  emit changed();
}

// --- animation ---------------------------------------------------------------------------

void RotationModel::setMethod(InterpolationMethod method) {
  if (method == method_) return;
  method_ = method;
  if (path_) showPlayhead();
  emit changed();
}

void RotationModel::setCompareAll(bool compare_all) {
  if (compare_all == compare_all_) return;
  compare_all_ = compare_all;
  emit changed();
}

void RotationModel::setMethodChoice(const MethodChoice& choice) {
  if (choice.compare_all) {
    setCompareAll(true);
    return;
  }
  setMethod(choice.method);
  setCompareAll(false);
}

void RotationModel::setMethodKeyword(const std::string& word) {
  setMethodChoice(parseMethodChoice(word));  // throws before anything changes
}

double RotationModel::lastU() const { return keys_.empty() ? 0.0 : static_cast<double>(keys_.size() - 1); }

void RotationModel::play() {
  if (keys_.size() < 2 || playing_) return;
  endStages();
  if (u_ >= lastU()) u_ = 0.0;
  playing_ = true;
  clock_.start();
  timer_.start();
  showPlayhead();
  emit changed();
}

void RotationModel::pause() {
  if (!playing_) return;
  playing_ = false;
  timer_.stop();
  emit changed();
}

void RotationModel::togglePlay() {
  if (playing_) {
    pause();
  } else {
    play();
  }
}

void RotationModel::setLooping(bool loop) {
  if (loop == looping_) return;
  looping_ = loop;
  emit changed();
}

void RotationModel::setSpeedSegmentsPerSecond(double speed) {
  requireFinite(speed, "the animation speed");
  if (!(speed > 0.0)) throw InputError("the animation speed must be positive, got " + std::to_string(speed));
  speed_ = speed;
  emit changed();
}

void RotationModel::setPlayheadU(double u) {
  requireFinite(u, "the playhead position");
  if (!path_) return;
  endStages();
  u_ = std::clamp(u, 0.0, lastU());
  showPlayhead();
  emit changed();
}

void RotationModel::showPlayhead() {
  if (!path_) return;
  rotation_ = path_->evaluate(method_, u_);
  // Euler-angle lerp moves the angles themselves; show them so the sliders glide.
  euler_rad_ = method_ == InterpolationMethod::EulerLerp ? path_->eulerAnglesAt(u_) : rotation_.euler(sequence_).angles_rad;
}

void RotationModel::advanceSeconds(double dt_s) {
  if (!path_ || keys_.size() < 2 || !std::isfinite(dt_s) || dt_s <= 0.0) return;
  const double last = lastU();
  double u = u_ + dt_s * speed_;
  if (u >= last) {
    if (looping_) {
      u = std::fmod(u, last);
    } else {
      u = last;
      playing_ = false;
      timer_.stop();
    }
  }
  u_ = u;
  showPlayhead();
  emit changed();
}

void RotationModel::advanceClock(double seconds) {
  if (stages_playing_) {
    stages_->advance(seconds);
    if (stages_->finished()) endStages();
    showStagePose();
    emit changed();
  } else if (playing_) {
    advanceSeconds(seconds);
  }
}

void RotationModel::onTick() {
  const double dt_s = static_cast<double>(clock_.restart()) / 1000.0;
  advanceClock(dt_s);
}

// --- staged animation --------------------------------------------------------------------

void RotationModel::playStages(std::vector<AnimationStage> stages, double seconds_per_stage,
                               std::optional<EulerSequence> euler_sequence) {
  if (stages.empty()) {
    stopStages();
    return;
  }
  auto animation = std::make_unique<StagedAnimation>(std::move(stages), seconds_per_stage, std::move(euler_sequence));
  pause();  // a running keyframe animation would fight this one
  stages_ = std::move(animation);
  if (const auto& seq = stages_->eulerSequence(); seq && !(*seq == sequence_)) {
    sequence_ = *seq;
    rebuildPath();  // Euler-angle lerp of the keyframes depends on the sequence
  }
  stages_playing_ = true;
  showStagePose();
  clock_.start();
  timer_.start();
  emit changed();
}

void RotationModel::endStages() {
  if (!stages_playing_) return;
  stages_playing_ = false;
  if (!playing_) timer_.stop();
}

void RotationModel::stopStages() {
  if (!stages_playing_) return;
  endStages();
  emit changed();
}

void RotationModel::showStagePose() {
  const StagedAnimation::Pose pose = stages_->pose();
  rotation_ = pose.rotation;
  euler_rad_ = pose.euler_angles_rad ? *pose.euler_angles_rad : rotation_.euler(sequence_).angles_rad;
}

RotationModel::StageProgress RotationModel::stageProgress() const {
  if (!stages_) return {};
  return {stages_->stageIndex(), stages_->stageCount(), stages_->finished()};
}

Rotation RotationModel::rotationAt(InterpolationMethod method, double u) const {
  if (!path_) return Rotation::identity();
  return path_->evaluate(method, u);
}

ViewState RotationModel::viewState() const {
  ViewState s;
  s.rotation = rotation_;
  s.sequence = sequence_;
  s.euler_angles_rad = euler_rad_;
  s.gimbal_near_lock = gimbalNearLock();
  s.gimbal_warning_band_rad = gimbal_band_rad_;
  s.show_start_ghost = show_ghost_;
  s.start_rotation = keys_.empty() ? Rotation::identity() : keys_.front();
  s.keyframes = keys_;
  s.animation_u = u_;
  s.method = method_;
  if (compare_all_) {
    s.compared_methods.assign(std::begin(kAllInterpolationMethods), std::end(kAllInterpolationMethods));
  } else {
    s.compared_methods = {method_};
  }
  s.traced_body_axis = traced_axis_;
  s.aircraft_model_path = aircraft_model_path_;
  s.studied_matrix = studied_matrix_;
  s.pane_text_dpi = pane_text_dpi_;
  s.hidden = {hidesNumbers(RotationForm::Euler), hidesNumbers(RotationForm::AxisAngle)};
  return s;
}

ViewState RotationModel::viewStateAt(double u) const {
  ViewState s = viewState();
  if (!path_ || !std::isfinite(u)) return s;
  s.animation_u = std::clamp(u, 0.0, lastU());
  s.rotation = path_->evaluate(method_, s.animation_u);
  s.euler_angles_rad = method_ == InterpolationMethod::EulerLerp ? path_->eulerAnglesAt(s.animation_u)
                                                                 : s.rotation.euler(sequence_).angles_rad;
  s.gimbal_near_lock = middleAngleNearLock(sequence_, s.euler_angles_rad[1], gimbal_band_rad_);
  return s;
}

}  // namespace rotlab::ui
