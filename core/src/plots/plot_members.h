// Which map points belong to which plot box of a grid (seed 000 3.3.3: each box, extended vertically, takes all z),
// and which lie on the ground between plots around each box: the alley ring the plot's ground plane is fitted to.
#pragma once
#include <cstdint>
#include <vector>

#include "common/scratch_array.h"
#include "cropcloud/map.h"
#include "cropcloud/plot_grid.h"
#include "cropcloud/progress.h"

namespace cc::plots_detail {

// Point indices of every cell (row-major index), in ascending point order: values[start[k] .. start[k + 1]).
struct Members {
  detail::ScratchArray<uint32_t> values;
  std::vector<size_t> start;
  size_t size(size_t k) const { return start[k + 1] - start[k]; }
  const uint32_t* of(size_t k) const { return values.data() + start[k]; }
};

struct PlotMembers {
  Members box;   // inside the cell's box; a point may be in several boxes when boxes overlap
  Members ring;  // within ringM of the cell's box and inside no enabled box (empty lists when ringM <= 0)
};

// grid normalised. Each point is tested only against the boxes that reach its pitch bin; parts of the map run in
// parallel and are merged in point order, so the lists never depend on the thread count.
PlotMembers assignPlotMembers(const Map& map, const PlotGrid& grid, double ringM, unsigned threads,
                              Progress& progress);

}  // namespace cc::plots_detail
