#include "jobs/TreeMetrics.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "view/PickIndex.h"

namespace cc::ui {
namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();

double distanceToLine(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& u) {
  const Eigen::Vector2d d = p - a;
  return std::abs(d.x() * u.y() - d.y() * u.x());
}
}  // namespace

TreeMetrics computeTreeMetrics(const Map& map, const PickIndex& index, const GroundModel& zref,
                               const std::vector<TreeMark>& trees, double canopyMinHeightM) {
  TreeMetrics m;
  const std::vector<int> numbers = treeNumbers(trees);
  std::vector<uint8_t> marked(map.size(), 0);
  std::map<int, std::vector<size_t>> byFurrow;
  for (size_t k = 0; k < trees.size(); ++k) {
    const TreeMark& t = trees[k];
    TreeRow row;
    row.furrow = t.furrow;
    row.tree = numbers[k];
    row.centre = t.centre;
    row.radiusM = t.radiusM;
    row.crownDiameterM = 2 * t.radiusM;
    const Eigen::Vector2d c = t.centre - map.offset.head<2>();
    double top = kNaN;
    index.forEachInDisc(c.x(), c.y(), t.radiusM, [&](uint32_t i) {
      const double h = zref.heightOf(map.points[i]);
      if (!(h <= top)) top = h;
      if (h >= canopyMinHeightM) {
        ++row.canopyPoints;
        if (!marked[i]) marked[i] = 1, m.canopyPointIds.push_back(i);
      }
    });
    row.canopyHeightM = top;
    const auto& prev = byFurrow[t.furrow];
    row.treeToTreeM = prev.empty() ? kNaN : (t.centre - trees[prev.back()].centre).norm();
    byFurrow[t.furrow].push_back(k);
    m.trees.push_back(row);
  }
  for (const auto& [furrow, ks] : byFurrow) {
    FurrowRow f;
    f.furrow = furrow;
    f.trees = static_cast<int>(ks.size());
    int gaps = 0;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (size_t k : ks) {
      f.meanCanopyHeightM += m.trees[k].canopyHeightM / ks.size();
      f.meanCrownDiameterM += m.trees[k].crownDiameterM / ks.size();
      if (std::isfinite(m.trees[k].treeToTreeM)) f.meanTreeToTreeM += m.trees[k].treeToTreeM, ++gaps;
      mean += trees[k].centre / static_cast<double>(ks.size());
    }
    f.meanTreeToTreeM = gaps ? f.meanTreeToTreeM / gaps : kNaN;
    if (ks.size() >= 2) {
      // Total least squares keeps the line well defined for furrows running in any direction.
      Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
      for (size_t k : ks) cov += (trees[k].centre - mean) * (trees[k].centre - mean).transpose();
      const Eigen::Vector2d u = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(cov).eigenvectors().col(1);
      double lo = std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::lowest();
      for (size_t k : ks) {
        const double s = (trees[k].centre - mean).dot(u);
        lo = std::min(lo, s), hi = std::max(hi, s);
      }
      f.hasLine = true;
      f.lineStart = mean + lo * u;
      f.lineEnd = mean + hi * u;
    } else {
      f.lineStart = f.lineEnd = mean;
    }
    f.furrowToNextM = kNaN;
    m.furrows.push_back(f);
  }
  for (size_t i = 0; i + 1 < m.furrows.size(); ++i) {
    FurrowRow& a = m.furrows[i];
    const FurrowRow& b = m.furrows[i + 1];
    // Distance from both ends of this furrow's range to the next furrow's line (or the reverse if it has none).
    const FurrowRow& lineOf = b.hasLine ? b : a;
    const FurrowRow& endsOf = b.hasLine ? a : b;
    if (!lineOf.hasLine) {
      a.furrowToNextM = (a.lineStart - b.lineStart).norm();
      continue;
    }
    const Eigen::Vector2d u = (lineOf.lineEnd - lineOf.lineStart).normalized();
    a.furrowToNextM = 0.5 * (distanceToLine(endsOf.lineStart, lineOf.lineStart, u) +
                             distanceToLine(endsOf.lineEnd, lineOf.lineStart, u));
  }
  return m;
}

}  // namespace cc::ui
