#include "scenes/vtk_text_cache.hpp"

#include <vtkFreeTypeTools.h>

#include <vtk_freetype.h>
#include FT_FREETYPE_H
#include FT_MODULE_H

// The library made here is handed to VTK: both must be the same FreeType (Debian's VTK uses
// the system's; a VTK with its own, renamed copy would need that copy's functions instead).
#if !VTK_MODULE_USE_EXTERNAL_vtkfreetype
#error "rotlab needs a VTK built with the system FreeType"
#endif

#include <cstdlib>

namespace rotlab::ui::detail {
namespace {

void* clearedAlloc(FT_Memory, long size) { return std::calloc(1, static_cast<std::size_t>(size)); }
void releaseBlock(FT_Memory, void* block) { std::free(block); }
void* reallocBlock(FT_Memory, long, long new_size, void* block) {
  return std::realloc(block, static_cast<std::size_t>(new_size));
}

}  // namespace

void prepareVtkTextCache() {
  // Once: replacing the library after VTK made faces or its cache with it would free them
  // under VTK.
  static bool done = false;
  if (done) return;
  done = true;
  // As FT_Init_FreeType makes a library, with a clearing allocator. The memory record comes
  // from malloc: VTK ends the library with FT_Done_FreeType, which frees it.
  auto* memory = static_cast<FT_Memory>(std::malloc(sizeof(FT_MemoryRec_)));
  if (memory == nullptr) return;
  memory->user = nullptr;
  memory->alloc = clearedAlloc;
  memory->free = releaseBlock;
  memory->realloc = reallocBlock;
  FT_Library library = nullptr;
  if (FT_New_Library(memory, &library) != 0) {
    std::free(memory);
    return;
  }
  FT_Add_Default_Modules(library);
  FT_Set_Default_Properties(library);
  // VTK makes faces and its cache lazily, at the first text: its own library has made none
  // yet and is replaced, not leaked.
  FT_Library* vtk_library = vtkFreeTypeTools::GetInstance()->GetLibrary();
  if (vtk_library == nullptr) {
    FT_Done_FreeType(library);
    return;
  }
  if (*vtk_library != nullptr) FT_Done_FreeType(*vtk_library);
  *vtk_library = library;
}

}  // namespace rotlab::ui::detail
