#include "ground/dtm_grid.h"

#include <algorithm>

#include "cropcloud/parallel.h"

namespace cc::detail {

void fillGaps(Raster& r) {
  bool anyKnown = false, anyGap = false;
  for (float z : r.v) (std::isnan(z) ? anyGap : anyKnown) = true;
  if (!anyKnown || !anyGap) return;
  // Coarser level: mean of the known cells of each 2 x 2 block.
  Raster coarse((r.nx + 1) / 2, (r.ny + 1) / 2, NAN);
  for (int j = 0; j < coarse.ny; ++j)
    for (int i = 0; i < coarse.nx; ++i) {
      double sum = 0;
      int n = 0;
      for (int b = 2 * j; b < std::min(2 * j + 2, r.ny); ++b)
        for (int a = 2 * i; a < std::min(2 * i + 2, r.nx); ++a)
          if (r.known(a, b)) sum += r.at(a, b), ++n;
      if (n) coarse.at(i, j) = float(sum / n);
    }
  if (coarse.nx == r.nx && coarse.ny == r.ny) {  // 1 x 1: the known cell is the only value there is
    for (float& z : r.v)
      if (std::isnan(z)) z = coarse.v[0];
    return;
  }
  fillGaps(coarse);
  // Back up: bilinear interpolation of the coarse cell centres (coarse cell i covers fine cells 2i, 2i+1).
  for (int j = 0; j < r.ny; ++j)
    for (int i = 0; i < r.nx; ++i) {
      if (r.known(i, j)) continue;
      const double fx = std::clamp((i - 0.5) / 2.0, 0.0, double(coarse.nx - 1));
      const double fy = std::clamp((j - 0.5) / 2.0, 0.0, double(coarse.ny - 1));
      const int a = std::min(int(fx), std::max(coarse.nx - 2, 0)), b = std::min(int(fy), std::max(coarse.ny - 2, 0));
      const int a1 = std::min(a + 1, coarse.nx - 1), b1 = std::min(b + 1, coarse.ny - 1);
      const double tx = fx - a, ty = fy - b;
      r.at(i, j) = float((1 - ty) * ((1 - tx) * coarse.at(a, b) + tx * coarse.at(a1, b)) +
                         ty * ((1 - tx) * coarse.at(a, b1) + tx * coarse.at(a1, b1)));
    }
}

namespace {
// Running min/max over the window [i - h, i + h] (clipped to the line) of a contiguous line: a monotone queue of
// candidate indices in a plain array, O(n).
void filterLine(const float* in, float* out, int n, int h, bool takeMin, std::vector<int>& q) {
  q.resize(size_t(n));
  int head = 0, tail = 0, next = 0;
  for (int i = 0; i < n; ++i) {
    for (; next < n && next <= i + h; ++next) {
      const float v = in[next];
      while (tail > head && (takeMin ? v <= in[q[tail - 1]] : v >= in[q[tail - 1]])) --tail;
      q[tail++] = next;
    }
    while (q[head] < i - h) ++head;
    out[i] = in[q[head]];
  }
}

// out (ny x nx) = transpose of in (nx x ny), in cache-sized blocks.
void transpose(const std::vector<float>& in, int nx, int ny, std::vector<float>& out) {
  out.resize(in.size());
  constexpr int B = 32;
  for (int j0 = 0; j0 < ny; j0 += B)
    for (int i0 = 0; i0 < nx; i0 += B)
      for (int j = j0; j < std::min(j0 + B, ny); ++j)
        for (int i = i0; i < std::min(i0 + B, nx); ++i) out[size_t(i) * ny + j] = in[size_t(j) * nx + i];
}

// Filters every line of a (lines x n) array; lines are independent, so any split gives the same values.
void filterLines(const std::vector<float>& in, std::vector<float>& out, int n, int lines, int h, bool takeMin) {
  out.resize(in.size());
  parallelChunks(size_t(lines), 64, [&](size_t a, size_t b, const std::atomic<bool>&) {
    std::vector<int> q;
    for (size_t l = a; l < b; ++l) filterLine(&in[l * size_t(n)], &out[l * size_t(n)], n, h, takeMin, q);
  });
}
}  // namespace

void squareFilter(const Raster& r, int h, bool takeMin, Raster& out, FilterScratch& s) {
  // Rows, then columns as rows of the transposed raster: striding down columns misses the cache on every cell.
  filterLines(r.v, s.rows, r.nx, r.ny, h, takeMin);
  transpose(s.rows, r.nx, r.ny, s.t);
  filterLines(s.t, s.cols, r.ny, r.nx, h, takeMin);
  out.nx = r.nx, out.ny = r.ny;
  transpose(s.cols, r.ny, r.nx, out.v);
}

}  // namespace cc::detail
