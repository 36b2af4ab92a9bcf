// Region interiors and ground rings: one pass over the map with the regions binned on a coarse grid.
#include "plots/region_members.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/parallel.h"

namespace cc::plots_detail {
namespace {

// A point this close to an edge is inside: boxes are closed (a point on a shared edge belongs to both boxes).
constexpr double kEdgeM = 1e-6;

// One chunk's hits, tagged region << 32 | point, in point order.
struct Hits {
  detail::ScratchArray<uint64_t> tagged;
  size_t used = 0;
  std::vector<size_t> count;
  void push(size_t region, size_t point) {
    if (used == tagged.size()) tagged.grow(used + 1, used);
    tagged[used++] = uint64_t(region) << 32 | uint64_t(point);
    ++count[region];
  }
};

// Concatenates the chunks' hits per region in chunk order: ascending point order within each region.
Members merge(const std::vector<Hits>& chunks, size_t regions, unsigned threads) {
  Members m;
  m.start.assign(regions + 1, 0);
  std::vector<size_t> at(chunks.size() * regions);
  for (size_t k = 0; k < regions; ++k) {
    size_t pos = m.start[k];
    for (size_t c = 0; c < chunks.size(); ++c) at[c * regions + k] = pos, pos += chunks[c].count[k];
    m.start[k + 1] = pos;
  }
  m.values = detail::ScratchArray<uint32_t>(m.start[regions]);
  parallelChunks(
      chunks.size(), 1,
      [&](size_t c, size_t, const std::atomic<bool>&) {
        size_t* next = at.data() + c * regions;
        const Hits& h = chunks[c];
        for (size_t e = 0; e < h.used; ++e) m.values[next[h.tagged[e] >> 32]++] = uint32_t(h.tagged[e]);
      },
      threads);
  return m;
}

// One edge a -> a + e of a region's ring, with what the tests below need precomputed.
struct Edge {
  double ax, ay, by, ex, ey, invLen2, xPerY;  // b = a + e, b.y kept as given (the crossing test compares the
                                              // same values at a vertex shared by two edges); xPerY = ex / ey
};

// A region in the map's local frame: the edges of its rings (outer and holes, each polygon's) and its bounding box.
struct LocalRegion {
  std::vector<Edge> edges;
  double x0 = HUGE_VAL, y0 = HUGE_VAL, x1 = -HUGE_VAL, y1 = -HUGE_VAL;
  // One convex counter-clockwise ring (a plot box): inward unit normals n and offsets c of its edges, a point p at
  // n.p + c from each edge line (inside where every one is >= 0), tested without the crossing loop.
  bool convex = false;
  std::vector<Eigen::Vector3d> lines;  // (n.x, n.y, c)
};

void makeConvex(LocalRegion& L, size_t rings) {
  if (rings != 1 || L.edges.size() < 3) return;
  for (size_t i = 0, n = L.edges.size(); i < n; ++i) {
    const Edge &a = L.edges[i], &b = L.edges[(i + 1) % n];
    if (a.ex * b.ey - a.ey * b.ex <= 0) return;  // a right turn, or a repeated vertex: not a strictly convex CCW ring
  }
  for (const Edge& e : L.edges) {
    const double len = std::sqrt(e.ex * e.ex + e.ey * e.ey);
    const Eigen::Vector2d n(-e.ey / len, e.ex / len);
    L.lines.emplace_back(n.x(), n.y(), -(n.x() * e.ax + n.y() * e.ay));
  }
  L.convex = true;
}

// Even-odd crossing test over all rings (holes and several polygons alike).
bool crossingInside(const LocalRegion& r, double x, double y) {
  bool inside = false;
  for (const Edge& e : r.edges)
    if ((e.by > y) != (e.ay > y) && x < e.ax + (y - e.ay) * e.xPerY) inside = !inside;
  return inside;
}

// Squared distance from (x, y) to the nearest edge of the region.
double edgeDistance2(const LocalRegion& r, double x, double y) {
  double d2 = HUGE_VAL;
  for (const Edge& e : r.edges) {
    const double t = std::clamp(((x - e.ax) * e.ex + (y - e.ay) * e.ey) * e.invLen2, 0.0, 1.0);
    const double dx = e.ax + t * e.ex - x, dy = e.ay + t * e.ey - y;
    d2 = std::min(d2, dx * dx + dy * dy);
  }
  return d2;
}

}  // namespace

std::vector<Region> plotRegions(const std::vector<PlotCell>& cells) {
  std::vector<Region> boxes(cells.size());
  for (size_t i = 0; i < cells.size(); ++i) {
    boxes[i].id = cells[i].id;
    boxes[i].polygons.push_back({Ring(cells[i].corners.begin(), cells[i].corners.end()), {}});
  }
  return boxes;
}

RegionMembers assignRegionMembers(const Map& map, const std::vector<Region>& regions, double ringM, unsigned threads,
                                  Progress& progress) {
  const double ring = std::max(0.0, ringM);
  const size_t nr = regions.size();
  if (nr >= (size_t(1) << 31)) throwUsage("regions", "too many regions");
  std::vector<LocalRegion> local(nr);
  double gx0 = HUGE_VAL, gy0 = HUGE_VAL, gx1 = -HUGE_VAL, gy1 = -HUGE_VAL;
  std::vector<double> sizes;
  for (size_t k = 0; k < nr; ++k) {
    LocalRegion& L = local[k];
    size_t rings = 0;
    for (const Polygon& poly : regions[k].polygons) {
      auto add = [&](const Ring& in) {
        if (in.size() < 3) return;
        ++rings;
        for (size_t i = 0, n = in.size(), j = n - 1; i < n; j = i++) {
          const Eigen::Vector2d a = in[j] - map.offset.head<2>(), b = in[i] - map.offset.head<2>();
          const double ex = b.x() - a.x(), ey = b.y() - a.y(), len2 = ex * ex + ey * ey;
          if (!(len2 > 0)) continue;  // a ring closed by repeating its first vertex (GeoJSON's rule)
          L.edges.push_back({a.x(), a.y(), b.y(), ex, ey, 1 / len2, ey != 0 ? ex / ey : 0.0});
          L.x0 = std::min(L.x0, b.x()), L.x1 = std::max(L.x1, b.x());
          L.y0 = std::min(L.y0, b.y()), L.y1 = std::max(L.y1, b.y());
        }
      };
      add(poly.outer);
      for (const Ring& h : poly.holes) add(h);
    }
    if (L.edges.empty()) continue;
    makeConvex(L, rings);
    L.x0 -= ring + kEdgeM, L.y0 -= ring + kEdgeM, L.x1 += ring + kEdgeM, L.y1 += ring + kEdgeM;
    gx0 = std::min(gx0, L.x0), gy0 = std::min(gy0, L.y0), gx1 = std::max(gx1, L.x1), gy1 = std::max(gy1, L.y1);
    sizes.push_back(std::max(L.x1 - L.x0, L.y1 - L.y0));
  }
  RegionMembers m;
  const size_t n = map.size();
  if (sizes.empty()) {
    m.inside.start.assign(nr + 1, 0), m.ring.start.assign(nr + 1, 0);
    return m;
  }
  // Bins about a quarter of a typical grown region wide, so a point meets few regions; at most ~4 M bins.
  std::nth_element(sizes.begin(), sizes.begin() + long(sizes.size() / 2), sizes.end());
  double bin = std::max(0.25 * sizes[sizes.size() / 2], 1e-3);
  bin = std::max(bin, std::sqrt((gx1 - gx0) * (gy1 - gy0) / 4e6));
  const int bx = int(std::floor((gx1 - gx0) / bin)) + 1, by = int(std::floor((gy1 - gy0) / bin)) + 1;
  std::vector<uint32_t> binStart(size_t(bx) * by + 1, 0), binRegions;
  {
    std::vector<uint32_t> cnt(size_t(bx) * by, 0);
    auto span = [&](const LocalRegion& L, int& i0, int& i1, int& j0, int& j1) {
      i0 = std::clamp(int(std::floor((L.x0 - gx0) / bin)), 0, bx - 1), i1 = std::clamp(int(std::floor((L.x1 - gx0) / bin)), 0, bx - 1);
      j0 = std::clamp(int(std::floor((L.y0 - gy0) / bin)), 0, by - 1), j1 = std::clamp(int(std::floor((L.y1 - gy0) / bin)), 0, by - 1);
    };
    for (int pass = 0; pass < 2; ++pass) {
      for (size_t k = 0; k < nr; ++k) {
        if (local[k].edges.empty()) continue;
        int i0, i1, j0, j1;
        span(local[k], i0, i1, j0, j1);
        for (int j = j0; j <= j1; ++j)
          for (int i = i0; i <= i1; ++i) {
            const size_t b = size_t(j) * bx + i;
            if (pass == 0) ++binStart[b + 1];
            else binRegions[cnt[b]++] = uint32_t(k);
          }
      }
      if (pass == 0) {
        for (size_t b = 1; b < binStart.size(); ++b) binStart[b] += binStart[b - 1];
        binRegions.resize(binStart.back());
        std::copy(binStart.begin(), binStart.end() - 1, cnt.begin());
      }
    }
  }
  const double ring2 = ring > 0 ? ring * ring : -1.0;
  // Chunks of at least kBlock points and at most 64 of them (each holds a count per region): fixed by n alone.
  constexpr size_t kBlock = size_t(1) << 18;
  const size_t chunk = std::max(kBlock, (n + 63) / 64);
  std::vector<Hits> inHits(chunkCount(n, chunk)), ringHits(inHits.size());
  const ChunkRun run{threads, &progress, "points in plots", 0.0, 0.5};
  parallelChunks(n, chunk, run, [&](unsigned, size_t a, size_t b, const std::atomic<bool>& stop) {
    Hits &I = inHits[a / chunk], &R = ringHits[a / chunk];
    I.count.assign(nr, 0);
    R.count.assign(nr, 0);
    I.tagged = detail::ScratchArray<uint64_t>(b - a + 1024);
    if (ring > 0) R.tagged = detail::ScratchArray<uint64_t>((b - a) / 8 + 1024);
    std::vector<uint32_t> near;
    for (size_t i = a; i < b && !stop; ++i) {
      const double x = map.points[i].x(), y = map.points[i].y();
      const double fx = (x - gx0) / bin, fy = (y - gy0) / bin;
      if (!(fx >= 0 && fy >= 0 && fx < bx && fy < by)) continue;
      const size_t bi = size_t(fy) * bx + size_t(fx);
      bool inAny = false;
      near.clear();
      for (uint32_t e = binStart[bi]; e < binStart[bi + 1]; ++e) {
        const uint32_t k = binRegions[e];
        const LocalRegion& L = local[k];
        if (x < L.x0 || x > L.x1 || y < L.y0 || y > L.y1) continue;
        if (L.convex) {
          double outside = -HUGE_VAL;  // the largest distance outside an edge line: a lower bound of the distance
          for (const Eigen::Vector3d& l : L.lines) outside = std::max(outside, -(l.x() * x + l.y() * y + l.z()));
          if (outside <= 0) {
            I.push(k, i);
            inAny = true;
            continue;
          }
          if (outside > kEdgeM && outside * outside > ring2) continue;
        } else if (crossingInside(L, x, y)) {
          I.push(k, i);
          inAny = true;
          continue;
        }
        const double d2 = edgeDistance2(L, x, y);
        if (d2 <= kEdgeM * kEdgeM) {
          I.push(k, i);
          inAny = true;
        } else if (d2 <= ring2) {
          near.push_back(k);
        }
      }
      if (!inAny)
        for (uint32_t k : near) R.push(k, i);
    }
  });
  m.inside = merge(inHits, nr, threads);
  m.ring = merge(ringHits, nr, threads);
  return m;
}

}  // namespace cc::plots_detail
