#include "pane_grid.hpp"

#include <algorithm>

namespace rotlab::ui {

PaneGrid paneGrid(int count) {
  PaneGrid grid;
  count = std::clamp(count, 0, 6);
  if (count == 0) return grid;
  if (count == 3) {
    grid.rows = 2;
    grid.columns = 2;
    grid.cells = {{0, 0, 2}, {1, 0, 1}, {1, 1, 1}};
    return grid;
  }
  grid.columns = count == 1 || count == 2 ? 1 : count == 4 ? 2 : 3;
  grid.rows = (count + grid.columns - 1) / grid.columns;
  for (int i = 0; i < count; ++i) grid.cells.push_back({i / grid.columns, i % grid.columns, 1});
  return grid;
}

}  // namespace rotlab::ui
