#pragma once
// RotationModel: the single source of truth of the explorer. Every editor and pane observes it
// through its one changed() signal and edits it only through its setters. Each setter
// validates its input: a refused value throws rotlab::InputError (or returns the message, for
// text) and leaves the model untouched, so no NaN ever gets in. All angles in this interface
// are radians (names say so); the widgets convert to degrees for people.
// Every edit of the rotation, the sequence or the keyframes through the setters is one step
// of the undo history (undoStack()); the clock, the playhead and restore() record none.

#include <rotlab/animation.hpp>
#include <rotlab/ui/hidden_answer.hpp>
#include <rotlab/ui/view_state.hpp>

#include <rotlab/rotlab.hpp>

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

#include <memory>
#include <optional>
#include <string>
#include <vector>

class QUndoStack;

namespace rotlab::ui {

/// The presets of the "Presets" menu.
enum class Preset {
  Identity,
  Eighty_deg_about_111,   // 80 deg about (1,1,1), the lecture's exercise
  GimbalLock,             // middle angle of the chosen sequence at its singular value
  CameraHeadPitchRoll,    // switches to extrinsic yxz, eq. (7)
  AircraftYawPitchRoll,   // switches to intrinsic ZYX, figure 3
};
std::string presetName(Preset preset);
inline constexpr Preset kAllPresets[] = {Preset::Identity, Preset::Eighty_deg_about_111, Preset::GimbalLock,
                                         Preset::CameraHeadPitchRoll, Preset::AircraftYawPitchRoll};

/// One stage of a staged animation: the rotation reached at its end, from the previous stage's
/// (the identity before the first). Ring by ring, also its angles in the animation's sequence.
struct AnimationStage {
  Rotation rotation;
  std::optional<EulerAnglesRad> euler_angles_rad;
};

class StagedAnimation;
class ModelHistory;
struct EditState;

class RotationModel : public QObject {
  Q_OBJECT

 public:
  explicit RotationModel(QObject* parent = nullptr);
  ~RotationModel() override;

  // --- the current rotation -------------------------------------------------------------
  const Rotation& rotation() const { return rotation_; }
  const EulerSequence& sequence() const { return sequence_; }
  /// The angles of the chosen sequence as last edited (or extracted), radians.
  const EulerAnglesRad& eulerAnglesRad() const { return euler_rad_; }
  /// The full extraction of the current rotation in the chosen sequence (branches, lock).
  EulerSolution eulerSolution() const;
  bool gimbalNearLock() const;
  double gimbalWarningBandRad() const { return gimbal_band_rad_; }

  /// Sets the rotation from anywhere but the Euler sliders; the Euler angles are re-extracted.
  void setRotation(const Rotation& rotation);
  /// From the Euler editor: the angles are kept exactly as given (no jump between branches).
  /// Throws InputError for a non-finite angle.
  void setEulerAnglesRad(const EulerAnglesRad& angles_rad);
  void setEulerAngleRad(int index, double angle_rad);
  /// Changes the sequence; the angles are re-extracted for the same rotation.
  void setSequence(const EulerSequence& sequence);
  /// Throws InputError for a zero or non-finite quaternion (normalized otherwise).
  void setQuaternion(const Quaternion& q);
  /// Throws InputError for a zero or non-finite axis or a non-finite angle.
  void setAxisAngle(const Vec3& axis, double angle_rad);
  /// The library's text form; throws the parser's InputError on refusal (model unchanged).
  void setFromText(const std::string& text);
  void applyPreset(Preset preset);
  /// Throws InputError for a negative or non-finite band.
  void setGimbalWarningBandRad(double band_rad);

  // --- an exercise's answer, hidden while it is posed (hidden_answer.hpp) ----------------
  /// Poses an answer to hide (replacing any other): until revealAnswer() or
  /// clearHiddenAnswer(), hidesNumbers() says which numbers show as kHiddenNumber. No undo step.
  void hideAnswer(const HiddenAnswer& answer);
  /// The answer was checked correct or the solution asked for: every number shows again.
  void revealAnswer();
  /// Nothing is posed any more (e.g. a lesson step without an exercise).
  void clearHiddenAnswer();
  /// An answer is posed and not revealed.
  bool answerHidden() const { return hidden_answer_.has_value() && !answer_revealed_; }
  /// Whether a number of `form` (Euler angles: in any sequence) shows as kHiddenNumber now.
  bool hidesNumbers(RotationForm form) const { return answerHidden() && hidden_answer_->hides(form); }
  /// Some form is hidden (for what prints the rotation in several forms, e.g. code snippets).
  bool hidesSomeNumbers() const { return answerHidden() && !hidden_answer_->forms.empty(); }

  // --- undo/redo --------------------------------------------------------------------------
  /// The history of the edits (the model owns it): each a step named in words, e.g. "Add
  /// keyframe". Undo and redo restore the exact previous state, pausing playback first.
  QUndoStack* undoStack() const;
  /// Every change between beginGesture and its endGesture is one step named `label` (a drag
  /// in a pane, a slider press..release). Calls nest (the outermost label wins); endGesture
  /// without a begin does nothing; a gesture that changed nothing records nothing.
  void beginGesture(const QString& label);
  void endGesture();

  // --- display options ------------------------------------------------------------------
  bool showStartGhost() const { return show_ghost_; }
  void setShowStartGhost(bool show);
  Axis tracedBodyAxis() const { return traced_axis_; }
  void setTracedBodyAxis(Axis axis);
  /// The aircraft pane's model file ("" for the built-in aircraft). The aircraft scene reads
  /// it (AircraftScene::loadModel() checks a file before the window sets it here).
  const std::string& aircraftModelPath() const { return aircraft_model_path_; }
  void setAircraftModelPath(const std::string& path);
  /// A lesson's matrix under study (any finite matrix; identity when the step has none).
  /// Throws InputError for a non-finite entry.
  void setStudiedMatrix(const Mat3& m);
  /// The panes' text DPI: kDeskPaneTextDpi, or lesson_theme::kPaneTextDpi in the lecture hall.
  /// Throws InputError unless in [36, 600].
  void setPaneTextDpi(int dpi);

  // --- keyframes --------------------------------------------------------------------------
  const std::vector<Rotation>& keyframes() const { return keys_; }
  void addKeyframe();                           // appends the current rotation
  void insertKeyframe(int index, const Rotation& rotation);
  void replaceKeyframe(int index, const Rotation& rotation);  // throws InputError for a bad index
  void removeKeyframe(int index);
  void moveKeyframe(int from, int to);
  void setKeyframes(std::vector<Rotation> keys);
  void clearKeyframes();
  /// Makes key `index` the current rotation (and puts the playhead on it).
  void goToKeyframe(int index);

  // --- the keyframes' file (no lost work) -------------------------------------------------
  /// The file the keyframes were last loaded from or saved to; empty for none.
  const std::string& keyframeFilePath() const { return key_file_path_; }
  /// The keyframes as that file holds them (the demo set when it was loaded; else empty).
  const std::vector<Rotation>& savedKeyframes() const { return saved_keys_; }
  /// Whether the keyframes differ (exactly) from savedKeyframes(). An empty set is never
  /// "modified": there is nothing to lose.
  bool keyframesModified() const;
  /// The current keyframes are what `path` holds now (after a load or save); an empty path
  /// for a built-in set such as the demo (nothing to save, it can be loaded again).
  void markKeyframesSaved(const std::string& path);
  /// Back to savedKeyframes() (the user discarded the changes).
  void revertKeyframes();

  // --- the whole state at once (the session file) -----------------------------------------
  struct Snapshot {
    Rotation rotation;
    EulerSequence sequence = EulerSequence::parse("ZXZ");
    EulerAnglesRad euler_angles_rad{0.0, 0.0, 0.0};
    std::vector<Rotation> keyframes;
    InterpolationMethod method = InterpolationMethod::Slerp;
    bool compare_all = false;
    bool looping = true;
    double speed_segments_per_s = 0.5;
    double playhead_u = 0.0;
    Axis traced_body_axis = Axis::X;
    bool show_start_ghost = true;
    double gimbal_warning_band_rad = 0.0;
    std::string keyframe_file_path;
    std::vector<Rotation> saved_keyframes;
  };
  /// Everything a session restores (never the playing state: a restored window is paused).
  Snapshot snapshot() const;
  /// Takes a snapshot over exactly (the angles as given, not re-extracted). Checks everything
  /// first and throws InputError naming the bad value; the model is then unchanged.
  void restore(const Snapshot& snapshot);

  // --- animation --------------------------------------------------------------------------
  InterpolationMethod method() const { return method_; }
  void setMethod(InterpolationMethod method);
  bool compareAll() const { return compare_all_; }
  void setCompareAll(bool compare_all);
  /// The command line's and the lesson's `method`: "all" compares every method (the driving
  /// method unchanged), one method is shown alone.
  void setMethodChoice(const MethodChoice& choice);
  /// The same from its word (parseMethodChoice); throws InputError naming an unknown word,
  /// the model is then unchanged.
  void setMethodKeyword(const std::string& word);
  bool isPlaying() const { return playing_; }
  void play();   // needs at least two keys; from the start if the playhead is at the end
  void pause();
  void togglePlay();
  bool looping() const { return looping_; }
  void setLooping(bool loop);
  /// Playback speed in keyframe segments per second (1 = one key to the next per second).
  double speedSegmentsPerSecond() const { return speed_; }
  void setSpeedSegmentsPerSecond(double speed);  // throws InputError unless finite and > 0
  double playheadU() const { return u_; }
  double lastU() const;  // keys - 1 (0 without keys)
  /// Scrubbing: moves the playhead (clamped to [0, lastU()]) and shows that rotation.
  void setPlayheadU(double u);
  /// Advances the keyframe animation by a time step (for exports; the clock calls it).
  void advanceSeconds(double dt_s);
  /// The model's one clock: moves whatever plays (the keyframes or a staged animation) on by
  /// `seconds`. The timer's tick calls it; tests call it to drive time.
  void advanceClock(double seconds);

  // --- staged animation (never touches the keyframes) -----------------------------------
  /// Plays the stages one after the other, each in seconds_per_stage: slerp between the stage
  /// rotations, or, with euler_sequence, the angles of that sequence lerped (the sequence is
  /// set, the gimbal turns ring by ring). Pauses keyframe playback; play() and every edit of
  /// the rotation or the sequence stop it. Throws InputError for seconds_per_stage not finite
  /// and > 0, or for a missing angle with a sequence; nothing to play for no stages.
  void playStages(std::vector<AnimationStage> stages, double seconds_per_stage,
                  std::optional<EulerSequence> euler_sequence = std::nullopt);
  bool isPlayingStages() const { return stages_playing_; }
  void stopStages();
  /// Where the staged animation is (or stopped): stage_index is -1 before any.
  struct StageProgress {
    int stage_index = -1;
    int stage_count = 0;
    bool finished = false;  // reached the end of the last stage
  };
  StageProgress stageProgress() const;
  /// The rotation at playhead u for a method (current keys and sequence); identity if none.
  Rotation rotationAt(InterpolationMethod method, double u) const;

  ViewState viewState() const;
  /// What viewState() would be with the playhead at u (nothing changes): for exports.
  ViewState viewStateAt(double u) const;

 signals:
  /// Anything changed. Observers re-read what they show.
  void changed();

 private:
  void rebuildPath();
  void showPlayhead();  // sets rotation and angles from the playhead
  void setRotationInternal(const Rotation& rotation);
  void onTick();
  void showStagePose();
  void endStages();  // stops a staged animation without a signal (the caller emits)
  EditState editState() const;                  // what an undo step records
  void applyEditState(const EditState& state);  // an undo or redo
  void takeEditState(const EditState& state);   // stops the clock, sets what an undo step records

  Rotation rotation_;
  EulerSequence sequence_ = EulerSequence::parse("ZXZ");
  EulerAnglesRad euler_rad_{0.0, 0.0, 0.0};
  double gimbal_band_rad_;
  bool show_ghost_ = true;
  Axis traced_axis_ = Axis::X;
  std::string aircraft_model_path_;
  Mat3 studied_matrix_{1.0};
  int pane_text_dpi_ = kDeskPaneTextDpi;

  std::vector<Rotation> keys_;
  std::vector<Rotation> saved_keys_;  // what key_file_path_ holds (the baseline)
  std::string key_file_path_;
  std::unique_ptr<KeyframePath> path_;
  InterpolationMethod method_ = InterpolationMethod::Slerp;
  bool compare_all_ = false;
  bool playing_ = false;
  bool looping_ = true;
  double speed_ = 0.5;
  double u_ = 0.0;
  std::unique_ptr<StagedAnimation> stages_;
  bool stages_playing_ = false;
  QTimer timer_;
  QElapsedTimer clock_;
  std::unique_ptr<ModelHistory> history_;
  std::optional<HiddenAnswer> hidden_answer_;
  bool answer_revealed_ = false;
};

}  // namespace rotlab::ui
