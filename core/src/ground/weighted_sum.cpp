// The `weighted-sum` ground model of seed 003 (soil/plant separation on ridged cabbage strips); see ground.h.
#include <algorithm>
#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/ground.h"
#include "ground/inverse_distance_sums.h"
#include "ground/dtm_grid.h"
#include "ground/plane_fit.h"

namespace cc {
namespace {

double percentileOf(std::vector<float> v, double pct) {
  const size_t k = std::min(v.size() - 1, size_t(pct / 100.0 * (v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

// Mean z of the soil points per cell (node at the cell centre), gaps filled.
GroundModel soilGrid(const Map& map, const Indices& idx, const std::vector<uint8_t>& soil, double cell) {
  float lox = INFINITY, loy = INFINITY, hix = -INFINITY, hiy = -INFINITY;
  for (uint32_t i : idx) {
    const auto& p = map.points[i];
    lox = std::min(lox, p.x()), hix = std::max(hix, p.x()), loy = std::min(loy, p.y()), hiy = std::max(hiy, p.y());
  }
  // Checked in floating point first: the node counts of a tiny cell overflow an int.
  if ((double(hix - lox) / cell + 1) * (double(hiy - loy) / cell + 1) > 5e7)
    throwUsage("--cell", "the ground grid cell is too small for the map's extent (more than 50 million nodes)");
  const int nx = int((hix - lox) / cell) + 1, ny = int((hiy - loy) / cell) + 1;
  std::vector<double> sum(size_t(nx) * ny, 0);
  std::vector<uint32_t> count(sum.size(), 0);
  for (uint32_t i : idx) {
    if (!soil[i]) continue;
    const auto& p = map.points[i];
    const size_t c = size_t(std::min(int((p.y() - loy) / cell), ny - 1)) * nx + std::min(int((p.x() - lox) / cell), nx - 1);
    sum[c] += p.z(), ++count[c];
  }
  detail::Raster r(nx, ny, NAN);
  for (size_t c = 0; c < sum.size(); ++c)
    if (count[c]) r.v[c] = float(sum[c] / count[c]);
  detail::fillGaps(r);
  GroundModel g;
  g.kind = GroundModel::Kind::Grid;
  g.cellM = cell;
  g.x0 = lox + 0.5 * cell, g.y0 = loy + 0.5 * cell;
  g.nx = nx, g.ny = ny;
  g.gridZ = std::move(r.v);
  return g;
}

}  // namespace

GroundModel fitWeightedSum(const Map& map, const Indices& idx, const WeightedSumParams& p, Progress& progress) {
  const std::string stage = "weighted-sum";
  detail::requireSelection(map, idx, stage);
  if (!(p.radiusM > 0) || !std::isfinite(p.radiusM)) throwUsage("--radius", "the neighbourhood radius must be > 0");
  if (!(p.lowPercentile >= 0 && p.lowPercentile < p.highPercentile && p.highPercentile < 100))
    throwUsage("--percentiles", "need 0 <= low percentile < high percentile < 100");
  if (!(p.threshold > 0) || !std::isfinite(p.threshold)) throwUsage("--threshold", "the threshold must be > 0");
  if (!(p.baseZPercentile >= 0 && p.baseZPercentile <= 100)) throwUsage("--base", "the base percentile is 0-100");
  if (!(p.gridCellM > 0) || !std::isfinite(p.gridCellM)) throwUsage("--cell", "the ground grid cell must be > 0");
  if (idx.size() < 10) throwProcessing(stage, "too few points (" + std::to_string(idx.size()) + ") for a J curve");

  std::vector<float> z(idx.size());
  for (size_t k = 0; k < idx.size(); ++k) z[k] = map.points[idx[k]].z();
  const double base = percentileOf(z, p.baseZPercentile);

  std::vector<float> h2(idx.size());
  for (size_t k = 0; k < idx.size(); ++k) {
    const double h = std::max(0.0, double(z[k]) - base);
    h2[k] = float(h * h);
  }
  std::vector<float>().swap(z);
  detail::InverseDistanceSumParams sp;
  sp.radiusM = p.radiusM;
  sp.floorM = p.radiusM / 100;
  const std::vector<double> J = detail::inverseDistanceSums(map, idx, h2, sp, progress, "weighted sums", 0, 0.8);

  std::vector<double> sorted = J;
  std::sort(sorted.begin(), sorted.end());
  const size_t n = sorted.size();
  const size_t a = size_t(p.lowPercentile / 100 * (n - 1)), b = size_t(p.highPercentile / 100 * (n - 1));
  const double slope = b > a ? (sorted[b] - sorted[a]) / double(b - a) : 0.0;
  // The curve's own soil level makes the threshold unit- and density-free (J ~ length x neighbour count).
  const double scale = std::max(sorted[b], 1e-300);
  double cut = sorted.back() + 1;  // no departure from the line: everything is soil
  for (size_t s = a; s < n; ++s)
    if (sorted[s] - (sorted[a] + slope * double(s - a)) > p.threshold * scale) {
      cut = sorted[s];
      break;
    }
  std::vector<uint8_t> soil(map.size(), 0);
  for (size_t k = 0; k < idx.size(); ++k) soil[idx[k]] = J[k] < cut;
  progress.check(0.9, "soil surface");

  GroundModel g = soilGrid(map, idx, soil, p.gridCellM);
  g.method = stage;
  Indices ground;
  for (uint32_t i : idx)
    if (soil[i]) ground.push_back(i);
  detail::finishModel(g, map, ground);
  return g;
}

}  // namespace cc
