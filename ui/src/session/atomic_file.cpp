#include "session/atomic_file.hpp"

#include <rotlab/support/files.hpp>

#include <QFile>

#include <string_view>

namespace rotlab::ui {

void writeFileAtomically(const QString& path, const QByteArray& bytes) {
  support::writeFileAtomically(QFile::encodeName(path).toStdString(),
                               std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
}

QString atomicTemporaryPattern(const QString& file_name) {
  return QString::fromStdString(support::atomicTemporaryGlob(file_name.toStdString()));
}

}  // namespace rotlab::ui
