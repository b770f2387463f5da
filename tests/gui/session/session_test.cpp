// The session file and the SessionKeeper in process: exact round trips of what was set, the
// restore after a clean close and after an autosave only (a crash), corrupt files set aside,
// and the "Save changes to the keyframes?" question (answered through the test hook and, once,
// by clicking the real message box).
#include "session_test_support.hpp"

#include "keyframe_file.hpp"
#include "keyframe_panel.hpp"
#include <rotlab/ui/main_window.hpp>
#include <rotlab/ui/rotation_model.hpp>
#include <rotlab/ui/session_file.hpp>
#include <rotlab/ui/session_keeper.hpp>

#include <QAbstractButton>
#include <QApplication>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QMessageBox>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTimer>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

namespace {

using namespace rotlab;
using namespace rotlab::ui;
using namespace rotlab::ui::session;
using namespace rotlab::ui::session_test;
using Choice = KeyframePanel::UnsavedChoice;

const char* const kSequences[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ",
                                  "xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};

SessionData randomSession(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(-3.1, 3.1);
  std::uniform_int_distribution<int> pick(0, 1 << 20);
  SessionData d;
  RotationModel::Snapshot& m = d.model;
  m.sequence = EulerSequence::parse(kSequences[pick(rng) % 24]);
  m.euler_angles_rad = {angle(rng), angle(rng), angle(rng)};
  m.rotation = Rotation::fromEuler(m.sequence, m.euler_angles_rad);
  m.keyframes = randomRotations(static_cast<std::size_t>(pick(rng) % 7), rng());
  m.method = kAllInterpolationMethods[pick(rng) % 5];
  m.compare_all = pick(rng) % 2 == 0;
  m.looping = pick(rng) % 2 == 0;
  m.speed_segments_per_s = 0.05 + std::abs(angle(rng));
  m.playhead_u = m.keyframes.empty() ? 0.0 : std::abs(angle(rng)) / 3.1 * static_cast<double>(m.keyframes.size() - 1);
  m.traced_body_axis = static_cast<Axis>(pick(rng) % 3);
  m.show_start_ghost = pick(rng) % 2 == 0;
  m.gimbal_warning_band_rad = std::abs(angle(rng)) / 10.0;
  m.keyframe_file_path = "/tmp/f\u00fcr \"die\" Klasse/keys " + std::to_string(pick(rng)) + ".json";
  m.saved_keyframes = randomRotations(static_cast<std::size_t>(pick(rng) % 4), rng());
  for (int i = 0; i < 40; ++i) d.window_state.append(static_cast<char>(pick(rng) % 256));
  for (int i = 0; i < 20; ++i) d.window_geometry.append(static_cast<char>(pick(rng) % 256));
  d.clean_exit = pick(rng) % 2 == 0;
  d.saved_at_utc = QStringLiteral("2026-12-13T16:20:05.123Z");
  return d;
}

TEST(SessionFile, JsonRoundTripIsBitExact) {
  std::mt19937_64 rng(20261213);
  for (int trial = 0; trial < 200; ++trial) {
    const SessionData d = randomSession(rng);
    const SessionData r = parseSessionJson(sessionJson(d));
    const auto& a = d.model;
    const auto& b = r.model;
    SCOPED_TRACE("trial " + std::to_string(trial));
    EXPECT_TRUE(sameBits(a.rotation.quaternion(), b.rotation.quaternion()));
    EXPECT_EQ(a.sequence.name(), b.sequence.name());
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(sameBits(a.euler_angles_rad[i], b.euler_angles_rad[i]));
    EXPECT_TRUE(sameBits(a.keyframes, b.keyframes));
    EXPECT_EQ(a.method, b.method);
    EXPECT_EQ(a.compare_all, b.compare_all);
    EXPECT_EQ(a.looping, b.looping);
    EXPECT_TRUE(sameBits(a.speed_segments_per_s, b.speed_segments_per_s));
    EXPECT_TRUE(sameBits(a.playhead_u, b.playhead_u));
    EXPECT_EQ(a.traced_body_axis, b.traced_body_axis);
    EXPECT_EQ(a.show_start_ghost, b.show_start_ghost);
    EXPECT_TRUE(sameBits(a.gimbal_warning_band_rad, b.gimbal_warning_band_rad));
    EXPECT_EQ(a.keyframe_file_path, b.keyframe_file_path);
    EXPECT_TRUE(sameBits(a.saved_keyframes, b.saved_keyframes));
    EXPECT_EQ(d.window_state, r.window_state);
    EXPECT_EQ(d.window_geometry, r.window_geometry);
    EXPECT_EQ(d.clean_exit, r.clean_exit);
    EXPECT_EQ(d.saved_at_utc, r.saved_at_utc);
  }
}

TEST(SessionFile, RefusesBadContentNamingTheField) {
  std::mt19937_64 rng(5);
  SessionData d = randomSession(rng);
  d.model.keyframes = randomRotations(3, 1);
  d.model.playhead_u = 1.0;
  const nlohmann::json good = nlohmann::json::parse(sessionJson(d));
  ASSERT_NO_THROW(parseSessionJson(good.dump()));
  struct Case {
    std::function<void(nlohmann::json&)> mutate;
    std::string must_mention;
  };
  const Case cases[] = {
      {[](auto& j) { j.erase("rotation"); }, "rotation"},
      {[](auto& j) { j["rotation"] = {0, 0, 0, 0}; }, "rotation"},
      {[](auto& j) { j["rotation"] = {1, "0", 0, 0}; }, "rotation[1]"},
      {[](auto& j) { j["rotation"] = {1, 0, 0}; }, "rotation"},
      {[](auto& j) { j["euler_angles_rad"] = {1, 2}; }, "euler_angles_rad"},
      {[](nlohmann::json& j) { j["euler_angles_rad"][0] = j["euler_angles_rad"][0].get<double>() + 0.5; }, "Euler angles"},
      {[](auto& j) { j["sequence"] = "ABC"; }, "sequence"},
      {[](auto& j) { j["method"] = "cubic"; }, "method"},
      {[](auto& j) { j["playhead_u"] = 2.5; }, "playhead"},
      {[](auto& j) { j["speed_segments_per_s"] = -1.0; }, "speed"},
      {[](auto& j) { j["gimbal_warning_band_rad"] = -0.1; }, "gimbal"},
      {[](auto& j) { j["traced_body_axis"] = "w"; }, "traced_body_axis"},
      {[](auto& j) { j["looping"] = 1; }, "looping"},
      {[](auto& j) { j["keyframes"][1] = {1, 2}; }, "keyframes[1]"},
      {[](auto& j) { j["keyframe_file"]["saved_keyframes"] = 3; }, "keyframe_file.saved_keyframes"},
      {[](auto& j) { j["keyframe_file"].erase("path"); }, "keyframe_file.path"},
      {[](auto& j) { j["window"]["state"] = "***"; }, "window.state"},
      {[](auto& j) { j["version"] = 2; }, "version"},
      {[](auto& j) { j["format"] = "rotlab-keyframes"; }, "format"},
      {[](auto& j) { j = nlohmann::json::array(); }, "object"},
  };
  for (const Case& c : cases) {
    nlohmann::json j = good;
    c.mutate(j);
    try {
      parseSessionJson(j.dump());
      ADD_FAILURE() << "accepted: " << j.dump();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.must_mention), std::string::npos) << e.what() << " / " << c.must_mention;
    }
  }
  // Half a file (what a non-atomic write killed midway would leave) and nothing at all.
  const std::string text = good.dump(2);
  for (std::size_t cut : {std::size_t{0}, text.size() / 3, text.size() / 2, text.size() - 2}) {
    EXPECT_THROW(parseSessionJson(text.substr(0, cut)), InputError) << cut;
  }
}

// A window with its keeper, as rotlab-gui builds them.
struct App {
  explicit App(const QString& session_path) : keeper(&model, session_path) {}
  void open() {
    window = std::make_unique<MainWindow>(&model);
    keeper.attach(window.get());
    window->show();
  }
  RotationModel model;
  SessionKeeper keeper;
  std::unique_ptr<MainWindow> window;
};

class Session : public ::testing::Test {
 protected:
  QString sessionPath() const { return dir_.filePath(QStringLiteral("data/rotlab/session.json")); }
  QString file(const QString& name) const { return dir_.filePath(name); }
  QTemporaryDir dir_;
};

// Test (1) of the brief: what was set comes back after a close and a new start.
TEST_F(Session, StateComesBackAfterCloseAndRestart) {
  const EulerSequence sequence = EulerSequence::parse("zyx");
  const EulerAnglesRad angles_rad{0.3, -1.1, 2.9};
  const std::vector<Rotation> keys = randomRotations(5, 7);
  const QString keys_file = file(QStringLiteral("keys.json"));
  {
    App first(sessionPath());
    EXPECT_EQ(first.keeper.restoreModel(), QString());  // no session yet
    first.open();
    first.model.setKeyframes(keys);
    first.model.setMethod(InterpolationMethod::Squad);
    first.model.setCompareAll(true);
    first.model.setLooping(false);
    first.model.setSpeedSegmentsPerSecond(1.75);
    first.model.setTracedBodyAxis(Axis::Z);
    first.model.setShowStartGhost(false);
    first.model.setSequence(sequence);
    first.model.setPlayheadU(2.25);
    first.model.setEulerAnglesRad(angles_rad);
    ASSERT_TRUE(first.window->keyframePanel()->saveTo(keys_file));
    first.window->findChild<QDockWidget*>(QStringLiteral("pane_sphere"))->hide();
    int asked = 0;
    first.window->keyframePanel()->setUnsavedPrompt([&](const QString&) {
      ++asked;
      return Choice::Cancel;
    });
    first.window->close();
    EXPECT_FALSE(first.window->isVisible());
    EXPECT_EQ(asked, 0) << "the keys equal their file: no question";
  }
  ASSERT_TRUE(QFileInfo::exists(sessionPath()));

  App second(sessionPath());
  const QString message = second.keeper.restoreModel();
  second.open();
  EXPECT_TRUE(message.contains(QStringLiteral("Restored your last session"))) << message.toStdString();
  EXPECT_EQ(second.window->statusBar()->currentMessage(), message);
  const RotationModel& m = second.model;
  EXPECT_EQ(m.sequence().name(), "zyx");
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(sameBits(m.eulerAnglesRad()[i], angles_rad[i])) << i;
  EXPECT_TRUE(sameBits(m.rotation().quaternion(), Rotation::fromEuler(sequence, angles_rad).quaternion()));
  EXPECT_TRUE(sameBits(m.keyframes(), keys));
  EXPECT_EQ(m.method(), InterpolationMethod::Squad);
  EXPECT_TRUE(m.compareAll());
  EXPECT_FALSE(m.looping());
  EXPECT_EQ(m.speedSegmentsPerSecond(), 1.75);
  EXPECT_EQ(m.playheadU(), 2.25);
  EXPECT_EQ(m.tracedBodyAxis(), Axis::Z);
  EXPECT_FALSE(m.showStartGhost());
  EXPECT_FALSE(m.isPlaying());
  EXPECT_EQ(QString::fromStdString(m.keyframeFilePath()), QFileInfo(keys_file).absoluteFilePath());
  EXPECT_FALSE(m.keyframesModified());
  ASSERT_TRUE(waitUntil([&] { return second.window->findChild<QDockWidget*>(QStringLiteral("pane_aircraft"))->isVisible(); }));
  EXPECT_FALSE(second.window->findChild<QDockWidget*>(QStringLiteral("pane_sphere"))->isVisible());
  // The panel says where the keys are from.
  EXPECT_TRUE(second.window->findChild<QLabel*>(QStringLiteral("keyframeFileLabel"))->text().contains("keys.json"));
}

TEST_F(Session, AfterACrashTheAutosaveIsRestoredWithItsUnsavedKeys) {
  const std::vector<Rotation> keys = randomRotations(3, 11);
  {
    App first(sessionPath());
    first.keeper.restoreModel();
    first.open();
    first.model.setKeyframes(keys);
    first.model.setRotation(keys[1]);
    ASSERT_TRUE(first.keeper.saveNow());  // an autosave; then the process "dies": no close
    first.window->keyframePanel()->setUnsavedPrompt([](const QString&) { return Choice::Cancel; });
    first.window->removeEventFilter(&first.keeper);
    first.keeper.startAutosave(0);
    first.window->hide();
  }
  App second(sessionPath());
  const QString message = second.keeper.restoreModel();
  EXPECT_TRUE(message.contains(QStringLiteral("did not close normally"))) << message.toStdString();
  EXPECT_TRUE(sameBits(second.model.keyframes(), keys));
  EXPECT_TRUE(sameBits(second.model.rotation().quaternion(), keys[1].quaternion()));
  EXPECT_TRUE(second.model.keyframesModified()) << "never saved to a file: still unsaved";
  EXPECT_EQ(second.model.keyframeFilePath(), "");
}

TEST_F(Session, UnsavedRestoredKeysReplacedByTheCommandLineAreKeptInACopy) {
  const std::vector<Rotation> keys = randomRotations(3, 12);
  {
    RotationModel model;
    SessionKeeper keeper(&model, sessionPath());
    model.setKeyframes(keys);  // in no file
    ASSERT_TRUE(keeper.saveNow());
  }
  const QString folder = QFileInfo(sessionPath()).absolutePath();
  {
  RotationModel model;
  SessionKeeper keeper(&model, sessionPath());
  keeper.restoreModel();
  keeper.keepUnsavedKeyframesBeforeOverride();  // what rotlab-gui --keyframes FILE does first
  const QStringList copies = QDir(folder).entryList({QStringLiteral("session.json.unsaved-*")}, QDir::Files);
  ASSERT_EQ(copies.size(), 1) << entriesOf(folder).join(' ').toStdString();
  EXPECT_TRUE(keeper.restoreMessage().contains(copies.front())) << keeper.restoreMessage().toStdString();
  EXPECT_TRUE(sameBits(readSessionFile(QDir(folder).filePath(copies.front())).model.keyframes, keys));
  // Keys equal to their file need no copy.
  QFile::remove(QDir(folder).filePath(copies.front()));
  model.markKeyframesSaved(file(QStringLiteral("k.json")).toStdString());
  ASSERT_TRUE(keeper.saveNow());
  }  // one keeper at a time: the next one owns the session (its lock) and restores it
  RotationModel again;
  SessionKeeper keeper_again(&again, sessionPath());
  keeper_again.restoreModel();
  EXPECT_FALSE(again.keyframes().empty()) << "restored";
  keeper_again.keepUnsavedKeyframesBeforeOverride();
  EXPECT_EQ(entriesOf(folder), (QStringList{QStringLiteral("session.json"), QStringLiteral("session.json.lock")}));
}

TEST_F(Session, DuringALessonTheExplorersLayoutIsWhatIsSaved) {
  App app(sessionPath());
  app.keeper.restoreModel();
  app.open();
  ASSERT_TRUE(waitUntil([&] { return app.window->isVisible(); }));
  const QByteArray explorer = app.window->saveState();
  ASSERT_TRUE(app.keeper.saveNow());
  ASSERT_TRUE(app.window->openLesson(QStringLiteral(ROTLAB_LESSONS_DIR "/lecture.md"), /*full_screen=*/false));
  ASSERT_TRUE(app.window->isLessonActive());
  ASSERT_NE(app.window->saveState(), explorer) << "the lesson has its own layout";
  app.model.setRotation(Rotation::fromAxisAngle(Vec3(0, 1, 0), 0.25));
  ASSERT_TRUE(app.keeper.saveNow());
  const SessionData saved = readSessionFile(sessionPath());
  EXPECT_EQ(saved.window_state, explorer);
  EXPECT_TRUE(saved.model.rotation.isApprox(Rotation::fromAxisAngle(Vec3(0, 1, 0), 0.25), 1e-15));
  app.window->leaveLesson();
}

TEST_F(Session, AutosaveWritesWhenSomethingChangedAndOnlyThen) {
  App app(sessionPath());
  app.keeper.restoreModel();
  app.open();
  app.keeper.startAutosave(40);
  ASSERT_TRUE(waitUntil([&] { return app.keeper.writeCount() >= 1; }, 30000));  // the window's layout is new
  const int after_first = app.keeper.writeCount();
  QThread::msleep(10);
  waitUntil([] { return false; }, 400);
  EXPECT_EQ(app.keeper.writeCount(), after_first) << "nothing changed: nothing written";
  const Rotation r = Rotation::fromAxisAngle(Vec3(1, 2, 3), 0.7);
  app.model.setRotation(r);
  ASSERT_TRUE(waitUntil([&] { return app.keeper.writeCount() > after_first; }, 30000));
  const SessionData on_disk = readSessionFile(sessionPath());
  EXPECT_TRUE(sameBits(on_disk.model.rotation.quaternion(), r.quaternion()));
  EXPECT_FALSE(on_disk.clean_exit);
  EXPECT_EQ(entriesOf(QFileInfo(sessionPath()).absolutePath()),
            (QStringList{QStringLiteral("session.json"), QStringLiteral("session.json.lock")}))
      << "no temporary left; the lock is the running keeper's";
  app.keeper.startAutosave(0);
}

TEST_F(Session, FreshStartLeavesTheModelAtItsDefaults) {
  // --fresh / ROTLAB_NO_RESTORE: rotlab-gui does not call restoreModel(); the variable is read here.
  qputenv("ROTLAB_NO_RESTORE", "1");
  EXPECT_TRUE(SessionKeeper::restoreDisabledByEnvironment());
  qputenv("ROTLAB_NO_RESTORE", "0");
  EXPECT_FALSE(SessionKeeper::restoreDisabledByEnvironment());
  qunsetenv("ROTLAB_NO_RESTORE");
  EXPECT_FALSE(SessionKeeper::restoreDisabledByEnvironment());
  qputenv("ROTLAB_AUTOSAVE_MS", "250");
  EXPECT_EQ(SessionKeeper::autosaveIntervalFromEnvironment(), 250);
  qputenv("ROTLAB_AUTOSAVE_MS", "fast");
  EXPECT_EQ(SessionKeeper::autosaveIntervalFromEnvironment(), SessionKeeper::kDefaultAutosaveMs);
  qputenv("ROTLAB_AUTOSAVE_MS", "1");
  EXPECT_EQ(SessionKeeper::autosaveIntervalFromEnvironment(), SessionKeeper::kDefaultAutosaveMs);
  qunsetenv("ROTLAB_AUTOSAVE_MS");
}

TEST_F(Session, ACorruptOrUnreadableFileIsSetAsideAndTheStartGoesOn) {
  const QString folder = QFileInfo(sessionPath()).absolutePath();
  ASSERT_TRUE(QDir().mkpath(folder));
  // A valid session cut in half, garbage, an empty file, and a folder where the file should be.
  SessionData valid;
  valid.model.keyframes = randomRotations(4, 3);
  const std::string text = sessionJson(valid);
  const QByteArray bad_contents[] = {QByteArray::fromStdString(text.substr(0, text.size() / 2)),
                                     QByteArrayLiteral("\x89PNG not a session"), QByteArray()};
  for (const QByteArray& bad : bad_contents) {
    for (const QString& e : entriesOf(folder)) QFile::remove(QDir(folder).filePath(e));
    ASSERT_TRUE(writeContents(sessionPath(), bad));
    EXPECT_THROW(readSessionFile(sessionPath()), InputError) << "a malformed file, not a refusal of the system";
    App app(sessionPath());
    const QString message = app.keeper.restoreModel();
    EXPECT_TRUE(message.contains(QStringLiteral("set aside"))) << message.toStdString();
    EXPECT_FALSE(QFileInfo::exists(sessionPath()));
    QStringList left = entriesOf(folder);
    EXPECT_TRUE(left.removeOne(QStringLiteral("session.json.lock"))) << "the running keeper's lock";
    ASSERT_EQ(left.size(), 1) << left.join(' ').toStdString();
    EXPECT_TRUE(left.front().startsWith(QStringLiteral("session.json.corrupt-"))) << left.front().toStdString();
    EXPECT_EQ(contentsOf(QDir(folder).filePath(left.front())), bad) << "set aside as it was";
    EXPECT_TRUE(app.model.keyframes().empty());
    // The start goes on, and the next save writes a good file.
    app.open();
    EXPECT_EQ(app.window->statusBar()->currentMessage(), message);
    EXPECT_TRUE(app.keeper.saveNow());
    EXPECT_NO_THROW(readSessionFile(sessionPath()));
    app.window->hide();
  }
  for (const QString& e : entriesOf(folder)) QFile::remove(QDir(folder).filePath(e));
  ASSERT_TRUE(QDir().mkpath(sessionPath()));  // a folder: cannot be read as a file
  // The system refused, which the error vocabulary calls an IoError (a malformed file is an
  // InputError).
  EXPECT_THROW(readSessionFile(sessionPath()), IoError);
  App app(sessionPath());
  const QString message = app.keeper.restoreModel();
  EXPECT_TRUE(message.contains(QStringLiteral("set aside"))) << message.toStdString();
  EXPECT_FALSE(QFileInfo(sessionPath()).exists());
}

// --- the unsaved-keyframes question ------------------------------------------------------

class UnsavedKeyframes : public Session {
 protected:
  void SetUp() override {
    app_ = std::make_unique<App>(sessionPath());
    app_->keeper.restoreModel();
    app_->open();
    panel()->setUnsavedPrompt([this](const QString& detail) {
      ++asked_;
      last_detail_ = detail;
      return answer_;
    });
  }
  KeyframePanel* panel() const { return app_->window->keyframePanel(); }
  RotationModel& model() const { return app_->model; }
  std::unique_ptr<App> app_;
  Choice answer_ = Choice::Cancel;
  int asked_ = 0;
  QString last_detail_;
};

TEST_F(UnsavedKeyframes, NoQuestionWhenTheKeysEqualTheirFileOrThereAreNone) {
  app_->window->close();  // no keys at all
  EXPECT_EQ(asked_, 0);
  EXPECT_FALSE(app_->window->isVisible());
  app_->window->show();
  const QString keys_file = file(QStringLiteral("k.json"));
  model().setKeyframes(randomRotations(3, 2));
  ASSERT_TRUE(panel()->saveTo(keys_file));
  const Rotation original = model().keyframes()[1];
  model().replaceKeyframe(1, Rotation::fromAxisAngle(Vec3(0, 0, 1), 1.0));
  EXPECT_TRUE(model().keyframesModified());
  model().replaceKeyframe(1, original);  // edited back: equal to the file again
  EXPECT_FALSE(model().keyframesModified());
  panel()->clearWithPrompt();
  EXPECT_EQ(asked_, 0);
  EXPECT_TRUE(model().keyframes().empty());
  panel()->loadDemo();  // built in: nothing to save
  EXPECT_FALSE(model().keyframesModified());
  app_->window->close();
  EXPECT_EQ(asked_, 0);
}

TEST_F(UnsavedKeyframes, CancelKeepsTheWindowOpenAndTheKeys) {
  model().setKeyframes(randomRotations(2, 4));
  answer_ = Choice::Cancel;
  EXPECT_FALSE(app_->window->close());
  EXPECT_EQ(asked_, 1);
  EXPECT_TRUE(last_detail_.contains(QStringLiteral("not been saved"))) << last_detail_.toStdString();
  EXPECT_TRUE(app_->window->isVisible());
  EXPECT_EQ(model().keyframes().size(), 2u);
  panel()->clearWithPrompt();
  panel()->loadDemo();
  EXPECT_EQ(asked_, 3);
  EXPECT_EQ(model().keyframes().size(), 2u) << "Cancel: neither cleared nor replaced";
  answer_ = Choice::Discard;
  app_->window->close();
}

TEST_F(UnsavedKeyframes, SaveWritesTheirFileThenCloses) {
  const QString keys_file = file(QStringLiteral("lesson keys.json"));
  model().setKeyframes(randomRotations(2, 5));
  ASSERT_TRUE(panel()->saveTo(keys_file));
  const std::vector<Rotation> edited = randomRotations(4, 6);
  model().setKeyframes(edited);
  answer_ = Choice::Save;
  EXPECT_TRUE(app_->window->close());
  EXPECT_EQ(asked_, 1);
  EXPECT_TRUE(last_detail_.contains(QStringLiteral("lesson keys.json"))) << last_detail_.toStdString();
  const KeyframeSet on_disk = loadKeyframeFile(keys_file);
  ASSERT_EQ(on_disk.keys.size(), edited.size());
  for (std::size_t i = 0; i < edited.size(); ++i) EXPECT_TRUE(on_disk.keys[i].isApprox(edited[i], 1e-15)) << i;
  const SessionData session = readSessionFile(sessionPath());
  EXPECT_TRUE(session.clean_exit);
  EXPECT_TRUE(sameBits(session.model.keyframes, edited));
  EXPECT_TRUE(sameBits(session.model.saved_keyframes, edited));
}

TEST_F(UnsavedKeyframes, DiscardPutsTheFilesKeysBackInTheSession) {
  const QString keys_file = file(QStringLiteral("k.json"));
  const std::vector<Rotation> in_file = randomRotations(3, 8);
  model().setKeyframes(in_file);
  ASSERT_TRUE(panel()->saveTo(keys_file));
  const QByteArray file_before = contentsOf(keys_file);
  model().addKeyframe();
  model().setRotation(Rotation::fromAxisAngle(Vec3(1, 0, 0), 0.5));
  answer_ = Choice::Discard;
  EXPECT_TRUE(app_->window->close());
  EXPECT_EQ(asked_, 1);
  EXPECT_EQ(contentsOf(keys_file), file_before) << "Discard never writes the file";
  app_.reset();  // rotlab-gui has quit: the next start owns the session
  App next(sessionPath());
  next.keeper.restoreModel();
  EXPECT_TRUE(sameBits(next.model.keyframes(), in_file));
  EXPECT_FALSE(next.model.keyframesModified());
  // The rotation is the one shown at the close (only the keys were discarded).
  EXPECT_TRUE(next.model.rotation().isApprox(Rotation::fromAxisAngle(Vec3(1, 0, 0), 0.5), 1e-15));
}

TEST_F(UnsavedKeyframes, TheRealMessageBoxAsksAndItsButtonsAnswer) {
  panel()->setUnsavedPrompt({});  // the real QMessageBox
  model().setKeyframes(randomRotations(2, 9));
  QString seen_text;
  auto click_when_shown = [&seen_text](QMessageBox::StandardButton button) {
    QTimer::singleShot(50, [&seen_text, button] {
      auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
      if (box == nullptr) return;
      seen_text = box->text();
      box->button(button)->click();
    });
  };
  click_when_shown(QMessageBox::Cancel);
  panel()->clearWithPrompt();
  EXPECT_EQ(seen_text, QStringLiteral("Save changes to the keyframes?"));
  EXPECT_EQ(model().keyframes().size(), 2u);
  seen_text.clear();
  click_when_shown(QMessageBox::Discard);
  panel()->clearWithPrompt();
  EXPECT_EQ(seen_text, QStringLiteral("Save changes to the keyframes?"));
  EXPECT_TRUE(model().keyframes().empty());
}

}  // namespace
