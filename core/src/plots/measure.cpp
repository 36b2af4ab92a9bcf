// Per-plot extraction and heights (seed 000 sections 3.3.3 and 3.4): each enabled box, extended vertically, gets its
// own ground plane (least squares through the points at the field's ground level between the plots around it, or
// inside it where plots touch) and region heights.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <Eigen/Dense>

#include "cropcloud/error.h"
#include "cropcloud/heights.h"
#include "cropcloud/plots.h"
#include "common/parallel.h"
#include "plots/plot_geometry.h"
#include "plots/plot_members.h"

namespace cc {
namespace {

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

// Least-squares plane through the points of idx whose field height lies within the ground band, centred on
// centre; false when fewer than minPoints or degenerate. zLow/zHigh bound the field ground under idx (see
// groundBounds): points beyond the band around every bound are not ground without their costly bilinear height.
bool bandPlane(const Map& map, const uint32_t* idx, size_t count, const GroundModel& field, double bandM,
               const Eigen::Vector2d& centre, size_t minPoints, std::vector<Eigen::Vector3d>& gp,
               Eigen::Vector3d& abc) {
  double zLow, zHigh;
  groundBounds(map, idx, count, field, zLow, zHigh);
  const double farBelow = zLow - bandM - 1e-3, farAbove = zHigh + bandM + 1e-3;
  gp.clear();
  for (size_t k = 0; k < count; ++k) {
    const Eigen::Vector3f& q = map.points[idx[k]];
    if (q.z() < farBelow || q.z() > farAbove || !(std::abs(field.heightOf(q)) < bandM)) continue;
    gp.emplace_back(q.x() - centre.x(), q.y() - centre.y(), q.z());
  }
  return gp.size() >= std::max<size_t>(minPoints, 3) && fitPlane(gp, abc);
}

void measureOne(const Map& map, const uint32_t* idx, size_t count, const uint32_t* ringIdx, size_t ringCount,
                const GroundModel& field, const PlotMeasureParams& p, const CanopyThreshold& canopy, Scratch& scratch,
                PlotMeasurement& m) {
  m.nPoints = count;
  const Eigen::Vector2d centreLocal = m.cell.centre - map.offset.head<2>();
  std::vector<double>& h = scratch.h;
  h.resize(count);
  double groundLocalZ = field.groundZAt(centreLocal.x(), centreLocal.y());
  bool planeFitted = false;
  if (p.groundMode == PlotGroundMode::PlotPlane) {
    // The ground between plots first: under the canopy the band also holds low leaves and stems, which lift a
    // plane through the box's own points by 1-2.5 cm on the wheat scenes (more where little soil shows). Touching
    // plots leave no ring: then the box's own points, as seed 000 fitted them.
    std::vector<Eigen::Vector3d>& gp = scratch.gp;
    Eigen::Vector3d abc;
    planeFitted = bandPlane(map, ringIdx, ringCount, field, p.groundBandM, centreLocal, p.minRingGroundPoints, gp,
                            abc) ||
                  bandPlane(map, idx, count, field, p.groundBandM, centreLocal, 3, gp, abc);
    if (planeFitted) {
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
    }
  }
  if (!planeFitted) {
    for (size_t k = 0; k < count; ++k) h[k] = field.heightOf(map.points[idx[k]]);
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
  for (size_t k = 0; k < count; ++k) {
    const double v = h[k];
    if (v > p.groundBandM) above.push_back(float(v));
    const Eigen::Vector3f& q = map.points[idx[k]];
    if (v > canopy.at(q.x(), q.y())) ++m.nCanopyPoints;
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
  if (!(p.groundRingM >= 0) || !std::isfinite(p.groundRingM))
    throwUsage("plot heights", "the ground ring around the plots must be zero or positive");
  if (!confidence.empty() && confidence.size() != grid.cellCount())
    throwUsage("plot heights", "confidence must have rows*cols entries");
  PlotTable t;
  t.percentiles = p.percentiles;
  t.groundMethod = field.method + (p.groundMode == PlotGroundMode::PlotPlane ? "+plot-plane" : "");
  t.crs = grid.crs.empty() ? map.crs : grid.crs;
  t.canopyThresholdM = p.canopyThresholdM > 0 ? p.canopyThresholdM : 0.0;
  const CanopyThreshold threshold = p.canopyThresholdM > 0 || map.empty()
                                        ? CanopyThreshold::fixed(p.canopyThresholdM > 0 ? p.canopyThresholdM : 1e300)
                                        : localCanopyThreshold(map, field, p.canopy, progress);
  const double ringM = p.groundMode == PlotGroundMode::PlotPlane ? p.groundRingM : 0.0;
  const plots_detail::PlotMembers members = plots_detail::assignPlotMembers(map, grid, ringM, p.threads, progress);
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
      measureOne(map, members.box.of(k), members.box.size(k), members.ring.of(k), members.ring.size(k), field, p,
                 threshold, scratch, m);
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
