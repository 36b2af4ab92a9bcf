// cabbage-strip: four cabbage rows on ridged soil, pushed-broom by a tractor's SICK LMS111 (seed 003).
#include <algorithm>
#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/synth.h"
#include "synth/synth_util.h"

namespace cc {

namespace {

struct Cabbage {
  double x, y, radiusM, heightM;
  int row;
};

void validate(const CabbageStripParams& p) {
  synth::validateCommon(p.common);
  synth::requireCount(p.rows, 1, 200, "rows");
  synth::requirePositive(p.rowLengthM, "rowLengthM");
  synth::requirePositive(p.rowSpacingM, "rowSpacingM");
  synth::requirePositive(p.plantingDistanceM, "plantingDistanceM");
  synth::requirePositive(p.plantRadiusM, "plantRadiusM");
  synth::requirePositive(p.minPlantHeightM, "minPlantHeightM");
  if (!(p.maxPlantHeightM >= p.minPlantHeightM)) throwUsage("maxPlantHeightM", "must be at least minPlantHeightM");
  if (!(p.ridgeHeightM >= 0 && p.ridgeHeightM < 1)) throwUsage("ridgeHeightM", "must be in [0, 1) m");
  if (!(p.positionJitterM >= 0)) throwUsage("positionJitterM", "must be zero or positive");
  if (!(p.missingFraction >= 0 && p.missingFraction < 1)) throwUsage("missingFraction", "must be in [0, 1)");
  if (p.rowLengthM / p.plantingDistanceM > 1e6) throwUsage("plantingDistanceM", "too many plants per row");
}

constexpr double kSlopeX = 0.004;  // a field is never quite level along the rows

}  // namespace

double CabbageStripScene::soilZ(double x, double y) const {
  return sceneOrigin.z() + slopeX * (x - sceneOrigin.x()) +
         ridgeHeightM * 0.5 * (1 + std::cos(2 * M_PI * (y - firstRowY) / rowSpacingM));
}

CabbageStripScene makeCabbageStrip(const CabbageStripParams& p, Progress& progress) {
  validate(p);
  const size_t n = synth::targetPoints(p.common, 250'000);
  synth::SceneBuilder b(p.common, n);
  synth::Rng& rng = b.rng();

  const double marginX = 0.5, firstRowY = 0.5 * p.rowSpacingM;
  const double fieldX = p.rowLengthM + 2 * marginX, fieldY = p.rows * p.rowSpacingM;
  auto soil = [&](double x, double y) {
    return kSlopeX * x + p.ridgeHeightM * 0.5 * (1 + std::cos(2 * M_PI * (y - firstRowY) / p.rowSpacingM));
  };

  std::vector<Cabbage> plants;
  const int perRow = std::max(1, static_cast<int>(std::floor(p.rowLengthM / p.plantingDistanceM)));
  for (int r = 0; r < p.rows; ++r)
    for (int k = 0; k < perRow; ++k) {
      Cabbage c;
      c.row = r + 1;
      c.x = marginX + (k + 0.5) * p.plantingDistanceM + rng.gauss(p.positionJitterM);
      c.y = firstRowY + r * p.rowSpacingM + rng.gauss(0.015);
      c.radiusM = p.plantRadiusM * rng.uniform(0.9, 2.2);
      c.heightM = rng.uniform(p.minPlantHeightM, p.maxPlantHeightM);
      if (rng.chance(p.missingFraction)) continue;
      plants.push_back(c);
    }

  // Plant points in proportion to each plant's visible area; the soil gets the rest, minus what leaves hide.
  double area = 0;
  for (const Cabbage& c : plants) area += M_PI * c.radiusM * c.radiusM;
  const double fieldArea = fieldX * fieldY;
  const double density = static_cast<double>(n) / fieldArea;
  const size_t nPlant = std::min(n, static_cast<size_t>(density * area));
  std::vector<double> cumArea;
  double acc = 0;
  for (const Cabbage& c : plants) cumArea.push_back(acc += c.radiusM * c.radiusM);

  std::vector<uint8_t> plantFlag;
  plantFlag.reserve(n);
  for (size_t i = 0; i < nPlant && !plants.empty(); ++i) {
    synth::tick(progress, i, n, "generating cabbages");
    const double pick = rng.uniform() * acc;
    const size_t k = std::min(plants.size() - 1, static_cast<size_t>(std::upper_bound(cumArea.begin(), cumArea.end(), pick) - cumArea.begin()));
    const Cabbage& c = plants[k];
    const double rho = c.radiusM * std::sqrt(rng.uniform()), phi = rng.uniform(0, 2 * M_PI);
    const double x = c.x + rho * std::cos(phi), y = c.y + rho * std::sin(phi);
    const double q = rho / c.radiusM;
    // The head and its leaves form a dome; the outer leaves stand off the soil by ~15 % of the height.
    const double h = c.heightM * (0.15 + 0.85 * std::sqrt(std::max(0.0, 1 - q * q)));
    b.add({x, y, soil(c.x, c.y) + h}, false);
    plantFlag.push_back(1);
  }
  // Plants bucketed by x so the occlusion test stays cheap on long strips.
  const double cell = 0.5;
  std::vector<std::vector<size_t>> buckets(static_cast<size_t>(fieldX / cell) + 2);
  for (size_t k = 0; k < plants.size(); ++k) {
    const Cabbage& c = plants[k];
    const long lo = std::max(0L, static_cast<long>(std::floor((c.x - c.radiusM) / cell)));
    const long hi = std::min(static_cast<long>(buckets.size()) - 1, static_cast<long>(std::floor((c.x + c.radiusM) / cell)));
    for (long j = lo; j <= hi; ++j) buckets[j].push_back(k);
  }
  auto underLeaves = [&](double x, double y) {
    for (size_t k : buckets[std::min(buckets.size() - 1, static_cast<size_t>(x / cell))]) {
      const Cabbage& c = plants[k];
      if ((x - c.x) * (x - c.x) + (y - c.y) * (y - c.y) < c.radiusM * c.radiusM) return true;
    }
    return false;
  };
  const size_t nSoil = n - nPlant;
  for (size_t i = 0; i < nSoil;) {
    const double x = rng.uniform() * fieldX, y = rng.uniform() * fieldY;
    if (underLeaves(x, y)) continue;
    synth::tick(progress, nPlant + i, n, "generating soil");
    b.add({x, y, soil(x, y)}, true);
    plantFlag.push_back(0);
    ++i;
  }

  CabbageStripScene scene;
  std::vector<uint8_t> isGround;
  Eigen::Vector3d shift;
  scene.map = b.finish(isGround, shift);
  scene.isPlant = std::move(plantFlag);
  const Eigen::Vector3d& o = p.common.origin;
  for (const Cabbage& c : plants) {
    scene.plants.push_back(o.head<2>() + Eigen::Vector2d(c.x, c.y));
    scene.plantRow.push_back(c.row);
    scene.plantRadiusM.push_back(c.radiusM);
    scene.plantHeightM.push_back(c.heightM);
  }
  scene.sceneOrigin = o;
  scene.firstRowY = o.y() + firstRowY;
  scene.ridgeHeightM = p.ridgeHeightM;
  scene.rowSpacingM = p.rowSpacingM;
  scene.slopeX = kSlopeX;
  progress.check(1.0, "synthetic scene ready");
  return scene;
}

}  // namespace cc
