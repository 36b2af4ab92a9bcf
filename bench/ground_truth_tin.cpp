#include "ground_truth_tin.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace cc::bench {

GroundTin::GroundTin(const std::vector<Eigen::Vector3d>& pts) : p_(pts) {
  if (pts.size() < 3) throw std::runtime_error("a TIN needs 3 ground points");
  std::vector<coordT> xy(2 * pts.size());
  for (size_t i = 0; i < pts.size(); ++i) xy[2 * i] = pts[i].x(), xy[2 * i + 1] = pts[i].y();
  qhT qhData;
  qhT* qh = &qhData;
  qh_zero(qh, stderr);
  char flags[] = "qhull d Qbb Qc Qz Q12";
  const int exitcode = qh_new_qhull(qh, 2, int(pts.size()), xy.data(), False, flags, nullptr, stderr);
  if (exitcode == 0) {
    facetT* facet;
    FORALLfacets {
      if (facet->upperdelaunay) continue;
      vertexT *vertex, **vertexp;
      int k = 0;
      Eigen::Vector3i t;
      FOREACHvertex_(facet->vertices) {
        if (k < 3) t[k] = qh_pointid(qh, vertex->point);
        ++k;
      }
      if (k == 3) tri_.push_back(t);
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong, totlong;
  qh_memfreeshort(qh, &curlong, &totlong);
  if (exitcode != 0) throw std::runtime_error("qhull failed to triangulate the ground points");

  double lox = INFINITY, loy = INFINITY, hix = -INFINITY, hiy = -INFINITY;
  for (const auto& p : p_) lox = std::min(lox, p.x()), hix = std::max(hix, p.x()), loy = std::min(loy, p.y()),
                           hiy = std::max(hiy, p.y());
  x0_ = lox, y0_ = loy;
  cell_ = std::max(1e-9, std::sqrt((hix - lox) * (hiy - loy) / std::max<size_t>(1, tri_.size())) * 2);
  nx_ = int((hix - lox) / cell_) + 1, ny_ = int((hiy - loy) / cell_) + 1;
  bucket_.resize(size_t(nx_) * ny_);
  for (size_t t = 0; t < tri_.size(); ++t) {
    double ax = INFINITY, ay = INFINITY, bx = -INFINITY, by = -INFINITY;
    for (int k = 0; k < 3; ++k) {
      const auto& q = p_[tri_[t][k]];
      ax = std::min(ax, q.x()), bx = std::max(bx, q.x()), ay = std::min(ay, q.y()), by = std::max(by, q.y());
    }
    for (int j = int((ay - y0_) / cell_); j <= std::min(ny_ - 1, int((by - y0_) / cell_)); ++j)
      for (int i = int((ax - x0_) / cell_); i <= std::min(nx_ - 1, int((bx - x0_) / cell_)); ++i)
        bucket_[size_t(j) * nx_ + i].push_back(int(t));
  }
}

std::optional<double> GroundTin::zAt(double x, double y) const {
  const int i = int(std::floor((x - x0_) / cell_)), j = int(std::floor((y - y0_) / cell_));
  if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return std::nullopt;
  for (int t : bucket_[size_t(j) * nx_ + i]) {
    const auto &a = p_[tri_[t][0]], &b = p_[tri_[t][1]], &c = p_[tri_[t][2]];
    const double det = (b.y() - c.y()) * (a.x() - c.x()) + (c.x() - b.x()) * (a.y() - c.y());
    if (std::abs(det) < 1e-15) continue;
    const double l1 = ((b.y() - c.y()) * (x - c.x()) + (c.x() - b.x()) * (y - c.y())) / det;
    const double l2 = ((c.y() - a.y()) * (x - c.x()) + (a.x() - c.x()) * (y - c.y())) / det;
    const double l3 = 1 - l1 - l2;
    const double eps = -1e-9;
    if (l1 >= eps && l2 >= eps && l3 >= eps) return l1 * a.z() + l2 * b.z() + l3 * c.z();
  }
  return std::nullopt;
}

GroundTin class2Tin(const Map& map) {
  std::vector<Eigen::Vector3d> g;
  for (size_t i = 0; i < map.size(); ++i)
    if (map.classification[i] == 2) g.push_back(map.points[i].cast<double>());
  return GroundTin(g);
}

GroundScore scoreGround(const Map& map, const std::vector<uint8_t>& isGround, const GroundTin& tin,
                        double aboveUnits) {
  GroundScore s;
  size_t hit = 0, rejected = 0;
  for (size_t i = 0; i < map.size(); ++i) {
    if (map.classification[i] == 2) {
      ++s.class2;
      hit += isGround[i];
      continue;
    }
    const auto z = tin.zAt(map.points[i].x(), map.points[i].y());
    if (z && map.points[i].z() - *z > aboveUnits) {
      ++s.above;
      rejected += !isGround[i];
    }
  }
  s.recall = s.class2 ? double(hit) / s.class2 : 0;
  s.specificity = s.above ? double(rejected) / s.above : 0;
  return s;
}

}  // namespace cc::bench
