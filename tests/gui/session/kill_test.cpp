// The real rotlab-gui, killed: 30 times SIGKILL at random moments while it autosaves every
// 20 ms with the animation playing (ROTLAB_TEST_PLAY). After every kill the session file is
// absent or complete and valid, never half written, and no temporary file is left; the next
// start restores it and says so. Then SIGTERM (a logout): the session is saved cleanly, and
// the command line overrides what is restored (--fresh restores nothing).
#include "session_test_support.hpp"
#include "../../common/sanitized_build.hpp"
#include "../process_run.hpp"

#include "keyframe_file.hpp"
#include <rotlab/ui/rotation_model.hpp>
#include <rotlab/ui/session_file.hpp>
#include <rotlab/ui/session_keeper.hpp>

#include <QFileInfo>
#include <QSize>
#include <QWidget>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTemporaryDir>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>

namespace {

using namespace rotlab;
using namespace rotlab::ui;
using namespace rotlab::ui::session;
using namespace rotlab::ui::session_test;

class KillDuringAutosave : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    ASSERT_TRUE(QDir().mkpath(dir_.filePath("data")));
    ASSERT_TRUE(QDir().mkpath(dir_.filePath("config")));
  }
  // Where rotlab-gui keeps its session with XDG_DATA_HOME=<dir>/data.
  QString sessionPath() const { return dir_.filePath("data/rotlab/rotlab-gui/session.json"); }
  QString sessionFolder() const { return QFileInfo(sessionPath()).absolutePath(); }

  void startGui(QProcess& p, const QStringList& args, int autosave_ms, bool play) const {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("XDG_DATA_HOME", dir_.filePath("data"));
    env.insert("XDG_CONFIG_HOME", dir_.filePath("config"));
    env.insert("ROTLAB_AUTOSAVE_MS", QString::number(autosave_ms));
    env.remove("ROTLAB_NO_RESTORE");
    if (play) env.insert("ROTLAB_TEST_PLAY", "1");
    p.setProcessEnvironment(env);
    p.setProcessChannelMode(QProcess::SeparateChannels);
    p.start(QStringLiteral(ROTLAB_GUI_EXE), args);
    ASSERT_TRUE(p.waitForStarted(10000));
  }

  // The saved_at of the session file ("" when there is none or it cannot be parsed).
  std::string savedAt() const {
    try {
      return nlohmann::json::parse(contentsOf(sessionPath()).toStdString()).at("saved_at").get<std::string>();
    } catch (const std::exception&) {
      return {};
    }
  }

  QString writeKeyframeFile(const std::vector<Rotation>& keys) const {
    KeyframeSet set;
    set.keys = keys;
    set.method = InterpolationMethod::Slerp;
    const QString path = dir_.filePath("many keys.json");
    saveKeyframeFile(path, set);
    return path;
  }

  QTemporaryDir dir_;
};

TEST_F(KillDuringAutosave, TheSessionFileIsAlwaysWholeAndTheNextStartRestoresIt) {
  // Many keys make the file ~40 KB, so a write takes long enough to be hit now and then.
  const std::vector<Rotation> keys = randomRotations(400, 77);
  const QString keys_file = writeKeyframeFile(keys);
  std::mt19937_64 rng(4242);
  std::uniform_int_distribution<int> delay_ms(0, 400);
  const int kKills = static_cast<int>(rotlab::test::sanitizedOr(30, 10));
  std::set<std::string> distinct_saves;
  int killed_while_writing_possible = 0;
  for (int kill = 0; kill < kKills; ++kill) {
    SCOPED_TRACE("kill " + std::to_string(kill + 1));
    const std::string before = savedAt();
    QProcess gui;
    // The first start loads the keys; every later one restores them from the killed session.
    startGui(gui, kill == 0 ? QStringList{"--keyframes", keys_file} : QStringList{}, 20, true);
    // Half the kills come at a random moment of the start, half once the autosave loop runs.
    if (kill % 2 == 0) {
      // The deadline only bounds a hang: a loaded machine (or a sanitizer build) starts slowly.
      const bool saving = waitUntil([&] { return savedAt() != before && !savedAt().empty(); }, 120000);
      ASSERT_TRUE(saving) << "no autosave within 120 s; stderr: " << gui.readAllStandardError().toStdString();
      ++killed_while_writing_possible;
    }
    QThread::msleep(static_cast<unsigned long>(delay_ms(rng)));
    ::kill(static_cast<pid_t>(gui.processId()), SIGKILL);
    ASSERT_TRUE(gui.waitForFinished(120000));  // a sanitized process takes a while to unmap
    EXPECT_EQ(gui.exitStatus(), QProcess::CrashExit);

    // Never half a file, never a temporary left behind.
    // The lock of the killed process stays (stale: the next start takes it over).
    QStringList entries = entriesOf(sessionFolder());
    entries.removeIf([](const QString& e) { return e.startsWith(QStringLiteral("session.json.lock")); });  // .rmlock: killed while taking over a stale lock
    if (kill == 0 && entries.isEmpty()) continue;  // killed before the very first write
    EXPECT_EQ(entries, QStringList{QStringLiteral("session.json")}) << entries.join(' ').toStdString();
    try {
      const SessionData d = readSessionFile(sessionPath());
      ASSERT_EQ(d.model.keyframes.size(), keys.size());
      for (std::size_t i = 0; i < keys.size(); ++i) ASSERT_TRUE(d.model.keyframes[i].isApprox(keys[i], 1e-15)) << i;
      EXPECT_FALSE(d.clean_exit);
      distinct_saves.insert(d.saved_at_utc.toStdString());
    } catch (const std::exception& e) {
      ADD_FAILURE() << "after a kill the session file is not whole: " << e.what();
    }
  }
  std::printf("%d kills (%d in the autosave loop); %zu distinct autosaves found after them\n", kKills,
              killed_while_writing_possible, distinct_saves.size());
  EXPECT_GE(distinct_saves.size(), static_cast<std::size_t>(kKills / 2)) << "the autosave did not keep writing";

  // The next start restores the last autosave and says so: the same code rotlab-gui runs.
  const nlohmann::json raw = nlohmann::json::parse(contentsOf(sessionPath()).toStdString());
  RotationModel model;
  SessionKeeper keeper(&model, sessionPath());
  const QString message = keeper.restoreModel();
  EXPECT_TRUE(message.contains(QStringLiteral("did not close normally"))) << message.toStdString();
  const Quaternion& q = model.rotation().quaternion();
  EXPECT_TRUE(sameBits(q, Quaternion::fromWxyz(raw["rotation"][0].get<double>(), raw["rotation"][1].get<double>(),
                                               raw["rotation"][2].get<double>(), raw["rotation"][3].get<double>())));
  EXPECT_EQ(model.playheadU(), raw["playhead_u"].get<double>());
  ASSERT_EQ(model.keyframes().size(), keys.size());
  EXPECT_FALSE(model.isPlaying()) << "a restored window starts paused";
}

TEST_F(KillDuringAutosave, SigtermSavesCleanlyAndArgumentsOverrideTheRestoredState) {
  const std::vector<Rotation> file_keys = randomRotations(3, 5);
  const QString keys_file = writeKeyframeFile(file_keys);
  auto run_and_terminate = [&](const QStringList& args) {
    const std::string before = savedAt();
    QProcess gui;
    startGui(gui, args, 50, false);
    // The window's first layout is new state: an autosave shows the start is complete.
    EXPECT_TRUE(waitUntil([&] { return savedAt() != before && !savedAt().empty(); }, 120000))
        << gui.readAllStandardError().toStdString();
    ::kill(static_cast<pid_t>(gui.processId()), SIGTERM);
    EXPECT_TRUE(gui.waitForFinished(20000));
    EXPECT_EQ(gui.exitStatus(), QProcess::NormalExit);
    const std::string errors = gui.readAllStandardError().toStdString();
    // The leak check's own failure at exit (sanitizers) is said, not failed: a terminated run
    // cannot be repeated as it was; the session file is still checked.
    if (rotlab::test::leakCheckFailedItself(QString::fromStdString(errors)))
      std::printf("the leak check's tracer failed at exit (exit code %d), not rotlab-gui:\n%s\n", gui.exitCode(), errors.c_str());
    else
      EXPECT_EQ(gui.exitCode(), 0) << errors;
    return readSessionFile(sessionPath());
  };

  // 1. Keys and a rotation from the command line.
  const SessionData first = run_and_terminate({"--keyframes", keys_file, "--rotation", "quat 0.5,0.5,0.5,0.5"});
  EXPECT_TRUE(first.clean_exit);
  ASSERT_EQ(first.model.keyframes.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_TRUE(first.model.keyframes[i].isApprox(file_keys[i], 1e-15));
  EXPECT_EQ(QString::fromStdString(first.model.keyframe_file_path), QFileInfo(keys_file).absoluteFilePath());
  for (double c : {first.model.rotation.quaternion().w, first.model.rotation.quaternion().x,
                   first.model.rotation.quaternion().y, first.model.rotation.quaternion().z})
    EXPECT_NEAR(c, 0.5, 1e-15);

  // 2. No arguments: restored as it was.
  const SessionData second = run_and_terminate({});
  EXPECT_TRUE(sameBits(second.model.rotation.quaternion(), first.model.rotation.quaternion()));
  EXPECT_TRUE(sameBits(second.model.keyframes, first.model.keyframes));

  // 3. --rotation overrides the restored rotation; the restored keys stay.
  const SessionData third = run_and_terminate({"--rotation", "axis-angle 0,0,1 90"});
  EXPECT_TRUE(third.model.rotation.isApprox(Rotation::fromAxisAngle(Vec3(0, 0, 1), kPi / 2), 1e-15));
  EXPECT_TRUE(sameBits(third.model.keyframes, first.model.keyframes));

  // 4. The session is where the window layout is remembered: a planted 1111x777 window opens
  // as such. --fresh restores nothing: no keys, and the first start's orientation, intrinsic
  // ZXZ 45, 30, 20 deg = Rz(45) Rx(30) Rz(20) (not the identity, a gimbal-lock warning in ZXZ),
  // nor the remembered layout.
  const auto plant_window_size = [&](const QSize& size) {
    SessionData planted = readSessionFile(sessionPath());
    QWidget window;
    window.resize(size);
    planted.window_geometry = window.saveGeometry();
    planted.window_state.clear();
    writeTextFileAtomically(sessionPath(), sessionJson(planted));
  };
  const auto shown_size = [](const SessionData& d) {
    QWidget shown;
    return shown.restoreGeometry(d.window_geometry) ? shown.size() : QSize();
  };
  plant_window_size(QSize(1111, 777));
  EXPECT_EQ(shown_size(run_and_terminate({})), QSize(1111, 777)) << "the session's layout did not come back";
  plant_window_size(QSize(1111, 777));
  const SessionData fresh = run_and_terminate({"--fresh"});
  EXPECT_NE(shown_size(fresh), QSize(1111, 777)) << "--fresh opened the remembered layout";
  EXPECT_TRUE(fresh.model.keyframes.empty());
  const Rotation first_start = Rotation::fromAxisAngle(Vec3(0, 0, 1), degToRad(45.0)) *
                               Rotation::fromAxisAngle(Vec3(1, 0, 0), degToRad(30.0)) *
                               Rotation::fromAxisAngle(Vec3(0, 0, 1), degToRad(20.0));
  EXPECT_TRUE(fresh.model.rotation.isApprox(first_start, 1e-12));
  EXPECT_EQ(fresh.model.sequence.name(), "ZXZ");

  // 5. --fresh with --rotation: the option wins over the first start's orientation.
  const SessionData fresh_rotated = run_and_terminate({"--fresh", "--rotation", "axis-angle 1,0,0 90"});
  EXPECT_TRUE(fresh_rotated.model.rotation.isApprox(Rotation::fromAxisAngle(Vec3(1, 0, 0), kPi / 2), 1e-15));
}

}  // namespace
