// Pane and editor words (views.hpp).
#include <rotlab/views.hpp>

#include <rotlab/error.hpp>

#include <array>
#include <utility>

namespace rotlab {

namespace {

constexpr std::size_t kMaxWordInMessage = 40;

constexpr std::array<std::pair<Pane, const char*>, 4> kPaneWords = {{
    {Pane::Aircraft, "aircraft"}, {Pane::Gimbal, "gimbal"}, {Pane::Axis, "axis"}, {Pane::Sphere, "sphere"}}};

constexpr std::array<std::pair<Editor, const char*>, 8> kEditorWords = {{{Editor::Euler, "euler"},
                                                                         {Editor::AxisAngle, "axis-angle"},
                                                                         {Editor::Quaternion, "quaternion"},
                                                                         {Editor::Matrix, "matrix"},
                                                                         {Editor::Text, "text"},
                                                                         {Editor::Keyframes, "keyframes"},
                                                                         {Editor::Exercise, "exercise"},
                                                                         {Editor::Conventions, "conventions"}}};

template <typename Enum, std::size_t N>
std::string wordOf(const std::array<std::pair<Enum, const char*>, N>& words, Enum e) {
  for (const auto& [value, word] : words)
    if (value == e) return word;
  return words.front().second;
}

/// "a, b, c".
template <typename Enum, std::size_t N>
std::string listOf(const std::array<std::pair<Enum, const char*>, N>& words) {
  std::string list;
  for (std::size_t k = 0; k < N; ++k) list += (k == 0 ? "" : ", ") + std::string(words[k].second);
  return list;
}

template <typename Enum, std::size_t N>
Enum parseWord(const std::array<std::pair<Enum, const char*>, N>& words, std::string_view word, const char* what) {
  for (const auto& [value, w] : words)
    if (word == w) return value;
  throw InputError("'" + std::string(word.substr(0, kMaxWordInMessage)) + "' is not " + what + "; expected one of " +
                   listOf(words));
}

}  // namespace

std::string keyword(Pane pane) { return wordOf(kPaneWords, pane); }
std::string keyword(Editor editor) { return wordOf(kEditorWords, editor); }
Pane parsePane(std::string_view word) { return parseWord(kPaneWords, word, "a pane"); }
Editor parseEditor(std::string_view word) { return parseWord(kEditorWords, word, "an editor"); }
std::string paneKeywordList() { return listOf(kPaneWords); }
std::string editorKeywordList() { return listOf(kEditorWords); }

}  // namespace rotlab
