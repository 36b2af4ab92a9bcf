// wheat-plots: a Kentland-like wheat trial as a UAV VLP-16 map sees it (seed 000, sections 3.3-3.4 and 4.2).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cropcloud/error.h"
#include "cropcloud/synth.h"
#include "synth/synth_util.h"

namespace cc {

namespace {

void validate(const WheatPlotsParams& p) {
  synth::validateCommon(p.common);
  synth::requireCount(p.rows, 1, 1000, "--rows");
  synth::requireCount(p.cols, 1, 1000, "--cols");
  synth::requirePositive(p.plotLengthM, "plotLengthM");
  synth::requirePositive(p.plotWidthM, "plotWidthM");
  synth::requirePositive(p.minHeightM, "minHeightM");
  if (!(p.gapLengthM >= 0) || !(p.gapWidthM >= 0) || !(p.marginM >= 0))
    throwUsage("gaps", "gaps and margin must be zero or positive");
  if (!(p.maxHeightM >= p.minHeightM)) throwUsage("maxHeightM", "must be at least minHeightM");
  if (!std::isfinite(p.angleDeg) || std::abs(p.angleDeg) > 360) throwUsage("--angle", "must be within +-360 degrees");
  if (!(p.groundFraction >= 0 && p.groundFraction < 1)) throwUsage("groundFraction", "must be in [0, 1)");
  if (!std::isfinite(p.slopeX) || !std::isfinite(p.slopeY) || std::abs(p.slopeX) > 1 || std::abs(p.slopeY) > 1)
    throwUsage("slope", "ground slopes must be finite and below 1");
}

struct PlotGeom {
  double u0, v0, heightM;
  std::vector<float> heights;  // noiseless canopy heights above ground
  std::vector<float> noisyHeights;
};

}  // namespace

WheatPlotsScene makeWheatPlots(const WheatPlotsParams& p, Progress& progress) {
  validate(p);
  const size_t n = synth::targetPoints(p.common, 400'000);
  synth::SceneBuilder b(p.common, n);
  synth::Rng& rng = b.rng();

  const double th = p.angleDeg * M_PI / 180.0, c = std::cos(th), s = std::sin(th);
  const double colPitch = p.plotLengthM + p.gapLengthM, rowPitch = p.plotWidthM + p.gapWidthM;
  const double fieldU = p.cols * colPitch - p.gapLengthM + 2 * p.marginM;
  const double fieldV = p.rows * rowPitch - p.gapWidthM + 2 * p.marginM;
  auto toXY = [&](double u, double v) { return Eigen::Vector2d(u * c - v * s, u * s + v * c); };
  auto groundZ = [&](const Eigen::Vector2d& xy) { return p.slopeX * xy.x() + p.slopeY * xy.y(); };

  const int nPlots = p.rows * p.cols;
  std::vector<PlotGeom> plots(nPlots);
  for (int r = 0; r < p.rows; ++r)
    for (int col = 0; col < p.cols; ++col) {
      PlotGeom& g = plots[r * p.cols + col];
      g.u0 = p.marginM + col * colPitch;
      g.v0 = p.marginM + r * rowPitch;
      g.heightM = rng.uniform(p.minHeightM, p.maxHeightM);
    }

  // Wheat is drilled in rows ~0.2 m apart across the plot; deep returns come from near those rows.
  const int drillRows = std::max(1, static_cast<int>(std::lround(p.plotWidthM / 0.2)));
  const double drillPitch = p.plotWidthM / drillRows;
  const size_t nGround = static_cast<size_t>(std::llround(n * p.groundFraction));
  const size_t nCanopy = n - nGround;
  const double noise = p.common.noiseM;
  for (size_t i = 0; i < nCanopy; ++i) {
    synth::tick(progress, i, n, "generating canopy");
    PlotGeom& g = plots[rng.below(nPlots)];
    const double u = g.u0 + rng.uniform() * p.plotLengthM;
    double v, h;
    if (rng.chance(0.75)) {
      // The ear layer: each tiller's top scatters ~2 cm around the plot's canopy top, returns come from its
      // upper ~5 cm (exponential depth).
      v = g.v0 + rng.uniform() * p.plotWidthM;
      h = g.heightM + rng.gauss(0.02) - rng.exponential(0.05);
    } else {
      // Returns that slipped between the ears down the stems and leaves.
      v = g.v0 + (static_cast<double>(rng.below(drillRows)) + 0.5) * drillPitch + rng.gauss(0.03);
      h = g.heightM * rng.uniform(0.03, 0.9);
    }
    v = std::clamp(v, g.v0, g.v0 + p.plotWidthM);
    h = std::max(h, 0.02);
    const Eigen::Vector2d xy = toXY(u, v);
    const double z = groundZ(xy) + h;
    const double zNoisy = z + rng.gauss(noise);
    g.heights.push_back(static_cast<float>(h));
    g.noisyHeights.push_back(static_cast<float>(h + (zNoisy - z)));
    b.addExact({xy.x() + rng.gauss(0.3 * noise), xy.y() + rng.gauss(0.3 * noise), zNoisy}, false);
  }

  // Ground returns everywhere, fewer under the canopy (it hides most of the soil).
  auto insidePlot = [&](double u, double v) {
    const double cu = (u - p.marginM) / colPitch, cv = (v - p.marginM) / rowPitch;
    if (cu < 0 || cv < 0 || cu >= p.cols || cv >= p.rows) return false;
    return (cu - std::floor(cu)) * colPitch < p.plotLengthM && (cv - std::floor(cv)) * rowPitch < p.plotWidthM;
  };
  for (size_t i = 0; i < nGround;) {
    const double u = rng.uniform() * fieldU, v = rng.uniform() * fieldV;
    if (insidePlot(u, v) && !rng.chance(0.35)) continue;
    synth::tick(progress, nCanopy + i, n, "generating ground");
    const Eigen::Vector2d xy = toXY(u, v);
    b.add({xy.x(), xy.y(), groundZ(xy)}, true);
    ++i;
  }

  WheatPlotsScene scene;
  Eigen::Vector3d shift;
  scene.map = b.finish(scene.isGround, shift);
  scene.angleDeg = p.angleDeg;
  scene.rowPitchM = rowPitch;
  scene.colPitchM = colPitch;
  scene.groundPlane = synth::planeInMapFrame({-p.slopeX, -p.slopeY, 1.0}, 0.0, shift);
  const Eigen::Vector2d o = p.common.origin.head<2>();
  for (int r = 0; r < p.rows; ++r)
    for (int col = 0; col < p.cols; ++col) {
      PlotGeom& g = plots[r * p.cols + col];
      PlotTruth t;
      char id[32];
      std::snprintf(id, sizeof id, "R%02dC%02d", r + 1, col + 1);
      t.id = id;
      t.row = r + 1;
      t.col = col + 1;
      t.corners = {o + toXY(g.u0, g.v0), o + toXY(g.u0 + p.plotLengthM, g.v0),
                   o + toXY(g.u0 + p.plotLengthM, g.v0 + p.plotWidthM), o + toXY(g.u0, g.v0 + p.plotWidthM)};
      t.centre = o + toXY(g.u0 + 0.5 * p.plotLengthM, g.v0 + 0.5 * p.plotWidthM);
      t.heightM = g.heightM;
      t.p99HeightM = synth::percentile(g.heights, 99.0);
      t.p99PointsHeightM = synth::percentile(g.noisyHeights, 99.0);
      t.canopyPoints = g.heights.size();
      scene.plots.push_back(std::move(t));
    }
  progress.check(1.0, "synthetic scene ready");
  return scene;
}

}  // namespace cc
