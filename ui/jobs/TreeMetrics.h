// Seed 002's per-tree and per-furrow figures for the trees table: canopy height = max z in the cylinder above
// z_ref minus z_ref, crown diameter = 2 r, tree-to-tree distance along a furrow, least-squares furrow lines and
// furrow-to-furrow distance averaged at both ends of the evaluated range. Coordinates out: original frame.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

#include "cropcloud/ground.h"
#include "cropcloud/project.h"
#include "cropcloud/project_tables.h"

namespace cc::ui {
class PickIndex;

struct TreeRow {
  int furrow = 0, tree = 0;
  Eigen::Vector2d centre{0, 0};
  double radiusM = 0, canopyHeightM = 0, crownDiameterM = 0;
  double crownDiameterPointsM = std::numeric_limits<double>::quiet_NaN();
  double treeToTreeM = 0;  // NaN for the first tree of a furrow
  size_t canopyPoints = 0;
};
struct FurrowRow {
  int furrow = 0, trees = 0;
  double meanCanopyHeightM = 0, meanCrownDiameterM = 0, meanTreeToTreeM = 0;
  double furrowToNextM = 0;            // NaN for the last furrow
  bool hasLine = false;
  Eigen::Vector2d lineStart{0, 0}, lineEnd{0, 0};  // the furrow's LSQ line over its trees' range
};
struct TreeMetrics {
  TreesTable table;              // core's table (project_tables.h), what the export writes; empty without a ground
  std::vector<TreeRow> trees;    // same order as the project's trees
  std::vector<FurrowRow> furrows;
  std::vector<uint32_t> canopyPointIds;  // points inside a cylinder and above canopyMinHeightM (drawn green)
};

// The project's trees table (core's projectTrees) above ground, with what the view draws: points at least the
// project's canopy_min_height_m above it count as canopy (seed 002 colours them green).
TreeMetrics computeTreeMetrics(const Map& map, const PickIndex& index, const GroundModel& ground,
                               const Project& project);

}  // namespace cc::ui
