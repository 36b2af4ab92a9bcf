// The plot lattice laid over the canopy, and which of its cells are the plots: those holding canopy, or exactly
// what the user's count or rows/cols say, so a plot with little canopy (a failed line, a short one) stays in the
// table with its QA flags instead of disappearing.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "cropcloud/error.h"
#include "plots/grid_fit.h"

namespace cc::plots_detail {
namespace {

void fitAxes(const std::vector<Eigen::Vector2d>& pts, double a, double binM, bool uRepeats, bool vRepeats, AxisFit& fu,
             AxisFit& fv) {
  const Eigen::Vector2d u(std::cos(a), std::sin(a)), v(-u.y(), u.x());
  std::vector<double> pu(pts.size()), pv(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) pu[i] = pts[i].dot(u), pv[i] = pts[i].dot(v);
  fu = fitAxis(pu, binM, "the rows", uRepeats);
  fv = fitAxis(pv, binM, "the columns", vRepeats);
}

double canonicalAngle(double a) {
  while (a > M_PI / 2) a -= M_PI;
  while (a <= -M_PI / 2) a += M_PI;
  return a;
}

// Canopy counts of the lattice cells around every point, with zero beyond them.
struct Lattice {
  long r0 = 0, c0 = 0;  // lattice index of cell (0, 0)
  int nr = 0, nc = 0;
  std::vector<size_t> cnt;
  size_t at(long r, long c) const {
    return r < 0 || c < 0 || r >= nr || c >= nc ? 0 : cnt[size_t(r) * size_t(nc) + size_t(c)];
  }
};

// Inclusive window of lattice cells.
struct Window {
  long rb = 0, re = -1, cb = 0, ce = -1;
  long cells() const { return std::max(0L, re - rb + 1) * std::max(0L, ce - cb + 1); }
};

// Grows w one line at a time until it holds `count` cells: the line with the most canopy, then the one leaving
// the fewest cells over the count (a trial is a full rectangle more often than not), then rows before columns.
// Rows are added only when alongV (the rows have a pitch), columns only when alongU.
void growTo(Window& w, long count, const Lattice& L, bool alongU, bool alongV) {
  while (w.cells() < count && (alongU || alongV)) {
    Window best = w;
    size_t bestSum = 0;
    long bestOver = 0;
    bool have = false;
    for (int side = alongV ? 0 : 2; side < (alongU ? 4 : 2); ++side) {
      Window t = w;
      size_t sum = 0;
      if (side == 0) --t.rb;
      if (side == 1) ++t.re;
      if (side == 2) --t.cb;
      if (side == 3) ++t.ce;
      const long r = side == 0 ? t.rb : t.re, c = side == 2 ? t.cb : t.ce;
      if (side < 2)
        for (long j = t.cb; j <= t.ce; ++j) sum += L.at(r, j);
      else
        for (long i = t.rb; i <= t.re; ++i) sum += L.at(i, c);
      const long over = t.cells() >= count ? t.cells() - count : std::numeric_limits<long>::max();
      if (!have || sum > bestSum || (sum == bestSum && over < bestOver)) best = t, bestSum = sum, bestOver = over;
      have = true;
    }
    w = best;
  }
}

}  // namespace

GridFit fitGrid(const std::vector<Eigen::Vector2d>& pts, double angleRad, const GridFitOptions& o) {
  GridFit g;
  g.angleRad = canonicalAngle(angleRad);
  // One plot: no pitch to look for (plants along a vine row repeat, and were read as plots).
  const bool single = (o.expectedCount == 1 && o.rows <= 0) || (o.rows == 1 && o.cols == 1);
  fitAxes(pts, g.angleRad, o.binM, !single, !single, g.u, g.v);
  if (g.u.extentM < g.v.extentM) {  // the plots' long side is across: turn the frame so u is the length
    g.angleRad = canonicalAngle(g.angleRad + M_PI / 2);
    fitAxes(pts, g.angleRad, o.binM, !single, !single, g.u, g.v);
  }
  // One row or one column said: that axis holds one plot whatever repeats along it (the orientation above came
  // from the free fit, which tells the plots' length from their width).
  const bool uOne = o.cols == 1 && !single, vOne = o.rows == 1 && !single;
  if ((uOne && g.u.periodic) || (vOne && g.v.periodic))
    fitAxes(pts, g.angleRad, o.binM, !uOne, !vOne, g.u, g.v);
  const bool uPitch = g.u.periodic || o.splitU > 1, vPitch = g.v.periodic || o.splitV > 1;
  splitAxis(g.u, o.splitU);
  splitAxis(g.v, o.splitV);

  // Lattice indices covering every point, one more on each side.
  Lattice L;
  L.c0 = long(std::floor((g.u.lo - g.u.centre0) / g.u.pitchM)) - 1;
  L.r0 = long(std::floor((g.v.lo - g.v.centre0) / g.v.pitchM)) - 1;
  L.nc = int(long(std::ceil((g.u.hi - g.u.centre0) / g.u.pitchM)) + 1 - L.c0 + 1);
  L.nr = int(long(std::ceil((g.v.hi - g.v.centre0) / g.v.pitchM)) + 1 - L.r0 + 1);
  GridFit all = g;
  all.firstCol = int(L.c0), all.firstRow = int(L.r0), all.cols = L.nc, all.rows = L.nr;
  L.cnt.assign(size_t(L.nc) * L.nr, 0);
  for (const auto& p : pts) {
    const int k = cellOfPoint(all, p);
    if (k >= 0) ++L.cnt[size_t(k)];
  }
  std::vector<size_t> nz;
  for (size_t c : L.cnt)
    if (c > 0) nz.push_back(c);
  if (nz.empty()) throwProcessing("plot grid", "no canopy point falls in a grid cell");
  std::nth_element(nz.begin(), nz.begin() + long(0.9 * double(nz.size() - 1)), nz.end());
  const double full = double(nz[size_t(0.9 * double(nz.size() - 1))]);
  auto occ = [&](long r, long c) { return double(L.at(r, c)) >= o.occupancyFraction * full; };

  Window w;
  if (o.rows > 0 && o.cols > 0) {
    if (o.rows > L.nr || o.cols > L.nc) {
      // The requested grid is larger than the canopy: centre the occupied lattice in it.
      w.rb = -(o.rows - L.nr) / 2, w.cb = -(o.cols - L.nc) / 2;
    } else {
      size_t bestSum = 0;
      for (int r = 0; r + o.rows <= L.nr; ++r)
        for (int c = 0; c + o.cols <= L.nc; ++c) {
          size_t s = 0;
          for (int i = 0; i < o.rows; ++i)
            for (int j = 0; j < o.cols; ++j) s += L.at(r + i, c + j);
          if (s > bestSum) bestSum = s, w.rb = r, w.cb = c;
        }
    }
    w.re = w.rb + o.rows - 1, w.ce = w.cb + o.cols - 1;
  } else {
    w = Window{L.nr, -1, L.nc, -1};
    for (int r = 0; r < L.nr; ++r)
      for (int c = 0; c < L.nc; ++c)
        if (occ(r, c)) w.rb = std::min<long>(w.rb, r), w.re = std::max<long>(w.re, r), w.cb = std::min<long>(w.cb, c),
                       w.ce = std::max<long>(w.ce, c);
    if (o.expectedCount > 0) growTo(w, o.expectedCount, L, uPitch, vPitch);
  }
  g.firstRow = int(L.r0 + w.rb), g.firstCol = int(L.c0 + w.cb);
  g.rows = int(w.re - w.rb + 1), g.cols = int(w.ce - w.cb + 1);
  const size_t cells = size_t(g.rows) * size_t(g.cols);
  g.counts.assign(cells, 0);
  g.hasCanopy.assign(cells, 0);
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      g.counts[size_t(r) * g.cols + c] = L.at(w.rb + r, w.cb + c);
      g.hasCanopy[size_t(r) * g.cols + c] = occ(w.rb + r, w.cb + c) ? 1 : 0;
    }
  if (o.expectedCount > 0) {
    // The count's cells: the most canopy first, ties in lattice order.
    std::vector<size_t> order(cells);
    std::iota(order.begin(), order.end(), size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return g.counts[a] > g.counts[b]; });
    g.occupied.assign(cells, 0);
    for (size_t i = 0; i < std::min(cells, size_t(o.expectedCount)); ++i) g.occupied[order[i]] = 1;
  } else if (o.rows > 0) {
    g.occupied.assign(cells, 1);
  } else {
    // Without a count: the cells holding canopy, and those lying between such cells along their row or their
    // column. A plot there is a short or failed line (on sparse maps the field model can stand 20 cm over a 0.3 m
    // plot and hide its canopy): it stays in the table, flagged, where leaving it out made the trial one plot short
    // without a word in the table. A cell on the grid's rim with little canopy cannot be told from the field's
    // edge (an L-shaped trial's missing corner): left out, and named in a note.
    g.occupied = g.hasCanopy;
    auto canopyAt = [&](int r, int c) { return g.hasCanopy[size_t(r) * g.cols + c] != 0; };
    for (int r = 0; r < g.rows; ++r)
      for (int c = 0; c < g.cols; ++c) {
        if (canopyAt(r, c)) continue;
        bool left = false, right = false, below = false, above = false;
        for (int j = 0; j < c; ++j) left = left || canopyAt(r, j);
        for (int j = c + 1; j < g.cols; ++j) right = right || canopyAt(r, j);
        for (int i = 0; i < r; ++i) below = below || canopyAt(i, c);
        for (int i = r + 1; i < g.rows; ++i) above = above || canopyAt(i, c);
        if ((left && right) || (below && above)) g.occupied[size_t(r) * g.cols + c] = 1;
      }
  }
  return g;
}

}  // namespace cc::plots_detail
