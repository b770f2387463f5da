#pragma once
// The forms in which each kind of exercise asks for its answer (hidden_answer.hpp): what the
// screen must not show while the exercise is posed.

#include <rotlab/ui/hidden_answer.hpp>

#include <rotlab/exercise/exercise.hpp>

namespace rotlab::ui {

/// Kinds 1 and 3: the Euler angles, in every sequence (one sequence's angles are a few lines
/// from another's, and at gimbal lock they may coincide), the aircraft's too; 2 and 4: the matrix; 5 and 6: the
/// quaternion (kind 6 also its norm); 8, 9, 10 and 13: the rotation in every form (any form is an
/// answer, and the explorer composes, interpolates and converts; kind 13 is answered by turning
/// the aircraft, which the panes draw); 7, 11 and 12: none (no pane
/// or editor shows a rotated vector, a classification or a completed basis as numbers).
HiddenAnswer hiddenAnswerOf(const exercise::Exercise& exercise);

}  // namespace rotlab::ui
