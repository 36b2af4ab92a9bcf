// Generated noisy potted plants with known truth, for the single-plant pipeline's tests (core and CLI): one pot of
// seed 001's lettuce scene with a random point count, pot and plant size, then 1 % of its points scattered around
// the scene as outliers (issue 14, item 9: the noise that chained the floor to the plant).
#pragma once
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "cropcloud/synth.h"

namespace cc::test {

struct NoisyPot {
  Map map;
  double heightM = 0;        // top of the plant above the floor (pot included: `plants` without --pot-height),
                             //   of the noiseless generated points
  double pointsHeightM = 0;  // the same of the generated points as the map holds them (with their jitter, without
                             //   the outliers): what an estimator taking the highest point can at best recover
  double jitterM = 0;        // sd of the jitter (vertical)
  double crownWidthM = 0;
  std::vector<uint8_t> kind;  // per point: kFloor, kPlant (the pot and its plant) or kStray (a scattered outlier)
};
enum : uint8_t { kFloor = 0, kPlant = 1, kStray = 2 };

// One potted lettuce (jitter sd jitterM vertically, 0.3 of it horizontally; < 0: 1 % of the plant's size, its
// larger extent with the pot) on a 1.5 m square of
// floor (the generator's own floor, continued at its density); then 1 % of the points scattered uniformly in the
// scene's box widened by 10 cm and raised 20 cm above the plant (sensor outliers: mixed pixels, dust, multipath);
// strayPercent 0: a clean scan, jitter only.
inline NoisyPot noisyPot(uint64_t seed, double jitterM, int strayPercent = 1) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> gauss(0, 1);
  LettucePotsParams p;
  p.strips = 1, p.potsPerStrip = 1;
  p.common.seed = seed;
  p.common.points = size_t(60000 + 120000 * u(rng));
  p.potHeightM = 0.08 + 0.1 * u(rng);
  p.potRadiusM = 0.06 + 0.03 * u(rng);
  p.minPlantHeightM = p.maxPlantHeightM = 0.06 + 0.24 * u(rng);
  p.minCrownWidthM = p.maxCrownWidthM = std::max(2 * p.potRadiusM, 0.15 + 0.25 * u(rng));
  p.common.noiseM = jitterM >= 0 ? jitterM : 0.01 * std::max(p.maxCrownWidthM, p.potHeightM + p.maxPlantHeightM);
  const LettucePotsScene scene = makeLettucePots(p);
  NoisyPot out;
  out.heightM = scene.potHeightM + scene.plants[0].heightM;
  out.crownWidthM = scene.plants[0].crownWidthM;
  out.jitterM = p.common.noiseM;
  out.map.offset = scene.map.offset;
  out.map.points = scene.map.points;
  for (uint8_t g : scene.isGround) out.kind.push_back(g ? kFloor : kPlant);
  double top = -INFINITY;
  for (size_t i = 0; i < scene.map.size(); ++i)
    if (!scene.isGround[i]) top = std::max(top, double(scene.map.points[i].z()));
  out.pointsHeightM = top + scene.map.offset.z() - scene.floorZ;
  Eigen::Vector2f glo = Eigen::Vector2f::Constant(INFINITY), ghi = -glo;
  size_t floorPoints = 0;
  for (size_t i = 0; i < scene.map.size(); ++i)
    if (scene.isGround[i])
      glo = glo.cwiseMin(scene.map.points[i].head<2>()), ghi = ghi.cwiseMax(scene.map.points[i].head<2>()),
      ++floorPoints;
  const double density = double(floorPoints) / double((ghi - glo).prod());
  const Eigen::Vector2d centre = scene.plants[0].centre - scene.map.offset.head<2>();
  const double floorZ = scene.floorZ - scene.map.offset.z(), s = p.common.noiseM;
  const size_t more = size_t(density * 1.5 * 1.5);
  for (size_t k = 0; k < more; ++k) {
    const double x = centre.x() + 1.5 * (u(rng) - 0.5), y = centre.y() + 1.5 * (u(rng) - 0.5);
    if (x >= glo.x() && x <= ghi.x() && y >= glo.y() && y <= ghi.y()) continue;  // the generator's floor
    out.map.points.emplace_back(float(x + 0.3 * s * gauss(rng)), float(y + 0.3 * s * gauss(rng)),
                                float(floorZ + s * gauss(rng)));
    out.kind.push_back(kFloor);
  }
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(INFINITY), hi = -lo;
  for (const auto& q : out.map.points) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  lo -= Eigen::Vector3f(0.1f, 0.1f, 0.f), hi += Eigen::Vector3f(0.1f, 0.1f, 0.2f);
  const size_t outliers = out.map.size() * size_t(strayPercent) / 100;
  for (size_t k = 0; k < outliers; ++k) {
    out.map.points.emplace_back(lo.x() + float(u(rng)) * (hi.x() - lo.x()), lo.y() + float(u(rng)) * (hi.y() - lo.y()),
                                lo.z() + float(u(rng)) * (hi.z() - lo.z()));
    out.kind.push_back(kStray);
  }
  return out;
}

}  // namespace cc::test
