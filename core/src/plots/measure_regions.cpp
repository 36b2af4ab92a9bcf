// Heights of regions over their own ground (seed 000 sections 3.3.3 and 3.4): each region (a plot box or any
// polygon), extended vertically, gets its own ground plane (least squares through the points at the field's ground
// level between the regions around it, or inside it where regions touch) and region heights. measurePlots and
// `heights --regions` both measure through here, so the same boxes give the same heights whatever they came from.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <Eigen/Dense>

#include "cropcloud/error.h"
#include "cropcloud/heights.h"
#include "cropcloud/parallel.h"
#include "cropcloud/plots.h"
#include "plots/region_members.h"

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

// The points of idx whose field height lies within the ground band, centred on centre. zLow/zHigh bound the
// field ground under idx (see groundBounds): points beyond the band around every bound are not ground without their
// costly bilinear height.
void bandPoints(const Map& map, const uint32_t* idx, size_t count, const GroundModel& field, double bandM,
                const Eigen::Vector2d& centre, std::vector<Eigen::Vector3d>& gp) {
  double zLow, zHigh;
  groundBounds(map, idx, count, field, zLow, zHigh);
  const double farBelow = zLow - bandM - 1e-3, farAbove = zHigh + bandM + 1e-3;
  gp.clear();
  for (size_t k = 0; k < count; ++k) {
    const Eigen::Vector3f& q = map.points[idx[k]];
    if (q.z() < farBelow || q.z() > farAbove || !(std::abs(field.heightOf(q)) < bandM)) continue;
    gp.emplace_back(q.x() - centre.x(), q.y() - centre.y(), q.z());
  }
}

// The ring's band points off the soil dropped, and the plane (its slope kept when keepSlope) fitted again: the edge
// leaves of a plot the box did not take, or of a short neighbour, fall in the band (10-20 cm over the soil) and
// lifted a 0.3 m plot's plane by 2-3 cm (p99 7 % low). Off: over 2.5 robust standard deviations (the residuals'
// MAD) from their median, never nearer than 1.25 cm (soil read to the millimetre keeps its spread).
void trimOffSoil(std::vector<Eigen::Vector3d>& gp, Eigen::Vector3d& abc, bool keepSlope) {
  std::vector<double> r(gp.size()), dev(gp.size());
  for (int round = 0; round < 3 && gp.size() >= 3; ++round) {
    for (size_t k = 0; k < gp.size(); ++k) r[k] = gp[k].z() - abc.dot(Eigen::Vector3d(gp[k].x(), gp[k].y(), 1));
    r.resize(gp.size());
    std::vector<double> sorted(r);
    std::nth_element(sorted.begin(), sorted.begin() + long(sorted.size() / 2), sorted.end());
    const double med = sorted[sorted.size() / 2];
    dev.resize(r.size());
    for (size_t k = 0; k < r.size(); ++k) dev[k] = std::abs(r[k] - med);
    sorted = dev;
    std::nth_element(sorted.begin(), sorted.begin() + long(sorted.size() / 2), sorted.end());
    const double limit = 2.5 * std::max(1.4826 * sorted[sorted.size() / 2], 0.005);
    std::vector<Eigen::Vector3d> kept;
    for (size_t k = 0; k < gp.size(); ++k)
      if (dev[k] <= limit) kept.push_back(gp[k]);
    if (kept.size() == gp.size() || kept.size() < 3) return;
    Eigen::Vector3d next = abc;
    if (keepSlope) {
      double c = 0;
      for (const auto& q : kept) c += q.z() - abc.x() * q.x() - abc.y() * q.y();
      next.z() = c / double(kept.size());
    } else if (!fitPlane(kept, next)) {
      return;
    }
    gp.swap(kept), abc = next;
  }
}

// The plane z = a x + b y + c (centred on centre) of a plot: through the ground between the plots when the ring
// holds enough of it; through its mean level at the field model's slope when it holds a few (the alleys of a sparse
// map: 8-29 ground points around a plot of a 330-point-per-plot trial left it to the box's own low points, which
// stood 6-9 cm above the soil of a short plot); else through the box's own points at ground level (seed 000).
bool plotPlane(const Map& map, const uint32_t* idx, size_t count, const uint32_t* ringIdx, size_t ringCount,
               const Eigen::Vector2d& centre, const GroundModel& field, const PlotMeasureParams& p,
               std::vector<Eigen::Vector3d>& gp, Eigen::Vector3d& abc) {
  bandPoints(map, ringIdx, ringCount, field, p.groundBandM, centre, gp);
  if (gp.size() >= std::max<size_t>(p.minRingGroundPoints, 3) && fitPlane(gp, abc)) {
    trimOffSoil(gp, abc, false);
    return true;
  }
  if (gp.size() >= std::max<size_t>(p.minRingOffsetPoints, 1)) {
    // The field's slope where it stands on the soil it was read from, the ring's points: under the box a sparse
    // map's field model rises 10-20 cm over the plot's lowest leaves, and its slope across the plot's middle
    // (+-1 m) tilted the plane by up to 10 % (residual 0.2 m over the ring; p99 of a 0.83 m plot 16 % high).
    std::vector<Eigen::Vector3d> onField(gp);
    for (auto& q : onField) q.z() = field.groundZAt(q.x() + centre.x(), q.y() + centre.y());
    Eigen::Vector3d slope;
    if (!fitPlane(onField, slope)) {
      constexpr double d = 1.0;  // collinear ring points: the field's slope over a plot's size
      slope.x() = (field.groundZAt(centre.x() + d, centre.y()) - field.groundZAt(centre.x() - d, centre.y())) / (2 * d);
      slope.y() = (field.groundZAt(centre.x(), centre.y() + d) - field.groundZAt(centre.x(), centre.y() - d)) / (2 * d);
    }
    double c = 0;
    for (const auto& q : gp) c += q.z() - slope.x() * q.x() - slope.y() * q.y();
    abc = {slope.x(), slope.y(), c / double(gp.size())};
    if (abc.allFinite()) {
      trimOffSoil(gp, abc, true);
      return true;
    }
  }
  bandPoints(map, idx, count, field, p.groundBandM, centre, gp);
  return gp.size() >= 3 && fitPlane(gp, abc);
}

// The threshold field only where it can decide: below its lowest value or above its highest a height is soil or
// canopy whatever the cell (most points; the lookup per point cost 30 % of the table on 5 M points).
inline bool isCanopy(const CanopyThreshold& t, double h, const Eigen::Vector3f& q) {
  if (h <= t.lowestM()) return false;
  if (h > t.highestM()) return true;
  return h > t.at(q.x(), q.y());
}

void measureOne(const Map& map, const uint32_t* idx, size_t count, const uint32_t* ringIdx, size_t ringCount,
                const Eigen::Vector2d& centreLocal, const GroundModel& field, const PlotMeasureParams& p,
                const CanopyThreshold& canopy, Scratch& scratch, RegionMeasurement& m) {
  m.nPoints = count;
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
    planeFitted = plotPlane(map, idx, count, ringIdx, ringCount, centreLocal, field, p, gp, abc);
    if (planeFitted) {
      const double norm = std::sqrt(1 + abc.x() * abc.x() + abc.y() * abc.y());
      double ss = 0;
      for (const auto& q : gp) ss += std::pow((q.z() - abc.dot(Eigen::Vector3d(q.x(), q.y(), 1))) / norm, 2);
      m.groundResidualM = std::sqrt(ss / double(gp.size()));
      for (size_t k = 0; k < count; ++k) {
        const Eigen::Vector3f& q = map.points[idx[k]];
        const double x = q.x() - centreLocal.x(), y = q.y() - centreLocal.y();
        h[k] = (q.z() - (abc.x() * x + abc.y() * y + abc.z())) / norm;
        m.nCanopyPoints += isCanopy(canopy, h[k], q);
      }
      groundLocalZ = abc.z();
    }
  }
  if (!planeFitted) {
    for (size_t k = 0; k < count; ++k) {
      const Eigen::Vector3f& q = map.points[idx[k]];
      h[k] = field.heightOf(q);
      m.nCanopyPoints += isCanopy(canopy, h[k], q);
    }
    double ss = 0;
    size_t n = 0;
    for (double v : h)
      if (std::abs(v) < p.groundBandM) ss += v * v, ++n;
    if (n > 0) m.groundResidualM = std::sqrt(ss / double(n));
  }
  m.groundZ = groundLocalZ + map.offset.z();
  // Seed 000 3.4.3: the heights are those of the points off the ground plane (a sward's low points are grass:
  // allPointHeights keeps them).
  std::vector<float>& above = scratch.above;
  above.clear();
  for (double v : h)
    if (v > p.groundBandM || p.allPointHeights) above.push_back(float(v));
  m.nHeightPoints = above.size();
  m.canopyCover = m.nPoints ? double(m.nCanopyPoints) / double(m.nPoints) : 0.0;
  m.hPercentiles.assign(p.percentiles.size(), std::numeric_limits<double>::quiet_NaN());
  if (above.empty()) return;
  HeightStatsParams hp;
  hp.percentiles = p.percentiles;
  hp.potHeightM = p.potHeightM;
  const HeightStats s = heightStatsOfValues(above, hp);
  m.hMax = s.maxM, m.hMean = s.meanM, m.hPercentiles = s.valuesM;
}

// What the user should know about regions and the map (a grid or polygons meant for another map, or in other
// units): regions off the map, larger than the map; none on it cannot be meant and is refused.
std::vector<std::string> mapExtentNotes(const Map& map, const std::vector<Region>& regions) {
  std::vector<std::string> notes;
  if (map.empty() || regions.empty()) return notes;
  float mx0 = HUGE_VALF, my0 = HUGE_VALF, mx1 = -HUGE_VALF, my1 = -HUGE_VALF;
  for (const auto& p : map.points)
    mx0 = std::min(mx0, p.x()), mx1 = std::max(mx1, p.x()), my0 = std::min(my0, p.y()), my1 = std::max(my1, p.y());
  const double mapW = double(mx1) - mx0, mapH = double(my1) - my0;
  size_t off = 0, larger = 0;
  std::string firstOff, firstLarger;
  for (const Region& r : regions) {
    double x0 = HUGE_VAL, y0 = HUGE_VAL, x1 = -HUGE_VAL, y1 = -HUGE_VAL;
    for (const Polygon& poly : r.polygons)
      for (const auto& q : poly.outer) {
        const Eigen::Vector2d l = q - map.offset.head<2>();
        x0 = std::min(x0, l.x()), x1 = std::max(x1, l.x()), y0 = std::min(y0, l.y()), y1 = std::max(y1, l.y());
      }
    if (x1 < mx0 || x0 > mx1 || y1 < my0 || y0 > my1) {
      if (off++ == 0) firstOff = r.id;
    } else if ((x1 - x0) * (y1 - y0) > mapW * mapH && (x1 - x0 >= mapW || y1 - y0 >= mapH)) {
      if (larger++ == 0) firstLarger = r.id;
    }
  }
  char ext[160];
  std::snprintf(ext, sizeof ext, "the map spans %.3f x %.3f (map units)", mapW, mapH);
  if (off == regions.size())
    throwProcessing("plot heights", "none of the " + std::to_string(regions.size()) +
                                        " plots lies on the map (" + ext + ")",
                    "are the plots (grid or polygons) for this map, in its coordinate system and units?");
  if (off > 0)
    notes.push_back(std::to_string(off) + " of the " + std::to_string(regions.size()) +
                    " plots lie off the map (first: " + firstOff + "): their rows are empty; " + ext);
  if (larger > 0)
    notes.push_back(std::to_string(larger) + " plot(s) are larger than the whole map (first: " + firstLarger + "; " +
                    ext + "): is the grid or are the polygons for this map, in its units?");
  return notes;
}

}  // namespace

RegionHeights measureRegions(const Map& map, const std::vector<Region>& regions, const GroundModel& field,
                             const PlotMeasureParams& p, Progress& progress) {
  for (double q : p.percentiles)
    if (!(q >= 0 && q <= 100)) throwUsage("--percentiles", "percentiles must be within 0..100");
  if (!(p.groundBandM > 0)) throwUsage("plot heights", "the ground band must be positive");
  if (!(p.groundRingM >= 0) || !std::isfinite(p.groundRingM))
    throwUsage("--ground-ring", "the ground ring around the plots must be zero or positive");
  if (!std::isfinite(p.potHeightM)) throwUsage("--pot-height", "must be a finite number");
  RegionHeights out;
  out.notes = mapExtentNotes(map, regions);
  const CanopyThreshold threshold = p.canopyThresholdM > 0 || map.empty()
                                        ? CanopyThreshold::fixed(p.canopyThresholdM > 0 ? p.canopyThresholdM : 1e300)
                                    : p.canopySplit ? *p.canopySplit
                                                    : localCanopyThreshold(map, field, p.canopy, progress);
  const double ringM = p.groundMode == PlotGroundMode::PlotPlane ? p.groundRingM : 0.0;
  const plots_detail::RegionMembers members =
      plots_detail::assignRegionMembers(map, regions, ringM, p.threads, progress);
  out.regions.resize(regions.size());
  // Regions are independent: each chunk is one region and writes only its own row; scratch is per worker.
  std::vector<Scratch> scratch(chunkWorkers(regions.size(), 1, p.threads));
  const ChunkRun run{p.threads, &progress, "plot heights", 0.5, 1.0};
  parallelChunks(regions.size(), 1, run, [&](unsigned worker, size_t i, size_t, const std::atomic<bool>&) {
    const Eigen::Vector2d centre = regionCentroid(regions[i]) - map.offset.head<2>();
    measureOne(map, members.inside.of(i), members.inside.size(i), members.ring.of(i), members.ring.size(i), centre,
               field, p, threshold, scratch[worker], out.regions[i]);
  });
  return out;
}

}  // namespace cc
