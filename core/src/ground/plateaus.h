// Raised plateaus of the local ground model's lowest surface: objects too wide for the opening's largest window.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "ground/dtm_grid.h"

namespace cc::detail {

// Flags (object[c] = 1) every cell of each raised plateau of zmin (the lowest point per cell, NaN where a cell is
// empty) and returns how many cells were newly flagged. Cells are joined into regions across 4-neighbour edges
// that rise by at most step; an edge between two regions is then a step up or down. A region is raised when it
// has cells not yet flagged, is not the largest region (the terrain the map is mostly of), at most a quarter of
// its step edges lead up to higher cells (below <= above / 3), and it has at least half as many step edges down
// to lower cells as edges on the map's border (a region cut by the border is judged on what it shows). Nothing is
// flagged when the raised regions would cover a third of the non-empty cells or more (raised beds, terraces:
// the raised level is the terrain). Cells already flagged (object) join regions too, so a roof whose corners the
// opening cut off is still one region. Empty cells are neither joined nor counted. Deterministic: one pass in
// cell order.
size_t flagRaisedPlateaus(const Raster& zmin, std::vector<uint8_t>& object, double step);

}  // namespace cc::detail
