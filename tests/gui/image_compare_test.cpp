// The render checks of ui/src/image_compare.hpp on synthetic images: a 1-px line that the
// whole-image comparison cannot see (it changes far less than 1 % of the pixels) is found, or
// found missing, by the per-feature colour count; the count follows the hue whatever the
// brightness, ignores greys, dark pixels and other hues, and wraps around red; the
// --expect-color text is read back exactly and refused with a message when malformed.
#include "image_compare.hpp"

#include <rotlab/error.hpp>

#include <QColor>
#include <QImage>

#include <gtest/gtest.h>

#include <string>

namespace rotlab::ui {
namespace {

constexpr int kWidthPx = 480;
constexpr int kHeightPx = 360;
const QColor kBackground(40, 50, 70);  // the panes' dark blue-grey
const QColor kMagenta(220, 0, 220);    // kRotationAxisRgb in 8 bits

QImage background() {
  QImage image(kWidthPx, kHeightPx, QImage::Format_RGB32);
  image.fill(kBackground);
  return image;
}

/// `image` with a horizontal line one pixel thick, `length_px` long, in `color`.
QImage withLine(QImage image, const QColor& color, int length_px, int y = kHeightPx / 2) {
  for (int x = 0; x < length_px; ++x) image.setPixelColor(10 + x, y, color);
  return image;
}

TEST(ImageCompare, OnePixelLineIsBelowTheWholeImageThresholdButFoundByItsColour) {
  const QImage without = background();
  const QImage with = withLine(background(), kMagenta, 300);
  // The whole-image check cannot tell them apart: 300 of 172800 pixels is 0.17 %.
  const ImageDifference diff = compareImages(with, without);
  ASSERT_TRUE(diff.same_size);
  EXPECT_DOUBLE_EQ(diff.different_fraction, 300.0 / (kWidthPx * kHeightPx));
  EXPECT_LT(diff.different_fraction, kDefaultMaxDifferentFraction);
  // The feature check can: every pixel of the line counts, none of the background.
  const ColorExpectation axis = parseColorExpectation("220,0,220:200");
  EXPECT_EQ(countPixels(with, axis), 300);
  EXPECT_EQ(countPixels(without, axis), 0);
  EXPECT_GE(countPixels(with, axis), axis.min_pixels);
  EXPECT_LT(countPixels(without, axis), axis.min_pixels);
}

TEST(ImageCompare, ColourCountFollowsTheHueNotTheBrightness) {
  // A lit surface: the same hue darker (value 110/255 = 0.43) still counts.
  EXPECT_EQ(countPixelsNearHue(withLine(background(), QColor(110, 0, 110), 50), kMagenta, 12.0), 50);
  // Too dark (value 40/255 < 0.25), a grey, a faint tint (saturation 0.2), another hue: not.
  EXPECT_EQ(countPixelsNearHue(withLine(background(), QColor(40, 0, 40), 50), kMagenta, 12.0), 0);
  EXPECT_EQ(countPixelsNearHue(withLine(background(), QColor(128, 128, 128), 50), kMagenta, 12.0), 0);
  EXPECT_EQ(countPixelsNearHue(withLine(background(), QColor(200, 160, 200), 50), kMagenta, 12.0), 0);
  EXPECT_EQ(countPixelsNearHue(withLine(background(), QColor(255, 128, 0), 50), kMagenta, 12.0), 0);
  // Hue is an angle: (240, 30, 60) has hue 351.4 deg, 8.6 deg from red's 0 deg.
  const QColor near_red(240, 30, 60);
  ASSERT_NEAR(near_red.hsvHueF() * 360.0, 360.0 - 60.0 * 30.0 / 210.0, 0.5);
  EXPECT_EQ(countPixelsNearHue(withLine(background(), near_red, 70), QColor(242, 38, 38), 12.0), 70);
  EXPECT_EQ(countPixelsNearHue(withLine(background(), near_red, 70), QColor(242, 38, 38), 8.0), 0);
  // Two features of different hues are counted apart.
  const QImage both = withLine(withLine(background(), kMagenta, 40, 10), QColor(38, 217, 242), 60, 20);
  EXPECT_EQ(countPixelsNearHue(both, kMagenta, 12.0), 40);
  EXPECT_EQ(countPixelsNearHue(both, QColor(38, 217, 242), 12.0), 60);
}

TEST(ImageCompare, ColourExpectationTextIsReadBackExactly) {
  const ColorExpectation plain = parseColorExpectation("220,0,220:300");
  EXPECT_EQ(plain.red, 220);
  EXPECT_EQ(plain.green, 0);
  EXPECT_EQ(plain.blue, 220);
  EXPECT_EQ(plain.min_pixels, 300);
  EXPECT_DOUBLE_EQ(plain.hue_tolerance_deg, 12.0);
  const ColorExpectation wide = parseColorExpectation("242,38,38:400:15.5");
  EXPECT_DOUBLE_EQ(wide.hue_tolerance_deg, 15.5);
  EXPECT_EQ(describe(wide), "242,38,38:400:15.5");
  const ColorExpectation again = parseColorExpectation(describe(wide));
  EXPECT_EQ(again.red, 242);
  EXPECT_EQ(again.min_pixels, 400);
  EXPECT_DOUBLE_EQ(again.hue_tolerance_deg, 15.5);
}

TEST(ImageCompare, MalformedColourExpectationsAreRefusedWithTheReason) {
  const std::pair<const char*, const char*> cases[] = {
      {"220,0,220", "MIN_PIXELS"},          {"220,0,220:5:1:2", "MIN_PIXELS"},
      {"220,0:5", "three numbers"},         {"300,0,0:5", "'300'"},
      {"a,0,0:5", "'a'"},                   {"128,128,128:5", "grey"},
      {"220,0,220:0", "'0'"},               {"220,0,220:-4", "'-4'"},
      {"220,0,220:many", "'many'"},         {"220,0,220:5:0", "tolerance"},
      {"220,0,220:5:120", "tolerance"},     {"220,0,220:5:nan", "tolerance"},
  };
  for (const auto& [text, reason] : cases) {
    try {
      parseColorExpectation(text);
      ADD_FAILURE() << text << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << text << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << "the message names the text: " << e.what();
    }
  }
}

}  // namespace
}  // namespace rotlab::ui
