#pragma once
// LessonView: the text side of a lesson step, in the lecture-hall theme - the step
// counter ("Step 4 / 15") and progress dots, the title, the step's typeset text, the matrix
// under study with its determinant and orthogonality error (eq. (1)-(2)), the exercise question,
// the boxed `try:` line and, for the presenter only, the speaker notes and a key reminder.
// An exporting view (Audience::Export) never shows notes or key hints. Long text shrinks
// (down to lesson_theme::kMinBodyPx) rather than being cut off.

#include <rotlab/lesson/lesson.hpp>

#include <QColor>
#include <QWidget>

class QLabel;
class QTextBrowser;

namespace rotlab::ui {

class ProgressDots;

class LessonView : public QWidget {
  Q_OBJECT

 public:
  enum class Audience { Slide, Export };  // the lesson window's slide; a picture for the web
  explicit LessonView(Audience audience, QWidget* parent = nullptr);
  ~LessonView() override;

  /// Shows step `step_number` (1-based) of `lesson`; the lesson must outlive the call only.
  void showStep(const lesson::Lesson& lesson, int step_number);
  /// Type sizes relative to a 1080 px tall screen (1.0 there; 2.0 on a 4K projector).
  void setScale(double scale);
  double scale() const { return scale_; }
  /// The key reminder under the slide (the window's only; off while a presenter view shows the keys).
  void setKeyHintsVisible(bool visible);

  /// For tests.
  QLabel* counterLabel() const { return counter_; }
  QLabel* titleLabel() const { return title_; }
  QTextBrowser* body() const { return body_; }
  QLabel* matrixLabel() const { return matrix_; }
  QLabel* exerciseLabel() const { return exercise_; }
  QLabel* tryLabel() const { return try_; }
  /// The body's font size after fitting the text, in pixels.
  int bodyPixelSize() const { return body_px_; }
  /// The height the step needs to show whole at the smallest type (kMinBodyPx), at the view's
  /// width: what the lesson layout leaves it before it sizes the editors.
  int heightNeededAtSmallestType();
  /// Pixels the step lacks to show whole at the current size (0: it fits).
  int missingHeightPx() const;
  /// The type size after fitting, as a fraction of the full size (1 when nothing had to shrink).
  double fitFraction() const { return fit_; }

  /// The colours of the boxes' HTML: the lecture-hall theme's, or a handout's on paper.
  struct BoxColors {
    QColor accent;  // "Question:"
    QColor dim;     // the answer format
    QColor good;    // "a rotation"
    QColor bad;     // "not a rotation"
  };
  static BoxColors slideColors();
  /// The matrix box's HTML for a studied matrix (entries, det, max |(M^T M - I)_ij|, verdict).
  static QString matrixHtml(const lesson::StudiedMatrix& m, const BoxColors& colors = slideColors());
  /// The exercise box's HTML: the question, its matrix, the answer's format (never the key).
  static QString exerciseHtml(const exercise::Exercise& e, const BoxColors& colors = slideColors());

 protected:
  void resizeEvent(QResizeEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void applyStyle(double fit = 1.0);
  void fitBody();
  void applyFit(double fit);
  bool fits() const;

  Audience audience_;
  double scale_ = 1.0;
  int body_px_ = 0;
  bool fitting_ = false;
  double fit_ = 1.0;
  QLabel* counter_;
  QLabel* lesson_title_;
  ProgressDots* dots_;
  QLabel* title_;
  QTextBrowser* body_;
  QLabel* matrix_;
  QLabel* exercise_;
  QLabel* try_;
  QLabel* keys_hint_;
};

/// A row of dots, one per step: done steps filled, the current one larger and in the accent
/// colour, the rest hollow. Over 40 steps it becomes a bar.
class ProgressDots : public QWidget {
  Q_OBJECT

 public:
  explicit ProgressDots(QWidget* parent = nullptr);
  void setProgress(int step_number, int step_count);
  void setScale(double scale);
  QSize sizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  int current_ = 0;
  int count_ = 0;
  double scale_ = 1.0;
};

}  // namespace rotlab::ui
