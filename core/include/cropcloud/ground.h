// Ground models and height above ground. A GroundModel is a value: either a plane (RANSAC + least-squares refit
// as in seed 000, a user's z-ref as in seed 002, the pasture perimeter plane) or a grid terrain model (local
// ground for uneven fields, the future work of seeds 000 and 004). All coordinates are the map's local frame.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "cropcloud/map.h"
#include "cropcloud/progress.h"

namespace cc {

struct GroundModel {
  enum class Kind { Plane, Grid };
  Kind kind = Kind::Plane;
  std::string method;  // "ransac-plane", "zref", "perimeter", "weighted-sum", "local"

  // Plane: n.p + d = 0 with |n| = 1 and n.z > 0; height = signed distance n.p + d.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double d = 0;

  // Grid: ground z at node (i, j) = z[j * nx + i], node position (x0 + i * cell, y0 + j * cell);
  // heights are z - bilinear ground z (clamped to the grid's edge outside it).
  double x0 = 0, y0 = 0, cellM = 1;
  int nx = 0, ny = 0;
  std::vector<float> gridZ;

  std::vector<uint8_t> isGround;  // per point of the map the model was fitted on (1 = ground); may be empty
  size_t groundPoints = 0;
  double residualRms = 0;  // RMS of ground points' heights, metres

  double groundZAt(double x, double y) const;         // ground elevation under (x, y)
  double heightOf(const Eigen::Vector3f& p) const;    // height above ground (signed)
};

// ---- ransac-plane (seeds 000, 001, 004) ------------------------------------------------------------------
struct RansacPlaneParams {
  double distanceThresholdM = 0.05;  // inlier distance; seed 004 Table II used 0.03-0.06 m
  int iterations = 1000;             // hypotheses (seed 001: "the probability ... increases with iterations")
  uint64_t seed = 1;                 // randomness is explicit: the same seed gives the same plane
  size_t scoringSample = 200000;     // hypotheses are scored on a random subset this large, the best rescored on all
};
// RANSAC plane, then the least-squares refit of seed 000 (centroid + smallest eigenvector of the inliers'
// covariance), inliers re-selected against the refitted plane. Normal faces +z. isGround = final inliers.
GroundModel fitRansacPlane(const Map& map, const Indices& idx, const RansacPlaneParams& params = {},
                           Progress& progress = noProgress());

// ---- zref (seed 002) ------------------------------------------------------------------------------------
// The user's z-ref from picked points (local frame): 3 or more -> least-squares plane (centroid + smallest
// eigenvector); 1 or 2 -> the horizontal plane through their mean z. Collinear picks (3+) throw Processing.
// isGround marks the points of idx within groundToleranceM of the plane.
GroundModel groundFromPicks(const Map& map, const Indices& idx, const std::vector<Eigen::Vector3d>& picks,
                            double groundToleranceM = 0.05);
// A level z-ref: the horizontal plane z = zLocal.
GroundModel groundFromLevel(const Map& map, const Indices& idx, double zLocal, double groundToleranceM = 0.05);

// ---- perimeter (seed 000's pasture) ---------------------------------------------------------------------
struct PerimeterParams {
  std::vector<Eigen::Vector2d> polygon;  // the sward outline in the map's LOCAL frame (subtract map.offset)
  double bandM = 1.5;                    // band width outside the polygon (seed 000: the mowed perimeter)
  double groundToleranceM = 0.05;        // isGround: band points within this of the plane
};
// Least-squares plane through the points of idx within bandM outside the polygon (the mowed perimeter).
GroundModel fitPerimeterPlane(const Map& map, const Indices& idx, const PerimeterParams& params,
                              Progress& progress = noProgress());

// ---- weighted-sum (seed 003) ----------------------------------------------------------------------------
struct WeightedSumParams {
  double radiusM = 0.15;          // neighbourhood radius (seed 003: 150 mm)
  double lowPercentile = 5;       // the sorted J curve's line L passes through these two percentiles (seed 003:
  double highPercentile = 25;     //   "two percentiles on the lower end")
  double threshold = 0.5;         // cut where J_s - L > threshold * L(highPercentile): unit-free (see below)
  double baseZPercentile = 1;     // h_i = z_i - (this percentile of z): seed 003's "what height is defined as 0"
  double gridCellM = 0.25;        // cell of the ground surface fitted through the soil points
};
// Seed 003's soil/plant separation. J_k = sum over neighbours i within radiusM (3D) of h_i^2 / d_ik with d_ik the
// 3D distance (floored at radiusM / 100 for coincident points). Sort J ascending; L = the line through the
// sorted curve at the two percentiles; the first index past lowPercentile where J_s - L exceeds
// threshold * L(highPercentile) gives the cut J; J below it is soil. The paper's 50,000 is in mm units (J scales
// as length x neighbour count); dividing by the soil level of the curve itself makes the threshold free of both
// the unit and the point density. Heights then come from a local grid (cellM) through the soil points.
GroundModel fitWeightedSum(const Map& map, const Indices& idx, const WeightedSumParams& params = {},
                           Progress& progress = noProgress());

// ---- local (future work of seeds 000 and 004) -----------------------------------------------------------
struct LocalGroundParams {
  double cellM = 0;             // DTM node spacing; 0 = automatic from point density (about 1 m on ALS)
  double maxWindowM = 0;        // largest object to remove (buildings, crowns); 0 = 16 x cell
  double groundToleranceM = 0;  // |z - DTM| below which a point is ground; 0 = automatic (see source)
  double maxSlope = 1.0;        // steepest terrain kept (rise over run): slopes to 45 degrees
};
// A slope-tolerant grid terrain model: lowest points per cell, multi-scale removal of cells that stand above a
// robust local surface (objects up to maxWindowM wide), gaps filled, smoothed; ground = points within the
// tolerance of the bilinear DTM. Parameters scale with the map's point spacing, so feet and metres both work.
GroundModel fitLocalGround(const Map& map, const Indices& idx, const LocalGroundParams& params = {},
                           Progress& progress = noProgress());

// Fits the named ground model ("ransac-plane", "weighted-sum", "local"; defaults from METHODS.md; unknown ->
// Usage error listing the names) to the points
// idx of map. The seam other modules (heights, trees, plots, CLI, GUI) use to let the user choose the method.
GroundModel fitGroundByName(const Map& map, const Indices& idx, const std::string& method,
                            Progress& progress = noProgress());
// Method names fitGroundByName accepts.
std::vector<std::string> groundMethodNames();

// A plane model from n.p + d = 0 (normal flipped to face up, normalised).
GroundModel planeModel(const Eigen::Vector3d& normal, double d, const std::string& method);
// Heights above ground of the given points (all points when idx is empty is NOT implied: pass allIndices).
std::vector<float> heightsAboveGround(const Map& map, const Indices& idx, const GroundModel& g);

}  // namespace cc
