#include "cropcloud/trees.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <map>
#include <set>

#include "cropcloud/error.h"
#include "cropcloud/traits.h"

namespace cc {

TreeResult measureTree(const Map& map, const XYGridIndex& index, const TreeInput& t, const GroundModel& zref,
                       const TreeParams& params) {
  if (!(t.radiusM > 0) || !std::isfinite(t.radiusM))
    throwUsage("radius", "tree " + std::to_string(t.furrow) + "/" + std::to_string(t.tree) + " needs a radius > 0");
  if (!t.centreLocal.allFinite()) throwUsage("centre", "a tree centre is not finite");
  TreeResult r;
  r.furrow = t.furrow;
  r.tree = t.tree;
  r.centre = t.centreLocal + map.offset.head<2>();
  r.radiusM = t.radiusM;
  r.crownDiameterM = 2 * t.radiusM;
  double hmax = -HUGE_VAL;
  std::vector<Eigen::Vector2d> canopy;
  for (uint32_t i : index.inCircle(t.centreLocal.x(), t.centreLocal.y(), t.radiusM)) {
    const double h = zref.heightOf(map.points[i]);
    if (!(h >= 0)) continue;  // Eq. 38: z >= z_ref
    r.cylinderPoints.push_back(i);
    hmax = std::max(hmax, h);
    if (h >= params.canopyMinHeightM) canopy.emplace_back(map.points[i].x(), map.points[i].y());
  }
  if (!r.cylinderPoints.empty()) r.canopyHeightM = hmax;
  r.canopyPoints = canopy.size();
  if (canopy.size() >= 2) r.crownDiameterPointsM = farthestPair(convexHull2D(std::move(canopy))).distance;
  return r;
}

bool fitLine2D(const std::vector<Eigen::Vector2d>& pts, Eigen::Vector2d& point, Eigen::Vector2d& direction) {
  if (pts.size() < 2) return false;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= double(pts.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
  if (!(cov.trace() > 1e-18)) return false;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
  point = mean;
  direction = es.eigenvectors().col(1).normalized();
  // Orient from the first tree to the last, so ends come out in the user's order.
  if ((pts.back() - pts.front()).dot(direction) < 0) direction = -direction;
  return true;
}

double furrowDistance(const Eigen::Vector2d& pa, const Eigen::Vector2d& da, const std::vector<Eigen::Vector2d>& ta,
                      const Eigen::Vector2d& pb, const Eigen::Vector2d& db, const std::vector<Eigen::Vector2d>& tb) {
  double s0 = HUGE_VAL, s1 = -HUGE_VAL;
  for (const auto* set : {&ta, &tb})
    for (const auto& p : *set) {
      const double s = (p - pa).dot(da);
      s0 = std::min(s0, s);
      s1 = std::max(s1, s);
    }
  const Eigen::Vector2d nb(-db.y(), db.x());
  const double d0 = std::abs((pa + s0 * da - pb).dot(nb));
  const double d1 = std::abs((pa + s1 * da - pb).dot(nb));
  return 0.5 * (d0 + d1);
}

namespace {
double meanOf(const std::vector<double>& v) {
  double s = 0;
  size_t n = 0;
  for (double x : v)
    if (std::isfinite(x)) s += x, ++n;
  return n ? s / double(n) : kNoValue;
}
}  // namespace

OrchardResult measureOrchard(const Map& map, const XYGridIndex& index, const std::vector<TreeInput>& trees,
                             const GroundModel& zref, const TreeParams& params, Progress& progress) {
  if (trees.empty()) throwUsage("trees", "no tree centres given");
  std::vector<size_t> order(trees.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return trees[a].furrow != trees[b].furrow ? trees[a].furrow < trees[b].furrow : trees[a].tree < trees[b].tree;
  });
  std::set<std::pair<int, int>> seen;
  for (const auto& t : trees)
    if (!seen.insert({t.furrow, t.tree}).second)
      throwUsage("trees", "tree " + std::to_string(t.tree) + " of furrow " + std::to_string(t.furrow) +
                              " is given twice");
  OrchardResult out;
  for (size_t k = 0; k < order.size(); ++k) {
    progress.check(double(k) / double(order.size()), "trees");
    out.trees.push_back(measureTree(map, index, trees[order[k]], zref, params));
    TreeResult& r = out.trees.back();
    if (r.cylinderPoints.empty()) ++out.treesWithoutPoints;
    if (k > 0 && out.trees[k - 1].furrow == r.furrow) r.treeToTreeM = (r.centre - out.trees[k - 1].centre).norm();
  }
  // Furrows.
  std::map<int, std::vector<const TreeResult*>> byFurrow;
  for (const auto& t : out.trees) byFurrow[t.furrow].push_back(&t);
  std::vector<std::vector<Eigen::Vector2d>> centres;
  std::vector<double> allT2t;
  for (const auto& [f, list] : byFurrow) {
    FurrowResult fr;
    fr.furrow = f;
    fr.trees = list.size();
    std::vector<double> h, d, dp, t2t;
    std::vector<Eigen::Vector2d> c;
    // Centres relative to the map offset keep the line fit well conditioned at UTM scale.
    for (const TreeResult* t : list) {
      h.push_back(t->canopyHeightM);
      d.push_back(t->crownDiameterM);
      dp.push_back(t->crownDiameterPointsM);
      if (std::isfinite(t->treeToTreeM)) t2t.push_back(t->treeToTreeM), allT2t.push_back(t->treeToTreeM);
      c.push_back(t->centre - map.offset.head<2>());
    }
    fr.meanCanopyHeightM = meanOf(h);
    fr.meanCrownDiameterM = meanOf(d);
    fr.meanCrownDiameterPointsM = meanOf(dp);
    fr.meanTreeToTreeM = meanOf(t2t);
    Eigen::Vector2d p, dir;
    if (fitLine2D(c, p, dir)) {
      fr.hasLine = true;
      fr.linePoint = p + map.offset.head<2>();
      fr.lineDirection = dir;
      double s0 = HUGE_VAL, s1 = -HUGE_VAL;
      for (const auto& q : c) s0 = std::min(s0, (q - p).dot(dir)), s1 = std::max(s1, (q - p).dot(dir));
      fr.endA = fr.linePoint + s0 * dir;
      fr.endB = fr.linePoint + s1 * dir;
    }
    out.furrows.push_back(fr);
    centres.push_back(std::move(c));
  }
  std::vector<double> f2f;
  for (size_t j = 0; j + 1 < out.furrows.size(); ++j) {
    FurrowResult& a = out.furrows[j];
    const FurrowResult& b = out.furrows[j + 1];
    if (!a.hasLine || !b.hasLine) continue;
    a.furrowToNextM = furrowDistance(a.linePoint - map.offset.head<2>(), a.lineDirection, centres[j],
                                     b.linePoint - map.offset.head<2>(), b.lineDirection, centres[j + 1]);
    f2f.push_back(a.furrowToNextM);
  }
  out.meanTreeToTreeM = meanOf(allT2t);
  out.meanFurrowToFurrowM = meanOf(f2f);
  return out;
}

}  // namespace cc
