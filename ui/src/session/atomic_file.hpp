#pragma once
// The explorer's files (the session, keyframes, exported pictures and videos) are written all
// or nothing by rotlab::support::writeFileAtomically; these take Qt's types.
//
// Why not QSaveFile: Qt 6.4's QSaveFile (Debian 12) takes a short write for a success - under a
// file size limit it returned 4096 of 20000 bytes, commit() succeeded and the target was
// replaced by the first 4096 bytes (checked with strace).

#include <QByteArray>
#include <QString>

namespace rotlab::ui {

/// support::writeFileAtomically(path, bytes): on failure `path` is untouched and IoError says
/// "cannot write '<path>': <the system's reason>" (No space left on device, File too large, ...).
void writeFileAtomically(const QString& path, const QByteArray& bytes);

/// support::atomicTemporaryGlob(): the hidden temporaries a kill at the wrong moment may
/// leave, ".<name>.tmp-*".
QString atomicTemporaryPattern(const QString& file_name);

}  // namespace rotlab::ui
