// One session, one window: a second SessionKeeper on the same session.json, in this
// process or another rotlab-gui with the same XDG_DATA_HOME, neither restores, cleans up the
// first one's temporaries, nor writes; the lock of a kill -9'd process is taken over, also
// when the kill left an unnamed lock or removal lock behind; and the keeper gives back the
// signal handlers it replaced.
#include "session_test_support.hpp"

#include <rotlab/ui/main_window.hpp>
#include <rotlab/ui/rotation_model.hpp>
#include "session/atomic_file.hpp"
#include <rotlab/ui/session_file.hpp>
#include <rotlab/ui/session_keeper.hpp>

#include <QCoreApplication>
#include <QDateTime>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QLockFile>
#include <QProcess>
#include <QProcessEnvironment>
#include <QStatusBar>
#include <QSysInfo>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <memory>
#include <thread>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace {

using namespace rotlab;
using namespace rotlab::ui;
using namespace rotlab::ui::session;
using namespace rotlab::ui::session_test;

// An empty file (a lock naming no one) last modified a minute ago.
bool writeMinuteOldEmptyFile(const QString& path) {
  QFile file(path);
  return file.open(QIODevice::WriteOnly | QIODevice::Truncate) &&
         file.setFileTime(QDateTime::currentDateTime().addSecs(-60), QFileDevice::FileModificationTime);
}

// The pid a lock file names; 0 when it names no one (or is not there).
qint64 lockHolderPid(const QString& lock_path) {
  qint64 pid = 0;
  QString host;
  QString app;
  return QLockFile(lock_path).getLockInfo(&pid, &host, &app) ? pid : 0;
}

TEST(SessionLock, ASecondKeeperNeitherRestoresNorCleansUpNorWrites) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString path = dir.filePath("s/session.json");
  const std::vector<Rotation> keys = randomRotations(3, 5);
  auto first_model = std::make_unique<RotationModel>();
  auto first = std::make_unique<SessionKeeper>(first_model.get(), path);
  first->restoreModel();
  first_model->setKeyframes(keys);
  ASSERT_TRUE(first->saveNow()) << first->lastError().toStdString();
  ASSERT_TRUE(QFileInfo::exists(SessionKeeper::lockPath(path)));
  // What the first one's write in progress looks like: a temporary next to the file.
  const QString in_flight = QFileInfo(path).absolutePath() + "/.session.json.tmp-1-0";
  ASSERT_TRUE(writeContents(in_flight, "half"));
  const QByteArray before = contentsOf(path);

  RotationModel second_model;
  SessionKeeper second(&second_model, path);
  EXPECT_EQ(second.restoreModel(), SessionKeeper::anotherInstanceMessage());
  EXPECT_TRUE(second_model.keyframes().empty()) << "nothing restored over";
  EXPECT_TRUE(QFileInfo::exists(in_flight)) << "the first one's temporary is not removed";
  second_model.setRotation(Rotation::fromAxisAngle(Vec3(0, 0, 1), 0.5));
  EXPECT_FALSE(second.saveNow());
  EXPECT_FALSE(second.autosaveIfChanged());
  EXPECT_TRUE(second.lastError().contains(QStringLiteral("Another rotlab-gui is running"))) << second.lastError().toStdString();
  EXPECT_EQ(second.writeCount(), 0);
  EXPECT_EQ(contentsOf(path), before) << "the first one's session is not overwritten";
  {
    MainWindow window(&second_model);
    second.attach(&window);
    EXPECT_EQ(window.statusBar()->currentMessage(), SessionKeeper::anotherInstanceMessage());
  }
  // The first keeper still owns it and writes.
  first_model->setRotation(Rotation::fromAxisAngle(Vec3(1, 0, 0), 0.25));
  EXPECT_TRUE(first->saveNow());
  EXPECT_NE(contentsOf(path), before);

  // Once the first is gone its lock is too, and the next keeper restores its session.
  first.reset();
  first_model.reset();
  EXPECT_FALSE(QFileInfo::exists(SessionKeeper::lockPath(path)));
  QFile::remove(in_flight);
  RotationModel third_model;
  SessionKeeper third(&third_model, path);
  EXPECT_NE(third.restoreModel(), SessionKeeper::anotherInstanceMessage());
  EXPECT_TRUE(sameBits(third_model.keyframes(), keys));
  EXPECT_TRUE(third.saveNow());
  EXPECT_FALSE(second.saveNow()) << "the second keeper decided once: it never takes over a session it did not restore";
}

class SessionLockProcesses : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(dir_.isValid()); }
  QString sessionPath() const { return dir_.filePath("data/rotlab/rotlab-gui/session.json"); }

  void startGui(QProcess& p) const {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("XDG_DATA_HOME", dir_.filePath("data"));
    env.insert("XDG_CONFIG_HOME", dir_.filePath("config"));
    env.insert("ROTLAB_AUTOSAVE_MS", "20");
    env.insert("ROTLAB_TEST_PLAY", "1");  // the state changes all the time: it would autosave
    env.remove("ROTLAB_NO_RESTORE");
    p.setProcessEnvironment(env);
    p.setProcessChannelMode(QProcess::SeparateChannels);
    p.start(QStringLiteral(ROTLAB_GUI_EXE), QStringList{});
    ASSERT_TRUE(p.waitForStarted(10000));
  }

  QTemporaryDir dir_;
};

TEST_F(SessionLockProcesses, ASecondRotlabGuiLeavesTheSessionAloneAndAKilledOnesLockIsStale) {
  const std::vector<Rotation> keys = randomRotations(4, 9);
  {
    RotationModel model;
    SessionKeeper keeper(&model, sessionPath());
    model.setKeyframes(keys);
    ASSERT_TRUE(keeper.saveNow());
  }
  // The first rotlab-gui restores the keys and autosaves; killed, its lock stays behind.
  QProcess gui;
  startGui(gui);
  // Running: its autosave is there and its lock names its pid (QLockFile creates the file,
  // then writes the pid: a lock read in between names no one).
  const auto autosaved = [&] {
    if (lockHolderPid(SessionKeeper::lockPath(sessionPath())) != gui.processId()) return false;
    try {
      return !readSessionFile(sessionPath()).clean_exit;
    } catch (const std::exception&) {
      return false;
    }
  };
  ASSERT_TRUE(waitUntil(autosaved, 30000))
      << gui.readAllStandardError().toStdString();
  {
    RotationModel model;
    SessionKeeper keeper(&model, sessionPath());
    EXPECT_FALSE(keeper.claimSession()) << "a running rotlab-gui holds it";
  }
  ::kill(static_cast<pid_t>(gui.processId()), SIGKILL);
  ASSERT_TRUE(gui.waitForFinished(10000));
  ASSERT_TRUE(QFileInfo::exists(SessionKeeper::lockPath(sessionPath()))) << "kill -9 leaves the lock file";

  // Its pid is dead: the lock is stale and taken over.
  RotationModel model;
  SessionKeeper keeper(&model, sessionPath());
  EXPECT_TRUE(keeper.claimSession());
  keeper.restoreModel();
  EXPECT_TRUE(sameBits(model.keyframes(), keys));
  ASSERT_TRUE(keeper.saveNow(true));
  const QByteArray held = contentsOf(sessionPath());

  // A rotlab-gui started now is the second instance: it runs, says so, and writes nothing.
  QProcess second;
  startGui(second);
  ASSERT_TRUE(waitUntil([&] { return second.state() == QProcess::Running; }, 10000));
  QByteArray err;
  waitUntil([&] {
    err += second.readAllStandardError();
    return err.contains("Another rotlab-gui is running");
  }, 30000);
  EXPECT_TRUE(err.contains("Another rotlab-gui is running")) << err.toStdString();
  waitUntil([] { return false; }, 500);  // 25 autosave ticks
  ::kill(static_cast<pid_t>(second.processId()), SIGTERM);
  ASSERT_TRUE(second.waitForFinished(60000));  // it quits once its window is built (slow under ASan)
  EXPECT_EQ(second.exitStatus(), QProcess::NormalExit);
  EXPECT_EQ(contentsOf(sessionPath()), held) << "the second instance did not write the session";
  EXPECT_TRUE(QFileInfo::exists(SessionKeeper::lockPath(sessionPath()))) << "nor removed the first one's lock";
}

int g_counted_signals = 0;
extern "C" void countSignal(int) { ++g_counted_signals; }

// QLockFile creates the file, then writes its pid: a holder killed in between leaves an
// empty lock. While young it may be a live holder's still being written: the keeper waits
// until it names someone (and respects a live one) or is a second old (and takes it).
TEST(SessionLock, AnEmptyLockIsWaitedForAndThenTakenUnlessItNamesALiveHolder) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString path = dir.filePath("session.json");
  const QString lock_path = SessionKeeper::lockPath(path);
  // A holder that names itself (this process: alive) 200 ms after creating the file.
  ASSERT_TRUE(writeContents(lock_path, ""));
  const QByteArray live_holder = QByteArray::number(QCoreApplication::applicationPid()) + '\n' +
                                 QFileInfo(QCoreApplication::applicationFilePath()).fileName().toUtf8() + '\n' +
                                 QSysInfo::machineHostName().toUtf8() + '\n';
  std::thread naming([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    writeContents(lock_path, live_holder);
  });
  {
    RotationModel model;
    SessionKeeper keeper(&model, path);
    EXPECT_FALSE(keeper.claimSession()) << "the lock, once named, names a live holder";
  }
  naming.join();
  EXPECT_EQ(contentsOf(lock_path), live_holder) << "a live holder's lock is left alone";

  // Empty and staying so: taken once a second old, not before.
  ASSERT_TRUE(writeContents(lock_path, ""));
  QElapsedTimer waited;
  waited.start();
  {
    RotationModel model;
    SessionKeeper keeper(&model, path);
    EXPECT_TRUE(keeper.claimSession()) << "an empty lock a second old names no one";
    EXPECT_GE(waited.elapsed(), 500) << "a young empty lock is waited for";
  }
  // An old empty lock is taken at once.
  ASSERT_TRUE(writeMinuteOldEmptyFile(lock_path));
  RotationModel model;
  SessionKeeper keeper(&model, path);
  EXPECT_NE(keeper.restoreModel(), SessionKeeper::anotherInstanceMessage()) << "an old empty lock names no one";
  model.setRotation(Rotation::fromAxisAngle(Vec3(0, 0, 1), 0.5));
  EXPECT_TRUE(keeper.saveNow()) << keeper.lastError().toStdString();
  EXPECT_EQ(lockHolderPid(lock_path), QCoreApplication::applicationPid()) << "the lock now names this process";
}

// An old empty lock that cannot be removed (here: another open file holds its flock, as a live
// QLockFile does) ends the claim within seconds, as another instance's: the start never hangs.
TEST(SessionLock, AnEmptyLockThatCannotBeRemovedGivesUpInsteadOfSpinning) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString path = dir.filePath("session.json");
  const QString lock_path = SessionKeeper::lockPath(path);
  ASSERT_TRUE(writeMinuteOldEmptyFile(lock_path));
  const int fd = ::open(QFile::encodeName(lock_path).constData(), O_RDWR);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  QElapsedTimer waited;
  waited.start();
  {
    RotationModel model;
    SessionKeeper keeper(&model, path);
    EXPECT_FALSE(keeper.claimSession());
  }
  EXPECT_LT(waited.elapsed(), 10000) << "the claim gave up";
  ::close(fd);
  EXPECT_TRUE(QFileInfo::exists(lock_path)) << "a lock that is held is not removed";
}

// QLockFile takes over a stale lock while holding "<lock>.rmlock", which it creates and then
// names itself in: a start killed in between leaves an empty .rmlock, which QLockFile respects
// for 30 s. The lock's holder is dead, so the next start waits a moment (a live taker is done in
// microseconds) and then takes the session anyway.
TEST(SessionLock, ADeadHoldersLockIsTakenEvenBehindAnEmptyRemovalLock) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString path = dir.filePath("session.json");
  const QString lock_path = SessionKeeper::lockPath(path);
  QProcess gone;  // a pid whose process is gone: the child is killed and reaped
  gone.start(QStringLiteral("/bin/sleep"), QStringList{QStringLiteral("60")});
  ASSERT_TRUE(gone.waitForStarted(10000));
  const qint64 dead_pid = gone.processId();
  ::kill(static_cast<pid_t>(dead_pid), SIGKILL);
  ASSERT_TRUE(gone.waitForFinished(10000));
  ASSERT_NE(::kill(static_cast<pid_t>(dead_pid), 0), 0) << "the pid is not reused yet";
  ASSERT_TRUE(writeContents(lock_path, QByteArray::number(dead_pid) + "\nrotlab-gui\n" +
                                           QSysInfo::machineHostName().toUtf8() + "\n"));
  ASSERT_TRUE(writeContents(lock_path + ".rmlock", ""));
  {
    QLockFile qt_alone(lock_path);
    qt_alone.setStaleLockTime(0);
    ASSERT_FALSE(qt_alone.tryLock(0)) << "the case this is about: QLockFile alone does not take it";
  }
  RotationModel model;
  SessionKeeper keeper(&model, path);
  EXPECT_TRUE(keeper.claimSession()) << "the holder is dead: the session is this one's";
  model.setRotation(Rotation::fromAxisAngle(Vec3(0, 1, 0), 0.5));
  EXPECT_TRUE(keeper.saveNow()) << keeper.lastError().toStdString();
  EXPECT_EQ(lockHolderPid(lock_path), QCoreApplication::applicationPid()) << "the lock now names this process";
}

TEST(SessionSignals, TheDestructorGivesBackThePreviousHandlers) {
  struct sigaction counting {};
  counting.sa_handler = countSignal;
  sigemptyset(&counting.sa_mask);
  struct sigaction saved[2];
  ASSERT_EQ(sigaction(SIGHUP, &counting, &saved[0]), 0);
  ASSERT_EQ(sigaction(SIGTERM, &counting, &saved[1]), 0);
  QTemporaryDir dir;
  {
    RotationModel model;
    SessionKeeper keeper(&model, dir.filePath("session.json"));
    keeper.handleTerminationSignals();
    struct sigaction now {};
    sigaction(SIGHUP, nullptr, &now);
    EXPECT_NE(now.sa_handler, &countSignal) << "the keeper's own handler while it lives";
  }
  for (int s : {SIGHUP, SIGTERM}) {
    struct sigaction now {};
    sigaction(s, nullptr, &now);
    EXPECT_EQ(now.sa_handler, &countSignal) << s;
  }
  g_counted_signals = 0;
  ::raise(SIGHUP);
  ::raise(SIGTERM);
  EXPECT_EQ(g_counted_signals, 2) << "a signal after the keeper reaches the previous handler";
  // A second keeper can install (and give back) them again.
  {
    RotationModel model;
    SessionKeeper keeper(&model, dir.filePath("session.json"));
    keeper.handleTerminationSignals();
    struct sigaction now {};
    sigaction(SIGTERM, nullptr, &now);
    EXPECT_NE(now.sa_handler, &countSignal);
  }
  struct sigaction now {};
  sigaction(SIGTERM, nullptr, &now);
  EXPECT_EQ(now.sa_handler, &countSignal);
  sigaction(SIGHUP, &saved[0], nullptr);
  sigaction(SIGTERM, &saved[1], nullptr);
}

}  // namespace
