// Small generated scenes with known ground for the ground-model tests: a ridged cabbage-like strip (seed 003)
// and a hilly field with bushes. Truth labels come from the generator, never from the code under test.
#pragma once
#include <cmath>
#include <random>
#include <vector>

#include "cropcloud/map.h"

namespace cc::test {

struct LabelledScene {
  Map map;
  std::vector<uint8_t> isGround;
};

inline double ridgeZ(double, double y, double crest) { return 0.5 * crest * (1 + std::cos(2 * M_PI * y / 0.75)); }

// A 3 x 3 m strip: 4 ridges 0.75 m apart (crest crestM above the furrow), cabbages every 0.4 m on the crests
// (dome radius 0.1-0.14 m, 0.08-0.2 m tall), soil and plants sampled at about 4000 points per m2, 5 mm noise.
inline LabelledScene ridgedStrip(double crestM = 0.08, uint64_t seed = 11) {
  LabelledScene s;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> noise(0, 0.005);
  struct Plant { double x, y, r, h; };
  std::vector<Plant> plants;
  for (int row = 0; row < 4; ++row)
    for (double x = 0.2; x < 3; x += 0.4) plants.push_back({x + 0.03 * (u(rng) - 0.5), row * 0.75, 0.1 + 0.04 * u(rng), 0.08 + 0.12 * u(rng)});
  for (int k = 0; k < 36000; ++k) {
    const double x = 3 * u(rng), y = 3 * u(rng) - 0.375;
    double top = 0;
    for (const auto& p : plants) {
      const double d2 = (x - p.x) * (x - p.x) + (y - p.y) * (y - p.y);
      if (d2 < p.r * p.r) top = std::max(top, p.h * std::sqrt(1 - d2 / (p.r * p.r)));
    }
    const bool plant = top > 0.01;  // the dome's rim is indistinguishable from the soil
    s.map.points.emplace_back(float(x), float(y), float(ridgeZ(x, y, crestM) + top + noise(rng)));
    s.isGround.push_back(!plant);
  }
  return s;
}

inline double hillZ(double x, double y) { return 3 * std::sin(x / 9.0) + 2 * std::cos(y / 7.0) + 0.15 * x; }

// A 60 x 60 m hilly field (slopes to ~0.5) with 40 bushes 2-5 m wide, 1-3 m tall; 3 points per m2, 3 cm noise.
inline LabelledScene hillyField(uint64_t seed = 5) {
  LabelledScene s;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> noise(0, 0.03);
  struct Bush { double x, y, r, h; };
  std::vector<Bush> bushes;
  for (int b = 0; b < 40; ++b) bushes.push_back({60 * u(rng), 60 * u(rng), 1 + 1.5 * u(rng), 1 + 2 * u(rng)});
  for (int k = 0; k < 10800; ++k) {
    const double x = 60 * u(rng), y = 60 * u(rng);
    double top = 0;
    for (const auto& b : bushes) {
      const double d2 = (x - b.x) * (x - b.x) + (y - b.y) * (y - b.y);
      if (d2 < b.r * b.r) top = std::max(top, b.h * std::sqrt(1 - d2 / (b.r * b.r)));
    }
    // Some pulses reach the ground under a bush (as lidar does through foliage).
    const bool hit = top > 0 && u(rng) < 0.8;
    s.map.points.emplace_back(float(x), float(y), float(hillZ(x, y) + (hit ? top * (0.5 + 0.5 * u(rng)) : 0) + noise(rng)));
    s.isGround.push_back(!hit);
  }
  return s;
}

// A segmented potted maize plant as phenotyping platforms export it: the soil removed, a stem standing at z = 0 and
// 4-6 leaves rising from it at 30-70 degrees then drooping, sampled about every millimetre on the surfaces a scanner
// sees (0.5 mm noise). heightM: the highest noiseless point above the stem base (the truth a z-ref at 0 must give).
struct SegmentedPlant {
  Map map;
  double heightM = 0;
};
inline SegmentedPlant segmentedMaizePlant(uint64_t seed = 3, double scale = 1.0) {
  SegmentedPlant s;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> noise(0, 0.0005);
  auto add = [&](double x, double y, double z) {
    s.heightM = std::max(s.heightM, z);
    s.map.points.emplace_back(float(scale * (x + noise(rng))), float(scale * (y + noise(rng))),
                              float(scale * (z + noise(rng))));
  };
  const double stemH = 0.12 + 0.08 * u(rng), stemR = 0.006 + 0.004 * u(rng);
  for (int k = 0; k < 6000; ++k) {
    const double a = 2 * M_PI * u(rng), z = stemH * u(rng);
    add(stemR * std::cos(a), stemR * std::sin(a), z);
  }
  const int leaves = 4 + int(3 * u(rng));
  for (int l = 0; l < leaves; ++l) {
    const double z0 = stemH * (0.25 + 0.75 * u(rng)), az = 2 * M_PI * u(rng), rise = (30 + 40 * u(rng)) * M_PI / 180;
    const double len = 0.12 + 0.15 * u(rng), width = 0.015 + 0.015 * u(rng), droop = 1.5 + 2 * u(rng);
    const int n = int(len * width * 0.64 / 1e-6);  // ~1 point per mm^2
    for (int k = 0; k < n; ++k) {
      const double t = len * u(rng), across = (u(rng) - 0.5) * width * std::sin(M_PI * std::max(t, 0.01) / len);
      // Along the leaf the angle falls from `rise` by droop x (t / len)^2 radians: the tip bends down.
      const double phi = rise - droop * (t / len) * (t / len) * 0.5;
      const double r = t * std::cos(0.5 * (rise + phi)), z = z0 + t * std::sin(0.5 * (rise + phi));
      add(r * std::cos(az) - across * std::sin(az), r * std::sin(az) + across * std::cos(az), std::max(z, 0.0));
    }
  }
  s.heightM *= scale;
  return s;
}

}  // namespace cc::test
