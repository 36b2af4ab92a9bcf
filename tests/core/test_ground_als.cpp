// The local ground model on generated airborne tiles whose terrain the generator knows (als_scene.h): rolling
// terrain with houses, halls, cars, trees and shrubs at several densities, a steep variant and a forest, on
// seeds the model was never run on while it was developed. Issue 14's bar for real ALS holds here too: recall of
// the ground >= 0.95, specificity of points more than 1 m above the terrain >= 0.99.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "core/als_scene.h"
#include "cropcloud/ground.h"
#include "cropcloud/threads.h"

namespace cc {
namespace {

double medianOf(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// |DTM - terrain| at the generated ground points.
std::vector<double> dtmErrors(const test::AlsScene& s, const GroundModel& g) {
  std::vector<double> e;
  for (size_t i = 0; i < s.map.size(); ++i)
    if (s.isGround[i]) e.push_back(std::abs(g.groundZAt(s.map.points[i].x(), s.map.points[i].y()) - s.terrainZ[i]));
  return e;
}

TEST(GroundAls, GeneratedTilesMeetTheRealFilesBar) {
  struct Case {
    std::string name;
    test::AlsSceneParams p;
  };
  std::vector<Case> cases;
  for (uint64_t seed : {21, 22}) {
    test::AlsSceneParams p;
    p.seed = seed;
    cases.push_back({"rolling town", p});
    test::AlsSceneParams q = p;
    q.sizeM = 100, q.pointsPerM2 = 12, q.buildings = 6, q.trees = 50;
    cases.push_back({"dense", q});
    q = p, q.sizeM = 240, q.pointsPerM2 = 1, q.buildings = 20, q.trees = 250;
    cases.push_back({"sparse", q});
    q = p, q.reliefM = 10, q.buildings = 6;
    cases.push_back({"steep", q});
    q = p, q.buildings = 0, q.cars = 0, q.trees = 500, q.shrubs = 200;
    cases.push_back({"forest", q});
  }
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name + " seed " + std::to_string(c.p.seed));
    const test::AlsScene s = test::makeAlsScene(c.p);
    const GroundModel g = fitLocalGround(s.map, allIndices(s.map));
    const test::AlsScore sc = test::scoreAls(s, g.isGround);
    EXPECT_GE(sc.recall, 0.95) << "specificity " << sc.specificity;
    EXPECT_GE(sc.specificity, 0.99) << "recall " << sc.recall;
    // Heights above this DTM are right to a few noise sigmas (4 cm) almost everywhere.
    std::vector<double> e = dtmErrors(s, g);
    EXPECT_LT(medianOf(e), 0.05);
    std::nth_element(e.begin(), e.begin() + e.size() * 95 / 100, e.end());
    EXPECT_LT(e[e.size() * 95 / 100], 0.2);
  }
}

TEST(GroundAls, SameLabelsInFeetAsInMetres) {
  test::AlsSceneParams p;
  p.seed = 23;
  const test::AlsScene s = test::makeAlsScene(p);
  Map feet = s.map;
  for (auto& q : feet.points) q *= 3.2808f;
  const GroundModel gm = fitLocalGround(s.map, allIndices(s.map)), gf = fitLocalGround(feet, allIndices(feet));
  size_t same = 0;
  for (size_t i = 0; i < s.map.size(); ++i) same += gm.isGround[i] == gf.isGround[i];
  EXPECT_GT(same, 0.995 * s.map.size());
}

// The raised-plateau step and the refits give the same grid and labels on 1, 2 and 3 threads, bit for bit. A
// 0.25 m cell makes 480 x 480 nodes: enough rows for several parts in every parallel pass.
TEST(GroundAls, SameResultOnAnyThreadCount) {
  test::AlsSceneParams p;
  p.seed = 24, p.sizeM = 120;
  const test::AlsScene s = test::makeAlsScene(p);
  LocalGroundParams lp;
  lp.cellM = 0.25;
  std::vector<GroundModel> runs;
  for (unsigned threads : {1u, 2u, 3u}) {
    setMaxThreads(threads);
    runs.push_back(fitLocalGround(s.map, allIndices(s.map), lp));
  }
  setMaxThreads(0);
  for (size_t k = 1; k < runs.size(); ++k) {
    EXPECT_EQ(runs[k].gridZ, runs[0].gridZ) << "threads " << k + 1;
    EXPECT_EQ(runs[k].isGround, runs[0].isGround) << "threads " << k + 1;
    EXPECT_EQ(runs[k].residualRms, runs[0].residualRms) << "threads " << k + 1;
  }
}

// A hand-made tile on a tilted plane at 2 pulses per m2 (cells of about 1.4 m, so the largest opening window is
// about 34 m): a 90 x 60 m hall 6 m tall (a flat roof no window fits around), and a ring building 50 m across,
// 8 m tall, round a 24 m courtyard (lower than everything around it: ground).
struct HallTile {
  Map map;
  std::vector<uint8_t> roof, courtyard;
};

HallTile hallTile() {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> noise(0, 0.04);
  HallTile t;
  for (int k = 0; k < 80000; ++k) {
    const double x = 200 * u(rng), y = 200 * u(rng), ground = 0.03 * x - 0.02 * y;
    const bool hall = std::abs(x - 60) < 45 && std::abs(y - 60) < 30;
    const double rx = std::abs(x - 140), ry = std::abs(y - 140);
    const bool ring = std::max(rx, ry) < 25 && std::max(rx, ry) >= 12, yard = std::max(rx, ry) < 12;
    t.map.points.emplace_back(float(x), float(y), float(ground + (hall ? 6 : ring ? 8 : 0) + noise(rng)));
    t.roof.push_back(hall || ring);
    t.courtyard.push_back(yard);
  }
  return t;
}

TEST(GroundAls, RoofsWiderThanAnyWindowAreNotGroundButTheCourtyardIs) {
  const HallTile t = hallTile();
  const GroundModel g = fitLocalGround(t.map, allIndices(t.map));
  ASSERT_LT(g.cellM * 24, 60) << "the hall must be wider than the largest window for this test to mean anything";
  size_t roofs = 0, roofGround = 0, yard = 0, yardGround = 0, open = 0, openGround = 0;
  for (size_t i = 0; i < t.map.size(); ++i) {
    if (t.roof[i]) ++roofs, roofGround += g.isGround[i];
    else if (t.courtyard[i]) ++yard, yardGround += g.isGround[i];
    else ++open, openGround += g.isGround[i];
  }
  EXPECT_LT(roofGround, 0.005 * roofs);
  EXPECT_GT(yardGround, 0.95 * yard);
  EXPECT_GT(openGround, 0.98 * open);
  // Under the hall's middle the DTM is bridged from around it (push-pull filling flattens a 60 m gap a little),
  // not carried over the roof 6 m up.
  EXPECT_NEAR(g.groundZAt(60, 60), 0.03 * 60 - 0.02 * 60, 0.5);

  // The opening alone cannot remove the hall: without the raised-plateau step its roof is terrain.
  LocalGroundParams p;
  p.raisedPlateaus = false;
  const GroundModel opened = fitLocalGround(t.map, allIndices(t.map), p);
  size_t hallGround = 0, hall = 0;
  for (size_t i = 0; i < t.map.size(); ++i)
    if (t.roof[i] && t.map.points[i].x() < 110) ++hall, hallGround += opened.isGround[i];
  EXPECT_GT(hallGround, 0.5 * hall);
}

// Bare raised beds (1.2 m wide with 0.1 m shoulders, 0.25 m tall, 0.5 m furrows; 5000 points per m2, 5 mm noise)
// have the shape of flat roofs at another scale. They cover most of the scan, so the raised level is the terrain:
// the bed tops stay ground.
TEST(GroundAls, BareRaisedBedsCoveringTheScanStayGround) {
  std::mt19937_64 rng(33);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> noise(0, 0.005);
  Map m;
  std::vector<uint8_t> top;
  for (int k = 0; k < 400000; ++k) {
    const double x = 10 * u(rng), y = 8 * u(rng), q = std::fmod(x, 1.7) - 0.5;  // q < 0: furrow
    const double h = q < 0 ? 0 : 0.25 * std::min(1.0, std::min(q, 1.2 - q) / 0.1);
    m.points.emplace_back(float(x), float(y), float(h + noise(rng)));
    top.push_back(q >= 0.1 && q <= 1.1);
  }
  const GroundModel g = fitLocalGround(m, allIndices(m));
  size_t n = 0, hit = 0;
  for (size_t i = 0; i < m.size(); ++i)
    if (top[i]) ++n, hit += g.isGround[i];
  EXPECT_GT(hit, 0.95 * n);
}

// A V-shaped ditch 5 m wide and 0.8 m deep (sides of slope 0.32, gentler than maxSlope) across a flat field at 4
// pulses per m2 (1 m cells): the node planes through 3 x 3 cells smooth it and stay above its floor, yet the
// floor is ground (a band symmetric about the DTM called 1-20 % of it ground).
TEST(GroundAls, DitchFloorIsGround) {
  std::mt19937_64 rng(32);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> noise(0, 0.03);
  Map m;
  std::vector<uint8_t> floor;
  for (int k = 0; k < 40000; ++k) {
    const double x = 100 * u(rng), y = 100 * u(rng), d = std::abs(x - 50);
    m.points.emplace_back(float(x), float(y), float(-std::max(0.0, 0.8 * (1 - d / 2.5)) + noise(rng)));
    floor.push_back(d < 0.6);
  }
  const GroundModel g = fitLocalGround(m, allIndices(m));
  size_t n = 0, hit = 0, all = 0;
  for (size_t i = 0; i < m.size(); ++i) {
    all += g.isGround[i];
    if (floor[i]) ++n, hit += g.isGround[i];
  }
  EXPECT_GT(hit, 0.95 * n);
  EXPECT_GT(all, 0.98 * m.size());
}

}  // namespace
}  // namespace cc
