// Heights of many regions over one map (seed 000's per-plot table): one pass over the points through a region
// raster, each member's height computed once and grouped by region, then each region's statistics in place.
#include <atomic>
#include <limits>

#include "cropcloud/error.h"
#include "cropcloud/heights.h"
#include "cropcloud/parallel.h"
#include "geo/region_raster.h"
#include "heights/height_stats.h"

namespace cc {

std::vector<HeightStats> regionsHeights(const Map& map, const std::vector<Region>& regionsOriginal,
                                        const GroundModel& g, const HeightStatsParams& params, Progress& progress) {
  detail::checkHeightParams(params);
  const detail::RegionRaster raster(regionsOriginal, map.offset);
  const bool plane = g.kind == GroundModel::Kind::Plane;
  // GroundModel::heightOf's own expressions, the plane's inlined: the same operations give the same floats.
  auto heightOf = [&](size_t i) {
    const Eigen::Vector3f& p = map.points[i];
    return plane ? float(g.normal.dot(p.cast<double>()) + g.d) : float(double(p.z()) - g.groundZAt(p.x(), p.y()));
  };
  const detail::GroupedMembers<float> heights =
      detail::collectMembers<float>(raster, map, params.threads, progress, "heights in regions", 0.8, heightOf);

  const size_t regions = raster.regionCount();
  std::vector<HeightStats> stats(regions);
  const ChunkRun run{params.threads, &progress, "heights in regions", 0.8, 1.0};
  parallelChunks(regions, 1, run, [&](unsigned, size_t r, size_t, const std::atomic<bool>&) {
    const size_t count = heights.start[r + 1] - heights.start[r];
    if (count == 0) {
      HeightStats& s = stats[r];
      s.maxM = s.meanM = s.minM = std::numeric_limits<double>::quiet_NaN();
      s.percentiles = params.percentiles;
      s.valuesM.assign(params.percentiles.size(), std::numeric_limits<double>::quiet_NaN());
      return;
    }
    stats[r] = detail::heightStatsOfSpan(heights.values.data() + heights.start[r], count, params);
  });
  return stats;
}

}  // namespace cc
