#pragma once
// The lecture-hall theme ("Presenting"): large type and high contrast, readable from
// the back of a 200-seat hall. Light text on a near-black background (contrast about 17:1),
// one accent colour for titles, a second for the `try:` box. Sizes are pixels at a 1080 px
// tall screen and scale with `scale` (screen height / 1080).

#include <QColor>
#include <QString>

class QWidget;

namespace rotlab::ui::lesson_theme {

inline const QColor kBackground{0x0b, 0x0f, 0x14};
inline const QColor kText{0xf2, 0xf2, 0xf2};
inline const QColor kDim{0xb8, 0xc0, 0xc8};       // secondary text (counter, lesson title): 10:1
inline const QColor kTitle{0xff, 0xd5, 0x4f};     // step titles
inline const QColor kTry{0x4f, 0xc3, 0xf7};       // the `try:` box frame and label
inline const QColor kGood{0x81, 0xe6, 0x7a};      // "a rotation"
inline const QColor kBad{0xff, 0x8a, 0x65};       // "not a rotation"

/// Pixel sizes at scale 1.
inline constexpr int kCounterPx = 26;
inline constexpr int kTitlePx = 48;
inline constexpr int kBodyPx = 32;
inline constexpr int kBoxPx = 30;
inline constexpr int kEditorPx = 20;

/// The smallest body size the lesson view shrinks a long step to, at scale 1 (2 % of the
/// screen height: still legible from the back of a hall, but a step that needs it is too long).
inline constexpr int kMinBodyPx = 21;

/// The panes' render-window DPI in lesson mode: 72 * 1.3 / 0.6, so that a scene's smallest
/// text factor (60 % of its size) comes out at 130 % of the explorer's size in pixels.
inline constexpr int kPaneTextDpi = 156;

/// The main window's style in lesson mode: dark docks and editors with larger type, thick
/// slider handles, dock titles in the accent colour. Applied to the window, undone on leave.
QString windowStyleSheet(double scale);

/// "#rrggbb".
QString css(const QColor& color);

}  // namespace rotlab::ui::lesson_theme
