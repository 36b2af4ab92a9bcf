// Per-plot extraction and heights (seed 000 sections 3.3.3 and 3.4): each enabled box, extended vertically, gets its
// own ground plane (least squares through the points at the field's ground level inside it) and region heights.
#include <algorithm>
#include <cmath>
#include <limits>
#include <Eigen/Dense>

#include "cropcloud/error.h"
#include "cropcloud/heights.h"
#include "cropcloud/plots.h"
#include "plots/plot_geometry.h"

namespace cc {
namespace {

struct Frame {
  Eigen::Vector2d o, u, v;
};

// Members of every cell (row-major index), all z. A point may belong to several boxes when boxes overlap.
std::vector<Indices> assignPoints(const Map& map, const PlotGrid& g, Progress& progress) {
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
  std::vector<Indices> members(g.cellCount());
  for (size_t i = 0; i < map.size(); ++i) {
    if ((i & 0xFFFFF) == 0) progress.check(0.5 * double(i) / double(map.size()), "points in plots");
    const Eigen::Vector2d d = Eigen::Vector2d(map.points[i].x(), map.points[i].y()) - f.o;
    const double pu = d.dot(f.u), pv = d.dot(f.v);
    const int c0 = int(std::floor(pu / g.colPitchM)), r0 = int(std::floor(pv / g.rowPitchM));
    for (int r = std::max(0, r0 - reachR); r <= std::min(g.rows - 1, r0 + reachR); ++r)
      for (int c = std::max(0, c0 - reachC); c <= std::min(g.cols - 1, c0 + reachC); ++c) {
        const size_t k = size_t(r) * g.cols + c;
        if (!g.isEnabled(r, c)) continue;
        const double a = pu - lo[k].x(), b = pv - lo[k].y();
        if (a >= 0 && a <= g.plotLengthM && b >= 0 && b <= g.plotWidthM) members[k].push_back(uint32_t(i));
      }
  }
  return members;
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

void measureOne(const Map& map, const Indices& idx, const GroundModel& field, const PlotMeasureParams& p,
                double canopyM, PlotMeasurement& m) {
  m.nPoints = idx.size();
  const Eigen::Vector2d centreLocal = m.cell.centre - map.offset.head<2>();
  std::vector<double> h(idx.size());
  for (size_t k = 0; k < idx.size(); ++k) h[k] = field.heightOf(map.points[idx[k]]);
  double groundLocalZ = field.groundZAt(centreLocal.x(), centreLocal.y());
  if (p.groundMode == PlotGroundMode::PlotPlane) {
    std::vector<Eigen::Vector3d> gp;
    for (size_t k = 0; k < idx.size(); ++k)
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
      for (size_t k = 0; k < idx.size(); ++k) {
        const Eigen::Vector3f& q = map.points[idx[k]];
        const double x = q.x() - centreLocal.x(), y = q.y() - centreLocal.y();
        h[k] = (q.z() - (abc.x() * x + abc.y() * y + abc.z())) / norm;
      }
      groundLocalZ = abc.z();
    }
  }
  if (std::isnan(m.groundResidualM)) {
    double ss = 0;
    size_t n = 0;
    for (double v : h)
      if (std::abs(v) < p.groundBandM) ss += v * v, ++n;
    if (n > 0) m.groundResidualM = std::sqrt(ss / double(n));
  }
  m.groundZ = groundLocalZ + map.offset.z();
  // Seed 000 3.4.3: the heights are those of the points off the ground plane.
  std::vector<float> above;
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
  const std::vector<Indices> members = assignPoints(map, grid, progress);
  const std::vector<PlotCell> cells = enabledPlots(grid);
  t.plots.resize(cells.size());
  for (size_t i = 0; i < cells.size(); ++i) {
    progress.check(0.5 + 0.5 * double(i) / double(cells.size()), "plot heights");
    PlotMeasurement& m = t.plots[i];
    m.cell = cells[i];
    const size_t k = size_t(m.cell.row - 1) * grid.cols + size_t(m.cell.col - 1);
    measureOne(map, members[k], field, p, t.canopyThresholdM, m);
    m.densityPerM2 = double(m.nPoints) / (grid.plotLengthM * grid.plotWidthM);
    m.empty = m.nCanopyPoints == 0;
    if (!confidence.empty()) m.confidence = confidence[k];
  }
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
