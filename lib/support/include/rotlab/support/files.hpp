#pragma once
// Reading text files with a size limit, and the one way rotlab writes a file: all or nothing.
// Failures of the system (a missing folder, no permission, a full disk, a file size limit)
// throw rotlab::IoError naming the path and the system's reason (strerror); a file whose
// content is not what was asked for (too large, not text) throws rotlab::InputError.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace rotlab::support {

/// The largest file readTextFile() reads by default (exercise files, answer CSVs, lessons).
inline constexpr std::size_t kDefaultReadLimitBytes = std::size_t{64} << 20;

/// Reads a whole text file (also a pipe or a device, read in chunks). Throws IoError when it
/// cannot be opened or read, InputError when it is a folder, holds more than `limit_bytes`
/// (e.g. /dev/zero) or holds a NUL byte (not a text file).
std::string readTextFile(const std::filesystem::path& path, std::size_t limit_bytes = kDefaultReadLimitBytes);

/// Writes `bytes` to `path`: into a temporary file in the same folder (an anonymous O_TMPFILE
/// where the file system has it, so a kill leaves nothing behind; else a hidden
/// ".<name>.tmp-<pid>-<n>"), every byte checked (a short write is an error, never a success),
/// fsync, renamed over `path`, and the folder fsynced. An existing file keeps its permission
/// bits; a new one gets the umask default. On failure `path` is untouched, no temporary is
/// left, and IoError says "cannot write '<path>': <reason>".
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

/// Several files written together (a sheet and its key, the reports of one grading): every
/// temporary is written first and only then are they renamed, so a failure before the renames
/// (a missing folder, a full disk) leaves every path untouched. Throws IoError.
void writeFilesAtomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

/// The names of the hidden temporaries writeFileAtomically() may leave after a kill at the
/// wrong moment (between naming the temporary and the rename), as a glob: ".<name>.tmp-*".
std::string atomicTemporaryGlob(std::string_view file_name);

/// The extension of `path` lowered (ASCII), with its dot: "lesson.MD" -> ".md"; "" if none.
std::string lowerCaseExtension(const std::filesystem::path& path);

}  // namespace rotlab::support
