#pragma once
// The Exercise panel's formulas typeset as the lesson typesets them: the engine writes its
// questions and worked solutions as plain Unicode text ("R = R_z(r) R_x(p) R_y(h)", "R32 = sin p",
// "q_B q_A"); here each subscripted name (and each matrix entry name R32) goes through the
// lesson's TeX renderer (lesson::mathToHtml: R_z, R_{32}), everything else is HTML-escaped, and
// a formula's brackets never break across lines: inside a bracket that follows a name
// ("cos(h + r)", "R_y(−θ)") or holds only numbers ("(1, 1, 0)") the spaces are non-breaking.

#include <rotlab/exercise/solution.hpp>

#include <QString>

#include <string>

namespace rotlab::ui {

/// An exercise's question as rich-text HTML: its title in bold, its text typeset, the matrix
/// it gives (kinds 3 and 11) between ⎡ ⎢ ⎣ brackets.
QString statementHtml(const exercise::Statement& statement);

/// Plain text as rich-text HTML: escaped, line breaks as <br> (no typesetting).
QString plainTextHtml(const std::string& plain);

/// One line or paragraph of engine text as rich-text HTML (no <p>; line breaks become <br>).
QString typesetExerciseText(const std::string& plain);

/// A worked solution as rich-text HTML: each step's heading in bold, its lines typeset, and
/// each matrix (three rows between ⎡ ⎢ ⎣ brackets) as a table of fixed-width rows beside its
/// typeset name (the columns of numbers line up); the answer last.
QString solutionHtml(const exercise::Solution& solution);

}  // namespace rotlab::ui
