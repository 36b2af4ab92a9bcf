// Heights of a region: count, max, mean and percentiles of the heights above ground of a set of points (seed 000:
// the 99th percentile of raw points estimated plot height best, 5.36 %; seed 001: plant height
// h = Zmax - Zground - h_pot for potted plants).
//
// Percentile definition: linear interpolation between order statistics, Hyndman & Fan type 7 (R's default,
// numpy's 'linear'): for sorted values x[0..n-1] and p in [0, 100], position h = (n - 1) * p / 100,
// value = x[floor(h)] + (h - floor(h)) * (x[floor(h) + 1] - x[floor(h)]). So p = 0 is the minimum, p = 100 the
// maximum, and n = 1 gives that value for every p. Computed by selection, never a full sort: one histogram pass
// over [min, max] finds the buckets holding the needed order statistics, nth_element within those; O(n).
#pragma once
#include <string>
#include <vector>

#include "cropcloud/geo.h"
#include "cropcloud/ground.h"
#include "cropcloud/map.h"
#include "cropcloud/progress.h"

namespace cc {

struct HeightStatsParams {
  std::vector<double> percentiles = {50, 75, 90, 95, 97.5, 99, 99.5};  // seed 000's reported set, in [0, 100]
  double potHeightM = 0;  // subtracted from every height (seed 001: known pot height); 0 = none
  unsigned threads = 0;   // regionsHeights: threads to use, 0 = every core (results never depend on it)
};

struct HeightStats {
  size_t count = 0;
  double maxM = 0, meanM = 0, minM = 0;
  std::vector<double> percentiles;  // the requested p, in the order given
  std::vector<double> valuesM;      // height at each requested percentile, same order
};

// Heights above g of the points idx, minus potHeightM. Throws Usage on an empty selection, on percentiles outside
// [0, 100] or non-finite, and Processing when a height is not finite.
HeightStats regionHeights(const Map& map, const Indices& idx, const GroundModel& g,
                          const HeightStatsParams& params = {}, Progress& progress = noProgress());

// Heights above g of the points of every region (original frame; membership as pointsInRegions decides) in one
// pass over the map: each point's height is computed once and collected per region, then each region's
// statistics as regionHeights gives for its points in ascending index order. One HeightStats per region, in order;
// a region holding no point gets count 0 and NaN statistics (the percentiles still listed). Parallel over parts of
// the map and then over regions (params.threads); the result does not depend on the thread count. Throws as
// regionHeights and as pointsInRegions for bad polygons.
std::vector<HeightStats> regionsHeights(const Map& map, const std::vector<Region>& regionsOriginal,
                                        const GroundModel& g, const HeightStatsParams& params = {},
                                        Progress& progress = noProgress());

// The same statistics on given values (reordered in place). Throws Usage when values is empty.
HeightStats heightStatsOfValues(std::vector<float>& values, const HeightStatsParams& params = {});

// Type-7 percentiles of values (reordered in place), one per p, in the order given. Throws Usage as above.
std::vector<double> percentilesLinear(std::vector<float>& values, const std::vector<double>& p);

// Column name of a percentile: 50 -> "h_p50", 97.5 -> "h_p97_5".
std::string percentileColumnName(double p);

// Indices of the points of idx inside a region (original-frame polygons; see also XYGridIndex for many regions).
Indices regionIndices(const Map& map, const Indices& idx, const Region& region);

}  // namespace cc
