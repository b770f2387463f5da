#pragma once
// Comparing a render with a reference image (the image tests and `rotlab-gui --render
// --reference`). A pixel counts as different when one of its R, G, B channels differs by more
// than `channel_tolerance` (0-255); the images match when the fraction of different pixels is
// at most `max_different_fraction`. The default (tolerance 40, at most 1 % of the pixels)
// absorbs anti-aliasing and rounding differences between Mesa versions on edges and text,
// while a moved aircraft changes far more than 1 % of a pane.
//
// A thin feature (the axis arrow, a 2-px trace) can go missing within that 1 %: so a render is
// also checked per feature, by the colour only that feature has (ui/include/rotlab/ui/scene.hpp
// names them). VTK lights what it draws, so a feature's pixels keep its hue and vary in
// brightness: the check counts the pixels of that hue, vivid enough not to be a grey or the
// dark background, and needs at least a given number.

#include <QColor>
#include <QImage>
#include <QString>

#include <string>

namespace rotlab::ui {

struct ImageDifference {
  bool same_size = false;
  double different_fraction = 1.0;  // of all pixels
  int max_channel_difference = 255;
};

inline constexpr int kDefaultChannelTolerance = 40;
inline constexpr double kDefaultMaxDifferentFraction = 0.01;

ImageDifference compareImages(const QImage& actual, const QImage& reference,
                              int channel_tolerance = kDefaultChannelTolerance);

/// An image with the different pixels in red over a faded copy of `actual`.
QImage differenceImage(const QImage& actual, const QImage& reference,
                       int channel_tolerance = kDefaultChannelTolerance);

/// A colour a render must show: at least `min_pixels` pixels within `hue_tolerance_deg` of the
/// colour's hue, with saturation and value at least kMinFeatureSaturation, kMinFeatureValue.
struct ColorExpectation {
  int red = 0;  // 0-255
  int green = 0;
  int blue = 0;
  long long min_pixels = 1;
  double hue_tolerance_deg = 12.0;
};

inline constexpr double kMinFeatureSaturation = 0.5;
inline constexpr double kMinFeatureValue = 0.25;

/// Parses "R,G,B:MIN_PIXELS[:HUE_TOLERANCE_DEG]", e.g. "220,0,220:300" or "242,38,38:400:15":
/// R, G, B in 0-255 with a hue (not a grey), MIN_PIXELS >= 1, the tolerance in (0, 90].
/// Throws rotlab::InputError naming the bad part.
ColorExpectation parseColorExpectation(const std::string& text);
/// "R,G,B:MIN_PIXELS:HUE_TOLERANCE_DEG", which parseColorExpectation() reads back.
std::string describe(const ColorExpectation& expectation);

/// The pixels of `image` within `hue_tolerance_deg` of `color`'s hue whose HSV saturation and
/// value are at least `min_saturation`, `min_value` (0-1).
long long countPixelsNearHue(const QImage& image, const QColor& color, double hue_tolerance_deg,
                             double min_saturation = kMinFeatureSaturation, double min_value = kMinFeatureValue);
/// countPixelsNearHue() for an expectation.
long long countPixels(const QImage& image, const ColorExpectation& expectation);

}  // namespace rotlab::ui
