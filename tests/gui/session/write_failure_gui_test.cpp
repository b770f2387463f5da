// The GUI's writers when the disk says no: the autosave, the keyframe file, exports (PNG, SVG)
// and `rotlab-gui --render --out`, under a file size limit (RLIMIT_FSIZE, always possible:
// writes fail with EFBIG once SIGXFSZ is ignored), on a full 64 KiB tmpfs and on a read-only
// one (mounting needs root: skipped, saying why, otherwise). Every time the previous file is
// untouched, no temporary file is left, and the failure is reported naming the path.
#include "session_test_support.hpp"

#include "exporter.hpp"
#include "keyframe_panel.hpp"
#include <rotlab/ui/main_window.hpp>
#include <rotlab/ui/rotation_model.hpp>
#include <rotlab/ui/session_file.hpp>
#include <rotlab/ui/session_keeper.hpp>

#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cerrno>
#include <csignal>
#include <cstring>

#include <fcntl.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <unistd.h>

namespace {

using namespace rotlab;
using namespace rotlab::ui;
using namespace rotlab::ui::session;
using namespace rotlab::ui::session_test;

/// A lower file size limit for this process while it lives (SIGXFSZ ignored meanwhile).
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    ::getrlimit(RLIMIT_FSIZE, &old_);
    old_handler_ = ::signal(SIGXFSZ, SIG_IGN);
    const rlimit lower{bytes, old_.rlim_max};
    ok_ = ::setrlimit(RLIMIT_FSIZE, &lower) == 0;
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &old_);
    ::signal(SIGXFSZ, old_handler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;
  bool ok() const { return ok_; }

 private:
  rlimit old_{};
  void (*old_handler_)(int) = nullptr;
  bool ok_ = false;
};

/// A 64 KiB tmpfs on `dir` while it lives; why() says why not when mounting is not allowed.
class TinyTmpfs {
 public:
  explicit TinyTmpfs(const QString& dir) : dir_(dir) {
    if (::mount("tmpfs", QFile::encodeName(dir).constData(), "tmpfs", 0, "size=64k") != 0)
      why_ = std::string("mount -t tmpfs -o size=64k: ") + std::strerror(errno);
  }
  ~TinyTmpfs() {
    if (why_.empty()) ::umount2(QFile::encodeName(dir_).constData(), MNT_DETACH);
  }
  TinyTmpfs(const TinyTmpfs&) = delete;
  TinyTmpfs& operator=(const TinyTmpfs&) = delete;
  const std::string& why() const { return why_; }
  /// Grows a filler file until the file system has no page left.
  void fill() const {
    const int fd = ::open(QFile::encodeName(dir_ + "/filler").constData(), O_WRONLY | O_CREAT, 0644);
    const std::string block(1024, 'x');
    while (fd >= 0 && ::write(fd, block.data(), block.size()) > 0) {
    }
    if (fd >= 0) ::close(fd);
  }
  bool remountReadOnly() const {
    return ::mount(nullptr, QFile::encodeName(dir_).constData(), nullptr, MS_REMOUNT | MS_RDONLY, nullptr) == 0;
  }

 private:
  QString dir_;
  std::string why_;
};

// A window with its keeper whose session lives in `folder`.
struct WatchedApp {
  explicit WatchedApp(const QString& folder) : keeper(&model, folder + "/session.json") {
    window = std::make_unique<MainWindow>(&model);
    keeper.attach(window.get());
    QObject::connect(&keeper, &SessionKeeper::statusMessage, [this](const QString& m) { messages << m; });
    QObject::connect(window->keyframePanel(), &KeyframePanel::statusMessage, [this](const QString& m) { messages << m; });
    window->show();
  }
  ~WatchedApp() { window->removeEventFilter(&keeper); }
  RotationModel model;
  SessionKeeper keeper;
  std::unique_ptr<MainWindow> window;
  QStringList messages;
};

// One failing autosave, then one that works again: checked the same way for every cause.
void expectFailingAutosaveKeepsTheOldFile(WatchedApp& app, const QString& folder, const std::function<void()>& break_disk,
                                          const std::function<void()>& mend_disk, const QString& reason) {
  const QString path = folder + "/session.json";
  app.model.setKeyframes(randomRotations(2, 1));
  ASSERT_TRUE(app.keeper.saveNow()) << app.keeper.lastError().toStdString();
  const QByteArray before = contentsOf(path);
  break_disk();
  const QStringList entries_before = entriesOf(folder);
  app.model.setKeyframes(randomRotations(120, 2));  // ~10 KB more than the old file
  app.messages.clear();
  EXPECT_FALSE(app.keeper.autosaveIfChanged());
  EXPECT_TRUE(app.keeper.lastError().contains(path)) << app.keeper.lastError().toStdString();
  EXPECT_TRUE(app.keeper.lastError().contains(reason, Qt::CaseInsensitive)) << app.keeper.lastError().toStdString();
  ASSERT_EQ(app.messages.size(), 1);
  EXPECT_TRUE(app.messages.front().contains(QStringLiteral("Autosave failed"))) << app.messages.front().toStdString();
  EXPECT_TRUE(app.messages.front().contains(QStringLiteral("previous session file is kept")));
  EXPECT_EQ(contentsOf(path), before) << "the old session must stay whole";
  EXPECT_EQ(entriesOf(folder), entries_before) << "no temporary file left";
  EXPECT_NO_THROW(readSessionFile(path));
  mend_disk();
  EXPECT_TRUE(app.keeper.autosaveIfChanged()) << app.keeper.lastError().toStdString();
  EXPECT_TRUE(app.messages.back().contains(QStringLiteral("saved again"))) << app.messages.back().toStdString();
  EXPECT_EQ(readSessionFile(path).model.keyframes.size(), 120u);
}

TEST(GuiWriteFailure, AutosaveUnderAFileSizeLimitKeepsTheOldFile) {
  QTemporaryDir dir;
  WatchedApp app(dir.path());
  std::unique_ptr<FileSizeLimit> limit;
  expectFailingAutosaveKeepsTheOldFile(
      app, dir.path(), [&] { limit = std::make_unique<FileSizeLimit>(4096); }, [&] { limit.reset(); },
      QStringLiteral("too large"));
}

TEST(GuiWriteFailure, AutosaveOnAFullTmpfsKeepsTheOldFile) {
  QTemporaryDir dir;
  const TinyTmpfs tmpfs(dir.path());
  if (!tmpfs.why().empty()) GTEST_SKIP() << "no tmpfs (needs root in this multi-threaded test): " << tmpfs.why();
  WatchedApp app(dir.path());
  expectFailingAutosaveKeepsTheOldFile(
      app, dir.path(), [&] { tmpfs.fill(); }, [&] { QFile::remove(dir.filePath("filler")); },
      QStringLiteral("No space left"));
}

TEST(GuiWriteFailure, AutosaveOnAReadOnlyMountKeepsTheOldFile) {
  QTemporaryDir dir;
  const TinyTmpfs tmpfs(dir.path());
  if (!tmpfs.why().empty()) GTEST_SKIP() << "no tmpfs (needs root in this multi-threaded test): " << tmpfs.why();
  WatchedApp app(dir.path());
  // The keeper holds its lock file open for writing, so the tmpfs cannot be remounted read-only
  // (EBUSY): a read-only bind mount over the folder refuses every new write the same way (EROFS).
  const QByteArray folder = QFile::encodeName(dir.path());
  expectFailingAutosaveKeepsTheOldFile(
      app, dir.path(),
      [&] {
        ASSERT_EQ(::mount(folder.constData(), folder.constData(), nullptr, MS_BIND, nullptr), 0) << std::strerror(errno);
        ASSERT_EQ(::mount(nullptr, folder.constData(), nullptr, MS_REMOUNT | MS_BIND | MS_RDONLY, nullptr), 0)
            << std::strerror(errno);
      },
      [&] { ::umount2(folder.constData(), 0); }, QStringLiteral("Read-only"));
}

TEST(GuiWriteFailure, KeyframeSaveAndExportsKeepTheOldFiles) {
  QTemporaryDir dir;
  WatchedApp app(dir.filePath("session"));
  app.model.setKeyframes(randomRotations(150, 3));  // ~13 KB of JSON
  const QString keys = dir.filePath("keys.json");
  const QString png = dir.filePath("pane.png");
  const QString svg = dir.filePath("pane.svg");
  for (const QString& p : {keys, png, svg}) ASSERT_TRUE(writeContents(p, "previous " + p.toUtf8()));
  const QStringList entries_before = entriesOf(dir.path());
  Exporter exporter(&app.model, app.window->panes(), app.window.get());
  ExportRequest request;
  request.pane = Pane::Axis;
  request.render = {320, 240, 1, false};
  {
    const FileSizeLimit limit(4096);
    ASSERT_TRUE(limit.ok());
    app.messages.clear();
    EXPECT_FALSE(app.window->keyframePanel()->saveTo(keys));
    ASSERT_FALSE(app.messages.isEmpty());
    EXPECT_TRUE(app.messages.back().contains(keys)) << app.messages.back().toStdString();
    EXPECT_TRUE(app.model.keyframesModified()) << "a failed save leaves the keys unsaved";
    for (const auto& [path, format] : {std::pair{png, ExportFormat::Png}, std::pair{svg, ExportFormat::Svg}}) {
      request.format = format;
      request.path = path;
      try {
        exporter.run(request);
        ADD_FAILURE() << "the export of " << path.toStdString() << " did not fail";
      } catch (const std::exception& e) {
        EXPECT_TRUE(QString::fromStdString(e.what()).contains(path)) << e.what();
      }
    }
  }
  for (const QString& p : {keys, png, svg}) EXPECT_EQ(contentsOf(p), "previous " + p.toUtf8()) << p.toStdString();
  EXPECT_EQ(entriesOf(dir.path()), entries_before) << "no temporary file left";
  // Without the limit the same writes work (so the failures above were the limit's).
  EXPECT_TRUE(app.window->keyframePanel()->saveTo(keys));
  request.format = ExportFormat::Svg;
  request.path = svg;
  EXPECT_NO_THROW(exporter.run(request));
  EXPECT_TRUE(contentsOf(svg).contains("</svg>"));
}

// `rotlab-gui --render --out` (also `rotlab render`): a limit set in the child only.
struct RenderRun {
  int exit_code = -1;
  QString err;
};
RenderRun renderTo(const QString& out, rlim_t fsize_limit_bytes) {
  QProcess p;
  if (fsize_limit_bytes > 0) {
    p.setChildProcessModifier([fsize_limit_bytes] {
      ::signal(SIGXFSZ, SIG_IGN);
      const rlimit limit{fsize_limit_bytes, fsize_limit_bytes};
      ::setrlimit(RLIMIT_FSIZE, &limit);
    });
  }
  p.start(QStringLiteral(ROTLAB_GUI_EXE),
          {"--render", "--pane", "aircraft", "--rotation", "euler ZYX 30,20,10", "--size", "320x240", "--out", out});
  EXPECT_TRUE(p.waitForFinished(60000));
  return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromLocal8Bit(p.readAllStandardError())};
}

void expectRenderFailsCleanly(const QString& folder, rlim_t limit, const QString& reason) {
  const QString out = folder + "/render.png";
  const QStringList entries_before = entriesOf(folder);
  const QByteArray before = contentsOf(out);
  const RenderRun r = renderTo(out, limit);
  EXPECT_NE(r.exit_code, 0) << r.err.toStdString();
  EXPECT_NE(r.exit_code, -1) << "crashed or killed: " << r.err.toStdString();
  EXPECT_TRUE(r.err.contains(out)) << r.err.toStdString();
  EXPECT_TRUE(r.err.contains(reason, Qt::CaseInsensitive)) << r.err.toStdString();
  EXPECT_EQ(contentsOf(out), before);
  EXPECT_EQ(entriesOf(folder), entries_before) << "no temporary file left";
}

TEST(GuiWriteFailure, RenderUnderAFileSizeLimitKeepsTheOldPicture) {
  QTemporaryDir dir;
  ASSERT_TRUE(writeContents(dir.filePath("render.png"), "previous picture"));
  expectRenderFailsCleanly(dir.path(), 2048, QStringLiteral("too large"));
  const RenderRun ok = renderTo(dir.filePath("render.png"), 0);
  EXPECT_EQ(ok.exit_code, 0) << ok.err.toStdString();
  EXPECT_GT(QFileInfo(dir.filePath("render.png")).size(), 2048);
}

TEST(GuiWriteFailure, RenderOnAFullOrReadOnlyTmpfsKeepsTheOldPicture) {
  QTemporaryDir dir;
  const TinyTmpfs tmpfs(dir.path());
  if (!tmpfs.why().empty()) GTEST_SKIP() << "no tmpfs (needs root in this multi-threaded test): " << tmpfs.why();
  ASSERT_TRUE(writeContents(dir.filePath("render.png"), "previous picture"));
  tmpfs.fill();
  expectRenderFailsCleanly(dir.path(), 0, QStringLiteral("No space left"));
  QFile::remove(dir.filePath("filler"));
  ASSERT_TRUE(tmpfs.remountReadOnly());
  expectRenderFailsCleanly(dir.path(), 0, QStringLiteral("Read-only"));
}

TEST(GuiWriteFailure, RenderIntoAMissingFolderNamesIt) {
  QTemporaryDir dir;
  const QString out = dir.filePath("no such folder/render.png");
  const RenderRun r = renderTo(out, 0);
  EXPECT_EQ(r.exit_code, 1);  // IoError, as every write the system refuses
  EXPECT_TRUE(r.err.contains(dir.filePath("no such folder"))) << r.err.toStdString();
}

}  // namespace
