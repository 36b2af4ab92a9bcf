// Ground models and height above ground. A GroundModel is a value: either a plane (RANSAC + least-squares refit
// as in seed 000, a user's z-ref as in seed 002, the pasture perimeter plane) or a grid terrain model (local
// ground for uneven fields, the future work of seeds 000 and 004). All coordinates are the map's local frame.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "cropcloud/map.h"
#include "cropcloud/progress.h"

namespace cc {

struct GroundModel {
  enum class Kind { Plane, Grid };
  Kind kind = Kind::Plane;
  std::string method;  // "ransac-plane", "zref", "perimeter", "weighted-sum", "local"

  // Plane: n.p + d = 0 with |n| = 1 and n.z > 0; height = signed distance n.p + d.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double d = 0;

  // Grid: ground z at node (i, j) = z[j * nx + i], node position (x0 + i * cell, y0 + j * cell);
  // heights are z - bilinear ground z (clamped to the grid's edge outside it).
  double x0 = 0, y0 = 0, cellM = 1;
  int nx = 0, ny = 0;
  std::vector<float> gridZ;

  std::vector<uint8_t> isGround;  // per point of the map the model was fitted on (1 = ground); may be empty
  size_t groundPoints = 0;
  double residualRms = 0;  // RMS of ground points' heights, metres

  double groundZAt(double x, double y) const;         // ground elevation under (x, y)
  double heightOf(const Eigen::Vector3f& p) const;    // height above ground (signed)
};

// Fits the named ground model ("ransac-plane", "weighted-sum", "local"; defaults from METHODS.md) to the points
// idx of map. The seam other modules (heights, trees, plots, CLI, GUI) use to let the user choose the method.
GroundModel fitGroundByName(const Map& map, const Indices& idx, const std::string& method,
                            Progress& progress = noProgress());
// Method names fitGroundByName accepts.
std::vector<std::string> groundMethodNames();

// A plane model from n.p + d = 0 (normal flipped to face up, normalised).
GroundModel planeModel(const Eigen::Vector3d& normal, double d, const std::string& method);
// Heights above ground of the given points (all points when idx is empty is NOT implied: pass allIndices).
std::vector<float> heightsAboveGround(const Map& map, const Indices& idx, const GroundModel& g);

}  // namespace cc
