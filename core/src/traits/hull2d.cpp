#include <algorithm>
#include <cmath>

#include "cropcloud/traits.h"

namespace cc {

namespace {
double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}
}  // namespace

// Akl-Toussaint: points well inside the octagon of the extreme points in x, y, x + y and x - y cannot be hull
// vertices, and on a dense crown that is nearly all of them, so the sort below sees a few percent of the points.
// The margin keeps every point that rounding could put on the octagon's boundary or outside it.
void dropInteriorPoints(std::vector<Eigen::Vector2d>& pts) {
  if (pts.size() < 64) return;
  size_t ext[8] = {0, 0, 0, 0, 0, 0, 0, 0};  // min x, min x-y... in counter-clockwise order around the octagon
  auto key = [](const Eigen::Vector2d& p, int e) {
    switch (e) {
      case 0: return -p.x();
      case 1: return -p.x() - p.y();
      case 2: return -p.y();
      case 3: return p.x() - p.y();
      case 4: return p.x();
      case 5: return p.x() + p.y();
      case 6: return p.y();
      default: return p.y() - p.x();
    }
  };
  for (size_t i = 1; i < pts.size(); ++i)
    for (int e = 0; e < 8; ++e)
      if (key(pts[i], e) > key(pts[ext[e]], e)) ext[e] = i;
  // Order: min x (left), min x+y, min y, max x-y, max x, max x+y, max y, max y-x: counter-clockwise.
  Eigen::Vector2d oct[8];
  for (int e = 0; e < 8; ++e) oct[e] = pts[ext[e]];
  double scale = 0;
  for (int e = 0; e < 8; ++e) scale = std::max({scale, std::abs(oct[e].x()), std::abs(oct[e].y())});
  const double margin = 1e-9 * std::max(scale * scale, 1e-30);
  auto inside = [&](const Eigen::Vector2d& p) {
    for (int e = 0; e < 8; ++e) {
      const Eigen::Vector2d& a = oct[e];
      const Eigen::Vector2d& b = oct[(e + 1) % 8];
      if (a == b) continue;  // coincident extremes: a degenerate side
      if (cross(a, b, p) <= margin) return false;
    }
    return true;
  };
  pts.erase(std::remove_if(pts.begin(), pts.end(), inside), pts.end());
}

std::vector<Eigen::Vector2d> convexHull2D(std::vector<Eigen::Vector2d> pts) {
  dropInteriorPoints(pts);
  std::sort(pts.begin(), pts.end(),
            [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y(); });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  const size_t n = pts.size();
  if (n < 3) return pts;
  std::vector<Eigen::Vector2d> h(2 * n);
  size_t k = 0;
  for (size_t i = 0; i < n; ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (size_t i = n - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  return h;  // collinear input leaves the two extreme points
}

FarthestPair farthestPair(const std::vector<Eigen::Vector2d>& hull) {
  FarthestPair best;
  const size_t n = hull.size();
  if (n == 0) return best;
  best.a = best.b = hull[0];
  if (n == 1) return best;
  if (n == 2) {
    best.b = hull[1];
    best.distance = (hull[1] - hull[0]).norm();
    return best;
  }
  // For each edge (i, i+1) advance the antipodal vertex j while the triangle area grows; the farthest pair is
  // among the antipodal pairs met.
  auto area2 = [&](size_t i, size_t j, size_t k) { return std::abs(cross(hull[i], hull[j], hull[k])); };
  double bestD2 = -1;
  auto consider = [&](size_t i, size_t j) {
    const double d2 = (hull[i] - hull[j]).squaredNorm();
    if (d2 > bestD2) {
      bestD2 = d2;
      best.a = hull[i];
      best.b = hull[j];
    }
  };
  size_t j = 1;
  for (size_t i = 0; i < n; ++i) {
    const size_t i1 = (i + 1) % n;
    while (area2(i, i1, (j + 1) % n) > area2(i, i1, j)) j = (j + 1) % n;
    consider(i, j);
    consider(i1, j);
  }
  best.distance = std::sqrt(bestD2);
  return best;
}

double polygonArea(const std::vector<Eigen::Vector2d>& poly) {
  double a = 0;
  const size_t n = poly.size();
  if (n < 3) return 0;
  for (size_t i = 0, j = n - 1; i < n; j = i++) a += poly[j].x() * poly[i].y() - poly[i].x() * poly[j].y();
  return 0.5 * std::abs(a);
}

}  // namespace cc
