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
#include "cropcloud/parallel.h"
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
  parallelChunks(size_t(f.ny), rowsPerPiece, [&](size_t a, size_t b, const std::atomic<bool>&) { body(a * f.nx, b * f.nx); });
}

// Sum over every point of fn(point), as partial sums per fixed piece of rows added in order: the same on any
// number of threads.
template <class Fn>
std::pair<double, size_t> sumOverPoints(const Frame& f, const CellPoints& cp, Fn fn) {
  const size_t rowsPerPiece = std::max<size_t>(1, 16384 / size_t(f.nx));
  const size_t pieces = (size_t(f.ny) + rowsPerPiece - 1) / rowsPerPiece;
  std::vector<double> sums(pieces, 0.0);
  std::vector<size_t> counts(pieces, 0);
  parallelChunks(pieces, 1, [&](size_t a, size_t b, const std::atomic<bool>&) {
    for (size_t piece = a; piece < b; ++piece) {
      const size_t c0 = piece * rowsPerPiece * f.nx, c1 = std::min(size_t(f.ny), (piece + 1) * rowsPerPiece) * f.nx;
      double s = 0;
      size_t n = 0;
      for (uint32_t q = cp.start[c0]; q < cp.start[c1]; ++q) fn(cp.pts[q], s, n);
      sums[piece] = s, counts[piece] = n;
    }
  });
  double s = 0;
  size_t n = 0;
  for (size_t piece = 0; piece < pieces; ++piece) s += sums[piece], n += counts[piece];
  return {s, n};
}

constexpr int kRefinePasses = 3;
constexpr int kMaxSettlePasses = 4;
constexpr double kSettledSigmas = 0.05;
constexpr double kSettledShare = 0.01;
constexpr double kTopSigmas = 0.5;      // the second stage's band: up to 0.5 sigma above the surface
constexpr double kPatchPerNoise = 2;    // node plane half-width in cells per sigma / drop, on fine cells
constexpr int kMaxPatch = 8;
constexpr double kFineNoiseDrops = 1;  // see fineCells
constexpr double kBandSigmas = 3;  // candidates for the node planes: up to 3 sigma above the surface
// Smallest spread (variance across the weakest direction, in cells squared) of the candidates that still fixes a
// plane's tilt; a 3 x 3 patch evenly covered has about 0.75.
constexpr double kMinSpreadCells2 = 0.02;

// Lower quartile over the cells holding at least kSpreadPoints points of the standard deviation of the z of their
// kSpreadPoints lowest points.
constexpr int kSpreadPoints = 4;
double cellSpread(const Frame& f, const CellPoints& cp) {
  const size_t cells = size_t(f.nx) * f.ny;
  std::vector<float> sd(cells, NAN);
  forCellRows(f, [&](size_t c0, size_t c1) {
    for (size_t c = c0; c < c1; ++c) {
      const uint32_t a = cp.start[c], b = cp.start[c + 1];
      if (b - a < uint32_t(kSpreadPoints)) continue;
      std::array<float, kSpreadPoints> low;
      low.fill(INFINITY);
      for (uint32_t q = a; q < b; ++q) {
        const float z = cp.pts[q].z();
        if (z >= low.back()) continue;
        int k = kSpreadPoints - 1;
        for (; k > 0 && low[k - 1] > z; --k) low[k] = low[k - 1];
        low[k] = z;
      }
      double s = 0, s2 = 0;
      for (float z : low) s += z - low[0], s2 += double(z - low[0]) * (z - low[0]);
      sd[c] = float(std::sqrt(std::max(0.0, (s2 - s * s / kSpreadPoints) / (kSpreadPoints - 1))));
    }
  });
  sd.erase(std::remove_if(sd.begin(), sd.end(), [](float v) { return std::isnan(v); }), sd.end());
  if (sd.empty()) return 0;
  auto q = sd.begin() + sd.size() / 4;
  std::nth_element(sd.begin(), q, sd.end());
  return *q;
}

// The RMS of the residuals within kBandSigmas of itself either side of surface, grown from `from` until it stops
// growing by 5 % (or passes `limit`), on an evenly strided sample of the points (in their fixed cell order).
// It stops on the ground's own spread about the surface where plants stand well above it (dense canopy over
// sparse ground, whose cells' lowest points are mostly plants: a wheat plot, where the cells' spread is the
// canopy's), and keeps growing where upright objects stand on the ground (pot walls), whose cells still show
// the ground's spread: the caller takes the smaller of the two. Roughly 2 sigma over the low starting surface:
// it only starts the refit bands, which measure the noise again from the ground's centre.
double grownNoise(const Frame& f, const CellPoints& cp, const Raster& surface, double from, double limit) {
  const size_t stride = std::max<size_t>(1, cp.pts.size() / 262144);
  double s = from;
  for (int k = 0; k < 10 && s > 0 && s <= limit; ++k) {
    double s2 = 0;
    size_t n = 0;
    for (size_t q = 0; q < cp.pts.size(); q += stride) {
      const auto& p = cp.pts[q];
      const double r = p.z() - bilinear(surface, f, p.x(), p.y());
      if (std::abs(r) <= kBandSigmas * s) s2 += r * r, ++n;
    }
    const double next = n ? std::sqrt(s2 / double(n)) : s;
    if (!(next > 1.05 * s)) break;
    s = next;
  }
  return s;
}

// A node's value from the summed moments (n >= 4) of the candidates around it, here = its current value.
float nodePlaneZ(const Frame& f, int k, double here, double lo, double hi, double n, double sx, double sy, double sz,
                 double sxx, double sxy, double syy, double sxz, double syz) {
  // Candidates along a line (a pot rim, a furrow edge) leave the plane's tilt across it undetermined: its value
  // at the node is then an extrapolation that can land metres away. Such nodes take the candidates' mean.
  const double mx = sx / n, my = sy / n;
  const double cxx = sxx / n - mx * mx, cyy = syy / n - my * my, cxy = sxy / n - mx * my;
  const double minSpread = 0.5 * (cxx + cyy) - std::sqrt(0.25 * (cxx - cyy) * (cxx - cyy) + cxy * cxy);
  const double mean = sz / n;
  // (The bar grows with the patch: (2k + 1)^2 / 9 of a 3 x 3 patch's.)
  if (!(minSpread > kMinSpreadCells2 * f.cell * f.cell * (2 * k + 1) * (2 * k + 1) / 9.0)) return float(mean);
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
// surface) of the (2k + 1) x (2k + 1) cells around each node, raised by lift; nodes with too few candidates keep
// the current value; refitted = how many nodes were refitted. Node rows go in fixed chunks of rows, each with
// the moments of the chunk and the rows around it: a cell's moments depend on its points only, so the result is
// the same for any chunks and threads. scratch holds two moment buffers per worker, kept by the caller across
// passes: fresh pages cost more than the sums.
Raster refineNodes(const CellPoints& cp, const Frame& f, const Raster& dtm, double lo, double hi, double lift, int k,
                   std::vector<std::vector<std::array<double, 9>>>& scratch, size_t& refitted) {
  Raster out = dtm;
  const size_t blockRows = std::max<size_t>(1, kMomentCells / size_t(f.nx)), rows = size_t(f.ny);
  scratch.resize(std::max<size_t>(scratch.size(), 2 * size_t(chunkWorkers(rows, blockRows))));
  std::vector<size_t> counts(chunkCount(rows, blockRows), 0);
  parallelChunks(rows, blockRows, {}, [&](unsigned worker, size_t rowBegin, size_t rowEnd, const std::atomic<bool>&) {
    auto& mom = scratch[2 * worker];
    auto& rowSums = scratch[2 * worker + 1];
    size_t& count = counts[rowBegin / blockRows];
    const int j0 = int(rowBegin), j1 = int(rowEnd), r0 = std::max(0, j0 - k), r1 = std::min(f.ny, j1 + k);
    cellMoments(cp, f, dtm, lo, hi, r0, r1, mom);
    if (k > 1) {
      // Wide patches in two passes, along x then along y, each shifting the moments to the node as it adds
      // them: 2 (2k + 1) cells a node instead of (2k + 1)^2.
      rowSums.resize(mom.size());
      for (int b = r0; b < r1; ++b)
        for (int i = 0; i < f.nx; ++i) {
          std::array<double, 9> h{};
          for (int a = std::max(0, i - k); a <= std::min(f.nx - 1, i + k); ++a) {
            const auto& m = mom[size_t(b - r0) * f.nx + a];
            if (m[0] == 0) continue;
            const double dx = (a - i) * f.cell;
            h[0] += m[0], h[1] += m[1] + dx * m[0], h[2] += m[2], h[3] += m[3];
            h[4] += m[4] + 2 * dx * m[1] + dx * dx * m[0], h[5] += m[5] + dx * m[2], h[6] += m[6];
            h[7] += m[7] + dx * m[3], h[8] += m[8];
          }
          rowSums[size_t(b - r0) * f.nx + i] = h;
        }
    }
    for (int j = j0; j < j1; ++j)
      for (int i = 0; i < f.nx; ++i) {
        double n = 0, sx = 0, sy = 0, sz = 0, sxx = 0, sxy = 0, syy = 0, sxz = 0, syz = 0;
        if (k > 1) {
          for (int b = std::max(0, j - k); b <= std::min(f.ny - 1, j + k); ++b) {
            const auto& m = rowSums[size_t(b - r0) * f.nx + i];
            if (m[0] == 0) continue;
            const double dy = (b - j) * f.cell;  // y' = y + dy; x is already the node's
            n += m[0], sz += m[3], sx += m[1], sxx += m[4], sxz += m[7];
            sy += m[2] + dy * m[0];
            syy += m[6] + 2 * dy * m[2] + dy * dy * m[0];
            sxy += m[5] + dy * m[1];
            syz += m[8] + dy * m[3];
          }
        } else {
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
        }
        if (n < 4) continue;
        out.at(i, j) = float(nodePlaneZ(f, k, dtm.at(i, j), lo, hi, n, sx, sy, sz, sxx, sxy, syy, sxz, syz) + lift);
        ++count;
      }
  });
  refitted = 0;
  for (size_t c : counts) refitted += c;
  return out;
}

}  // namespace

namespace {
// closeRange: the close-range path below (off: the plain lowest surface ground sanity reads, see plane_fit.h).
GroundModel fitLocal(const Map& map, const Indices& idx, const LocalGroundParams& params, bool closeRange,
                     Progress& progress) {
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
  // Within drop below the cell minima, the noise of a scan whose noise exceeds drop (close range: cells of a
  // centimetre) is cut to a fraction of itself, and refit bands of a few such sigmas hold too few points to lift
  // the nodes off the minima (the surface stayed 1.5-2 sigma under the soil). The spread of the cells' lowest
  // points and the noise grown about the surface (see grownNoise) tell such scans apart: the smaller of the two
  // exceeds drop there (1.3-4.9 drops on generated maize rows, lettuce pots, cabbage strips and wheat plots at
  // 2-3 cm noise), and stays far under it on airborne lidar (0.16-0.39 drops on the seven real files), where
  // nothing below applies. Between (0.5-0.7 drops: cabbage strips at 1-1.2 cm, a VLP-16 field at 3 cm) the
  // surface stays where the three passes leave it.
  const double spread = cellSpread(f, cp);
  const double start =
      spread > kFineNoiseDrops * drop ? std::min(spread, grownNoise(f, cp, dtm, sigma, spread)) : 0.0;
  const bool fineCells = closeRange && start > kFineNoiseDrops * drop;
  if (fineCells) sigma = std::max(sigma, start);
  // Roofs wider than the largest window survive the opening; their walls still set them apart.
  // (sigma stays: the roofs' own cell minima spread like the ground's.)
  if (params.raisedPlateaus && detail::flagRaisedPlateaus(zmin, object, drop + kBandSigmas * sigma) > 0)
    dtm = terrainFrom(object);
  progress.check(0.6, "local ground: refining");

  // Each pass refits the nodes through the points from `reach` under the surface to `above` over it, which lifts
  // the surface from the cell minima onto the ground's centre. Above: kBandSigmas x the noise, from the first pass
  // on, so that low vegetation the opening kept (within drop over the minima) stays out. Below: the noise band or
  // drop, whichever is more, since nothing but ground lies under the terrain: a node that sits high (over a hollow
  // narrower than the planes, or on vegetation the opening kept) comes down to the points under it. More passes
  // of this band would not settle on the soil: objects standing on it (a dome's rim, pot walls) have points
  // within the band and each pass climbs a little further onto them.
  std::vector<std::vector<std::array<double, 9>>> moments;
  // Where the noise exceeds drop, the terrain's own relief between nodes is below the noise: the node planes
  // then take the cells within sigma / drop x kPatchPerNoise cells (at most kMaxPatch) of the node, so that an
  // upright object (a stem of a centimetre) holds a small share of the points near the soil.
  auto patchCells = [&] {
    return fineCells ? std::clamp(int(std::ceil(kPatchPerNoise * sigma / drop)), 1, kMaxPatch) : 1;
  };
  int patch = patchCells();
  double reach = drop;
  for (int pass = 0; pass < kRefinePasses; ++pass) {
    const double above = std::max(kBandSigmas * sigma, 1e-6 * f.cell);
    reach = std::max(drop, above);
    size_t refitted = 0;
    dtm = refineNodes(cp, f, dtm, reach, above, 0.0, patch, moments, refitted);
    sigma = noiseBelow(dtm, reach);
  }
  // Plants standing on the soil (stems, pot walls, low leaves) put their own points within that band: where they
  // are dense, as on close-range scans, the band's mean sits over the ground (by 1.6 sigma at maize stems). The
  // second stage fits the nodes through the points from `reach` under the surface to kTopSigmas x the noise over
  // it, where such objects weigh little, and raises each node by what that lopsided band takes off the centre of
  // a normal noise; it runs until the nodes settle: all but kSettledShare of the refitted nodes move by less than
  // kSettledSigmas x the noise in a pass (a count: the same on any number of threads), at most kMaxSettlePasses.
  // On airborne lidar the noise is far inside the band already and the stage does not run.
  if (fineCells && sigma > 0) {
    patch = patchCells();
    const double a = reach / sigma, b = kTopSigmas;
    auto pdf = [](double x) { return std::exp(-0.5 * x * x) / std::sqrt(2 * M_PI); };
    auto cdf = [](double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); };
    const double lift = sigma * (pdf(b) - pdf(a)) / (cdf(b) - cdf(-a));
    for (int pass = 0; pass < kMaxSettlePasses; ++pass) {
      size_t refitted = 0;
      Raster next = refineNodes(cp, f, dtm, reach, b * sigma, lift, patch, moments, refitted);
      size_t moving = 0;
      for (size_t c = 0; c < next.v.size(); ++c)
        moving += std::abs(double(next.v[c]) - dtm.v[c]) > kSettledSigmas * sigma;
      dtm = std::move(next);
      if (double(moving) <= kSettledShare * double(refitted)) break;
    }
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
  parallelChunks(pieces, 1, [&](size_t a, size_t b, const std::atomic<bool>&) {
    for (size_t piece = a; piece < b; ++piece) {
      double s = 0;
      for (size_t k = piece * kPiece; k < std::min(idx.size(), (piece + 1) * kPiece); ++k) {
        const double h = g.heightOf(map.points[idx[k]]);
        isGround[k] = h <= tol && h >= -below;
        if (isGround[k]) s += h * h;
      }
      sum2[piece] = s;
    }
  });
  g.isGround.assign(map.size(), 0);
  for (size_t k = 0; k < idx.size(); ++k)
    if (isGround[k]) g.isGround[idx[k]] = 1, ++g.groundPoints;
  double total = 0;
  for (double v : sum2) total += v;
  g.residualRms = g.groundPoints ? std::sqrt(total / double(g.groundPoints)) : 0.0;
  return g;
}

}  // namespace

GroundModel fitLocalGround(const Map& map, const Indices& idx, const LocalGroundParams& params, Progress& progress) {
  return fitLocal(map, idx, params, true, progress);
}

GroundModel detail::fitLowestSurface(const Map& map, const Indices& idx, Progress& progress) {
  return fitLocal(map, idx, {}, false, progress);
}

}  // namespace cc
