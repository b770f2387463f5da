#include "session/atomic_file.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace rotlab::ui {

namespace {

[[noreturn]] void fail(const QString& path, const std::string& reason) {
  throw std::runtime_error("cannot write '" + path.toStdString() + "': " + reason);
}

std::string systemReason(int err) { return std::strerror(err); }

}  // namespace

QString atomicTemporaryPattern(const QString& file_name) { return QLatin1Char('.') + file_name + QStringLiteral(".tmp-*"); }

void writeFileAtomically(const QString& path, const QByteArray& bytes) {
  static std::atomic<unsigned> counter{0};
  const QFileInfo info(path);
  const QString dir = info.absolutePath();
  if (!QFileInfo(dir).isDir()) fail(path, "the folder '" + dir.toStdString() + "' does not exist");
  if (info.isDir()) fail(path, "it is a folder");
  const QByteArray dir_c = QFile::encodeName(dir);
  const QByteArray target_c = QFile::encodeName(info.absoluteFilePath());
  const QByteArray temp_c = QFile::encodeName(dir + QLatin1Char('/') + QLatin1Char('.') + info.fileName() +
                                              QStringLiteral(".tmp-%1-%2").arg(::getpid()).arg(counter++));

  struct stat existing {};
  const bool keep_mode = ::stat(target_c.constData(), &existing) == 0 && S_ISREG(existing.st_mode);

  bool named = false;  // whether temp_c exists and must be removed on failure
  int fd = ::open(dir_c.constData(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
  if (fd < 0 && (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL)) {
    fd = ::open(temp_c.constData(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    named = fd >= 0;
  }
  if (fd < 0) fail(path, systemReason(errno));
  const auto give_up = [&](const std::string& reason) {
    ::close(fd);
    if (named) ::unlink(temp_c.constData());
    fail(path, reason);
  };
  if (keep_mode && ::fchmod(fd, existing.st_mode & 07777) != 0) give_up(systemReason(errno));
  qsizetype done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.constData() + done, static_cast<std::size_t>(bytes.size() - done));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) give_up(systemReason(errno));
    if (n == 0) give_up(systemReason(ENOSPC));
    done += n;
  }
  if (::fsync(fd) != 0) give_up(systemReason(errno));
  if (!named) {
    // Give the anonymous file a name only now that it is whole, then rename it into place.
    const std::string proc = "/proc/self/fd/" + std::to_string(fd);
    if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, temp_c.constData(), AT_SYMLINK_FOLLOW) != 0) give_up(systemReason(errno));
    named = true;
  }
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(temp_c.constData());
    fail(path, systemReason(err));
  }
  if (::rename(temp_c.constData(), target_c.constData()) != 0) {
    const int err = errno;
    ::unlink(temp_c.constData());
    fail(path, systemReason(err));
  }
  // The rename itself reaches the disk with the folder's metadata.
  const int dir_fd = ::open(dir_c.constData(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd >= 0) {
    ::fsync(dir_fd);
    ::close(dir_fd);
  }
}

}  // namespace rotlab::ui
