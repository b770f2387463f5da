#include "lesson/presenter_view.hpp"

#include "lesson/lesson_theme.hpp"

#include <QCloseEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTextBrowser>
#include <QTime>
#include <QVBoxLayout>

namespace rotlab::ui {

namespace theme = lesson_theme;

namespace {

QLabel* makeLabel(const char* name, QWidget* parent) {
  auto* label = new QLabel(parent);
  label->setObjectName(QString::fromLatin1(name));
  label->setWordWrap(true);
  label->setTextInteractionFlags(Qt::NoTextInteraction);
  return label;
}

QString hoursMinutesSeconds(qint64 ms) {
  const qint64 s = ms / 1000;
  return QStringLiteral("%1:%2:%3")
      .arg(s / 3600)
      .arg((s / 60) % 60, 2, 10, QLatin1Char('0'))
      .arg(s % 60, 2, 10, QLatin1Char('0'));
}

}  // namespace

PresenterView::PresenterView(QWidget* main_window) : QWidget(main_window, Qt::Window) {
  setObjectName(QStringLiteral("presenterView"));
  setWindowTitle(tr("rotlab \u2014 presenter"));
  setAttribute(Qt::WA_StyledBackground, true);
  counter_ = makeLabel("presenterCounter", this);
  current_title_ = makeLabel("presenterTitle", this);
  current_text_ = new QTextBrowser(this);
  current_text_->setObjectName(QStringLiteral("presenterText"));
  current_text_->setFocusPolicy(Qt::NoFocus);  // the keys belong to the lesson
  current_text_->setFrameShape(QFrame::NoFrame);
  next_ = makeLabel("presenterNext", this);
  next_->setTextFormat(Qt::RichText);
  notes_ = makeLabel("presenterNotes", this);
  notes_->setTextFormat(Qt::PlainText);
  notes_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  clock_ = makeLabel("presenterClock", this);
  elapsed_ = makeLabel("presenterElapsed", this);
  projector_ = makeLabel("presenterProjector", this);
  auto* keys = makeLabel("presenterKeys", this);
  keys->setText(tr("PgDn \u2192 Space: next    PgUp \u2190: back    N: notes    B: black    W: white    Esc: leave"));

  auto button = [this](const QString& text, const char* name) {
    auto* b = new QPushButton(text, this);
    b->setObjectName(QString::fromLatin1(name));
    b->setFocusPolicy(Qt::NoFocus);  // a click moves; the keys stay the lesson's
    return b;
  };
  previous_button_ = button(tr("\u2190 Previous"), "presenterPrevious");
  next_button_ = button(tr("Next \u2192"), "presenterNextButton");
  QPushButton* black = button(tr("Black screen"), "presenterBlack");
  QPushButton* leave_button = button(tr("Leave lesson"), "presenterLeave");
  connect(previous_button_, &QPushButton::clicked, this, &PresenterView::previous);
  connect(next_button_, &QPushButton::clicked, this, &PresenterView::next);
  connect(black, &QPushButton::clicked, this, &PresenterView::blackScreen);
  connect(leave_button, &QPushButton::clicked, this, &PresenterView::leave);

  // Left: what the hall sees now (title, text) and what comes next. Right: the clock, the
  // timer and the notes, large. Bottom: the buttons and the keys.
  auto* left = new QVBoxLayout;
  left->addWidget(counter_);
  left->addWidget(current_title_);
  left->addWidget(current_text_, 3);
  left->addWidget(next_, 1);
  auto* right = new QVBoxLayout;
  auto* times = new QHBoxLayout;
  times->addWidget(clock_);
  times->addStretch(1);
  times->addWidget(elapsed_);
  right->addLayout(times);
  right->addWidget(projector_);
  right->addWidget(notes_, 1);
  auto* buttons = new QHBoxLayout;
  for (QPushButton* b : {previous_button_, next_button_, black, leave_button}) buttons->addWidget(b);
  buttons->addStretch(1);
  buttons->addWidget(keys, 2);
  auto* grid = new QGridLayout(this);
  grid->addLayout(left, 0, 0);
  grid->addLayout(right, 0, 1);
  grid->addLayout(buttons, 1, 0, 1, 2);
  grid->setColumnStretch(0, 1);
  grid->setColumnStretch(1, 1);

  setStyleSheet(QStringLiteral(
                    "#presenterView { background: %1; }"
                    "#presenterView QLabel { color: %2; font-size: 20px; }"
                    "#presenterCounter { color: %3; font-weight: bold; }"
                    "#presenterTitle { color: %4; font-size: 30px; font-weight: bold; }"
                    "#presenterText { background: %1; color: %2; font-size: 18px; }"
                    "#presenterNext { color: %3; border-top: 2px dashed #5a6878; padding-top: 8px; }"
                    "#presenterNotes { font-size: 26px; background: #161d26; padding: 12px; border-radius: 6px; }"
                    "#presenterClock, #presenterElapsed { font-size: 44px; font-weight: bold; color: %4; }"
                    "#presenterKeys { color: #8a949e; font-size: 15px; }"
                    "#presenterView QPushButton { background: #263140; color: %2; border: 2px solid #5a6878;"
                    "  font-size: 18px; padding: 8px 16px; }")
                    .arg(theme::css(theme::kBackground), theme::css(theme::kText), theme::css(theme::kDim),
                         theme::css(theme::kTitle)));

  connect(&clock_timer_, &QTimer::timeout, this, &PresenterView::updateClock);
  clock_timer_.start(1000);
  restartTimer();
  resize(1000, 700);
}

void PresenterView::showStep(const lesson::Lesson& lesson, int step_number) {
  const int count = static_cast<int>(lesson.steps.size());
  step_number = std::clamp(step_number, 1, count);
  const lesson::Step& step = lesson.steps[static_cast<std::size_t>(step_number - 1)];
  counter_->setText(tr("Step %1 / %2").arg(step_number).arg(count));
  current_title_->setText(QString::fromStdString(step.title));
  current_text_->setHtml(QString::fromStdString(step.text_html));
  if (step_number < count) {
    const lesson::Step& after = lesson.steps[static_cast<std::size_t>(step_number)];
    next_->setText(tr("<b>Next:</b> %1").arg(QString::fromStdString(after.title).toHtmlEscaped()));
  } else {
    next_->setText(tr("<b>Next:</b> \u2014 (the last step)"));
  }
  has_notes_ = !step.notes.empty();
  notes_->setText(has_notes_ ? QString::fromStdString(step.notes) : tr("(no notes for this step)"));
  notes_->setVisible(notes_visible_);
}

void PresenterView::setNotesVisible(bool visible) {
  notes_visible_ = visible;
  notes_->setVisible(visible);
}

void PresenterView::setProjectorText(const QString& text) { projector_->setText(text); }

void PresenterView::restartTimer() {
  elapsed_timer_.start();
  updateClock();
}

void PresenterView::updateClock() {
  clock_->setText(QTime::currentTime().toString(QStringLiteral("HH:mm")));
  elapsed_->setText(hoursMinutesSeconds(elapsed_timer_.elapsed()));
}

void PresenterView::closeEvent(QCloseEvent* event) {
  event->accept();  // just hidden (the window's child): N or the Lesson menu brings it back
}

}  // namespace rotlab::ui
