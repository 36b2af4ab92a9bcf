// maize-rows: early maize rows as a small robot's 2D lidar, tilted 30 degrees down, sees them (seed 004).
#include <algorithm>
#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/synth.h"
#include "synth/synth_util.h"

namespace cc {

namespace {

struct Leaf {
  double baseZ, lengthM, azimuth;
};

struct Maize {
  double x, y, groundZ, heightM, stemTopZ, stemRadiusM;
  int row;
  std::vector<Leaf> leaves;
};

void validate(const MaizeRowsParams& p) {
  synth::validateCommon(p.common);
  synth::requireCount(p.rows, 1, 100, "rows");
  synth::requireCount(p.plantsPerRow, 1, 100'000, "plantsPerRow");
  synth::requirePositive(p.plantSpacingM, "plantSpacingM");
  synth::requirePositive(p.rowSpacingM, "rowSpacingM");
  synth::requirePositive(p.minHeightM, "minHeightM");
  if (!(p.maxHeightM >= p.minHeightM)) throwUsage("maxHeightM", "must be at least minHeightM");
  if (!(p.spacingSdM >= 0) || !(p.groundRoughnessM >= 0)) throwUsage("spacingSdM", "must be zero or positive");
}

// The scan plane tilted 30 degrees down: a point at height z is swept when x + z cot(30) crosses a scan line.
constexpr double kCotTilt = 1.7320508075688772;
constexpr double kScanLineM = 0.01;  // robot speed / scan rate
constexpr double kScanHitFraction = 0.25;

}  // namespace

MaizeRowsScene makeMaizeRows(const MaizeRowsParams& p, Progress& progress) {
  validate(p);
  const size_t n = synth::targetPoints(p.common, 60'000);
  synth::SceneBuilder b(p.common, n);
  synth::Rng& rng = b.rng();

  const double ph1 = rng.uniform(0, 2 * M_PI), ph2 = rng.uniform(0, 2 * M_PI), ph3 = rng.uniform(0, 2 * M_PI);
  const double a = p.groundRoughnessM;
  // Smooth bumps of a tilled field a few decimetres wide, and a slight slope along the rows.
  auto ground = [&](double x, double y) {
    return 0.003 * x + a * (0.5 * std::sin(2 * M_PI * x / 1.7 + ph1) + 0.3 * std::sin(2 * M_PI * y / 1.3 + ph2) +
                            0.2 * std::sin(2 * M_PI * (x + y) / 0.6 + ph3));
  };

  const double marginX = 0.5, marginY = 0.4;
  std::vector<Maize> plants;
  double lengthX = 0;
  for (int r = 0; r < p.rows; ++r) {
    double x = marginX + rng.gauss(p.spacingSdM);
    for (int k = 0; k < p.plantsPerRow; ++k) {
      if (k > 0) x += std::max(0.2 * p.plantSpacingM, p.plantSpacingM + rng.gauss(p.spacingSdM));
      Maize m;
      m.row = r + 1;
      m.x = x;
      m.y = marginY + r * p.rowSpacingM + rng.gauss(0.008);
      m.groundZ = ground(m.x, m.y);
      m.heightM = rng.uniform(p.minHeightM, p.maxHeightM);
      m.stemTopZ = 0.55 * m.heightM;
      m.stemRadiusM = rng.uniform(0.004, 0.007);
      const int nLeaves = 3 + static_cast<int>(rng.below(3));
      const double az0 = rng.uniform(0, 2 * M_PI);
      for (int j = 0; j < nLeaves; ++j) {
        Leaf l;
        l.baseZ = m.heightM * (0.12 + 0.4 * j / nLeaves);
        l.lengthM = m.heightM * rng.uniform(0.5, 0.9);
        l.azimuth = az0 + j * M_PI + rng.gauss(0.3);  // maize leaves alternate on two sides of the stem
        m.leaves.push_back(l);
      }
      plants.push_back(std::move(m));
    }
    lengthX = std::max(lengthX, x + marginX);
  }
  const double fieldY = 2 * marginY + (p.rows - 1) * p.rowSpacingM;
  auto swept = [&](double x, double z) {
    const double s = (x + z * kCotTilt) / kScanLineM;
    return s - std::floor(s) < kScanHitFraction;
  };

  const size_t nPlant = n * 3 / 20, nGround = n - nPlant;
  for (size_t i = 0; i < nPlant;) {
    const Maize& m = plants[rng.below(plants.size())];
    // The robot drives between the rows: stems show the face turned to the alley.
    const double sensorY = m.row % 2 ? m.y + 0.5 * p.rowSpacingM : m.y - 0.5 * p.rowSpacingM;
    const double toSensor = sensorY > m.y ? M_PI / 2 : -M_PI / 2;
    const double u = rng.uniform();
    Eigen::Vector3d q;
    if (u < 0.2) {  // stem
      const double phi = toSensor + rng.uniform(-M_PI / 2, M_PI / 2);
      q = {m.x + m.stemRadiusM * std::cos(phi), m.y + m.stemRadiusM * std::sin(phi), rng.uniform(0, m.stemTopZ)};
    } else if (u < 0.35) {  // the rolled whorl, narrowing to the plant's top
      const double t = rng.uniform(), r = (1 - t) * 0.012, phi = rng.uniform(0, 2 * M_PI);
      q = {m.x + r * std::cos(phi), m.y + r * std::sin(phi), m.stemTopZ + t * (m.heightM - m.stemTopZ)};
    } else {  // an arching leaf, ~3 cm wide at its base, tapering to the tip
      const Leaf& l = m.leaves[rng.below(m.leaves.size())];
      const double t = rng.uniform(), w = (0.03 * (1 - t) + 0.004) * rng.uniform(-0.5, 0.5);
      const double r = l.lengthM * t;
      const double z = std::min(l.baseZ + l.lengthM * (0.9 * t - 0.8 * t * t), 0.95 * m.heightM);
      const double c = std::cos(l.azimuth), s = std::sin(l.azimuth);
      q = {m.x + r * c - w * s, m.y + r * s + w * c, std::max(0.005, z)};
    }
    q.z() += m.groundZ;
    if (!swept(q.x(), q.z())) continue;
    synth::tick(progress, i, n, "generating maize");
    b.add(q, false);
    ++i;
  }
  for (size_t i = 0; i < nGround;) {
    const double x = rng.uniform() * lengthX, y = rng.uniform() * fieldY;
    const double z = ground(x, y);
    if (!swept(x, z)) continue;
    synth::tick(progress, nPlant + i, n, "generating ground");
    b.add({x, y, z}, true);
    ++i;
  }

  MaizeRowsScene scene;
  Eigen::Vector3d shift;
  scene.map = b.finish(scene.isGround, shift);
  for (const Maize& m : plants) {
    scene.plants.push_back(p.common.origin + Eigen::Vector3d(m.x, m.y, m.groundZ));
    scene.heightsM.push_back(m.heightM);
    scene.plantRow.push_back(m.row);
  }
  progress.check(1.0, "synthetic scene ready");
  return scene;
}

}  // namespace cc
