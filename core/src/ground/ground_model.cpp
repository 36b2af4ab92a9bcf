#include <algorithm>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/ground.h"
#include "ground/plane_fit.h"

namespace cc {

GroundModel planeModel(const Eigen::Vector3d& normal, double d, const std::string& method) {
  const double len = normal.norm();
  if (!(len > 0) || !std::isfinite(len)) throwProcessing(method, "degenerate plane (zero normal)");
  GroundModel g;
  g.kind = GroundModel::Kind::Plane;
  g.method = method;
  g.normal = normal / len;
  g.d = d / len;
  if (g.normal.z() < 0) {
    g.normal = -g.normal;
    g.d = -g.d;
  }
  if (std::abs(g.normal.z()) < 1e-6) throwProcessing(method, "the plane is vertical; it cannot be a ground");
  return g;
}

double GroundModel::groundZAt(double x, double y) const {
  if (kind == Kind::Plane) return -(normal.x() * x + normal.y() * y + d) / normal.z();
  if (nx <= 0 || ny <= 0 || gridZ.empty()) return 0.0;
  const double fx = std::clamp((x - x0) / cellM, 0.0, double(nx - 1));
  const double fy = std::clamp((y - y0) / cellM, 0.0, double(ny - 1));
  const int i = std::min(int(fx), std::max(nx - 2, 0));
  const int j = std::min(int(fy), std::max(ny - 2, 0));
  const int i1 = std::min(i + 1, nx - 1), j1 = std::min(j + 1, ny - 1);
  const double tx = fx - i, ty = fy - j;
  auto at = [&](int a, int b) { return double(gridZ[size_t(b) * nx + a]); };
  return (1 - ty) * ((1 - tx) * at(i, j) + tx * at(i1, j)) + ty * ((1 - tx) * at(i, j1) + tx * at(i1, j1));
}

double GroundModel::heightOf(const Eigen::Vector3f& p) const {
  if (kind == Kind::Plane) return normal.dot(p.cast<double>()) + d;
  return double(p.z()) - groundZAt(p.x(), p.y());
}

std::vector<float> heightsAboveGround(const Map& map, const Indices& idx, const GroundModel& g) {
  std::vector<float> h(idx.size());
  for (size_t k = 0; k < idx.size(); ++k) h[k] = static_cast<float>(g.heightOf(map.points[idx[k]]));
  return h;
}

}  // namespace cc

namespace cc {

GroundModel fitAutoGround(const Map& map, const Indices& idx, Progress& progress) {
  return detail::autoGroundFrom(map, idx, fitLocalGround(map, idx, {}, progress), progress);
}

GroundModel detail::autoGroundFrom(const Map& map, const Indices& idx, GroundModel local, Progress& progress) {
  // How far the terrain model departs from its own best plane, against the ground's measured noise.
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  const size_t nodes = size_t(local.nx) * local.ny;
  for (int j = 0; j < local.ny; ++j)
    for (int i = 0; i < local.nx; ++i) {
      const Eigen::Vector3d q(i * local.cellM, j * local.cellM, local.gridZ[size_t(j) * local.nx + i]);
      sum += q;
      outer += q * q.transpose();
    }
  if (nodes < 3) return local;
  const Eigen::Vector3d c = sum / double(nodes);
  const Eigen::Matrix3d cov = outer / double(nodes) - c * c.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  const double departure = std::sqrt(std::max(0.0, es.eigenvalues()(0)));
  if (departure > 2 * std::max(local.residualRms, 1e-9)) return local;
  GroundModel plane = fitRansacPlane(map, idx, {}, progress);
  return plane;
}

std::vector<std::string> groundMethodNames() { return {"ransac-plane", "weighted-sum", "local", "auto"}; }

GroundModel fitGroundByName(const Map& map, const Indices& idx, const std::string& method, Progress& progress) {
  if (method == "ransac-plane") return fitRansacPlane(map, idx, {}, progress);
  if (method == "weighted-sum") return fitWeightedSum(map, idx, {}, progress);
  if (method == "local") return fitLocalGround(map, idx, {}, progress);
  if (method == "auto") return fitAutoGround(map, idx, progress);
  std::string names;
  for (const auto& n : groundMethodNames()) names += (names.empty() ? "" : ", ") + n;
  throwUsage("--method", "unknown ground method '" + method + "'", "use one of: " + names);
}

Indices groundPointsOf(const Map& map, const std::string& method, const std::string& mapName, Progress& progress) {
  const GroundModel g = fitGroundByName(map, allIndices(map), method, progress);
  Indices idx;
  for (uint32_t i = 0; i < g.isGround.size(); ++i)
    if (g.isGround[i]) idx.push_back(i);
  if (idx.size() < 3)
    throwInput(mapName, "the " + method + " ground model found " + std::to_string(idx.size()) +
                            " ground points, too few to align on", "try another ground model, or ground classes");
  return idx;
}

}  // namespace cc
