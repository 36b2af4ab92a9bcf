// Exact k-nearest-neighbour distances of every point of a selection, on a uniform 3D grid of cubic cells holding
// about k points each. The points are sorted by cell so that the 3 x 3 x 3 block around a cell is nine contiguous
// column ranges, scanned in place by a vectorised distance loop that skips the cells the query's ball cannot
// reach; a small sorting network orders what is kept. A query keeps every point within a radius that it grows
// until k are inside, starting from the previous query's k-th distance; once the radius passes the block's
// nearest outside face it searches every cell the ball touches instead: the answer is always exact. Used by the
// statistical outlier removal (seed 001).
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "cropcloud/map.h"
#include "cropcloud/progress.h"

namespace cc::detail {

// Point-weighted mean number of points per occupied cubic cell of side cellM (how many points share a typical
// point's cell), estimated on at most ~maxSamples evenly spaced points of idx. Indices must be valid.
double sampledOccupancy(const Map& map, const Indices& idx, double cellM, size_t maxSamples = 65536);

// Calls done(position, d2) for each position p of idx (0..idx.size()-1) with the k smallest squared 3D
// distances from point idx[p] to the other points of idx, ascending (d2.size() == k; k < idx.size()). Squared
// distances are computed in float as dx*dx + (dy*dy + dz*dz), as Eigen's squaredNorm does. Runs in parallel in
// fixed chunks: done must only write to slots of its own position. Throws Usage on bad indices or k, Input on NaN.
// scan: the distance loop; the answers are the same with either (tests check both).
enum class KnnScan {
  Widest,   // eight points at a time (AVX2) where the processor has it, else four (SSE2), else one
  FourWide  // never the eight-wide scan
};
void forEachKnn(const Map& map, const Indices& idx, int k, Progress& progress, const char* stage,
                const std::function<void(size_t position, const float* d2)>& done, KnnScan scan = KnnScan::Widest);

// Whether KnnScan::Widest takes the eight-wide scan on this processor and build.
bool knnEightWideScanAvailable();

// For each position p of idx, the mean of the square roots (in double) of the k smallest squared distances of
// forEachKnn, summed in ascending order: the statistical outlier removal's per-point statistic, without a call
// through std::function per point.
std::vector<double> meanKnnDistances(const Map& map, const Indices& idx, int k, Progress& progress,
                                     const char* stage, KnnScan scan = KnnScan::Widest);

}  // namespace cc::detail
