// Point filters of the map-building tools of seed 000 (voxel grid, crop box, recentre), the statistical outlier
// removal and levelling of seed 001, and the radius outlier removal of seed 004. Selections go in and out as
// Indices into the map; filters that create new points (voxel grid) or move them (recentre, level) return a Map.
// All coordinates are the map's local frame unless a name says "original".
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "cropcloud/ground.h"
#include "cropcloud/map.h"
#include "cropcloud/progress.h"

namespace cc {

struct VoxelGridParams {
  double leafM = 0.05;  // voxel edge; seed 000 down-sampled its concatenated scans with PCL's VoxelGrid
};
// One point per occupied voxel at the centroid of the voxel's points (centroids accumulated in double).
// Attributes (intensity, class, RGB, ...) are those of the voxel's FIRST point in selection order, so the result
// does not depend on floating-point ties. Voxels are aligned to the local origin (cell = floor(p / leaf)); the
// output is ordered by voxel (x fastest, then y, then z). Offset and metadata are kept. O(n) (radix sort).
Map voxelGrid(const Map& map, const Indices& idx, const VoxelGridParams& params = {},
              Progress& progress = noProgress());
// The same for every point of the map, without an index array (4 bytes a point less for a whole map).
Map voxelGrid(const Map& map, const VoxelGridParams& params, Progress& progress = noProgress());

// A box in the local frame: centre, half sizes along its own axes, rotated by yawRad about +z (counter-
// clockwise). zUnbounded ignores z (a prism over the whole height, as seed 000 extends plot boxes vertically).
struct CropBoxParams {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d halfSizeM = Eigen::Vector3d::Constant(1.0);
  double yawRad = 0;
  bool zUnbounded = false;
  bool keepInside = true;  // false: keep the points outside the box instead
};
// An axis-aligned box from two corners (local frame).
CropBoxParams axisAlignedBox(const Eigen::Vector3d& minCorner, const Eigen::Vector3d& maxCorner,
                             bool zUnbounded = false);
// Points of idx inside (boundary included) the box, in selection order.
Indices cropBox(const Map& map, const Indices& idx, const CropBoxParams& box);

struct StatisticalOutlierParams {
  int k = 20;                 // neighbours per point (seed 001's SOR; the issue benchmarks k = 20)
  double stdMultiplier = 2.0;  // keep mean distance <= global mean + stdMultiplier * sd (seed 001: "standard range")
  // > 0: keep mean distance <= spacingMultiple * the median of the points' mean distances (the scan's own spacing)
  // instead; stdMultiplier is then unused. Only points isolated far beyond the spacing go, whatever the share of
  // noise: seed 001's rule cuts the tail of even a clean scan (sd is small there) and keeps more strays the more
  // there are (they inflate sd). See defaultPlantOutliers() for the measurements.
  double spacingMultiple = 0;
};
// Statistical outlier removal (seed 001): for each point, the mean 3D distance to its k nearest neighbours (the
// point itself excluded); the points whose mean is above mean + stdMultiplier * sd over the selection (or above
// spacingMultiple * the median of the positive means, when spacingMultiple > 0; nothing is dropped when every
// mean is 0) are dropped. Returns the kept indices in selection order. Exact kNN on a uniform XY grid; parallel,
// thread-count independent.
Indices statisticalOutlierRemoval(const Map& map, const Indices& idx, const StatisticalOutlierParams& params = {},
                                  Progress& progress = noProgress());
// "k 6, 1.5 sd" or "k 3, 4 x the median spacing": the rule in words, for messages.
std::string outlierRuleText(const StatisticalOutlierParams& params);

struct RadiusOutlierParams {
  double radiusM = 0.04;   // seed 004 Table II: noise radius 0.03-0.05 m
  int minNeighbours = 15;  // seed 004 Table II: 10-20 neighbours
};
// Radius outlier removal (seed 004): keeps points with at least minNeighbours other points within radiusM (3D).
Indices radiusOutlierRemoval(const Map& map, const Indices& idx, const RadiusOutlierParams& params = {},
                             Progress& progress = noProgress());

// Recentre (seed 000): a copy whose local coordinates are relative to the centre of the bounding box of idx
// (all points when idx is empty) and whose offset absorbs the shift, so original = local + offset is unchanged
// for every point. Returns the shift in *shiftOut when given (the new local origin in the old local frame).
Map recentre(const Map& map, const Indices& idx = {}, Eigen::Vector3d* shiftOut = nullptr);

struct LevelResult {
  Map map;                     // levelled copy: local' = transform * local; offset unchanged
  Eigen::Matrix4d transform;   // rigid (rotation about the pivot), maps the input's local frame to the output's
  Eigen::Vector3d pivot;       // the point the rotation keeps fixed (centroid of the ground plane's points)
};
// Level (seed 001): rotates the map so the plane's normal becomes +z, about a pivot on the plane under the
// centroid of idx, so the levelled map stays where it was. The output's "original" coordinates (local' + offset)
// are a LEVELLED frame, not the survey frame: to get survey coordinates of a levelled point p', use
// transform.inverse() * p' + offset. Needs a plane model.
LevelResult level(const Map& map, const Indices& idx, const GroundModel& plane);

}  // namespace cc
