// Which map points belong to which region (a plot box of a grid, or any polygon of a GeoJSON file; seed 000 3.3.3:
// each box, extended vertically, takes all z), and which lie on the ground between the regions around each: the
// ring the region's ground plane is fitted to. One membership for boxes and polygons, so both measure alike.
#pragma once
#include <cstdint>
#include <vector>

#include "common/scratch_array.h"
#include "cropcloud/geo.h"
#include "cropcloud/map.h"
#include "cropcloud/plot_grid.h"
#include "cropcloud/progress.h"

namespace cc::plots_detail {

// Point indices of every region, in ascending point order: values[start[k] .. start[k + 1]).
struct Members {
  detail::ScratchArray<uint32_t> values;
  std::vector<size_t> start;
  size_t size(size_t k) const { return start[k + 1] - start[k]; }
  const uint32_t* of(size_t k) const { return values.data() + start[k]; }
};

struct RegionMembers {
  Members inside;  // inside the region (edges included, to 1 um); a point may be in several overlapping regions
  Members ring;    // within ringM of the region's edges and inside no region (empty lists when ringM <= 0)
};

// Regions in the original frame. Each point is tested only against the regions whose bounding box, grown by the
// ring, reaches its bin; parts of the map run in parallel and are merged in point order, so the lists never depend
// on the thread count.
RegionMembers assignRegionMembers(const Map& map, const std::vector<Region>& regions, double ringM, unsigned threads,
                                  Progress& progress);

// The boxes of plot cells as regions (id, one ring of the four corners), in the cells' order: what measurePlots
// measures and plotLabels colours, built once so both see the same boxes.
std::vector<Region> plotRegions(const std::vector<PlotCell>& cells);

}  // namespace cc::plots_detail
