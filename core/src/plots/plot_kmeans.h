// The clustering step of the plot detection (seed 000 section 3.3.1): k-means in XY on the sampled canopy points.
// A narrow seam so the detection does not depend on which k-means implementation backs it.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "cropcloud/progress.h"

namespace cc::plots_detail {

// Labels 0..k-1 per point. plusPlus = k-means++ seeding, else k distinct points drawn uniformly (for tests that need
// a poor start). Deterministic for a seed.
std::vector<int> kmeansLabels(const std::vector<Eigen::Vector2d>& pts, int k, uint64_t seed, bool plusPlus,
                              int maxIterations, Progress& progress);

}  // namespace cc::plots_detail
