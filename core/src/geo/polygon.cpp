#include <algorithm>
#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/geo.h"
#include "geo/region_raster.h"

namespace cc {

bool pointInRing(const Ring& ring, double x, double y) {
  bool inside = false;
  const size_t n = ring.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = ring[i];
    const Eigen::Vector2d& b = ring[j];
    if ((a.y() > y) != (b.y() > y) && x < (b.x() - a.x()) * (y - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

bool pointInPolygon(const Polygon& poly, double x, double y) {
  if (!pointInRing(poly.outer, x, y)) return false;
  for (const Ring& h : poly.holes)
    if (pointInRing(h, x, y)) return false;
  return true;
}

double ringArea(const Ring& ring) {
  double a = 0;
  const size_t n = ring.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) a += ring[j].x() * ring[i].y() - ring[i].x() * ring[j].y();
  return 0.5 * a;
}

Eigen::Vector2d ringCentroid(const Ring& ring) {
  if (ring.empty()) return Eigen::Vector2d::Zero();
  // Relative to the first vertex: UTM-sized coordinates would lose precision in the cross products.
  const Eigen::Vector2d o = ring.front();
  double a = 0, cx = 0, cy = 0;
  const size_t n = ring.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d p = ring[j] - o, q = ring[i] - o;
    const double c = p.x() * q.y() - q.x() * p.y();
    a += c;
    cx += (p.x() + q.x()) * c;
    cy += (p.y() + q.y()) * c;
  }
  if (std::abs(a) < 1e-15) {
    Eigen::Vector2d m = Eigen::Vector2d::Zero();
    for (const auto& p : ring) m += p - o;
    return o + m / double(n);
  }
  return o + Eigen::Vector2d(cx, cy) / (3.0 * a);
}

Eigen::Vector2d regionCentroid(const Region& region) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double w = 0;
  for (const Polygon& p : region.polygons) {
    const double a = std::abs(ringArea(p.outer));
    sum += a * ringCentroid(p.outer);
    w += a;
  }
  if (w > 0) return sum / w;
  return region.polygons.empty() ? Eigen::Vector2d::Zero() : ringCentroid(region.polygons.front().outer);
}

namespace {

Polygon toLocal(const Polygon& p, const Eigen::Vector3d& offset) { return detail::polygonToLocal(p, offset); }

void ringBox(const Ring& r, double& x0, double& y0, double& x1, double& y1) {
  x0 = y0 = HUGE_VAL;
  x1 = y1 = -HUGE_VAL;
  for (const auto& v : r) {
    x0 = std::min(x0, v.x());
    y0 = std::min(y0, v.y());
    x1 = std::max(x1, v.x());
    y1 = std::max(y1, v.y());
  }
}

}  // namespace

Indices pointsInPolygon(const Map& map, const Indices& idx, const Polygon& polyOriginal) {
  detail::checkPolygon(polyOriginal);
  const Polygon poly = toLocal(polyOriginal, map.offset);
  double x0, y0, x1, y1;
  ringBox(poly.outer, x0, y0, x1, y1);
  Indices out;
  for (uint32_t i : idx) {
    const Eigen::Vector3f& p = map.points[i];
    if (p.x() < x0 || p.x() > x1 || p.y() < y0 || p.y() > y1) continue;
    if (pointInPolygon(poly, p.x(), p.y())) out.push_back(i);
  }
  return out;
}

XYGridIndex::XYGridIndex(const Map& map, const Indices* idx, double cellM) : map_(&map) {
  const size_t n = idx ? idx->size() : map.size();
  auto at = [&](size_t k) { return idx ? (*idx)[k] : uint32_t(k); };
  if (n == 0) return;
  double xa = HUGE_VAL, ya = HUGE_VAL, xb = -HUGE_VAL, yb = -HUGE_VAL;
  for (size_t k = 0; k < n; ++k) {
    const uint32_t i = at(k);
    if (i >= map.size()) throwUsage("selection", "index " + std::to_string(i) + " is past the map's end");
    const auto& p = map.points[i];
    xa = std::min(xa, double(p.x()));
    ya = std::min(ya, double(p.y()));
    xb = std::max(xb, double(p.x()));
    yb = std::max(yb, double(p.y()));
  }
  const double w = std::max(xb - xa, 1e-6), h = std::max(yb - ya, 1e-6);
  if (!(cellM > 0)) cellM = std::sqrt(w * h * 16.0 / double(n));
  // Cap the cell count near 4 per point so a tiny cell on a huge map cannot exhaust memory.
  const double maxCells = 4.0 * double(n) + 1024.0;
  while ((w / cellM + 1) * (h / cellM + 1) > maxCells) cellM *= 1.5;
  cell_ = cellM;
  x0_ = xa;
  y0_ = ya;
  nx_ = int(w / cellM) + 1;
  ny_ = int(h / cellM) + 1;
  const size_t cells = size_t(nx_) * size_t(ny_);
  std::vector<uint32_t> cellOf(n);
  start_.assign(cells + 1, 0);
  for (size_t k = 0; k < n; ++k) {
    const auto& p = map.points[at(k)];
    const int ix = std::min(nx_ - 1, int((p.x() - x0_) / cell_));
    const int iy = std::min(ny_ - 1, int((p.y() - y0_) / cell_));
    cellOf[k] = uint32_t(size_t(iy) * nx_ + ix);
    ++start_[cellOf[k] + 1];
  }
  for (size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  order_.resize(n);
  std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
  for (size_t k = 0; k < n; ++k) order_[fill[cellOf[k]]++] = at(k);
}

void XYGridIndex::forEachInBox(double x0, double y0, double x1, double y1,
                               const std::function<void(uint32_t)>& f) const {
  if (order_.empty() || x1 < x0 || y1 < y0) return;
  const int i0 = std::max(0, int(std::floor((x0 - x0_) / cell_)));
  const int j0 = std::max(0, int(std::floor((y0 - y0_) / cell_)));
  const int i1 = std::min(nx_ - 1, int(std::floor((x1 - x0_) / cell_)));
  const int j1 = std::min(ny_ - 1, int(std::floor((y1 - y0_) / cell_)));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const size_t c = size_t(j) * nx_ + i;
      for (uint32_t k = start_[c]; k < start_[c + 1]; ++k) {
        const uint32_t p = order_[k];
        const auto& q = map_->points[p];
        if (q.x() >= x0 && q.x() <= x1 && q.y() >= y0 && q.y() <= y1) f(p);
      }
    }
}

Indices XYGridIndex::inCircle(double cx, double cy, double radiusM) const {
  Indices out;
  if (!(radiusM >= 0) || !std::isfinite(cx) || !std::isfinite(cy))
    throwUsage("radius", "a circle needs a finite centre and a radius >= 0");
  const double r2 = radiusM * radiusM;
  forEachInBox(cx - radiusM, cy - radiusM, cx + radiusM, cy + radiusM, [&](uint32_t i) {
    const double dx = map_->points[i].x() - cx, dy = map_->points[i].y() - cy;
    if (dx * dx + dy * dy <= r2) out.push_back(i);
  });
  std::sort(out.begin(), out.end());
  return out;
}

// Cells no polygon edge touches are wholly inside or outside: one test of their centre decides all their points.
// Edge cells are found by sampling each edge every half cell and marking the 3 x 3 cells around each sample,
// which covers every cell an edge passes through (a corner it only clips is next to a sampled cell).
Indices XYGridIndex::inPolygon(const Polygon& polyOriginal) const {
  detail::checkPolygon(polyOriginal);
  Indices out;
  if (!map_ || order_.empty()) return out;
  const Polygon poly = toLocal(polyOriginal, map_->offset);
  double x0, y0, x1, y1;
  ringBox(poly.outer, x0, y0, x1, y1);
  const int i0 = std::max(0, int(std::floor((x0 - x0_) / cell_)));
  const int j0 = std::max(0, int(std::floor((y0 - y0_) / cell_)));
  const int i1 = std::min(nx_ - 1, int(std::floor((x1 - x0_) / cell_)));
  const int j1 = std::min(ny_ - 1, int(std::floor((y1 - y0_) / cell_)));
  if (i1 < i0 || j1 < j0) return out;
  const int w = i1 - i0 + 1, h = j1 - j0 + 1;
  std::vector<uint8_t> edge(size_t(w) * size_t(h), 0);
  auto markRing = [&](const Ring& r) {
    for (size_t a = 0, b = r.size() - 1; a < r.size(); b = a++) {
      const Eigen::Vector2d p = r[b], q = r[a];
      const int steps = int(std::ceil((q - p).norm() / (0.5 * cell_))) + 1;
      for (int k = 0; k <= steps; ++k) {
        const Eigen::Vector2d v = p + (q - p) * (double(k) / steps);
        const int ci = int(std::floor((v.x() - x0_) / cell_)), cj = int(std::floor((v.y() - y0_) / cell_));
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di) {
            const int ii = ci + di - i0, jj = cj + dj - j0;
            if (ii >= 0 && ii < w && jj >= 0 && jj < h) edge[size_t(jj) * w + ii] = 1;
          }
      }
    }
  };
  markRing(poly.outer);
  for (const Ring& r : poly.holes) markRing(r);
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const size_t c = size_t(j) * nx_ + i;
      if (start_[c] == start_[c + 1]) continue;
      if (edge[size_t(j - j0) * w + (i - i0)]) {
        for (uint32_t k = start_[c]; k < start_[c + 1]; ++k) {
          const auto& pt = map_->points[order_[k]];
          if (pointInPolygon(poly, pt.x(), pt.y())) out.push_back(order_[k]);
        }
      } else if (pointInPolygon(poly, x0_ + (i + 0.5) * cell_, y0_ + (j + 0.5) * cell_)) {
        out.insert(out.end(), order_.begin() + start_[c], order_.begin() + start_[c + 1]);
      }
    }
  return out;
}

Indices XYGridIndex::inRegion(const Region& regionOriginal) const {
  if (regionOriginal.polygons.size() == 1) return inPolygon(regionOriginal.polygons[0]);
  Indices out;
  for (const Polygon& p : regionOriginal.polygons) {
    Indices part = inPolygon(p);
    out.insert(out.end(), part.begin(), part.end());
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace cc
