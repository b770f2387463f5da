#pragma once
// Hidden-surface removal for a painter's list: a primitive that opaque polygons drawn after it
// cover wholly paints nothing that shows, so it is left out (the far side of a tube, what lies
// behind the aircraft, the pieces the BSP cut behind a ring). The test is conservative, on a
// grid of quarter pixels: a grid cell counts as covered only when it lies wholly inside one
// convex opaque polygon, and a primitive is tested on every cell within half a pixel of it (its
// antialiased edge and outline included), so nothing that could show at any zoom is dropped.

#include "vector/vector_picture.hpp"

#include <cstddef>
#include <vector>

namespace rotlab::ui {

/// Removes from primitives[begin, end()) (back to front, in pixels of a width x height
/// picture) every polygon and line that later opaque polygons hide wholly. Texts stay.
void dropHiddenPrimitives(std::vector<VectorPrimitive>& primitives, std::size_t begin, int width, int height);

}  // namespace rotlab::ui
