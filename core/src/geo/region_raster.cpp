#include "geo/region_raster.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "cropcloud/error.h"

namespace cc::detail {

Polygon polygonToLocal(const Polygon& p, const Eigen::Vector3d& offset) {
  Polygon q = p;
  const Eigen::Vector2d o = offset.head<2>();
  for (auto& v : q.outer) v -= o;
  for (auto& h : q.holes)
    for (auto& v : h) v -= o;
  return q;
}

void checkPolygon(const Polygon& p) {
  if (p.outer.size() < 3) throwUsage("polygon", "a polygon needs at least 3 vertices");
  for (const auto& v : p.outer)
    if (!v.allFinite()) throwUsage("polygon", "a polygon vertex is not finite");
  for (const Ring& h : p.holes)
    for (const auto& v : h)
      if (!v.allFinite()) throwUsage("polygon", "a hole vertex is not finite");
}

namespace {

// About 2^18 cells: small enough that 16-bit codes stay in a 1 MB L2 cache under a random point order, fine
// enough that a 4 x 1.5 m plot in a 50 m trial is mostly whole cells (~8 % of its area in edge cells).
constexpr double kTargetCells = 131072;

}  // namespace

bool RegionRaster::inRegion(uint32_t r, double x, double y) const {
  const LocalRegion& reg = regions_[r];
  for (size_t k = 0; k < reg.polygons.size(); ++k) {
    const auto& b = reg.boxes[k];
    if (x < b[0] || x > b[2] || y < b[1] || y > b[3]) continue;
    if (pointInPolygon(reg.polygons[k], x, y)) return true;
  }
  return false;
}

RegionRaster::RegionRaster(const std::vector<Region>& regionsOriginal, const Eigen::Vector3d& offset) {
  regions_.resize(regionsOriginal.size());
  double xa = HUGE_VAL, ya = HUGE_VAL, xb = -HUGE_VAL, yb = -HUGE_VAL;
  for (size_t r = 0; r < regionsOriginal.size(); ++r)
    for (const Polygon& p : regionsOriginal[r].polygons) {
      checkPolygon(p);
      Polygon q = polygonToLocal(p, offset);
      std::array<double, 4> b = {HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
      for (const auto& v : q.outer) b = {std::min(b[0], v.x()), std::min(b[1], v.y()), std::max(b[2], v.x()),
                                         std::max(b[3], v.y())};
      xa = std::min(xa, b[0]), ya = std::min(ya, b[1]), xb = std::max(xb, b[2]), yb = std::max(yb, b[3]);
      regions_[r].polygons.push_back(std::move(q));
      regions_[r].boxes.push_back(b);
    }
  if (!(xb >= xa)) return;  // no polygon at all
  if (regions_.size() >= (size_t(1) << 30)) throwUsage("regions", "too many regions for one query");
  const double w = std::max(xb - xa, 1e-6), h = std::max(yb - ya, 1e-6);
  cell_ = std::sqrt(w * h / kTargetCells);
  cell_ = std::max({cell_, w / 65536, h / 65536});
  while ((w / cell_ + 1) * (h / cell_ + 1) > 1.5 * kTargetCells) cell_ *= 1.05;
  invCell_ = 1.0 / cell_;
  x0_ = xa;
  y0_ = ya;
  nx_ = int(w * invCell_) + 1;
  ny_ = int(h * invCell_) + 1;
  const size_t cells = size_t(nx_) * size_t(ny_);
  std::vector<uint32_t> codes(cells, 0);
  firstList_ = 1 + 2 * uint32_t(regions_.size());
  std::vector<std::vector<uint32_t>> lists;
  std::map<std::vector<uint32_t>, uint32_t> listId;

  // entry = 2r + t; a cell's entries are sorted by region (regions are added in ascending order) and a region's
  // whole-cell entry (t = 0) overrides its test entry.
  auto add = [&](size_t c, uint32_t entry) {
    uint32_t& code = codes[c];
    if (code == 0) {
      code = 1 + entry;
      return;
    }
    std::vector<uint32_t> list = code < firstList_ ? std::vector<uint32_t>{code - 1} : lists[code - firstList_];
    if ((list.back() >> 1) == (entry >> 1))
      list.back() = std::min(list.back(), entry);
    else
      list.push_back(entry);
    if (list.size() == 1) {
      code = 1 + list[0];
      return;
    }
    auto it = listId.find(list);
    if (it == listId.end()) {
      it = listId.emplace(list, firstList_ + uint32_t(lists.size())).first;
      lists.push_back(list);
    }
    code = it->second;
  };
  auto cellX = [&](double x) { return int(std::floor((x - x0_) * invCell_)); };
  auto cellY = [&](double y) { return int(std::floor((y - y0_) * invCell_)); };
  // Cells within this of an edge count as crossed: far more than any rounding in the point-to-cell mapping or in
  // the ring test, so the points of an uncrossed cell all share its centre's answer.
  const double margin = 0.01 * cell_;

  for (uint32_t r = 0; r < regions_.size(); ++r)
    for (size_t k = 0; k < regions_[r].polygons.size(); ++k) {
      const Polygon& poly = regions_[r].polygons[k];
      const auto& b = regions_[r].boxes[k];
      const int i0 = std::max(0, cellX(b[0] - margin)), j0 = std::max(0, cellY(b[1] - margin));
      const int i1 = std::min(nx_ - 1, cellX(b[2] + margin)), j1 = std::min(ny_ - 1, cellY(b[3] + margin));
      const int bw = i1 - i0 + 1, bh = j1 - j0 + 1;
      std::vector<uint8_t> edge(size_t(bw) * size_t(bh), 0);
      // Each edge marks, row by row, the cells its part inside that row's band (grown by the margin) spans.
      auto markRing = [&](const Ring& ring) {
        for (size_t a = 0, z = ring.size() - 1; a < ring.size(); z = a++) {
          const Eigen::Vector2d p = ring[z], q = ring[a];
          const int ja = std::max(j0, cellY(std::min(p.y(), q.y()) - margin));
          const int jb = std::min(j1, cellY(std::max(p.y(), q.y()) + margin));
          for (int j = ja; j <= jb; ++j) {
            double xlo = std::min(p.x(), q.x()), xhi = std::max(p.x(), q.x());
            if (q.y() != p.y()) {
              const double y0 = y0_ + j * cell_ - margin, y1 = y0_ + (j + 1) * cell_ + margin;
              const double ta = (y0 - p.y()) / (q.y() - p.y()), tb = (y1 - p.y()) / (q.y() - p.y());
              const double t0 = std::max(0.0, std::min(ta, tb)), t1 = std::min(1.0, std::max(ta, tb));
              if (t0 > t1) continue;
              const double xa0 = p.x() + t0 * (q.x() - p.x()), xa1 = p.x() + t1 * (q.x() - p.x());
              xlo = std::min(xa0, xa1), xhi = std::max(xa0, xa1);
            }
            const int ia = std::max(i0, cellX(xlo - margin)), ib = std::min(i1, cellX(xhi + margin));
            for (int i = ia; i <= ib; ++i) edge[size_t(j - j0) * bw + size_t(i - i0)] = 1;
          }
        }
      };
      markRing(poly.outer);
      for (const Ring& hole : poly.holes)
        if (hole.size() >= 3) markRing(hole);
      for (int j = j0; j <= j1; ++j) {
        const uint8_t* row = &edge[size_t(j - j0) * bw];
        for (int i = i0; i <= i1;) {
          if (row[i - i0]) {
            add(size_t(j) * nx_ + i, 2 * r + 1);
            ++i;
            continue;
          }
          // A run of uncrossed cells is wholly inside or wholly outside: its first centre decides.
          int e = i;
          while (e <= i1 && !row[e - i0]) ++e;
          if (pointInPolygon(poly, x0_ + (i + 0.5) * cell_, y0_ + (j + 0.5) * cell_))
            for (int c = i; c < e; ++c) add(size_t(j) * nx_ + c, 2 * r);
          i = e;
        }
      }
    }

  listStart_.assign(1, 0);
  for (const auto& l : lists) {
    listEntries_.insert(listEntries_.end(), l.begin(), l.end());
    listStart_.push_back(uint32_t(listEntries_.size()));
  }
  if (size_t(firstList_) + lists.size() <= 65536)
    codes16_.assign(codes.begin(), codes.end());
  else
    codes32_ = std::move(codes);
}

}  // namespace cc::detail

namespace cc {

std::vector<Indices> pointsInRegions(const Map& map, const std::vector<Region>& regionsOriginal, Progress& progress,
                                     unsigned threads) {
  const detail::RegionRaster raster(regionsOriginal, map.offset);
  const detail::GroupedMembers<uint32_t> g = detail::collectMembers<uint32_t>(
      raster, map, threads, progress, "points in regions", 1.0, [](size_t i) { return uint32_t(i); });
  std::vector<Indices> out(raster.regionCount());
  for (size_t r = 0; r < out.size(); ++r) out[r].assign(g.values.data() + g.start[r], g.values.data() + g.start[r + 1]);
  return out;
}

}  // namespace cc
