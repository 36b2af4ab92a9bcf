// lettuce-pots: potted lettuces in strips on a greenhouse floor, scanned from a slide rail (seed 001).
#include <algorithm>
#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/synth.h"
#include "synth/synth_util.h"

namespace cc {

namespace {

struct Lettuce {
  double x, y, widthM, heightM, phase;
  int lobes;
  // Rosette outline: lobed leaves around the centre, the lobes reaching widthM / 2.
  double radiusAt(double theta) const { return 0.5 * widthM * (0.88 + 0.12 * std::cos(lobes * theta + phase)); }
};

void validate(const LettucePotsParams& p) {
  synth::validateCommon(p.common);
  synth::requireCount(p.strips, 1, 200, "strips");
  synth::requireCount(p.potsPerStrip, 1, 2000, "potsPerStrip");
  synth::requirePositive(p.potSpacingM, "potSpacingM");
  synth::requirePositive(p.stripSpacingM, "stripSpacingM");
  synth::requirePositive(p.potHeightM, "potHeightM");
  synth::requirePositive(p.potRadiusM, "potRadiusM");
  synth::requirePositive(p.minPlantHeightM, "minPlantHeightM");
  synth::requirePositive(p.minCrownWidthM, "minCrownWidthM");
  if (!(p.maxPlantHeightM >= p.minPlantHeightM)) throwUsage("maxPlantHeightM", "must be at least minPlantHeightM");
  if (!(p.maxCrownWidthM >= p.minCrownWidthM)) throwUsage("maxCrownWidthM", "must be at least minCrownWidthM");
  if (p.potSpacingM < 2 * p.potRadiusM || p.stripSpacingM < 2 * p.potRadiusM)
    throwUsage("potSpacingM", "pots would overlap", "spacing must be at least the pot diameter");
}

}  // namespace

LettucePotsScene makeLettucePots(const LettucePotsParams& p, Progress& progress) {
  validate(p);
  const size_t n = synth::targetPoints(p.common, 150'000);
  synth::SceneBuilder b(p.common, n);
  synth::Rng& rng = b.rng();

  const double margin = 0.5 * p.maxCrownWidthM + 0.3;
  std::vector<Lettuce> plants;
  for (int s = 0; s < p.strips; ++s)
    for (int k = 0; k < p.potsPerStrip; ++k) {
      Lettuce l;
      l.x = margin + k * p.potSpacingM + rng.gauss(0.005);
      l.y = margin + s * p.stripSpacingM + rng.gauss(0.005);
      l.widthM = rng.uniform(p.minCrownWidthM, p.maxCrownWidthM);
      l.heightM = rng.uniform(p.minPlantHeightM, p.maxPlantHeightM);
      l.lobes = 5 + static_cast<int>(rng.below(4));
      l.phase = rng.uniform(0, 2 * M_PI);
      plants.push_back(l);
    }
  const double fieldX = 2 * margin + (p.potsPerStrip - 1) * p.potSpacingM;
  const double fieldY = 2 * margin + (p.strips - 1) * p.stripSpacingM;
  const double rim = p.potHeightM;

  const size_t nPlant = n / 2, nPot = n * 3 / 20, nFloor = n - nPlant - nPot;
  std::vector<double> topAboveRim(plants.size(), -1e9);
  std::vector<std::vector<Eigen::Vector2d>> plantXY(plants.size());
  for (size_t i = 0; i < nPlant; ++i) {
    synth::tick(progress, i, n, "generating lettuces");
    const size_t k = rng.below(plants.size());
    const Lettuce& l = plants[k];
    const double theta = rng.uniform(0, 2 * M_PI);
    const double r = l.radiusAt(theta), q = std::sqrt(rng.uniform());
    // A dome over the rim whose outer leaf tips droop a little at the edge.
    const double h = l.heightM * std::pow(1 - q * q, 0.7) - 0.02 * std::pow(q, 4);
    const Eigen::Vector2d xy(l.x + q * r * std::cos(theta), l.y + q * r * std::sin(theta));
    topAboveRim[k] = std::max(topAboveRim[k], h);
    plantXY[k].push_back(xy);
    b.add({xy.x(), xy.y(), rim + h}, false);
  }
  for (size_t i = 0; i < nPot; ++i) {
    synth::tick(progress, nPlant + i, n, "generating pots");
    const Lettuce& l = plants[rng.below(plants.size())];
    const double theta = rng.uniform(0, 2 * M_PI);
    // Most returns on the pot come from its wall, the rest from the rim's top.
    if (rng.chance(0.8)) {
      b.add({l.x + p.potRadiusM * std::cos(theta), l.y + p.potRadiusM * std::sin(theta), rng.uniform(0, rim)}, false);
    } else {
      const double r = p.potRadiusM - rng.uniform(0, 0.008);
      b.add({l.x + r * std::cos(theta), l.y + r * std::sin(theta), rim}, false);
    }
  }
  // Only the pots near (x, y) can hide it: look them up on the planting grid.
  const long reachK = static_cast<long>(std::ceil(0.5 * p.maxCrownWidthM / p.potSpacingM)) + 1;
  const long reachS = static_cast<long>(std::ceil(0.5 * p.maxCrownWidthM / p.stripSpacingM)) + 1;
  auto hidden = [&](double x, double y) {
    const long kc = std::lround((x - margin) / p.potSpacingM), sc = std::lround((y - margin) / p.stripSpacingM);
    for (long s = std::max(0L, sc - reachS); s <= std::min<long>(p.strips - 1, sc + reachS); ++s)
      for (long k = std::max(0L, kc - reachK); k <= std::min<long>(p.potsPerStrip - 1, kc + reachK); ++k) {
        const Lettuce& l = plants[s * p.potsPerStrip + k];
        const double dx = x - l.x, dy = y - l.y, d = std::hypot(dx, dy);
        if (d < p.potRadiusM || d < l.radiusAt(std::atan2(dy, dx))) return true;
      }
    return false;
  };
  for (size_t i = 0; i < nFloor;) {
    const double x = rng.uniform() * fieldX, y = rng.uniform() * fieldY;
    if (hidden(x, y)) continue;
    synth::tick(progress, nPlant + nPot + i, n, "generating floor");
    b.add({x, y, 0.0}, true);
    ++i;
  }

  LettucePotsScene scene;
  Eigen::Vector3d shift;
  scene.map = b.finish(scene.isGround, shift);
  scene.floorZ = p.common.origin.z();
  scene.potHeightM = p.potHeightM;
  for (size_t k = 0; k < plants.size(); ++k) {
    LettuceTruth t;
    t.id = static_cast<int>(k) + 1;
    t.centre = p.common.origin.head<2>() + Eigen::Vector2d(plants[k].x, plants[k].y);
    t.heightM = topAboveRim[k];
    t.crownWidthM = synth::maxPairDistanceXY(plantXY[k]);
    scene.plants.push_back(t);
  }
  progress.check(1.0, "synthetic scene ready");
  return scene;
}

}  // namespace cc
