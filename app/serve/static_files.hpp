#pragma once
// The pages of `rotlab serve` (web/), compiled into the binary by embed_files.cmake.

#include <cstddef>
#include <string_view>

namespace rotlab::serve {

struct EmbeddedFile {
  std::string_view name;   // relative to web/, e.g. "index.html", "vendor/three.module.js"
  std::string_view bytes;
};
extern const EmbeddedFile kEmbeddedFiles[];  // generated; kEmbeddedFileCount entries
extern const std::size_t kEmbeddedFileCount;

/// The file of that exact name, or nullptr (no path is resolved: "../x" is simply not a name).
const EmbeddedFile* findEmbeddedFile(std::string_view name);

/// The Content-Type of a name by its extension ("application/octet-stream" when unknown).
std::string_view contentTypeOf(std::string_view name);

}  // namespace rotlab::serve
