// Raster helpers of the local ground model: a float grid with NaN for "no value", filling gaps by push-pull
// (average down a pyramid, interpolate back up: smooth, O(n), no parameters) and square min/max filters.
#pragma once
#include <cmath>
#include <vector>

namespace cc::detail {

struct Raster {
  int nx = 0, ny = 0;
  std::vector<float> v;  // v[j * nx + i]; NaN = unknown
  Raster() = default;
  Raster(int nx_, int ny_, float fill) : nx(nx_), ny(ny_), v(size_t(nx_) * ny_, fill) {}
  float& at(int i, int j) { return v[size_t(j) * nx + i]; }
  float at(int i, int j) const { return v[size_t(j) * nx + i]; }
  bool known(int i, int j) const { return !std::isnan(at(i, j)); }
};

// Fills every NaN cell from the known ones (unchanged). A raster with no known cell is left as it is.
void fillGaps(Raster& r);
// Buffers of squareFilter, kept by a caller that filters many times: fresh pages for every pass of a progressive
// opening cost more than the filtering (page faults and zeroing of a few megabytes each).
struct FilterScratch {
  std::vector<float> rows, t, cols;
};
// Square min (erode) or max (dilate) filter with half width h cells into out (not r); NaN-free input.
void squareFilter(const Raster& r, int h, bool takeMin, Raster& out, FilterScratch& scratch);

}  // namespace cc::detail
