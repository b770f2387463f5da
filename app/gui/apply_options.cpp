#include "apply_options.hpp"

#include "keyframe_file.hpp"
#include <rotlab/ui/rotation_model.hpp>

#include <QFileInfo>

#include <string>

namespace rotlab::gui {

void applyFirstStartState(ui::RotationModel& model) {
  // Not the identity: in ZXZ, the lecture's first sequence and the model's default, the
  // identity has its middle angle at the singular 0 and opens on a gimbal-lock warning. The
  // shipped lecture's Euler-angle step (lessons/lecture.md) uses z-x'-z'' 45, 30, 20 deg: three
  // clearly different nonzero angles, so the aircraft is turned, pitched and banked, the three
  // gimbal rings stand apart, and the middle angle is 20 deg outside the 10 deg warning band.
  model.setSequence(EulerSequence::parse(kFirstStartSequence));
  model.setEulerAnglesRad({degToRad(kFirstStartEulerDeg[0]), degToRad(kFirstStartEulerDeg[1]),
                           degToRad(kFirstStartEulerDeg[2])});
}

void applyOptionsToModel(ui::RotationModel& model, const GuiOptions& o, const std::function<void()>& before_keyframes) {
  if (o.keyframes_path) {
    const QString path = QString::fromStdString(*o.keyframes_path);
    const ui::KeyframeSet set = ui::loadKeyframeFile(path);
    if (before_keyframes) before_keyframes();
    if (set.sequence) model.setSequence(*set.sequence);
    if (set.method) model.setMethod(*set.method);
    model.setKeyframes(set.keys);
    model.markKeyframesSaved(QFileInfo(path).absoluteFilePath().toStdString());
    if (o.render) model.setCompareAll(true);  // a picture shows every method unless --method says
  }
  if (o.method) model.setMethodKeyword(*o.method);
  if (o.rotation_text) {
    try {
      model.setFromText(*o.rotation_text);
    } catch (const InputError& e) {
      throw InputError(std::string("--rotation: ") + e.what());
    }
  }
  if (o.sequence) model.setSequence(EulerSequence::parse(*o.sequence));
  if (o.playhead_u) {
    if (model.keyframes().empty()) throw InputError("--u needs --keyframes");
    if (*o.playhead_u < 0.0 || *o.playhead_u > model.lastU())
      throw InputError("--u " + formatNumberExact(*o.playhead_u) + " is outside [0, " + formatNumberExact(model.lastU()) + "]");
    model.setPlayheadU(*o.playhead_u);
  }
}

}  // namespace rotlab::gui
