// Plant positions as XY density peaks of the canopy (see cluster.h): a sparse raster of point counts, counts
// summed over a disk of coreRadiusM, greedy non-maximum suppression, weak peaks (leaf bends, fragments) dropped.
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "cropcloud/cluster.h"
#include "cropcloud/error.h"

namespace cc {

namespace {

struct Cell {
  int64_t ix, iy;
};

int64_t key(int64_t ix, int64_t iy) { return (ix << 32) ^ (iy & 0xffffffff); }

void validate(const StemPeakParams& p, const Indices& idx) {
  auto positive = [](double v, const char* name) {
    if (!(v > 0) || !std::isfinite(v)) throwUsage(name, "must be a positive finite distance in metres");
  };
  positive(p.plantingDistanceM, "plantingDistanceM");
  positive(p.cellM, "cellM");
  positive(p.coreRadiusM, "coreRadiusM");
  if (!(p.suppressFraction > 0 && p.suppressFraction <= 1)) throwUsage("suppressFraction", "must be in (0, 1]");
  if (!(p.minSupportFraction >= 0 && p.minSupportFraction <= 1))
    throwUsage("minSupportFraction", "must be in [0, 1]");
  if (idx.empty()) throwUsage("selection", "no canopy points to detect plants in");
}

}  // namespace

StemPeaks detectStemPeaks(const Map& map, const Indices& idx, const StemPeakParams& p, Progress& progress) {
  validate(p, idx);
  // Raster of point counts; points are kept per cell so the core sums and centroids need no second search.
  std::unordered_map<int64_t, std::vector<uint32_t>> grid;
  std::vector<Cell> cells;
  for (uint32_t i : idx) {
    const Eigen::Vector3f& q = map.points[i];
    const int64_t ix = int64_t(std::floor(q.x() / p.cellM)), iy = int64_t(std::floor(q.y() / p.cellM));
    auto& v = grid[key(ix, iy)];
    if (v.empty()) cells.push_back({ix, iy});
    v.push_back(i);
  }
  progress.check(0.2, "stem peaks: raster");
  const int64_t r = int64_t(std::ceil(p.coreRadiusM / p.cellM));
  const double r2 = (p.coreRadiusM / p.cellM + 0.5) * (p.coreRadiusM / p.cellM + 0.5);
  auto forDisk = [&](const Cell& c, int64_t rad, double rad2, auto&& f) {
    for (int64_t dy = -rad; dy <= rad; ++dy)
      for (int64_t dx = -rad; dx <= rad; ++dx) {
        if (double(dx * dx + dy * dy) > rad2) continue;
        auto it = grid.find(key(c.ix + dx, c.iy + dy));
        if (it != grid.end()) f(it->second);
      }
  };
  std::vector<size_t> sum(cells.size(), 0);
  for (size_t k = 0; k < cells.size(); ++k) {
    forDisk(cells[k], r, r2, [&](const std::vector<uint32_t>& v) { sum[k] += v.size(); });
    if (k % 4096 == 0) progress.check(0.2 + 0.4 * double(k) / double(cells.size()), "stem peaks: density");
  }
  // Strongest first; ties by cell coordinates so the result does not depend on hash order.
  std::vector<size_t> order(cells.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    if (sum[a] != sum[b]) return sum[a] > sum[b];
    return cells[a].iy != cells[b].iy ? cells[a].iy < cells[b].iy : cells[a].ix < cells[b].ix;
  });
  const double suppress = p.suppressFraction * p.plantingDistanceM;
  std::vector<size_t> peaks;
  std::unordered_map<int64_t, std::vector<size_t>> peakCells;  // accepted peaks bucketed by the suppress radius
  auto bucket = [&](size_t k, int64_t d[2]) {
    d[0] = int64_t(std::floor(double(cells[k].ix) * p.cellM / suppress));
    d[1] = int64_t(std::floor(double(cells[k].iy) * p.cellM / suppress));
  };
  for (size_t k : order) {
    if (sum[k] < p.minPoints) break;
    int64_t b[2];
    bucket(k, b);
    bool free = true;
    for (int64_t dy = -1; dy <= 1 && free; ++dy)
      for (int64_t dx = -1; dx <= 1 && free; ++dx) {
        auto it = peakCells.find(key(b[0] + dx, b[1] + dy));
        if (it == peakCells.end()) continue;
        for (size_t q : it->second) {
          const double ex = double(cells[k].ix - cells[q].ix) * p.cellM;
          const double ey = double(cells[k].iy - cells[q].iy) * p.cellM;
          if (ex * ex + ey * ey < suppress * suppress) free = false;
        }
      }
    if (free) {
      peaks.push_back(k);
      peakCells[key(b[0], b[1])].push_back(k);
    }
  }
  progress.check(0.7, "stem peaks: maxima");
  StemPeaks out;
  if (peaks.empty()) return out;
  // Weak leaf peaks outnumber plants (seed 004's maize: ~1.8 per plant), so the reference is a high percentile of
  // the peak supports, not the median.
  std::vector<size_t> supports;
  for (size_t q : peaks) supports.push_back(sum[q]);
  const size_t at = std::min(supports.size() - 1, size_t(0.9 * double(supports.size())));
  std::nth_element(supports.begin(), supports.begin() + at, supports.end());
  const double minSupport = p.minSupportFraction * double(supports[at]);
  std::vector<Eigen::Vector2d> centres;
  for (size_t q : peaks) {
    if (double(sum[q]) < minSupport) { ++out.rejectedWeak; continue; }
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    size_t n = 0;
    forDisk(cells[q], r, r2, [&](const std::vector<uint32_t>& v) {
      for (uint32_t i : v) { c += map.points[i].cast<double>(); ++n; }
    });
    c /= double(n);
    centres.push_back(c.head<2>());
    out.positions.push_back(c + map.offset);
    out.support.push_back(n);
  }
  // Members: a plant's leaves reach about half a planting distance; farther points belong to no plant.
  out.members.resize(centres.size());
  const double reach2 = 0.25 * p.plantingDistanceM * p.plantingDistanceM;
  const double reachCell = 0.5 * p.plantingDistanceM;
  std::unordered_map<int64_t, std::vector<size_t>> byCell;
  for (size_t k = 0; k < centres.size(); ++k)
    byCell[key(int64_t(std::floor(centres[k].x() / reachCell)), int64_t(std::floor(centres[k].y() / reachCell)))]
        .push_back(k);
  for (uint32_t i : idx) {
    const Eigen::Vector2d q = map.points[i].head<2>().cast<double>();
    const int64_t cx = int64_t(std::floor(q.x() / reachCell)), cy = int64_t(std::floor(q.y() / reachCell));
    size_t best = centres.size();
    double bestD = reach2;
    for (int64_t dy = -1; dy <= 1; ++dy)
      for (int64_t dx = -1; dx <= 1; ++dx) {
        auto it = byCell.find(key(cx + dx, cy + dy));
        if (it == byCell.end()) continue;
        for (size_t k : it->second) {
          const double d = (q - centres[k]).squaredNorm();
          if (d < bestD || (d == bestD && k < best)) { bestD = d; best = k; }
        }
      }
    if (best < centres.size()) out.members[best].push_back(i);
  }
  // With a planting distance below twice the core radius a peak can lose all its points to a neighbour.
  size_t kept = 0;
  for (size_t k = 0; k < out.members.size(); ++k) {
    if (out.members[k].empty()) { ++out.rejectedWeak; continue; }
    if (kept != k) {
      out.members[kept] = std::move(out.members[k]);
      out.positions[kept] = out.positions[k];
      out.support[kept] = out.support[k];
    }
    ++kept;
  }
  out.members.resize(kept);
  out.positions.resize(kept);
  out.support.resize(kept);
  progress.check(1.0, "stem peaks: members");
  return out;
}

}  // namespace cc
