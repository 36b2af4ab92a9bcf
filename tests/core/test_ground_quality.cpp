// Ground sanity (issue 14): every model reports tilt, ground share, residual and soil footprint; a fitted ground that
// cannot be the soil under the plants (scans without soil, a plane up a wall, every point taken as ground) is
// refused, the soil of every generated field is accepted, and a z-ref gives a soil-free scan its true height. Truth
// comes from the generators (their soil labels, the plant's highest noiseless point), never from the code under test.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/ground_scenes.h"
#include "core/test_util.h"
#include "cropcloud/error.h"
#include "cropcloud/ground_quality.h"
#include "cropcloud/io.h"
#include "cropcloud/synth.h"

namespace cc {
namespace {

// The map without its generated soil (classification 2): what a platform exports after segmenting the plants.
Map withoutSoil(const Map& m) {
  Indices keep;
  for (uint32_t i = 0; i < m.size(); ++i)
    if (m.classification[i] != 2) keep.push_back(i);
  return m.subset(keep);
}

std::vector<std::pair<std::string, Map>> fields(uint64_t seed) {
  std::vector<std::pair<std::string, Map>> out;
  WheatPlotsParams w;
  w.common.seed = seed, w.common.points = 150000, w.rows = 4, w.cols = 5;
  out.emplace_back("wheat-plots", makeWheatPlots(w).map);
  OrchardParams o;
  o.common.seed = seed, o.common.points = 100000;
  out.emplace_back("orchard", makeOrchard(o).map);
  LettucePotsParams l;
  l.common.seed = seed, l.common.points = 100000;
  out.emplace_back("lettuce-pots", makeLettucePots(l).map);
  PastureParams p;
  p.common.seed = seed, p.common.points = 100000;
  out.emplace_back("pasture", makePasture(p).map);
  CabbageStripParams c;
  c.common.seed = seed, c.common.points = 120000;
  out.emplace_back("cabbage-strip", makeCabbageStrip(c).map);
  MaizeRowsParams mr;
  mr.common.seed = seed;
  out.emplace_back("maize-rows", makeMaizeRows(mr).map);
  return out;
}

TEST(GroundQuality, TheSoilOfEveryGeneratedFieldIsAccepted) {
  for (uint64_t seed : {17u, 29u})
    for (const auto& [name, map] : fields(seed))
      for (const char* method : {"auto", "local", "ransac-plane"}) {
        const GroundModel g = fitGroundByName(map, allIndices(map), method);
        const GroundQuality q = assessGround(map, allIndices(map), g);
        EXPECT_TRUE(q.problem.empty()) << name << " seed " << seed << " " << method << ": " << q.problem;
        EXPECT_LT(q.tiltDeg, 3) << name << " " << method;  // the generators tilt their fields by at most 1.5 deg
        EXPECT_GT(q.footprintShare, 0.8) << name << " " << method;
        EXPECT_LT(q.lowestSurfaceSteepShare, 0.05) << name << " " << method;
      }
}

TEST(GroundQuality, ScansWithoutSoilAreRefusedWhateverTheModel) {
  std::vector<std::pair<std::string, Map>> scans;
  for (uint64_t seed : {5u, 8u}) {
    OrchardParams o;
    o.common.seed = seed, o.common.points = 100000;
    scans.emplace_back("orchard without soil", withoutSoil(makeOrchard(o).map));
    LettucePotsParams l;
    l.common.seed = seed, l.common.points = 100000;
    scans.emplace_back("pots without their floor", withoutSoil(makeLettucePots(l).map));
  }
  for (uint64_t seed : {1u, 2u, 3u, 4u})
    scans.emplace_back("segmented maize plant", test::segmentedMaizePlant(seed).map);
  for (const auto& [name, map] : scans)
    for (const char* method : {"auto", "local", "ransac-plane", "weighted-sum"}) {
      const Indices all = allIndices(map);
      const GroundModel g = fitGroundByName(map, all, method);
      const GroundQuality q = assessGround(map, all, g);
      EXPECT_FALSE(q.problem.empty()) << name << " " << method << " accepted: tilt " << q.tiltDeg << ", share "
                                      << q.groundShare << ", lowest surface steep " << q.lowestSurfaceSteepShare;
      try {
        fitSoilGround(map, all, method, "plant heights");
        ADD_FAILURE() << name << " " << method << ": fitSoilGround did not refuse";
      } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Processing);
        EXPECT_NE(std::string(e.what()).find("plant heights"), std::string::npos) << e.what();
        EXPECT_NE(e.hint().find("--zref"), std::string::npos) << e.hint();
      }
    }
}

// Segmented maize plants of many seeds (not chosen for the rule; drooping leaf tips lie flat on the floor at z = 0, so
// some lowest points are level) in metres and in millimetres: every ground model either is refused or gives the
// plant its true height (the generator's highest noiseless point above the stem base at 0) within 3 %.
TEST(GroundQuality, ASegmentedPlantOfAnySeedIsRefusedOrMeasuredRight) {
  auto check = [](uint64_t seed, double scale, const char* method) {
    const test::SegmentedPlant plant = test::segmentedMaizePlant(seed, scale);
    const Indices all = allIndices(plant.map);
    const GroundModel g = fitGroundByName(plant.map, all, method);
    const GroundQuality q = assessGround(plant.map, all, g);
    if (!q.problem.empty()) return;
    double top = -INFINITY;
    for (const auto& p : plant.map.points) top = std::max(top, g.heightOf(p));
    EXPECT_NEAR(top, plant.heightM, 0.03 * plant.heightM)
        << "seed " << seed << " scale " << scale << " " << method << " accepted: tilt " << q.tiltDeg
        << ", outline empty " << q.outlineEmptyShare << ", lowest surface steep " << q.lowestSurfaceSteepShare;
  };
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    for (const char* method : {"auto", "local", "ransac-plane"}) check(seed, 1.0, method);
    if (seed % 4 == 0) check(seed, 1.0, "weighted-sum");
    if (seed % 4 == 1) check(seed, 1000.0, "auto");  // the same plant in millimetres
  }
}

// The outline's empty share against a hand count: a 10 x 10 square of evenly spread points with an empty 6 x 6
// square in its middle is empty over 36 % of its outline, and the same square full over none.
TEST(GroundQuality, TheOutlineEmptyShareIsTheHoleInTheScan) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0, 10);
  std::vector<Eigen::Vector3d> full, holed;
  for (int k = 0; k < 200000; ++k) {
    // Every fifth point on a canopy half a metre up, so that the plane's verdict reaches the outline check.
    const double x = u(rng), y = u(rng), z = 0.01 * std::sin(x) + (k % 5 == 0 ? 0.5 : 0.0);
    full.emplace_back(x, y, z);
    if (!(x > 2 && x < 8 && y > 2 && y < 8)) holed.emplace_back(x, y, z);
  }
  const Map f = mapFromOriginal(full), h = mapFromOriginal(holed);
  const GroundModel gf = fitGroundByName(f, allIndices(f), "ransac-plane");
  const GroundModel gh = fitGroundByName(h, allIndices(h), "ransac-plane");
  EXPECT_LT(assessGround(f, allIndices(f), gf).outlineEmptyShare, 0.01);
  const GroundQuality q = assessGround(h, allIndices(h), gh);
  // The cells cut by the hole's edges hold points: the count is a little under 36 %.
  EXPECT_NEAR(q.outlineEmptyShare, 0.36, 0.04);
  // The soil around the hole is flat (a pond, a scanner's shadows): soil, not refused.
  EXPECT_EQ(q.problem, "");
  // Its density falling 100-fold across the square (a terrestrial scanner at one corner): the same share.
  std::vector<Eigen::Vector3d> falling;
  for (const Eigen::Vector3d& p : holed)
    if (std::uniform_real_distribution<double>(0, 1)(rng) < 1 / (1 + 0.99 * p.squaredNorm())) falling.push_back(p);
  const Map fm = mapFromOriginal(falling);
  const GroundModel gm = fitGroundByName(fm, allIndices(fm), "ransac-plane");
  EXPECT_NEAR(assessGround(fm, allIndices(fm), gm).outlineEmptyShare, 0.36, 0.06);
}

TEST(GroundQuality, AZRefGivesASoilFreeScanItsHeightInAnyUnit) {
  for (uint64_t seed : {1u, 6u})
    for (double scale : {1.0, 1000.0}) {  // metres, and the same plant in millimetres
      const test::SegmentedPlant plant = test::segmentedMaizePlant(seed, scale);
      ZRef level;
      level.mode = ZRef::Mode::Level;
      level.levelZ = 0;  // the stem base, original frame
      std::vector<std::string> notes;
      const GroundModel g = groundForHeights(plant.map, allIndices(plant.map), level, "auto", "plant heights", &notes);
      double top = -INFINITY;
      for (const auto& p : plant.map.points) top = std::max(top, g.heightOf(p));
      EXPECT_NEAR(top, plant.heightM, 0.03 * plant.heightM) << "seed " << seed << " scale " << scale;
      EXPECT_TRUE(notes.empty()) << notes.front();
    }
}

TEST(GroundQuality, AZRefAboveMostPointsOrFarBelowTheMapIsNoted) {
  const test::SegmentedPlant plant = test::segmentedMaizePlant(2);
  ZRef z;
  z.mode = ZRef::Mode::Level;
  std::vector<std::string> notes;
  z.levelZ = 0.9 * plant.heightM;
  groundForHeights(plant.map, allIndices(plant.map), z, "auto", "plant heights", &notes);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("below the z-ref"), std::string::npos) << notes[0];
  notes.clear();
  z.levelZ = -100;  // a level typed in another frame
  groundForHeights(plant.map, allIndices(plant.map), z, "auto", "plant heights", &notes);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("below the lowest point"), std::string::npos) << notes[0];
}

TEST(GroundQuality, AModelThatTakesEveryPointAsGroundIsRefused) {
  // weighted-sum needs soil to be most of the points (ground.h): on a wheat trial it takes nearly all of them.
  WheatPlotsParams w;
  w.common.points = 150000, w.rows = 4, w.cols = 5;
  const Map map = makeWheatPlots(w).map;
  const GroundQuality q = assessGround(map, allIndices(map), fitGroundByName(map, allIndices(map), "weighted-sum"));
  EXPECT_GT(q.groundShare, 0.98);
  EXPECT_NE(q.problem.find("as ground"), std::string::npos) << q.problem;
}

TEST(GroundQuality, APlaneSteeperThan30DegreesIsRefusedWhileTheTerrainModelTakesTheSlope) {
  // A bare 35-degree hillside with bushes: soil everywhere, but no field a plane model is meant for.
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Eigen::Vector3d> pts;
  const double slope = std::tan(35 * M_PI / 180);
  for (int k = 0; k < 40000; ++k) {
    const double x = 30 * u(rng), y = 30 * u(rng);
    const bool bush = std::fmod(x, 6.0) < 1.5 && std::fmod(y, 6.0) < 1.5;
    pts.emplace_back(x, y, slope * x + (bush ? 0.5 + u(rng) : 0.01 * (u(rng) - 0.5)));
  }
  Map map = mapFromOriginal(pts);
  const Indices all = allIndices(map);
  const GroundQuality plane = assessGround(map, all, fitGroundByName(map, all, "ransac-plane"));
  EXPECT_NEAR(plane.tiltDeg, 35, 1);
  EXPECT_NE(plane.problem.find("tilted 35 deg"), std::string::npos) << plane.problem;
  const GroundQuality local = assessGround(map, all, fitGroundByName(map, all, "local"));
  EXPECT_TRUE(local.problem.empty()) << local.problem;
}

TEST(GroundQuality, TheFiguresAreThoseOfTheModel) {
  const test::LabelledScene s = test::hillyField();
  const Indices all = allIndices(s.map);
  // A plane model built by hand: tilt from its normal, ground share from its flags.
  GroundModel g = planeModel({std::sin(20 * M_PI / 180), 0, std::cos(20 * M_PI / 180)}, 0, "test");
  g.isGround = s.isGround;
  size_t truth = 0;
  for (uint8_t v : s.isGround) truth += v;
  const GroundQuality q = assessGround(s.map, all, g);
  EXPECT_NEAR(q.tiltDeg, 20, 1e-9);
  EXPECT_EQ(q.groundPoints, truth);
  EXPECT_DOUBLE_EQ(q.groundShare, double(truth) / double(s.map.size()));
  // Soil flagged on the western half only: soil found in half the footprint.
  for (size_t i = 0; i < s.map.size(); ++i) g.isGround[i] = s.map.points[i].x() < 30;
  EXPECT_NEAR(assessGround(s.map, all, g).footprintShare, 0.5, 0.03);
}

TEST(GroundQualityReal, SegmentedPlantScansAreRefusedAndAirborneTerrainAccepted) {
  CC_REQUIRE_SHARED(real, "real");
  for (const char* f : {"maize-potted-polycam/15.2.23_19_labeled.ply", "maize-potted-polycam/15.2.23_20_edited.txt",
                        "maize-potted-polycam/28.2.23_3_edited.txt", "lettuce-cos/pc-plant.pcd"}) {
    const Map m = readMap(real + "/" + f);
    for (const char* method : {"auto", "ransac-plane"}) {
      const GroundQuality q = assessGround(m, allIndices(m), fitGroundByName(m, allIndices(m), method));
      EXPECT_FALSE(q.problem.empty()) << f << " " << method;
    }
  }
  for (const char* f :
       {"lidr-topography/Topography.las", "chablais3-forest-inventory/las_chablais3.las", "autzen-als/autzen_trim.las",
        "pdal-4_6-crop/4_6_crop.las", "lidr-megaplot/Megaplot.las", "lidr-mixedconifer/MixedConifer.las"}) {
    const Map m = readMap(real + "/" + f);
    const GroundQuality q = assessGround(m, allIndices(m), fitGroundByName(m, allIndices(m), "local"));
    EXPECT_TRUE(q.problem.empty()) << f << ": " << q.problem;
  }
}

}  // namespace
}  // namespace cc

namespace cc {
namespace {

// A terrestrial scanner on one station 1.5 m up in a maize field (rows 0.75 m apart, a plant every 0.2 m, each an
// opaque column of foliage 8 cm in radius up to 1.2 m): rays on an even angular grid, each ray's point where it first
// hits soil or a plant. The soil is sampled every few mm at the tripod and every 10-20 cm at 8 m, and the plants'
// shadows leave most of the outline without a point; the soil is flat at z = 0.
Map singleStationMaizeScan(uint64_t seed) {
  std::mt19937_64 e(seed);
  std::normal_distribution<double> N(0, 1);
  const double R = 8, H = 1.2, rad = 0.08, sz = 1.5, step = 0.004;
  std::vector<Eigen::Vector2d> plants;
  for (double x = -R + 0.3; x < R; x += 0.75)
    for (double y = -R; y < R; y += 0.2) plants.emplace_back(x + 0.02 * N(e), y + 0.03 * N(e));
  std::vector<Eigen::Vector3d> pts;
  for (double el = -M_PI / 2 + 0.05; el < -0.05; el += step)
    for (double az = 0; az < 2 * M_PI; az += step / std::cos(el)) {
      const double dx = std::cos(el) * std::cos(az), dy = std::cos(el) * std::sin(az), dz = std::sin(el);
      const double ground = -sz / dz, hn = std::hypot(dx, dy);
      if (ground * hn > R) continue;
      double t = ground;
      for (const Eigen::Vector2d& p : plants) {
        const double along = (p.x() * dx + p.y() * dy) / hn, perp = std::abs(-p.x() * dy + p.y() * dx) / hn;
        if (along <= 0 || along > ground * hn || perp >= rad) continue;
        const double s = (along - std::sqrt(rad * rad - perp * perp)) / hn, z = sz + s * dz;
        if (z >= 0 && z <= H && s < t) t = s;
      }
      pts.emplace_back(600000 + t * dx, 4000000 + t * dy, 200 + sz + t * dz + 0.004 * N(e));
    }
  return mapFromOriginal(pts);
}

// Shadows are not a scan without soil: the single-station scan's soil is accepted by every model that finds it, and
// heights over it are the plants' (the generator's 1.2 m columns) within 3 %; its ground points are soil.
TEST(GroundQuality, ASingleStationTerrestrialScanWithShadowsIsSoil) {
  const Map m = singleStationMaizeScan(5);
  for (const char* method : {"local", "auto"}) {
    SCOPED_TRACE(method);
    const GroundModel g = fitGroundByName(m, allIndices(m), method);
    const GroundQuality q = assessGround(m, allIndices(m), g);
    EXPECT_EQ(q.problem, "") << "outline empty " << q.outlineEmptyShare << ", relief " << q.reliefM;
    EXPECT_GT(q.outlineEmptyShare, 0.25) << "the shadows leave the outline empty: the case this test is for";
    size_t offSoil = 0, ground = 0;
    for (size_t i = 0; i < m.size(); ++i)
      if (g.isGround[i]) ++ground, offSoil += m.points[i].z() + m.offset.z() - 200 > 0.03;
    EXPECT_GT(ground, 1000u);
    EXPECT_LT(double(offSoil), 0.01 * double(ground));
    EXPECT_NEAR(q.heightP99M, 1.2, 0.036);
  }
}

}  // namespace
}  // namespace cc
