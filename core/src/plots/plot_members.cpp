// Plot boxes and alley rings of a grid: one pass over the map with the points binned by pitch.
#include "plots/plot_members.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "common/parallel.h"

namespace cc::plots_detail {
namespace {

// One part's hits, tagged cell << 32 | point, in point order.
struct Hits {
  detail::ScratchArray<uint64_t> tagged;
  size_t used = 0;
  std::vector<size_t> count;
  void push(size_t cell, size_t point) {
    if (used == tagged.size()) tagged.grow(used + 1, used);
    tagged[used++] = uint64_t(cell) << 32 | uint64_t(point);
    ++count[cell];
  }
};

// Concatenates the parts' hits per cell in part order: ascending point order within each cell.
Members merge(const std::vector<Hits>& parts, size_t cells) {
  Members m;
  m.start.assign(cells + 1, 0);
  for (size_t k = 0; k < cells; ++k) {
    size_t total = 0;
    for (const Hits& h : parts) total += h.count[k];
    m.start[k + 1] = m.start[k] + total;
  }
  m.values = detail::ScratchArray<uint32_t>(m.start[cells]);
  detail::runParts(unsigned(parts.size()), [&](unsigned part, const std::atomic<bool>&) {
    std::vector<size_t> at(m.start.begin(), m.start.end() - 1);
    for (unsigned q = 0; q < part; ++q)
      for (size_t k = 0; k < cells; ++k) at[k] += parts[q].count[k];
    const Hits& h = parts[part];
    for (size_t e = 0; e < h.used; ++e) m.values[at[h.tagged[e] >> 32]++] = uint32_t(h.tagged[e]);
  });
  return m;
}

}  // namespace

PlotMembers assignPlotMembers(const Map& map, const PlotGrid& g, double ringM, unsigned threads,
                              Progress& progress) {
  const double ring = std::max(0.0, ringM);
  const Eigen::Vector2d o = g.origin - map.offset.head<2>();
  const Eigen::Vector2d u(std::cos(g.angleRad), std::sin(g.angleRad)), v(-u.y(), u.x());
  double maxNudge = 0;
  for (const auto& n : g.nudges) maxNudge = std::max(maxNudge, n.norm());
  // A cell's box grown by the ring spans at most maxNudge + length + ring beyond its own pitch bin on either side.
  const int reachC = 1 + int(std::ceil((maxNudge + g.plotLengthM + 2 * ring) / g.colPitchM));
  const int reachR = 1 + int(std::ceil((maxNudge + g.plotWidthM + 2 * ring) / g.rowPitchM));
  std::vector<Eigen::Vector2d> lo(g.cellCount());
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      const Eigen::Vector2d n = g.nudge(r, c);
      lo[size_t(r) * g.cols + c] = {c * g.colPitchM + n.dot(u), r * g.rowPitchM + n.dot(v)};
    }
  // Bins (r0, c0) for r0 in [-reachR, rows - 1 + reachR] (beyond them no grown box reaches), and one more on each
  // side for points placed there by rounding. Each bin lists the enabled boxes whose grown box meets it.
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
          if (lo[k].x() - ring > u1 || lo[k].x() + g.plotLengthM + ring < u0 || lo[k].y() - ring > v1 ||
              lo[k].y() + g.plotWidthM + ring < v0)
            continue;
          binBoxes.push_back(uint32_t(k));
        }
      binStart[size_t(br) * binCols + bc + 1] = uint32_t(binBoxes.size());
    }
  const size_t n = map.size(), cells = g.cellCount();
  constexpr size_t kBlock = size_t(1) << 18;
  const unsigned parts = detail::partCount(threads, n, kBlock);
  std::vector<Hits> boxHits(parts), ringHits(parts);
  detail::runParts(parts, [&](unsigned part, const std::atomic<bool>& stop) {
    const size_t a = n * part / parts, b = n * (part + 1) / parts;
    Hits &B = boxHits[part], &R = ringHits[part];
    B.count.assign(cells, 0);
    R.count.assign(cells, 0);
    B.tagged = detail::ScratchArray<uint64_t>(b - a + 1024);
    if (ring > 0) R.tagged = detail::ScratchArray<uint64_t>((b - a) / 8 + 1024);
    std::vector<uint32_t> nearBoxes;
    for (size_t i = a; i < b && !stop; ++i) {
      if (part == 0 && ((i - a) & 0xFFFFF) == 0) progress.check(0.5 * double(i - a) / double(b - a), "points in plots");
      const Eigen::Vector2d d = Eigen::Vector2d(map.points[i].x(), map.points[i].y()) - o;
      const double pu = d.dot(u), pv = d.dot(v);
      // Multiplying by the inverse pitch may put a point within rounding of a bin border in the neighbour bin,
      // whose list holds the same boxes there (bins overlap by the margin).
      const double bu = pu * invColPitch - binC0, bv = pv * invRowPitch - binR0;
      if (!(bu >= 0 && bv >= 0 && bu < binCols && bv < binRows)) continue;
      const size_t bin = size_t(bv) * binCols + size_t(bu);
      bool inBox = false;
      nearBoxes.clear();
      for (uint32_t e = binStart[bin]; e < binStart[bin + 1]; ++e) {
        const size_t k = binBoxes[e];
        const double a0 = pu - lo[k].x(), b0 = pv - lo[k].y();
        if (a0 >= 0 && a0 <= g.plotLengthM && b0 >= 0 && b0 <= g.plotWidthM) {
          B.push(k, i);
          inBox = true;
        } else if (ring > 0 && a0 >= -ring && a0 <= g.plotLengthM + ring && b0 >= -ring &&
                   b0 <= g.plotWidthM + ring) {
          nearBoxes.push_back(uint32_t(k));
        }
      }
      if (!inBox)
        for (uint32_t k : nearBoxes) R.push(k, i);
    }
  });
  PlotMembers m;
  m.box = merge(boxHits, cells);
  m.ring = merge(ringHits, cells);
  return m;
}

}  // namespace cc::plots_detail
