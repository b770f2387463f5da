#include <rotlab/ui/session_keeper.hpp>

#include "keyframe_panel.hpp"
#include "lesson/classroom_mode.hpp"
#include <rotlab/ui/main_window.hpp>
#include <rotlab/ui/rotation_model.hpp>
#include "session/atomic_file.hpp"

#include <QCloseEvent>
#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QLockFile>
#include <QPointer>
#include <QStandardPaths>
#include <QStatusBar>
#include <QSysInfo>
#include <QThread>

#include <QSocketNotifier>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iterator>

#include <fcntl.h>
#include <unistd.h>

namespace rotlab::ui::session {

namespace {

constexpr int kStatusTimeoutMs = 15000;
constexpr int kMinAutosaveMs = 10;
constexpr int kMaxAutosaveMs = 3600000;
constexpr int kReportEveryNthFailure = 12;  // a lasting failure (full disk) is repeated, not spammed
// QLockFile creates a lock file and then writes its pid into it, microseconds apart. A lock
// file still naming no one after this long was left by a holder killed in between: for the
// lock itself (which no pid check can then call stale) and for the "<lock>.rmlock" QLockFile
// holds while it takes a stale lock over (which it would respect for 30 s).
constexpr qint64 kUnnamedLockAgeMs = 1000;
constexpr unsigned long kLockRetryMs = 20;

bool unnamedLockFile(const QString& lock_path) {
  qint64 pid = 0;
  QString host;
  QString app;
  return QFileInfo::exists(lock_path) && !QLockFile(lock_path).getLockInfo(&pid, &host, &app);
}

bool olderThanMs(const QString& file_path, qint64 age_ms) {
  return QFileInfo(file_path).lastModified().msecsTo(QDateTime::currentDateTime()) >= age_ms;
}

// The lock names a process of this machine that has ended, or whose pid now belongs to another
// program (QLockFile's own test: the lock's application name against the pid's executable).
bool holderIsGone(const QLockFile& lock) {
  qint64 pid = 0;
  QString host;
  QString app;
  if (!lock.getLockInfo(&pid, &host, &app) || pid <= 0) return false;
  if (!host.isEmpty() && host != QSysInfo::machineHostName()) return false;
  if (::kill(static_cast<pid_t>(pid), 0) == -1 && errno == ESRCH) return true;
  const QString executable = QFileInfo(QStringLiteral("/proc/%1/exe").arg(pid)).symLinkTarget();
  return !executable.isEmpty() && !app.isEmpty() && QFileInfo(executable).fileName() != app;
}

// Takes `lock` (stale by pid only), removing what a killed holder or taker left unnamed. While
// an unnamed file is young it may be a live instance's that is just writing its pid: retried
// until it is named (and decided by its pid) or old enough to be abandoned. Gives up after
// kGiveUpMs (a file that cannot be removed, a time stamp in the future).
bool takeLock(QLockFile& lock) {
  lock.setStaleLockTime(0);
  const QString removal_path = lock.fileName() + QStringLiteral(".rmlock");
  constexpr qint64 kGiveUpMs = 2 * kUnnamedLockAgeMs;
  QElapsedTimer waited;
  waited.start();
  for (;;) {
    if (lock.tryLock(0)) return true;
    if (lock.error() != QLockFile::LockFailedError) return false;
    const bool lock_unnamed = unnamedLockFile(lock.fileName());
    const bool removal_unnamed = !lock_unnamed && holderIsGone(lock) && unnamedLockFile(removal_path);
    if (!lock_unnamed && !removal_unnamed) return false;  // a live holder, or a taker naming itself
    if (waited.elapsed() > kGiveUpMs) return false;
    bool removed = false;
    if (lock_unnamed && olderThanMs(lock.fileName(), kUnnamedLockAgeMs)) removed = lock.removeStaleLockFile();
    if (removal_unnamed && olderThanMs(removal_path, kUnnamedLockAgeMs)) removed = QFile::remove(removal_path);
    if (!removed) QThread::msleep(kLockRetryMs);
  }
}

QString localTime(const QString& iso_utc) {
  const QDateTime t = QDateTime::fromString(iso_utc, Qt::ISODateWithMs);
  return t.isValid() ? t.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss")) : iso_utc;
}

// The state as written, but without what changes on every write (time stamp, exit flag):
// equal strings mean nothing needs writing.
std::string stateOnly(SessionData d) {
  d.saved_at_utc.clear();
  d.clean_exit = false;
  return sessionJson(d);
}

// The self-pipe: a signal handler may only write(); the event loop reads and acts.
int g_signal_pipe[2] = {-1, -1};
constexpr int kHandledSignals[] = {SIGTERM, SIGINT, SIGHUP};
struct sigaction g_previous_actions[3];  // what was installed before, restored afterwards

extern "C" void onSignal(int signal_number) {
  const int saved_errno = errno;
  const char byte = static_cast<char>(signal_number);
  [[maybe_unused]] const ssize_t n = ::write(g_signal_pipe[1], &byte, 1);
  errno = saved_errno;
}

}  // namespace

SessionKeeper::SessionKeeper(RotationModel* model, QString path, QObject* parent)
    : QObject(parent), model_(model), path_(std::move(path)) {
  connect(&timer_, &QTimer::timeout, this, [this] { autosaveIfChanged(); });
}

SessionKeeper::~SessionKeeper() { restoreSignalHandlers(); }  // lock_ unlocks (removes the file) itself

QString SessionKeeper::anotherInstanceMessage() {
  return tr("Another rotlab-gui is running: this window's state is not saved as the session.");
}

bool SessionKeeper::claimSession() {
  if (ownership_ != Ownership::Undecided) return ownership_ == Ownership::Owner;
  QDir().mkpath(QFileInfo(path_).absolutePath());
  lock_ = std::make_unique<QLockFile>(lockPath(path_));
  // Held for the whole run: never stale by age (QLockFile's default, 30 s, would let a second
  // instance take a live lock); a crashed holder is recognized by its pid instead.
  if (takeLock(*lock_)) {
    ownership_ = Ownership::Owner;
    return true;
  }
  if (lock_->error() != QLockFile::LockFailedError) {
    // No lock can be made here (read-only or full disk): that is not another instance.
    std::fprintf(stderr, "rotlab-gui: cannot create %s; going on without it\n", lockPath(path_).toLocal8Bit().constData());
    lock_.reset();
    ownership_ = Ownership::Owner;
    return true;
  }
  qint64 pid = 0;
  QString host;
  QString app;
  lock_->getLockInfo(&pid, &host, &app);
  lock_.reset();
  ownership_ = Ownership::Other;
  restore_message_ = anotherInstanceMessage();
  std::fprintf(stderr, "rotlab-gui: %s (%s is held by process %lld)\n", restore_message_.toLocal8Bit().constData(),
               lockPath(path_).toLocal8Bit().constData(), static_cast<long long>(pid));
  return false;
}

QString SessionKeeper::defaultPath() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/session.json");
}

bool SessionKeeper::restoreDisabledByEnvironment() {
  const QByteArray v = qgetenv("ROTLAB_NO_RESTORE");
  return !v.isEmpty() && v != "0";
}

int SessionKeeper::autosaveIntervalFromEnvironment() {
  bool ok = false;
  const int ms = qEnvironmentVariableIntValue("ROTLAB_AUTOSAVE_MS", &ok);
  if (!ok) return kDefaultAutosaveMs;
  if (ms < kMinAutosaveMs || ms > kMaxAutosaveMs) {
    std::fprintf(stderr, "rotlab-gui: ROTLAB_AUTOSAVE_MS=%d is outside [%d, %d]; autosaving every %d ms\n", ms,
                 kMinAutosaveMs, kMaxAutosaveMs, kDefaultAutosaveMs);
    return kDefaultAutosaveMs;
  }
  return ms;
}

QString SessionKeeper::restoreModel() {
  restored_.reset();
  restore_message_.clear();
  if (!claimSession()) {
    restore_message_ = anotherInstanceMessage();
    return restore_message_;  // neither its file nor its temporaries are this window's
  }
  const QFileInfo info(path_);
  // A kill between naming a finished temporary and its rename leaves one behind: drop it.
  const QDir folder = info.absoluteDir();
  for (const QString& stale : folder.entryList({atomicTemporaryPattern(info.fileName())}, QDir::Files | QDir::Hidden))
    QFile::remove(folder.filePath(stale));
  if (!info.exists() && !info.isSymLink()) return {};  // the first start
  try {
    SessionData data = readSessionFile(path_);
    model_->restore(data.model);
    last_written_state_ = stateOnly(data);
    layout_geometry_ = data.window_geometry;
    layout_state_ = data.window_state;
    restore_message_ = data.clean_exit
                           ? tr("Restored your last session (%1).").arg(localTime(data.saved_at_utc))
                           : tr("Restored the autosave of %1: rotlab did not close normally last time "
                                "(at most the last few seconds are lost).")
                                 .arg(localTime(data.saved_at_utc));
    restored_ = std::move(data);
  } catch (const std::exception& e) {
    restore_message_ = setAside(QString::fromStdString(e.what()));
  }
  return restore_message_;
}

void SessionKeeper::keepUnsavedKeyframesBeforeOverride() {
  if (!restored_ || !model_->keyframesModified()) return;
  const QString stamp = QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-HHmmss"));
  const QString copy = path_ + QStringLiteral(".unsaved-") + stamp;
  try {
    writeFileAtomically(copy, QByteArray::fromStdString(sessionJson(*restored_)));
    restore_message_ += tr(" The unsaved keyframes of the last session are kept in %1.").arg(copy);
  } catch (const std::exception& e) {
    restore_message_ += tr(" The unsaved keyframes of the last session could not be kept: %1.").arg(QString::fromStdString(e.what()));
  }
}

QString SessionKeeper::setAside(const QString& reason) {
  const QString stamp = QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-HHmmss"));
  QString target = path_ + QStringLiteral(".corrupt-") + stamp;
  for (int n = 2; QFileInfo::exists(target) || QFileInfo(target).isSymLink(); ++n)
    target = path_ + QStringLiteral(".corrupt-") + stamp + QLatin1Char('-') + QString::number(n);
  QString message;
  if (QDir().rename(path_, target)) {
    message = tr("The session could not be restored (%1); it was set aside as %2. Starting fresh.").arg(reason, target);
  } else {
    message = tr("The session could not be restored (%1), nor set aside as %2. Starting fresh.").arg(reason, target);
  }
  std::fprintf(stderr, "rotlab-gui: %s\n", message.toLocal8Bit().constData());
  return message;
}

void SessionKeeper::attach(MainWindow* window) {
  window_ = window;
  const bool owner = claimSession();
  if (restored_) {
    if (!restored_->window_geometry.isEmpty()) window->restoreGeometry(restored_->window_geometry);
    if (!restored_->window_state.isEmpty()) window->restoreState(restored_->window_state);
  }
  layout_geometry_ = window->classroom()->explorerGeometry();
  layout_state_ = window->classroom()->explorerState();
  connect(this, &SessionKeeper::statusMessage, window,
          [window](const QString& message) { window->statusBar()->showMessage(message, kStatusTimeoutMs); });
  window->installEventFilter(this);
  // Not saving is lasting news: that message stays (until another replaces it).
  if (!restore_message_.isEmpty()) window->statusBar()->showMessage(restore_message_, owner ? kStatusTimeoutMs : 0);
  // A quit that closes no window (the session manager logging out) still saves.
  connect(QCoreApplication::instance(), &QCoreApplication::aboutToQuit, this, [this] {
    if (timer_.isActive() || window_ != nullptr) saveNow(true);
  });
}

void SessionKeeper::startAutosave(int interval_ms) {
  if (interval_ms <= 0 || !claimSession()) {  // another instance's session: nothing to autosave
    timer_.stop();
    return;
  }
  timer_.start(interval_ms);
}

void SessionKeeper::handleTerminationSignals() {
  if (g_signal_pipe[0] >= 0) return;
  if (::pipe2(g_signal_pipe, O_CLOEXEC | O_NONBLOCK) != 0) {
    std::fprintf(stderr, "rotlab-gui: no signal handling (pipe: %s)\n", std::strerror(errno));
    return;
  }
  signal_notifier_ = new QSocketNotifier(g_signal_pipe[0], QSocketNotifier::Read, this);
  connect(signal_notifier_, &QSocketNotifier::activated, this, &SessionKeeper::onTerminationSignal);
  struct sigaction action {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  for (std::size_t i = 0; i < std::size(kHandledSignals); ++i) sigaction(kHandledSignals[i], &action, &g_previous_actions[i]);
  handles_signals_ = true;
}

void SessionKeeper::restoreSignalHandlers() {
  if (!handles_signals_) return;
  handles_signals_ = false;
  // The handlers first: from here on a signal acts as before, never into a closed pipe.
  for (std::size_t i = 0; i < std::size(kHandledSignals); ++i) sigaction(kHandledSignals[i], &g_previous_actions[i], nullptr);
  // Possibly called from the notifier's own activated(): disabled now, deleted later.
  signal_notifier_->setEnabled(false);
  signal_notifier_->deleteLater();
  signal_notifier_ = nullptr;
  ::close(g_signal_pipe[0]);
  ::close(g_signal_pipe[1]);
  g_signal_pipe[0] = g_signal_pipe[1] = -1;
}

void SessionKeeper::onTerminationSignal() {
  char bytes[16];
  while (::read(g_signal_pipe[0], bytes, sizeof bytes) > 0) {
  }
  restoreSignalHandlers();  // a second signal while saving or shutting down is not swallowed
  timer_.stop();
  if (!saveNow(true))
    std::fprintf(stderr, "rotlab-gui: the session was not saved: %s\n", last_error_.toLocal8Bit().constData());
  window_ = nullptr;  // saved: neither the close nor aboutToQuit saves again
  QCoreApplication::quit();
}

SessionData SessionKeeper::collect(bool clean_exit) const {
  SessionData d;
  d.model = model_->snapshot();
  if (window_ != nullptr) {
    // During a lesson (its slide layout, full screen) the explorer's layout as the lesson found it.
    layout_geometry_ = window_->classroom()->explorerGeometry();
    layout_state_ = window_->classroom()->explorerState();
  }
  // Without a window (closed), its last layout is kept rather than forgotten.
  d.window_geometry = layout_geometry_;
  d.window_state = layout_state_;
  d.clean_exit = clean_exit;
  d.saved_at_utc = QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs);
  return d;
}

void SessionKeeper::reportStatus(const QString& message) {
  std::fprintf(stderr, "rotlab-gui: %s\n", message.toLocal8Bit().constData());
  emit statusMessage(message);
}

bool SessionKeeper::saveNow(bool clean_exit) {
  if (!claimSession()) {
    last_error_ = tr("not saved as %1: %2").arg(path_, anotherInstanceMessage());
    return false;  // said once on the status bar, not at every autosave
  }
  const SessionData data = collect(clean_exit);
  try {
    const QString dir = QFileInfo(path_).absolutePath();
    if (!QDir().mkpath(dir)) throw IoError("cannot create the folder '" + dir.toStdString() + "'");
    writeTextFileAtomically(path_, sessionJson(data));
  } catch (const std::exception& e) {
    last_error_ = QString::fromStdString(e.what());
    if (!failing_) failures_ = 0;
    if (failures_++ % kReportEveryNthFailure == 0)
      reportStatus(tr("Autosave failed: %1. The previous session file is kept.").arg(last_error_));
    failing_ = true;
    return false;
  }
  ++writes_;
  last_written_state_ = stateOnly(data);
  last_error_.clear();
  if (failing_) {
    failing_ = false;
    reportStatus(tr("The session is saved again (%1).").arg(path_));
  }
  return true;
}

bool SessionKeeper::autosaveIfChanged() {
  if (stateOnly(collect(false)) == last_written_state_) return true;
  return saveNow(false);
}

bool SessionKeeper::eventFilter(QObject* watched, QEvent* event) {
  // The event type first: the filter also sees the window's own destruction (ChildRemoved from
  // ~QWidget), when reading window_ would downcast a half-destroyed MainWindow (UBSan: vptr).
  if (event->type() == QEvent::Close && window_ != nullptr && watched == window_) {
    if (!window_->keyframePanel()->confirmUnsavedKeyframes()) {
      event->ignore();  // Cancel: the window stays open
      return true;
    }
    timer_.stop();
    if (!saveNow(true))
      std::fprintf(stderr, "rotlab-gui: the session was not saved: %s\n", last_error_.toLocal8Bit().constData());
    QPointer<MainWindow> window = window_;
    window_ = nullptr;  // saved; aboutToQuit need not save again
    // Should the window refuse the close after all (its own closeEvent), keep autosaving.
    const int interval = timer_.interval();
    QTimer::singleShot(0, this, [this, window, interval] {
      if (window != nullptr && window->isVisible()) {
        window_ = window;
        timer_.start(interval);
      }
    });
  }
  return QObject::eventFilter(watched, event);
}

}  // namespace rotlab::ui::session
