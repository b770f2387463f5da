#pragma once
// The monospace face of matrices and code in rich text (labels, QTextDocument, the handout):
// DejaVu Sans Mono, which every Debian system with fontconfig has, else the system's
// monospace. The panels' layouts are measured with its metrics; whatever face "monospace"
// happens to name on a machine (Noto Sans Mono comes with ImageMagick) may be taller.

namespace rotlab::ui {

/// A CSS declaration without quotes (it goes into single- and double-quoted style attributes)
/// and without a trailing semicolon.
inline constexpr const char* kMonospaceCss = "font-family:DejaVu Sans Mono,monospace";

}  // namespace rotlab::ui
