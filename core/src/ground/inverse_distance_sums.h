// Seed 003's weighted sums J_q = sum over the points i within radius R of q (3D, i != q) of w_i / max(d_qi, dMin),
// for every point q of a selection, with the work per point bounded whatever the density and the radius (a seedling
// at 0.1 mm detail holds all of its 340,000 points within 150 mm of each other: the all-pairs sum took 295 s).
//
// A dual-tree Barnes-Hut walk over an octree of the points (Morton order). As a source a node keeps its total weight
// W, weight centroid c and radius rho (c to its box's farthest corner); as a query, its box centre and half
// diagonal r. A (query Q, source S) pair is settled as a whole when
//  - no point of S is within R of Q: nothing;
//  - every pair is within dMin: W / dMin to each point of Q (less its own term);
//  - r_Q + rho_S < theta D (D from Q's centre to c_S) and S lies inside every point's sphere: W / |q - c_S|,
//    expanded about Q's centre to first order (value and gradient; the weight centroid cancels S's own first-order
//    term), handed down the tree to the points at the end;
//  - as above but S cut by the sphere and r_Q + rho_S <= R / 32: the same when c_S is within R of Q's centre,
//    else nothing (the sphere's edge blurred by at most R / 32);
// otherwise the larger node is split. A leaf Q that cannot be split walks S point by point with the same rules
// (r_Q = 0); leaves are summed exactly, in the all-pairs float arithmetic. Leaves hold at most 16 points and are at
// most R / 16 wide (scattered outliers get their own); nodes narrower than dMin theta / (1 + theta) / sqrt 3 are
// leaves whatever they hold, and the rules always settle those as wholes, so no query scans more than 16 points of
// a leaf (on maps wider than 2^21 such widths, ~600 m at R = 150 mm, the deepest leaves may hold more).
// Accuracy at theta = 0.5, against the all-pairs sums on a 340,000-point seedling (1,505 points): median relative
// error 0.2-0.5 %, 99th percentile 0.8-1.5 %, except where the sum comes mostly from the sphere's edge (R = 50 mm:
// 99th percentile 11 %, points far below the soil cut); no soil label changed (tests/core/test_ground_sums.cpp).
// Every query subtree is walked alone in a fixed order: results do not depend on the thread count.
#pragma once
#include <vector>

#include "cropcloud/map.h"
#include "cropcloud/progress.h"

namespace cc::detail {

struct InverseDistanceSumParams {
  double radiusM = 0.15;   // R
  double floorM = 0.0015;  // dMin: distances below it count as it (coincident points)
  double theta = 0.5;      // opening angle ((r + rho) / D) below which a pair is settled as masses
};

// J per position of idx; weight[p] belongs to point idx[p] (>= 0, finite). Throws Input on a NaN coordinate,
// Cancelled through progress (checked between 16 batches, reported from `from` to `to`).
std::vector<double> inverseDistanceSums(const Map& map, const Indices& idx, const std::vector<float>& weight,
                                        const InverseDistanceSumParams& params, Progress& progress, const char* stage,
                                        double from = 0, double to = 1);

}  // namespace cc::detail
