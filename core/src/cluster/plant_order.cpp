// Plant numbers along the rows (seeds 003 and 004 count plants along the row): a row direction from the nearest
// neighbours, rows by single linkage of the across-row coordinate, then the along-row order inside each row.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <numeric>

#include "cropcloud/cluster.h"
#include "cropcloud/error.h"

namespace cc {
namespace {

// Nearest other position of each (index, distance); itself with distance inf when alone. Sweep over x-sorted
// positions, stopping once the x gap alone exceeds the best distance.
std::vector<std::pair<size_t, double>> nearestNeighbours(const std::vector<Eigen::Vector2d>& p) {
  std::vector<size_t> byX(p.size());
  std::iota(byX.begin(), byX.end(), size_t(0));
  std::sort(byX.begin(), byX.end(), [&](size_t a, size_t b) { return p[a].x() < p[b].x() || (p[a].x() == p[b].x() && a < b); });
  std::vector<std::pair<size_t, double>> nn(p.size());
  for (size_t r = 0; r < byX.size(); ++r) {
    const size_t i = byX[r];
    size_t best = i;
    double bestD2 = HUGE_VAL;
    auto visit = [&](size_t s) {
      const size_t j = byX[s];
      const double dx = p[j].x() - p[i].x();
      if (dx * dx > bestD2) return false;
      const double d2 = (p[j] - p[i]).squaredNorm();
      if (d2 > 0 && (d2 < bestD2 || (d2 == bestD2 && j < best))) bestD2 = d2, best = j;
      return true;
    };
    for (size_t s = r + 1; s < byX.size() && visit(s);) ++s;
    for (size_t s = r; s-- > 0 && visit(s);) {
    }
    nn[i] = {best, std::sqrt(bestD2)};
  }
  return nn;
}

Eigen::Vector2d canonical(Eigen::Vector2d u) {
  u.normalize();
  if (u.x() < 0 || (u.x() == 0 && u.y() < 0)) u = -u;
  return u;
}

Eigen::Vector2d principalAxis(const std::vector<Eigen::Vector2d>& p) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& q : p) mean += q;
  mean /= double(p.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& q : p) cov += (q - mean) * (q - mean).transpose();
  if (!(cov.trace() > 0)) return Eigen::Vector2d::UnitX();
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(cov).eigenvectors().col(1);
}

// Rows by single linkage of the across coordinates (sorted), each row's members along u; ties by across, then index.
PlantOrder groupRows(const std::vector<Eigen::Vector2d>& p, const Eigen::Vector2d& u, double tol) {
  PlantOrder out;
  out.rowDirection = u;
  const Eigen::Vector2d v(-u.y(), u.x());
  const size_t n = p.size();
  std::vector<size_t> byAcross(n);
  std::iota(byAcross.begin(), byAcross.end(), size_t(0));
  auto across = [&](size_t i) { return v.dot(p[i]); };
  auto along = [&](size_t i) { return u.dot(p[i]); };
  std::sort(byAcross.begin(), byAcross.end(), [&](size_t a, size_t b) {
    const double va = across(a), vb = across(b);
    return va < vb || (va == vb && a < b);
  });
  size_t first = 0;
  int row = 0;
  for (size_t k = 1; k <= n; ++k) {
    if (k < n && across(byAcross[k]) - across(byAcross[k - 1]) <= tol) continue;
    std::vector<size_t> members(byAcross.begin() + long(first), byAcross.begin() + long(k));
    std::sort(members.begin(), members.end(), [&](size_t a, size_t b) {
      const double ua = along(a), ub = along(b);
      if (ua != ub) return ua < ub;
      const double va = across(a), vb = across(b);
      return va < vb || (va == vb && a < b);
    });
    ++row;
    for (size_t i : members) out.order.push_back(i), out.row.push_back(row);
    first = k;
  }
  return out;
}

// The rows' own axis: principal axis of the positions pooled over rows, each row about its own mean; zero when
// no row holds two plants.
Eigen::Vector2d pooledRowAxis(const std::vector<Eigen::Vector2d>& p, const PlantOrder& o) {
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (size_t a = 0; a < o.order.size();) {
    size_t b = a;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    while (b < o.order.size() && o.row[b] == o.row[a]) mean += p[o.order[b++]];
    mean /= double(b - a);
    for (size_t k = a; k < b; ++k) cov += (p[o.order[k]] - mean) * (p[o.order[k]] - mean).transpose();
    a = b;
  }
  if (!(cov.trace() > 0)) return Eigen::Vector2d::Zero();
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(cov).eigenvectors().col(1);
}

}  // namespace

PlantOrder plantsAlongRows(const std::vector<Eigen::Vector2d>& positions, const PlantOrderParams& params) {
  if (!params.rowDirection.allFinite()) throwUsage("row direction", "the row direction must be finite");
  if (!(params.rowToleranceM >= 0) || !std::isfinite(params.rowToleranceM))
    throwUsage("row tolerance", "the row tolerance must be a finite distance >= 0");
  for (const auto& q : positions)
    if (!q.allFinite()) throwProcessing("plant numbering", "a plant position is not a finite number");
  const size_t n = positions.size();
  if (n == 0) return PlantOrder{};
  // Relative to the first plant: UTM-sized coordinates would cost the products their digits.
  std::vector<Eigen::Vector2d> p(n);
  for (size_t i = 0; i < n; ++i) p[i] = positions[i] - positions[0];
  const std::vector<std::pair<size_t, double>> nn = nearestNeighbours(p);

  Eigen::Vector2d u = params.rowDirection;
  if (u.norm() == 0) {
    // Axes, not directions: average the offsets' doubled angles.
    std::complex<double> s = 0;
    size_t used = 0;
    for (size_t i = 0; i < n; ++i) {
      if (nn[i].first == i) continue;
      const Eigen::Vector2d d = p[nn[i].first] - p[i];
      s += std::polar(1.0, 2 * std::atan2(d.y(), d.x()));
      ++used;
    }
    // A resultant below half means the neighbours lie along both axes (a square layout): the longer spread wins.
    if (used > 0 && std::abs(s) >= 0.5 * double(used)) {
      const double a = 0.5 * std::arg(s);
      u = {std::cos(a), std::sin(a)};
    } else {
      u = principalAxis(p);
    }
  }
  u = canonical(u);
  double tol = params.rowToleranceM;
  if (tol == 0) {
    std::vector<double> d;
    for (const auto& e : nn)
      if (std::isfinite(e.second)) d.push_back(e.second);
    if (!d.empty()) {
      std::nth_element(d.begin(), d.begin() + long(d.size() / 2), d.end());
      tol = 0.5 * d[d.size() / 2];
    }
  }
  PlantOrder out = groupRows(p, u, tol);
  if (params.rowDirection.norm() == 0) {
    // Nearest-neighbour offsets scatter with the planting error; the rows found with them give the axis again,
    // from every plant of each row.
    const Eigen::Vector2d r = pooledRowAxis(p, out);
    if (r.norm() > 0) out = groupRows(p, canonical(r), tol);
  }
  return out;
}

}  // namespace cc
