// orchard: furrows of citrus-like trees seen by a UGV's tilted 2D lidar driving the alleys (seed 002).
#include <algorithm>
#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/synth.h"
#include "synth/synth_util.h"

namespace cc {

namespace {

struct Tree {
  double x, y, groundZ, heightM, radiusM, semiZ, centreZ;  // centreZ: spheroid centre above ground
};

void validate(const OrchardParams& p) {
  synth::validateCommon(p.common);
  synth::requireCount(p.furrows, 1, 500, "--furrows");
  synth::requireCount(p.treesPerFurrow, 1, 2000, "--trees");
  synth::requirePositive(p.inRowSpacingM, "inRowSpacingM");
  synth::requirePositive(p.furrowSpacingM, "furrowSpacingM");
  synth::requirePositive(p.minCrownRadiusM, "minCrownRadiusM");
  if (!(p.maxCrownRadiusM >= p.minCrownRadiusM)) throwUsage("maxCrownRadiusM", "must be at least minCrownRadiusM");
  if (!(p.heightJitterM >= 0) || !(p.positionJitterM >= 0)) throwUsage("jitter", "must be zero or positive");
  if (!(p.meanHeightM - p.heightJitterM > 0.5)) throwUsage("meanHeightM", "trees must be taller than 0.5 m");
  if (!std::isfinite(p.slopeX) || !std::isfinite(p.slopeY) || std::abs(p.slopeX) > 1 || std::abs(p.slopeY) > 1)
    throwUsage("slope", "ground slopes must be finite and below 1");
}

}  // namespace

OrchardScene makeOrchard(const OrchardParams& p, Progress& progress) {
  validate(p);
  const size_t n = synth::targetPoints(p.common, 200'000);
  synth::SceneBuilder b(p.common, n);
  synth::Rng& rng = b.rng();
  auto groundZ = [&](double x, double y) { return p.slopeX * x + p.slopeY * y; };

  const double margin = p.maxCrownRadiusM + 2.0;
  std::vector<Tree> trees;
  for (int f = 0; f < p.furrows; ++f)
    for (int t = 0; t < p.treesPerFurrow; ++t) {
      Tree tr;
      tr.x = margin + t * p.inRowSpacingM + rng.uniform(-1, 1) * p.positionJitterM;
      tr.y = margin + f * p.furrowSpacingM + rng.uniform(-1, 1) * p.positionJitterM;
      tr.groundZ = groundZ(tr.x, tr.y);
      tr.heightM = p.meanHeightM + rng.uniform(-1, 1) * p.heightJitterM;
      tr.radiusM = rng.uniform(p.minCrownRadiusM, p.maxCrownRadiusM);
      // Citrus crowns are round and skirt down to ~0.4 m: the vertical semi-axis fills the space below the top.
      tr.semiZ = std::min(1.1 * tr.radiusM, 0.5 * (tr.heightM - 0.4));
      tr.centreZ = tr.heightM - tr.semiZ;
      trees.push_back(tr);
    }
  const double fieldX = 2 * margin + (p.treesPerFurrow - 1) * p.inRowSpacingM;
  const double fieldY = 2 * margin + (p.furrows - 1) * p.furrowSpacingM;

  auto underCrown = [&](double x, double y) {
    for (const Tree& t : trees) {
      const double dx = x - t.x, dy = y - t.y;
      if (dx * dx + dy * dy < t.radiusM * t.radiusM) return true;
    }
    return false;
  };

  const size_t nGround = n * 2 / 5, nTrees = n - nGround;
  const size_t nTrunk = nTrees / 50;
  // Crown points: a direction on the unit sphere scaled to the spheroid, pushed ~5 cm into the leaf layer.
  for (size_t i = 0; i < nTrees - nTrunk;) {
    const Tree& t = trees[rng.below(trees.size())];
    const double uz = rng.uniform(-1, 1), phi = rng.uniform(0, 2 * M_PI);
    const double ur = std::sqrt(std::max(0.0, 1 - uz * uz));
    const double ux = ur * std::cos(phi), uy = ur * std::sin(phi);
    // From the alleys the lidar sees the sides facing +-y and the top; the underside and the faces towards the
    // neighbouring trees in the furrow are mostly hidden.
    if (uz < -0.5 && !rng.chance(0.15)) continue;
    if (std::abs(ux) > 0.8 && !rng.chance(0.4)) continue;
    const double depth = rng.chance(0.05) ? rng.uniform(0.2, 0.8) : 1.0 - std::min(0.3, rng.exponential(0.05) / t.radiusM);
    const double x = t.x + depth * t.radiusM * ux, y = t.y + depth * t.radiusM * uy;
    const double z = t.groundZ + t.centreZ + depth * t.semiZ * uz;
    synth::tick(progress, i, n, "generating crowns");
    b.add({x, y, z}, false);
    ++i;
  }
  for (size_t i = 0; i < nTrunk; ++i) {
    const Tree& t = trees[rng.below(trees.size())];
    const double phi = rng.uniform(0, 2 * M_PI), r = 0.08;
    const double h = rng.uniform(0, t.centreZ - 0.7 * t.semiZ);
    b.add({t.x + r * std::cos(phi), t.y + r * std::sin(phi), t.groundZ + h}, false);
  }
  for (size_t i = 0; i < nGround;) {
    const double x = rng.uniform() * fieldX, y = rng.uniform() * fieldY;
    if (underCrown(x, y) && !rng.chance(0.3)) continue;
    synth::tick(progress, nTrees + i, n, "generating ground");
    b.add({x, y, groundZ(x, y)}, true);
    ++i;
  }

  OrchardScene scene;
  Eigen::Vector3d shift;
  scene.map = b.finish(scene.isGround, shift);
  scene.groundZ = p.common.origin.z();
  for (size_t k = 0; k < trees.size(); ++k) {
    const Tree& t = trees[k];
    TreeTruth tt;
    tt.furrow = static_cast<int>(k) / p.treesPerFurrow + 1;
    tt.tree = static_cast<int>(k) % p.treesPerFurrow + 1;
    tt.centre = p.common.origin.head<2>() + Eigen::Vector2d(t.x, t.y);
    tt.heightM = t.heightM;
    tt.crownDiameterM = 2 * t.radiusM;
    scene.trees.push_back(tt);
  }
  progress.check(1.0, "synthetic scene ready");
  return scene;
}

}  // namespace cc
