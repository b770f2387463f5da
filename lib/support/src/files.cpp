#include <rotlab/error.hpp>
#include <rotlab/support/files.hpp>
#include <rotlab/support/text.hpp>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <set>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace rotlab::support {

namespace {

std::string quoted(const std::filesystem::path& path) { return "'" + path.string() + "'"; }

[[noreturn]] void cannotWrite(const std::filesystem::path& path, const std::string& reason) {
  throw IoError("cannot write " + quoted(path) + ": " + reason);
}

std::string sizeText(std::size_t bytes) {
  if (bytes >= (std::size_t{1} << 20) && bytes % (std::size_t{1} << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

/// Closes a descriptor once, however the scope is left.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }
  /// Closes now and returns 0 or the errno of close().
  int close() {
    const int result = ::close(fd_);
    fd_ = -1;
    return result == 0 ? 0 : errno;
  }

 private:
  int fd_;
};

/// A temporary written whole next to its target; `name` is set once it has a name on disk.
struct Temporary {
  std::filesystem::path target;
  std::filesystem::path name;
};

void removeNamed(const std::vector<Temporary>& temporaries, std::size_t from = 0) {
  for (std::size_t i = from; i < temporaries.size(); ++i)
    if (!temporaries[i].name.empty()) ::unlink(temporaries[i].name.c_str());
}

/// Writes `bytes` into a new temporary beside `path`, flushed to the disk and named; on
/// failure nothing of it remains.
Temporary writeTemporary(const std::filesystem::path& path, std::string_view bytes) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) cannotWrite(path, "the folder " + quoted(dir) + " does not exist");
  if (std::filesystem::is_directory(path, ec)) cannotWrite(path, "it is a folder");
  Temporary temporary{path, {}};
  const std::filesystem::path named =
      dir / ("." + path.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  // A file that exists keeps its permission bits (a file chmod 600 must not become
  // world-readable by a rewrite); a new one gets the umask default like any created file.
  struct stat existing {};
  const bool keep_mode = ::stat(path.c_str(), &existing) == 0 && S_ISREG(existing.st_mode);
  int raw = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
  const bool anonymous = raw >= 0;
  if (raw < 0 && (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL)) {
    raw = ::open(named.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (raw >= 0) temporary.name = named;
  }
  if (raw < 0) cannotWrite(path, std::strerror(errno));
  Descriptor fd(raw);
  const auto fail = [&](int err) {
    fd.close();
    removeNamed({temporary});
    cannotWrite(path, std::strerror(err));
  };
  if (keep_mode && ::fchmod(fd.get(), existing.st_mode & 07777) != 0) fail(errno);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd.get(), bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(errno);
    if (n == 0) fail(ENOSPC);  // no progress: the disk (or the quota) is full
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd.get()) != 0) fail(errno);
  if (anonymous) {
    // The anonymous file gets a name only now that it is whole.
    const std::string proc = "/proc/self/fd/" + std::to_string(fd.get());
    if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, named.c_str(), AT_SYMLINK_FOLLOW) != 0) fail(errno);
    temporary.name = named;
  }
  if (const int err = fd.close(); err != 0) {
    removeNamed({temporary});
    cannotWrite(path, std::strerror(err));
  }
  return temporary;
}

}  // namespace

std::string readTextFile(const std::filesystem::path& path, std::size_t limit_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(quoted(path) + " is a folder, expected a file");
  const int raw = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (raw < 0) throw IoError("cannot read " + quoted(path) + ": " + std::strerror(errno));
  Descriptor fd(raw);
  // Read in chunks up to the limit: a device such as /dev/zero (or a runaway pipe) ends with a
  // message instead of filling the memory. Pipes stay readable (`rotlab grade <(...)`).
  std::string content;
  char chunk[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd.get(), chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw IoError("cannot read " + quoted(path) + ": " + std::strerror(errno));
    if (n == 0) break;
    content.append(chunk, static_cast<std::size_t>(n));
    if (content.size() > limit_bytes)
      throw InputError(quoted(path) + " is larger than " + sizeText(limit_bytes) + ": not a text file rotlab reads");
  }
  if (const auto nul = content.find('\0'); nul != std::string::npos)
    throw InputError(quoted(path) + " holds a NUL byte at offset " + std::to_string(nul) + ": not a text file");
  return content;
}

void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes) {
  writeFilesAtomically({{path, std::string(bytes)}});
}

void writeFilesAtomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files) {
  std::vector<Temporary> temporaries;
  try {
    for (const auto& [path, bytes] : files) temporaries.push_back(writeTemporary(path, bytes));
  } catch (...) {
    removeNamed(temporaries);
    throw;
  }
  for (std::size_t i = 0; i < temporaries.size(); ++i) {
    if (::rename(temporaries[i].name.c_str(), temporaries[i].target.c_str()) != 0) {
      const int err = errno;
      removeNamed(temporaries, i);
      cannotWrite(temporaries[i].target, std::strerror(err));
    }
  }
  // The renames reach the disk with their folders' metadata (each folder once).
  std::set<std::filesystem::path> folders;
  for (const Temporary& t : temporaries) folders.insert(t.name.parent_path());
  for (const auto& folder : folders) {
    const int dir_fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir_fd >= 0) {
      ::fsync(dir_fd);
      ::close(dir_fd);
    }
  }
}

std::string atomicTemporaryGlob(std::string_view file_name) { return "." + std::string(file_name) + ".tmp-*"; }

std::string lowerCaseExtension(const std::filesystem::path& path) { return toLower(path.extension().string()); }

}  // namespace rotlab::support
