// Clustering points into plants and plots: Euclidean clusters (seed 001 single plants, seed 003 at 75 mm, seed 004
// maize with min size 5), k-means with k given (seed 000: k = plot count; seed 001: K touching plants), splitting
// clusters that span several nominal planting positions along a row (seed 003), centroids as plant positions
// (seed 004). All results are deterministic and independent of the thread count.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

#include "cropcloud/map.h"
#include "cropcloud/progress.h"

namespace cc {

struct EuclideanClusterParams {
  double toleranceM = 0.075;  // seed 003: a gap of 75 mm or more starts a new cluster (seed 004: 0.02-0.05)
  size_t minPoints = 5;       // seed 004: min cluster size 5; smaller clusters are dropped as noise
  size_t maxPoints = 0;       // seed 004 used 1000 at its density; 0 = no upper bound. Larger clusters dropped
};

struct ClusterSet {
  std::vector<Indices> clusters;  // map indices; clusters ordered by their first point in the selection's order
  size_t droppedSmall = 0, droppedLarge = 0;  // clusters rejected by minPoints / maxPoints
  size_t droppedPoints = 0;                   // points in rejected clusters
};

// Single-linkage clusters of idx: two points are linked when their 3D distance is <= toleranceM. Union-find over
// a sorted grid: dense selections join whole cubic cells of side toleranceM / sqrt(3), sparse ones compare points
// in XY columns of side toleranceM sorted by z; near O(n) either way.
// Throws Usage on toleranceM <= 0 (or not finite), empty idx, maxPoints != 0 && maxPoints < minPoints; Input on
// a NaN or infinite coordinate.
ClusterSet euclideanClusters(const Map& map, const Indices& idx, const EuclideanClusterParams& params = {},
                             Progress& progress = noProgress());

struct KMeansParams {
  int k = 0;                   // number of clusters (seed 000: the plot count; seed 001: K = 4 touching plants)
  bool useZ = false;           // false: cluster on (x, y) (plots, plants seen from above); true: (x, y, z)
  int maxIterations = 100;     // Lloyd iterations at most
  double toleranceM = 1e-3;    // stop when no centre moves more than this (metres): 1 mm is below any plot/plant need
  // ... or when the summed squared centre moves fall below this times the data's mean per-dimension variance
  // (scikit-learn's default rule and value): adjacent plots otherwise keep centres sliding for hundreds of rounds
  double relativeTolerance = 1e-4;
  uint64_t seed = 1;           // k-means++ seeding is random but reproducible for a seed
  size_t seedingSample = 50000;  // k-means++ runs on at most this many points (a deterministic sample)
};

struct KMeansResult {
  std::vector<Eigen::Vector3d> centres;  // local frame; z is the mean z of the members even when useZ is false
  std::vector<int> labels;               // per point of idx (same order): cluster 0..k-1
  std::vector<size_t> sizes;             // members per cluster
  int iterations = 0;
  bool converged = false;
  double inertia = 0;  // sum of squared distances to the assigned centre (in the clustered dimensions)
};

// Greedy k-means++ seeding (2 + ln k candidates per step), then exact Lloyd iterations accelerated with Hamerly-style
// bounds (the same result as plain Lloyd, far fewer distance computations). An emptied cluster is re-seeded at the
// point farthest from its centre. Throws Input on a NaN or infinite coordinate.
// Throws Usage on k <= 0, k > idx.size(), empty idx, maxIterations < 1, toleranceM < 0, relativeTolerance < 0.
KMeansResult kMeans(const Map& map, const Indices& idx, const KMeansParams& params,
                    Progress& progress = noProgress());

// Splits one cluster of touching plants into k parts with k-means in XY (seed 001: K given by the user).
std::vector<Indices> splitWithKMeans(const Map& map, const Indices& cluster, int k, uint64_t seed = 1);

struct PlantingSplitParams {
  Eigen::Vector2d rowDirection = Eigen::Vector2d::UnitX();  // along the row (normalised inside), local frame
  double plantingDistanceM = 0.40;  // seed 003: nominal in-row planting distance (cabbage ~0.4 m)
  // Nominal positions are phaseM + k * plantingDistanceM along rowDirection (from the local origin). NaN: the
  // phase is estimated as the circular mean of the points' along-row coordinates modulo the distance.
  double phaseM = std::numeric_limits<double>::quiet_NaN();
  size_t minPiecePoints = 5;  // a piece smaller than this joins its neighbour piece instead of becoming a plant
};

// Seed 003: clusters spanning two or more nominal planting positions are cut at the boundaries half-way between
// positions; other clusters pass unchanged. Throws Usage on plantingDistanceM <= 0 or a zero direction.
std::vector<Indices> splitByPlantingDistance(const Map& map, const std::vector<Indices>& clusters,
                                             const PlantingSplitParams& params);

// Principal direction of the XY spread of idx (unit, x >= 0): the row direction of a row of plants.
Eigen::Vector2d principalDirectionXY(const Map& map, const Indices& idx);

struct StemPeakParams {
  double plantingDistanceM = 0.15;  // seed 004: maize sown ~0.15 m apart in the row (seed 003 cabbage: ~0.4 m)
  double cellM = 0.01;              // XY raster cell; seed 004's scan lines are ~1 cm apart
  double coreRadiusM = 0.02;        // stem + rolled whorl stand within ~1.5 cm of the stem (seed 004's maize)
  double suppressFraction = 0.5;    // peaks closer than this fraction of the planting distance are one plant
  double minSupportFraction = 0.6;  // below this fraction of the 90th-percentile peak support a peak is a leaf
  size_t minPoints = 5;             // seed 004: min cluster size 5; a peak needs this many core points
};

struct StemPeaks {
  std::vector<Eigen::Vector3d> positions;  // per plant: XY centroid of its core points, mean z; original frame
  std::vector<Indices> members;            // canopy points within half a planting distance, nearest peak wins
  std::vector<size_t> support;             // core points (within coreRadiusM of the peak cell)
  size_t rejectedWeak = 0;                 // peaks dropped by minSupportFraction or left without members
};

// Row-crop plant positions from canopy points (seeds 003/004): stems and whorls pile many points onto a few
// centimetres of XY while leaves spread thinly, so plants are the local maxima of the XY point density (counted
// within coreRadiusM), suppressed within suppressFraction * plantingDistanceM. Leaves split off by Euclidean
// clustering and neighbours it merges do not matter here. Needs no row direction. Deterministic.
// Throws Usage on non-positive or non-finite distances, suppressFraction outside (0, 1], empty idx.
StemPeaks detectStemPeaks(const Map& map, const Indices& idx, const StemPeakParams& params = {},
                          Progress& progress = noProgress());

// 3D centroid of each cluster in the original frame (seed 004: cluster centroid = plant position).
std::vector<Eigen::Vector3d> clusterCentroids(const Map& map, const std::vector<Indices>& clusters);

// ---- numbering plants along the rows (seeds 003 and 004 count plants along the row, row after row) ------------
struct PlantOrderParams {
  // Along-row direction (any length); zero = estimated: the mean axis of the offsets from each plant to its nearest
  // neighbour, since plants of a row stand closer than rows do (seed 003: 0.4 vs 0.75 m, seed 004: 0.15 vs
  // 0.75 m, seed 001's strips of pots), or the principal axis of the positions when those offsets disagree; then
  // the pooled axis of the rows that direction finds (each row about its own mean), and the rows found again.
  Eigen::Vector2d rowDirection = Eigen::Vector2d::Zero();
  // Plants whose across-row coordinates lie closer than this (single linkage) share a row; 0 = half the median
  // nearest-neighbour distance (well above a row's across scatter, well below its distance to the next row).
  double rowToleranceM = 0;
};
struct PlantOrder {
  std::vector<size_t> order;  // order[k]: the input position that gets plant number k + 1
  std::vector<int> row;       // per plant number: 1-based row, rows in increasing across-row coordinate
  Eigen::Vector2d rowDirection = Eigen::Vector2d::UnitX();  // unit, x > 0 (or x = 0 and y > 0): numbers grow this way
};
// Rows of plants across rowDirection (across = rowDirection turned 90 degrees counter-clockwise), each numbered
// along rowDirection; ties by across coordinate, then input order. Deterministic for the same positions.
// Throws Usage on a non-finite direction or a negative tolerance, Processing on a non-finite position.
PlantOrder plantsAlongRows(const std::vector<Eigen::Vector2d>& positions, const PlantOrderParams& params = {});

}  // namespace cc
