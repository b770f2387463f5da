#include "answer_hiding.hpp"

#include <algorithm>

namespace rotlab::ui {

bool HiddenAnswer::hides(RotationForm form) const {
  if (form == RotationForm::RotationVector) form = RotationForm::AxisAngle;
  return std::find(forms.begin(), forms.end(), form) != forms.end();
}

bool HiddenAnswer::hidesEveryForm() const {
  return hides(RotationForm::Quaternion) && hides(RotationForm::Matrix) && hides(RotationForm::AxisAngle) &&
         hides(RotationForm::Euler);
}

HiddenAnswer hiddenAnswerOf(const exercise::Exercise& e) {
  using exercise::Kind;
  HiddenAnswer answer;
  switch (e.kind()) {
    case Kind::AxisAngleToEuler:
    case Kind::MatrixToHeadPitchRoll:
      answer.forms = {RotationForm::Euler};
      break;
    case Kind::EulerToMatrix:
    case Kind::BasicRotation:
      answer.forms = {RotationForm::Matrix};
      break;
    case Kind::AxisAngleToQuaternion:
      // The axis pane would print the normalized axis, a step of the solution (and near 180 deg
      // the quaternion's own numbers, sin(phi/2) n ~ n).
      answer.forms = {RotationForm::Quaternion, RotationForm::AxisAngle};
      break;
    case Kind::QuaternionAlgebra:
      answer.forms = {RotationForm::Quaternion};
      break;
    case Kind::Compose:
    case Kind::VectorOntoVector:
    case Kind::Slerp:
    case Kind::OrientToAnswer:
      answer.forms = {RotationForm::AxisAngle, RotationForm::Quaternion, RotationForm::Euler, RotationForm::Matrix};
      break;
    case Kind::RotateVector:
    case Kind::IsRotation:
    case Kind::CompleteBasis:
      break;
  }
  return answer;
}

}  // namespace rotlab::ui
