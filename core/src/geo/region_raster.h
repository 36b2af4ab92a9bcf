// Many regions over one map in one pass over its points (seed 000: a trial's 112-120 plot polygons): a raster over
// the regions' extent whose cells each know which regions cover them wholly and which have an edge crossing them,
// so only the points of edge cells take point-in-polygon tests. Internal to core (geo and heights use it).
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstddef>
#include <vector>

#include "common/scratch_array.h"
#include "cropcloud/geo.h"
#include "cropcloud/parallel.h"
#include "cropcloud/progress.h"

namespace cc::detail {

// The polygon in the map's local frame (vertex minus offset, in doubles: every region query does the same, so
// they agree point for point).
Polygon polygonToLocal(const Polygon& p, const Eigen::Vector3d& offset);
// Throws Usage for an outer ring of fewer than 3 vertices or a non-finite vertex (outer ring or hole).
void checkPolygon(const Polygon& p);

class RegionRaster {
 public:
  // regionsOriginal in the original frame; a region with no polygon holds no point. Throws as checkPolygon.
  RegionRaster(const std::vector<Region>& regionsOriginal, const Eigen::Vector3d& offset);

  size_t regionCount() const { return regions_.size(); }

  // Calls f(i, r) for every point i in [begin, end) of map and every region r holding it (inside any of its
  // polygons, holes excluded; the same test as pointsInPolygon): i ascending, for one i the regions ascending.
  template <class F>
  void forEachMember(const Map& map, size_t begin, size_t end, F&& f) const {
    if (codes16_.empty() && codes32_.empty()) return;
    if (!codes16_.empty())
      scan(map, begin, end, codes16_.data(), f);
    else
      scan(map, begin, end, codes32_.data(), f);
  }

 private:
  struct LocalRegion {
    std::vector<Polygon> polygons;
    std::vector<std::array<double, 4>> boxes;  // x0, y0, x1, y1 of each outer ring
  };

  bool inRegion(uint32_t r, double x, double y) const;

  // Two stages per block of points so that the unpredictable "is this point in any region" branch becomes a
  // branch-free compaction: under a random point order (a merged or thinned map) a branch per point would
  // mispredict about every other point.
  template <class Code, class F>
  void scan(const Map& map, size_t begin, size_t end, const Code* codes, F& f) const {
    constexpr size_t kBlock = 512;
    uint32_t at[kBlock], code[kBlock];
    const double nx = double(nx_), ny = double(ny_), lastX = nx - 1, lastY = ny - 1;
    for (size_t b0 = begin; b0 < end; b0 += kBlock) {
      const size_t b1 = std::min(end, b0 + kBlock);
      size_t m = 0;
      for (size_t i = b0; i < b1; ++i) {
        const Eigen::Vector3f& p = map.points[i];
        const double fx = (double(p.x()) - x0_) * invCell_, fy = (double(p.y()) - y0_) * invCell_;
        const bool inside = (fx >= 0) & (fy >= 0) & (fx < nx) & (fy < ny);
        const double cx = std::min(std::max(fx, 0.0), lastX), cy = std::min(std::max(fy, 0.0), lastY);
        const uint32_t c = codes[size_t(int(cy)) * size_t(nx_) + size_t(int(cx))];
        at[m] = uint32_t(i - b0);
        code[m] = c;
        m += size_t(inside & (c != 0));
      }
      for (size_t k = 0; k < m; ++k) {
        const size_t i = b0 + at[k];
        const uint32_t c = code[k];
        const Eigen::Vector3f& p = map.points[i];
        if (c < firstList_) {
          const uint32_t r = (c - 1) >> 1;
          if (!((c - 1) & 1) || inRegion(r, p.x(), p.y())) f(i, r);
          continue;
        }
        const uint32_t l = c - firstList_;
        for (uint32_t e = listStart_[l]; e < listStart_[l + 1]; ++e) {
          const uint32_t r = listEntries_[e] >> 1;
          if (!(listEntries_[e] & 1) || inRegion(r, p.x(), p.y())) f(i, r);
        }
      }
    }
  }

  std::vector<LocalRegion> regions_;
  double x0_ = 0, y0_ = 0, cell_ = 1, invCell_ = 1;
  int nx_ = 0, ny_ = 0;
  // Cell codes: 0 = no region; 1 + 2r + t for the one region r (t = 1: its edge crosses the cell, test each point;
  // t = 0: the cell lies wholly inside it); from firstList_ on, an index into the lists of such entries (2r + t)
  // for cells several regions reach. 16 bits when they fit: the table then stays in L2 cache.
  uint32_t firstList_ = 1;
  std::vector<uint16_t> codes16_;
  std::vector<uint32_t> codes32_;
  std::vector<uint32_t> listStart_, listEntries_;
};

// The members of every region, grouped: values[start[r] .. start[r + 1]) hold value(i) for region r's points i,
// in ascending i.
template <class T>
struct GroupedMembers {
  ScratchArray<T> values;
  std::vector<size_t> start;  // regionCount + 1
};

// Points per chunk of a pass that tags points with their regions: at least kMemberBlock, and few enough chunks
// (at most kMemberChunks) that their per-region counts stay small. Depends on the map's size only.
constexpr size_t kMemberBlock = size_t(1) << 18, kMemberChunks = 64;
inline size_t memberChunk(size_t n) { return std::max(kMemberBlock, (n + kMemberChunks - 1) / kMemberChunks); }

// One pass over the map in fixed chunks (threads: 0 = maxThreads()): each chunk tags its members with their
// region in point order, then scatters them into the grouped array at offsets given by the counts of the chunks
// before it, so the result is the same for any thread count. value(i) is called once per member point. Progress
// is reported over [0, progressShare) of the stage.
template <class T, class ValueOf>
GroupedMembers<T> collectMembers(const RegionRaster& raster, const Map& map, unsigned threads, Progress& progress,
                                 const char* stage, double progressShare, const ValueOf& value) {
  struct Tagged {
    uint32_t region;
    T value;
  };
  struct Chunk {
    ScratchArray<Tagged> tagged;
    size_t used = 0;
    std::vector<size_t> count;
  };
  const size_t n = map.size(), regions = raster.regionCount(), chunk = memberChunk(n);
  std::vector<Chunk> cs(chunkCount(n, chunk));
  const ChunkRun tagging{threads, &progress, stage, 0.0, progressShare};
  parallelChunks(n, chunk, tagging, [&](unsigned, size_t a, size_t b, const std::atomic<bool>& stop) {
    Chunk& P = cs[a / chunk];
    P.count.assign(regions, 0);
    P.tagged = ScratchArray<Tagged>(b - a + 1024);  // one region a point unless regions overlap
    size_t last = SIZE_MAX;
    T v{};
    for (size_t k0 = a; k0 < b && !stop; k0 += kMemberBlock)
      raster.forEachMember(map, k0, std::min(b, k0 + kMemberBlock), [&](size_t i, uint32_t r) {
        if (i != last) v = value(i), last = i;
        if (P.used == P.tagged.size()) P.tagged.grow(P.used + 1, P.used);
        P.tagged[P.used++] = {r, v};
        ++P.count[r];
      });
  });
  // Region-major offsets, chunks in order within a region: ascending points in every region.
  GroupedMembers<T> out;
  out.start.assign(regions + 1, 0);
  std::vector<size_t> at(cs.size() * regions);
  for (size_t r = 0; r < regions; ++r) {
    size_t pos = out.start[r];
    for (size_t c = 0; c < cs.size(); ++c) at[c * regions + r] = pos, pos += cs[c].count[r];
    out.start[r + 1] = pos;
  }
  out.values = ScratchArray<T>(out.start[regions]);
  parallelChunks(
      cs.size(), 1,
      [&](size_t c, size_t, const std::atomic<bool>&) {
        size_t* next = at.data() + c * regions;
        const Chunk& P = cs[c];
        T* dst = out.values.data();
        for (size_t k = 0; k < P.used; ++k) dst[next[P.tagged[k].region]++] = P.tagged[k].value;
      },
      threads);
  return out;
}

}  // namespace cc::detail
