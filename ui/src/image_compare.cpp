#include "image_compare.hpp"

#include <algorithm>
#include <cstdlib>

namespace rotlab::ui {

namespace {
int channelDifference(QRgb a, QRgb b) {
  return std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)), std::abs(qBlue(a) - qBlue(b))});
}
}  // namespace

ImageDifference compareImages(const QImage& actual, const QImage& reference, int channel_tolerance) {
  ImageDifference d;
  if (actual.isNull() || reference.isNull() || actual.size() != reference.size()) return d;
  d.same_size = true;
  const QImage a = actual.convertToFormat(QImage::Format_RGB32);
  const QImage r = reference.convertToFormat(QImage::Format_RGB32);
  long long different = 0;
  int max_diff = 0;
  for (int y = 0; y < a.height(); ++y) {
    const auto* la = reinterpret_cast<const QRgb*>(a.constScanLine(y));
    const auto* lr = reinterpret_cast<const QRgb*>(r.constScanLine(y));
    for (int x = 0; x < a.width(); ++x) {
      const int diff = channelDifference(la[x], lr[x]);
      max_diff = std::max(max_diff, diff);
      if (diff > channel_tolerance) ++different;
    }
  }
  d.different_fraction = static_cast<double>(different) / (static_cast<double>(a.width()) * a.height());
  d.max_channel_difference = max_diff;
  return d;
}

QImage differenceImage(const QImage& actual, const QImage& reference, int channel_tolerance) {
  QImage out = actual.convertToFormat(QImage::Format_RGB32);
  if (reference.size() != actual.size()) return out;
  const QImage r = reference.convertToFormat(QImage::Format_RGB32);
  for (int y = 0; y < out.height(); ++y) {
    auto* lo = reinterpret_cast<QRgb*>(out.scanLine(y));
    const auto* lr = reinterpret_cast<const QRgb*>(r.constScanLine(y));
    for (int x = 0; x < out.width(); ++x) {
      if (channelDifference(lo[x], lr[x]) > channel_tolerance) {
        lo[x] = qRgb(255, 0, 0);
      } else {
        lo[x] = qRgb(128 + qRed(lo[x]) / 2, 128 + qGreen(lo[x]) / 2, 128 + qBlue(lo[x]) / 2);
      }
    }
  }
  return out;
}

}  // namespace rotlab::ui
