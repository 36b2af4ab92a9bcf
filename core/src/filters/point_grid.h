// A uniform XY grid over a selection of points (counting sort into cells), for exact radius and k-nearest
// queries in 3D: the XY distance to a cell bounds the 3D distance from below, so searching rings of cells until
// the k-th best distance is inside the searched ring is exact. Fields are 2.5D, so XY cells stay evenly filled.
// Also the small parallel-for used by the filters and ground models (fixed chunks, so no result depends on the
// number of threads).
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "cropcloud/map.h"

namespace cc::detail {

class PointGrid {
 public:
  // cellM <= 0 picks a cell holding about targetPerCell points on average over the occupied bounding box.
  PointGrid(const Map& map, const Indices& idx, double cellM, double targetPerCell = 8);

  double cell() const { return cell_; }
  size_t size() const { return pts_.size(); }
  // Sorted storage: position s holds point pts_[s] with map index id(s).
  const Eigen::Vector3f& point(size_t s) const { return pts_[s]; }
  uint32_t id(size_t s) const { return ids_[s]; }

  // Calls f(slot, d2) for every stored point within radius r (3D, boundary included) of q.
  template <class F>
  void forEachInRadius(const Eigen::Vector3f& q, float r, F&& f) const {
    const float r2 = r * r;
    int i0, i1, j0, j1;
    cellRange(q.x() - r, q.x() + r, x0_, nx_, i0, i1);
    cellRange(q.y() - r, q.y() + r, y0_, ny_, j0, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const size_t c = size_t(j) * nx_ + i;
        for (uint32_t s = start_[c]; s < start_[c + 1]; ++s) {
          const float d2 = (pts_[s] - q).squaredNorm();
          if (d2 <= r2) f(s, d2);
        }
      }
  }

  // The k smallest squared 3D distances from q to stored points, excluding slot `self` (pass size() for none),
  // ascending, into out (resized to min(k, size - excluded)). Returns the count found.
  int knn(const Eigen::Vector3f& q, int k, size_t self, std::vector<float>& out) const;

  // Slot of map index i, or size() if i is not stored.
  size_t slotOf(uint32_t mapIndex) const;

 private:
  void cellRange(float lo, float hi, double origin, int n, int& a, int& b) const;
  double cell_ = 1, x0_ = 0, y0_ = 0;
  int nx_ = 1, ny_ = 1;
  std::vector<uint32_t> start_;  // nx*ny + 1
  std::vector<Eigen::Vector3f> pts_;
  std::vector<uint32_t> ids_;
  std::vector<uint32_t> slotOfMapIndex_;  // built lazily is not thread safe: built in the constructor
};

// Runs body(begin, end) over [0, n) in fixed chunks on up to maxThreads() threads. Chunks do not depend
// on the thread count; bodies must write only to their own range.
void parallelFor(size_t n, const std::function<void(size_t, size_t)>& body, size_t chunk = 16384);

}  // namespace cc::detail
