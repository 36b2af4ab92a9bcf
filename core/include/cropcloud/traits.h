// Per-plant traits of seed 001 (potted lettuce) and seed 003 (cabbage volumes): position, point count, height
// h = Zmax - Zground - h_pot, maximum crown width (XY convex hull + rotating calipers farthest pair), crown
// projected area (hull area) and 3D convex-hull volume. Positions are returned in the original frame.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "cropcloud/ground.h"
#include "cropcloud/map.h"
#include "cropcloud/progress.h"

namespace cc {

struct PlantTraitsParams {
  double potHeightM = 0;      // seed 001: known pot height subtracted from the plant height; 0 = no pot
  bool computeVolume = true;  // the 3D hull is the costliest trait; the GUI may skip it while editing
};

struct PlantTraits {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // centroid, original frame
  size_t points = 0;
  double heightM = 0;      // max height above ground of the points minus potHeightM
  double crownWidthM = 0;  // farthest pair of the XY hull (0 for a single point)
  Eigen::Vector2d crownWidthA = Eigen::Vector2d::Zero(), crownWidthB = Eigen::Vector2d::Zero();  // its ends, original
  double crownAreaM2 = 0;  // area of the XY convex hull (0 when the points are collinear)
  double hullVolumeM3 = 0; // 3D convex hull volume; 0 for < 4 points or (near-)coplanar points
};

// Traits of one plant (the points idx). Throws Usage on an empty selection or a non-finite pot height.
PlantTraits plantTraits(const Map& map, const Indices& idx, const GroundModel& g, const PlantTraitsParams& p = {});
std::vector<PlantTraits> plantTraitsAll(const Map& map, const std::vector<Indices>& plants, const GroundModel& g,
                                        const PlantTraitsParams& p = {}, Progress& progress = noProgress());

// ---- planar and solid geometry used by the traits (and by plots' oriented boxes)

// Convex hull by Andrew's monotone chain: counter-clockwise, no repeated or collinear vertices. O(n log n).
std::vector<Eigen::Vector2d> convexHull2D(std::vector<Eigen::Vector2d> pts);

struct FarthestPair {
  double distance = 0;
  Eigen::Vector2d a = Eigen::Vector2d::Zero(), b = Eigen::Vector2d::Zero();
};
// Diameter of a convex polygon (counter-clockwise, as convexHull2D returns) by rotating calipers, O(h).
FarthestPair farthestPair(const std::vector<Eigen::Vector2d>& hull);

// Area of a simple polygon (absolute value of the shoelace sum).
double polygonArea(const std::vector<Eigen::Vector2d>& poly);

// Volume of the 3D convex hull of the points (qhull through PCL). Returns 0 for fewer than 4 points or when the
// points are coplanar (smallest spread below 1e-6 of the largest) (no volume to measure), instead of failing.
double convexHullVolume(const std::vector<Eigen::Vector3d>& pts);

}  // namespace cc
