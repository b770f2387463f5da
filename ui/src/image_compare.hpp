#pragma once
// Comparing a render with a reference image (the image tests and `rotlab-gui --render
// --reference`). A pixel counts as different when one of its R, G, B channels differs by more
// than `channel_tolerance` (0-255); the images match when the fraction of different pixels is
// at most `max_different_fraction`. The default (tolerance 40, at most 1 % of the pixels)
// absorbs anti-aliasing and rounding differences between Mesa versions on edges and text,
// while a moved aircraft or a missing trace changes far more than 1 % of a pane.

#include <QImage>
#include <QString>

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

}  // namespace rotlab::ui
