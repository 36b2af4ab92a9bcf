#include "view/PickIndex.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cc::ui {

PickIndex::PickIndex(const Map& map) : map_(&map) {
  const Bounds b = localBounds(map);
  if (!b.valid) return;
  x0_ = b.min.x();
  y0_ = b.min.y();
  const double w = std::max(b.max.x() - b.min.x(), 1e-3), h = std::max(b.max.y() - b.min.y(), 1e-3);
  // About 8 points per cell on average keeps both the grid and the per-query scan small.
  cell_ = std::max(std::sqrt(w * h * 8.0 / static_cast<double>(map.size())), 1e-3);
  nx_ = std::min(static_cast<int>(w / cell_) + 1, 1 << 14);
  ny_ = std::min(static_cast<int>(h / cell_) + 1, 1 << 14);
  cell_ = std::max(w / (nx_ - 0.5), h / (ny_ - 0.5));
  std::vector<uint32_t> cellOf(map.size());
  start_.assign(static_cast<size_t>(nx_) * ny_ + 1, 0);
  for (size_t i = 0; i < map.size(); ++i) {
    const int cx = std::clamp(static_cast<int>((map.points[i].x() - x0_) / cell_), 0, nx_ - 1);
    const int cy = std::clamp(static_cast<int>((map.points[i].y() - y0_) / cell_), 0, ny_ - 1);
    cellOf[i] = static_cast<uint32_t>(cy * nx_ + cx);
    ++start_[cellOf[i] + 1];
  }
  for (size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  order_.resize(map.size());
  std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
  for (size_t i = 0; i < map.size(); ++i) order_[fill[cellOf[i]]++] = static_cast<uint32_t>(i);
}

void PickIndex::forEachInDisc(double x, double y, double radius, const std::function<void(uint32_t)>& f) const {
  if (empty() || radius <= 0) return;
  const int cx0 = std::max(static_cast<int>(std::floor((x - radius - x0_) / cell_)), 0);
  const int cx1 = std::min(static_cast<int>(std::floor((x + radius - x0_) / cell_)), nx_ - 1);
  const int cy0 = std::max(static_cast<int>(std::floor((y - radius - y0_) / cell_)), 0);
  const int cy1 = std::min(static_cast<int>(std::floor((y + radius - y0_) / cell_)), ny_ - 1);
  const double r2 = radius * radius;
  for (int cy = cy0; cy <= cy1; ++cy)
    for (int cx = cx0; cx <= cx1; ++cx) {
      const size_t c = static_cast<size_t>(cy) * nx_ + cx;
      for (uint32_t k = start_[c]; k < start_[c + 1]; ++k) {
        const auto& p = map_->points[order_[k]];
        const double dx = p.x() - x, dy = p.y() - y;
        if (dx * dx + dy * dy <= r2) f(order_[k]);
      }
    }
}

int64_t PickIndex::lowestInDisc(double x, double y, double radius) const {
  int64_t best = -1;
  float z = std::numeric_limits<float>::max();
  forEachInDisc(x, y, radius, [&](uint32_t i) {
    if (map_->points[i].z() < z) z = map_->points[i].z(), best = i;
  });
  return best;
}

int64_t PickIndex::highestInDisc(double x, double y, double radius) const {
  int64_t best = -1;
  float z = std::numeric_limits<float>::lowest();
  forEachInDisc(x, y, radius, [&](uint32_t i) {
    if (map_->points[i].z() > z) z = map_->points[i].z(), best = i;
  });
  return best;
}

}  // namespace cc::ui
