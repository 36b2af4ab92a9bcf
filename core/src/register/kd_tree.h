// A static 3D k-d tree over float points for exact nearest and k-nearest queries. ICP needs nearest neighbours
// in full 3D (trunks, pot walls) where the filters' XY grid would scan whole columns, and a query far from every
// point must stop at the correspondence distance instead of searching the whole map. Queries are const and
// thread safe; ties are broken by the fixed tree order, so results do not depend on threads.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

namespace cc::detail {

class KdTree {
 public:
  explicit KdTree(const std::vector<Eigen::Vector3f>& points);

  size_t size() const { return pts_.size(); }
  // Point stored at slot s and its index in the constructor's vector.
  const Eigen::Vector3f& point(uint32_t s) const { return pts_[s]; }
  uint32_t id(uint32_t s) const { return ids_[s]; }

  // Slot of the nearest point with squared distance <= maxD2 (d2 receives it), or -1 when there is none.
  int64_t nearest(const Eigen::Vector3f& q, float maxD2, float& d2) const;
  // The k nearest (squared distance, slot), ascending; fewer when the tree holds fewer points.
  void knn(const Eigen::Vector3f& q, int k, std::vector<std::pair<float, uint32_t>>& out) const;

 private:
  struct Node {
    uint32_t begin, end;  // slots [begin, end)
    int32_t left = -1, right = -1;
    int axis = -1;  // -1: leaf
    float split = 0;
  };
  int32_t build(uint32_t begin, uint32_t end);
  void nearestIn(int32_t n, const Eigen::Vector3f& q, float& best, int64_t& slot) const;
  void knnIn(int32_t n, const Eigen::Vector3f& q, int k, std::vector<std::pair<float, uint32_t>>& heap) const;

  std::vector<Eigen::Vector3f> pts_;
  std::vector<uint32_t> ids_;
  std::vector<Node> nodes_;
};

}  // namespace cc::detail
