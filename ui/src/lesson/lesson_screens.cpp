#include "lesson/lesson_screens.hpp"

#include "lesson/presenter_view.hpp"

#include <QGuiApplication>
#include <QWidget>

namespace rotlab::ui {

LessonScreens::LessonScreens(QWidget* window, QObject* parent) : QObject(parent), window_(window) {}

void LessonScreens::ensurePresenter() {
  if (presenter_ != nullptr) return;
  presenter_ = new PresenterView(window_);
  connect(presenter_, &PresenterView::next, this, &LessonScreens::next);
  connect(presenter_, &PresenterView::previous, this, &LessonScreens::previous);
  connect(presenter_, &PresenterView::blackScreen, this, &LessonScreens::blackScreen);
  connect(presenter_, &PresenterView::leave, this, &LessonScreens::leave);
  if (lesson_ != nullptr) presenter_->showStep(*lesson_, step_number_);  // opened by N mid-lesson
}

namespace {

// Onto another X screen (not a virtual sibling): Qt makes the window anew there.
void changeXScreen(QWidget* window, QScreen* screen) {
  if (window->screen() == screen || window->screen() == nullptr || window->screen()->virtualSiblings().contains(screen))
    return;
  const bool was_visible = window->isVisible();
  if (was_visible) window->hide();  // shown again below, once made on the new screen
  window->setScreen(screen);
  if (was_visible) window->show();
}

}  // namespace

void LessonScreens::moveToScreen(QWidget* window, QScreen* screen) {
  if (screen == nullptr) return;
  const QRect area = screen->availableGeometry();
  changeXScreen(window, screen);
  const QSize size = window->size().boundedTo(area.size());
  window->setGeometry(QRect(area.topLeft() + QPoint((area.width() - size.width()) / 2, (area.height() - size.height()) / 2),
                            size));
}

void LessonScreens::begin() {
  const QList<QScreen*> screens = QGuiApplication::screens();
  presenter_screen_ = window_->screen() != nullptr ? window_->screen() : QGuiApplication::primaryScreen();
  projector_ = presenter_screen_;
  two_screens_ = screens.size() >= 2;
  if (two_screens_) {
    if (projector_index_ >= 0 && projector_index_ < screens.size()) {
      projector_ = screens[projector_index_];
      if (projector_ == presenter_screen_)  // the window's screen is the projector: the presenter goes elsewhere
        for (QScreen* s : screens)
          if (s != projector_) {
            presenter_screen_ = s;
            break;
          }
    } else {
      for (QScreen* s : screens)
        if (s != presenter_screen_) {
          projector_ = s;
          break;
        }
    }
    moveToScreen(window_, projector_);
  }
  blank_.clear();
  if (two_screens_ || presenter_forced_) {
    ensurePresenter();
    presenter_->restartTimer();
    presenter_->setNotesVisible(true);
    showPresenter();
  } else if (presenter_ != nullptr) {
    presenter_->restartTimer();
  }
}

void LessonScreens::showPresenter() {
  ensurePresenter();
  if (!presenter_->isVisible()) {
    QScreen* screen = presenter_screen_ != nullptr ? presenter_screen_.data() : QGuiApplication::primaryScreen();
    if (two_screens_) {
      // The whole laptop screen: the lecturer reads it from a step away.
      changeXScreen(presenter_, screen);
      presenter_->setGeometry(screen->availableGeometry());
    } else {
      moveToScreen(presenter_, screen);
    }
  }
  updateProjectorText();
  presenter_->show();
  presenter_->raise();
}

void LessonScreens::end(QScreen* screen) {
  if (presenter_ != nullptr) presenter_->hide();
  lesson_ = nullptr;
  if (screen != nullptr) changeXScreen(window_, screen);
  two_screens_ = false;
}

bool LessonScreens::presenterShown() const { return presenter_ != nullptr && presenter_->isVisible(); }

void LessonScreens::showStep(const lesson::Lesson& lesson, int step_number) {
  lesson_ = &lesson;
  step_number_ = step_number;
  if (presenter_ != nullptr) presenter_->showStep(lesson, step_number);
}

void LessonScreens::setNotesVisible(bool visible) {
  if (two_screens_ || presenter_forced_) {
    ensurePresenter();
    presenter_->setNotesVisible(visible);
    if (!presenter_->isVisible()) showPresenter();
    return;
  }
  // One screen: the notes are a window of their own, opened and closed by N.
  if (visible) {
    ensurePresenter();
    presenter_->setNotesVisible(true);
    showPresenter();
  } else if (presenter_ != nullptr) {
    presenter_->hide();
  }
}

void LessonScreens::setProjectorBlank(const QString& what) {
  blank_ = what;
  updateProjectorText();
}

void LessonScreens::updateProjectorText() {
  if (presenter_ == nullptr) return;
  if (!two_screens_) {
    presenter_->setProjectorText(tr("One screen: this window may be seen by the hall"));
    return;
  }
  const int index = static_cast<int>(QGuiApplication::screens().indexOf(projector_.data()));
  const QRect g = projector_ != nullptr ? projector_->geometry() : QRect();
  QString text = tr("Projector: screen %1 (%2x%3)").arg(index + 1).arg(g.width()).arg(g.height());
  if (!blank_.isEmpty()) text += tr(" \u2014 %1").arg(blank_);
  presenter_->setProjectorText(text);
}

}  // namespace rotlab::ui
