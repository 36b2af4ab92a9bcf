// Seed 003's second segmentation step: a raster of nominal planting positions along the row; a cluster covering
// more than one position is cut at the boundary half-way between positions.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>

#include "cropcloud/cluster.h"
#include "cropcloud/error.h"

namespace cc {

Eigen::Vector2d principalDirectionXY(const Map& map, const Indices& idx) {
  if (idx.size() < 2) throwUsage("selection", "a row direction needs at least two points");
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (uint32_t i : idx) mean += map.points[i].head<2>().cast<double>();
  mean /= double(idx.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (uint32_t i : idx) {
    const Eigen::Vector2d d = map.points[i].head<2>().cast<double>() - mean;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
  Eigen::Vector2d v = es.eigenvectors().col(1);
  if (v.x() < 0 || (v.x() == 0 && v.y() < 0)) v = -v;
  return v.normalized();
}

std::vector<Indices> splitByPlantingDistance(const Map& map, const std::vector<Indices>& clusters,
                                             const PlantingSplitParams& p) {
  const double D = p.plantingDistanceM;
  if (!(D > 0) || !std::isfinite(D)) throwUsage("planting-distance", "the planting distance must be > 0 metres");
  const double len = p.rowDirection.norm();
  if (!(len > 0) || !std::isfinite(len)) throwUsage("row-direction", "the row direction must be a non-zero vector");
  const Eigen::Vector2d u = p.rowDirection / len;
  auto along = [&](uint32_t i) { return u.dot(map.points[i].head<2>().cast<double>()); };

  double phase = p.phaseM;
  if (!std::isfinite(phase)) {
    // Circular mean of the along-row coordinate modulo D: the plants sit near their nominal positions.
    double sc = 0, ss = 0;
    for (const Indices& c : clusters)
      for (uint32_t i : c) {
        const double t = 2 * M_PI * along(i) / D;
        sc += std::cos(t);
        ss += std::sin(t);
      }
    phase = (sc == 0 && ss == 0) ? 0.0 : std::atan2(ss, sc) * D / (2 * M_PI);
  }

  std::vector<Indices> out;
  for (const Indices& c : clusters) {
    std::map<long long, Indices> pieces;  // nominal position index -> members
    for (uint32_t i : c) pieces[std::llround((along(i) - phase) / D)].push_back(i);
    if (pieces.size() <= 1) {
      out.push_back(c);
      continue;
    }
    // Small pieces (a leaf tip across the boundary) join the larger neighbouring piece.
    std::vector<Indices> parts;
    for (auto& [pos, members] : pieces) parts.push_back(std::move(members));
    bool merged = true;
    while (merged && parts.size() > 1) {
      merged = false;
      for (size_t q = 0; q < parts.size(); ++q) {
        if (parts[q].size() >= p.minPiecePoints) continue;
        size_t to = q == 0 ? 1 : (q + 1 == parts.size() ? q - 1
                                                        : (parts[q - 1].size() >= parts[q + 1].size() ? q - 1 : q + 1));
        parts[to].insert(parts[to].end(), parts[q].begin(), parts[q].end());
        std::sort(parts[to].begin(), parts[to].end());
        parts.erase(parts.begin() + long(q));
        merged = true;
        break;
      }
    }
    for (auto& part : parts) out.push_back(std::move(part));
  }
  return out;
}

}  // namespace cc
