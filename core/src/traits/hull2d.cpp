#include <algorithm>
#include <cmath>

#include "cropcloud/traits.h"

namespace cc {

namespace {
double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}
}  // namespace

std::vector<Eigen::Vector2d> convexHull2D(std::vector<Eigen::Vector2d> pts) {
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
