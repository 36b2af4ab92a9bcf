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
// The ground is the LOWEST extensive plane: when at least a quarter as many points as the best plane holds lie
// more than 3 thresholds below it (a flat canopy over 15 % visible soil, as on wheat plots), the search is
// repeated among those points (up to 4 times).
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
  double lowPercentile = 10;      // the line L through the sorted J curve at these two percentiles (seed 003: "two
  double highPercentile = 40;     //   percentiles on the lower end"; 10/40 chosen on ridged scenes, see below)
  double threshold = 4;           // cut where J_s - L > threshold x L(highPercentile): unit-free (see below)
  double baseZPercentile = 1;     // h_i = max(0, z_i - this percentile of z): seed 003's "what height is 0"
  double gridCellM = 0.25;        // cell of the ground surface (mean z of the soil points per cell, gaps filled)
};
// Seed 003's soil/plant separation. J_k = sum over neighbours i within radiusM (3D) of h_i^2 / d_ik, d_ik the 3D
// distance (floored at radiusM / 100 for coincident points). Sort J ascending; L = the line through the sorted
// curve at the two percentiles; the first index past lowPercentile where J_s - L exceeds threshold x L(high)
// gives the cut J; J below it is soil. The paper's 50,000 is in mm units and J scales as length x neighbour
// count, so no fixed number transfers between units or densities; L(high) is the soil's own J level in the same
// units and density, and the ratio is free of both. threshold 4 with percentiles 10/40 labels >= 96 % of points
// right on generated strips with 4, 8 and 15 cm ridges (percentiles 5/25: 92-99 % only at a threshold of 10-12,
// and the optimum moved with the ridge height). Needs soil to be more than highPercentile % of the points; the
// field should be level (filters level()) since h is measured from one z.
GroundModel fitWeightedSum(const Map& map, const Indices& idx, const WeightedSumParams& params = {},
                           Progress& progress = noProgress());

// ---- local (future work of seeds 000 and 004) -----------------------------------------------------------
struct LocalGroundParams {
  double cellM = 0;             // DTM node spacing; 0 = cellSpacings x the map's mean XY point spacing
  double cellSpacings = 2;      // automatic cell in point spacings (about 1-2 m on airborne lidar)
  double maxWindowM = 0;        // widest object the opening removes (crowns, houses); 0 = windowCells x cell
  double windowCells = 24;
  bool raisedPlateaus = true;   // also remove wider objects that stand on walls (halls); see below
  double maxSlope = 0.4;        // opening threshold (rise over run); on the real files 0.2-0.5 all pass the bar
  double groundToleranceM = 0;  // z - DTM at most this is ground (below: see below); 0 = toleranceSigmas x noise
  double toleranceSigmas = 3;
};
// A slope-tolerant grid terrain model (the simple morphological filter of Pingel et al. 2013, then node refits):
// lowest point per cell; progressive openings with windows up to maxWindowM flag cells that drop more than
// maxSlope x window (planar slopes of any steepness survive an opening; only objects and sharp convex crests
// drop). Raised plateaus are flagged too: regions of the lowest surface that stand above everything around them
// on steps of more than maxSlope x cell + 3 sigma, i.e. roofs wider than any window, which an opening leaves
// alone (none when they would cover a third of the map: the raised level is then the terrain; to geometry a
// bare raised bed on a scan of mostly flat ground is a roof, raisedPlateaus = false keeps it). Flagged cells are
// filled by push-pull interpolation; each node is then refitted as a least-squares plane through the points from
// max(3 sigma, maxSlope x cell) below the surface to 3 sigma above it (sigma = RMS of the residuals below the
// surface, which vegetation cannot reach; nothing but ground lies under the terrain, so a node that sits high
// comes down to the points under it), 3 passes. Ground = from max(tolerance, maxSlope x cell) below the bilinear
// DTM to tolerance above it, tolerance = toleranceSigmas x sigma (a surface of cells stays above the floor of
// hollows narrower than its nodes: ditches, stream beds).
// Close-range scans, whose noise exceeds what the terrain may drop between nodes (cells of a centimetre, noise of
// 1-3 cm; told apart by the spread of the cells' lowest points, or the RMS grown about the surface if smaller,
// exceeding maxSlope x cell), would leave sigma cut to that drop and the surface 1.5-2 sigma under the soil:
// there sigma starts from that spread (dense canopy over sparse soil: the grown RMS), the node planes take cells
// within 2 sigma /
// (maxSlope x cell) of the node (at most 8), and up to 4 more passes fit them through the points from 3 sigma
// below to 0.5 sigma above the surface, raised by what that band takes off a normal noise's centre, so that
// stems and pot walls standing on the soil weigh little. Generated maize rows at 1-3 cm noise: ground under the
// stems within 2.5 mm (before: 15-46 mm under). Airborne lidar never meets the condition (unchanged).
// Scale-free: cell from point spacing, window in cells, slope a ratio, tolerance from measured noise, so a map in
// feet gives the same labels as the same map in metres. Measured on the real ALS files (bench_ground_real,
// against the providers' class 2): recall >= 0.98, specificity (of points over 1 m above their ground) >= 0.99
// on all seven with the defaults.
GroundModel fitLocalGround(const Map& map, const Indices& idx, const LocalGroundParams& params = {},
                           Progress& progress = noProgress());

// `auto`: the local model unless the field is flat, i.e. unless its DTM departs from its own best plane by more
// than twice the ground's residual RMS, in which case ransac-plane (one plane: simpler heights, seed 000).
GroundModel fitAutoGround(const Map& map, const Indices& idx, Progress& progress = noProgress());

// Fits the named ground model ("ransac-plane", "weighted-sum", "local", "auto"; defaults from METHODS.md;
// unknown -> Usage error listing the names) to the points idx of map. The seam other modules (heights, trees, plots, CLI, GUI) use to let the user choose the method.
GroundModel fitGroundByName(const Map& map, const Indices& idx, const std::string& method,
                            Progress& progress = noProgress());
// Method names fitGroundByName accepts.
std::vector<std::string> groundMethodNames();
// Every point of map that the named model, fitted on the whole map, calls ground: what stays put between flights
// over a growing crop (`align --ground`, the GUI's Align to first map). Throws Input naming mapName when the model
// finds fewer than 3.
Indices groundPointsOf(const Map& map, const std::string& method, const std::string& mapName,
                       Progress& progress = noProgress());

// A plane model from n.p + d = 0 (normal flipped to face up, normalised).
GroundModel planeModel(const Eigen::Vector3d& normal, double d, const std::string& method);
// Heights above ground of the given points (all points when idx is empty is NOT implied: pass allIndices).
std::vector<float> heightsAboveGround(const Map& map, const Indices& idx, const GroundModel& g);

}  // namespace cc
