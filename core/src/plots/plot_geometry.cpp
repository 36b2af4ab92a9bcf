#include "plots/plot_geometry.h"

#include <algorithm>
#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/plots.h"

namespace cc::plots_detail {
namespace {
double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}
}  // namespace

std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

double polygonArea(const std::vector<Eigen::Vector2d>& poly) {
  double a = 0;
  for (size_t i = 0, n = poly.size(); i < n; ++i) {
    const auto& p = poly[i];
    const auto& q = poly[(i + 1) % n];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

double convexIntersectionArea(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  std::vector<Eigen::Vector2d> out = a;
  for (size_t i = 0; i < b.size() && !out.empty(); ++i) {
    const Eigen::Vector2d& e0 = b[i];
    const Eigen::Vector2d& e1 = b[(i + 1) % b.size()];
    std::vector<Eigen::Vector2d> in;
    in.swap(out);
    for (size_t j = 0; j < in.size(); ++j) {
      const Eigen::Vector2d& p = in[j];
      const Eigen::Vector2d& q = in[(j + 1) % in.size()];
      const double sp = cross(e0, e1, p), sq = cross(e0, e1, q);
      if (sp >= 0) out.push_back(p);
      if ((sp >= 0) != (sq >= 0)) out.push_back(p + (q - p) * (sp / (sp - sq)));
    }
  }
  return out.size() < 3 ? 0.0 : std::abs(polygonArea(out));
}

}  // namespace cc::plots_detail

namespace cc {

OrientedBox minAreaBox(const std::vector<Eigen::Vector2d>& pts) {
  if (pts.empty()) throwProcessing("oriented box", "no points");
  const std::vector<Eigen::Vector2d> hull = plots_detail::convexHull(pts);
  OrientedBox best;
  best.points = pts.size();
  if (hull.size() < 3) {
    // A point or a segment: a degenerate box along the segment.
    const Eigen::Vector2d a = hull.front(), b = hull.back();
    best.centre = 0.5 * (a + b);
    best.lengthM = (b - a).norm();
    best.angleRad = best.lengthM > 0 ? std::atan2(b.y() - a.y(), b.x() - a.x()) : 0.0;
  } else {
    double bestArea = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < hull.size(); ++i) {
      const Eigen::Vector2d e = (hull[(i + 1) % hull.size()] - hull[i]).normalized();
      const Eigen::Vector2d n(-e.y(), e.x());
      double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
      for (const auto& p : hull) {
        const double u = p.dot(e), v = p.dot(n);
        u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
      }
      const double area = (u1 - u0) * (v1 - v0);
      if (area < bestArea) {
        bestArea = area;
        best.centre = e * (0.5 * (u0 + u1)) + n * (0.5 * (v0 + v1));
        best.lengthM = u1 - u0;
        best.widthM = v1 - v0;
        best.angleRad = std::atan2(e.y(), e.x());
      }
    }
  }
  if (best.widthM > best.lengthM) {
    std::swap(best.widthM, best.lengthM);
    best.angleRad += M_PI / 2;
  }
  // Canonical angle in (-pi/2, pi/2]: a box does not change under a half turn.
  while (best.angleRad > M_PI / 2) best.angleRad -= M_PI;
  while (best.angleRad <= -M_PI / 2) best.angleRad += M_PI;
  return best;
}

}  // namespace cc
