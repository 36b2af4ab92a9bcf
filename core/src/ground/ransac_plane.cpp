#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "cropcloud/error.h"
#include "cropcloud/ground.h"
#include "ground/plane_fit.h"

namespace cc {
namespace {

struct Soa {
  std::vector<float> x, y, z;
  void push(const Eigen::Vector3f& p) { x.push_back(p.x()), y.push_back(p.y()), z.push_back(p.z()); }
  size_t size() const { return x.size(); }
};

size_t countInliers(const Soa& s, const Eigen::Vector3f& n, float d, float t) {
  size_t c = 0;
  const float nx = n.x(), ny = n.y(), nz = n.z();
  for (size_t i = 0; i < s.size(); ++i) c += std::abs(nx * s.x[i] + ny * s.y[i] + nz * s.z[i] + d) <= t;
  return c;
}

}  // namespace

GroundModel fitRansacPlane(const Map& map, const Indices& idx, const RansacPlaneParams& params, Progress& progress) {
  const std::string stage = "ransac-plane";
  detail::requireSelection(map, idx, stage);
  if (!(params.distanceThresholdM > 0) || !std::isfinite(params.distanceThresholdM))
    throwUsage("--distance", "the RANSAC distance threshold must be a positive number of metres", "e.g. 0.05");
  if (params.iterations < 1) throwUsage("--iterations", "RANSAC needs at least one iteration");
  if (idx.size() < 3) throwProcessing(stage, "a plane needs at least 3 points");

  std::mt19937_64 rng(params.seed);
  // Hypotheses are scored on a subset: the inlier share of a subset estimates the full one to ~0.1 %.
  Soa sample;
  const size_t m = std::min(idx.size(), std::max<size_t>(params.scoringSample, 1000));
  if (m == idx.size()) {
    for (uint32_t i : idx) sample.push(map.points[i]);
  } else {
    std::uniform_int_distribution<size_t> pick(0, idx.size() - 1);
    for (size_t k = 0; k < m; ++k) sample.push(map.points[idx[pick(rng)]]);
  }
  std::uniform_int_distribution<size_t> pickSample(0, m - 1);
  const float t = float(params.distanceThresholdM);
  size_t best = 0;
  Eigen::Vector3f bestN = Eigen::Vector3f::UnitZ();
  float bestD = 0;
  int needed = params.iterations;
  for (int it = 0; it < needed && it < params.iterations; ++it) {
    if (it % 64 == 0) progress.check(double(it) / params.iterations, "RANSAC plane");
    const size_t a = pickSample(rng), b = pickSample(rng), c = pickSample(rng);
    const Eigen::Vector3f pa(sample.x[a], sample.y[a], sample.z[a]);
    const Eigen::Vector3f u = Eigen::Vector3f(sample.x[b], sample.y[b], sample.z[b]) - pa;
    const Eigen::Vector3f v = Eigen::Vector3f(sample.x[c], sample.y[c], sample.z[c]) - pa;
    Eigen::Vector3f n = u.cross(v);
    const float len = n.norm();
    if (!(len > 1e-12f * (u.squaredNorm() + v.squaredNorm()))) continue;
    n /= len;
    // A wall or a stem is never the ground (and planeModel refuses vertical planes).
    if (std::abs(n.z()) < 0.1f) continue;
    const float d = -n.dot(pa);
    const size_t c2 = countInliers(sample, n, d, t);
    if (c2 > best) {
      best = c2, bestN = n, bestD = d;
      // Adaptive stop (99 % confidence that one all-inlier triple was drawn), as PCL's SAC does.
      const double w = double(best) / m;
      const double denom = std::log(std::max(1e-12, 1.0 - w * w * w));
      if (denom < 0) needed = int(std::min<double>(params.iterations, std::ceil(std::log(0.01) / denom)));
    }
  }
  if (best < 3) throwProcessing(stage, "no plane found: the points are collinear or too few");

  // Least-squares refit of the inliers (seed 000), twice: inliers re-selected against each refitted plane.
  GroundModel g = planeModel(bestN.cast<double>(), bestD, stage);
  Indices inliers;
  for (int round = 0; round < 3; ++round) {
    inliers.clear();
    for (uint32_t i : idx)
      if (std::abs(g.heightOf(map.points[i])) <= params.distanceThresholdM) inliers.push_back(i);
    if (round == 2) break;
    progress.check(0.9 + 0.05 * round, "least-squares refit");
    const detail::LsqPlane lsq = detail::fitLsqPlane(map, inliers, stage);
    g = planeModel(lsq.normal, lsq.d, stage);
  }
  detail::finishModel(g, map, inliers);
  return g;
}

}  // namespace cc
