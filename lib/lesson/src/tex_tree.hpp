#pragma once
// Private to rotlab_lesson: the parse tree of the TeX subset, shared by its command tables
// (tex_symbols.cpp), its parser (tex_parse.cpp) and its typesetting (tex.cpp).

#include "markup.hpp"

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace rotlab::lesson::detail::tex {

enum class NodeKind { Seq, Atom, Script, Frac, Sqrt, Matrix, Accent, Style };
enum class AtomKind { Letter, Ordinary, Operator, Punct, Function, Degree };

struct Node {
  NodeKind kind = NodeKind::Seq;
  AtomKind atom = AtomKind::Ordinary;
  std::string html;          // Atom: escaped text; Accent: the combining mark ("" = overline)
  std::string env;           // Matrix: pmatrix, bmatrix, ...; Sqrt: the index html ("" none)
  bool has_sub = false, has_sup = false;  // Script: children = base, sub, sup
  bool bold = false, upright = false;     // Style
  std::vector<Node> children;  // Matrix: rows, each a Seq of cells
};

Node atom(AtomKind kind, std::string html);

/// The parse tree of a formula; throws InputError ("math: ...") for anything outside the subset.
Node parse(std::string_view tex);

// ---- the command tables (tex_symbols.cpp) ---------------------------------------------------

struct Symbol {
  const char* html;
  AtomKind kind;
};

/// \alpha, \times, \to, ...: the commands that stand for one symbol.
const std::unordered_map<std::string_view, Symbol>& symbols();
/// \sin, \det, ...: typeset upright with a thin space after.
bool isFunctionName(std::string_view name);
/// \big, \displaystyle, ...: sizing and style commands that QTextDocument cannot show.
bool isIgnoredCommand(std::string_view name);
/// The combining mark of an accent command ("" for an overline), nullptr if not an accent.
const char* accentMark(std::string_view name);
/// \mathbb's letter, nullptr for a letter without a blackboard form.
const char* blackboard(char c);
bool isMatrixEnv(std::string_view env);
/// Length of the UTF-8 sequence starting with `lead`, 0 if `lead` cannot start one.
int utf8Length(unsigned char lead);

}  // namespace rotlab::lesson::detail::tex
