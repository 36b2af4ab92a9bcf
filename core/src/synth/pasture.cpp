// pasture: a 30 ft turfgrass sward inside a mowed perimeter, flown weekly by the UAV (seed 000, section 4.3).
#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/synth.h"
#include "synth/synth_util.h"

namespace cc {

namespace {

void validate(const PastureParams& p) {
  synth::validateCommon(p.common);
  synth::requireCount(p.week, 1, 104, "--week");
  synth::requirePositive(p.sideM, "sideM");
  synth::requirePositive(p.perimeterWidthM, "perimeterWidthM");
  synth::requirePositive(p.baseHeightM, "baseHeightM");
  if (!(p.growthPerWeekM >= 0) || !(p.mowedHeightM >= 0)) throwUsage("growth", "must be zero or positive");
  if (!(std::abs(p.tiltDeg) < 45)) throwUsage("tiltDeg", "must be within +-45 degrees");
}

constexpr double kDipAzimuthRad = 30.0 * M_PI / 180.0;

}  // namespace

PastureScene makePasture(const PastureParams& p, Progress& progress) {
  validate(p);
  const size_t n = synth::targetPoints(p.common, 200'000);
  synth::SceneBuilder b(p.common, n);
  synth::Rng& rng = b.rng();

  const double P = p.perimeterWidthM, side = p.sideM, total = side + 2 * P;
  const double t = std::tan(p.tiltDeg * M_PI / 180.0);
  const double gx = -t * std::cos(kDipAzimuthRad), gy = -t * std::sin(kDipAzimuthRad);
  auto soil = [&](double x, double y) { return gx * x + gy * y; };
  const double mean = p.baseHeightM + p.growthPerWeekM * (p.week - 1);
  // Patches of denser and thinner grass, the same every week (phases from the seed, drawn first).
  const double ph1 = rng.uniform(0, 2 * M_PI), ph2 = rng.uniform(0, 2 * M_PI);
  auto patch = [&](double x, double y) {
    return 1 + 0.25 * std::sin(2 * M_PI * x / 3.1 + ph1) * std::sin(2 * M_PI * y / 2.7 + ph2);
  };

  std::vector<float> heights;
  heights.reserve(static_cast<size_t>(n * side * side / (total * total)) + 16);
  double sum = 0;
  for (size_t i = 0; i < n; ++i) {
    synth::tick(progress, i, n, "generating pasture");
    const double x = rng.uniform() * total, y = rng.uniform() * total;
    const bool sward = x > P && x < P + side && y > P && y < P + side;
    double h;
    if (sward) {
      // Gamma(2) / 2 has mean 1 and p99 / p50 = 3.9, the ratio of the turfgrass percentiles in table 4.3.
      h = mean * patch(x, y) * 0.5 * (rng.exponential(1) + rng.exponential(1));
      heights.push_back(static_cast<float>(h));
      sum += h;
    } else {
      h = rng.uniform(0, p.mowedHeightM);
    }
    b.add({x, y, soil(x, y) + h}, !sward);
  }

  PastureScene scene;
  Eigen::Vector3d shift;
  scene.map = b.finish(scene.isGround, shift);
  scene.week = p.week;
  scene.meanHeightM = heights.empty() ? 0 : sum / heights.size();
  scene.p99HeightM = heights.empty() ? 0 : synth::percentile(heights, 99.0);
  scene.groundPlane = synth::planeInMapFrame({-gx, -gy, 1.0}, 0.0, shift);
  const Eigen::Vector2d o = p.common.origin.head<2>();
  scene.region = {o + Eigen::Vector2d(P, P), o + Eigen::Vector2d(P + side, P), o + Eigen::Vector2d(P + side, P + side),
                  o + Eigen::Vector2d(P, P + side)};
  progress.check(1.0, "synthetic scene ready");
  return scene;
}

}  // namespace cc
