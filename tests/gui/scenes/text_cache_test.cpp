// VTK's glyph cache keeps the glyphs it has rasterized once prepareVtkTextCache() has given VTK
// its FreeType library, even when the cache manager is allocated from memory that held other
// data (FreeType 2.12 does not clear it; see scenes/vtk_text_cache.hpp). Its own program: the
// FreeType library and cache are process-wide and must not have been used before the test.
//
// The glyph loads are counted by defining FT_Load_Glyph here: the program's definition comes
// first in the dynamic symbol lookup, also for libfreetype's own calls through its PLT, and it
// forwards to FreeType's.

#include "scenes/vtk_text_cache.hpp"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkStdString.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>

#include <ft2build.h>
#include FT_FREETYPE_H

#include <dlfcn.h>
#include <malloc.h>

#include <atomic>
#include <cstdlib>

#include <gtest/gtest.h>

namespace {
std::atomic<long> g_glyph_loads{0};
}  // namespace

extern "C" FT_Error FT_Load_Glyph(FT_Face face, FT_UInt glyph_index, FT_Int32 load_flags) {
  using Load = FT_Error (*)(FT_Face, FT_UInt, FT_Int32);
  static const auto freetype_load = reinterpret_cast<Load>(dlsym(RTLD_NEXT, "FT_Load_Glyph"));
  ++g_glyph_loads;
  return freetype_load(face, glyph_index, load_flags);
}

namespace {

// Every block malloc hands out is filled with a non-zero byte (glibc's M_PERTURB; calloc
// still clears), as a heap that has been used for a while holds old data. (AddressSanitizer
// fills new blocks with 0xbe by itself.)
void soilTheHeap() { mallopt(M_PERTURB, 0xA5); }

TEST(VtkTextCache, GlyphsAreRasterizedOnceThoughTheHeapHeldOldData) {
  soilTheHeap();
  rotlab::ui::detail::prepareVtkTextCache();
  vtkTextRenderer* text = vtkTextRenderer::GetInstance();
  ASSERT_NE(text, nullptr);
  vtkNew<vtkTextProperty> caption;
  caption->SetFontSize(18);
  caption->SetBold(true);
  caption->SetShadow(true);
  const vtkStdString string("q = (0.7071, 0, 0, 0.7071)\nalpha 90.0 deg");
  int box[4] = {0, 0, 0, 0};
  ASSERT_TRUE(text->GetBoundingBox(caption, string, box, 96));
  const long first = g_glyph_loads.load();
  // The counter sees FreeType's loads at all (else the test below would prove nothing).
  ASSERT_GT(first, 10);
  vtkNew<vtkImageData> image;
  int size[2] = {0, 0};
  for (int i = 0; i < 20; ++i) {
    ASSERT_TRUE(text->GetBoundingBox(caption, string, box, 96));
    ASSERT_TRUE(text->RenderString(caption, string, image, size, 96));
  }
  EXPECT_EQ(g_glyph_loads.load(), first) << "glyphs loaded again: the cache did not keep them";
  EXPECT_GT(size[0], box[1] - box[0] - 1);  // the text was rendered whole
}

}  // namespace
