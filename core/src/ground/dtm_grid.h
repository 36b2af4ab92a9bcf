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
// Square min (erode) or max (dilate) filter with half width h cells; NaN-free input.
Raster squareFilter(const Raster& r, int h, bool takeMin);

}  // namespace cc::detail
