// The soil/canopy split of a trial read locally: the canopy top of each small cell, and a point is canopy above a
// share of the tops around it. One share of the whole map's top (the rule before) lost every plot shorter than 40 %
// of the tallest: 13-20 % of the plots of a trial with dwarf and tall lines.
#include <algorithm>
#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/plots.h"

namespace cc {
namespace {

// Heights above ground of at most this many points (every n-th): enough for every 0.5 m cell of a trial flown at
// a few hundred points per m^2, a bounded pass on a 50 M-point map.
constexpr size_t kMaxSample = 2'000'000;

struct Sample {
  std::vector<float> x, y, h;
};

Sample sampleHeights(const Map& map, const GroundModel& ground, Progress& progress) {
  const size_t stride = std::max<size_t>(1, (map.size() + kMaxSample - 1) / kMaxSample);
  Sample s;
  s.x.reserve(map.size() / stride + 1), s.y.reserve(map.size() / stride + 1), s.h.reserve(map.size() / stride + 1);
  for (size_t i = 0; i < map.size(); i += stride) {
    if ((i & 0xFFFFF) == 0) progress.check(0.1 * double(i) / double(map.size()), "canopy tops");
    const Eigen::Vector3f& p = map.points[i];
    const double h = ground.heightOf(p);
    if (!std::isfinite(h)) continue;
    s.x.push_back(p.x()), s.y.push_back(p.y()), s.h.push_back(float(h));
  }
  return s;
}

}  // namespace

CanopyThreshold CanopyThreshold::fixed(double heightM) {
  CanopyThreshold t;
  t.fixed_ = heightM;
  t.lowest_ = t.highest_ = heightM;
  return t;
}

CanopyThreshold localCanopyThreshold(const Map& map, const GroundModel& ground, const CanopyThresholdParams& p,
                                     Progress& progress) {
  if (!(p.fraction > 0 && p.fraction < 1) || !(p.topPercentile > 0 && p.topPercentile <= 100))
    throwUsage("canopy threshold", "the canopy fraction must be in (0, 1) and the top percentile in (0, 100]");
  if (!(p.floorM > 0) || !(p.cellM > 0) || !std::isfinite(p.floorM) || !std::isfinite(p.cellM))
    throwUsage("canopy threshold", "the canopy floor and the cell size must be positive");
  if (map.empty()) throwProcessing("canopy threshold", "the map has no points");
  const Sample s = sampleHeights(map, ground, progress);
  if (s.h.empty()) throwProcessing("canopy threshold", "no point has a finite height above the ground model");
  CanopyThreshold t;
  t.floor_ = p.floorM;
  {
    std::vector<float> h = s.h;
    const size_t k = std::min(h.size() - 1, size_t(std::floor(0.99 * double(h.size() - 1))));
    std::nth_element(h.begin(), h.begin() + long(k), h.end());
    t.mapP99_ = h[k];
  }
  const auto [x0, x1] = std::minmax_element(s.x.begin(), s.x.end());
  const auto [y0, y1] = std::minmax_element(s.y.begin(), s.y.end());
  t.x0_ = *x0, t.y0_ = *y0;
  // A cell's top needs points: on a sparse map the cells grow until the median occupied one holds kCellPoints,
  // at most to a cap past which neighbouring plots of a 1 m alley share cells.
  constexpr size_t kCellPoints = 12;
  double cell = p.cellM;
  std::vector<uint32_t> cellOf(s.h.size());
  std::vector<uint32_t> start;
  for (int attempt = 0;; ++attempt) {
    t.cell_ = cell, t.invCell_ = 1 / cell;
    t.nx_ = int(std::floor((*x1 - *x0) / cell)) + 1, t.ny_ = int(std::floor((*y1 - *y0) / cell)) + 1;
    if (double(t.nx_) * double(t.ny_) > 64e6)
      throwProcessing("canopy threshold", "the map spans too many " + std::to_string(cell) + " m cells",
                      "crop the map to the trial");
    start.assign(size_t(t.nx_) * t.ny_ + 1, 0);
    for (size_t i = 0; i < s.h.size(); ++i) {
      const size_t cx = std::min(size_t(t.nx_ - 1), size_t((s.x[i] - t.x0_) / cell));
      const size_t cy = std::min(size_t(t.ny_ - 1), size_t((s.y[i] - t.y0_) / cell));
      cellOf[i] = uint32_t(cy * size_t(t.nx_) + cx);
      ++start[cellOf[i] + 1];
    }
    std::vector<uint32_t> occupied;
    for (size_t c = 0; c + 1 < start.size(); ++c)
      if (start[c + 1] > 0) occupied.push_back(start[c + 1]);
    std::nth_element(occupied.begin(), occupied.begin() + long(occupied.size() / 2), occupied.end());
    const double median = occupied[occupied.size() / 2];
    if (median >= kCellPoints || attempt == 2 || cell >= 4 * p.cellM) break;
    cell = std::min(4 * p.cellM, cell * std::sqrt(double(kCellPoints) / std::max(1.0, median)) * 1.05);
  }
  for (size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  std::vector<float> byCell(s.h.size());
  {
    std::vector<uint32_t> at(start.begin(), start.end() - 1);
    for (size_t i = 0; i < s.h.size(); ++i) byCell[at[cellOf[i]]++] = s.h[i];
  }
  progress.check(0.15, "canopy tops");
  // A cell's top: its topPercentile height; a cell whose top is below the floor holds no canopy of its own
  // (alleys, bare margins) and takes no part in its neighbours' thresholds. (A short plot's cells do, with the
  // floor as their threshold: leaving out tops below floor / fraction handed a 0.32 m plot the threshold of its
  // tall neighbours, and 80 % of its canopy.)
  const size_t cells = size_t(t.nx_) * t.ny_;
  std::vector<float> top(cells, 0.0f);
  const double minTop = p.floorM;
  for (size_t c = 0; c < cells; ++c) {
    const size_t n = start[c + 1] - start[c];
    if (n < 3) continue;  // too few points to tell a top from a stray return
    float* b = byCell.data() + start[c];
    const size_t k = std::min(n - 1, size_t(std::floor(p.topPercentile / 100.0 * double(n - 1))));
    std::nth_element(b, b + k, b + n);
    if (b[k] >= minTop) top[c] = b[k];
  }
  // A point's threshold: the share of the lowest canopy top among its cell and the eight around it. A cell
  // straddling a short plot and its tall neighbour reads the tall top; the short plot's own cells next to it keep
  // the short plot's edge in the canopy. Lowering the threshold near a tall plot only adds its stems, which lie
  // inside it; soil stays below the floor whatever the neighbours.
  t.thr_.assign(cells, float(p.floorM));
  for (int cy = 0; cy < t.ny_; ++cy)
    for (int cx = 0; cx < t.nx_; ++cx) {
      float lowest = HUGE_VALF;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int qx = cx + dx, qy = cy + dy;
          if (qx < 0 || qy < 0 || qx >= t.nx_ || qy >= t.ny_) continue;
          const float v = top[size_t(qy) * t.nx_ + qx];
          if (v > 0) lowest = std::min(lowest, v);
        }
      if (lowest == HUGE_VALF) continue;
      const double thr = std::max(p.floorM, p.fraction * double(lowest));
      t.thr_[size_t(cy) * t.nx_ + cx] = float(thr);
    }
  // The range of at() (the floor everywhere off the cells): what lets a caller skip the lookup for most points.
  t.lowest_ = p.floorM, t.highest_ = p.floorM;
  for (float v : t.thr_) t.highest_ = std::max(t.highest_, double(v));
  progress.check(0.2, "canopy tops");
  return t;
}

}  // namespace cc
