#include "image_compare.hpp"

#include <rotlab/error.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <string_view>
#include <vector>

namespace rotlab::ui {

namespace {
int channelDifference(QRgb a, QRgb b) {
  return std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)), std::abs(qBlue(a) - qBlue(b))});
}

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  for (std::size_t start = 0;;) {
    const std::size_t end = text.find(separator, start);
    parts.push_back(text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

template <typename Number>
bool parseNumber(std::string_view text, Number& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end && !text.empty();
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

ColorExpectation parseColorExpectation(const std::string& text) {
  const std::string where = "colour expectation '" + text + "'";
  const std::vector<std::string_view> parts = split(text, ':');
  if (parts.size() < 2 || parts.size() > 3)
    throw InputError(where + ": write R,G,B:MIN_PIXELS or R,G,B:MIN_PIXELS:HUE_TOLERANCE_DEG, e.g. 220,0,220:300");
  const std::vector<std::string_view> rgb = split(parts[0], ',');
  ColorExpectation e;
  int* channels[] = {&e.red, &e.green, &e.blue};
  if (rgb.size() != 3) throw InputError(where + ": the colour needs three numbers R,G,B (0-255)");
  for (std::size_t i = 0; i < 3; ++i)
    if (!parseNumber(rgb[i], *channels[i]) || *channels[i] < 0 || *channels[i] > 255)
      throw InputError(where + ": '" + std::string(rgb[i]) + "' is not a channel value 0-255");
  if (QColor(e.red, e.green, e.blue).hsvHue() < 0)
    throw InputError(where + ": a grey has no hue; name a coloured feature");
  if (!parseNumber(parts[1], e.min_pixels) || e.min_pixels < 1)
    throw InputError(where + ": MIN_PIXELS '" + std::string(parts[1]) + "' is not a whole number >= 1");
  if (parts.size() == 3 && (!parseNumber(parts[2], e.hue_tolerance_deg) || !(e.hue_tolerance_deg > 0.0) ||
                            e.hue_tolerance_deg > 90.0))
    throw InputError(where + ": the hue tolerance '" + std::string(parts[2]) + "' is not a number of degrees in (0, 90]");
  return e;
}

std::string describe(const ColorExpectation& e) {
  char tolerance[32];
  std::snprintf(tolerance, sizeof tolerance, "%g", e.hue_tolerance_deg);
  return std::to_string(e.red) + "," + std::to_string(e.green) + "," + std::to_string(e.blue) + ":" +
         std::to_string(e.min_pixels) + ":" + tolerance;
}

long long countPixelsNearHue(const QImage& image, const QColor& color, double hue_tolerance_deg,
                             double min_saturation, double min_value) {
  const double target_hue_deg = color.hsvHueF() * 360.0;
  const QImage img = image.convertToFormat(QImage::Format_RGB32);
  long long n = 0;
  for (int y = 0; y < img.height(); ++y) {
    const auto* line = reinterpret_cast<const QRgb*>(img.constScanLine(y));
    for (int x = 0; x < img.width(); ++x) {
      const QColor c(line[x]);
      if (c.hsvSaturationF() < min_saturation || c.valueF() < min_value) continue;
      double d = std::abs(c.hsvHueF() * 360.0 - target_hue_deg);
      d = std::min(d, 360.0 - d);  // hue is an angle
      if (d <= hue_tolerance_deg) ++n;
    }
  }
  return n;
}

long long countPixels(const QImage& image, const ColorExpectation& e) {
  return countPixelsNearHue(image, QColor(e.red, e.green, e.blue), e.hue_tolerance_deg);
}

}  // namespace rotlab::ui
