#pragma once
// Writing a file all or nothing (issue 6, "No lost work"), for every file the explorer writes:
// the session, keyframes, exported pictures and videos.
//
// Why not QSaveFile: Qt 6.4's QSaveFile (Debian 12) takes a short write for a success - under a
// file size limit it returned 4096 of 20000 bytes, commit() succeeded and the target was
// replaced by the first 4096 bytes (checked with strace). Here every byte is checked.

#include <QByteArray>
#include <QString>

namespace rotlab::ui {

/// Writes `bytes` to `path`: into a temporary file in the same folder (an anonymous O_TMPFILE
/// where the file system has it, so a kill leaves nothing behind; else a hidden
/// ".<name>.tmp-<pid>-<n>"), every byte checked, fsync, then renamed over `path` and the folder
/// fsynced. An existing target keeps its permissions. On failure `path` is untouched, the
/// temporary is gone and std::runtime_error says "cannot write '<path>': <the system's reason>"
/// (No space left on device, File too large, Read-only file system, Permission denied, ...).
void writeFileAtomically(const QString& path, const QByteArray& bytes);

/// The hidden temporary names writeFileAtomically() may leave after a kill at the wrong
/// microsecond (between naming the temporary and the rename): ".<name>.tmp-*".
QString atomicTemporaryPattern(const QString& file_name);

}  // namespace rotlab::ui
