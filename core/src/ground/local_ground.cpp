// The `local` ground model: a slope-tolerant grid terrain model (see ground.h). The steps follow the simple
// morphological filter idea (Pingel et al. 2013: lowest surface, progressive opening with a slope-scaled
// threshold, gaps interpolated) and then refine each node with a least-squares plane through the ground
// candidates around it, which removes the low bias of cell minima on slopes. Every length is derived from the
// map's own point spacing and vertical noise, so a map in feet gets the same result as the same map in metres.
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#include "cropcloud/error.h"
#include "cropcloud/ground.h"
#include "common/huge_pages.h"
#include "common/parallel.h"
#include "filters/point_grid.h"
#include "ground/dtm_grid.h"
#include "ground/plane_fit.h"
#include "ground/plateaus.h"

namespace cc {
namespace {

using detail::Raster;

struct Frame {
  double x0 = 0, y0 = 0, cell = 1;  // cell (i, j) covers [x0 + i c, x0 + (i+1) c); its node is at its centre
  int nx = 1, ny = 1;
  int cellX(float x) const { return std::clamp(int((x - x0) / cell), 0, nx - 1); }
  int cellY(float y) const { return std::clamp(int((y - y0) / cell), 0, ny - 1); }
};

// Mean XY point spacing over the occupied area (cells of about 8 points on the bounding box are counted).
double pointSpacing(const Map& map, const Indices& idx, double w, double h, double lox, double loy) {
  const double c0 = std::max(std::sqrt(w * h * 8.0 / idx.size()), 1e-9);
  const int nx = int(w / c0) + 1, ny = int(h / c0) + 1;
  std::vector<uint8_t> occ(size_t(nx) * ny, 0);
  for (uint32_t i : idx) {
    const auto& p = map.points[i];
    occ[size_t(std::min(int((p.y() - loy) / c0), ny - 1)) * nx + std::min(int((p.x() - lox) / c0), nx - 1)] = 1;
  }
  size_t n = 0;
  for (uint8_t o : occ) n += o;
  return std::sqrt(double(n) * c0 * c0 / idx.size());
}

double bilinear(const Raster& r, const Frame& f, double x, double y) {
  const double fx = std::clamp((x - f.x0) / f.cell - 0.5, 0.0, double(f.nx - 1));
  const double fy = std::clamp((y - f.y0) / f.cell - 0.5, 0.0, double(f.ny - 1));
  const int i = std::min(int(fx), std::max(f.nx - 2, 0)), j = std::min(int(fy), std::max(f.ny - 2, 0));
  const int i1 = std::min(i + 1, f.nx - 1), j1 = std::min(j + 1, f.ny - 1);
  const double tx = fx - i, ty = fy - j;
  return (1 - ty) * ((1 - tx) * r.at(i, j) + tx * r.at(i1, j)) + ty * ((1 - tx) * r.at(i, j1) + tx * r.at(i1, j1));
}

// The selection grouped by DTM cell: a stable counting sort, so within a cell the points keep their selection
// order and every per-cell sum adds them in the same order as one pass over the selection would. Cells are then
// independent, which lets the passes below run in parallel with results that do not depend on the thread count.
// The coordinates are copied in that order: gathering them through indices would miss the cache on every point.
struct CellPoints {
  std::vector<uint32_t> start;      // cells + 1 offsets into pts
  std::vector<Eigen::Vector3f> pts;  // the points, cell by cell
};

CellPoints groupByCell(const Map& map, const Indices& idx, const Frame& f) {
  const size_t cells = size_t(f.nx) * f.ny;
  CellPoints g;
  // Cells are computed twice (count, then place) rather than kept: 4 bytes a point less at the peak.
  auto cellOf = [&](uint32_t i) {
    const auto& p = map.points[i];
    return size_t(f.cellY(p.y())) * f.nx + f.cellX(p.x());
  };
  g.start.assign(cells + 1, 0);
  for (uint32_t i : idx) ++g.start[cellOf(i) + 1];
  for (size_t c = 0; c < cells; ++c) g.start[c + 1] += g.start[c];
  detail::reserveHuge(g.pts, idx.size());
  g.pts.resize(idx.size());
  std::vector<uint32_t> fill(g.start.begin(), g.start.end() - 1);
  for (uint32_t i : idx) g.pts[fill[cellOf(i)]++] = map.points[i];
  return g;
}

// body(cellBegin, cellEnd) over every cell in fixed pieces of rows; bodies write only to their own cells.
void forCellRows(const Frame& f, const std::function<void(size_t, size_t)>& body) {
  const size_t rowsPerPiece = std::max<size_t>(1, 16384 / size_t(f.nx));
  detail::parallelFor(size_t(f.ny), [&](size_t a, size_t b) { body(a * f.nx, b * f.nx); }, rowsPerPiece);
}

// Sum over every point of fn(point), as partial sums per fixed piece of rows added in order: the same on any
// number of threads.
template <class Fn>
std::pair<double, size_t> sumOverPoints(const Frame& f, const CellPoints& cp, Fn fn) {
  const size_t rowsPerPiece = std::max<size_t>(1, 16384 / size_t(f.nx));
  const size_t pieces = (size_t(f.ny) + rowsPerPiece - 1) / rowsPerPiece;
  std::vector<double> sums(pieces, 0.0);
  std::vector<size_t> counts(pieces, 0);
  detail::parallelFor(pieces, [&](size_t a, size_t b) {
    for (size_t piece = a; piece < b; ++piece) {
      const size_t c0 = piece * rowsPerPiece * f.nx, c1 = std::min(size_t(f.ny), (piece + 1) * rowsPerPiece) * f.nx;
      double s = 0;
      size_t n = 0;
      for (uint32_t q = cp.start[c0]; q < cp.start[c1]; ++q) fn(cp.pts[q], s, n);
      sums[piece] = s, counts[piece] = n;
    }
  }, 1);
  double s = 0;
  size_t n = 0;
  for (size_t piece = 0; piece < pieces; ++piece) s += sums[piece], n += counts[piece];
  return {s, n};
}

constexpr int kRefinePasses = 3;
constexpr double kBandSigmas = 3;  // candidates for the node planes: up to 3 sigma above the surface
// Smallest spread (variance across the weakest direction, in cells squared) of the candidates that still fixes a
// plane's tilt; a 3 x 3 patch evenly covered has about 0.75.
constexpr double kMinSpreadCells2 = 0.02;

// A node's value from the summed moments (n >= 4) of the candidates around it, here = its current value.
float nodePlaneZ(const Frame& f, double here, double lo, double hi, double n, double sx, double sy, double sz,
                 double sxx, double sxy, double syy, double sxz, double syz) {
  // Candidates along a line (a pot rim, a furrow edge) leave the plane's tilt across it undetermined: its value
  // at the node is then an extrapolation that can land metres away. Such nodes take the candidates' mean.
  const double mx = sx / n, my = sy / n;
  const double cxx = sxx / n - mx * mx, cyy = syy / n - my * my, cxy = sxy / n - mx * my;
  const double minSpread = 0.5 * (cxx + cyy) - std::sqrt(0.25 * (cxx - cyy) * (cxx - cyy) + cxy * cxy);
  const double mean = sz / n;
  if (!(minSpread > kMinSpreadCells2 * f.cell * f.cell)) return float(mean);
  // The plane z = mean + b (x - mx) + c (y - my) from the centred moments (a 2 x 2 system whose determinant,
  // the product of the two spreads, the test above keeps positive), then its value at the node (0, 0).
  const double cxz = sxz / n - mx * mean, cyz = syz / n - my * mean;
  const double det = cxx * cyy - cxy * cxy;
  const double b = (cxz * cyy - cyz * cxy) / det, c = (cyz * cxx - cxz * cxy) / det;
  const double z = mean - b * mx - c * my;
  // Every candidate lies within [-lo, hi] of the current surface; a plane leaving that band at the node is
  // extrapolating from a lopsided patch (one cell of slope 1 allowed on top), so the node falls back to the mean.
  return float(std::isfinite(z) && z >= here - 2 * lo - f.cell && z <= here + 2 * hi + f.cell ? z : mean);
}

// Cell moments of candidates (residual within [-lo, hi] of dtm) for the cells of rows [r0, r1), into mom (one
// entry per cell of those rows): n, sx, sy, sz, sxx, sxy, syy, sxz, syz, x and y relative to the cell's node.
void cellMoments(const CellPoints& cp, const Frame& f, const Raster& dtm, double lo, double hi, int r0, int r1,
                 std::vector<std::array<double, 9>>& mom) {
  const size_t nx = size_t(f.nx), c0 = size_t(r0) * nx;
  mom.resize(size_t(r1 - r0) * nx);
  for (size_t c = c0; c < size_t(r1) * nx; ++c) {
    auto& m = mom[c - c0];
    m.fill(0.0);
    const int ci = int(c % nx), cj = int(c / nx);
    for (uint32_t q = cp.start[c]; q < cp.start[c + 1]; ++q) {
      const auto& p = cp.pts[q];
      const double res = p.z() - bilinear(dtm, f, p.x(), p.y());
      if (res < -lo || res > hi) continue;
      // Relative to the cell's own node so that sums stay small.
      const double x = p.x() - (f.x0 + (ci + 0.5) * f.cell), y = p.y() - (f.y0 + (cj + 0.5) * f.cell), z = p.z();
      m[0] += 1, m[1] += x, m[2] += y, m[3] += z, m[4] += x * x, m[5] += x * y, m[6] += y * y, m[7] += x * z,
          m[8] += y * z;
    }
  }
}

// Cells per block of rows whose moments are held at once: the moments of a whole fine grid (72 bytes a cell)
// would outweigh the points themselves.
constexpr size_t kMomentCells = 65536;

// Node values from least-squares planes through the candidates (residual within [-lo, hi] of the current
// surface) of the 3 x 3 cells around each node; nodes with too few candidates keep the current value. Node rows
// go in fixed parts, one per thread, each in blocks of rows with the moments of the block and the rows around
// it: a cell's moments depend on its points only, so the result is the same for any parts and blocks.
// scratch holds one moment buffer per part, kept by the caller across passes: fresh pages cost more than the sums.
Raster refineNodes(const CellPoints& cp, const Frame& f, const Raster& dtm, double lo, double hi,
                   std::vector<std::vector<std::array<double, 9>>>& scratch) {
  Raster out = dtm;
  const int blockRows = int(std::max<size_t>(1, kMomentCells / size_t(f.nx)));
  const unsigned parts = detail::partCount(0, size_t(f.ny), size_t(blockRows));
  scratch.resize(std::max<size_t>(scratch.size(), parts));
  detail::runParts(parts, [&](unsigned part, const std::atomic<bool>& stop) {
    auto& mom = scratch[part];
    const int end = int(size_t(f.ny) * (part + 1) / parts);
    for (int j0 = int(size_t(f.ny) * part / parts); j0 < end && !stop; j0 += blockRows) {
      const int j1 = std::min(end, j0 + blockRows), r0 = std::max(0, j0 - 1), r1 = std::min(f.ny, j1 + 1);
      cellMoments(cp, f, dtm, lo, hi, r0, r1, mom);
      for (int j = j0; j < j1; ++j)
        for (int i = 0; i < f.nx; ++i) {
          double n = 0, sx = 0, sy = 0, sz = 0, sxx = 0, sxy = 0, syy = 0, sxz = 0, syz = 0;
          for (int b = std::max(0, j - 1); b <= std::min(f.ny - 1, j + 1); ++b)
            for (int a = std::max(0, i - 1); a <= std::min(f.nx - 1, i + 1); ++a) {
              const auto& m = mom[size_t(b - r0) * f.nx + a];
              if (m[0] == 0) continue;
              // Shift the neighbour's moments to this node: x' = x + dx.
              const double dx = (a - i) * f.cell, dy = (b - j) * f.cell;
              n += m[0], sz += m[3];
              sx += m[1] + dx * m[0], sy += m[2] + dy * m[0];
              sxx += m[4] + 2 * dx * m[1] + dx * dx * m[0];
              syy += m[6] + 2 * dy * m[2] + dy * dy * m[0];
              sxy += m[5] + dx * m[2] + dy * m[1] + dx * dy * m[0];
              sxz += m[7] + dx * m[3], syz += m[8] + dy * m[3];
            }
          if (n < 4) continue;
          out.at(i, j) = nodePlaneZ(f, dtm.at(i, j), lo, hi, n, sx, sy, sz, sxx, sxy, syy, sxz, syz);
        }
    }
  });
  return out;
}

}  // namespace

GroundModel fitLocalGround(const Map& map, const Indices& idx, const LocalGroundParams& params, Progress& progress) {
  const std::string stage = "local";
  detail::requireSelection(map, idx, stage);
  if (params.cellM < 0 || !std::isfinite(params.cellM)) throwUsage("--cell", "the DTM cell must be >= 0 (0 = auto)");
  if (params.maxWindowM < 0 || !std::isfinite(params.maxWindowM))
    throwUsage("--window", "the largest object size must be >= 0 (0 = auto)");
  if (params.groundToleranceM < 0 || !std::isfinite(params.groundToleranceM))
    throwUsage("--tolerance", "the ground tolerance must be >= 0 (0 = auto)");
  if (!(params.maxSlope > 0) || !std::isfinite(params.maxSlope)) throwUsage("--slope", "the slope must be positive");
  if (idx.size() < 3) throwProcessing(stage, "a terrain model needs at least 3 points");

  float lox = INFINITY, loy = INFINITY, hix = -INFINITY, hiy = -INFINITY;
  for (uint32_t i : idx) {
    const auto& p = map.points[i];
    lox = std::min(lox, p.x()), hix = std::max(hix, p.x()), loy = std::min(loy, p.y()), hiy = std::max(hiy, p.y());
  }
  const double w = std::max(double(hix - lox), 1e-6), h = std::max(double(hiy - loy), 1e-6);
  const double spacing = pointSpacing(map, idx, w, h, lox, loy);
  Frame f;
  f.cell = params.cellM > 0 ? params.cellM : std::max(params.cellSpacings * spacing, 1e-6);
  // Checked in floating point first: the node counts of a tiny cell overflow an int.
  if ((w / f.cell + 1) * (h / f.cell + 1) > 5e7)
    throwUsage("--cell", "the DTM cell is too small for the map's extent (more than 50 million nodes)",
               "use a larger --cell, or 0 for the automatic one");
  f.nx = int(w / f.cell) + 1, f.ny = int(h / f.cell) + 1;
  f.x0 = lox, f.y0 = loy;
  progress.check(0.05, "local ground: lowest surface");

  CellPoints cp = groupByCell(map, idx, f);
  Raster zmin(f.nx, f.ny, NAN);
  forCellRows(f, [&](size_t c0, size_t c1) {
    for (size_t c = c0; c < c1; ++c)
      for (uint32_t q = cp.start[c]; q < cp.start[c + 1]; ++q) {
        const float z = cp.pts[q].z();
        if (std::isnan(zmin.v[c]) || z < zmin.v[c]) zmin.v[c] = z;
      }
  });
  Raster surface = zmin;
  detail::fillGaps(surface);

  // Progressive opening: a cell is an object when opening with a window of radius r lowers it by more than the
  // terrain could drop over r cells at maxSlope.
  const double maxWindow = params.maxWindowM > 0 ? params.maxWindowM : params.windowCells * f.cell;
  const int rMax = std::max(1, int(std::lround(maxWindow / f.cell / 2)));
  std::vector<uint8_t> object(zmin.v.size(), 0);
  {
    detail::FilterScratch scratch;
    Raster eroded, opened;
    for (int r = 1; r <= rMax; ++r) {
      progress.check(0.1 + 0.4 * r / rMax, "local ground: opening");
      detail::squareFilter(surface, r, true, eroded, scratch);
      detail::squareFilter(eroded, r, false, opened, scratch);
      const float limit = float(params.maxSlope * r * f.cell);
      for (size_t c = 0; c < object.size(); ++c)
        if (surface.v[c] - opened.v[c] > limit) object[c] = 1;
      std::swap(surface, opened);
    }
  }
  // What the terrain can do between neighbouring nodes at maxSlope: the reach of the node planes below the
  // surface, and the step that walls and cliffs exceed.
  const double drop = params.maxSlope * f.cell;
  auto terrainFrom = [&](const std::vector<uint8_t>& flags) {
    Raster r = zmin;
    for (size_t c = 0; c < flags.size(); ++c)
      if (flags[c]) r.v[c] = NAN;
    detail::fillGaps(r);
    return r;
  };
  // Vertical noise of the ground, measured below the surface only (residuals within reach below it): vegetation
  // and objects add points above it, never below, so the negative residuals see the ground's own spread.
  auto noiseBelow = [&](const Raster& surface, double reach) {
    const auto [sum2, n] = sumOverPoints(f, cp, [&](const Eigen::Vector3f& p, double& s2, size_t& cnt) {
      const double r = p.z() - bilinear(surface, f, p.x(), p.y());
      if (r < 0 && r >= -reach) s2 += r * r, ++cnt;
    });
    return n ? std::sqrt(sum2 / double(n)) : 0.0;
  };
  Raster dtm = terrainFrom(object);
  double sigma = noiseBelow(dtm, drop);
  // Roofs wider than the largest window survive the opening; their walls still set them apart.
  // (sigma stays: the roofs' own cell minima spread like the ground's.)
  if (params.raisedPlateaus && detail::flagRaisedPlateaus(zmin, object, drop + kBandSigmas * sigma) > 0)
    dtm = terrainFrom(object);
  progress.check(0.6, "local ground: refining");

  // Each pass refits the nodes through the points from `below` under the surface to `above` over it, which lifts
  // the surface from the cell minima onto the ground's centre. Above: kBandSigmas x the noise, from the first pass
  // on, so that low vegetation the opening kept (within drop over the minima) stays out. Below: the noise band or
  // drop, whichever is more, since nothing but ground lies under the terrain: a node that sits high (over a hollow
  // narrower than the planes, or on vegetation the opening kept) comes down to the points under it.
  std::vector<std::vector<std::array<double, 9>>> moments;
  for (int pass = 0; pass < kRefinePasses; ++pass) {
    const double above = std::max(kBandSigmas * sigma, 1e-6 * f.cell), below = std::max(drop, above);
    dtm = refineNodes(cp, f, dtm, below, above, moments);
    sigma = noiseBelow(dtm, below);
  }
  const double tol = params.groundToleranceM > 0 ? params.groundToleranceM : params.toleranceSigmas * sigma;
  cp = CellPoints();  // the labels below read the map itself
  moments = {};
  progress.check(0.9, "local ground: classifying");

  GroundModel g;
  g.kind = GroundModel::Kind::Grid;
  g.method = stage;
  g.cellM = f.cell;
  g.x0 = f.x0 + 0.5 * f.cell;
  g.y0 = f.y0 + 0.5 * f.cell;
  g.nx = f.nx, g.ny = f.ny;
  g.gridZ = dtm.v;
  // Below the surface the band reaches at least drop: a surface of cells smooths hollows narrower than its
  // nodes (a ditch, a stream bed) and stays above their floor, and only noise lies under the ground.
  const double below = std::max(tol, drop);
  // Labels and the ground's residual sums in fixed pieces of the selection (sums added in piece order: the same
  // on any number of threads); heights are computed once.
  constexpr size_t kPiece = 16384;
  const size_t pieces = (idx.size() + kPiece - 1) / kPiece;
  std::vector<uint8_t> isGround(idx.size());
  std::vector<double> sum2(pieces, 0.0);
  detail::parallelFor(pieces, [&](size_t a, size_t b) {
    for (size_t piece = a; piece < b; ++piece) {
      double s = 0;
      for (size_t k = piece * kPiece; k < std::min(idx.size(), (piece + 1) * kPiece); ++k) {
        const double h = g.heightOf(map.points[idx[k]]);
        isGround[k] = h <= tol && h >= -below;
        if (isGround[k]) s += h * h;
      }
      sum2[piece] = s;
    }
  }, 1);
  g.isGround.assign(map.size(), 0);
  for (size_t k = 0; k < idx.size(); ++k)
    if (isGround[k]) g.isGround[idx[k]] = 1, ++g.groundPoints;
  double total = 0;
  for (double v : sum2) total += v;
  g.residualRms = g.groundPoints ? std::sqrt(total / double(g.groundPoints)) : 0.0;
  return g;
}

}  // namespace cc
