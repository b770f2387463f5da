// The parser of the TeX subset: formula text to the tree of tex_tree.hpp. Every command, brace
// and environment outside the subset is an InputError naming it; nesting is limited to
// kMaxMathDepth so any input is cheap.
#include "tex_tree.hpp"

#include <cstdint>
#include <string>

namespace rotlab::lesson::detail::tex {

namespace {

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
      fail("unknown TeX command \\" + name + " (write it without the backslash, or see lesson.hpp for the subset)");
    fail("unknown TeX command \\" + name + " (rotlab typesets a subset of TeX: see lesson.hpp)");
  }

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

}  // namespace

Node parse(std::string_view tex) { return Parser(tex).parseAll(); }

}  // namespace rotlab::lesson::detail::tex
