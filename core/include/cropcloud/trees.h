// Orchard trees and furrows (seed 002's assisted tool): the user places tree centres with canopy radii, grouped
// into furrows, over a z_ref. Per tree: canopy height = max height above z_ref in the vertical cylinder (Eq. 38-39),
// crown diameter 2r and measured from the points, tree-to-tree distance along the furrow (Eq. 40); per furrow:
// total-least-squares line, furrow-to-furrow distance averaged at both ends (Eq. 41), averages (Algorithm 1).
#pragma once
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <vector>

#include "cropcloud/geo.h"
#include "cropcloud/ground.h"
#include "cropcloud/map.h"
#include "cropcloud/progress.h"

namespace cc {

struct TreeInput {
  int furrow = 0, tree = 0;                             // 1-based labels as the user numbered them
  Eigen::Vector2d centreLocal = Eigen::Vector2d::Zero();  // map's local frame
  double radiusM = 0;                                   // canopy radius dragged by the user
};

struct TreeParams {
  // Points of the cylinder at least this far above z_ref count as canopy for the measured crown diameter, so the
  // ground and low weeds under the crown do not widen it (seed 002 named weeds as an error source).
  double canopyMinHeightM = 0.3;
};

constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

struct TreeResult {
  int furrow = 0, tree = 0;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // original frame
  double radiusM = 0;
  double canopyHeightM = kNoValue;         // NaN when the cylinder holds no point above z_ref
  double crownDiameterM = 0;               // 2 r (seed 002)
  double crownDiameterPointsM = kNoValue;  // farthest pair of the canopy points' XY hull; NaN with < 2 points
  double treeToTreeM = kNoValue;           // to the previous tree of the furrow; NaN for the first
  Indices cylinderPoints;  // seed 002's region R: inside the circle and at or above z_ref (the GUI's green)
  size_t canopyPoints = 0; // of which at least canopyMinHeightM above z_ref
};

struct FurrowResult {
  int furrow = 0;
  size_t trees = 0;
  double meanCanopyHeightM = kNoValue, meanCrownDiameterM = kNoValue, meanCrownDiameterPointsM = kNoValue;
  double meanTreeToTreeM = kNoValue;  // NaN with fewer than 2 trees
  bool hasLine = false;               // needs 2 or more trees with distinct centres
  Eigen::Vector2d linePoint = Eigen::Vector2d::Zero(), lineDirection = Eigen::Vector2d::UnitX();  // original
  Eigen::Vector2d endA = Eigen::Vector2d::Zero(), endB = Eigen::Vector2d::Zero();  // extreme trees on the line
  double furrowToNextM = kNoValue;    // to the next furrow (by number); NaN for the last or without lines
};

struct OrchardResult {
  std::vector<TreeResult> trees;      // sorted by furrow, then tree
  std::vector<FurrowResult> furrows;  // sorted by furrow
  double meanTreeToTreeM = kNoValue;      // over all tree-to-tree distances
  double meanFurrowToFurrowM = kNoValue;  // over the furrow-to-next distances
  size_t treesWithoutPoints = 0;
};

// One tree: the cylinder above zref around the centre. index must be built on map. Throws Usage on a radius that
// is not > 0 or a non-finite centre.
TreeResult measureTree(const Map& map, const XYGridIndex& index, const TreeInput& tree, const GroundModel& zref,
                       const TreeParams& params = {});

// All trees and furrows. Furrows are consecutive by number (1, 2, 5 -> pairs 1-2 and 2-5). Throws Usage when trees
// is empty or a (furrow, tree) pair repeats.
OrchardResult measureOrchard(const Map& map, const XYGridIndex& index, const std::vector<TreeInput>& trees,
                             const GroundModel& zref, const TreeParams& params = {},
                             Progress& progress = noProgress());

// Total-least-squares line through 2D points: centroid and unit direction (principal axis). False when fewer than
// two distinct points.
bool fitLine2D(const std::vector<Eigen::Vector2d>& pts, Eigen::Vector2d& point, Eigen::Vector2d& direction);

// Seed 002 Eq. 41, made rotation-proof: the two ends of the range covered by both furrows' trees, taken along
// line a, and the perpendicular distance from each end to line b; the mean of the two. (The paper evaluates
// y = a x + b at the first and last x and subtracts; its "-" between the two end distances is a typo for the
// average the text describes, and vertical differences equal perpendicular ones only for furrows along x.)
double furrowDistance(const Eigen::Vector2d& pointA, const Eigen::Vector2d& dirA, const std::vector<Eigen::Vector2d>& treesA,
                      const Eigen::Vector2d& pointB, const Eigen::Vector2d& dirB, const std::vector<Eigen::Vector2d>& treesB);

}  // namespace cc
