#include "view/PickIndex.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "cropcloud/parallel.h"

namespace cc::ui {

PickIndex::PickIndex(const Map& map) : map_(&map) {
  const Bounds b = localBounds(map);
  if (!b.valid) return;
  x0_ = b.min.x();
  y0_ = b.min.y();
  const double w = std::max(b.max.x() - b.min.x(), 1e-3), h = std::max(b.max.y() - b.min.y(), 1e-3);
  // About 32 points per cell on average: the per-query scan stays small and the grid's counters stay in cache
  // while 20 M points are sorted into it.
  cell_ = std::max(std::sqrt(w * h * 32.0 / static_cast<double>(map.size())), 1e-3);
  nx_ = std::min(static_cast<int>(w / cell_) + 1, 1 << 14);
  ny_ = std::min(static_cast<int>(h / cell_) + 1, 1 << 14);
  cell_ = std::max(w / (nx_ - 0.5), h / (ny_ - 0.5));
  // A counting sort over contiguous chunks of points spread over the threads (--threads, CROPCLOUD_THREADS): each
  // chunk counts its cells, the prefix sums give every chunk its slots in each cell, and chunks scatter side by
  // side. Stable, so the order is that of a serial sort whatever the chunking; on 20 M points this is most of the
  // index's cost. At most 8 chunks of at least 1 M points: each holds a count per cell (4 bytes a cell).
  const size_t n = map.size(), cells = static_cast<size_t>(nx_) * ny_;
  const size_t chunk = std::max<size_t>(size_t(1) << 20, (n + 7) / 8);
  const size_t chunks = chunkCount(n, chunk);
  std::vector<uint32_t> cellOf(n);
  std::vector<std::vector<uint32_t>> counts(chunks);
  const double inv = 1.0 / cell_;
  parallelChunks(n, chunk, [&](size_t begin, size_t end, const std::atomic<bool>&) {
    std::vector<uint32_t>& count = counts[begin / chunk];
    count.assign(cells, 0);
    for (size_t i = begin; i < end; ++i) {
      const int cx = std::clamp(static_cast<int>((map.points[i].x() - x0_) * inv), 0, nx_ - 1);
      const int cy = std::clamp(static_cast<int>((map.points[i].y() - y0_) * inv), 0, ny_ - 1);
      cellOf[i] = static_cast<uint32_t>(cy * nx_ + cx);
      ++count[cellOf[i]];
    }
  });
  // Turn counts into each chunk's first slot per cell.
  start_.assign(cells + 1, 0);
  uint32_t total = 0;
  for (size_t k = 0; k < cells; ++k) {
    start_[k] = total;
    for (size_t c = 0; c < chunks; ++c) {
      const uint32_t m = counts[c][k];
      counts[c][k] = total;
      total += m;
    }
  }
  start_[cells] = total;
  order_.resize(n);
  parallelChunks(n, chunk, [&](size_t begin, size_t end, const std::atomic<bool>&) {
    std::vector<uint32_t>& fill = counts[begin / chunk];
    for (size_t i = begin; i < end; ++i)
      order_[fill[cellOf[i]]++] = static_cast<uint32_t>(i);
  });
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
