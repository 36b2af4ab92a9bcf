// Helpers shared by the plane ground models: the least-squares plane of seed 000 (centroid + eigenvector of the
// smallest eigenvalue of the covariance) and the bookkeeping every model reports (isGround, count, RMS).
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "cropcloud/ground.h"

namespace cc::detail {

struct LsqPlane {
  Eigen::Vector3d centroid, normal;  // normal faces +z
  double d = 0;
  double flatness = 0;  // smallest / middle eigenvalue: ~1 for a line-like set, ~0 for a good plane
  double middleEigen = 0;
};
// Throws Processing (stage) when fewer than 3 points, or the points are (nearly) collinear.
LsqPlane fitLsqPlane(const std::vector<Eigen::Vector3d>& pts, const std::string& stage);
LsqPlane fitLsqPlane(const Map& map, const Indices& idx, const std::string& stage);

// Sets isGround (size map.size()), groundPoints and residualRms (RMS height of the ground points).
void finishModel(GroundModel& g, const Map& map, const std::vector<uint32_t>& groundIdx);
// Ground = points of idx with |height| <= tol.
void finishByTolerance(GroundModel& g, const Map& map, const Indices& idx, double tol);

void requireSelection(const Map& map, const Indices& idx, const std::string& stage);

// fitAutoGround's choice given the local model already fitted on idx: local, or ransac-plane on a flat field.
GroundModel autoGroundFrom(const Map& map, const Indices& idx, GroundModel local, Progress& progress);

// The local model with its defaults but without the close-range settling (which centres the surface in the noise of
// centimetre cells and smooths away the steps of leaves and crowns): the scan's plain lowest surface, on which ground
// sanity's lowest-surface thresholds were measured (ground_quality.cpp).
GroundModel fitLowestSurface(const Map& map, const Indices& idx, Progress& progress);

}  // namespace cc::detail
