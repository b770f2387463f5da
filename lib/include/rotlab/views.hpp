#pragma once
// The explorer's views by name: its four panes and its editors. One vocabulary for the lesson
// format (`panes:`, `editors:`), the GUI's docks and scenes, `--pane` and the exports, so no
// layer keeps its own word list or maps one enum onto another.

#include <string>
#include <string_view>

namespace rotlab {

enum class Pane { Aircraft, Gimbal, Axis, Sphere };
inline constexpr Pane kAllPanes[] = {Pane::Aircraft, Pane::Gimbal, Pane::Axis, Pane::Sphere};

enum class Editor { Euler, AxisAngle, Quaternion, Matrix, Text, Keyframes, Exercise, Conventions };
inline constexpr Editor kAllEditors[] = {Editor::Euler, Editor::AxisAngle, Editor::Quaternion, Editor::Matrix,
                                         Editor::Text,  Editor::Keyframes, Editor::Exercise,   Editor::Conventions};

/// "aircraft", "gimbal", "axis", "sphere".
std::string keyword(Pane pane);
/// "euler", "axis-angle", "quaternion", "matrix", "text", "keyframes", "exercise", "conventions".
std::string keyword(Editor editor);

/// Inverse of keyword() (exact, lower case); throws InputError "'teapot' is not a pane;
/// expected one of aircraft, gimbal, axis, sphere".
Pane parsePane(std::string_view word);
/// Inverse of keyword(); throws InputError naming the word and listing the editors.
Editor parseEditor(std::string_view word);

/// "aircraft, gimbal, axis, sphere" and "euler, axis-angle, ...": the words for messages.
std::string paneKeywordList();
std::string editorKeywordList();

}  // namespace rotlab
