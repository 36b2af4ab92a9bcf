// PickIndex: a uniform XY grid over a map's local coordinates (counting-sorted point indices per cell), so the
// view can answer "which points lie under the cursor / inside this circle" without scanning millions of points.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "cropcloud/map.h"

namespace cc::ui {

class PickIndex {
 public:
  PickIndex() = default;
  explicit PickIndex(const Map& map);

  // Calls f(index) for every point within radius (XY distance) of (x, y), local frame.
  void forEachInDisc(double x, double y, double radius, const std::function<void(uint32_t)>& f) const;
  // Lowest / highest point within radius of (x, y); -1 when there is none.
  int64_t lowestInDisc(double x, double y, double radius) const;
  int64_t highestInDisc(double x, double y, double radius) const;
  bool empty() const { return start_.empty(); }

 private:
  const Map* map_ = nullptr;
  double x0_ = 0, y0_ = 0, cell_ = 1;
  int nx_ = 0, ny_ = 0;
  std::vector<uint32_t> start_;  // nx*ny + 1 offsets into order_
  std::vector<uint32_t> order_;  // point indices grouped by cell
};

}  // namespace cc::ui
