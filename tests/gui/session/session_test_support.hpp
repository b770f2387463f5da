#pragma once
// Helpers shared by the session tests: random rotations made here (not by the code under
// test), bit-exact comparisons, folder listings and running rotlab-gui as a child process.

#include "../gui_test_support.hpp"

#include <rotlab/rotlab.hpp>

#include <QByteArray>
#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QStringList>
#include <QThread>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace rotlab::ui::session_test {

inline bool sameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

inline bool sameBits(const Quaternion& a, const Quaternion& b) {
  return sameBits(a.w, b.w) && sameBits(a.x, b.x) && sameBits(a.y, b.y) && sameBits(a.z, b.z);
}

inline bool sameBits(const std::vector<Rotation>& a, const std::vector<Rotation>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!sameBits(a[i].quaternion(), b[i].quaternion())) return false;
  return true;
}

/// Uniformly random rotations (normalized Gaussian 4-vectors), reproducible from the seed.
inline std::vector<Rotation> randomRotations(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Rotation> out;
  while (out.size() < n) {
    const double w = gauss(rng), x = gauss(rng), y = gauss(rng), z = gauss(rng);
    if (w * w + x * x + y * y + z * z < 1e-6) continue;
    out.push_back(Rotation::fromQuaternion(Quaternion::fromWxyz(w, x, y, z)));
  }
  return out;
}

/// Every entry of a folder, hidden ones included, sorted.
inline QStringList entriesOf(const QString& dir) {
  return QDir(dir).entryList(QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot, QDir::Name);
}

inline QByteArray contentsOf(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return f.readAll();
}

inline bool writeContents(const QString& path, const QByteArray& bytes) {
  QFile f(path);
  return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(bytes) == bytes.size();
}

/// Processes events until done() or the timeout (the GUI tests' own helper).
using test::waitUntil;

}  // namespace rotlab::ui::session_test
