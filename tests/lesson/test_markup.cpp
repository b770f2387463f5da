// The TeX and Markdown subsets as HTML: structure, escaping, no TeX left, errors, and bounded
// cost on hostile input.
#include "html_check.hpp"

#include <rotlab/lesson/lesson.hpp>

#include <gtest/gtest.h>

#include <chrono>

namespace {

using namespace rotlab;
using namespace rotlab::lesson;
using lesson_test::hasRawTex;
using lesson_test::htmlProblem;

std::size_t count(const std::string& s, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t i = s.find(part); i != std::string::npos; i = s.find(part, i + part.size())) ++n;
  return n;
}

std::string mathError(const std::string& tex, bool display = false) {
  try {
    mathToHtml(tex, display);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for " << tex;
  return {};
}

std::string markdownError(const std::string& md) {
  try {
    markdownToHtml(md);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for " << md;
  return {};
}

#define EXPECT_HAS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "\"" << (text) << "\" lacks \"" << (part) << "\""

TEST(Math, GreekLettersBecomeUnicode) {
  const std::vector<std::pair<std::string, std::string>> letters = {
      {"alpha", "α"}, {"beta", "β"},  {"gamma", "γ"}, {"delta", "δ"}, {"varepsilon", "ε"}, {"theta", "θ"},
      {"lambda", "λ"}, {"mu", "μ"},   {"pi", "π"},    {"rho", "ρ"},   {"sigma", "σ"},      {"tau", "τ"},
      {"varphi", "φ"}, {"phi", "ϕ"},  {"psi", "ψ"},   {"omega", "ω"}, {"Gamma", "Γ"},      {"Delta", "Δ"},
      {"Theta", "Θ"},  {"Phi", "Φ"},  {"Psi", "Ψ"},   {"Omega", "Ω"}, {"Sigma", "Σ"},      {"Pi", "Π"}};
  for (const auto& [name, glyph] : letters) {
    const std::string html = mathToHtml("\\" + name);
    EXPECT_HAS(html, glyph);
    EXPECT_FALSE(hasRawTex(html)) << html;
  }
}

TEST(Math, SymbolsAndFunctions) {
  EXPECT_HAS(mathToHtml("a \\cdot b"), "·");
  EXPECT_HAS(mathToHtml("a \\times b"), "×");
  EXPECT_HAS(mathToHtml("\\pm 1"), "±");
  EXPECT_HAS(mathToHtml("a \\le b \\ge c \\ne d \\approx e"), "≤");
  EXPECT_HAS(mathToHtml("a \\to \\infty"), "∞");
  EXPECT_HAS(mathToHtml("\\|v\\|"), "‖");
  EXPECT_HAS(mathToHtml("\\langle a, b \\rangle"), "⟨");
  EXPECT_EQ(mathToHtml("80^\\circ"), "80°");
  EXPECT_HAS(mathToHtml("\\cos\\varphi"), "cos");
  EXPECT_HAS(mathToHtml("\\mathbb{R}^3"), "ℝ");
  EXPECT_HAS(mathToHtml("\\operatorname{atan2}(y, x)"), "atan2(");
  EXPECT_EQ(mathToHtml("a-b"), "<i>a</i> − <i>b</i>");  // binary minus spaced, U+2212
  EXPECT_EQ(mathToHtml("-b"), "−<i>b</i>");             // unary minus not
}

TEST(Math, SubscriptsAndSuperscripts) {
  EXPECT_EQ(mathToHtml("x_1"), "<i>x</i><sub>1</sub>");
  EXPECT_EQ(mathToHtml("R^T"), "<i>R</i><sup><i>T</i></sup>");
  EXPECT_EQ(mathToHtml("e^{i\\theta}"), "<i>e</i><sup><i>i</i><i>θ</i></sup>");
  EXPECT_EQ(mathToHtml("q_s^2"), "<i>q</i><sub><i>s</i></sub><sup>2</sup>");
  EXPECT_EQ(mathToHtml("x^23"), "<i>x</i><sup>2</sup>3");  // one token, as TeX reads it
  EXPECT_HAS(mathError("x_1_2"), "double subscript");
  EXPECT_HAS(mathError("x^1^2"), "double superscript");
  EXPECT_HAS(mathError("x^"), "superscript after `^` is missing");
}

TEST(Math, FractionsInlineAndDisplayed) {
  EXPECT_EQ(mathToHtml("\\frac{a}{b}"), "<i>a</i>/<i>b</i>");
  EXPECT_EQ(mathToHtml("\\frac{a+b}{2}"), "(<i>a</i> + <i>b</i>)/2");
  EXPECT_EQ(mathToHtml("\\frac12"), "1/2");
  const std::string display = mathToHtml("\\frac{1}{\\sqrt{3}}", true);
  EXPECT_EQ(count(display, "<table"), 2u) << display;  // the centring table and the fraction
  EXPECT_HAS(display, "border-bottom: ");
  EXPECT_HAS(display, "√");
  EXPECT_EQ(htmlProblem(display), "");
}

// Inside brackets a formula never wraps: between an opening and its closing bracket the HTML
// has no ordinary space and no thin space (U+2009, breakable); outside them it may wrap at an
// operator.
TEST(Math, NoLineBreakInsideBrackets) {
  const auto breakableInsideBrackets = [](const std::string& html) {
    int depth = 0;
    bool in_tag = false;
    for (std::size_t i = 0; i < html.size(); ++i) {
      const char ch = html[i];
      if (ch == '<') in_tag = true;
      if (in_tag) {
        if (ch == '>') in_tag = false;
        continue;
      }
      if (ch == '(' || ch == '[') ++depth;
      if ((ch == ')' || ch == ']') && depth > 0) --depth;
      if (depth > 0 && (ch == ' ' || html.compare(i, 7, "&#8201;") == 0 || html.compare(i, 3, "\xE2\x80\x89") == 0)) return true;
    }
    return false;
  };
  for (const char* tex : {"\\cos(h + r)", "\\cos(h + r) \\sin(p - q)", "(1, 1, 0)", "R_y(-\\theta)", "\\operatorname{atan2}(y, x)",
                          "[a \\cdot b, c]", "f(\\sin h + \\cos p, 2 r)", "(a + (b - c) \\times d)"}) {
    const std::string html = mathToHtml(tex);
    EXPECT_FALSE(breakableInsideBrackets(html)) << tex << " -> " << html;
  }
  EXPECT_TRUE(mathToHtml("a + b").find(" + ") != std::string::npos) << "outside brackets an operator may wrap";
}

TEST(Math, SquareRootHasTheRadicalAndAnOverline) {
  const std::string html = mathToHtml("\\sqrt{x + 1}");
  EXPECT_EQ(html, "√<span style=\"text-decoration: overline;\"><i>x</i> + 1</span>");
  EXPECT_HAS(mathToHtml("\\sqrt[3]{8}"), "<sup>3</sup>√");
}

TEST(Math, MatricesAreTablesWithBracketColumns) {
  const std::string p = mathToHtml("\\begin{pmatrix} a & b \\\\ c & d \\\\ e & f \\end{pmatrix}", true);
  EXPECT_EQ(htmlProblem(p), "");
  EXPECT_EQ(count(p, "<tr>"), 1u + 3u);  // the centring row and three matrix rows
  EXPECT_EQ(count(p, "<td align=\"center\""), 6u);
  // Brackets are cell borders: a rule on every row, ticks on the first and last row.
  EXPECT_EQ(count(p, "border-left: 2px solid"), 3u);
  EXPECT_EQ(count(p, "border-right: 2px solid"), 3u);
  EXPECT_EQ(count(p, "border-top: "), 2u);
  EXPECT_EQ(count(p, "border-bottom: "), 2u);
  const std::string b = mathToHtml("\\begin{bmatrix} 1 & 0 \\\\ 0 & 1 \\end{bmatrix}", true);
  EXPECT_EQ(count(b, "border-top: "), 2u);
  EXPECT_EQ(count(b, "border-left: "), 2u);
  const std::string v = mathToHtml("\\begin{vmatrix} 1 & 0 \\\\ 0 & 1 \\end{vmatrix}", true);
  EXPECT_EQ(count(v, "border-left: "), 2u);  // a plain rule: no ticks
  EXPECT_EQ(count(v, "border-top: "), 0u);
  const std::string one = mathToHtml("\\begin{pmatrix} 1 & 2 \\end{pmatrix}", true);
  EXPECT_EQ(count(one, "border-top: "), 2u);
  EXPECT_EQ(count(one, "border-bottom: "), 2u);
  const std::string cases = mathToHtml("\\begin{cases} 1 & x > 0 \\\\ 0 & x = 0 \\\\ -1 & x < 0 \\end{cases}", true);
  for (const char* piece : {"⎧", "⎨", "⎩"}) EXPECT_HAS(cases, piece);
  EXPECT_EQ(htmlProblem(cases), "");
  // Inline there are no tables: rows separated by semicolons.
  const std::string inline_m = mathToHtml("\\begin{pmatrix} 1 & 0 \\\\ 0 & 1 \\end{pmatrix}");
  EXPECT_EQ(inline_m.find("<table"), std::string::npos);
  EXPECT_HAS(inline_m, "; ");
  // A final \\ before \end adds no empty row; ragged rows are padded.
  const std::string ragged = mathToHtml("\\begin{bmatrix} 1 & 2 & 3 \\\\ 4 \\\\ \\end{bmatrix}", true);
  EXPECT_EQ(count(ragged, "<td align=\"center\""), 6u);
  EXPECT_HAS(mathError("\\begin{pmatrix} 1 \\end{bmatrix}", true), "closed by \\end{bmatrix}");
  EXPECT_HAS(mathError("\\begin{pmatrix} 1 & 2", true), "not closed by \\end{pmatrix}");
  EXPECT_HAS(mathError("\\begin{array} 1 \\end{array}", true), "unknown environment");
  EXPECT_HAS(mathError("a & b"), "`&` outside a matrix");
  EXPECT_HAS(mathError("a \\\\ b"), "outside a matrix");
  EXPECT_HAS(mathError("\\end{pmatrix}"), "\\end without its \\begin");
}

TEST(Math, FontsTextAndAccents) {
  EXPECT_EQ(mathToHtml("\\mathbf{q}"), "<b>q</b>");  // bold upright, no <i>
  EXPECT_EQ(mathToHtml("\\mathbf{q}_v"), "<b>q</b><sub><i>v</i></sub>");
  EXPECT_EQ(mathToHtml("\\text{if } x"), "if <i>x</i>");
  EXPECT_EQ(mathToHtml("\\text{a < b & c}"), "a &lt; b &amp; c");
  EXPECT_EQ(mathToHtml("\\hat{q}"), "<i>q</i>&#770;");  // q followed by a combining circumflex
  EXPECT_HAS(mathToHtml("\\overline{z}"), "text-decoration: overline");
  EXPECT_HAS(mathError("\\text{\\alpha}"), "inside \\text");
  EXPECT_HAS(mathError("\\mathbb{X}"), "\\mathbb");
}

TEST(Math, EscapesHtml) {
  EXPECT_EQ(mathToHtml("a < b"), "<i>a</i> &lt; <i>b</i>");
  EXPECT_EQ(mathToHtml("a > b"), "<i>a</i> &gt; <i>b</i>");
  EXPECT_EQ(mathToHtml("\\&"), "&amp;");
  EXPECT_EQ(htmlProblem(mathToHtml("<script>")), "");
}

TEST(Math, UnknownCommandsAreErrors) {
  EXPECT_HAS(mathError("\\foo"), "unknown TeX command \\foo");
  EXPECT_HAS(mathError("x + \\newcommand{\\a}{b}"), "\\newcommand");
  EXPECT_HAS(mathError("\\"), "lone backslash");
  EXPECT_HAS(mathError("50%"), "`%`");
}

TEST(Math, UnbalancedBraces) {
  EXPECT_HAS(mathError("{x"), "unbalanced brace");
  EXPECT_HAS(mathError("x}"), "unbalanced brace");
  EXPECT_HAS(mathError("\\frac{1}{2"), "unbalanced brace");
  EXPECT_HAS(mathError("\\text{open"), "unbalanced brace");
  EXPECT_HAS(mathError("\\sqrt[3{x}"), "not closed");
}

TEST(Math, TooDeepNestingIsAnErrorNotACrash) {
  const int n = 90000;  // deep enough to overflow the stack if the depth were not limited
  std::string braces(n, '{');
  EXPECT_HAS(mathError(braces + "x" + std::string(n, '}')), "nested too deeply");
  std::string roots;
  for (int i = 0; i < 1000; ++i) roots += "\\sqrt{";
  EXPECT_HAS(mathError(roots), "nested too deeply");
  std::string scripts;
  for (int i = 0; i < 1000; ++i) scripts += "x^{";
  EXPECT_HAS(mathError(scripts), "nested too deeply");
  std::string lefts;
  for (int i = 0; i < 1000; ++i) lefts += "\\left";
  EXPECT_HAS(mathError(lefts + "("), "nested too deeply");
  // Within the limit, nested fractions in display math render.
  std::string fracs = "x";
  for (int i = 0; i < 5; ++i) fracs = "\\frac{" + fracs + "}{2}";
  EXPECT_EQ(htmlProblem(mathToHtml(fracs, true)), "");
}

TEST(Math, NoTexLeftInAnyFormulaOfTheSubset) {
  const std::vector<std::string> formulas = {
      "R_x(\\varphi) = \\begin{pmatrix} 1 & 0 & 0 \\\\ 0 & \\cos\\varphi & -\\sin\\varphi \\\\ 0 & \\sin\\varphi & "
      "\\cos\\varphi \\end{pmatrix} \\quad (3)",
      "O(n) = \\left\\{ A \\in \\mathbb{R}^{n \\times n} \\mid A^T A = A A^T = I_n \\right\\}",
      "\\hat{q} = \\left( \\cos\\frac{\\varphi}{2},\\ \\sin\\frac{\\varphi}{2}\\, \\mathbf{r} \\right)",
      "\\tilde{s} = \\begin{cases} (0, -r_z, r_y) & \\text{if } |r_x| < |r_y| \\\\ (-r_z, 0, r_x) & \\text{else} "
      "\\end{cases}",
      "h = \\operatorname{atan2}(-R_{31}, R_{33}), \\quad p = \\arcsin(R_{32})",
      "\\hat{s}(\\hat{q}_1, \\hat{q}_2, t) = (\\hat{q}_1 \\hat{q}_2^{-1})^t \\hat{q}_2",
      "\\det \\begin{vmatrix} a & b \\\\ c & d \\end{vmatrix} = ad - bc",
      "\\alpha R_1 + (1 - \\alpha) R_2 \\notin SO(3)", "\\big( x \\big) \\displaystyle \\sum_{i=1}^n x_i"};
  for (const auto& f : formulas) {
    for (bool display : {false, true}) {
      const std::string html = mathToHtml(f, display);
      EXPECT_FALSE(hasRawTex(html)) << f << "\n" << html;
      EXPECT_EQ(htmlProblem(html), "") << f << "\n" << html;
    }
  }
}

// ---- Markdown ---------------------------------------------------------------------------------

TEST(Markdown, BlocksAndInline) {
  const std::string html = markdownToHtml(
      "### Heading\n"
      "A paragraph\nover two lines with **bold**, *italic* and `code <x>`.\n"
      "\n"
      "- one\n"
      "- two\n  continued\n"
      "\n"
      "1. first\n"
      "2. second\n"
      "\n"
      "> quoted\n");
  EXPECT_EQ(html,
            "<h3>Heading</h3>\n"
            "<p>A paragraph over two lines with <b>bold</b>, <i>italic</i> and <code>code &lt;x&gt;</code>.</p>\n"
            "<ul>\n<li>one</li>\n<li>two continued</li>\n</ul>\n"
            "<ol>\n<li>first</li>\n<li>second</li>\n</ol>\n"
            "<blockquote>quoted</blockquote>\n");
}

TEST(Markdown, Tables) {
  const std::string html = markdownToHtml("| a | $b_1$ |\n|:---:|---|\n| 1 | $|x|$ |\n| 2 |\n");
  EXPECT_EQ(htmlProblem(html), "");
  EXPECT_EQ(count(html, "<th"), 2u);
  EXPECT_EQ(count(html, "<td"), 4u);  // the short row padded
  EXPECT_HAS(html, "<th align=\"center\">a</th>");
  EXPECT_HAS(html, "<sub>1</sub>");
  EXPECT_HAS(html, "|<i>x</i>|");  // the | inside math did not split the cell
}

TEST(Markdown, EscapingAndLiterals) {
  EXPECT_EQ(markdownToHtml("<script>alert('x') & \"y\"</script>"),
            "<p>&lt;script&gt;alert('x') &amp; &quot;y&quot;&lt;/script&gt;</p>\n");
  EXPECT_EQ(markdownToHtml("costs \\$5, 2 * 3 and \\*not italic\\*"), "<p>costs $5, 2 * 3 and *not italic*</p>\n");
  EXPECT_EQ(markdownToHtml("`$x$ \\alpha`"), "<p><code>$x$ \\alpha</code></p>\n");  // code is verbatim
  EXPECT_EQ(markdownToHtml("an *unclosed star"), "<p>an *unclosed star</p>\n");
  EXPECT_EQ(markdownToHtml("***both***"), "<p><b><i>both</i></b></p>\n");
  EXPECT_EQ(markdownToHtml("**bold *and italic***"), "<p><b>bold <i>and italic</i></b></p>\n");
  EXPECT_EQ(markdownToHtml("*a **b* c**"), "<p><i>a **b</i> c**</p>\n");  // crossing: never mis-nested
}

TEST(Markdown, MathInline) {
  EXPECT_EQ(markdownToHtml("angle $\\varphi = 80^\\circ$."), "<p>angle <i>φ</i> = 80°.</p>\n");
  const std::string display = markdownToHtml("before\n\n$$\n\\frac{1}{2}\n$$\nafter");
  EXPECT_HAS(display, "<table align=\"center\"");
  EXPECT_HAS(display, "<p>after</p>");
  EXPECT_HAS(markdownToHtml("$$x = 1$$"), "<p align=\"center\">");
}

TEST(Markdown, ErrorsNameTheLine) {
  EXPECT_HAS(markdownError("one\ntwo \\alpha\n"), "line 2: the TeX command \\alpha outside math");
  EXPECT_HAS(markdownError("one\n\nthree $x"), "line 3: a formula opened by $ is not closed");
  EXPECT_HAS(markdownError("a\n$$\nx\n"), "line 2: a display formula opened by $$ is not closed");
  EXPECT_HAS(markdownError("$$x$$ tail"), "text after the closing $$");
  EXPECT_HAS(markdownError("x\n- item $\\nope$"), "line 2: math: unknown TeX command \\nope");
  EXPECT_HAS(markdownError("| a |\n| $\\bad$ |"), "line 2:");
  EXPECT_HAS(markdownError("$ $"), "empty formula");
  std::string wide = "| a |\n|";
  for (int i = 0; i < 65; ++i) wide += " x |";
  EXPECT_HAS(markdownError(wide), "line 2: a table row with more than 64 cells");
}

TEST(Markdown, HostileInputCostsLinearTime) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::string> inputs;
  inputs.push_back(std::string(200000, '*'));
  std::string stars;
  for (int i = 0; i < 50000; ++i) stars += "*a ";
  inputs.push_back(stars);
  std::string mixed;
  for (int i = 0; i < 30000; ++i) mixed += "**a *b ";
  inputs.push_back(mixed);
  std::string backticks;
  for (int i = 0; i < 50000; ++i) backticks += "` ";
  inputs.push_back(backticks);
  std::string lines;
  for (int i = 0; i < 50000; ++i) lines += "- item\n| cell |\n> q\n";
  inputs.push_back(lines);
  std::string maths;
  for (int i = 0; i < 20000; ++i) maths += "$x_1^2$ ";
  inputs.push_back(maths);
  for (const auto& input : inputs) {
    const std::string html = markdownToHtml(input);
    EXPECT_EQ(htmlProblem(html), "") << input.substr(0, 40);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 20.0);  // quadratic behaviour would take minutes here
}

}  // namespace

namespace {

// A soup of the subset's own tokens, shuffled: whatever comes out is either a clear InputError
// or well-formed HTML of the allowed tags (the fuzz target does this at scale).
TEST(Robustness, TokenSoupGivesAnErrorOrWellFormedHtml) {
  const std::vector<std::string> tokens = {
      "\\frac", "{", "}", "\\begin{pmatrix}", "\\end{pmatrix}", "\\begin{cases}", "\\end{cases}", "&", "\\\\",
      "$", "$$", "*", "**", "`", "|", "\n", "\n\n", "^", "_", "\\sqrt", "[", "]", "\\left", "(", "\\right", ")",
      "\\text{", "a", "1", " ", "\\alpha", "<", ">", "#", "- ", "1. ", "> ", "\\", "\\hat", "\\mathbb{R}",
      "\\mathbf", "é", "\\,", "\\quad", "---", "title:", "\\|", "\\circ", "=", "-", "\\cdot", "\"", "'"};
  std::uint64_t state = 20261213;
  const auto next = [&] {  // splitmix64: the same soup on every platform
    state += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  };
  int html_outputs = 0, errors = 0;
  for (int round = 0; round < 4000; ++round) {
    std::string text;
    const int length = 1 + static_cast<int>(next() % 40);
    for (int k = 0; k < length; ++k) text += tokens[next() % tokens.size()];
    for (const bool display : {false, true}) {
      try {
        EXPECT_EQ(htmlProblem(mathToHtml(text, display)), "") << text;
        ++html_outputs;
      } catch (const InputError&) {
        ++errors;
      }
    }
    try {
      EXPECT_EQ(htmlProblem(markdownToHtml(text)), "") << text;
      ++html_outputs;
    } catch (const InputError&) {
      ++errors;
    }
    try {
      const Lesson lesson = parseLesson("---\ntitle: soup\n---\n" + text, "soup.md");
      for (const auto& step : lesson.steps) EXPECT_EQ(htmlProblem(step.text_html), "") << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("soup.md: "), std::string::npos) << e.what();
    }
  }
  // Both outcomes occur, so the soup exercises the renderer and the error paths.
  EXPECT_GT(html_outputs, 500);
  EXPECT_GT(errors, 500);
}

}  // namespace
