#include "jobs/TreeMetrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include "cropcloud/error.h"
#include "cropcloud/geo.h"
#include "cropcloud/trees.h"
#include "view/PickIndex.h"

namespace cc::ui {

// A thin adapter over core's measureOrchard (the function `cropcloud-cli trees` and `run` call), so the table the
// GUI shows and the one the CLI recomputes from the saved project are the same numbers.
TreeMetrics computeTreeMetrics(const Map& map, const PickIndex& index, const GroundModel& ground,
                               const Project& project) {
  TreeMetrics m;
  const std::vector<TreeMark>& trees = project.trees;
  if (trees.empty()) return m;
  // Only the points near the trees are indexed for core: the view's index finds them without a pass over the map.
  // The candidate disc is a little wider than the cylinder so core's own circle test alone decides the boundary,
  // exactly as on the whole map.
  std::vector<uint8_t> near(map.size(), 0);
  Indices candidates;
  for (const TreeMark& t : trees) {
    const Eigen::Vector2d c = t.centre - map.offset.head<2>();
    const double reach = std::max(t.radiusM, 0.0) * 1.001 + 0.01;
    index.forEachInDisc(c.x(), c.y(), reach, [&](uint32_t i) {
      if (!near[i]) near[i] = 1, candidates.push_back(i);
    });
  }
  std::sort(candidates.begin(), candidates.end());
  m.table = projectTrees(project, map, XYGridIndex(map, &candidates), ground);
  const OrchardResult& res = m.table.result;
  const double canopyMinHeightM = projectTreeParams(project).canopyMinHeightM;

  // Core sorts by (furrow, tree); the GUI's rows keep the project's creation order.
  std::vector<const TreeResult*> byProject(trees.size(), nullptr);
  for (size_t r = 0; r < res.trees.size(); ++r) byProject[size_t(m.table.projectIndex[r])] = &res.trees[r];
  std::fill(near.begin(), near.end(), 0);
  for (size_t k = 0; k < trees.size(); ++k) {
    const TreeResult& r = *byProject[k];
    TreeRow row;
    row.furrow = r.furrow;
    row.tree = r.tree;
    row.centre = r.centre;
    row.radiusM = r.radiusM;
    row.canopyHeightM = r.canopyHeightM;
    row.crownDiameterM = r.crownDiameterM;
    row.crownDiameterPointsM = r.crownDiameterPointsM;
    row.treeToTreeM = r.treeToTreeM;
    row.canopyPoints = r.canopyPoints;
    for (uint32_t i : r.cylinderPoints)
      if (ground.heightOf(map.points[i]) >= canopyMinHeightM && !near[i]) near[i] = 1, m.canopyPointIds.push_back(i);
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
