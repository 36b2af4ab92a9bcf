// Plot detection, seed 000 sections 3.3.1-3.3.3: canopy points, k-means, oriented boxes, voting, then the grid fit.
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>

#include "cropcloud/cluster.h"
#include "cropcloud/error.h"
#include "cropcloud/plots.h"
#include "plots/grid_fit.h"

namespace cc {
namespace {

using plots_detail::GridFit;

// Most populated bin of values (width w, optionally circular with period `period`), trying two bin offsets so a
// cluster of values on a bin edge is not split; returns the members' indices.
std::vector<size_t> vote(const std::vector<double>& vals, double w, double period) {
  std::vector<size_t> best;
  for (double off : {0.0, 0.5 * w}) {
    std::vector<std::vector<size_t>> bins;
    for (size_t i = 0; i < vals.size(); ++i) {
      double t = vals[i] + off;
      if (period > 0) t -= period * std::floor(t / period);
      const size_t b = size_t(std::max(0.0, std::floor(t / w)));
      if (b >= bins.size()) bins.resize(b + 1);
      bins[b].push_back(i);
    }
    for (auto& b : bins)
      if (b.size() > best.size()) best = b;
  }
  return best;
}

void validate(const Map& map, const PlotDetectParams& p) {
  if (map.empty()) throwProcessing("plot detection", "the map has no points");
  if (p.expectedCount < 0) throwUsage("--count", "the plot count must be positive");
  if (!std::isfinite(p.minHeightM)) throwUsage("--min-height", "must be a finite number");
  if ((p.rows > 0) != (p.cols > 0) || p.rows < 0 || p.cols < 0)
    throwUsage("--rows/--cols", "give both rows and cols (positive), or neither");
  if (p.rows > 0 && p.expectedCount > 0 && p.rows * p.cols < p.expectedCount)
    throwUsage("--rows/--cols", std::to_string(p.rows) + " x " + std::to_string(p.cols) + " cells cannot hold " +
                                    std::to_string(p.expectedCount) + " plots",
               "check --count, --rows and --cols");
  if (!(p.orientationBinRad > 0) || !(p.sizeBinM > 0) || !(p.profileBinM > 0))
    throwUsage("plot detection", "bin sizes must be positive");
  if (!(p.occupancyFraction > 0 && p.occupancyFraction < 1))
    throwUsage("plot detection", "occupancy fraction must be in (0, 1)");
}

PlotGrid toPlotGrid(const GridFit& f, const Map& map, const PlotDetectParams& p) {
  PlotGrid g;
  const Eigen::Vector2d u(std::cos(f.angleRad), std::sin(f.angleRad)), v(-u.y(), u.x());
  g.angleRad = f.angleRad;
  g.plotLengthM = f.u.extentM;
  g.plotWidthM = f.v.extentM;
  g.colPitchM = f.u.pitchM;
  g.rowPitchM = f.v.pitchM;
  g.rows = f.rows, g.cols = f.cols;
  const Eigen::Vector2d local = u * (f.u.centre0 + f.firstCol * f.u.pitchM - 0.5 * f.u.extentM) +
                                v * (f.v.centre0 + f.firstRow * f.v.pitchM - 0.5 * f.v.extentM);
  g.origin = local + map.offset.head<2>();
  g.numbering = p.numbering;
  g.startCorner = p.startCorner;
  g.enabled = f.occupied;
  g.nudges.assign(g.cellCount(), Eigen::Vector2d::Zero());
  g.crs = map.crs;
  return g;
}

// Per cell: Jaccard overlap (on sampled points) of the cell's points and the cluster holding most of them.
std::vector<double> cellConfidence(const GridFit& f, const std::vector<Eigen::Vector2d>& pts,
                                   const std::vector<int>& label, int k) {
  std::vector<std::pair<int, int>> pairs;
  std::vector<size_t> clusterSize(k, 0), cellSize(size_t(f.rows) * f.cols, 0);
  for (size_t i = 0; i < pts.size(); ++i) {
    ++clusterSize[label[i]];
    const int c = plots_detail::cellOfPoint(f, pts[i]);
    if (c < 0) continue;
    ++cellSize[c];
    pairs.emplace_back(c, label[i]);
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<double> conf(cellSize.size(), 0.0);
  for (size_t a = 0; a < pairs.size();) {
    size_t b = a;
    while (b < pairs.size() && pairs[b] == pairs[a]) ++b;
    const auto [cell, lab] = pairs[a];
    const double inter = double(b - a);
    const double j = inter / (double(cellSize[cell]) + double(clusterSize[lab]) - inter);
    conf[cell] = std::max(conf[cell], j);
    a = b;
  }
  return conf;
}

std::string metres(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f m", v);
  return b;
}

// An axis without a repeating gap holds one plot, or plots that touch: the canopy alone cannot tell. Given rows and
// cols, or a count that is a multiple of the plots along the other axis, the canopy there is divided evenly into
// touching plots; either way the user is told what was assumed (not where the user said there is one plot).
void layoutNotes(GridFit& f, const std::vector<Eigen::Vector2d>& pts, double angle, plots_detail::GridFitOptions o,
                 const PlotDetectParams& p, std::vector<std::string>& notes) {
  const bool oneU = !f.u.periodic, oneV = !f.v.periodic;
  if (!oneU && !oneV) return;
  const bool saidOne = (p.rows == 1 && p.cols == 1) || (p.rows <= 0 && p.expectedCount == 1);
  if (oneU && oneV && (p.rows <= 0 || saidOne)) {
    if (!saidOne)
      notes.push_back("no gap repeats along or across the rows: the canopy is read as a single plot (" +
                      metres(f.u.extentM) + " x " + metres(f.v.extentM) +
                      "); if plots touch, the grid cannot be read from the canopy: give --rows and --cols");
    return;
  }
  if (p.rows > 0) {
    o.splitU = oneU ? p.cols : 1, o.splitV = oneV ? p.rows : 1;
  } else if (oneU != oneV) {
    const int other = int(std::count(f.hasCanopy.begin(), f.hasCanopy.end(), 1));
    if (p.expectedCount > other && other > 0 && p.expectedCount % other == 0)
      (oneU ? o.splitU : o.splitV) = p.expectedCount / other;
  }
  const plots_detail::AxisFit before[2] = {f.u, f.v};
  if (o.splitU > 1 || o.splitV > 1) f = plots_detail::fitGrid(pts, angle, o);
  for (int a = 0; a < 2; ++a) {
    const bool one = a == 0 ? oneU : oneV;
    const int n = a == 0 ? o.splitU : o.splitV;
    if (!one || (a == 0 ? p.cols : p.rows) == 1) continue;  // a pitch there, or the user said one plot
    const char* axis = a == 0 ? "along the rows" : "across the rows";
    const double extent = before[a].extentM;
    if (n > 1) {
      notes.push_back(std::string("no gap repeats ") + axis + ": the plots there seem to touch; the canopy's " +
                      metres(extent) + " was divided evenly into " + std::to_string(n) + " plots of " +
                      metres(extent / n) + (p.rows > 0 ? " as --rows/--cols say" : " to match --count") +
                      ": check the boxes");
    } else {
      notes.push_back(std::string("no gap repeats ") + axis + ": read as " +
                      (a == 0 ? "one plot per row, " : "a single row of plots, ") + metres(extent) +
                      (a == 0 ? " long" : " wide") + " (no pitch to read there); if plots touch " + axis +
                      ", give --count or --rows/--cols");
    }
  }
}

// What the kept cells say: a count the canopy cannot hold is refused; plots kept with little canopy, and canopy
// left out by the count, are named.
void keptCellNotes(const GridFit& f, const PlotGrid& g, const PlotDetectParams& p, std::vector<std::string>& notes) {
  const int kept = int(std::count(f.occupied.begin(), f.occupied.end(), 1));
  if (p.expectedCount > 0 && kept < p.expectedCount)
    throwProcessing("--count", "the canopy shows no layout for " + std::to_string(p.expectedCount) +
                                   " plots (it holds " + std::to_string(kept) + " cells of a grid)",
                    "give --rows and --cols");
  int bare = 0;
  std::string little, left, holes;
  int nLittle = 0, nLeft = 0, nHoles = 0;
  auto add = [&](std::string& list, int& n, int r, int c) {
    if (++n <= 8) list += (list.empty() ? "" : " ") + plotId(r + 1, c + 1, g.rows, g.cols);
  };
  for (int r = 0; r < f.rows; ++r)
    for (int c = 0; c < f.cols; ++c) {
      const size_t k = size_t(r) * f.cols + c;
      if (f.occupied[k] && f.counts[k] == 0) ++bare;
      if (f.occupied[k] && !f.hasCanopy[k]) add(little, nLittle, r, c);
      if (!f.occupied[k] && f.hasCanopy[k]) add(left, nLeft, r, c);
      if (!f.occupied[k] && !f.hasCanopy[k] && p.expectedCount <= 0 && p.rows <= 0) add(holes, nHoles, r, c);
    }
  // More plots on bare ground than on canopy cannot be what the user meant (a count or a grid for another map).
  if (bare > kept - bare && (p.expectedCount > 0 || p.rows > 0))
    throwUsage(p.rows > 0 ? "--rows/--cols" : "--count",
               std::to_string(bare) + " of the " + std::to_string(kept) + " plots asked for would hold no canopy",
               "check the count, the rows and columns, and that the map is the trial's");
  const std::string why = p.expectedCount > 0 ? "as --count says"
                          : p.rows > 0        ? "as --rows/--cols says"
                                              : "as they lie between plots of the grid";
  if (nLittle > 0)
    notes.push_back(std::to_string(nLittle) + " plot(s) with little canopy kept, " + why + " (" + little +
                    (nLittle > 8 ? " ..." : "") + "); the table flags them (empty, low_density)" +
                    (p.expectedCount > 0 || p.rows > 0 ? "" : ": if they are not plots, disable them in the grid"));
  // Without a count a cell on the grid's rim with little canopy is not taken for a plot (it cannot be told from
  // the field's edge); it may be a short or a failed line: say so.
  if (nHoles > 0)
    notes.push_back(std::to_string(nHoles) + " cell(s) on the grid's rim hold little canopy and are not in the table (" +
                    holes + (nHoles > 8 ? " ..." : "") +
                    "): if they are plots (a short or failed line), give --count or --rows/--cols to keep them");
  if (nLeft > 0)
    notes.push_back(std::to_string(nLeft) + " cell(s) holding canopy are beyond the " +
                    std::to_string(p.expectedCount) + " plots of --count and were left out (" + left +
                    (nLeft > 8 ? " ..." : "") + "): check --count");
}

}  // namespace

PlotDetection detectPlots(const Map& map, const GroundModel& ground, const PlotDetectParams& p, Progress& progress) {
  validate(map, p);
  PlotDetection d;
  progress.check(0.0, "canopy points");
  CanopyThreshold& threshold = d.canopySplit;
  if (p.minHeightM > 0) {
    threshold = CanopyThreshold::fixed(p.minHeightM);
    d.canopyThresholdM = p.minHeightM;
    d.thresholdDerived = false;
  } else {
    threshold = localCanopyThreshold(map, ground, p.canopy, progress);
    if (!(threshold.mapP99M() >= p.canopy.floorM))
      throwProcessing("plot detection", "no canopy: the 99th percentile height above ground is " +
                                            std::to_string(threshold.mapP99M()) + " m, below the canopy floor of " +
                                            std::to_string(p.canopy.floorM) + " m",
                      "is the ground model right? give --min-height to force a threshold");
  }
  d.canopyThresholdLowM = threshold.lowestM(), d.canopyThresholdHighM = threshold.highestM();
  Indices canopy;
  for (size_t i = 0; i < map.size(); ++i) {
    if ((i & 0xFFFFF) == 0) progress.check(0.2 * double(i) / double(map.size()), "canopy points");
    const Eigen::Vector3f& q = map.points[i];
    if (ground.heightOf(q) > threshold.at(q.x(), q.y())) canopy.push_back(uint32_t(i));
  }
  d.canopyPoints = canopy.size();
  if (canopy.size() < 16)
    throwProcessing("plot detection", "no canopy: " + std::to_string(canopy.size()) + " points above " +
                                          std::to_string(threshold.lowestM()) + " m",
                    "lower --min-height or check the ground model");
  if (p.expectedCount > 0 && size_t(p.expectedCount) > canopy.size())
    throwUsage("--count", "k = " + std::to_string(p.expectedCount) + " is larger than the " +
                              std::to_string(canopy.size()) + " canopy points");
  const size_t stride = std::max<size_t>(1, canopy.size() / std::max<size_t>(1, p.kmeansSamplePoints));
  Indices sample;
  std::vector<Eigen::Vector2d> pts;
  for (size_t i = 0; i < canopy.size(); i += stride) {
    sample.push_back(canopy[i]);
    pts.emplace_back(double(map.points[canopy[i]].x()), double(map.points[canopy[i]].y()));
  }
  d.sampledPoints = pts.size();

  const double degree = M_PI / 180;
  if (p.expectedCount > 0) {
    d.k = p.expectedCount;
  } else {
    // No count: the grid's periodicity at the sharpest orientation gives it (the profile criterion repeats every 90°).
    progress.check(0.25, "estimating the plot count");
    const double a0 = plots_detail::refineAngle(pts, M_PI / 4, M_PI / 4, 0.5 * degree, p.profileBinM);
    plots_detail::GridFitOptions o0;
    o0.binM = p.profileBinM, o0.occupancyFraction = p.occupancyFraction, o0.rows = p.rows, o0.cols = p.cols;
    const GridFit f0 = plots_detail::fitGrid(pts, a0, o0);
    d.k = int(std::count(f0.occupied.begin(), f0.occupied.end(), 1));
    d.countEstimated = true;
    d.notes.push_back("plot count not given: estimated " + std::to_string(d.k) + " from the grid periodicity");
  }
  if (d.k < 1) throwProcessing("plot detection", "no plot found in the canopy");
  if (size_t(d.k) > pts.size())
    throwUsage("--count", "k = " + std::to_string(d.k) + " is larger than the sampled canopy points (" +
                              std::to_string(pts.size()) + ")");

  progress.check(0.3, "k-means");
  KMeansParams kp;
  kp.k = d.k;
  kp.seed = p.kmeansSeed;
  kp.maxIterations = p.kmeansMaxIterations;
  const std::vector<int> label = kMeans(map, sample, kp, progress).labels;
  std::vector<std::vector<Eigen::Vector2d>> members(d.k);
  for (size_t i = 0; i < pts.size(); ++i) members[label[i]].push_back(pts[i]);

  progress.check(0.7, "oriented boxes");
  std::vector<double> ang, len, wid;
  for (auto& m : members) {
    if (m.size() < 3) continue;
    OrientedBox b = minAreaBox(m);
    ang.push_back(b.angleRad), len.push_back(b.lengthM), wid.push_back(b.widthM);
    b.centre += map.offset.head<2>();
    d.clusterBoxes.push_back(b);
  }
  if (d.clusterBoxes.empty()) throwProcessing("plot detection", "every k-means cluster is degenerate");
  const std::vector<size_t> wa = vote(ang, p.orientationBinRad, M_PI);
  std::complex<double> s = 0;
  for (size_t i : wa) s += std::polar(1.0, 2 * ang[i]);
  d.votedAngleRad = 0.5 * std::arg(s);
  d.angleVotes = int(wa.size());
  const std::vector<size_t> wl = vote(len, p.sizeBinM, 0), ww = vote(wid, p.sizeBinM, 0);
  for (size_t i : wl) d.votedLengthM += len[i] / double(wl.size());
  for (size_t i : ww) d.votedWidthM += wid[i] / double(ww.size());
  d.lengthVotes = int(wl.size()), d.widthVotes = int(ww.size());

  // The grid decides the boxes: the voted angle refined on the canopy profile, pitches and sizes from the profiles.
  progress.check(0.8, "grid fit");
  const double angle = plots_detail::refineAngle(pts, d.votedAngleRad, 2 * degree, 0.25 * degree, p.profileBinM);
  plots_detail::GridFitOptions o;
  o.binM = p.profileBinM, o.occupancyFraction = p.occupancyFraction, o.rows = p.rows, o.cols = p.cols;
  o.expectedCount = p.expectedCount;
  GridFit f = plots_detail::fitGrid(pts, angle, o);
  layoutNotes(f, pts, angle, o, p, d.notes);
  d.grid = toPlotGrid(f, map, p);
  d.occupiedCells = int(std::count(f.occupied.begin(), f.occupied.end(), 1));
  d.cellConfidence = cellConfidence(f, pts, label, d.k);
  keptCellNotes(f, d.grid, p, d.notes);
  // The voted size alone disagrees on most correct fits of long plots (k-means blobs span rows); the note also
  // needs the boxes to miss a good share of the canopy.
  const bool votedOff = std::abs(d.grid.plotLengthM - d.votedLengthM) > 0.25 * d.grid.plotLengthM ||
                        std::abs(d.grid.plotWidthM - d.votedWidthM) > 0.25 * d.grid.plotWidthM;
  if (votedOff && plots_detail::boxSizeDoubtful(f, pts))
    d.notes.push_back("the voted box size differs from the grid's by more than 25 % and over 15 % of the canopy "
                      "lies outside the boxes: check k and the grid");
  // The grid carries what it was found by, so a table measured from the saved grid is this detection's.
  d.grid.canopyThresholdM = d.canopyThresholdM;
  d.grid.confidence = d.cellConfidence;
  progress.check(1.0, "plot detection");
  return d;
}

}  // namespace cc
