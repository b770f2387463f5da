#pragma once
// VTK keeps the glyphs it rasterizes for texts in FreeType's cache (FTC). FreeType 2.12
// (Debian 12) allocates the cache manager without clearing it and never sets its running
// weight, so when that memory held other data the manager starts out "full" and evicts every
// glyph at once: each label and caption is then loaded and rasterized again from the font's
// outlines at every frame and at every size measurement. Giving VTK a FreeType library whose
// allocator hands out cleared memory makes the weight start at 0, and the cache keeps the
// glyphs. (Later FreeType releases set the weight to 0 themselves; with one, this is moot.)

namespace rotlab::ui::detail {

/// Call once, before the first text is measured or drawn (VtkOpenGLWidget::prepareProcess).
/// Leaves VTK's library as it is when a library cannot be made.
void prepareVtkTextCache();

}  // namespace rotlab::ui::detail
