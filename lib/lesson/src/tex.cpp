// The TeX math subset of lesson.hpp, typeset as rich-text HTML that QTextDocument shows:
// Unicode for Greek letters and symbols, <sub>/<sup> for scripts, an overlined radicand for
// \sqrt, and - in display math - small tables for fractions and matrices (inline they become
// a/b and (a b; c d), since QTextDocument has no inline tables). Anything not in the subset is
// an error, so no TeX source ever reaches the screen.
#include "markup.hpp"

#include <rotlab/types.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace rotlab::lesson::detail {

namespace {

// ---- the tree -------------------------------------------------------------------------------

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

Node atom(AtomKind kind, std::string html) {
  Node n;
  n.kind = NodeKind::Atom;
  n.atom = kind;
  n.html = std::move(html);
  return n;
}

// ---- the command tables ---------------------------------------------------------------------

struct Symbol {
  const char* html;
  AtomKind kind;
};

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

bool isLetter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

/// Length of the UTF-8 sequence starting with `lead`, 0 if `lead` cannot start one.
int utf8Length(unsigned char lead) {
  if (lead < 0x80) return 1;
  if (lead >= 0xC2 && lead <= 0xDF) return 2;
  if (lead >= 0xE0 && lead <= 0xEF) return 3;
  if (lead >= 0xF0 && lead <= 0xF4) return 4;
  return 0;
}

// ---- the parser -------------------------------------------------------------------------------

class Parser {
 public:
  explicit Parser(std::string_view tex) : s_(tex) {}

  Node parseAll() {
    Node seq = parseSeq(0, Stop::End);
    if (pos_ < s_.size()) {
      if (s_[pos_] == '}') fail("unbalanced brace: a `}` without its `{`");
      if (s_[pos_] == '&') fail("`&` outside a matrix (write \\& for an ampersand)");
      if (atCommand("end")) fail("\\end without its \\begin");
      fail("`\\\\` outside a matrix");  // the only other stop
    }
    return seq;
  }

 private:
  enum class Stop { End, Brace, Cell, Bracket };

  [[noreturn]] void fail(const std::string& what) const { throw InputError("math: " + what); }

  void enter(int depth) const {
    if (depth > kMaxMathDepth)
      fail("nested too deeply (more than " + std::to_string(kMaxMathDepth) +
           " levels of braces, scripts, fractions, roots and matrices)");
  }

  void skipSpaces() {
    while (pos_ < s_.size() && isSpace(s_[pos_])) ++pos_;
  }
  bool atCommand(std::string_view name) const {
    if (pos_ >= s_.size() || s_[pos_] != '\\') return false;
    if (s_.substr(pos_ + 1, name.size()) != name) return false;
    const std::size_t after = pos_ + 1 + name.size();
    return after >= s_.size() || !isLetter(s_[after]) || !isLetter(name.back());
  }

  std::string readCommandName() {
    // at '\'
    ++pos_;
    if (pos_ >= s_.size()) fail("a lone backslash at the end");
    const std::size_t start = pos_;
    if (isLetter(s_[pos_])) {
      while (pos_ < s_.size() && isLetter(s_[pos_])) ++pos_;
    } else {
      const int len = utf8Length(static_cast<unsigned char>(s_[pos_]));
      pos_ += static_cast<std::size_t>(len > 0 ? len : 1);
      if (pos_ > s_.size()) pos_ = s_.size();
    }
    return std::string(s_.substr(start, pos_ - start));
  }

  /// The raw text of a {...} argument (for \text, \begin): balanced braces, escapes kept.
  std::string readRawGroup(const std::string& command) {
    skipSpaces();
    if (pos_ >= s_.size() || s_[pos_] != '{') fail("\\" + command + " needs its argument in braces, e.g. \\" + command + "{...}");
    ++pos_;
    const std::size_t start = pos_;
    int level = 1;
    while (pos_ < s_.size()) {
      const char c = s_[pos_];
      if (c == '\\' && pos_ + 1 < s_.size()) {
        pos_ += 2;
        continue;
      }
      if (c == '{') ++level;
      if (c == '}' && --level == 0) {
        std::string raw(s_.substr(start, pos_ - start));
        ++pos_;
        return raw;
      }
      ++pos_;
    }
    fail("unbalanced brace: the `{` of \\" + command + "{ is not closed");
  }

  /// \text{...}: plain text, spaces kept; only escaped punctuation allowed inside.
  std::string textHtml(const std::string& raw, const std::string& command) const {
    std::string plain;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      const char c = raw[i];
      if (c == '\\') {
        const char next = i + 1 < raw.size() ? raw[i + 1] : '\0';
        if (next == '{' || next == '}' || next == '%' || next == '&' || next == '#' || next == '_' || next == '$' ||
            next == '\\' || next == ' ') {
          plain += next == '\\' ? '\\' : next;
          ++i;
          continue;
        }
        fail("a TeX command inside \\" + command + "{...}: \\" + raw.substr(i + 1, 12) +
             " (\\" + command + " takes plain text)");
      }
      if (c == '{' || c == '}') continue;  // TeX grouping inside text
      if (static_cast<unsigned char>(c) < 0x20 && !isSpace(c)) fail("a control character inside \\" + command + "{...}");
      plain += isSpace(c) ? ' ' : c;
    }
    return escapeHtml(plain);
  }

  Node parseSeq(int depth, Stop stop) {
    enter(depth);
    Node seq;
    seq.kind = NodeKind::Seq;
    while (true) {
      skipSpaces();
      if (pos_ >= s_.size()) {
        if (stop == Stop::Brace) fail("unbalanced brace: a `{` is not closed");
        if (stop == Stop::Bracket) fail("the `[` of \\sqrt[...] is not closed");
        return seq;  // a matrix cell sees the missing \end itself
      }
      const char c = s_[pos_];
      if (c == '}') {
        if (stop == Stop::Brace) return seq;
        if (stop == Stop::End) return seq;  // parseAll reports it
        fail("unbalanced brace: a `}` without its `{`");
      }
      if (stop == Stop::Bracket && c == ']') return seq;
      if (c == '&' || atCommand("\\") || atCommand("end")) {
        if (stop == Stop::Cell || stop == Stop::End) return seq;
        if (c == '&') fail("`&` outside a matrix (write \\& for an ampersand)");
        if (atCommand("end")) fail("\\end{...} inside braces: a `{` is not closed before it");
        fail("`\\\\` outside a matrix");
      }
      Node item = parseScripted(depth);
      if (item.kind == NodeKind::Seq && item.children.empty() && item.html == "skip") continue;
      seq.children.push_back(std::move(item));
    }
  }

  /// An atom with its optional subscript and superscript.
  Node parseScripted(int depth) {
    Node base;
    skipSpaces();
    if (pos_ < s_.size() && (s_[pos_] == '_' || s_[pos_] == '^')) {
      base.kind = NodeKind::Seq;  // empty base, as in {}^2
    } else {
      base = parseAtom(depth);
    }
    bool sub = false, sup = false;
    Node subNode, supNode;
    while (true) {
      skipSpaces();
      if (pos_ >= s_.size()) break;
      const char c = s_[pos_];
      if (c != '_' && c != '^') break;
      ++pos_;
      if (c == '_') {
        if (sub) fail("double subscript: use braces, e.g. x_{ab}");
        sub = true;
        subNode = parseArgument(depth + 1, "the subscript after `_`");
      } else {
        if (sup) fail("double superscript: use braces, e.g. x^{ab}");
        sup = true;
        supNode = parseArgument(depth + 1, "the superscript after `^`");
      }
    }
    if (!sub && !sup) return base;
    Node script;
    script.kind = NodeKind::Script;
    script.has_sub = sub;
    script.has_sup = sup;
    script.children.push_back(std::move(base));
    script.children.push_back(std::move(subNode));
    script.children.push_back(std::move(supNode));
    return script;
  }

  /// A command's or script's argument: {group} or one token (x^2, \frac12, x^\circ).
  Node parseArgument(int depth, const std::string& what) {
    enter(depth);
    skipSpaces();
    if (pos_ >= s_.size()) fail(what + " is missing");
    const char c = s_[pos_];
    if (c == '{') {
      ++pos_;
      Node group = parseSeq(depth + 1, Stop::Brace);
      ++pos_;  // the '}'
      return group;
    }
    if (c == '}' || c == '&' || c == '^' || c == '_') fail(what + " is missing (found `" + std::string(1, c) + "`)");
    if (c == '\\') {
      if (atCommand("\\") || atCommand("end") || atCommand("begin")) fail(what + " is missing");
      return parseAtom(depth + 1);
    }
    if (isLetter(c) || isDigit(c)) {  // one character only, as in TeX: x^23 is x^2 3
      ++pos_;
      return atom(isLetter(c) ? AtomKind::Letter : AtomKind::Ordinary, std::string(1, c));
    }
    return parseAtom(depth + 1);
  }

  Node parseAtom(int depth) {
    enter(depth);
    const char c = s_[pos_];
    const auto uc = static_cast<unsigned char>(c);
    if (c == '{') {
      ++pos_;
      Node group = parseSeq(depth + 1, Stop::Brace);
      ++pos_;
      return group;
    }
    if (c == '\\') return parseCommand(depth);
    ++pos_;
    if (isLetter(c)) return atom(AtomKind::Letter, std::string(1, c));
    if (isDigit(c) || c == '.') {
      std::string number(1, c);
      while (pos_ < s_.size() && (isDigit(s_[pos_]) || s_[pos_] == '.')) number += s_[pos_++];
      return atom(AtomKind::Ordinary, number);
    }
    switch (c) {
      case '+': return atom(AtomKind::Operator, "+");
      case '-': return atom(AtomKind::Operator, "−");
      case '=': return atom(AtomKind::Operator, "=");
      case '<': return atom(AtomKind::Operator, "&lt;");
      case '>': return atom(AtomKind::Operator, "&gt;");
      case '*': return atom(AtomKind::Ordinary, "*");
      case ',': return atom(AtomKind::Punct, ",&#8201;");
      case ';': return atom(AtomKind::Punct, ";&#8201;");
      case ':': return atom(AtomKind::Operator, ":");
      case '\'': return atom(AtomKind::Ordinary, "′");
      case '~': return atom(AtomKind::Punct, "&#160;");
      case '(': case ')': case '[': case ']': case '|': case '/': case '!': case '?': case '@':
        return atom(AtomKind::Ordinary, std::string(1, c));
      case '"': return atom(AtomKind::Ordinary, "&quot;");
      case '%': fail("`%` starts a TeX comment, which a formula cannot have; write \\% for a percent sign");
      case '#': fail("`#` is not allowed in math; write \\# for the sign");
      case '$': fail("a `$` inside math: a formula is closed by the same number of `$` that opened it");
      case '&': fail("`&` outside a matrix (write \\& for an ampersand)");
      case '^': case '_': fail("`" + std::string(1, c) + "` where a symbol was expected");
      case '}': fail("unbalanced brace: a `}` without its `{`");
      default: break;
    }
    if (uc < 0x20 || uc == 0x7F) fail("a control character (code " + std::to_string(uc) + ")");
    if (uc < 0x80) return atom(AtomKind::Ordinary, escapeHtml(std::string(1, c)));
    const int len = utf8Length(uc);
    if (len <= 1 || pos_ - 1 + static_cast<std::size_t>(len) > s_.size()) fail("a byte that is not UTF-8 text");
    for (int k = 1; k < len; ++k)
      if ((static_cast<unsigned char>(s_[pos_ - 1 + static_cast<std::size_t>(k)]) & 0xC0) != 0x80)
        fail("a byte that is not UTF-8 text");
    std::string text(s_.substr(pos_ - 1, static_cast<std::size_t>(len)));
    pos_ += static_cast<std::size_t>(len - 1);
    return atom(AtomKind::Ordinary, text);
  }

  Node skip() {
    Node n;
    n.kind = NodeKind::Seq;
    n.html = "skip";
    return n;
  }

  Node parseCommand(int depth) {
    const std::string name = readCommandName();
    const auto& table = symbols();
    if (const auto it = table.find(name); it != table.end()) return atom(it->second.kind, it->second.html);
    if (isFunctionName(name)) return atom(AtomKind::Function, name);
    if (isIgnoredCommand(name)) return skip();
    if (name == "left" || name == "right") {
      skipSpaces();
      if (pos_ >= s_.size()) fail("\\" + name + " needs a delimiter after it, e.g. \\" + name + "(");
      if (s_[pos_] == '.') {
        ++pos_;
        return skip();
      }
      if (s_[pos_] == '{' || s_[pos_] == '}') fail("\\" + name + " needs a delimiter; write \\" + name + "\\{ for a brace");
      return parseAtom(depth + 1);
    }
    if (name == "frac" || name == "dfrac" || name == "tfrac") {
      Node frac;
      frac.kind = NodeKind::Frac;
      frac.children.push_back(parseArgument(depth + 1, "the numerator of \\" + name));
      frac.children.push_back(parseArgument(depth + 1, "the denominator of \\" + name));
      return frac;
    }
    if (name == "sqrt") {
      Node root;
      root.kind = NodeKind::Sqrt;
      skipSpaces();
      if (pos_ < s_.size() && s_[pos_] == '[') {
        ++pos_;
        Node index = parseSeq(depth + 1, Stop::Bracket);
        ++pos_;
        root.children.push_back(std::move(index));
        root.env = "index";
      }
      root.children.insert(root.children.begin(), parseArgument(depth + 1, "the argument of \\sqrt"));
      return root;
    }
    if (const char* mark = accentMark(name)) {
      Node accent;
      accent.kind = NodeKind::Accent;
      accent.html = mark;
      accent.children.push_back(parseArgument(depth + 1, "the argument of \\" + name));
      return accent;
    }
    if (name == "mathbf" || name == "boldsymbol" || name == "bm" || name == "mathrm" || name == "mathit" ||
        name == "mathsf" || name == "mathtt") {
      Node style;
      style.kind = NodeKind::Style;
      style.bold = name == "mathbf" || name == "boldsymbol" || name == "bm";
      style.upright = name != "mathit" && name != "boldsymbol" && name != "bm";
      style.children.push_back(parseArgument(depth + 1, "the argument of \\" + name));
      return style;
    }
    if (name == "mathbb") {
      const std::string raw = readRawGroup(name);
      std::string html;
      for (char c : raw) {
        if (isSpace(c)) continue;
        const char* letter = blackboard(c);
        if (letter == nullptr) fail("\\mathbb{" + raw.substr(0, 12) + "}: only R, N, Z, Q, C, H and P have a blackboard letter here");
        html += letter;
      }
      return atom(AtomKind::Ordinary, html);
    }
    if (name == "text" || name == "textrm" || name == "mbox" || name == "textnormal") {
      return atom(AtomKind::Ordinary, textHtml(readRawGroup(name), name));
    }
    if (name == "textbf") return atom(AtomKind::Ordinary, "<b>" + textHtml(readRawGroup(name), name) + "</b>");
    if (name == "textit") return atom(AtomKind::Ordinary, "<i>" + textHtml(readRawGroup(name), name) + "</i>");
    if (name == "operatorname") return atom(AtomKind::Function, textHtml(readRawGroup(name), name));
    if (name == "begin") return parseEnvironment(depth);
    if (name == "end") fail("\\end without its \\begin");
    if (name == "\\") fail("`\\\\` outside a matrix");
    if (name.empty() || !isLetter(name[0]))
      fail("unknown TeX command \\" + escapeHtmlName(name) + " (write it without the backslash, or see lesson.hpp for the subset)");
    fail("unknown TeX command \\" + name + " (rotlab typesets a subset of TeX: see lesson.hpp)");
  }

  static std::string escapeHtmlName(const std::string& name) { return name; }

  Node parseEnvironment(int depth) {
    const std::string env = readRawGroup("begin");
    if (!isMatrixEnv(env))
      fail("unknown environment \\begin{" + env.substr(0, 20) +
           "} (known: pmatrix, bmatrix, vmatrix, Vmatrix, Bmatrix, matrix, cases)");
    Node matrix;
    matrix.kind = NodeKind::Matrix;
    matrix.env = env;
    Node row;
    row.kind = NodeKind::Seq;
    std::size_t max_cells = 0;
    while (true) {
      Node cell = parseSeq(depth + 1, Stop::Cell);
      row.children.push_back(std::move(cell));
      if (row.children.size() > 64) fail("\\begin{" + env + "} has more than 64 columns");
      if (pos_ >= s_.size()) fail("\\begin{" + env + "} is not closed by \\end{" + env + "}");
      if (s_[pos_] == '&') {
        ++pos_;
        continue;
      }
      const bool end = atCommand("end");
      readCommandName();  // "\\" or "end"
      max_cells = std::max(max_cells, row.children.size());
      matrix.children.push_back(std::move(row));
      row = Node{};
      row.kind = NodeKind::Seq;
      if (matrix.children.size() > 64) fail("\\begin{" + env + "} has more than 64 rows");
      if (end) {
        const std::string closing = readRawGroup("end");
        if (closing != env) fail("\\begin{" + env + "} is closed by \\end{" + closing.substr(0, 20) + "}");
        break;
      }
    }
    // A final `\\` before \end leaves an empty last row: TeX ignores it, so do we.
    if (matrix.children.size() > 1) {
      const Node& last = matrix.children.back();
      if (last.children.size() == 1 && last.children[0].children.empty()) matrix.children.pop_back();
    }
    for (auto& r : matrix.children)
      while (r.children.size() < max_cells) {
        Node empty;
        empty.kind = NodeKind::Seq;
        r.children.push_back(std::move(empty));
      }
    return matrix;
  }

  std::string_view s_;
  std::size_t pos_ = 0;
};

// ---- rendering --------------------------------------------------------------------------------

struct Style {
  bool italic = true;  // letters in italic (math), off in \mathbf, \mathrm
  bool bold = false;
};

bool isBlockish(const Node& n) {
  if (n.kind == NodeKind::Frac || n.kind == NodeKind::Matrix) return true;
  if (n.kind == NodeKind::Script) return isBlockish(n.children[0]);
  if (n.kind == NodeKind::Seq) {
    return std::any_of(n.children.begin(), n.children.end(), [](const Node& c) { return isBlockish(c); });
  }
  return false;
}

std::string renderInline(const Node& n, const Style& style);

/// A sequence with binary operators spaced: an operator after an operand gets spaces around
/// it, a leading (unary) one does not (−sin φ, a − b). `after_operand`: what stands before the
/// sequence (a table cell, in display math) is an operand. Spaces at the edges are
/// non-breaking, since HTML drops ordinary ones at the start and end of a table cell.
std::string renderSeqInline(const std::vector<Node>& children, const Style& style, bool after_operand = false) {
  std::string out;
  for (std::size_t i = 0; i < children.size(); ++i) {
    const Node& c = children[i];
    if (c.kind == NodeKind::Atom && c.atom == AtomKind::Operator) {
      if (after_operand) out += i == 0 ? "&#160;" : " ";
      out += c.html;
      if (after_operand) out += i + 1 == children.size() ? "&#160;" : " ";
      after_operand = false;
      continue;
    }
    if (c.kind == NodeKind::Atom && c.atom == AtomKind::Function) {
      // cos φ, det A, but atan2(y, x) and det = 1 without the gap.
      const bool next_is_bracket = i + 1 < children.size() && children[i + 1].kind == NodeKind::Atom &&
                                   (children[i + 1].html == "(" || children[i + 1].atom == AtomKind::Operator ||
                                    children[i + 1].atom == AtomKind::Punct);
      if (after_operand) out += "&#8201;";  // p sin h: a gap before the name too
      out += next_is_bracket ? c.html : c.html + "&#8201;";
      after_operand = true;
      continue;
    }
    out += renderInline(c, style);
    const bool opening = c.kind == NodeKind::Atom && (c.html == "(" || c.html == "[" || c.html == "{" ||
                                                      c.html == "⟨" || c.atom == AtomKind::Punct);
    after_operand = !opening;
  }
  return out;
}

bool needsParentheses(const Node& n) {
  if (n.kind != NodeKind::Seq) return false;
  if (n.children.size() == 1) return needsParentheses(n.children[0]);
  return n.children.size() > 1;
}

bool isDegreeSign(const Node& n) {
  if (n.kind == NodeKind::Atom) return n.html == "∘" || n.atom == AtomKind::Degree;
  if (n.kind == NodeKind::Seq && n.children.size() == 1) return isDegreeSign(n.children[0]);
  return false;
}

struct Delimiters {
  const char* left_one;   // a one-row matrix
  const char* right_one;
  std::array<const char*, 4> left;   // top, middle (extension), bottom, centre (cases)
  std::array<const char*, 4> right;
};

Delimiters delimiters(const std::string& env) {
  if (env == "pmatrix") return {"(", ")", {"⎛", "⎜", "⎝", "⎜"}, {"⎞", "⎟", "⎠", "⎟"}};
  if (env == "bmatrix") return {"[", "]", {"⎡", "⎢", "⎣", "⎢"}, {"⎤", "⎥", "⎦", "⎥"}};
  if (env == "vmatrix") return {"|", "|", {"⎪", "⎪", "⎪", "⎪"}, {"⎪", "⎪", "⎪", "⎪"}};
  if (env == "Vmatrix") return {"‖", "‖", {"‖", "‖", "‖", "‖"}, {"‖", "‖", "‖", "‖"}};
  if (env == "Bmatrix") return {"{", "}", {"⎧", "⎪", "⎩", "⎨"}, {"⎫", "⎪", "⎭", "⎬"}};
  if (env == "cases") return {"{", "", {"⎧", "⎪", "⎩", "⎨"}, {"", "", "", ""}};
  return {"", "", {"", "", "", ""}, {"", "", "", ""}};  // matrix
}

std::string renderInline(const Node& n, const Style& style) {
  switch (n.kind) {
    case NodeKind::Seq: return renderSeqInline(n.children, style);
    case NodeKind::Atom: {
      if (n.atom == AtomKind::Letter && style.italic) return "<i>" + n.html + "</i>";
      if (n.atom == AtomKind::Function) return n.html + "&#8201;";
      return n.html;
    }
    case NodeKind::Script: {
      std::string out = renderInline(n.children[0], style);
      if (n.has_sub) out += "<sub>" + renderInline(n.children[1], style) + "</sub>";
      if (n.has_sup) {
        if (isDegreeSign(n.children[2])) out += "°";
        else out += "<sup>" + renderInline(n.children[2], style) + "</sup>";
      }
      return out;
    }
    case NodeKind::Frac: {
      const auto part = [&](const Node& p) {
        const std::string html = renderInline(p, style);
        return needsParentheses(p) ? "(" + html + ")" : html;
      };
      return part(n.children[0]) + "/" + part(n.children[1]);
    }
    case NodeKind::Sqrt: {
      std::string out;
      if (n.env == "index") out += "<sup>" + renderInline(n.children[1], style) + "</sup>";
      return out + "√<span style=\"text-decoration: overline;\">" + renderInline(n.children[0], style) + "</span>";
    }
    case NodeKind::Accent: {
      if (n.html.empty())
        return "<span style=\"text-decoration: overline;\">" + renderInline(n.children[0], style) + "</span>";
      return renderInline(n.children[0], style) + n.html;
    }
    case NodeKind::Style: {
      Style inner = style;
      inner.italic = !n.upright;
      inner.bold = style.bold || n.bold;
      const std::string html = renderInline(n.children[0], inner);
      return n.bold ? "<b>" + html + "</b>" : html;
    }
    case NodeKind::Matrix: {
      // Inline: (a  b; c  d), rows separated by semicolons.
      const Delimiters d = delimiters(n.env);
      std::string out = d.left_one;
      for (std::size_t r = 0; r < n.children.size(); ++r) {
        if (r > 0) out += "; ";
        const auto& cells = n.children[r].children;
        for (std::size_t c = 0; c < cells.size(); ++c) {
          if (c > 0) out += n.env == "cases" ? ",&#8195;" : "&#8194;&#8194;";
          out += renderInline(cells[c], style);
        }
      }
      return out + d.right_one;
    }
  }
  return {};
}

std::string renderBlock(const Node& n, const Style& style);

/// A cell's content: a row table when it holds a fraction or matrix, else inline HTML.
std::string renderCell(const Node& n, const Style& style) {
  return isBlockish(n) ? renderBlock(n, style) : renderInline(n, style);
}

constexpr const char* kRowTable = "<table cellspacing=\"0\" cellpadding=\"0\"><tr>";

/// Display layout: a one-row table whose cells are the inline runs, fractions and matrices.
std::string renderBlock(const Node& n, const Style& style) {
  if (n.kind == NodeKind::Frac) {
    return std::string("<table cellspacing=\"0\" cellpadding=\"1\">") +
           "<tr><td align=\"center\" style=\"border-bottom: 1px solid; border-bottom-style: solid; white-space: nowrap;\">&#8201;" +
           renderCell(n.children[0], style) + "&#8201;</td></tr><tr><td align=\"center\" style=\"white-space: nowrap;\">&#8201;" +
           renderCell(n.children[1], style) + "&#8201;</td></tr></table>";
  }
  if (n.kind == NodeKind::Matrix) {
    // Brackets of pmatrix/bmatrix/vmatrix are cell borders (a narrow column with a vertical
    // rule, and ticks at the top and bottom for brackets): they join across rows whatever the
    // font and line spacing. Braces (cases, Bmatrix) are stacked glyph pieces.
    const bool ruled = n.env == "pmatrix" || n.env == "bmatrix" || n.env == "vmatrix" || n.env == "Vmatrix";
    const bool ticks = n.env == "pmatrix" || n.env == "bmatrix";
    const char* rule = n.env == "Vmatrix" ? "3px double" : "2px solid";
    const Delimiters d = delimiters(n.env);
    const std::size_t rows = n.children.size();
    const auto bracketCell = [&](bool left, std::size_t r) {
      const std::string side = left ? "left" : "right";
      std::string style = "border-" + side + ": " + rule + "; border-" + side + "-style: " +
                          (n.env == "Vmatrix" ? "double" : "solid") + ";";
      if (ticks && r == 0) style += " border-top: 2px solid; border-top-style: solid;";
      if (ticks && r + 1 == rows) style += " border-bottom: 2px solid; border-bottom-style: solid;";
      return "<td width=\"6\" style=\"" + style + "\">&#8202;</td>";
    };
    std::string out = "<table cellspacing=\"0\" cellpadding=\"0\">";
    for (std::size_t r = 0; r < rows; ++r) {
      out += "<tr>";
      if (ruled) {
        out += bracketCell(true, r);
      } else {
        std::size_t piece = r == 0 ? 0 : (r + 1 == rows ? 2 : 1);
        if (rows > 2 && rows % 2 == 1 && r == rows / 2) piece = 3;
        const char* left = rows == 1 ? d.left_one : d.left[piece];
        if (*left != '\0') out += std::string("<td valign=\"middle\">") + left + "</td>";
      }
      const auto& cells = n.children[r].children;
      for (std::size_t c = 0; c < cells.size(); ++c) {
        out += n.env == "cases" ? "<td align=\"left\" valign=\"middle\" style=\"white-space: nowrap;\">&#160;"
                                : "<td align=\"center\" valign=\"middle\" style=\"white-space: nowrap;\">&#160;&#160;";
        out += renderCell(cells[c], style);
        out += n.env == "cases" ? "&#160;&#160;&#160;&#160;</td>" : "&#160;&#160;</td>";
      }
      if (ruled) {
        out += bracketCell(false, r);
      } else {
        std::size_t piece = r == 0 ? 0 : (r + 1 == rows ? 2 : 1);
        if (rows > 2 && rows % 2 == 1 && r == rows / 2) piece = 3;
        const char* right = rows == 1 ? d.right_one : d.right[piece];
        if (*right != '\0') out += std::string("<td valign=\"middle\">") + right + "</td>";
      }
      out += "</tr>";
    }
    return out + "</table>";
  }
  if (n.kind == NodeKind::Script && isBlockish(n.children[0])) {
    std::string out = kRowTable;
    out += "<td valign=\"middle\">" + renderBlock(n.children[0], style) + "</td><td valign=\"middle\">";
    if (n.has_sub) out += "<sub>" + renderInline(n.children[1], style) + "</sub>";
    if (n.has_sup) out += "<sup>" + renderInline(n.children[2], style) + "</sup>";
    return out + "</td></tr></table>";
  }
  if (n.kind == NodeKind::Seq && n.children.size() == 1) return renderBlock(n.children[0], style);
  if (n.kind == NodeKind::Seq && isBlockish(n)) {
    std::string out = kRowTable;
    std::vector<Node> run;
    bool after_block = false;
    const auto flush = [&] {
      if (run.empty()) return;
      std::string html = renderSeqInline(run, style, after_block);
      out += "<td valign=\"middle\" style=\"white-space: nowrap;\">" + html + "</td>";
      run.clear();
    };
    for (const Node& c : n.children) {
      if (isBlockish(c)) {
        flush();
        out += "<td valign=\"middle\">" + renderBlock(c, style) + "</td>";
        after_block = true;
        continue;
      }
      run.push_back(c);
    }
    flush();
    return out + "</tr></table>";
  }
  return renderInline(n, style);
}

}  // namespace

std::string texToHtml(std::string_view tex, bool display) {
  if (tex.size() > 200000) throw InputError("math: a formula of more than 200000 characters");
  const Node tree = Parser(tex).parseAll();
  const Style style;
  if (!display) return renderInline(tree, style);
  if (isBlockish(tree)) {
    std::string html = renderBlock(tree, style);
    // The outer table centred on its own line.
    // Margins keep two displayed matrices in a row from reading as one bracket.
    return "<table align=\"center\" cellspacing=\"0\" cellpadding=\"0\" style=\"margin-top: 8px; margin-bottom: 8px;\">"
           "<tr><td>" + html + "</td></tr></table>";
  }
  return "<p align=\"center\">" + renderInline(tree, style) + "</p>";
}

}  // namespace rotlab::lesson::detail
