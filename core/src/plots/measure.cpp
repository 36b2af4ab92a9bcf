// Per-plot extraction and heights (seed 000 sections 3.3.3 and 3.4): each enabled box, extended vertically, gets its
// own ground plane (least squares through the points at the field's ground level inside it) and region heights.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <Eigen/Dense>

#include "cropcloud/error.h"
#include "cropcloud/heights.h"
#include "cropcloud/plots.h"
#include "common/parallel.h"
#include "common/scratch_array.h"
#include "plots/plot_geometry.h"

namespace cc {
namespace {

struct Frame {
  Eigen::Vector2d o, u, v;
};

// Members of every cell (row-major index), all z, in ascending point order: members.values[start[k] ..
// start[k + 1]). A point may belong to several boxes when boxes overlap. Each point is tested against only the
// boxes that reach its pitch bin (listed once per bin, with a margin far above rounding), with the same box test
// as always; parts of the map run in parallel and are merged in point order.
struct Members {
  detail::ScratchArray<uint32_t> values;
  std::vector<size_t> start;
  size_t size(size_t k) const { return start[k + 1] - start[k]; }
};

Members assignPoints(const Map& map, const PlotGrid& g, unsigned threads, Progress& progress) {
  Frame f;
  f.o = g.origin - map.offset.head<2>();
  f.u = {std::cos(g.angleRad), std::sin(g.angleRad)};
  f.v = {-f.u.y(), f.u.x()};
  double maxNudge = 0;
  for (const auto& n : g.nudges) maxNudge = std::max(maxNudge, n.norm());
  const int reachC = 1 + int(std::ceil((maxNudge + std::max(0.0, g.plotLengthM - g.colPitchM)) / g.colPitchM));
  const int reachR = 1 + int(std::ceil((maxNudge + std::max(0.0, g.plotWidthM - g.rowPitchM)) / g.rowPitchM));
  std::vector<Eigen::Vector2d> lo(g.cellCount());
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      const Eigen::Vector2d n = g.nudge(r, c);
      lo[size_t(r) * g.cols + c] = {c * g.colPitchM + n.dot(f.u), r * g.rowPitchM + n.dot(f.v)};
    }
  // Bins (r0, c0) for r0 in [-reachR, rows - 1 + reachR] (beyond them the search window holds no box), and one
  // more on each side for points placed there by rounding.
  const int binR0 = -reachR - 1, binC0 = -reachC - 1;
  const int binRows = g.rows + 2 * reachR + 2, binCols = g.cols + 2 * reachC + 2;
  const double margin = 1e-6 * (g.colPitchM + g.rowPitchM) + 1e-9;
  const double invColPitch = 1.0 / g.colPitchM, invRowPitch = 1.0 / g.rowPitchM;
  std::vector<uint32_t> binStart(size_t(binRows) * binCols + 1, 0), binBoxes;
  for (int br = 0; br < binRows; ++br)
    for (int bc = 0; bc < binCols; ++bc) {
      const int r0 = br + binR0, c0 = bc + binC0;
      const double u0 = c0 * g.colPitchM - margin, u1 = (c0 + 1) * g.colPitchM + margin;
      const double v0 = r0 * g.rowPitchM - margin, v1 = (r0 + 1) * g.rowPitchM + margin;
      // The search window one wider than the exact floor's: a point's bin below may be off by one at a border.
      for (int r = std::max(0, r0 - reachR - 1); r <= std::min(g.rows - 1, r0 + reachR + 1); ++r)
        for (int c = std::max(0, c0 - reachC - 1); c <= std::min(g.cols - 1, c0 + reachC + 1); ++c) {
          const size_t k = size_t(r) * g.cols + c;
          if (!g.isEnabled(r, c)) continue;
          if (lo[k].x() > u1 || lo[k].x() + g.plotLengthM < u0 || lo[k].y() > v1 || lo[k].y() + g.plotWidthM < v0)
            continue;
          binBoxes.push_back(uint32_t(k));
        }
      binStart[size_t(br) * binCols + bc + 1] = uint32_t(binBoxes.size());
    }
  struct Part {
    detail::ScratchArray<uint64_t> tagged;  // cell << 32 | point
    size_t used = 0;
    std::vector<size_t> count;
  };
  const size_t n = map.size(), cells = g.cellCount();
  constexpr size_t kBlock = size_t(1) << 18;
  const unsigned parts = detail::partCount(threads, n, kBlock);
  std::vector<Part> ps(parts);
  detail::runParts(parts, [&](unsigned part, const std::atomic<bool>& stop) {
    const size_t a = n * part / parts, b = n * (part + 1) / parts;
    Part& P = ps[part];
    P.count.assign(cells, 0);
    P.tagged = detail::ScratchArray<uint64_t>(b - a + 1024);
    for (size_t i = a; i < b && !stop; ++i) {
      if (part == 0 && ((i - a) & 0xFFFFF) == 0) progress.check(0.5 * double(i - a) / double(b - a), "points in plots");
      const Eigen::Vector2d d = Eigen::Vector2d(map.points[i].x(), map.points[i].y()) - f.o;
      const double pu = d.dot(f.u), pv = d.dot(f.v);
      // Multiplying by the inverse pitch may put a point within rounding of a bin border in the neighbour bin,
      // whose list holds the same boxes there (bins overlap by the margin).
      const double bu = pu * invColPitch - binC0, bv = pv * invRowPitch - binR0;
      if (!(bu >= 0 && bv >= 0 && bu < binCols && bv < binRows)) continue;
      const size_t bin = size_t(bv) * binCols + size_t(bu);
      for (uint32_t e = binStart[bin]; e < binStart[bin + 1]; ++e) {
        const size_t k = binBoxes[e];
        const double a0 = pu - lo[k].x(), b0 = pv - lo[k].y();
        if (a0 >= 0 && a0 <= g.plotLengthM && b0 >= 0 && b0 <= g.plotWidthM) {
          if (P.used == P.tagged.size()) P.tagged.grow(P.used + 1, P.used);
          P.tagged[P.used++] = uint64_t(k) << 32 | uint64_t(i);
          ++P.count[k];
        }
      }
    }
  });
  Members m;
  m.start.assign(cells + 1, 0);
  for (size_t k = 0; k < cells; ++k) {
    size_t total = 0;
    for (const Part& P : ps) total += P.count[k];
    m.start[k + 1] = m.start[k] + total;
  }
  m.values = detail::ScratchArray<uint32_t>(m.start[cells]);
  detail::runParts(parts, [&](unsigned part, const std::atomic<bool>&) {
    std::vector<size_t> at(m.start.begin(), m.start.end() - 1);
    for (unsigned q = 0; q < part; ++q)
      for (size_t k = 0; k < cells; ++k) at[k] += ps[q].count[k];
    const Part& P = ps[part];
    for (size_t e = 0; e < P.used; ++e) m.values[at[P.tagged[e] >> 32]++] = uint32_t(P.tagged[e]);
  });
  return m;
}

// Least-squares plane z = a x + b y + c through pts (local frame, centred on centre); false when degenerate.
bool fitPlane(const std::vector<Eigen::Vector3d>& pts, Eigen::Vector3d& abc) {
  if (pts.size() < 3) return false;
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (const auto& p : pts) {
    const Eigen::Vector3d row(p.x(), p.y(), 1.0);
    A += row * row.transpose();
    rhs += row * p.z();
  }
  Eigen::LDLT<Eigen::Matrix3d> ldlt(A);
  if (ldlt.info() != Eigen::Success || std::abs(A.determinant()) < 1e-9 * std::pow(A.trace(), 3)) return false;
  abc = ldlt.solve(rhs);
  return abc.allFinite();
}

// Range of the ground z a grid model can give under the points idx: the nodes GroundModel::groundZAt would
// interpolate for any point in their bounding box (its index arithmetic, which is monotone in x and y), since a
// bilinear value lies between its four nodes. Unbounded for a plane or an empty grid.
void groundBounds(const Map& map, const uint32_t* idx, size_t count, const GroundModel& g, double& zLow,
                  double& zHigh) {
  zLow = -HUGE_VAL, zHigh = HUGE_VAL;
  if (g.kind != GroundModel::Kind::Grid || g.nx <= 0 || g.ny <= 0 || g.gridZ.size() < size_t(g.nx) * g.ny) return;
  float xa = HUGE_VALF, ya = HUGE_VALF, xb = -HUGE_VALF, yb = -HUGE_VALF;
  for (size_t k = 0; k < count; ++k) {
    const Eigen::Vector3f& q = map.points[idx[k]];
    xa = std::min(xa, q.x()), xb = std::max(xb, q.x()), ya = std::min(ya, q.y()), yb = std::max(yb, q.y());
  }
  auto node = [](double v, double v0, double cell, int n) {
    const double f = std::clamp((v - v0) / cell, 0.0, double(n - 1));
    return std::min(int(f), std::max(n - 2, 0));
  };
  const int i0 = node(xa, g.x0, g.cellM, g.nx), i1 = std::min(node(xb, g.x0, g.cellM, g.nx) + 1, g.nx - 1);
  const int j0 = node(ya, g.y0, g.cellM, g.ny), j1 = std::min(node(yb, g.y0, g.cellM, g.ny) + 1, g.ny - 1);
  float lo = HUGE_VALF, hi = -HUGE_VALF;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const float z = g.gridZ[size_t(j) * g.nx + i];
      lo = std::min(lo, z), hi = std::max(hi, z);
    }
  if (std::isfinite(lo) && std::isfinite(hi)) zLow = lo, zHigh = hi;
}

// Buffers one thread reuses from plot to plot: a fresh 300 KB vector per plot costs its page faults each time.
struct Scratch {
  std::vector<double> h;
  std::vector<Eigen::Vector3d> gp;
  std::vector<float> above;
};

void measureOne(const Map& map, const uint32_t* idx, size_t count, const GroundModel& field,
                const PlotMeasureParams& p, double canopyM, Scratch& scratch, PlotMeasurement& m) {
  m.nPoints = count;
  const Eigen::Vector2d centreLocal = m.cell.centre - map.offset.head<2>();
  std::vector<double>& h = scratch.h;
  h.resize(count);
  const bool plotPlane = p.groundMode == PlotGroundMode::PlotPlane;
  // With a plot plane, the field heights only pick the points within the ground band; a point whose z lies
  // beyond the band around every grid node its box can use is not among them, so its bilinear height (most of
  // the table's time: most points are canopy) waits until the plane fails, if ever. NaN marks it.
  double zLow = -HUGE_VAL, zHigh = HUGE_VAL;
  if (plotPlane && count > 0) groundBounds(map, idx, count, field, zLow, zHigh);
  const double farBelow = zLow - p.groundBandM - 1e-3, farAbove = zHigh + p.groundBandM + 1e-3;
  for (size_t k = 0; k < count; ++k) {
    const Eigen::Vector3f& q = map.points[idx[k]];
    h[k] = q.z() < farBelow || q.z() > farAbove ? std::numeric_limits<double>::quiet_NaN() : field.heightOf(q);
  }
  auto allHeights = [&] {
    for (size_t k = 0; k < count; ++k)
      if (std::isnan(h[k])) h[k] = field.heightOf(map.points[idx[k]]);
  };
  double groundLocalZ = field.groundZAt(centreLocal.x(), centreLocal.y());
  bool planeFitted = false;
  if (plotPlane) {
    std::vector<Eigen::Vector3d>& gp = scratch.gp;
    gp.clear();
    for (size_t k = 0; k < count; ++k)
      if (std::abs(h[k]) < p.groundBandM) {
        const Eigen::Vector3f& q = map.points[idx[k]];
        gp.emplace_back(q.x() - centreLocal.x(), q.y() - centreLocal.y(), q.z());
      }
    Eigen::Vector3d abc;
    if (fitPlane(gp, abc)) {
      const double norm = std::sqrt(1 + abc.x() * abc.x() + abc.y() * abc.y());
      double ss = 0;
      for (const auto& q : gp) ss += std::pow((q.z() - abc.dot(Eigen::Vector3d(q.x(), q.y(), 1))) / norm, 2);
      m.groundResidualM = std::sqrt(ss / double(gp.size()));
      for (size_t k = 0; k < count; ++k) {
        const Eigen::Vector3f& q = map.points[idx[k]];
        const double x = q.x() - centreLocal.x(), y = q.y() - centreLocal.y();
        h[k] = (q.z() - (abc.x() * x + abc.y() * y + abc.z())) / norm;
      }
      groundLocalZ = abc.z();
      planeFitted = true;
    }
  }
  if (!planeFitted) allHeights();
  if (std::isnan(m.groundResidualM)) {
    double ss = 0;
    size_t n = 0;
    for (double v : h)
      if (std::abs(v) < p.groundBandM) ss += v * v, ++n;
    if (n > 0) m.groundResidualM = std::sqrt(ss / double(n));
  }
  m.groundZ = groundLocalZ + map.offset.z();
  // Seed 000 3.4.3: the heights are those of the points off the ground plane.
  std::vector<float>& above = scratch.above;
  above.clear();
  for (double v : h) {
    if (v > p.groundBandM) above.push_back(float(v));
    if (v > canopyM) ++m.nCanopyPoints;
  }
  m.nHeightPoints = above.size();
  m.canopyCover = m.nPoints ? double(m.nCanopyPoints) / double(m.nPoints) : 0.0;
  m.hPercentiles.assign(p.percentiles.size(), std::numeric_limits<double>::quiet_NaN());
  if (above.empty()) return;
  HeightStatsParams hp;
  hp.percentiles = p.percentiles;
  const HeightStats s = heightStatsOfValues(above, hp);
  m.hMax = s.maxM, m.hMean = s.meanM, m.hPercentiles = s.valuesM;
}

void neighbourQa(const PlotGrid& g, double tol, std::vector<PlotMeasurement>& plots) {
  using plots_detail::convexIntersectionArea;
  auto box = [&](const PlotCell& c, double grow) {
    const Eigen::Vector2d u(std::cos(g.angleRad), std::sin(g.angleRad)), v(-u.y(), u.x());
    const Eigen::Vector2d a = u * (0.5 * g.plotLengthM + grow), b = v * (0.5 * g.plotWidthM + grow);
    return std::vector<Eigen::Vector2d>{c.centre - a - b, c.centre + a - b, c.centre + a + b, c.centre - a + b};
  };
  for (size_t i = 0; i < plots.size(); ++i)
    for (size_t j = i + 1; j < plots.size(); ++j) {
      const PlotCell &a = plots[i].cell, &b = plots[j].cell;
      if (std::abs(a.row - b.row) > 1 && std::abs(a.col - b.col) > 1) {
        const double reach = g.plotLengthM + g.plotWidthM + 2 * tol;
        if ((a.centre - b.centre).norm() > reach) continue;
      }
      if (convexIntersectionArea(box(a, 0), box(b, 0)) > 1e-6) {
        plots[i].overlapping = plots[j].overlapping = true;
      } else if (convexIntersectionArea(box(a, 0.5 * tol), box(b, 0.5 * tol)) > 0) {
        plots[i].touching = plots[j].touching = true;
      }
    }
}

}  // namespace

PlotTable measurePlots(const Map& map, const PlotGrid& gridIn, const GroundModel& field, const PlotMeasureParams& p,
                       Progress& progress, const std::vector<double>& confidence) {
  PlotGrid grid = gridIn;
  validatePlotGrid(grid);
  grid.normalise();
  for (double q : p.percentiles)
    if (!(q >= 0 && q <= 100)) throwUsage("--percentiles", "percentiles must be within 0..100");
  if (!(p.groundBandM > 0)) throwUsage("plot heights", "the ground band must be positive");
  if (!confidence.empty() && confidence.size() != grid.cellCount())
    throwUsage("plot heights", "confidence must have rows*cols entries");
  PlotTable t;
  t.percentiles = p.percentiles;
  t.groundMethod = field.method + (p.groundMode == PlotGroundMode::PlotPlane ? "+plot-plane" : "");
  t.crs = grid.crs.empty() ? map.crs : grid.crs;
  t.canopyThresholdM = p.canopyThresholdM > 0
                           ? p.canopyThresholdM
                           : (map.empty() ? 0.0 : deriveCanopyThreshold(map, field, p.canopyPercentile, p.canopyFraction));
  const Members members = assignPoints(map, grid, p.threads, progress);
  const std::vector<PlotCell> cells = enabledPlots(grid);
  t.plots.resize(cells.size());
  // Plots are independent: each part takes the next plot and writes only its own row.
  std::atomic<size_t> next{0};
  detail::runParts(detail::partCount(p.threads, cells.size(), 1), [&](unsigned part, const std::atomic<bool>& stop) {
    Scratch scratch;
    for (size_t i = next++; i < cells.size() && !stop; i = next++) {
      if (part == 0) progress.check(0.5 + 0.5 * double(i) / double(cells.size()), "plot heights");
      PlotMeasurement& m = t.plots[i];
      m.cell = cells[i];
      const size_t k = size_t(m.cell.row - 1) * grid.cols + size_t(m.cell.col - 1);
      measureOne(map, members.values.data() + members.start[k], members.size(k), field, p, t.canopyThresholdM,
                 scratch, m);
      m.densityPerM2 = double(m.nPoints) / (grid.plotLengthM * grid.plotWidthM);
      m.empty = m.nCanopyPoints == 0;
      if (!confidence.empty()) m.confidence = confidence[k];
    }
  });
  std::vector<double> dens;
  for (const auto& m : t.plots)
    if (!m.empty) dens.push_back(m.densityPerM2);
  if (!dens.empty()) {
    std::nth_element(dens.begin(), dens.begin() + long(dens.size() / 2), dens.end());
    const double median = dens[dens.size() / 2];
    for (auto& m : t.plots) m.lowDensity = m.densityPerM2 < p.lowDensityFraction * median;
  }
  neighbourQa(grid, p.touchToleranceM, t.plots);
  return t;
}

}  // namespace cc
