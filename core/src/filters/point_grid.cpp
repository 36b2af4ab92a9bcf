#include "filters/point_grid.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "cropcloud/error.h"
#include "cropcloud/threads.h"

namespace cc::detail {

PointGrid::PointGrid(const Map& map, const Indices& idx, double cellM, double targetPerCell) {
  if (idx.empty()) throwUsage("selection", "the selection is empty");
  float lox = INFINITY, loy = INFINITY, hix = -INFINITY, hiy = -INFINITY;
  for (uint32_t i : idx) {
    if (i >= map.size()) throwUsage("selection", "index " + std::to_string(i) + " is past the map's end");
    const auto& p = map.points[i];
    if (!p.allFinite()) throwInput(map.sourcePath, "a point has a NaN or infinite coordinate");
    lox = std::min(lox, p.x()), hix = std::max(hix, p.x());
    loy = std::min(loy, p.y()), hiy = std::max(hiy, p.y());
  }
  const double w = std::max(double(hix - lox), 1e-9), h = std::max(double(hiy - loy), 1e-9);
  const double n = double(idx.size());
  if (!(cellM > 0)) cellM = std::max(std::sqrt(w * h * targetPerCell / n), 1e-6);
  // Too many cells cost memory without speeding queries: cap at ~4 cells per point.
  const double maxCells = 4 * n + 1024;
  while ((w / cellM + 1) * (h / cellM + 1) > maxCells) cellM *= 1.5;
  cell_ = cellM;
  x0_ = lox, y0_ = loy;
  nx_ = int(w / cellM) + 1, ny_ = int(h / cellM) + 1;

  const size_t cells = size_t(nx_) * ny_;
  std::vector<uint32_t> cellOf(idx.size());
  start_.assign(cells + 1, 0);
  for (size_t k = 0; k < idx.size(); ++k) {
    const auto& p = map.points[idx[k]];
    const int i = std::min(int((p.x() - x0_) / cell_), nx_ - 1);
    const int j = std::min(int((p.y() - y0_) / cell_), ny_ - 1);
    cellOf[k] = uint32_t(size_t(j) * nx_ + i);
    ++start_[cellOf[k] + 1];
  }
  for (size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
  pts_.resize(idx.size());
  ids_.resize(idx.size());
  slotOfMapIndex_.assign(map.size(), uint32_t(idx.size()));
  for (size_t k = 0; k < idx.size(); ++k) {
    const uint32_t s = fill[cellOf[k]]++;
    pts_[s] = map.points[idx[k]];
    ids_[s] = idx[k];
    slotOfMapIndex_[idx[k]] = s;
  }
}

size_t PointGrid::slotOf(uint32_t mapIndex) const {
  return mapIndex < slotOfMapIndex_.size() ? slotOfMapIndex_[mapIndex] : pts_.size();
}

void PointGrid::cellRange(float lo, float hi, double origin, int n, int& a, int& b) const {
  a = std::max(0, int(std::floor((lo - origin) / cell_)));
  b = std::min(n - 1, int(std::floor((hi - origin) / cell_)));
}

int PointGrid::knn(const Eigen::Vector3f& q, int k, size_t self, std::vector<float>& out) const {
  out.clear();
  if (k <= 0) return 0;
  const int ci = std::clamp(int(std::floor((q.x() - x0_) / cell_)), 0, nx_ - 1);
  const int cj = std::clamp(int(std::floor((q.y() - y0_) / cell_)), 0, ny_ - 1);
  // out is kept sorted ascending (insertion), size <= k; k is small (tens).
  auto consider = [&](size_t s) {
    if (s == self) return;
    const float d2 = (pts_[s] - q).squaredNorm();
    if (int(out.size()) == k) {
      if (d2 >= out.back()) return;
      out.pop_back();
    }
    out.insert(std::upper_bound(out.begin(), out.end(), d2), d2);
  };
  auto scanCell = [&](int i, int j) {
    if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return;
    const size_t c = size_t(j) * nx_ + i;
    for (uint32_t s = start_[c]; s < start_[c + 1]; ++s) consider(s);
  };
  // Distance from q to the border of its own cell: points outside ring r are at least r*cell + edge away.
  const double fx = q.x() - (x0_ + ci * cell_), fy = q.y() - (y0_ + cj * cell_);
  const double edge = std::max(0.0, std::min({fx, cell_ - fx, fy, cell_ - fy}));
  const int maxRing = std::max(nx_, ny_);
  for (int r = 0; r <= maxRing; ++r) {
    if (r == 0) {
      scanCell(ci, cj);
    } else {
      for (int i = ci - r; i <= ci + r; ++i) scanCell(i, cj - r), scanCell(i, cj + r);
      for (int j = cj - r + 1; j <= cj + r - 1; ++j) scanCell(ci - r, j), scanCell(ci + r, j);
    }
    if (int(out.size()) == k) {
      const double reach = r * cell_ + edge;
      if (double(out.back()) <= reach * reach) break;
    }
  }
  return int(out.size());
}

void parallelFor(size_t n, const std::function<void(size_t, size_t)>& body, size_t chunk) {
  if (n == 0) return;
  const size_t chunks = (n + chunk - 1) / chunk;
  const size_t threads = std::min<size_t>(maxThreads(), chunks);
  if (threads <= 1) {
    body(0, n);
    return;
  }
  std::atomic<size_t> next{0};
  std::exception_ptr error;
  std::atomic<bool> failed{false};
  auto worker = [&] {
    for (;;) {
      const size_t c = next.fetch_add(1);
      if (c >= chunks || failed.load()) return;
      try {
        body(c * chunk, std::min(n, (c + 1) * chunk));
      } catch (...) {
        if (!failed.exchange(true)) error = std::current_exception();
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace cc::detail
