// Test-side helpers for the plot tests: trial layouts, and geometry written independently of core's (area of the
// intersection of two convex quadrilaterals by half-plane clipping, and the IoU built on it).
#pragma once
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <vector>

#include "cropcloud/synth.h"

namespace cc::test {

// A wheat-plots trial of rows x cols plots rotated by angleDeg, with the given seed and point count.
inline WheatPlotsParams wheatLayout(uint64_t seed, int rows, int cols, double angleDeg, size_t points) {
  WheatPlotsParams p;
  p.common.seed = seed;
  p.common.points = points;
  p.rows = rows, p.cols = cols, p.angleDeg = angleDeg;
  return p;
}

inline double shoelace(const std::vector<Eigen::Vector2d>& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const auto& q = p[i];
    const auto& r = p[(i + 1) % p.size()];
    a += q.x() * r.y() - r.x() * q.y();
  }
  return 0.5 * std::abs(a);
}

// Keeps the part of poly on the left of the directed line a->b.
inline std::vector<Eigen::Vector2d> clipLeft(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& a,
                                             const Eigen::Vector2d& b) {
  std::vector<Eigen::Vector2d> out;
  const Eigen::Vector2d d = b - a;
  auto side = [&](const Eigen::Vector2d& p) { return d.x() * (p.y() - a.y()) - d.y() * (p.x() - a.x()); };
  for (size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& p = poly[i];
    const Eigen::Vector2d& q = poly[(i + 1) % poly.size()];
    const double sp = side(p), sq = side(q);
    if (sp >= 0) out.push_back(p);
    if (sp * sq < 0) out.push_back(p + (q - p) * (sp / (sp - sq)));
  }
  return out;
}

// Both quadrilaterals counter-clockwise.
inline double quadIoU(const std::array<Eigen::Vector2d, 4>& A, const std::array<Eigen::Vector2d, 4>& B) {
  // Work relative to A's first corner: UTM-sized coordinates would cost the products their precision.
  const Eigen::Vector2d o = A[0];
  std::vector<Eigen::Vector2d> a, b;
  for (const auto& p : A) a.push_back(p - o);
  for (const auto& p : B) b.push_back(p - o);
  std::vector<Eigen::Vector2d> inter = a;
  for (size_t i = 0; i < 4 && inter.size() >= 3; ++i) inter = clipLeft(inter, b[i], b[(i + 1) % 4]);
  const double ai = inter.size() >= 3 ? shoelace(inter) : 0.0;
  return ai / (shoelace(a) + shoelace(b) - ai);
}

}  // namespace cc::test
