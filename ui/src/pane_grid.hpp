#pragma once
// The one arrangement of several panes, used by `--render --pane all` and File > Export
// (renderScenes), by the lesson export's picture and by the lesson layout's docks:
//   1: the whole area; 2: stacked; 3: one on top, two below; 4: 2 x 2; 5-6: 3 x 2
// (the panes in the order given, row by row from the top).

#include <vector>

namespace rotlab::ui {

struct PaneGridCell {
  int row = 0;          // from the top
  int column = 0;       // from the left
  int column_span = 1;  // columns the cell covers
};

struct PaneGrid {
  int rows = 0;
  int columns = 0;
  std::vector<PaneGridCell> cells;  // one per pane, in order
};

/// The grid for `count` panes (0 gives an empty grid; more than 6 are cut to 6).
PaneGrid paneGrid(int count);

}  // namespace rotlab::ui
