// The Exercise panel's formulas typeset as the lesson typesets them (lesson::mathToHtml), for
// every kind, and never broken inside a formula's brackets at any width. The documents are laid
// out by Qt's own text engine (QTextDocument, what QLabel and QTextBrowser use) and read back:
// subscripts are character formats with AlignSubScript, line breaks are the layouts' lines.
#include "exercise_panel.hpp"
#include "exercise_panel_text.hpp"
#include "rotation_model.hpp"

#include <rotlab/exercise/solution.hpp>
#include <rotlab/lesson/lesson.hpp>

#include <QFontMetricsF>
#include <QLabel>
#include <QTextBlock>
#include <QTextDocument>
#include <QTextEdit>
#include <QTextLayout>

#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <string>
#include <vector>

using namespace rotlab;
using namespace rotlab::exercise;
using rotlab::ui::ExercisePanel;
using rotlab::ui::RotationModel;

namespace {

/// The subscripted names of plain engine text ("R_z", "q_A") and its matrix entries ("R32").
std::vector<std::string> plainSubscripts(const std::string& text) {
  static const std::regex name(R"(\b[A-Za-z]_[A-Za-z0-9]+\b|\bR[1-3][1-3]\b)");
  std::vector<std::string> out;
  for (std::sregex_iterator it(text.begin(), text.end(), name), end; it != end; ++it) out.push_back(it->str());
  return out;
}

/// ASCII subscripts left in laid-out text ("R_z"); a typeset R_{32} reads back as "R32" there.
std::vector<std::string> underscoresLeft(const std::string& text) {
  static const std::regex name(R"(\b[A-Za-z]_[A-Za-z0-9]+\b)");
  std::vector<std::string> out;
  for (std::sregex_iterator it(text.begin(), text.end(), name), end; it != end; ++it) out.push_back(it->str());
  return out;
}

/// The text laid out in subscript, fragment by fragment, of an HTML document.
std::vector<QString> subscriptFragments(const QString& html) {
  QTextDocument doc;
  doc.setHtml(html);
  std::vector<QString> out;
  for (QTextBlock b = doc.begin(); b != doc.end(); b = b.next())
    for (auto it = b.begin(); !it.atEnd(); ++it)
      if (it.fragment().charFormat().verticalAlignment() == QTextCharFormat::AlignSubScript) out.push_back(it.fragment().text());
  return out;
}

int countTextSubscripts(const QString& html) { return static_cast<int>(subscriptFragments(html).size()); }

std::string plainOf(const QString& html) {
  QTextDocument doc;
  doc.setHtml(html);
  return doc.toPlainText().toStdString();
}

TEST(ExerciseText, EveryKindsQuestionAndSolutionAreTypeset) {
  RotationModel model;
  ExercisePanel panel(model);
  auto* statement_label = panel.findChild<QLabel*>(QStringLiteral("exerciseStatement"));
  auto* solution = panel.findChild<QTextEdit*>(QStringLiteral("exerciseSolution"));
  ASSERT_TRUE(statement_label && solution);
  int kinds_with_subscripts = 0;
  for (Kind kind : allKinds()) {
    bool any = false;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      const Exercise e = generate(kind, seed);
      panel.setExercise(e, QStringLiteral("test"));
      panel.showSolution();
      const Solution s = solveStepByStep(e);
      std::string plain_solution = s.question + "\n" + s.answer;
      for (const auto& step : s.steps) {
        plain_solution += "\n" + step.heading;
        for (const auto& line : step.lines) plain_solution += "\n" + line;
      }
      // What a student reads: no name_subscript left as ASCII.
      const std::string shown_question = plainOf(statement_label->text());
      const std::string shown_solution = solution->toPlainText().toStdString();
      EXPECT_TRUE(underscoresLeft(shown_question).empty()) << kindName(kind) << ": " << shown_question;
      EXPECT_TRUE(underscoresLeft(shown_solution).empty()) << kindName(kind) << ": " << shown_solution;
      // Each subscripted name is laid out as the lesson lays it out: the lesson's own HTML of
      // the name is in the label, and the document has that many subscripts at least.
      const std::vector<std::string> names = plainSubscripts(statement(e).text);
      for (const std::string& n : names) {
        const std::size_t cut = n.find('_');
        const std::string tex = cut == std::string::npos ? "R_{" + n.substr(1) + "}" : n.substr(0, cut) + "_{" + n.substr(cut + 1) + "}";
        EXPECT_TRUE(statement_label->text().contains(QString::fromStdString(lesson::mathToHtml(tex)))) << kindName(kind) << ": " << n;
      }
      EXPECT_GE(countTextSubscripts(statement_label->text()), static_cast<int>(names.size())) << kindName(kind);
      const std::size_t solution_names = plainSubscripts(plain_solution).size();
      EXPECT_GE(static_cast<std::size_t>(countTextSubscripts(solution->toHtml())), solution_names) << kindName(kind);
      any = any || solution_names > 0;
    }
    kinds_with_subscripts += any ? 1 : 0;
  }
  EXPECT_GE(kinds_with_subscripts, 6) << "most kinds write subscripts in their solutions";
}

/// The start positions of the laid-out lines of `html` at `width_px`, in the document's text.
std::vector<int> lineStarts(QTextDocument& doc, double width_px) {
  doc.setTextWidth(width_px);
  EXPECT_GT(doc.size().height(), 0.0);  // lays the document out
  std::vector<int> out;
  for (QTextBlock b = doc.begin(); b != doc.end(); b = b.next()) {
    QTextLayout* layout = b.layout();
    for (int i = 1; i < layout->lineCount(); ++i) out.push_back(b.position() + layout->lineAt(i).textStart());
  }
  return out;
}

TEST(ExerciseText, NoLineBreaksInsideAFormulasBrackets) {
  const std::string text =
      "at gimbal lock only h + r is fixed: cos(h + r) = R11 and sin(h + r) = R21, so turn by R_z(ψ) R_y(−θ) "
      "until the nose points along (1, 1, 0)/√2, written (x, y, z, w) by some (the angle of the rotation between them)";
  QTextDocument doc;
  doc.setHtml(rotlab::ui::typesetExerciseText(text));
  const std::string laid_out = doc.toPlainText().toStdString();
  const QString plain = doc.toPlainText();
  // Formula groups (never broken) and one prose group (may break), found in the laid-out text.
  const QStringList formulas = {QStringLiteral("cos(h + r)"), QStringLiteral("sin(h + r)"), QStringLiteral("(1, 1, 0)"),
                                QStringLiteral("(x, y, z, w)"), QString::fromUtf8("(−θ)")};
  const auto normalize = [](QString s) { return s.replace(QChar(0x00A0), QLatin1Char(' ')); };
  const QString flat = normalize(plain);
  const QString prose = QStringLiteral("(the angle of the rotation between them)");
  bool prose_broke = false;
  // From the narrowest width every formula fits on a line (narrower, Qt must break anywhere).
  const QFontMetricsF metrics(doc.defaultFont());
  double widest_px = 0;
  for (const QString& f : formulas) widest_px = std::max(widest_px, metrics.horizontalAdvance(f));
  for (double width_px = widest_px * 1.25 + 2 * doc.documentMargin(); width_px <= 500; width_px += 7) {
    const std::vector<int> starts = lineStarts(doc, width_px);
    for (const QString& f : formulas) {
      const int at = flat.indexOf(f);
      ASSERT_GE(at, 0) << f.toStdString() << " not in " << laid_out;
      for (int start : starts)
        EXPECT_FALSE(start > at && start < at + f.size()) << "a line starts inside " << f.toStdString() << " at " << width_px << " px";
    }
    const int p = flat.indexOf(prose);
    for (int start : starts) prose_broke = prose_broke || (start > p && start < p + prose.size());
  }
  EXPECT_TRUE(prose_broke) << "prose in brackets still wraps at narrow widths";
  EXPECT_GT(lineStarts(doc, 60).size(), 10u) << "the text wraps at a narrow width";
}

}  // namespace
