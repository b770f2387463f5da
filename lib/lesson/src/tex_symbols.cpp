// The command tables of the TeX subset: symbols, function names, accents, blackboard letters
// and the matrix environments (tex_tree.hpp).
#include "tex_tree.hpp"

#include <algorithm>
#include <array>

namespace rotlab::lesson::detail::tex {

Node atom(AtomKind kind, std::string html) {
  Node n;
  n.kind = NodeKind::Atom;
  n.atom = kind;
  n.html = std::move(html);
  return n;
}

const std::unordered_map<std::string_view, Symbol>& symbols() {
  static const std::unordered_map<std::string_view, Symbol> table = {
      // Greek: lowercase italic like TeX, uppercase upright.
      {"alpha", {"α", AtomKind::Letter}}, {"beta", {"β", AtomKind::Letter}},
      {"gamma", {"γ", AtomKind::Letter}}, {"delta", {"δ", AtomKind::Letter}},
      {"epsilon", {"ϵ", AtomKind::Letter}}, {"varepsilon", {"ε", AtomKind::Letter}},
      {"zeta", {"ζ", AtomKind::Letter}}, {"eta", {"η", AtomKind::Letter}},
      {"theta", {"θ", AtomKind::Letter}}, {"vartheta", {"ϑ", AtomKind::Letter}},
      {"iota", {"ι", AtomKind::Letter}}, {"kappa", {"κ", AtomKind::Letter}},
      {"lambda", {"λ", AtomKind::Letter}}, {"mu", {"μ", AtomKind::Letter}},
      {"nu", {"ν", AtomKind::Letter}}, {"xi", {"ξ", AtomKind::Letter}},
      {"omicron", {"ο", AtomKind::Letter}}, {"pi", {"π", AtomKind::Letter}},
      {"varpi", {"ϖ", AtomKind::Letter}}, {"rho", {"ρ", AtomKind::Letter}},
      {"varrho", {"ϱ", AtomKind::Letter}}, {"sigma", {"σ", AtomKind::Letter}},
      {"varsigma", {"ς", AtomKind::Letter}}, {"tau", {"τ", AtomKind::Letter}},
      {"upsilon", {"υ", AtomKind::Letter}}, {"phi", {"ϕ", AtomKind::Letter}},
      {"varphi", {"φ", AtomKind::Letter}}, {"chi", {"χ", AtomKind::Letter}},
      {"psi", {"ψ", AtomKind::Letter}}, {"omega", {"ω", AtomKind::Letter}},
      {"Gamma", {"Γ", AtomKind::Ordinary}}, {"Delta", {"Δ", AtomKind::Ordinary}},
      {"Theta", {"Θ", AtomKind::Ordinary}}, {"Lambda", {"Λ", AtomKind::Ordinary}},
      {"Xi", {"Ξ", AtomKind::Ordinary}}, {"Pi", {"Π", AtomKind::Ordinary}},
      {"Sigma", {"Σ", AtomKind::Ordinary}}, {"Upsilon", {"Υ", AtomKind::Ordinary}},
      {"Phi", {"Φ", AtomKind::Ordinary}}, {"Psi", {"Ψ", AtomKind::Ordinary}},
      {"Omega", {"Ω", AtomKind::Ordinary}},
      // Binary operators and relations (spaced when they stand between two operands).
      {"cdot", {"·", AtomKind::Operator}}, {"times", {"×", AtomKind::Operator}},
      {"pm", {"±", AtomKind::Operator}}, {"mp", {"∓", AtomKind::Operator}},
      {"le", {"≤", AtomKind::Operator}}, {"leq", {"≤", AtomKind::Operator}},
      {"ge", {"≥", AtomKind::Operator}}, {"geq", {"≥", AtomKind::Operator}},
      {"ne", {"≠", AtomKind::Operator}}, {"neq", {"≠", AtomKind::Operator}},
      {"approx", {"≈", AtomKind::Operator}}, {"equiv", {"≡", AtomKind::Operator}},
      {"sim", {"∼", AtomKind::Operator}}, {"simeq", {"≃", AtomKind::Operator}},
      {"cong", {"≅", AtomKind::Operator}}, {"propto", {"∝", AtomKind::Operator}},
      {"ll", {"≪", AtomKind::Operator}}, {"gg", {"≫", AtomKind::Operator}},
      {"to", {"→", AtomKind::Operator}}, {"rightarrow", {"→", AtomKind::Operator}},
      {"leftarrow", {"←", AtomKind::Operator}}, {"leftrightarrow", {"↔", AtomKind::Operator}},
      {"Rightarrow", {"⇒", AtomKind::Operator}}, {"Leftarrow", {"⇐", AtomKind::Operator}},
      {"Leftrightarrow", {"⇔", AtomKind::Operator}}, {"iff", {"⇔", AtomKind::Operator}},
      {"implies", {"⇒", AtomKind::Operator}}, {"mapsto", {"↦", AtomKind::Operator}},
      {"in", {"∈", AtomKind::Operator}}, {"notin", {"∉", AtomKind::Operator}},
      {"subset", {"⊂", AtomKind::Operator}}, {"subseteq", {"⊆", AtomKind::Operator}},
      {"cup", {"∪", AtomKind::Operator}}, {"cap", {"∩", AtomKind::Operator}},
      {"setminus", {"∖", AtomKind::Operator}}, {"mid", {"|", AtomKind::Operator}},
      {"perp", {"⊥", AtomKind::Operator}}, {"parallel", {"∥", AtomKind::Operator}},
      {"wedge", {"∧", AtomKind::Operator}}, {"land", {"∧", AtomKind::Operator}},
      {"vee", {"∨", AtomKind::Operator}}, {"lor", {"∨", AtomKind::Operator}},
      {"oplus", {"⊕", AtomKind::Operator}}, {"otimes", {"⊗", AtomKind::Operator}},
      {"ast", {"∗", AtomKind::Operator}}, {"star", {"⋆", AtomKind::Operator}},
      {"colon", {":", AtomKind::Operator}}, {"uparrow", {"↑", AtomKind::Ordinary}},
      {"downarrow", {"↓", AtomKind::Ordinary}},
      // Ordinary symbols.
      {"infty", {"∞", AtomKind::Ordinary}}, {"circ", {"∘", AtomKind::Ordinary}},
      {"partial", {"∂", AtomKind::Ordinary}}, {"nabla", {"∇", AtomKind::Ordinary}},
      {"forall", {"∀", AtomKind::Ordinary}}, {"exists", {"∃", AtomKind::Ordinary}},
      {"neg", {"¬", AtomKind::Ordinary}}, {"prime", {"′", AtomKind::Ordinary}},
      {"ldots", {"…", AtomKind::Ordinary}}, {"dots", {"…", AtomKind::Ordinary}},
      {"cdots", {"⋯", AtomKind::Ordinary}}, {"vdots", {"⋮", AtomKind::Ordinary}},
      {"ddots", {"⋱", AtomKind::Ordinary}}, {"|", {"‖", AtomKind::Ordinary}},
      {"langle", {"⟨", AtomKind::Ordinary}}, {"rangle", {"⟩", AtomKind::Ordinary}},
      {"{", {"{", AtomKind::Ordinary}}, {"}", {"}", AtomKind::Ordinary}},
      {"lbrace", {"{", AtomKind::Ordinary}}, {"rbrace", {"}", AtomKind::Ordinary}},
      {"lvert", {"|", AtomKind::Ordinary}}, {"rvert", {"|", AtomKind::Ordinary}},
      {"vert", {"|", AtomKind::Ordinary}}, {"Vert", {"‖", AtomKind::Ordinary}},
      {"lVert", {"‖", AtomKind::Ordinary}}, {"rVert", {"‖", AtomKind::Ordinary}},
      {"backslash", {"\\", AtomKind::Ordinary}}, {"%", {"%", AtomKind::Ordinary}},
      {"&", {"&amp;", AtomKind::Ordinary}}, {"#", {"#", AtomKind::Ordinary}},
      {"_", {"_", AtomKind::Ordinary}}, {"$", {"$", AtomKind::Ordinary}},
      {"sum", {"∑", AtomKind::Ordinary}}, {"prod", {"∏", AtomKind::Ordinary}},
      {"int", {"∫", AtomKind::Ordinary}}, {"dagger", {"†", AtomKind::Ordinary}},
      {"ell", {"ℓ", AtomKind::Letter}}, {"hbar", {"ħ", AtomKind::Letter}},
      {"emptyset", {"∅", AtomKind::Ordinary}}, {"angle", {"∠", AtomKind::Ordinary}},
      {"top", {"⊤", AtomKind::Ordinary}}, {"degree", {"°", AtomKind::Degree}},
      // Spaces (TeX ignores the spaces typed in math; these are the explicit ones).
      // No-break spaces: QTextDocument drops other spaces at the edges of a table cell.
      {",", {"&#8239;", AtomKind::Punct}}, {":", {"&#160;", AtomKind::Punct}},
      {";", {"&#160;", AtomKind::Punct}}, {"!", {"", AtomKind::Punct}},
      {" ", {"&#160;", AtomKind::Punct}}, {"quad", {"&#160;&#160;&#160;&#160;", AtomKind::Punct}},
      {"qquad", {"&#160;&#160;&#160;&#160;&#160;&#160;&#160;&#160;", AtomKind::Punct}},
  };
  return table;
}

bool isFunctionName(std::string_view name) {
  static constexpr std::array<std::string_view, 26> names = {
      "sin", "cos", "tan", "cot", "sec", "csc", "arcsin", "arccos", "arctan", "sinh", "cosh", "tanh", "det",
      "exp", "log", "ln", "min", "max", "arg", "dim", "ker", "lim", "sup", "inf", "gcd", "deg"};
  return std::find(names.begin(), names.end(), name) != names.end();
}

bool isIgnoredCommand(std::string_view name) {
  static constexpr std::array<std::string_view, 16> names = {
      "big", "Big", "bigg", "Bigg", "bigl", "bigr", "Bigl", "Bigr", "biggl", "biggr", "Biggl", "Biggr",
      "displaystyle", "textstyle", "limits", "nolimits"};
  return std::find(names.begin(), names.end(), name) != names.end();
}

const char* accentMark(std::string_view name) {
  // Combining marks after the accented text; "" means an overline (text-decoration).
  if (name == "hat" || name == "widehat") return "&#770;";
  if (name == "tilde" || name == "widetilde") return "&#771;";
  if (name == "bar") return "&#772;";
  if (name == "vec") return "&#8407;";
  if (name == "dot") return "&#775;";
  if (name == "ddot") return "&#776;";
  if (name == "overline") return "";
  return nullptr;
}

const char* blackboard(char c) {
  switch (c) {
    case 'R': return "ℝ";
    case 'N': return "ℕ";
    case 'Z': return "ℤ";
    case 'Q': return "ℚ";
    case 'C': return "ℂ";
    case 'H': return "ℍ";
    case 'P': return "ℙ";
    default: return nullptr;
  }
}

bool isMatrixEnv(std::string_view env) {
  return env == "pmatrix" || env == "bmatrix" || env == "vmatrix" || env == "Vmatrix" || env == "Bmatrix" ||
         env == "matrix" || env == "cases";
}

/// Length of the UTF-8 sequence starting with `lead`, 0 if `lead` cannot start one.
int utf8Length(unsigned char lead) {
  if (lead < 0x80) return 1;
  if (lead >= 0xC2 && lead <= 0xDF) return 2;
  if (lead >= 0xE0 && lead <= 0xEF) return 3;
  if (lead >= 0xF0 && lead <= 0xF4) return 4;
  return 0;
}

}  // namespace rotlab::lesson::detail::tex
