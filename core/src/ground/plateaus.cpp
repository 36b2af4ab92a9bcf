// A flat roof is unchanged by an opening whose window fits on it, so roofs wider than the largest window pass the
// progressive opening as terrain. What still sets a roof apart is its walls: the lowest surface rises by the
// building's height from one cell to the next all around it, and terrain does not stand above everything around
// it on a cliff. The regions below are the lowest surface cut along every edge that rises by more than the
// terrain can between neighbouring cells; a region standing above the regions around it on most of its step edges
// is an object of any size. A region lower than some of its neighbours (a courtyard, a terrace below the next, a
// hillside fragment between the contour steps of a slope steeper than the step) is not. Geometry alone cannot
// tell a bare raised bed from a roof (the same shape at another scale), so when raised regions would cover a
// third of the footprint, none is flagged: the raised level is then the terrain.
#include "ground/plateaus.h"

#include <algorithm>
#include <cmath>

namespace cc::detail {
namespace {

// Union-find with the smallest cell index as every set's root, so that ids follow cell order.
uint32_t findRoot(std::vector<uint32_t>& parent, uint32_t a) {
  while (parent[a] != a) a = parent[a] = parent[parent[a]];
  return a;
}

void unite(std::vector<uint32_t>& parent, uint32_t a, uint32_t b) {
  a = findRoot(parent, a), b = findRoot(parent, b);
  if (a != b) parent[std::max(a, b)] = std::min(a, b);
}

struct Tally {
  uint32_t cells = 0, unflagged = 0;
  uint32_t above = 0, below = 0, border = 0;  // step edges where the region is higher / lower; map-border edges
};

}  // namespace

size_t flagRaisedPlateaus(const Raster& zmin, std::vector<uint8_t>& object, double step) {
  const int nx = zmin.nx, ny = zmin.ny;
  const size_t cells = size_t(nx) * ny;
  std::vector<uint32_t> region(cells);
  for (size_t c = 0; c < cells; ++c) region[c] = uint32_t(c);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const size_t c = size_t(j) * nx + i;
      const float z = zmin.v[c];
      if (std::isnan(z)) continue;
      if (i + 1 < nx && std::abs(zmin.v[c + 1] - z) <= step) unite(region, uint32_t(c), uint32_t(c + 1));
      if (j + 1 < ny && std::abs(zmin.v[c + nx] - z) <= step) unite(region, uint32_t(c), uint32_t(c + nx));
    }
  // Compact ids in cell order. Every parent is a smaller cell of the same set (roots are the smallest), so when
  // cell c is reached its parent already holds the set's id; a root takes the next id. Empty cells are never
  // joined, hence never anyone's parent.
  constexpr uint32_t kEmpty = UINT32_MAX;
  uint32_t regions = 0;
  for (size_t c = 0; c < cells; ++c) {
    if (std::isnan(zmin.v[c])) region[c] = kEmpty;
    else region[c] = region[c] == c ? regions++ : region[region[c]];
  }
  std::vector<Tally> t(regions);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const size_t c = size_t(j) * nx + i;
      const uint32_t a = region[c];
      if (a == kEmpty) continue;
      Tally& ta = t[a];
      ++ta.cells;
      ta.unflagged += !object[c];
      const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
      for (int k = 0; k < 4; ++k) {
        const int ii = i + di[k], jj = j + dj[k];
        if (ii < 0 || jj < 0 || ii >= nx || jj >= ny) {
          ++ta.border;
          continue;
        }
        const size_t d = size_t(jj) * nx + ii;
        if (region[d] == a || region[d] == kEmpty) continue;  // joined, or an empty cell that says nothing
        // Cells of different regions differ by more than step, so the edge is a step one way or the other.
        (zmin.v[c] > zmin.v[d] ? ta.above : ta.below) += 1;
      }
    }
  uint32_t largest = 0;
  for (uint32_t a = 1; a < regions; ++a)
    if (t[a].cells > t[largest].cells) largest = a;
  std::vector<uint8_t> raised(regions, 0);
  size_t known = 0, raisedCells = 0;
  for (uint32_t a = 0; a < regions; ++a) {
    const Tally& ta = t[a];
    raised[a] = a != largest && ta.unflagged > 0 && ta.above > 0 && 3 * size_t(ta.below) <= ta.above &&
                ta.border <= 2 * size_t(ta.above);
    known += ta.cells;
    if (raised[a]) raisedCells += ta.cells;
  }
  // Objects stand on the terrain; when the raised level would cover a third of the footprint or more, it is the
  // terrain (raised beds with their paths, terraces), not what stands on it.
  if (3 * raisedCells >= known) return 0;
  size_t flagged = 0;
  for (size_t c = 0; c < cells; ++c)
    if (region[c] != kEmpty && raised[region[c]] && !object[c]) object[c] = 1, ++flagged;
  return flagged;
}

}  // namespace cc::detail
