// Reading and writing whole files: a bounded read, and atomic writes (a temporary file renamed).
#include <rotlab/exercise/io.hpp>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace rotlab::exercise {

std::string readTextFile(const std::filesystem::path& path, std::size_t max_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError("'" + path.string() + "' is a folder, expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read '" + path.string() + "': no such file or not readable");
  // Read in chunks up to the limit: a device such as /dev/zero (or a runaway pipe) ends with a
  // message instead of filling the memory. Pipes stay readable (`rotlab grade <(...)`).
  std::string content;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    content.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (content.size() > max_bytes)
      throw InputError("'" + path.string() + "' is larger than " + std::to_string(max_bytes >> 20) +
                       " MiB: not a text file rotlab reads");
  }
  if (in.bad()) throw InputError("error while reading '" + path.string() + "'");
  return content;
}

namespace {

/// Writes `content` to a new temporary file next to `path`, flushed to the disk (fsync), and
/// returns its name. POSIX calls, so the message says the system's reason (a full disk, a
/// read-only folder, a file size limit) and nothing half written is left behind.
std::filesystem::path writeTemporary(const std::filesystem::path& path, std::string_view content) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw InputError("cannot write '" + path.string() + "': the folder '" + dir.string() + "' does not exist");
  if (std::filesystem::is_directory(path, ec)) throw InputError("cannot write '" + path.string() + "': it is a folder");
  const std::filesystem::path tmp = dir / ("." + path.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  // A file that exists keeps its permission bits (a private key chmod 600 must not become
  // world-readable by a rewrite); a new one gets the umask default like any created file.
  struct stat existing {};
  const bool keep_mode = ::stat(path.c_str(), &existing) == 0 && S_ISREG(existing.st_mode);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0)
    throw InputError("cannot write '" + path.string() + "': cannot create a file in '" + dir.string() + "': " + std::strerror(errno));
  const auto fail = [&](const char* what) {
    const int err = errno;
    ::close(fd);
    std::filesystem::remove(tmp, ec);
    throw InputError("cannot write '" + path.string() + "': " + what + ": " + std::strerror(err));
  };
  if (keep_mode && ::fchmod(fd, existing.st_mode & 07777) != 0) fail("keeping the file's permissions failed");
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = ENOSPC;
      fail("writing failed");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) fail("flushing to the disk failed");
  if (::close(fd) != 0) {
    const int err = errno;
    std::filesystem::remove(tmp, ec);
    throw InputError("cannot write '" + path.string() + "': closing failed: " + std::strerror(err));
  }
  return tmp;
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path, std::string_view content) {
  writeFilesAtomically({{path, std::string(content)}});
}

void writeFilesAtomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files) {
  std::vector<std::filesystem::path> temporaries;
  const auto removeTemporaries = [&](std::size_t from) {
    std::error_code ignored;
    for (std::size_t i = from; i < temporaries.size(); ++i) std::filesystem::remove(temporaries[i], ignored);
  };
  try {
    for (const auto& [path, content] : files) temporaries.push_back(writeTemporary(path, content));
  } catch (...) {
    removeTemporaries(0);
    throw;
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::error_code ec;
    std::filesystem::rename(temporaries[i], files[i].first, ec);
    if (ec) {
      removeTemporaries(i);
      throw InputError("cannot write '" + files[i].first.string() + "': " + ec.message());
    }
  }
  // The renames reach the disk with their folders' metadata (each folder once).
  std::set<std::filesystem::path> folders;
  for (const auto& tmp : temporaries) folders.insert(tmp.parent_path());
  for (const auto& folder : folders) {
    const int dir_fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir_fd >= 0) {
      ::fsync(dir_fd);
      ::close(dir_fd);
    }
  }
}

}  // namespace rotlab::exercise
