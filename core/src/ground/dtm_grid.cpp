#include "ground/dtm_grid.h"

#include <algorithm>
#include <deque>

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
// Running min/max over a window of 2h+1 along one line (monotone deque, O(n)).
void filterLine(const float* in, float* out, int n, int stride, int h, bool takeMin) {
  std::deque<int> q;
  auto better = [&](float a, float b) { return takeMin ? a <= b : a >= b; };
  int next = 0;
  for (int i = 0; i < n; ++i) {
    for (; next < n && next <= i + h; ++next) {
      while (!q.empty() && better(in[size_t(next) * stride], in[size_t(q.back()) * stride])) q.pop_back();
      q.push_back(next);
    }
    while (q.front() < i - h) q.pop_front();
    out[size_t(i) * stride] = in[size_t(q.front()) * stride];
  }
}
}  // namespace

Raster squareFilter(const Raster& r, int h, bool takeMin) {
  Raster tmp = r, out = r;
  for (int j = 0; j < r.ny; ++j) filterLine(&r.v[size_t(j) * r.nx], &tmp.v[size_t(j) * r.nx], r.nx, 1, h, takeMin);
  for (int i = 0; i < r.nx; ++i) filterLine(&tmp.v[i], &out.v[i], r.ny, r.nx, h, takeMin);
  return out;
}

}  // namespace cc::detail
