// RotationModel: the posed exercise's hidden answer (hidden_answer.hpp).
#include <rotlab/ui/rotation_model.hpp>

namespace rotlab::ui {

void RotationModel::hideAnswer(const HiddenAnswer& answer) {
  hidden_answer_ = answer;
  answer_revealed_ = false;
  emit changed();
}

void RotationModel::revealAnswer() {
  if (!answerHidden()) return;
  answer_revealed_ = true;
  emit changed();
}

void RotationModel::clearHiddenAnswer() {
  if (!hidden_answer_) return;
  const bool was_hidden = answerHidden();
  hidden_answer_.reset();
  answer_revealed_ = false;
  if (was_hidden) emit changed();
}

}  // namespace rotlab::ui
