#include "jobs/TreeMetrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "cropcloud/error.h"
#include "cropcloud/geo.h"
#include "cropcloud/trees.h"
#include "view/PickIndex.h"

namespace cc::ui {

// A thin adapter over core's measureOrchard (the function `cropcloud-cli trees` and `run` call), so the table the
// GUI shows and the one the CLI recomputes from the saved project are the same numbers.
TreeMetrics computeTreeMetrics(const Map& map, const PickIndex& index, const GroundModel& zref,
                               const std::vector<TreeMark>& trees, double canopyMinHeightM) {
  TreeMetrics m;
  if (trees.empty()) return m;
  const std::vector<int> numbers = treeNumbers(trees);
  std::vector<TreeInput> in(trees.size());
  // Only the points near the trees are indexed for core: the view's index finds them without a pass over the map.
  // The candidate disc is a little wider than the cylinder so core's own circle test alone decides the boundary,
  // exactly as on the whole map.
  std::vector<uint8_t> near(map.size(), 0);
  Indices candidates;
  for (size_t k = 0; k < trees.size(); ++k) {
    in[k].furrow = trees[k].furrow;
    in[k].tree = numbers[k];
    in[k].centreLocal = trees[k].centre - map.offset.head<2>();
    in[k].radiusM = trees[k].radiusM;
    const double reach = std::max(trees[k].radiusM, 0.0) * 1.001 + 0.01;
    index.forEachInDisc(in[k].centreLocal.x(), in[k].centreLocal.y(), reach, [&](uint32_t i) {
      if (!near[i]) near[i] = 1, candidates.push_back(i);
    });
  }
  std::sort(candidates.begin(), candidates.end());
  const XYGridIndex grid(map, &candidates);
  TreeParams params;
  params.canopyMinHeightM = canopyMinHeightM;
  const OrchardResult res = measureOrchard(map, grid, in, zref, params);

  // Core sorts by (furrow, tree); the GUI keeps the project's creation order.
  std::map<std::pair<int, int>, const TreeResult*> byKey;
  for (const TreeResult& r : res.trees) byKey[{r.furrow, r.tree}] = &r;
  std::fill(near.begin(), near.end(), 0);
  for (size_t k = 0; k < trees.size(); ++k) {
    const TreeResult& r = *byKey.at({in[k].furrow, in[k].tree});
    TreeRow row;
    row.furrow = r.furrow;
    row.tree = r.tree;
    row.centre = r.centre;
    row.radiusM = r.radiusM;
    row.canopyHeightM = r.canopyHeightM;
    row.crownDiameterM = r.crownDiameterM;
    row.treeToTreeM = r.treeToTreeM;
    row.canopyPoints = r.canopyPoints;
    for (uint32_t i : r.cylinderPoints)
      if (zref.heightOf(map.points[i]) >= canopyMinHeightM && !near[i]) near[i] = 1, m.canopyPointIds.push_back(i);
    m.trees.push_back(row);
  }
  std::map<int, Eigen::Vector2d> centreSum;
  for (const TreeResult& r : res.trees) {
    auto it = centreSum.emplace(r.furrow, Eigen::Vector2d::Zero()).first;
    it->second += r.centre;
  }
  for (const FurrowResult& f : res.furrows) {
    FurrowRow row;
    row.furrow = f.furrow;
    row.trees = static_cast<int>(f.trees);
    row.meanCanopyHeightM = f.meanCanopyHeightM;
    row.meanCrownDiameterM = f.meanCrownDiameterM;
    row.meanTreeToTreeM = f.meanTreeToTreeM;
    row.furrowToNextM = f.furrowToNextM;
    row.hasLine = f.hasLine;
    if (f.hasLine) {
      row.lineStart = f.endA;
      row.lineEnd = f.endB;
    } else {
      row.lineStart = row.lineEnd = centreSum[f.furrow] / double(std::max<size_t>(f.trees, 1));
    }
    m.furrows.push_back(row);
  }
  return m;
}

}  // namespace cc::ui
