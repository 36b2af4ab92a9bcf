#include "ground/plane_fit.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "cropcloud/error.h"

namespace cc::detail {
namespace {

LsqPlane fromMoments(const Eigen::Vector3d& sum, const Eigen::Matrix3d& outer, size_t n, double scale,
                     const std::string& stage) {
  if (n < 3) throwProcessing(stage, "a plane needs at least 3 points, got " + std::to_string(n));
  LsqPlane p;
  p.centroid = sum / double(n);
  const Eigen::Matrix3d cov = outer / double(n) - p.centroid * p.centroid.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  const Eigen::Vector3d ev = es.eigenvalues();
  // Collinear (or coincident) points: the two smallest spreads both vanish against the largest.
  if (!(ev(2) > 0) || ev(1) <= 1e-10 * ev(2) || ev(1) <= 1e-14 * scale * scale)
    throwProcessing(stage, "the points are collinear or coincident; they do not define a plane",
                    "pick points that span an area, not a line");
  p.normal = es.eigenvectors().col(0).normalized();
  if (p.normal.z() < 0) p.normal = -p.normal;
  p.d = -p.normal.dot(p.centroid);
  p.flatness = ev(0) / ev(1);
  p.middleEigen = ev(1);
  return p;
}

}  // namespace

LsqPlane fitLsqPlane(const std::vector<Eigen::Vector3d>& pts, const std::string& stage) {
  // Moments about the first point keep the covariance accurate for large coordinates.
  const Eigen::Vector3d o = pts.empty() ? Eigen::Vector3d::Zero() : pts[0];
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  double scale = 0;
  for (const auto& q : pts) {
    if (!q.allFinite()) throwUsage(stage, "a point has a NaN or infinite coordinate");
    const Eigen::Vector3d p = q - o;
    sum += p;
    outer += p * p.transpose();
    scale = std::max(scale, p.norm());
  }
  LsqPlane r = fromMoments(sum, outer, pts.size(), std::max(scale, 1e-12), stage);
  r.centroid += o;
  r.d = -r.normal.dot(r.centroid);
  return r;
}

LsqPlane fitLsqPlane(const Map& map, const Indices& idx, const std::string& stage) {
  const Eigen::Vector3d o = idx.empty() ? Eigen::Vector3d(0, 0, 0) : Eigen::Vector3d(map.points[idx[0]].cast<double>());
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  double scale = 0;
  for (uint32_t i : idx) {
    const Eigen::Vector3d p = map.points[i].cast<double>() - o;
    sum += p;
    outer += p * p.transpose();
    scale = std::max(scale, std::abs(p.x()) + std::abs(p.y()));
  }
  LsqPlane r = fromMoments(sum, outer, idx.size(), std::max(scale, 1e-12), stage);
  r.centroid += o;
  r.d = -r.normal.dot(r.centroid);
  return r;
}

void finishModel(GroundModel& g, const Map& map, const std::vector<uint32_t>& groundIdx) {
  g.isGround.assign(map.size(), 0);
  double sum2 = 0;
  for (uint32_t i : groundIdx) {
    g.isGround[i] = 1;
    const double h = g.heightOf(map.points[i]);
    sum2 += h * h;
  }
  g.groundPoints = groundIdx.size();
  g.residualRms = groundIdx.empty() ? 0.0 : std::sqrt(sum2 / groundIdx.size());
}

void finishByTolerance(GroundModel& g, const Map& map, const Indices& idx, double tol) {
  std::vector<uint32_t> ground;
  for (uint32_t i : idx)
    if (std::abs(g.heightOf(map.points[i])) <= tol) ground.push_back(i);
  finishModel(g, map, ground);
}

void requireSelection(const Map& map, const Indices& idx, const std::string& stage) {
  if (idx.empty()) throwUsage(stage, "the selection is empty; there is no ground to fit");
  for (uint32_t i : idx) {
    if (i >= map.size()) throwUsage(stage, "index " + std::to_string(i) + " is past the map's end");
    if (!map.points[i].allFinite()) throwInput(map.sourcePath, "a point has a NaN or infinite coordinate");
  }
}

}  // namespace cc::detail
