// A generated airborne-lidar tile with a known terrain, for ground-model tests that must not depend on the real
// files the model was developed on: rolling random terrain (a tilt plus random waves, slopes up to about 0.45),
// buildings with flat or gabled roofs, trees (crowns hit first, some pulses reaching the ground through them),
// shrubs, cars and low outliers left out (ALS deliveries have them classed). Every point knows the terrain
// height under it from the generator, never from the code under test.
#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "cropcloud/map.h"

namespace cc::test {

struct AlsSceneParams {
  double sizeM = 160;           // square tile side
  double pointsPerM2 = 4;       // pulses per square metre (first returns)
  double noiseM = 0.04;         // vertical noise of every return
  int buildings = 10;           // houses 8-20 m long, 3-9 m tall; every third a hall 20-60 m long, 4-12 m tall
  int trees = 120;              // crowns 2-6 m in radius, 6-25 m tall
  int shrubs = 60;              // 0.4-2 m tall, 1-3 m in radius
  int cars = 25;                // 4.5 x 1.8 x 1.5 m boxes
  double reliefM = 5;           // amplitude scale of the terrain's waves: 5 gives slopes of 0.15-0.4, 10 up to 1
  uint64_t seed = 1;
};

struct AlsScene {
  Map map;
  std::vector<uint8_t> isGround;  // the return came from the terrain
  std::vector<float> terrainZ;    // generator terrain height under each point
};

class AlsTerrain {
 public:
  AlsTerrain(std::mt19937_64& rng, double size, double relief) {
    std::uniform_real_distribution<double> u(0, 1);
    tiltX_ = 0.1 * (u(rng) - 0.5), tiltY_ = 0.1 * (u(rng) - 0.5);
    for (int k = 0; k < 6; ++k) {
      Wave w;
      const double a = 2 * M_PI * u(rng), len = size * (0.25 + 0.75 * u(rng));
      w.kx = 2 * M_PI / len * std::cos(a), w.ky = 2 * M_PI / len * std::sin(a);
      w.amp = relief * (0.3 + 0.7 * u(rng)) / (k + 1);
      w.phase = 2 * M_PI * u(rng);
      waves_.push_back(w);
    }
  }
  double z(double x, double y) const {
    double v = tiltX_ * x + tiltY_ * y;
    for (const Wave& w : waves_) v += w.amp * std::sin(w.kx * x + w.ky * y + w.phase);
    return v;
  }

 private:
  struct Wave { double kx, ky, amp, phase; };
  double tiltX_ = 0, tiltY_ = 0;
  std::vector<Wave> waves_;
};

inline AlsScene makeAlsScene(const AlsSceneParams& p) {
  std::mt19937_64 rng(p.seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> noise(0, p.noiseM);
  const AlsTerrain terrain(rng, p.sizeM, p.reliefM);

  struct Box { double cx, cy, c, s, hx, hy, base, h; bool gable; };  // oriented footprint, roof above base
  std::vector<Box> boxes;
  // Footprints do not overlap and keep a street of 4 m between them (a rejected placement is redrawn).
  auto place = [&](double hx, double hy, double h, bool gable) {
    for (int attempt = 0; attempt < 50; ++attempt) {
      Box b{p.sizeM * u(rng), p.sizeM * u(rng), 0, 0, hx, hy, -1e9, h, gable};
      const double a = M_PI * u(rng);
      b.c = std::cos(a), b.s = std::sin(a);
      bool clear = true;
      for (const Box& o : boxes)
        clear = clear && std::hypot(b.cx - o.cx, b.cy - o.cy) > std::hypot(b.hx, b.hy) + std::hypot(o.hx, o.hy) + 4;
      if (!clear) continue;
      for (int i = -2; i <= 2; ++i)  // the roof stands on the highest terrain under the footprint
        for (int j = -2; j <= 2; ++j)
          b.base = std::max(b.base, terrain.z(b.cx + b.c * hx * i / 2 - b.s * hy * j / 2,
                                              b.cy + b.s * hx * i / 2 + b.c * hy * j / 2));
      boxes.push_back(b);
      return;
    }
  };
  // A third of the buildings are halls 20-60 m long, the others houses 8-20 m.
  for (int k = 0; k < p.buildings; ++k) {
    const bool hall = k % 3 == 0;
    const double len = hall ? 20 + 40 * u(rng) : 8 + 12 * u(rng), wid = len * (0.4 + 0.6 * u(rng));
    place(len / 2, wid / 2, hall ? 4 + 8 * u(rng) : 3 + 6 * u(rng), !hall && u(rng) < 0.6);
  }
  for (int k = 0; k < p.cars; ++k) place(2.25, 0.9, 1.5, false);
  struct Crown { double x, y, r, top, base; };  // heights above the terrain under each pulse
  std::vector<Crown> trees, shrubs;
  for (int k = 0; k < p.trees; ++k) {
    const double h = 6 + 19 * u(rng);
    trees.push_back({p.sizeM * u(rng), p.sizeM * u(rng), 2 + 4 * u(rng), h, h * (0.2 + 0.3 * u(rng))});
  }
  for (int k = 0; k < p.shrubs; ++k)
    shrubs.push_back({p.sizeM * u(rng), p.sizeM * u(rng), 1 + 2 * u(rng), 0.4 + 1.6 * u(rng), 0.0});

  AlsScene s;
  auto emit = [&](double x, double y, double z, bool ground) {
    s.map.points.emplace_back(float(x), float(y), float(z + noise(rng)));
    s.isGround.push_back(ground);
    s.terrainZ.push_back(float(terrain.z(x, y)));
  };
  const size_t pulses = size_t(p.pointsPerM2 * p.sizeM * p.sizeM);
  for (size_t k = 0; k < pulses; ++k) {
    const double x = p.sizeM * u(rng), y = p.sizeM * u(rng), ground = terrain.z(x, y);
    // Roofs: no return from under them.
    double roof = -1e9;
    for (const Box& b : boxes) {
      const double lx = b.c * (x - b.cx) + b.s * (y - b.cy), ly = -b.s * (x - b.cx) + b.c * (y - b.cy);
      if (std::abs(lx) > b.hx || std::abs(ly) > b.hy) continue;
      roof = std::max(roof, b.base + b.h - (b.gable ? 0.5 * b.h * std::abs(ly) / b.hy : 0.0));
    }
    if (roof > -1e9) {
      emit(x, y, roof, false);
      continue;
    }
    // Vegetation: the highest crown over the pulse gives the first return; a share goes on to the ground.
    double top = -1e9, base = 0;
    bool tree = false;
    for (const Crown& c : trees) {
      const double d2 = ((x - c.x) * (x - c.x) + (y - c.y) * (y - c.y)) / (c.r * c.r);
      if (d2 >= 1) continue;
      const double zt = c.base + (c.top - c.base) * std::sqrt(1 - d2);
      if (zt > top) top = zt, base = c.base, tree = true;
    }
    for (const Crown& c : shrubs) {
      const double d2 = ((x - c.x) * (x - c.x) + (y - c.y) * (y - c.y)) / (c.r * c.r);
      if (d2 >= 1) continue;
      const double zt = c.base + (c.top - c.base) * std::sqrt(1 - d2);
      if (zt > top) top = zt, base = c.base, tree = false;
    }
    if (top > -1e9) {
      emit(x, y, ground + top, false);
      if (tree && u(rng) < 0.5) emit(x, y, ground + base + (top - base) * u(rng), false);  // an inner return
      if (u(rng) < (tree ? 0.35 : 0.2)) emit(x, y, ground, true);                 // through to the ground
      continue;
    }
    emit(x, y, ground, true);
  }
  return s;
}

// Recall of the generated ground and specificity of points more than aboveM over the terrain.
struct AlsScore {
  double recall = 0, specificity = 0;
};
inline AlsScore scoreAls(const AlsScene& s, const std::vector<uint8_t>& isGround, double aboveM = 1.0) {
  size_t g = 0, hit = 0, high = 0, kept = 0;
  for (size_t i = 0; i < s.map.size(); ++i) {
    if (s.isGround[i]) {
      ++g, hit += isGround[i] != 0;
    } else if (s.map.points[i].z() - s.terrainZ[i] > aboveM) {
      ++high, kept += isGround[i] == 0;
    }
  }
  return {g ? double(hit) / g : 0.0, high ? double(kept) / high : 0.0};
}

}  // namespace cc::test
