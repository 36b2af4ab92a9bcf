#include "register/kd_tree.h"

#include <algorithm>
#include <numeric>

namespace cc::detail {

namespace {
constexpr uint32_t kLeafSize = 12;
}

KdTree::KdTree(const std::vector<Eigen::Vector3f>& points) : pts_(points), ids_(points.size()) {
  std::iota(ids_.begin(), ids_.end(), 0u);
  if (!pts_.empty()) {
    nodes_.reserve(2 * pts_.size() / kLeafSize + 2);
    build(0, uint32_t(pts_.size()));
  }
}

int32_t KdTree::build(uint32_t begin, uint32_t end) {
  const int32_t me = int32_t(nodes_.size());
  nodes_.push_back(Node{begin, end});
  if (end - begin <= kLeafSize) return me;
  Eigen::Vector3f lo = pts_[begin], hi = pts_[begin];
  for (uint32_t s = begin + 1; s < end; ++s) lo = lo.cwiseMin(pts_[s]), hi = hi.cwiseMax(pts_[s]);
  int axis;
  (hi - lo).maxCoeff(&axis);
  if (hi[axis] - lo[axis] <= 0) return me;  // all points coincide: a leaf however many
  const uint32_t mid = begin + (end - begin) / 2;
  // Sort slots [begin, end) by the axis around mid; points and ids move together through a permutation.
  std::vector<uint32_t> order(end - begin);
  std::iota(order.begin(), order.end(), begin);
  std::nth_element(order.begin(), order.begin() + (mid - begin), order.end(), [&](uint32_t a, uint32_t b) {
    const float pa = pts_[a][axis], pb = pts_[b][axis];
    return pa < pb || (pa == pb && ids_[a] < ids_[b]);
  });
  std::vector<Eigen::Vector3f> p(order.size());
  std::vector<uint32_t> id(order.size());
  for (size_t i = 0; i < order.size(); ++i) p[i] = pts_[order[i]], id[i] = ids_[order[i]];
  std::copy(p.begin(), p.end(), pts_.begin() + begin);
  std::copy(id.begin(), id.end(), ids_.begin() + begin);
  const float split = pts_[mid][axis];
  const int32_t l = build(begin, mid);
  const int32_t r = build(mid, end);
  nodes_[me].left = l, nodes_[me].right = r, nodes_[me].axis = axis, nodes_[me].split = split;
  return me;
}

void KdTree::nearestIn(int32_t n, const Eigen::Vector3f& q, float& best, int64_t& slot) const {
  const Node& node = nodes_[n];
  if (node.axis < 0) {
    for (uint32_t s = node.begin; s < node.end; ++s) {
      const float d2 = (pts_[s] - q).squaredNorm();
      if (d2 < best || (d2 == best && (slot < 0 || ids_[s] < ids_[slot])))
        best = d2, slot = s;
    }
    return;
  }
  const float diff = q[node.axis] - node.split;
  const int32_t first = diff < 0 ? node.left : node.right, second = diff < 0 ? node.right : node.left;
  nearestIn(first, q, best, slot);
  if (diff * diff <= best) nearestIn(second, q, best, slot);
}

int64_t KdTree::nearest(const Eigen::Vector3f& q, float maxD2, float& d2) const {
  if (nodes_.empty()) return -1;
  float best = maxD2;
  int64_t slot = -1;
  nearestIn(0, q, best, slot);
  d2 = best;
  return slot;
}

void KdTree::knnIn(int32_t n, const Eigen::Vector3f& q, int k, std::vector<std::pair<float, uint32_t>>& heap) const {
  const Node& node = nodes_[n];
  if (node.axis < 0) {
    for (uint32_t s = node.begin; s < node.end; ++s) {
      const std::pair<float, uint32_t> c{(pts_[s] - q).squaredNorm(), s};
      if (int(heap.size()) < k) {
        heap.push_back(c);
        std::push_heap(heap.begin(), heap.end());
      } else if (c < heap.front()) {
        std::pop_heap(heap.begin(), heap.end());
        heap.back() = c;
        std::push_heap(heap.begin(), heap.end());
      }
    }
    return;
  }
  const float diff = q[node.axis] - node.split;
  const int32_t first = diff < 0 ? node.left : node.right, second = diff < 0 ? node.right : node.left;
  knnIn(first, q, k, heap);
  if (int(heap.size()) < k || diff * diff <= heap.front().first) knnIn(second, q, k, heap);
}

void KdTree::knn(const Eigen::Vector3f& q, int k, std::vector<std::pair<float, uint32_t>>& out) const {
  out.clear();
  if (nodes_.empty() || k <= 0) return;
  knnIn(0, q, k, out);
  std::sort_heap(out.begin(), out.end());
}

}  // namespace cc::detail
