// The reference ground surface the real-data ground scores use: a TIN (Delaunay triangulation in XY, by qhull)
// of the data provider's class-2 points, and the recall / specificity the issue defines against it.
#pragma once
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "cropcloud/map.h"

namespace cc::bench {

class GroundTin {
 public:
  explicit GroundTin(const std::vector<Eigen::Vector3d>& groundPts);
  // Linear interpolation on the triangle under (x, y); empty outside the triangulation.
  std::optional<double> zAt(double x, double y) const;
  size_t triangles() const { return tri_.size(); }

 private:
  std::vector<Eigen::Vector3d> p_;
  std::vector<Eigen::Vector3i> tri_;
  double x0_ = 0, y0_ = 0, cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> bucket_;
};

struct GroundScore {
  double recall = 0;       // provider class-2 points called ground
  double specificity = 0;  // points more than aboveM above the TIN called non-ground
  size_t class2 = 0, above = 0;
};
// aboveM in the map's units (1 m, or 3.2808 for a file in feet).
GroundScore scoreGround(const Map& map, const std::vector<uint8_t>& isGround, const GroundTin& tin,
                        double aboveUnits);
// TIN of the map's class-2 points (local frame).
GroundTin class2Tin(const Map& map);

}  // namespace cc::bench
