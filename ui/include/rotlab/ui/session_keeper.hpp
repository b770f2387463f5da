#pragma once
// SessionKeeper: no lost work in the explorer. It restores the last session on start
// (the model before the command-line arguments override it, then the window's layout),
// autosaves every few seconds while something changed, asks about unsaved keyframes when the
// window closes and then writes the session one last time. Every write is atomic
// (session_file.hpp): a crash or kill -9 at any moment leaves the previous complete file.
//
// The session file is <AppDataLocation>/session.json, e.g.
// ~/.local/share/rotlab/rotlab-gui/session.json. A file that cannot be read or parsed is
// renamed to session.json.corrupt-<UTC time> and the start goes on without it.
//
// One session, one window: the first rotlab-gui takes session.json.lock (a QLockFile next to
// the file; a lock left by a killed process is stale by its dead pid and taken over). Another
// instance with the same file neither restores, cleans up after, nor writes that session: it
// says so on its status bar. A lock that cannot be made at all (read-only or full disk) is not
// another instance: the keeper goes on as the only one.
//
// Environment: ROTLAB_NO_RESTORE=1 starts without restoring (as --fresh does; the session is
// still saved); ROTLAB_AUTOSAVE_MS sets the autosave interval (default 5000 ms).

#include <rotlab/ui/main_window.hpp>
#include <rotlab/ui/session_file.hpp>

#include <QLockFile>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>

class QSocketNotifier;

#include <memory>
#include <optional>
#include <string>

namespace rotlab::ui {

class MainWindow;
class RotationModel;

namespace session {

class SessionKeeper : public QObject {
  Q_OBJECT

 public:
  static constexpr int kDefaultAutosaveMs = 5000;

  explicit SessionKeeper(RotationModel* model, QString path = defaultPath(), QObject* parent = nullptr);
  ~SessionKeeper() override;

  /// <AppDataLocation>/session.json (needs the application's name set first).
  static QString defaultPath();
  /// ROTLAB_NO_RESTORE set to anything but "" or "0".
  static bool restoreDisabledByEnvironment();
  /// ROTLAB_AUTOSAVE_MS when it is a whole number in [10, 3600000], else kDefaultAutosaveMs.
  static int autosaveIntervalFromEnvironment();

  const QString& path() const { return path_; }

  /// Phase 1, before the window exists and before the command-line arguments are applied:
  /// reads the session file and restores the model from it. Never throws and never stops the
  /// start: a bad file is set aside. Returns the message for the status bar ("" for none).
  QString restoreModel();
  /// Before a command-line argument replaces restored keyframes that were never saved to a
  /// file: copies the session file to session.json.unsaved-<UTC time> (so nothing is lost) and
  /// adds where to the start's status message. Does nothing when they are saved.
  void keepUnsavedKeyframesBeforeOverride();
  /// Phase 2: restores the window's layout from what restoreModel() read, shows its message
  /// on the window's status bar, and watches the window's close (unsaved-keyframes prompt,
  /// Cancel keeps it open; then the final save).
  void attach(MainWindow* window);
  /// Autosave every `interval_ms` while something changed (0 stops it).
  void startAutosave(int interval_ms);
  /// SIGTERM, SIGINT and SIGHUP (logging out, Ctrl+C, `kill`) save the session and quit,
  /// without the unsaved-keyframes question: the session keeps them, still marked unsaved.
  /// For one keeper per process (rotlab-gui's). The previous handlers come back on the first
  /// such signal (a second one during the shutdown acts as it did before) and in the destructor.
  void handleTerminationSignals();

  /// Takes the session's lock on the first call (every other call says what the first found):
  /// false when another keeper, in this or another process, holds it. restoreModel(), attach()
  /// and saveNow() call it first.
  bool claimSession();
  /// What the status bar says when another instance holds the session.
  static QString anotherInstanceMessage();
  /// The lock file of `session_path`.
  static QString lockPath(const QString& session_path) { return session_path + QStringLiteral(".lock"); }

  /// Writes the session now. False on failure: the old file is kept, lastError() says why
  /// (naming the path) and statusMessage() reported it.
  bool saveNow(bool clean_exit = false);
  /// What the autosave timer does: writes only when the state differs from the last write.
  /// True when nothing needed writing or the write succeeded.
  bool autosaveIfChanged();

  const QString& lastError() const { return last_error_; }
  int writeCount() const { return writes_; }
  /// The message of the last restoreModel() ("" for none).
  const QString& restoreMessage() const { return restore_message_; }

 signals:
  void statusMessage(const QString& message);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  SessionData collect(bool clean_exit) const;
  QString setAside(const QString& reason);
  void reportStatus(const QString& message);

  void onTerminationSignal();
  void restoreSignalHandlers();

  enum class Ownership { Undecided, Owner, Other };
  Ownership ownership_ = Ownership::Undecided;
  std::unique_ptr<QLockFile> lock_;
  bool handles_signals_ = false;
  QSocketNotifier* signal_notifier_ = nullptr;

  RotationModel* model_;
  QPointer<MainWindow> window_;
  QString path_;
  QTimer timer_;
  std::optional<SessionData> restored_;
  // The explorer's layout as last seen outside a lesson (mutable: collect() refreshes it).
  mutable QByteArray layout_geometry_;
  mutable QByteArray layout_state_;
  std::string last_written_state_;  // the JSON without its time stamp and exit flag
  QString last_error_;
  QString restore_message_;
  bool failing_ = false;
  int failures_ = 0;
  int writes_ = 0;
};

}  // namespace session
}  // namespace rotlab::ui
